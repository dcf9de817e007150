#include "core/io/ImportedFolder.hpp"

#include <unistd.h>

#include <cctype>
#include <map>
#include <vector>

#include "core/io/ProductLoader.hpp"
#include "core/mesh/MeshWriter.hpp"
#include "core/support/AtomicFile.hpp"
#include "core/support/InputError.hpp"
#include "core/support/TemporaryOutput.hpp"

namespace asmplan {

namespace fs = std::filesystem;

namespace {

void stage(const ImportedProduct& imp, const fs::path& out, const fs::path& parent) {
  fs::create_directories(parent);
  fs::remove_all(parent / (out.filename().string() + ".partial-" + std::to_string(::getpid())));
  TemporaryOutput staged(parent / (out.filename().string() + ".partial-" + std::to_string(::getpid())));
  const fs::path& tmp = staged.path();
  fs::create_directories(tmp / "meshes");
  std::vector<std::string> paths;
  std::map<std::string, int> used;
  for (std::size_t i = 0; i < imp.meshFiles.size(); ++i) {
    if (imp.meshFiles[i].empty()) {  // a part of one multi-mesh file: its own STL
      std::string file = imp.product.parts[i].name;
      for (char& ch : file)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.') ch = '_';
      file += ".stl";
      if (used[file]++) file = file.substr(0, file.size() - 4) + "_" + std::to_string(i) + ".stl";
      writeStl(*imp.product.parts[i].mesh, (tmp / "meshes" / file).string());
      paths.push_back("meshes/" + file);
      continue;
    }
    const fs::path src(imp.meshFiles[i]);
    std::string file = src.filename().string();
    if (used[file]++) file = src.stem().string() + "_" + std::to_string(i) + src.extension().string();
    fs::copy_file(src, tmp / "meshes" / file);
    paths.push_back("meshes/" + file);
  }
  writeFileAtomically((tmp / "product.json").string(), [&](std::ostream& os) { os << importedProductJson(imp, paths); });
  (void)loadProduct(tmp.string());  // what we wrote reads back
  staged.commit([&] {  // never cut in two by Ctrl-C: the old product goes once the new one is in place
    if (fs::exists(out)) {
      const fs::path old = parent / (out.filename().string() + ".old-" + std::to_string(::getpid()));
      fs::rename(out, old);
      fs::rename(tmp, out);
      fs::remove_all(old);
    } else {
      fs::rename(tmp, out);
    }
  });
}

}  // namespace

void writeImportedProduct(const ImportedProduct& imported, const fs::path& out, const std::string& source,
                          const std::string& place) {
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  try {
    stage(imported, out, parent);
  } catch (const fs::filesystem_error& e) {  // named as the caller names `out`, not by the staging folder
    throw InputError(source, place, "cannot write the product: " + e.code().message());
  } catch (const InputError& e) {
    throw InputError(source, place, "cannot write the product: " + e.reason());
  }
}

}  // namespace asmplan
