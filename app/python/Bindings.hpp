// The Python module `asmplan` (docs/python.md), built with pybind11: each
// bind function adds one concept's classes and functions to the module.
#pragma once

#include <memory>

#include <pybind11/pybind11.h>

namespace asmplan::python {

struct ProductHandle;
struct GraphHandle;
using ProductClass = pybind11::class_<ProductHandle, std::shared_ptr<ProductHandle>>;
using GraphClass = pybind11::class_<GraphHandle, std::shared_ptr<GraphHandle>>;

void bindErrors(pybind11::module_& m);                          // InputError, LimitError
ProductClass bindProduct(pybind11::module_& m);                 // Product, Part, Liaison, load, synthetic
void bindImport(pybind11::module_& m);                          // import_meshes
void bindBlocking(ProductClass& product);                       // Product.blocking, Product.explain
GraphClass bindGraph(pybind11::module_& m, ProductClass& product);  // Graph (Product.graph): arrays, names, counts
void bindPlans(pybind11::module_& m, GraphClass& graph);        // PlanResult, Plan, Step (Graph.best_plan, ...)
void bindStateGraph(pybind11::module_& m, GraphClass& graph);   // StateGraph (Graph.state_graph), Graph.to_json
void bindSchedule(pybind11::module_& m, GraphClass& graph);     // Schedule (Graph.schedule)

}  // namespace asmplan::python
