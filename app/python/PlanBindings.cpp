// The searches on a Graph (best_plan, release, recover) and what they give:
// a PlanResult with its plans, each with its steps, and to_json(), the same
// text as the command line's `plan --json` (core/io/PlanJson). The
// searches release the GIL.
#include <sstream>

#include <pybind11/stl.h>

#include "app/python/Bindings.hpp"
#include "app/python/Handles.hpp"
#include "app/python/PythonValues.hpp"
#include "core/graph/ConfigurationNodes.hpp"
#include "core/io/PlanJson.hpp"
#include "core/model/PartSetSyntax.hpp"

namespace py = pybind11;

namespace asmplan::python {

namespace {

struct PlanView {
  std::shared_ptr<const GraphHandle> graph;
  Plan plan;
  PlanDirection direction;
};

struct StepView {
  std::uint32_t hyperarc;
  int level;
  Cost weight;
  std::uint32_t parent;
  std::vector<std::uint32_t> children;
  std::string operation, text;
};

PlanOptions options(bool all, std::size_t k, std::size_t maxListed) {
  PlanOptions o;
  o.all = all;
  o.k = k;
  o.maxListed = maxListed;
  return o;
}

template <typename Search>
std::shared_ptr<PlanResultHandle> search(const std::shared_ptr<GraphHandle>& g, bool all, Search&& run) {
  auto r = std::make_shared<PlanResultHandle>();
  r->graph = g;
  r->ties = all;
  py::gil_scoped_release released;
  r->result = run();
  return r;
}

}  // namespace

void bindPlans(py::module_& m, GraphClass& graph) {
  py::class_<StepView>(m, "Step", "one operation of a plan: a join (assembly) or a split (disassembly)")
      .def_readonly("hyperarc", &StepView::hyperarc)
      .def_readonly("level", &StepView::level, "steps of one level can run at the same time")
      .def_readonly("weight", &StepView::weight)
      .def_readonly("parent", &StepView::parent, "the node joined (or split)")
      .def_readonly("children", &StepView::children, "the nodes joined (or split off)")
      .def_readonly("operation", &StepView::operation)
      .def("__str__", [](const StepView& s) { return s.text; })
      .def("__repr__", [](const StepView& s) { return "<asmplan.Step h" + std::to_string(s.hyperarc) + ": " + s.text + ">"; });

  py::class_<PlanView>(m, "Plan", "one plan: a tree of hyperarcs, its steps in an executable order")
      .def_property_readonly("graph", [](const PlanView& v) { return std::const_pointer_cast<GraphHandle>(v.graph); },
                             "the Graph the plan is a tree of")
      .def_property_readonly("cost", [](const PlanView& v) { return v.plan.cost; })
      .def_property_readonly("hyperarcs", [](const PlanView& v) { return v.plan.hyperarcs; })
      .def_property_readonly("steps",
                             [](const PlanView& v) {
                               const AndOrGraph& g = *v.graph->graph;
                               std::vector<StepView> out;
                               for (const PlanStep& s : v.plan.steps) {
                                 const auto c = g.arcChildren(s.hyperarc);
                                 out.push_back({s.hyperarc, s.level, s.weight, g.arcParent(s.hyperarc),
                                                std::vector<std::uint32_t>(c.begin(), c.end()),
                                                g.operationNames[static_cast<std::size_t>(g.arcOperation(s.hyperarc))],
                                                stepText(g, s.hyperarc, v.direction)});
                               }
                               return out;
                             })
      .def(
          "sequences",
          [](const PlanView& v, std::size_t limit) {
            return planSequences(*v.graph->graph, v.plan, v.direction, limit).sequences;
          },
          py::arg("limit") = 100, "every executable order of the steps (hyperarc ids), at most limit")
      .def("__repr__", [](const PlanView& v) {
        return "<asmplan.Plan cost " + std::to_string(v.plan.cost) + ", " + std::to_string(v.plan.steps.size()) + " steps>";
      });

  py::class_<PlanResultHandle, std::shared_ptr<PlanResultHandle>>(m, "PlanResult", "the outcome of a plan search")
      .def_property_readonly("solved", [](const PlanResultHandle& r) { return r.result.status == PlanStatus::Solved; })
      .def_property_readonly("reason", [](const PlanResultHandle& r) { return r.result.reason; }, "why no plan, when not solved")
      .def_property_readonly("direction",
                             [](const PlanResultHandle& r) {
                               return r.result.direction == PlanDirection::Assembly ? "assembly" : "disassembly";
                             })
      .def_property_readonly("cost", [](const PlanResultHandle& r) { return r.result.cost; })
      .def_property_readonly("plans",
                             [](const PlanResultHandle& r) {
                               std::vector<PlanView> out;
                               for (const Plan& p : r.result.plans) out.push_back({r.graph, p, r.result.direction});
                               return out;
                             })
      .def_property_readonly("optimal_plans",
                             [](const PlanResultHandle& r) -> py::object {
                               if (!r.ties) return py::none();
                               return pythonInt(r.result.optimalTrees);
                             },
                             "with all=True: how many plans reach the optimum (a Python int); else None")
      .def_property_readonly("listed_all", [](const PlanResultHandle& r) { return r.result.listedAll; })
      .def_property_readonly("method", [](const PlanResultHandle& r) { return r.result.method; })
      .def_property_readonly("expanded", [](const PlanResultHandle& r) { return r.result.expanded; })
      .def(
          "to_json",
          [](const PlanResultHandle& r, bool sequences, std::size_t maxSequences) {
            PlanJsonOptions o;
            o.motions = r.result.direction == PlanDirection::Assembly ? MotionKind::Assembly : MotionKind::Disassembly;
            o.ties = r.ties;
            o.sequences = sequences;
            o.maxSequences = maxSequences;
            std::ostringstream out;
            {
              py::gil_scoped_release released;
              writePlanJson(out, *r.graph->graph, r.graph->product(), r.result, o);
            }
            return out.str();
          },
          py::arg("sequences") = false, py::arg("max_sequences") = 100,
          "the result as the command line's plan --json prints it (docs/plan-json.md)")
      .def("__bool__", [](const PlanResultHandle& r) { return r.result.status == PlanStatus::Solved; })
      .def("__repr__", [](const PlanResultHandle& r) {
        return r.result.status == PlanStatus::Solved
                   ? "<asmplan.PlanResult cost " + std::to_string(r.result.cost) + ", " +
                         std::to_string(r.result.plans.size()) + " plans>"
                   : "<asmplan.PlanResult no plan: " + r.result.reason + ">";
      });

  graph
      .def(
          "best_plan",
          [](const std::shared_ptr<GraphHandle>& g, bool all, std::size_t k, std::size_t maxListed) {
            return search(g, all, [&] { return bestAssemblyPlans(*g->graph, g->product(), options(all, k, maxListed)); });
          },
          py::arg("all") = false, py::arg("k") = 0, py::arg("max_listed") = 1000,
          "the cheapest assembly plan (AO*); all=True: every optimal one (ties); k: the k cheapest in cost order")
      .def(
          "release",
          [](const std::shared_ptr<GraphHandle>& g, const std::string& parts, bool all, std::size_t k,
             std::size_t maxListed) {
            const PartSet release = parsePartSet(g->product(), parts, "release", "\"" + parts + "\"");
            return search(g, all, [&] { return releasePlans(*g->graph, g->product(), release, options(all, k, maxListed)); });
          },
          py::arg("parts"), py::arg("all") = false, py::arg("k") = 0, py::arg("max_listed") = 1000,
          "the cheapest disassembly that frees the parts \"a+b\" (for a repair)")
      .def(
          "recover",
          [](const std::shared_ptr<GraphHandle>& g, const std::string& configuration, bool all, std::size_t k,
             std::size_t maxListed) {
            const auto blocks =
                configurationNodes(*g->graph, g->product(), configuration, "recover", "\"" + configuration + "\"");
            return search(g, all, [&] { return recoveryPlans(*g->graph, g->product(), blocks, options(all, k, maxListed)); });
          },
          py::arg("configuration"), py::arg("all") = false, py::arg("k") = 0, py::arg("max_listed") = 1000,
          "the cheapest joins that finish the product from the configuration \"a+b,c,d\" (after an execution error)");
}

}  // namespace asmplan::python
