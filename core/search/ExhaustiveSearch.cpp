#include "core/search/ExhaustiveSearch.hpp"

#include <algorithm>

namespace asmplan {

Cost arcTotal(const AndOrGraph& g, const ArcCosts& arcCost, const std::vector<Cost>& nodeCost,
              std::size_t h) {
  Cost total = arcCost[h];
  for (std::uint32_t c : g.arcChildren(h)) {
    if (nodeCost[c] >= kNoCost) return kNoCost;
    total += nodeCost[c];
  }
  return std::min(total, kNoCost);
}

NodeCosts exhaustiveCosts(const AndOrGraph& g, const ArcCosts& arcCost, const std::vector<char>& goal) {
  NodeCosts r;
  r.cost.assign(g.nodeCount(), kNoCost);
  // Children have larger ids than their parents: a reverse sweep is bottom-up.
  for (std::size_t v = g.nodeCount(); v-- > 0;) {
    if (goal[v]) {
      r.cost[v] = 0;
      continue;
    }
    ++r.expanded;
    for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h)
      r.cost[v] = std::min(r.cost[v], arcTotal(g, arcCost, r.cost, h));
  }
  return r;
}

}  // namespace asmplan
