#include "core/ProductAnalysis.hpp"

namespace asmplan {

ProductAnalysis::ProductAnalysis(Product product) : product_(std::move(product)) {
  if (product_.hasGeometry) {
    directions_ = candidateDirections(product_);
    blocking_ = DirectionalBlocking::compute(product_, directions_);
  } else if (!product_.splitOverrides.empty()) {
    directions_ = candidateDirections(product_);
  }
  derive();
}

ProductAnalysis::ProductAnalysis(Product product, const ProductAnalysis& geometry) : product_(std::move(product)) {
  if (product_.hasGeometry) {
    directions_ = candidateDirections(product_);
    if (geometry.blocking_ && directions_.vectors == geometry.directions_.vectors) blocking_ = geometry.blocking_;
    else blocking_ = DirectionalBlocking::compute(product_, directions_);
  } else if (!product_.splitOverrides.empty()) {
    directions_ = candidateDirections(product_);
  }
  derive();
}

void ProductAnalysis::derive() {
  feasibility_ = std::make_unique<SplitFeasibility>(product_, directions_, blocking());
  stability_ = std::make_unique<Stability>(product_, directions_, blocking());
}

BuildResult ProductAnalysis::buildGraph(const BuildOptions& options) const {
  BuildOptions o = options;
  if (!o.stability) o.stability = stability_.get();
  return buildAndOrGraph(product_, *feasibility_, directions_, o);
}

}  // namespace asmplan
