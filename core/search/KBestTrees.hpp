// The k cheapest trees below a node, in cost order, from exact node costs:
// lazy k-best enumeration over a hypergraph (Huang and Chiang, "Better
// k-best parsing", 2005, algorithm 3). Each node keeps its trees found so
// far and a heap of candidates: a hyperarc with one rank per child.
#pragma once

#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/search/PlanCosts.hpp"

namespace asmplan {

struct RankedTree {
  Cost cost = 0;
  std::vector<std::uint32_t> hyperarcs;
};

// nodeCost: exact costs of every node (exhaustiveCosts). Ties come in a
// fixed order (hyperarc id, then child ranks), so the output is deterministic.
std::vector<RankedTree> kBestTrees(const AndOrGraph& g, const ArcCosts& arcCost, const std::vector<char>& goal,
                                   const std::vector<Cost>& nodeCost, std::size_t root, std::size_t k);

}  // namespace asmplan
