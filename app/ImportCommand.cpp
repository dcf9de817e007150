// asmplan import MESHES --out DIR: a product folder from a CAD export (a
// folder of meshes, one part per file, or a manifest listing them), with the
// liaisons found from contacts and marked as guesses (core/ProductImport.hpp).
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <unistd.h>

#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/ProductArgument.hpp"
#include "core/AtomicFile.hpp"
#include "core/InputError.hpp"
#include "core/MeshWriter.hpp"
#include "core/ProductImport.hpp"
#include "core/ProductLoader.hpp"
#include "core/TemporaryOutput.hpp"

namespace asmplan::app {

namespace fs = std::filesystem;

namespace {

struct ImportCliOptions {
  std::string source, out, name;
  double tolerance = 0;
  bool replace = false;
};

// Everything goes into a temporary folder beside `out`, checked by loading
// it back, then renamed into place: no half-written product.
void stage(const ImportedProduct& imp, const fs::path& out, const fs::path& parent) {
  fs::create_directories(parent);
  fs::remove_all(parent / (out.filename().string() + ".partial-" + std::to_string(::getpid())));
  TemporaryOutput staged(parent / (out.filename().string() + ".partial-" + std::to_string(::getpid())));
  const fs::path& tmp = staged.path();
  {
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
    writeFileAtomically((tmp / "product.json").string(),
                        [&](std::ostream& os) { os << importedProductJson(imp, paths); });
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
}

}  // namespace

Command addImportCommand(CLI::App& app) {
  auto opts = std::make_shared<ImportCliOptions>();
  CLI::App* sub = app.add_subcommand("import", "make a product folder from meshes, with liaisons found from contacts");
  sub->add_option("MESHES", opts->source, "a folder of meshes (one part per file), a manifest.json or one multi-mesh file")
      ->required();
  sub->add_option("--out", opts->out, "the product folder to create (it must not exist)")->required();
  sub->add_option("--name", opts->name, "the product's name (default: the folder's)");
  sub->add_option("--tolerance", opts->tolerance,
                  "surfaces closer than this touch, in the meshes' unit (default: 0.1 mm, or 1e-4 of the product's size)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--replace", opts->replace, "replace --out if it is a product folder (it holds a product.json)");
  return {sub, [opts]() -> int {
            const fs::path out(opts->out);
            if (fs::exists(out) && !opts->replace)
              throw InputError(opts->out, "--out", "already exists: give a new folder, or --replace (nothing was changed)");
            if (fs::exists(out) && !fs::exists(out / "product.json"))
              throw InputError(opts->out, "--out", "is not a product folder (no product.json): not replaced");
            const auto start = std::chrono::steady_clock::now();
            ImportOptions o;
            o.name = opts->name;
            o.tolerance = opts->tolerance;
            const ImportedProduct imp = importProduct(opts->source, o);
            printWarnings(imp.product);
            const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
            try {
              stage(imp, out, parent);
            } catch (const fs::filesystem_error& e) {  // named by --out, not by the staging folder
              throw InputError(opts->out, "--out", "cannot write the product: " + e.code().message());
            } catch (const InputError& e) {
              throw InputError(opts->out, "--out", "cannot write the product: " + e.reason());
            }
            const Product& p = imp.product;
            std::map<std::string, int> kinds;
            for (const auto& c : imp.contacts) ++kinds[contactKindName(c.kind)];
            std::cout << "imported " << p.name << ": " << p.partCount() << " parts, " << p.liaisons.size()
                      << " liaisons found from contacts (tolerance " << p.contactTolerance << " " << p.units << ")\n";
            std::cout << "  contacts:";
            for (const auto& [k, n] : kinds) std::cout << " " << n << " " << k;
            std::cout << "\n";
            if (!imp.fasteners.empty()) {
              std::cout << "  fasteners (screwed):";
              for (int f : imp.fasteners) std::cout << " " << p.parts[static_cast<std::size_t>(f)].name;
              std::cout << "\n";
            }
            if (imp.components.size() > 1) {
              std::cout << "  the contact graph is not connected: " << imp.components.size() << " components\n";
              for (const auto& comp : imp.components) {
                std::cout << "   ";
                for (int i : comp) std::cout << " " << p.parts[static_cast<std::size_t>(i)].name;
                std::cout << "\n";
              }
              std::cout << "  no plan can join them: add liaisons by hand, or raise --tolerance\n";
            }
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::cout << "wrote " << (out / "product.json").string() << " in " << s
                      << " s; every liaison is a guess from the geometry (\"detected\"): review them\n";
            return kOk;
          }};
}

}  // namespace asmplan::app
