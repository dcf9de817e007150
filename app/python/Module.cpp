#include "app/python/Bindings.hpp"
#include "app/python/Handles.hpp"

PYBIND11_MODULE(_asmplan, m) {
  m.doc() = "asmplan: AND/OR graphs of assembly plans, their exact counts and searches";
  m.attr("__version__") = ASMPLAN_VERSION;
  asmplan::python::bindErrors(m);
  auto product = asmplan::python::bindProduct(m);
  asmplan::python::bindImport(m);
  asmplan::python::bindBlocking(product);
  auto graph = asmplan::python::bindGraph(m, product);
  asmplan::python::bindPlans(m, graph);
  asmplan::python::bindStateGraph(m, graph);
  asmplan::python::bindSchedule(m, graph);
}
