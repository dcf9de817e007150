#include "app/GraphSession.hpp"

#include <iostream>

#include "app/ExitCodes.hpp"
#include "app/ProgressLine.hpp"
#include "core/NoPlanReason.hpp"

namespace asmplan::app {

void GraphSession::addTo(CLI::App* sub) {
  product.addTo(sub);
  sub->add_option("--max-arity", maxArity, "largest number of children of a hyperarc (2: binary; up to 8)")
      ->check(CLI::Range(2, 8));
  sub->add_option("--max-nodes", limits.maxNodes, "stop when the graph has more nodes than this")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{4'000'000'000}))
      ->capture_default_str();
  sub->add_option("--max-hyperarcs", limits.maxHyperarcs, "stop when the graph has more hyperarcs than this")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{4'000'000'000}))
      ->capture_default_str();
  sub->add_option("--max-splits", limits.maxRootSplits,
                  "refuse at once when the whole product has more candidate splits than this (estimated)")
      ->check(CLI::Range(1.0, 1e300))
      ->capture_default_str();
}

int GraphSession::build() {
  analysis = product.load();
  BuildOptions options = limits;
  options.maxArity = maxArity;
  ProgressLine line("building the AND/OR graph");
  if (line.enabled()) {
    options.progress = [&line](std::uint64_t expanded, std::uint64_t found, std::uint64_t arcs) {
      line.update(std::to_string(expanded) + " of " + std::to_string(found) + " nodes expanded, " +
                  std::to_string(arcs) + " hyperarcs");
    };
  }
  built = analysis->buildGraph(options);
  if (built.status == BuildStatus::LimitReached && built.splitsEstimated > 0) {
    std::cerr << "asmplan: " << analysis->product().name << ": " << built.message
              << ". Plan it in subassemblies: asmplan cluster PRODUCT --write declares subassemblies and groups of "
                 "interchangeable parts in product.json; or check its liaisons (asmplan blocking, the \"detected\" "
                 "notes of an import); --max-splits raises the limit\n";
    return kBadInput;
  }
  if (built.status == BuildStatus::LimitReached) {
    std::cerr << "asmplan: " << analysis->product().name << ": " << built.message
              << " (raise --max-nodes or --max-hyperarcs if memory allows: a hyperarc takes 16 bytes)\n";
    return kBadInput;
  }
  if (built.status != BuildStatus::Complete) {
    std::cerr << "asmplan: no assembly plan exists for " << analysis->product().name << ": "
              << noPlanReason(analysis->product(), built) << "\n";
    return kNoPlan;
  }
  return kOk;
}

int GraphSession::checkPlanExists(const GraphCounts& counts) const {
  if (!counts.trees.is_zero()) return kOk;
  std::cerr << "asmplan: no assembly plan exists for " << analysis->product().name << ": "
            << noPlanReason(analysis->product(), built) << "\n";
  return kNoPlan;
}

}  // namespace asmplan::app
