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

// Short names for tests that use nothing else: `using test::simple_product::g;`.
namespace simple_product {
inline const AndOrGraph& g() { return simpleGraph(); }
inline const Product& p() { return simpleAnalysis().product(); }
}  // namespace simple_product

}  // namespace asmplan::test
