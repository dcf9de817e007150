// Graph.schedule(...): the least actions of a two-arm workstation for each
// arrival order, with a fixed sequence, a precedence diagram and the AND/OR
// graph (core/scheduling/ScheduleRun), and to_json(), the same text as
// `asmplan schedule --json`. The search releases the GIL and stops at
// Ctrl-C.
#include <optional>

#include <pybind11/stl.h>

#include "app/python/Bindings.hpp"
#include "app/python/Handles.hpp"
#include "app/python/Interruptible.hpp"
#include "core/io/ScheduleJson.hpp"
#include "core/scheduling/ScheduleRun.hpp"

namespace py = pybind11;

namespace asmplan::python {

namespace {

struct ScheduleHandle {
  std::shared_ptr<const GraphHandle> graph;
  ScheduleRequest request;
  ScheduleResult result;
};

const char* key(std::size_t k) { return RepresentationComparison::key(static_cast<int>(k)); }

// {"fixed": [...], "precedence": [...], "andor": [...]}: one value an order.
py::dict perRepresentation(const std::vector<std::array<ScheduleFigure, 3>>& rows) {
  py::dict d;
  for (std::size_t k = 0; k < 3; ++k) {
    py::list values;
    for (const auto& row : rows) values.append(row[k].actions ? py::cast(*row[k].actions) : py::none());
    d[key(k)] = values;
  }
  return d;
}

py::dict averages(const ScheduleResult& r, bool online) {
  py::dict d;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto v = r.average(k, online);
    d[key(k)] = v ? py::cast(*v) : py::none();
  }
  return d;
}

std::size_t representation(const std::string& name) {
  for (std::size_t k = 0; k < 3; ++k)
    if (name == key(k)) return k;
  throw py::value_error("representation: \"" + name + "\" is none of fixed, precedence, andor");
}

}  // namespace

