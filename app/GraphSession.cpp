#include "app/BuildMessage.hpp"
#include "app/GraphSession.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "app/ExitCodes.hpp"
#include "app/NumberCheck.hpp"
#include "app/ProgressLine.hpp"
#include "core/support/ByteSize.hpp"
#include "core/search/GreedyDisassembly.hpp"
#include "core/search/NoPlanReason.hpp"
#include "core/support/MemoryBudget.hpp"
#include "core/support/Remedy.hpp"

namespace asmplan::app {

namespace {

// Above this bound of its nodes a build says up front that it may be long.
constexpr double kLargeBuildNodes = 1e6;

}  // namespace

void GraphSession::addTo(CLI::App* sub) {
  product.addTo(sub);
  checkNumber(sub->add_option("--max-arity", maxArity, "largest number of children of a hyperarc (2: binary)")
                  ->capture_default_str(),
              2, 8, true, "K");
  // The limits, shared by every command that builds the graph: one group,
  // after the command's own options in its help.
  const std::string limitGroup = "Limits of the graph build";
  checkNumber(sub->add_option("--max-nodes", limits.maxNodes, "stop when the graph has more nodes than this")
                  ->capture_default_str()
                  ->group(limitGroup),
              1, 4e9, true, "N");
  checkNumber(sub->add_option("--max-hyperarcs", limits.maxHyperarcs, "stop when the graph has more hyperarcs than this")
                  ->capture_default_str()
                  ->group(limitGroup),
              1, 4e9, true, "N");
  checkNumber(sub->add_option("--max-splits", limits.maxRootSplits,
                              "refuse at once when the whole product has more candidate splits than this (estimated)")
                  ->capture_default_str()
                  ->group(limitGroup),
              1, HUGE_VAL, false, "N");
  limits.maxBytes = defaultMemoryBudget();
  sub->add_option("--max-memory", memoryBytes, "the memory the AND/OR graph may take")
      ->transform(byteSizeOption())
      ->option_text("BYTES (as 8G or 512M, 1M to 1P; default 3/4 of this machine's, " + byteSizeText(limits.maxBytes) +
                    ")")
      ->group(limitGroup);
  checkNumber(sub->add_option("--time-limit", timeLimit,
                              "stop building the AND/OR graph after this many seconds and report how far it got")
                  ->group(limitGroup),
              0.001, 1e7, false, "SECONDS");
}

int GraphSession::build() {
  analysis = product.load();
  BuildOptions options = limits;
  options.maxArity = maxArity;
  if (memoryBytes > 0) options.maxBytes = static_cast<double>(memoryBytes);
  deadline = Deadline::in(timeLimit);
  options.deadline = deadline;
  ProgressLine line("building the AND/OR graph");
  options.progress = [&line](std::uint64_t expanded, std::uint64_t found, std::uint64_t arcs) {
    line.update(std::to_string(expanded) + " of " + std::to_string(found) + " nodes expanded, " +
                std::to_string(arcs) + " hyperarcs");
  };
  // A build that may be long says so before it starts: its bound, and how
  // to bound it in turn (the progress follows, on a terminal or every 30 s).
  options.started = [this](const SplitEstimate& e) {
    if (e.nodes < kLargeBuildNodes) return;
    std::ostringstream m;
    m.precision(2);
    m << "asmplan: " << analysis->product().name << ": a large build ahead: up to about " << e.nodes
      << " subassemblies (an upper bound from the liaison graph"
      << (analysis->product().hasGeometry ? ": geometry rules many out" : "") << ") and " << e.splits
      << " candidate splits of " << (e.level.empty() ? "the whole product" : "the subassembly \"" + e.level + "\"")
      << "; if it runs long, --time-limit SECONDS bounds it and Ctrl-C stops it\n";
    std::cerr << m.str();
  };
  built = analysis->buildGraph(options);
  const std::string& name = analysis->product().name;
  // A synthetic family has no product.json to cluster: only its size to
  // change; a clustered product has its declarations to refine.
  const Product& prod = analysis->product();
  const bool clustered = !prod.subassemblies.empty() || !prod.interchangeable.empty();
  const std::string clusterHint =
      !product.synthetic.empty() ? ": choose a smaller N"
      : clustered ? ". Declare smaller subassemblies inside that level (\"subassemblies\" in product.json): fewer units "
                    "per level plan faster"
                  : ". Plan it in subassemblies: asmplan cluster PRODUCT --write declares subassemblies and groups of "
                    "interchangeable parts in product.json; or check its liaisons (asmplan blocking, the "
                    "\"detected\" notes of an import)";
  if (built.status == BuildStatus::LimitReached && built.splitsEstimated > 0) {
    // Too large to build flat: if taking it apart greedily gets stuck,
    // that is where to look before clustering.
    if (!clustered && prod.hasGeometry) {
      const GreedyDisassembly greedy = greedyDisassembly(*analysis);
      if (greedy.outcome != GreedyDisassembly::Apart && greedy.stuck.any()) {
        std::cerr << "asmplan: " << name << ": " << buildMessage(built) << ". Before clustering, look at "
                  << prod.partSetName(greedy.stuck) << ": "
                  << (greedy.outcome == GreedyDisassembly::Stuck
                          ? "every order of taking off what can leave, one part or group at a time, ends at a set "
                            "that no split separates; the first is these "
                          : "taking off what can leave, one part or group at a time, first stops at these ")
                  << greedy.stuck.count() << " parts: " << greedy.why
                  << (greedy.outcome == GreedyDisassembly::Stuck ? "" : " (other orders were not all tried)")
                  << " (" << remedyMeans(Remedy::ExplainSplit) << " shows why a split is blocked)"
                  << (greedy.outcome == GreedyDisassembly::Stuck
                          ? ". Clusters only remove splits: they cannot separate it either; --max-splits raises the "
                            "limit, to build the whole graph and be sure"
                          : clusterHint + "; --max-splits raises the limit")
                  << "\n";
        return kBadInput;
      }
    }
    std::cerr << "asmplan: " << name << ": " << buildMessage(built) << clusterHint << "; --max-splits raises the limit\n";
    return kBadInput;
  }
  if (built.status == BuildStatus::LimitReached && built.hyperarcsEstimated > 0) {
    std::cerr << "asmplan: " << name << ": " << buildMessage(built) << clusterHint
              << "; or raise --max-hyperarcs or --max-memory\n";
    return kBadInput;
  }
  if (built.status == BuildStatus::LimitReached && built.nodesEstimated > 0) {
    std::cerr << "asmplan: " << name << ": " << buildMessage(built) << clusterHint
              << "; or raise --max-nodes or --max-memory\n";
    return kBadInput;
  }
  const std::string reached = std::to_string(built.nodesFound) + " nodes found (" +
                              std::to_string(built.nodesExpanded) + " of them expanded) and " +
                              std::to_string(built.hyperarcsMade) + " hyperarcs";
  if (built.status == BuildStatus::LimitReached) {
    std::cerr << "asmplan: " << name << ": " << buildMessage(built) << " (partial: " << reached
              << "; raise --max-nodes, --max-hyperarcs or --max-memory if memory allows)\n";
    return kBadInput;
  }
  if (built.status == BuildStatus::TimeLimit) {
    std::cerr << "asmplan: " << name << ": " << buildMessage(built) << " while building the AND/OR graph (partial: "
              << reached << "; no count or plan comes from a part of the graph). Raise --time-limit"
              << (product.synthetic.empty() ? ", or plan it in subassemblies (asmplan cluster PRODUCT --write)" : "")
              << "\n";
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
