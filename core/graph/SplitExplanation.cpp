#include "core/graph/SplitExplanation.hpp"

#include <algorithm>
#include <stdexcept>

namespace asmplan {

SplitExplanation explainSplit(const ProductAnalysis& analysis, const PartSet& first, const PartSet& second) {
  if (first.none() || second.none() || first.intersects(second))
    throw std::invalid_argument("explainSplit: the sides must be non-empty and disjoint");
  const Product& p = analysis.product();
  const auto adj = p.adjacency();
  SplitExplanation e;
  e.first = first;
  e.second = second;
  e.firstConnected = isConnected(adj, first);
  e.secondConnected = isConnected(adj, second);
  auto unstable = [&](const PartSet& s) {
    return std::find(p.unstable.begin(), p.unstable.end(), s) != p.unstable.end();
  };
  auto why = [&](const PartSet& s) -> std::string {
    if (unstable(s)) return "declared unstable";
    return analysis.stability().explain(p, s);
  };
  e.firstUnstable = why(first);
  e.secondUnstable = why(second);
  e.firstStable = e.firstUnstable.empty();
  e.secondStable = e.secondUnstable.empty();
  e.override = analysis.feasibility().overrideFor(first, second);

  const DirectionalBlocking* b = analysis.blocking();
  e.geometric = b != nullptr;
  bool anyFree = !e.geometric;
  if (b) {
    for (auto [i, j] : b->overlaps())
      if ((first.test(i) && second.test(j)) || (first.test(j) && second.test(i))) e.overlaps.push_back({i, j});
    for (int d = 0; d < b->directionCount(); ++d) {
      DirectionVerdict v;
      v.direction = d;
      first.forEach([&](int i) {
        (b->blockers(d, i) & second).forEach([&](int j) { v.blocks.push_back({i, j}); });
      });
      v.free = v.blocks.empty();
      anyFree = anyFree || v.free;
      e.directions.push_back(std::move(v));
    }
  }
  const bool operation = e.override ? e.override->feasible : anyFree;
  e.feasible = e.firstConnected && e.secondConnected && e.firstStable && e.secondStable && operation;
  return e;
}

}  // namespace asmplan
