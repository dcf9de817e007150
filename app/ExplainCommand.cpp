// asmplan explain PRODUCT --split "A|B" [--json]: why a split is feasible or not.
#include <iostream>


#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/ProductArgument.hpp"
#include "core/io/ExplanationJson.hpp"
#include "core/feasibility/Interference.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/graph/SplitExplanation.hpp"

namespace asmplan::app {

namespace {

struct ExplainOptions {
  ProductArgument product;
  std::string split;
  bool json = false;
};

std::string sideState(const Product& p, const PartSet& s, bool connected, const std::string& unstable) {
  std::string m = p.partSetName(s) + ": ";
  if (!connected) return m + "NOT connected through its own liaisons";
  if (!unstable.empty()) return m + "connected, but " + unstable;
  return m + (p.hasGravity ? "connected, and stands under gravity" : "connected and stable");
}

void printText(const ProductAnalysis& a, const SplitExplanation& e) {
  const Product& p = a.product();
  const DirectionSet& dirs = a.directions();
  std::cout << "split " << p.partSetName(e.first) << " | " << p.partSetName(e.second) << " of " << p.name << "\n";
  std::cout << "  " << sideState(p, e.first, e.firstConnected, e.firstUnstable) << "\n";
  std::cout << "  " << sideState(p, e.second, e.secondConnected, e.secondUnstable) << "\n";
  for (auto [i, j] : e.overlaps) std::cout << "  " << overlapAdvice(p, i, j) << "\n";
  if (!e.geometric) {
    std::cout << "  no geometry (synthetic family): every split is feasible\n";
  } else {
    int freeCount = 0;
    for (const auto& v : e.directions) {
      std::cout << "  " << p.partSetName(e.first) << " along " << dirs.names[v.direction] << ": ";
      if (v.free) {
        std::cout << "free\n";
        ++freeCount;
        continue;
      }
      std::cout << "blocked:";
      for (std::size_t k = 0; k < v.blocks.size(); ++k)
        std::cout << (k ? "," : "") << " " << p.parts[v.blocks[k].first].name << " by "
                  << p.parts[v.blocks[k].second].name;
      std::cout << "\n";
    }
    if (freeCount == 0) {
      std::cout << "  the two sides cannot be separated along any of the " << dirs.size() << " candidate directions\n";
    } else {
      std::cout << "  " << p.partSetName(e.first) << " can leave along:";
      for (const auto& v : e.directions)
        if (v.free) std::cout << " " << dirs.names[v.direction];
      std::cout << " (or " << p.partSetName(e.second) << " along the opposite)\n";
    }
  }
  if (e.override)
    std::cout << "  the model " << (e.override->feasible ? "allows" : "forbids") << " this split: " << e.override->reason
              << "\n";
  std::cout << "verdict: " << (e.feasible ? "feasible" : "infeasible") << "\n";
}

}  // namespace

Command addExplainCommand(CLI::App& app) {
  auto opts = std::make_shared<ExplainOptions>();
  CLI::App* sub = app.add_subcommand("explain", "say why a split is feasible or which part blocks which");
  opts->product.addTo(sub);
  sub->add_option("--split", opts->split, "the split, as A|B with parts joined by + (e.g. \"stick|cap+receptacle\")")
      ->required();
  sub->add_flag("--json", opts->json, "print the explanation as JSON");
  return {sub, [opts]() -> int {
            const auto analysis = opts->product.load();
            const auto [a, b] = parseSplit(analysis->product(), opts->split, "--split", "\"" + opts->split + "\"");
            const SplitExplanation e = explainSplit(*analysis, a, b);
            if (opts->json) std::cout << explanationJson(*analysis, e).dump(2) << "\n";
            else printText(*analysis, e);
            return kOk;
          }};
}

}  // namespace asmplan::app
