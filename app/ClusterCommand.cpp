// asmplan cluster PRODUCT [--max-units N] [--write] [--json]: proposes the
// hierarchy that lets a large product be planned (core/search/ClusterProposal):
// groups of interchangeable parts and nested subassemblies, with the
// candidate splits the planner would face before and after. --write puts the
// proposal into product.json (replacing its "subassemblies" and
// "interchangeable"), keeping everything else as it was.
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/Command.hpp"
#include "app/CommandCache.hpp"
#include "app/ThreadCount.hpp"
#include "app/ExitCodes.hpp"
#include "app/NumberCheck.hpp"
#include "app/ProductArgument.hpp"
#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/support/AtomicFile.hpp"
#include "core/search/ClusterProposal.hpp"
#include "core/model/Hierarchy.hpp"
#include "core/support/InputError.hpp"
#include "core/support/JsonReader.hpp"

namespace asmplan::app {

namespace {

struct ClusterCommandOptions {
  ProductArgument product;
  int maxUnits = 14;
  bool write = false;
  bool json = false;
};

std::string splitsText(double s) {
  if (s > 1e18) return "more than 1e18";
  std::ostringstream o;
  o.precision(2);
  o << s;
  return o.str();
}

nlohmann::ordered_json entries(const Product& p, const std::vector<ProposedSet>& sets) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& s : sets) {
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    s.set.parts.forEach([&](int i) { names.push_back(p.parts[static_cast<std::size_t>(i)].name); });
    a.push_back({{"name", s.set.name}, {"parts", names}, {"detected", {{"guess", s.evidence}, {"review", true}}}});
  }
  return a;
}

}  // namespace

Command addClusterCommand(CLI::App& app) {
  auto opts = std::make_shared<ClusterCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "cluster", "propose subassemblies and interchangeable parts that make a large product plannable");
  opts->product.addTo(sub);
  checkNumber(sub->add_option("--max-units", opts->maxUnits, "most units (parts, groups, subassemblies) planned together")
                  ->capture_default_str(),
              3, 24, true, "N");
  sub->add_flag("--write", opts->write, "write the proposal into product.json (replacing its own)");
  sub->add_flag("--json", opts->json, "print the proposal as JSON");
  return {sub, [opts]() -> int {
            Product p = opts->product.loadProductOnly();
            const std::string where = opts->product.synthetic.empty() ? p.sourceFile : "--synthetic";
            if (!p.hasGeometry) throw InputError(where, "", "this product has no geometry: clusters come from the blocking relation");
            if (opts->write && !opts->product.synthetic.empty())
              throw InputError("--write", "", "a synthetic product has no product.json to write");
            p.subassemblies.clear();
            p.interchangeable.clear();
            const double before = estimateCandidateSplits(p).splits;
            const ProductAnalysis analysis(p, threadCount(), commandCache());
            ClusterOptions co;
            co.maxUnits = opts->maxUnits;
            const ClusterProposal proposal = proposeClusters(analysis, co);
            for (const auto& s : proposal.subassemblies) p.subassemblies.push_back(s.set);
            for (const auto& g : proposal.interchangeable) p.interchangeable.push_back(g.set);
            const Hierarchy hierarchy(p);  // the proposal is valid by construction; this checks it
            const SplitEstimate after = estimateCandidateSplits(p);

            nlohmann::ordered_json j;
            j["product"] = p.name;
            j["parts"] = p.partCount();
            j["max_units"] = opts->maxUnits;
            j["splits_estimated_flat"] = before;
            j["splits_estimated"] = after.splits;
            j["interchangeable"] = entries(p, proposal.interchangeable);
            j["subassemblies"] = entries(p, proposal.subassemblies);
            j["unresolved"] = proposal.unresolved;
            j["rejected"] = proposal.rejected;
            j["plans"] = proposal.plans;
            if (proposal.plans) j["best_cost"] = proposal.cost;
            if (opts->json) {
              std::cout << j.dump(2) << "\n";
            } else {
              std::cout << "clusters for " << p.name << " (" << p.partCount() << " parts, at most " << opts->maxUnits
                        << " units planned together):\n";
              std::cout << "  interchangeable parts: " << proposal.interchangeable.size() << " groups\n";
              for (const auto& g : proposal.interchangeable)
                std::cout << "    " << g.set.name << ": " << g.evidence << "\n";
              std::cout << "  subassemblies: " << proposal.subassemblies.size() << "\n";
              for (const auto& s : proposal.subassemblies) std::cout << "    " << s.set.name << ": " << s.evidence << "\n";
              for (const auto& level : hierarchy.levels())
                std::cout << "  " << (level.name.empty() ? std::string("the whole product") : level.name) << " is planned over "
                          << level.units.size() << " units\n";
              for (std::size_t k = 0; k < proposal.rejected.size() && k < 8; ++k)
                std::cout << "  rejected: " << proposal.rejected[k] << "\n";
              if (proposal.rejected.size() > 8)
                std::cout << "  ... and " << proposal.rejected.size() - 8 << " more rejected (--json lists them all)\n";
              if (proposal.plans)
                std::cout << "  with " << (proposal.subassemblies.empty() && proposal.interchangeable.empty() ? "no clusters" : "these clusters")
                          << " the product plans: best plan cost " << proposal.cost << "\n";
              for (const auto& u : proposal.unresolved) std::cout << "  no plan: " << u << "\n";
              std::cout << "  candidate splits (estimated): " << splitsText(before) << " flat, "
                        << splitsText(after.splits) << " with these clusters (largest level"
                        << (after.level.empty() ? std::string("") : ": " + after.level) << ")\n";
            }
            if (opts->write) {
              nlohmann::ordered_json doc = nlohmann::ordered_json::parse(std::ifstream(p.sourceFile));
              doc.erase("subassemblies");
              doc.erase("interchangeable");
              if (!proposal.subassemblies.empty()) doc["subassemblies"] = j["subassemblies"];
              if (!proposal.interchangeable.empty()) doc["interchangeable"] = j["interchangeable"];
              writeFileAtomically(p.sourceFile, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
              if (!opts->json)
                std::cout << "wrote the proposal into " << p.sourceFile
                          << " (entries marked \"detected\": review them)\n";
            } else if (!opts->json && (!proposal.subassemblies.empty() || !proposal.interchangeable.empty())) {
              std::cout << "to use it: asmplan cluster " << opts->product.path << " --write\n";
            }
            return kOk;
          }};
}

}  // namespace asmplan::app
