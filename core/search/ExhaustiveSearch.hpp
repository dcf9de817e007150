// The exhaustive bottom-up dynamic programme over the AND/OR graph: the
// exact cost of every node (the reference for AO*, and what k-best needs).
#pragma once

#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/search/PlanCosts.hpp"

namespace asmplan {

struct NodeCosts {
  std::vector<Cost> cost;    // per node; kNoCost when no tree reaches goal nodes
  std::size_t expanded = 0;  // non-goal nodes evaluated
};

// goal[v]: node v needs no further operation (cost 0).
NodeCosts exhaustiveCosts(const AndOrGraph& g, const ArcCosts& arcCost, const std::vector<char>& goal);

// The cheapest hyperarc cost of h given its children's costs.
Cost arcTotal(const AndOrGraph& g, const ArcCosts& arcCost, const std::vector<Cost>& nodeCost, std::size_t h);

}  // namespace asmplan
