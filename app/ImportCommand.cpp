// asmplan import MESHES --out DIR: a product folder from a CAD export (a
// folder of meshes, one part per file, or a manifest listing them), with the
// liaisons found from contacts and marked as guesses (core/io/ProductImport.hpp).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>

#include "app/BuildMessage.hpp"
#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/NumberCheck.hpp"
#include "app/ProductArgument.hpp"
#include "app/ThreadCount.hpp"
#include "core/support/FileKinds.hpp"
#include "core/support/InputError.hpp"
#include "core/search/GreedyDisassembly.hpp"
#include "core/search/NoPlanReason.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ImportedFolder.hpp"
#include "core/io/ProductImport.hpp"

namespace asmplan::app {

namespace fs = std::filesystem;

namespace {

struct ImportCliOptions {
  std::string source, out, name, units;
  double tolerance = 0;
  bool replace = false, flatten = false, noStability = false, noCheck = false;
};

// The question a user asks next: does it plan? The product as written is
// planned flat, within the default limits and a minute; a product too large
// for that is left to asmplan cluster. kNoPlan when no plan exists.
int checkPlans(const ImportedProduct& imp, const fs::path& out) {
  const ProductAnalysis& analysis = *imp.analysis;
  const Product& p = analysis.product();
  BuildOptions o;
  o.maxBytes = 4.0 * (1ull << 30);
  o.deadline = Deadline::in(60);
  const BuildResult built = analysis.buildGraph(o);
  const std::string dir = out.string();
  if (built.status == BuildStatus::LimitReached || built.status == BuildStatus::TimeLimit) {
    // Too large to plan flat here: whether it comes apart at all says if
    // clusters can help.
    const GreedyDisassembly greedy = greedyDisassembly(analysis);
    std::cout << "  check: not planned here: " << buildMessage(built)
              << (built.status == BuildStatus::TimeLimit ? " while building the AND/OR graph" : "");
    if (greedy.outcome == GreedyDisassembly::Apart)
      std::cout << "; it does come apart (a plan exists): asmplan cluster " << dir << " proposes subassemblies that plan\n";
    else if (greedy.stuck.any())
      std::cout << "; and taking off what can leave, one part or group at a time, "
                << (greedy.outcome == GreedyDisassembly::Stuck ? "always ends at a set no split separates, first "
                                                               : "first stops at ")
                << p.partSetName(greedy.stuck) << ": " << greedy.why << "\n";
    else
      std::cout << "; asmplan cluster " << dir << " proposes subassemblies that plan\n";
    return kOk;
  }
  if (built.status != BuildStatus::Complete) {
    std::cout << "  check: no plan: " << noPlanReason(p, built) << "\n";
    return kNoPlan;
  }
  const PlanResult r = bestAssemblyPlans(built.graph, p, PlanOptions{});
  if (r.status != PlanStatus::Solved) {
    std::cout << "  check: no plan: " << r.reason << "\n";
    return kNoPlan;
  }
  std::cout << "  check: it plans, best plan cost " << r.cost << " (asmplan plan " << dir << ")\n";
  return kOk;
}

}  // namespace

Command addImportCommand(CLI::App& app, const FullModuleServices& full) {
  auto opts = std::make_shared<ImportCliOptions>();
  CLI::App* sub = app.add_subcommand("import", "make a product folder from meshes, with liaisons found from contacts");
  sub->add_option("MESHES", opts->source,
                  "a folder of meshes (one part per file), a manifest.json, one multi-mesh file or a STEP or IGES file")
      ->required();
  sub->add_option("-o,--out", opts->out, "the product folder to create (it must not exist)")->required();
  sub->add_option("--name", opts->name, "the product's name (default: the folder's)");
  checkPositive(sub->add_option("--tolerance", opts->tolerance,
                                "surfaces closer than this touch, in the meshes' unit (default: 0.1 mm, or 1e-4 of "
                                "the product's size)"),
                "DISTANCE");
  sub->add_option("--units", opts->units, "the meshes' unit: mm, cm, m or in (default: the manifest's, else mm)")
      ->check(CLI::IsMember({"mm", "cm", "m", "in"}));
  sub->add_flag("--replace", opts->replace, "replace --out if it is a product folder (it holds a product.json)");
  sub->add_flag("--no-stability", opts->noStability, "propose no gravity direction and base (every connected subassembly stands)");
  sub->add_flag("--no-check", opts->noCheck, "do not plan the product once it is written (the check takes up to a minute)");
  sub->add_flag("--flatten", opts->flatten, "a STEP or IGES file's subassemblies are not declared (every part planned at one level)");
  return {sub, [opts, readCad = full.readCad]() -> int {
            const fs::path out(opts->out);
            if (fs::exists(out) && !opts->replace)
              throw InputError(opts->out, "--out", "already exists: give a new folder, or --replace (nothing was changed)");
            if (fs::exists(out) && !fs::exists(out / "product.json"))
              throw InputError(opts->out, "--out", "is not a product folder (no product.json): not replaced");
            const auto start = std::chrono::steady_clock::now();
            ImportOptions o;
            o.name = opts->name;
            o.tolerance = opts->tolerance;
            o.units = opts->units;
            o.unitsName = "--units";
            o.flatten = opts->flatten;
            o.stability = !opts->noStability;
            o.analyse = !opts->noCheck;
            o.threads = threadCount();
            o.readCad = readCad;
            const ImportedProduct imp = importProduct(opts->source, o);
            printWarnings(imp.product);
            writeImportedProduct(imp, out, opts->out, "--out");
            const Product& p = imp.product;
            std::map<std::string, int> kinds;
            for (const auto& c : imp.contacts) ++kinds[contactKindName(c.kind)];
            std::cout << "imported " << p.name << ": " << p.partCount() << " parts, " << p.liaisons.size()
                      << " liaisons found from contacts (tolerance " << p.contactTolerance << " " << p.units << ")\n";
            std::cout << "  contacts:";
            for (const auto& [k, n] : kinds) std::cout << " " << n << " " << k;
            std::cout << "\n";
            int fits = 0;
            for (const auto& l : p.liaisons) fits += l.hasFit ? 1 : 0;
            if (fits > 0)
              std::cout << "  " << fits << (fits == 1 ? " fit" : " fits")
                        << " (threads or press fits modelled as interpenetrating solids): free along their axes\n";
            if (!imp.fasteners.empty()) {
              std::cout << "  fasteners (screwed):";
              for (int f : imp.fasteners) std::cout << " " << p.parts[static_cast<std::size_t>(f)].name;
              std::cout << "\n";
            }
            for (const std::string& o : imp.overlaps) std::cout << "  " << o << "\n";
            if (!p.subassemblies.empty() || !p.interchangeable.empty())
              std::cout << "  from the CAD file: " << p.subassemblies.size()
                        << (p.subassemblies.size() == 1 ? " declared subassembly, " : " declared subassemblies, ")
                        << p.interchangeable.size()
                        << (p.interchangeable.size() == 1 ? " group" : " groups") << " of interchangeable parts\n";
            for (const std::string& l : imp.leftOut) std::cout << "  left out: " << l << "\n";
            if (!imp.stabilityEvidence.empty()) std::cout << "  stability: " << imp.stabilityEvidence << "\n";
            if (imp.components.size() > 1) {
              std::cout << "  the contact graph is not connected: " << imp.components.size() << " components\n";
              for (const auto& comp : imp.components) {
                std::cout << "   ";
                for (int i : comp) std::cout << " " << p.parts[static_cast<std::size_t>(i)].name;
                std::cout << "\n";
              }
              double join = 0;
              std::cout << "  the closest parts between them:\n";
              for (const ComponentGap& g : imp.gaps) {
                std::cout << "    " << p.parts[static_cast<std::size_t>(g.a)].name << " and " << p.parts[static_cast<std::size_t>(g.b)].name
                          << ", " << g.distance << " " << p.units << " apart\n";
                join = std::max(join, g.distance);
              }
              std::cout << "  no plan can join them: import again with --tolerance " << join * 1.01 + 1e-9
                        << " (it joins every component), or add the liaisons to product.json by hand\n";
            }
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::cout << "wrote " << (out / "product.json").string() << " in " << s
                      << " s; every liaison is a guess from the geometry (\"detected\"): review them\n";
            if (opts->noCheck || imp.components.size() > 1) return imp.components.size() > 1 ? kNoPlan : kOk;
            return checkPlans(imp, out);
          },
          [opts, cad = bool(full.readCad)] {
            return !cad && isCadFileName(opts->source) && !fs::is_directory(opts->source);
          }};
}

}  // namespace asmplan::app
