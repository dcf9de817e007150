#include "core/batch/BatchList.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <system_error>

#include "core/support/FileKinds.hpp"
#include "core/support/InputError.hpp"

namespace asmplan {

namespace fs = std::filesystem;

namespace {

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

bool isFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool holdsMeshFiles(const fs::path& folder) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (isMeshFileName(it->path()) && isFile(it->path())) return true;
  return false;
}

// The path without a trailing separator ("a/b/" is "a/b").
fs::path trimmed(const fs::path& p) {
  fs::path n = p.lexically_normal();
  if (n.has_filename() || !n.has_parent_path()) return n;
  return n.parent_path();
}

// A folder's name for its outputs; a folder named "meshes" is named after
// the one above it, as asmplan import names its product.
std::string folderName(const fs::path& folder) {
  fs::path f = trimmed(folder);
  if (f.filename() == "meshes" && f.has_parent_path()) f = f.parent_path();
  std::string name = f.filename().string();
  if (name.empty() || name == "." || name == "..") {
    std::error_code ec;
    name = trimmed(fs::absolute(folder, ec)).filename().string();
  }
  return name;
}

BatchEntry entry(const fs::path& listed, BatchEntry::Kind kind, const fs::path& source, std::string name) {
  return BatchEntry{std::move(name), listed, kind, source};
}

}  // namespace

std::optional<BatchEntry> batchEntry(const fs::path& path) {
  using Kind = BatchEntry::Kind;
  const fs::path p = trimmed(path);
  if (isFile(p)) {
    const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    if (p.filename() == "product.json") return entry(p, Kind::Product, folder, folderName(folder));
    if (p.filename() == "manifest.json") return entry(p, Kind::Meshes, p, folderName(folder));
    if (isMeshFileName(p) || isCadFileName(p)) return entry(p, Kind::Meshes, p, p.stem().string());
    return std::nullopt;
  }
  if (!isFolder(p)) return std::nullopt;
  if (isFile(p / "product.json")) return entry(p, Kind::Product, p, folderName(p));
  if (isFile(p / "manifest.json")) return entry(p, Kind::Meshes, p / "manifest.json", folderName(p));
  if (holdsMeshFiles(p)) return entry(p, Kind::Meshes, p, folderName(p));
  if (isFolder(p / "meshes") && holdsMeshFiles(p / "meshes")) return entry(p, Kind::Meshes, p / "meshes", folderName(p));
  return std::nullopt;
}

namespace {

constexpr const char* kWhatIsAProduct =
    "a product folder (with a product.json) or meshes to import (a folder with a manifest.json, with mesh files or "
    "with a meshes/ folder of them; a mesh, STEP or IGES file)";

void readListFile(const fs::path& file, std::vector<BatchEntry>& out) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "", "cannot be read");
  const fs::path base = file.parent_path();
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto last = line.find_last_not_of(" \t\r");
    const fs::path listed = line.substr(first, last - first + 1);
    const fs::path path = listed.is_absolute() ? listed : base / listed;
    const std::string place = "line " + std::to_string(number);
    std::error_code ec;
    if (!fs::exists(path, ec))
      throw InputError(file.string(), place, path.string() + " does not exist");
    auto e = batchEntry(path);
    if (!e) throw InputError(file.string(), place, path.string() + " is not " + kWhatIsAProduct);
    out.push_back(std::move(*e));
  }
  if (in.bad()) throw InputError(file.string(), "", "cannot be read");
}

void readFolderOfProducts(const fs::path& folder, BatchList& list) {
  std::vector<fs::path> subs;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (isFolder(it->path())) subs.push_back(it->path());
  if (ec) throw InputError(folder.string(), "", "cannot be read: " + ec.message());
  std::sort(subs.begin(), subs.end());
  std::size_t found = 0;
  for (const auto& s : subs) {
    if (auto e = batchEntry(s)) {
      list.entries.push_back(std::move(*e));
      ++found;
    } else {
      list.ignored.push_back(s);
    }
  }
  if (found == 0)
    throw InputError(folder.string(), "",
                     std::string("is not a product, and none of its folders is one: a list is a text file of paths, ") +
                         kWhatIsAProduct + ", or a folder of them");
}

}  // namespace

BatchList readBatchList(const std::vector<std::string>& arguments) {
  BatchList list;
  for (const auto& a : arguments) {
    const fs::path p = a;
    std::error_code ec;
    if (!fs::exists(p, ec)) throw InputError(a, "", "does not exist");
    if (auto e = batchEntry(p))
      list.entries.push_back(std::move(*e));
    else if (isFolder(p))
      readFolderOfProducts(p, list);
    else
      readListFile(p, list.entries);
  }
  std::map<std::string, const BatchEntry*> byName;
  for (const auto& e : list.entries) {
    const auto [it, fresh] = byName.emplace(e.name, &e);
    if (!fresh)
      throw InputError(e.listed.string(), "",
                       "has the name of " + it->second->listed.string() + " (" + e.name +
                           "): a batch names each product's outputs after its folder; rename one of them");
  }
  return list;
}

std::vector<BatchEntry> batchShare(const std::vector<BatchEntry>& entries, std::size_t k, std::size_t n) {
  std::vector<BatchEntry> out;
  for (std::size_t i = k - 1; i < entries.size(); i += n) out.push_back(entries[i]);
  return out;
}

}  // namespace asmplan
