// What a search pays per hyperarc and how it bounds the rest: hyperarc costs
// for assembly or disassembly (concepts §4, §5), goal nodes, and an
// admissible heuristic for AO*.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/CostModel.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

using Cost = std::int64_t;
inline constexpr Cost kNoCost = std::numeric_limits<Cost>::max() / 4;  // "infinite", safe to add a few

// What each hyperarc costs. Assembly: the graph's own weights (no copy: a
// graph can have tens of millions of hyperarcs). Disassembly: the product's
// disassembly complexity of each hyperarc's operation plus the children's DOF.
class ArcCosts {
 public:
  ArcCosts(const AndOrGraph& g, const Product& p, CostKind kind);
  // Explicit costs, one per hyperarc (tests, custom cost models).
  ArcCosts(const AndOrGraph& g, std::vector<std::int32_t> costs) : g_(&g), own_(std::move(costs)) {}
  Cost operator[](std::size_t h) const { return own_.empty() ? g_->arcWeight(h) : own_[h]; }

 private:
  const AndOrGraph* g_;
  std::vector<std::int32_t> own_;  // empty: the graph's weights
};

ArcCosts hyperarcCosts(const AndOrGraph& g, const Product& p, CostKind kind);

// A lower bound on the cost of decomposing each node down to goal nodes,
// never above the true cost (so AO* stays exact).
//  - Assembly (goals: single parts): every tree below v cuts each liaison
//    inside v exactly once, in at least m = ceil((|v|-1)/(K-1)) operations,
//    and an operation costs at least the largest complexity it cuts. So the
//    cost is at least c1 + the m-1 smallest complexities.
//  - Any other goal set: a non-goal node needs one operation, which costs at
//    least the smallest complexity among its liaisons.
class PlanHeuristic {
 public:
  PlanHeuristic(const AndOrGraph& g, const Product& p, CostKind kind, bool goalsAreSingletons);
  Cost operator()(std::size_t node) const;

 private:
  const AndOrGraph& g_;
  // Per part i, its liaisons to parts of larger index, (other part,
  // complexity): upward_[upwardStart_[i], upwardStart_[i + 1]).
  std::vector<std::uint32_t> upwardStart_;
  std::vector<std::pair<int, int>> upward_;
  bool singletons_;
  int arity_;
  // The complexities inside the node asked about, kept between calls (so
  // one heuristic serves one search at a time).
  mutable std::vector<int> inside_;
};

}  // namespace asmplan
