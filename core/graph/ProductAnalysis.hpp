// What planning needs beside the product itself: its candidate directions,
// its directional blocking (for products with geometry) and the split
// feasibility and stability built on them. Computed once; read-only after.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/feasibility/BlockingCache.hpp"
#include "core/feasibility/DirectionalBlocking.hpp"
#include "core/feasibility/Directions.hpp"
#include "core/model/Product.hpp"
#include "core/feasibility/SplitFeasibility.hpp"
#include "core/feasibility/Stability.hpp"
#include "core/support/WorkerThreads.hpp"

namespace asmplan {

class ProductAnalysis {
 public:
  // threads: for the blocking relation, the advice on inseparable pairs and
  // the graph build (BuildOptions::threads, when it gives none)
  // (the results are the same for any count). cache: where the blocking
  // relation is looked up and kept (none: computed every time).
  explicit ProductAnalysis(Product product, unsigned threads = machineThreads(), const BlockingCache* cache = nullptr);
  // The same, with `geometry`'s threads and cache, and its directions and blocking relation when the
  // product's candidate directions are its: the caller promises the same
  // meshes, poses, liaisons and tolerance (a product that differs only in
  // its stability, subassemblies or groups), and saves the sweeps.
  ProductAnalysis(Product product, const ProductAnalysis& geometry);
  ProductAnalysis(const ProductAnalysis&) = delete;
  ProductAnalysis& operator=(const ProductAnalysis&) = delete;

  const Product& product() const { return product_; }
  const DirectionSet& directions() const { return directions_; }
  const DirectionalBlocking* blocking() const { return blocking_ ? &*blocking_ : nullptr; }
  const SplitFeasibility& feasibility() const { return *feasibility_; }
  const Stability& stability() const { return *stability_; }
  // Pairs of parts that block each other along every direction (no plan
  // can separate them; core/feasibility/Interlock.hpp), and why, with the line of
  // product.json that accepts each; "" when there are none. The reason is
  // worked out on first use (its sweeps take seconds) and shared with the
  // analyses that reuse this one's blocking.
  const std::vector<std::pair<int, int>>& inseparablePairs() const { return inseparable_->pairs; }
  const std::string& inseparableReason() const;

  // Refused at once (NotAssemblable, with inseparableReason) when some pair
  // can never be separated.
  BuildResult buildGraph(const BuildOptions& options = {}) const;

 private:
  void computeBlocking();
  void derive();  // feasibility and stability, from the directions and blocking
  void findInseparable();

  struct Inseparable {
    std::vector<std::pair<int, int>> pairs;
    std::once_flag described;
    std::string reason;
  };

  Product product_;
  unsigned threads_;
  const BlockingCache* cache_;
  DirectionSet directions_;
  std::optional<DirectionalBlocking> blocking_;
  std::unique_ptr<SplitFeasibility> feasibility_;
  std::unique_ptr<Stability> stability_;
  std::shared_ptr<Inseparable> inseparable_;
};

}  // namespace asmplan
