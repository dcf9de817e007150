// The PRODUCT argument shared by the commands: a product folder, its
// product.json, or --synthetic FAMILY:N.
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "core/graph/ProductAnalysis.hpp"

namespace asmplan::app {

struct ProductArgument {
  std::string path;
  std::string synthetic;

  void addTo(CLI::App* sub);
  // Loads and analyses the product; throws InputError on bad input.
  std::unique_ptr<ProductAnalysis> load() const;
  // Loads the product alone (no blocking computed). Both print the
  // product's warnings on standard error.
  Product loadProductOnly() const;
};

// "asmplan: warning: ..." for each of the product's warnings, at most eight
// (then how many more).
void printWarnings(const Product& p);

}  // namespace asmplan::app
