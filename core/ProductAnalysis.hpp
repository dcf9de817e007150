// What planning needs beside the product itself: its candidate directions,
// its directional blocking (for products with geometry) and the split
// feasibility and stability built on them. Computed once; read-only after.
#pragma once

#include <memory>
#include <optional>

#include "core/AndOrGraphBuilder.hpp"
#include "core/DirectionalBlocking.hpp"
#include "core/Directions.hpp"
#include "core/Product.hpp"
#include "core/SplitFeasibility.hpp"
#include "core/Stability.hpp"

namespace asmplan {

class ProductAnalysis {
 public:
  explicit ProductAnalysis(Product product);
  // The same, with `geometry`'s directions and blocking relation when the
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

  BuildResult buildGraph(const BuildOptions& options = {}) const;

 private:
  void derive();  // feasibility and stability, from the directions and blocking

  Product product_;
  DirectionSet directions_;
  std::optional<DirectionalBlocking> blocking_;
  std::unique_ptr<SplitFeasibility> feasibility_;
  std::unique_ptr<Stability> stability_;
};

}  // namespace asmplan
