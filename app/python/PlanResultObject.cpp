// asmplan.PlanResult: its attributes, to_json() (the command line's
// `plan --json`, core/io/PlanJson), truth and repr, in the CPython API.
#include "app/python/PlanResultObject.hpp"

#include <array>
#include <sstream>
#include <string>

#include "app/python/Handles.hpp"
#include "app/python/NativeCalls.hpp"
#include "app/python/PlanViews.hpp"
#include "app/python/PythonValues.hpp"
#include "core/io/PlanJson.hpp"

namespace py = pybind11;

namespace asmplan::python {

namespace {
// (Named too: the unity build puts this file beside the other bindings.)
namespace result_object {

PyTypeObject* type = nullptr;

const PlanResultObject& self(PyObject* o) { return *reinterpret_cast<const PlanResultObject*>(o); }
const PlanResult& result(PyObject* o) { return self(o).result; }
std::shared_ptr<GraphHandle> graphOf(PyObject* o) { return py::handle(self(o).graph).cast<std::shared_ptr<GraphHandle>>(); }

template <typename T>
PyObject* value(const T& v) {
  return translated([&] { return py::cast(v).release().ptr(); });
}

void dealloc(PyObject* o) {
  auto* r = reinterpret_cast<PlanResultObject*>(o);
  PyTypeObject* t = Py_TYPE(o);
  r->result.~PlanResult();
  Py_DECREF(r->graph);
  t->tp_free(o);
  Py_DECREF(t);  // (a heap type: each object holds its type)
}

PyObject* solved(PyObject* o, void*) { return PyBool_FromLong(result(o).status == PlanStatus::Solved); }
PyObject* reason(PyObject* o, void*) { return value(result(o).reason); }
PyObject* direction(PyObject* o, void*) {
  return PyUnicode_FromString(result(o).direction == PlanDirection::Assembly ? "assembly" : "disassembly");
}
PyObject* cost(PyObject* o, void*) { return value(result(o).cost); }
PyObject* listedAll(PyObject* o, void*) { return PyBool_FromLong(result(o).listedAll); }
PyObject* method(PyObject* o, void*) { return value(result(o).method); }
PyObject* expanded(PyObject* o, void*) { return value(result(o).expanded); }

PyObject* optimalPlans(PyObject* o, void*) {
  if (!self(o).ties) Py_RETURN_NONE;
  return translated([&] { return pythonInt(result(o).optimalTrees).release().ptr(); });
}

PyObject* plans(PyObject* o, void*) {
  return translated([&] {
    const auto graph = graphOf(o);
    py::list out;
    for (const Plan& p : result(o).plans) out.append(py::cast(PlanView{graph, p, result(o).direction}));
    return out.release().ptr();
  });
}

PyObject* toJson(PyObject* o, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  static constexpr std::array<const char*, 2> names{"sequences", "max_sequences"};
  std::array<PyObject*, 2> given{};
  if (!matchArguments("to_json", names, args, nargs, kwnames, given)) return nullptr;
  const int sequences = flagArgument(given[0], false);
  if (sequences < 0) return nullptr;
  const Py_ssize_t maxSequences = countArgument("to_json", "max_sequences", given[1], 100);
  if (maxSequences < 0) return nullptr;
  return translated([&] {
    const auto graph = graphOf(o);
    const PlanResult& r = result(o);
    PlanJsonOptions options;
    options.motions = r.direction == PlanDirection::Assembly ? MotionKind::Assembly : MotionKind::Disassembly;
    options.ties = self(o).ties;
    options.sequences = sequences != 0;
    options.maxSequences = static_cast<std::size_t>(maxSequences);
    std::ostringstream out;
    {
      py::gil_scoped_release released;
      writePlanJson(out, *graph->graph, graph->product(), r, options);
    }
    return py::str(out.str()).release().ptr();
  });
}

int truth(PyObject* o) { return result(o).status == PlanStatus::Solved; }

PyObject* repr(PyObject* o) {
  const PlanResult& r = result(o);
  const std::string text = r.status == PlanStatus::Solved
                               ? "<asmplan.PlanResult cost " + std::to_string(r.cost) + ", " +
                                     std::to_string(r.plans.size()) + (r.plans.size() == 1 ? " plan>" : " plans>")
                               : "<asmplan.PlanResult no plan: " + r.reason + ">";
  return value(text);
}

PyGetSetDef attributes[] = {
    {"solved", solved, nullptr, "True when a plan was found (also the result's truth)", nullptr},
    {"reason", reason, nullptr, "why no plan, when not solved", nullptr},
    {"direction", direction, nullptr, "\"assembly\" or \"disassembly\"", nullptr},
    {"cost", cost, nullptr, "the cheapest plan's cost", nullptr},
    {"plans", plans, nullptr, "the plans found (Plan objects), cheapest first", nullptr},
    {"optimal_plans", optimalPlans, nullptr,
     "with all=True: how many plans reach the optimum (a Python int); else None", nullptr},
    {"listed_all", listedAll, nullptr, "False when max_listed cut the list of plans", nullptr},
    {"method", method, nullptr, "the search that ran: \"ao*\" or \"exhaustive\"", nullptr},
    {"expanded", expanded, nullptr, "how many nodes the search expanded", nullptr},
    {nullptr, nullptr, nullptr, nullptr, nullptr},
};

PyMethodDef methods[] = {
    {"to_json", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(toJson)), METH_FASTCALL | METH_KEYWORDS,
     "to_json($self, /, sequences=False, max_sequences=100)\n--\n\n"
     "the result as the command line's plan --json prints it (docs/plan-json.md)"},
    {nullptr, nullptr, 0, nullptr},
};

}  // namespace result_object
}  // namespace

PyTypeObject* planResultType() { return result_object::type; }

void bindPlanResult(py::module_& m) {
  using namespace result_object;
  static PyType_Slot slots[] = {
      {Py_tp_dealloc, reinterpret_cast<void*>(dealloc)},
      {Py_tp_repr, reinterpret_cast<void*>(repr)},
      {Py_nb_bool, reinterpret_cast<void*>(truth)},
      {Py_tp_getset, attributes},
      {Py_tp_methods, methods},
      {Py_tp_doc, const_cast<char*>("the outcome of a plan search (Graph.best_plan, release, recover)")},
      {0, nullptr},
  };
  static PyType_Spec spec = {"asmplan._asmplan.PlanResult", sizeof(PlanResultObject), 0,
                             Py_TPFLAGS_DEFAULT | Py_TPFLAGS_DISALLOW_INSTANTIATION, slots};
  type = reinterpret_cast<PyTypeObject*>(PyType_FromSpec(&spec));
  if (!type) throw py::error_already_set();
  m.add_object("PlanResult", py::handle(reinterpret_cast<PyObject*>(type)));
}

}  // namespace asmplan::python
