#include "core/graph/ProductAnalysis.hpp"

#include "core/feasibility/Interlock.hpp"

namespace asmplan {

ProductAnalysis::ProductAnalysis(Product product, unsigned threads, const BlockingCache* cache)
    : product_(std::move(product)), threads_(threads), cache_(cache) {
  if (product_.hasGeometry) {
    directions_ = candidateDirections(product_);
    computeBlocking();
  } else if (!product_.splitOverrides.empty()) {
    directions_ = candidateDirections(product_);
  }
  derive();
  findInseparable();
}

ProductAnalysis::ProductAnalysis(Product product, const ProductAnalysis& geometry)
    : product_(std::move(product)), threads_(geometry.threads_), cache_(geometry.cache_) {
  if (product_.hasGeometry) {
    directions_ = candidateDirections(product_);
    if (geometry.blocking_ && directions_.vectors == geometry.directions_.vectors) {
      blocking_ = geometry.blocking_;
      if (product_.splitOverrides.empty() && geometry.product_.splitOverrides.empty())
        inseparable_ = geometry.inseparable_;
    } else {
      computeBlocking();
    }
  } else if (!product_.splitOverrides.empty()) {
    directions_ = candidateDirections(product_);
  }
  derive();
  if (!inseparable_) findInseparable();
}

void ProductAnalysis::computeBlocking() {
  blocking_ = cache_ ? cache_->blocking(product_, directions_, threads_)
                     : DirectionalBlocking::compute(product_, directions_, threads_);
}

void ProductAnalysis::findInseparable() {
  inseparable_ = std::make_shared<Inseparable>();
  if (blocking_) inseparable_->pairs = asmplan::inseparablePairs(product_, *blocking_);
}

const std::string& ProductAnalysis::inseparableReason() const {
  Inseparable& s = *inseparable_;
  std::call_once(s.described, [&] {
    if (blocking_) s.reason = asmplan::inseparableReason(product_, *blocking_, s.pairs, threads_);
  });
  return s.reason;
}

void ProductAnalysis::derive() {
  feasibility_ = std::make_unique<SplitFeasibility>(product_, directions_, blocking());
  stability_ = std::make_unique<Stability>(product_, directions_, blocking());
}

BuildResult ProductAnalysis::buildGraph(const BuildOptions& options) const {
  if (!inseparable_->pairs.empty()) {
    BuildResult r;
    r.status = BuildStatus::NotAssemblable;
    r.message = inseparableReason();
    return r;
  }
  BuildOptions o = options;
  if (!o.stability) o.stability = stability_.get();
  if (o.threads == 0) o.threads = threads_;
  return buildAndOrGraph(product_, *feasibility_, directions_, o);
}

}  // namespace asmplan
