// Loads and validates a product.json (format in docs/product-format.md).
#pragma once

#include <string>

#include "core/model/Product.hpp"

namespace asmplan {

struct LoadOptions {
  bool loadMeshes = true;  // false: skip mesh files (their paths are still checked for syntax)
};

// `path` is a product folder or its product.json. Every problem is thrown as
// InputError("FILE", "JSON-PATH", "what is wrong").
Product loadProduct(const std::string& path, const LoadOptions& options = {});

// The default operation table of concepts §4: screw 4, insert 2, place 1.
std::vector<Operation> defaultOperations();

}  // namespace asmplan
