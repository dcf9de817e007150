// What the Python objects hold: a product with its analysis (computed at
// the first question that needs the geometry), a graph with the analysis
// it was built from. Shared pointers: a
// plan keeps its graph alive, a graph its product, whatever Python frees
// first.
#pragma once

#include <memory>
#include <string>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/search/PlanSearch.hpp"

namespace asmplan::python {

struct ProductHandle {
  std::shared_ptr<const Product> product;
  unsigned threads = 0;  // 0: the machine's
  std::shared_ptr<const ProductAnalysis> analysis;  // (the blocking relation on)

  // Computes the analysis once (the GIL released meanwhile).
  const std::shared_ptr<const ProductAnalysis>& analysed();
};

struct GraphHandle {
  std::shared_ptr<const ProductAnalysis> analysis;
  std::shared_ptr<const AndOrGraph> graph;
  bool assemblable = true;  // false: the whole product cannot be taken apart
  std::string reason;       // why not
  const Product& product() const { return analysis->product(); }
};

}  // namespace asmplan::python
