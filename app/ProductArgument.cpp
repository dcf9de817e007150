#include "app/ProductArgument.hpp"
#include "app/CommandCache.hpp"
#include "app/ThreadCount.hpp"

#include <iostream>

#include "core/support/InputError.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/model/Synthetic.hpp"

namespace asmplan::app {

void ProductArgument::addTo(CLI::App* sub) {
  sub->add_option("PRODUCT", path, "product folder or its product.json");
  sub->add_option("--synthetic", synthetic,
                  "a synthetic family instead of a product: complete:N, chain:N, star:N, random:N:DEGREE:SEED");
}

Product ProductArgument::loadProductOnly() const {
  if (!path.empty() && !synthetic.empty())
    throw InputError("", "PRODUCT", "give either a product or --synthetic, not both");
  if (path.empty() && synthetic.empty())
    throw InputError("", "PRODUCT", "missing: give a product folder, a product.json or --synthetic FAMILY:N");
  Product p = synthetic.empty() ? loadProduct(path) : syntheticProduct(synthetic, "--synthetic");
  printWarnings(p);
  return p;
}

void printWarnings(const Product& p) {
  constexpr std::size_t kShown = 8;
  for (std::size_t k = 0; k < p.warnings.size() && k < kShown; ++k)
    std::cerr << "asmplan: warning: " << p.warnings[k] << "\n";
  if (p.warnings.size() > kShown)
    std::cerr << "asmplan: warning: and " << p.warnings.size() - kShown << " more meshes like these\n";
}

std::unique_ptr<ProductAnalysis> ProductArgument::load() const {
  return std::make_unique<ProductAnalysis>(loadProductOnly(), threadCount(), commandCache());
}

}  // namespace asmplan::app
