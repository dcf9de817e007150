// The searches on a Graph (best_plan, release, recover), each giving a
// PlanResult (app/python/PlanResultObject), and the Plan and Step objects
// of its plans. A search on a large graph releases the GIL.
#include <array>

#include <pybind11/stl.h>

#include "app/python/Bindings.hpp"
#include "app/python/Handles.hpp"
#include "app/python/NativeCalls.hpp"
#include "app/python/PlanResultObject.hpp"
#include "app/python/PlanViews.hpp"
#include "core/graph/ConfigurationNodes.hpp"
#include "core/model/PartSetSyntax.hpp"

namespace py = pybind11;

namespace asmplan::python {

namespace {

// A search on a graph of this many hyperarcs or more lets other threads
// run meanwhile. On a smaller one the best plan takes under 50 us (the
// simple product's 15 hyperarcs: 1.3 us, to which letting go of the GIL
// and taking it back would add up to 0.1 us), far below the interpreter's
// 5 ms switch interval.
constexpr std::size_t kLongSearchArcs = 4096;

PlanOptions options(bool all, std::size_t k, std::size_t maxListed) {
  PlanOptions o;
  o.all = all;
  o.k = k;
  o.maxListed = maxListed;
  return o;
}

template <typename Search>
PlanResult searched(const GraphHandle& g, Search&& run) {
  if (g.graph->hyperarcCount() < kLongSearchArcs) return run();
  py::gil_scoped_release released;
  return run();
}

const py::detail::type_info* graphType = nullptr;

const GraphHandle& graphOf(PyObject* self) {
  auto held = reinterpret_cast<py::detail::instance*>(self)->get_value_and_holder(graphType);
  if (!held.holder_constructed()) throw py::type_error("best_plan(): the Graph was never made (asmplan.Graph has no constructor)");
  return *held.holder<std::shared_ptr<GraphHandle>>();
}

// Graph.best_plan, called by CPython itself: on the simple product the
// pybind11 dispatcher, its arguments' casts and a pybind11 result object
// took 0.3 us more than the search, then 1.8 us (docs/python.md, Speed).
PyObject* bestPlan(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  static constexpr std::array<const char*, 3> names{"all", "k", "max_listed"};
  std::array<PyObject*, 3> given{};
  if (!matchArguments("best_plan", names, args, nargs, kwnames, given)) return nullptr;
  const int all = flagArgument(given[0], false);
  if (all < 0) return nullptr;
  const Py_ssize_t k = countArgument("best_plan", "k", given[1], 0);
  if (k < 0) return nullptr;
  const Py_ssize_t maxListed = countArgument("best_plan", "max_listed", given[2], 1000);
  if (maxListed < 0) return nullptr;
  return translated([&] {
    const GraphHandle& g = graphOf(self);
    const PlanOptions o = options(all != 0, static_cast<std::size_t>(k), static_cast<std::size_t>(maxListed));
    return newPlanResult(self, all != 0, [&] {
             return searched(g, [&] { return bestAssemblyPlans(*g.graph, g.product(), o); });
           }).release().ptr();
  });
}

PyMethodDef bestPlanMethod = {
    "best_plan", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(bestPlan)), METH_FASTCALL | METH_KEYWORDS,
    "best_plan($self, /, all=False, k=0, max_listed=1000)\n--\n\n"
    "the cheapest assembly plan (AO*); all=True: every optimal one (ties); k: the k cheapest in cost order; "
    "max_listed: at most this many plans listed"};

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

  bindPlanResult(m);
  graphType = py::detail::get_type_info(typeid(GraphHandle));
  graph.attr("best_plan") =
      py::reinterpret_steal<py::object>(PyDescr_NewMethod(reinterpret_cast<PyTypeObject*>(graph.ptr()), &bestPlanMethod));
  graph
      .def(
          "release",
          [](const py::object& self, const std::string& parts, bool all, std::size_t k, std::size_t maxListed) {
            const auto& g = self.cast<const GraphHandle&>();
            const PartSet release = parsePartSet(g.product(), parts, "release", "\"" + parts + "\"");
            return newPlanResult(self.ptr(), all, [&] {
              return searched(g, [&] { return releasePlans(*g.graph, g.product(), release, options(all, k, maxListed)); });
            });
          },
          py::arg("parts"), py::arg("all") = false, py::arg("k") = 0, py::arg("max_listed") = 1000,
          "the cheapest disassembly that frees the parts \"a+b\" (for a repair)")
      .def(
          "recover",
          [](const py::object& self, const std::string& configuration, bool all, std::size_t k,
             std::size_t maxListed) {
            const auto& g = self.cast<const GraphHandle&>();
            const auto blocks =
                configurationNodes(*g.graph, g.product(), configuration, "recover", "\"" + configuration + "\"");
            return newPlanResult(self.ptr(), all, [&] {
              return searched(g, [&] { return recoveryPlans(*g.graph, g.product(), blocks, options(all, k, maxListed)); });
            });
          },
          py::arg("configuration"), py::arg("all") = false, py::arg("k") = 0, py::arg("max_listed") = 1000,
          "the cheapest joins that finish the product from the configuration \"a+b,c,d\" (after an execution error)");
}

}  // namespace asmplan::python
