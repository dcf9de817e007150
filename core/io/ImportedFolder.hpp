// An imported product (core/io/ProductImport.hpp) written as a product
// folder: product.json and meshes/ (each source mesh file copied, each part
// of one multi-mesh file as an STL file of its own). Everything goes into
// a temporary folder beside `out`, is checked by loading it back, then
// renamed into place, replacing a folder already there: never a half-written
// product, even when interrupted.
#pragma once

#include <filesystem>
#include <string>

#include "core/io/ProductImport.hpp"

namespace asmplan {

// Throws InputError(source, place, "cannot write the product: ...") when the
// folder cannot be written: `source` and `place` say how the caller named
// `out` (the command line: its --out).
void writeImportedProduct(const ImportedProduct& imported, const std::filesystem::path& out, const std::string& source,
                          const std::string& place);

}  // namespace asmplan
