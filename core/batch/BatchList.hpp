// What `asmplan batch` runs over: products, each a product folder or meshes
// to import, named after its folder. The arguments are lists of them: a
// text file (one path a line, relative to the file; blank lines and lines
// starting with # are skipped), one product, or a folder of products (its
// sub-folders, in name order).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace asmplan {

struct BatchEntry {
  enum class Kind { Product, Meshes };
  std::string name;               // unique in a batch: its outputs are named after it
  std::filesystem::path listed;   // the folder or file as listed
  Kind kind = Kind::Product;
  std::filesystem::path source;   // the product folder, or what asmplan import reads
};

// `path` as one product: a folder with a product.json (or that file); a
// folder with a manifest.json (or that file), with mesh files, or with a
// meshes/ folder of them; one mesh, STEP or IGES file. nullopt otherwise.
std::optional<BatchEntry> batchEntry(const std::filesystem::path& path);

struct BatchList {
  std::vector<BatchEntry> entries;
  // Sub-folders of a folder of products that are neither (not an error).
  std::vector<std::filesystem::path> ignored;
};

// Throws InputError for a path that does not exist, a list line that is not
// a product, a folder without any, or two products of one name.
BatchList readBatchList(const std::vector<std::string>& arguments);

// The entries of share `k` of `n` (1 <= k <= n): every n-th from the k-th,
// so that products of a sorted list spread evenly over the shares.
std::vector<BatchEntry> batchShare(const std::vector<BatchEntry>& entries, std::size_t k, std::size_t n);

}  // namespace asmplan
