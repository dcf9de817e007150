// The questions asked of an AND/OR graph (concepts §5): the best assembly
// plan, the cheapest disassembly that releases parts, and the cheapest way
// to finish from a configuration after an execution error.
#pragma once

#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/counting/Counts.hpp"
#include "core/search/Plan.hpp"
#include "core/search/PlanCosts.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

struct PlanOptions {
  bool all = false;          // every optimal tree (ties), up to maxListed
  std::size_t k = 0;         // the k cheapest trees in cost order (0: just the best)
  std::size_t maxListed = 1000;
};

enum class PlanStatus { Solved, NoPlan };

struct PlanResult {
  PlanStatus status = PlanStatus::NoPlan;
  std::string reason;  // why, for NoPlan
  PlanDirection direction = PlanDirection::Assembly;
  Cost cost = 0;
  std::vector<Plan> plans;  // best first
  BigInt optimalTrees;      // with `all`: how many trees reach the optimum (0: not counted)
  bool listedAll = true;    // with `all`: false when maxListed cut the list
  std::string method;       // "ao*" or "exhaustive"
  std::size_t expanded = 0;  // nodes the search expanded
};

// Assembly from single parts: AO* with the liaison bound (exhaustive for --k).
PlanResult bestAssemblyPlans(const AndOrGraph& g, const Product& p, const PlanOptions& o);

// The cheapest disassembly from the whole product that frees every part of
// `release`: goal nodes are single parts and every subassembly holding none
// of them. Uses the product's disassembly weights.
PlanResult releasePlans(const AndOrGraph& g, const Product& p, const PartSet& release, const PlanOptions& o);

// The cheapest joins that complete the product from `blocks` (node ids of a
// configuration), found bottom-up: trees whose leaves are exactly the blocks.
PlanResult recoveryPlans(const AndOrGraph& g, const Product& p, const std::vector<std::uint32_t>& blocks,
                         const PlanOptions& o);

}  // namespace asmplan
