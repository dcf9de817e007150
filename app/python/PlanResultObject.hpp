// asmplan.PlanResult, the outcome of a search, as a type of the CPython API
// rather than a pybind11 class: a pybind11 object costs a registration in
// its instance map on creation and on deletion, which on the simple
// product's best plan was 0.15 us of a 2.3 us call. The object holds
// the PlanResult itself and a reference to its Graph object.
#pragma once

#include <new>

#include <pybind11/pybind11.h>

#include "core/search/PlanSearch.hpp"

namespace asmplan::python {

struct PlanResultObject {
  PyObject_HEAD
  PyObject* graph;  // the asmplan.Graph searched (a strong reference)
  PlanResult result;
  bool ties;  // the search listed every optimal plan
};

// The type, made by bindPlanResult.
PyTypeObject* planResultType();
void bindPlanResult(pybind11::module_& m);

// A new PlanResult of the Graph object `graph` holding what search()
// returns, built in place (the search's exception thrown on, no object).
template <typename Search>
pybind11::object newPlanResult(PyObject* graph, bool ties, Search&& search) {
  PyTypeObject* type = planResultType();
  PyObject* self = type->tp_alloc(type, 0);
  if (!self) throw pybind11::error_already_set();
  auto* r = reinterpret_cast<PlanResultObject*>(self);
  try {
    new (&r->result) PlanResult(search());
  } catch (...) {
    type->tp_free(self);  // (the result never made: not tp_dealloc)
    Py_DECREF(type);
    throw;
  }
  Py_INCREF(graph);
  r->graph = graph;
  r->ties = ties;
  return pybind11::reinterpret_steal<pybind11::object>(self);
}

}  // namespace asmplan::python
