// The simple product of assets/products/simple, loaded, analysed and its
// AND/OR graph built once per test process.
#pragma once

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductLoader.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan::test {

inline ProductAnalysis& simpleAnalysis() {
  static ProductAnalysis a(loadProduct(simpleProductDir().string()));
  return a;
}

inline const AndOrGraph& simpleGraph() {
  static BuildResult r = simpleAnalysis().buildGraph();
  return r.graph;
}

}  // namespace asmplan::test