void bindSchedule(py::module_& m, GraphClass& graph) {
  py::class_<ScheduleHandle, std::shared_ptr<ScheduleHandle>>(
      m, "Schedule", "the least workstation actions for each arrival order, with the three representations")
      .def_property_readonly("solved",
                             [](const ScheduleHandle& s) { return s.result.status == ScheduleResult::Status::Done; },
                             "False when the product has no plan to take the default sequence and diagram from")
      .def_property_readonly("reason", [](const ScheduleHandle& s) { return s.result.noPlanReason; })
      .def_property_readonly("arms", [](const ScheduleHandle& s) { return s.request.arms; })
      .def_property_readonly("fixed_sequence",
                             [](const ScheduleHandle& s) { return fixedSequenceText(*s.graph->graph, s.result.sequence); })
      .def_property_readonly("precedence_diagram", [](const ScheduleHandle& s) {
        return precedenceDiagramText(s.graph->product(), s.result.diagram);
      })
      .def_property_readonly("orders_kind", [](const ScheduleHandle& s) { return s.result.ordersKind(); })
      .def_property_readonly(
          "orders",
          [](const ScheduleHandle& s) {
            std::vector<std::vector<std::string>> out;
            for (const auto& o : s.result.orders) {
              std::vector<std::string> names;
              for (int i : o) names.push_back(s.graph->product().parts[static_cast<std::size_t>(i)].name);
              out.push_back(std::move(names));
            }
            return out;
          },
          "the arrival orders scheduled, each a list of part names")
      .def_property_readonly(
          "least_actions", [](const ScheduleHandle& s) { return perRepresentation(s.result.exact); },
          "{'fixed': [...], 'precedence': [...], 'andor': [...]}: one number an order (None: cannot complete)")
      .def_property_readonly(
          "online_actions",
          [](const ScheduleHandle& s) -> py::object {
            if (!s.request.online) return py::none();
            return perRepresentation(s.result.online);
          },
          "with online=True: the online policy's actions, as least_actions; else None")
      .def_property_readonly("average", [](const ScheduleHandle& s) { return averages(s.result, false); })
      .def_property_readonly("online_average", [](const ScheduleHandle& s) -> py::object {
        if (!s.request.online) return py::none();
        return averages(s.result, true);
      })
      .def_property_readonly("obstacles",
                             [](const ScheduleHandle& s) {
                               py::dict d;
                               for (std::size_t k = 0; k < 3; ++k)
                                 if (!s.result.obstacles[k].empty()) d[key(k)] = s.result.obstacles[k];
                               return d;
                             },
                             "why a representation cannot complete (only those that cannot)")
      .def_property_readonly("partial", [](const ScheduleHandle& s) -> py::object {
        if (s.result.partial.empty()) return py::none();
        return py::str(s.result.partial);
      })
      .def(
          "actions",
          [](const ScheduleHandle& s, std::size_t order, const std::string& rep, bool online) {
            if (!s.request.actions) throw py::value_error("the schedule was made without actions=True");
            if (online && !s.request.online) throw py::value_error("the schedule was made without online=True");
            const auto& rows = online ? s.result.online : s.result.exact;
            if (order >= rows.size())
              throw py::index_error("order " + std::to_string(order) + " of " + std::to_string(rows.size()));
            std::vector<std::string> out;
            for (const auto& a : rows[order][representation(rep)].trace) out.push_back(actionText(*s.graph->graph, a));
            return out;
          },
          py::arg("order"), py::arg("representation"), py::arg("online") = false,
          "the actions of one schedule, as text (with actions=True)")
      .def("to_json",
           [](const ScheduleHandle& s) {
             if (s.result.status != ScheduleResult::Status::Done)
               throw std::runtime_error("no assembly plan for " + s.graph->product().name + ": " + s.result.noPlanReason);
             return scheduleJson(*s.graph->graph, s.graph->product(), s.request, s.result).dump(2) + "\n";
           },
           "what `asmplan schedule --json` prints, with the same options")
      .def("__repr__", [](const ScheduleHandle& s) {
        if (s.result.status != ScheduleResult::Status::Done) return std::string("<asmplan.Schedule: no plan>");
        return "<asmplan.Schedule " + std::to_string(s.request.arms) + " arms, " +
               std::to_string(s.result.orders.size()) + " arrival orders>";
      });

  graph.def(
      "schedule",
      [](const std::shared_ptr<GraphHandle>& g, int arms, const std::string& fixed, const std::string& precedence,
         const std::string& orders, bool online, bool actions, std::size_t maxStates, std::optional<double> timeLimit) {
        if (arms < 2 || arms > 8) throw py::value_error("arms: must be from 2 to 8, got " + std::to_string(arms));
        auto s = std::make_shared<ScheduleHandle>();
        s->graph = g;
        s->request.arms = arms;
        s->request.fixed = fixed;
        s->request.precedence = precedence;
        s->request.orders = orders;
        s->request.online = online;
        s->request.actions = actions;
        s->request.maxStates = maxStates;
        if (!g->assemblable) {  // as the command says it, before it schedules
          s->result.status = ScheduleResult::Status::NoPlan;
          s->result.noPlanReason = g->reason;
          return s;
        }
        const Deadline limit = timeLimit ? Deadline::in(*timeLimit) : Deadline{};
        s->result = interruptible([&](const std::atomic<bool>& stop) {
          ScheduleRequest q = s->request;
          q.deadline = limit.orWhen(&stop);
          return scheduleArrivalOrders(*g->graph, g->product(), q);
        });
        return s;
      },
      py::arg("arms") = 2, py::arg("fixed") = "", py::arg("precedence") = "", py::arg("orders") = "",
      py::arg("online") = false, py::arg("actions") = false, py::arg("max_states") = ScheduleRequest{}.maxStates,
      py::arg("time_limit") = py::none(),
      "The least workstation actions for each arrival order (docs/scheduling.md). fixed: \"a|b; a+b|c\", "
      "precedence: \"a-b < b-c\" (default: the best plan's); orders: all, sample:K:SEED or \"a,b,c; c,b,a\" "
      "(default: all up to 8 parts, else sample:1000:1). Bad texts raise InputError with the command's message.");
}

}  // namespace asmplan::python
