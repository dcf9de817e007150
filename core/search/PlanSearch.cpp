#include "core/search/PlanSearch.hpp"

#include <algorithm>
#include <functional>

#include "core/search/AoStarSearch.hpp"
#include "core/search/ExhaustiveSearch.hpp"
#include "core/search/KBestTrees.hpp"
#include "core/search/NoPlanReason.hpp"

namespace asmplan {

namespace {

using TightArcs = std::function<std::vector<std::uint32_t>(std::size_t)>;
using Trees = std::vector<std::vector<std::uint32_t>>;

// Optimal trees below v from its optimal hyperarcs, at most `limit` per
// node (memoised, so shared subassemblies are listed once). The list stops
// at the limit: hyperarcs past it are not explored (on complete:12, whose
// every tree is optimal, listing 1000 took 12 s when they were).
const Trees& optimalTrees(const AndOrGraph& g, std::size_t v, const TightArcs& tight, std::size_t limit,
                          std::vector<std::unique_ptr<Trees>>& memo, bool& cut) {
  if (memo[v]) return *memo[v];
  Trees trees;
  const auto arcs = tight(v);
  if (arcs.empty()) trees.push_back({});  // a goal node
  for (std::uint32_t h : arcs) {
    const std::size_t room = limit - trees.size();
    if (room == 0) {
      cut = true;
      break;
    }
    // The first `room` trees through h: each child's trees in turn, the
    // combinations in order (every child has one at least).
    Trees partial{{h}};
    for (std::uint32_t c : g.arcChildren(h)) {
      const Trees& sub = optimalTrees(g, c, tight, limit, memo, cut);
      if (partial.size() * sub.size() > room) cut = true;
      Trees next;
      next.reserve(std::min(room, partial.size() * sub.size()));
      for (const auto& a : partial)
        for (const auto& b : sub) {
          if (next.size() == room) break;
          auto& t = next.emplace_back();
          t.reserve(a.size() + b.size());
          t.insert(t.end(), a.begin(), a.end());
          t.insert(t.end(), b.begin(), b.end());
        }
      partial = std::move(next);
    }
    for (auto& t : partial) trees.push_back(std::move(t));
  }
  memo[v] = std::make_unique<Trees>(std::move(trees));
  return *memo[v];
}

// One optimal tree, following a single chosen hyperarc per node.
std::vector<std::uint32_t> oneOptimalTree(const AndOrGraph& g, std::size_t root,
                                          const std::function<std::int64_t(std::size_t)>& choose) {
  std::vector<std::uint32_t> tree;
  std::vector<std::size_t> stack{root};
  while (!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    const std::int64_t h = choose(v);
    if (h < 0) continue;
    tree.push_back(static_cast<std::uint32_t>(h));
    for (std::uint32_t c : g.arcChildren(static_cast<std::size_t>(h))) stack.push_back(c);
  }
  return tree;
}

// How many optimal trees: the product-sum recurrence over optimal hyperarcs.
BigInt countOptimal(const AndOrGraph& g, std::size_t v, const TightArcs& tight,
                    std::vector<BigInt>& memo, std::vector<char>& known) {
  if (known[v]) return memo[v];
  const auto arcs = tight(v);
  BigInt total = arcs.empty() ? BigInt(1) : BigInt(0);
  for (std::uint32_t h : arcs) {
    BigInt prod = 1;
    for (std::uint32_t c : g.arcChildren(h)) prod *= countOptimal(g, c, tight, memo, known);
    total += prod;
  }
  known[v] = 1;
  return memo[v] = total;
}

PlanResult search(const AndOrGraph& g, const ArcCosts& arcCost, const std::vector<char>& goal,
                  const AoStarSearch::Heuristic* heuristic, PlanDirection direction, const PlanOptions& o,
                  const std::string& noPlanReason) {
  PlanResult r;
  r.direction = direction;
  if (g.nodeCount() == 0) {
    r.reason = noPlanReason;
    return r;
  }
  TightArcs tight;
  std::function<std::int64_t(std::size_t)> choose;
  std::unique_ptr<AoStarSearch> aostar;
  NodeCosts exact;
  Cost best;
  if (heuristic && o.k == 0) {
    aostar = std::make_unique<AoStarSearch>(g, arcCost, goal, *heuristic);
    best = aostar->solve(0);
    tight = [&](std::size_t v) { return aostar->optimalArcs(v); };
    choose = [&](std::size_t v) { return goal[v] ? std::int64_t{-1} : aostar->firstOptimalArc(v); };
    r.method = "ao*";
  } else {
    exact = exhaustiveCosts(g, arcCost, goal);
    best = exact.cost[0];
    tight = [&](std::size_t v) {
      std::vector<std::uint32_t> out;
      if (goal[v] || exact.cost[v] >= kNoCost) return out;
      for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h)
        if (arcTotal(g, arcCost, exact.cost, h) == exact.cost[v]) out.push_back(h);
      return out;
    };
    choose = [&](std::size_t v) -> std::int64_t {
      const auto arcs = tight(v);
      return arcs.empty() ? std::int64_t{-1} : std::int64_t{arcs.front()};
    };
    r.method = "exhaustive";
  }
  if (best >= kNoCost) {
    r.expanded = aostar ? aostar->expanded() : exact.expanded;
    r.reason = noPlanReason;
    return r;
  }
  r.status = PlanStatus::Solved;
  r.cost = best;
  std::vector<std::vector<std::uint32_t>> trees;
  if (o.k > 0) {
    for (auto& t : kBestTrees(g, arcCost, goal, exact.cost, 0, o.k)) trees.push_back(std::move(t.hyperarcs));
    // The best plan first, as without --k: among the optimal trees listed
    // (all of them optimal when the ties outnumber k, then the last gives way).
    std::vector<std::uint32_t> first = oneOptimalTree(g, 0, choose);
    std::sort(first.begin(), first.end());
    std::size_t optimal = 0, at = trees.size();
    for (std::size_t i = 0; i < trees.size(); ++i) {
      auto sorted = trees[i];
      std::sort(sorted.begin(), sorted.end());
      Cost cost = 0;
      for (std::uint32_t h : trees[i]) cost += arcCost[h];
      if (cost == best) optimal = i + 1;
      if (sorted == first) at = i;
    }
    if (at == trees.size()) at = optimal - 1;
    trees.erase(trees.begin() + static_cast<std::ptrdiff_t>(at));
    trees.insert(trees.begin(), oneOptimalTree(g, 0, choose));
  } else if (o.all) {
    bool cut = false;
    std::vector<std::unique_ptr<Trees>> memo(g.nodeCount());
    trees = optimalTrees(g, 0, tight, std::max<std::size_t>(o.maxListed, 1), memo, cut);
    r.listedAll = !cut;
  } else {
    trees.push_back(oneOptimalTree(g, 0, choose));
  }
  if (o.all) {
    // Counting the ties explores every optimal hyperarc: only when asked.
    std::vector<BigInt> memo(g.nodeCount());
    std::vector<char> known(g.nodeCount(), 0);
    r.optimalTrees = countOptimal(g, 0, tight, memo, known);
  }
  for (auto& t : trees) r.plans.push_back(makePlan(g, arcCost, std::move(t), direction));
  r.expanded = aostar ? aostar->expanded() : exact.expanded;
  return r;
}

}  // namespace

PlanResult bestAssemblyPlans(const AndOrGraph& g, const Product& p, const PlanOptions& o) {
  const auto costs = hyperarcCosts(g, p, CostKind::Assembly);
  std::vector<char> goal(g.nodeCount());
  for (std::size_t v = 0; v < g.nodeCount(); ++v) goal[v] = g.nodeSize(v) == 1;
  const PlanHeuristic bound(g, p, CostKind::Assembly, true);
  const AoStarSearch::Heuristic h = [&bound](std::size_t v) { return bound(v); };
  PlanResult r = search(g, costs, goal, &h, PlanDirection::Assembly, o,
                        "no tree of feasible operations takes the product down to single parts");
  // Say which subassembly is stuck.
  if (r.status != PlanStatus::Solved)
    if (const std::string why = noPlanReason(p, g); !why.empty()) r.reason = why;
  return r;
}

PlanResult releasePlans(const AndOrGraph& g, const Product& p, const PartSet& release, const PlanOptions& o) {
  const auto costs = hyperarcCosts(g, p, CostKind::Disassembly);
  std::vector<char> goal(g.nodeCount());
  for (std::size_t v = 0; v < g.nodeCount(); ++v) {
    const PartSet s = g.nodeParts(v);
    goal[v] = s.count() == 1 || !s.intersects(release);
  }
  const PlanHeuristic bound(g, p, CostKind::Disassembly, false);
  const AoStarSearch::Heuristic h = [&bound](std::size_t v) { return bound(v); };
  return search(g, costs, goal, &h, PlanDirection::Disassembly, o,
                "no sequence of feasible splits frees " + p.partSetName(release));
}

PlanResult recoveryPlans(const AndOrGraph& g, const Product& p, const std::vector<std::uint32_t>& blocks,
                         const PlanOptions& o) {
  const auto costs = hyperarcCosts(g, p, CostKind::Assembly);
  std::vector<char> goal(g.nodeCount(), 0);
  for (std::uint32_t b : blocks) goal[b] = 1;
  // Bottom-up: the exhaustive programme over the graph, with the blocks as
  // leaves; a node that is no union of blocks cannot be reached.
  return search(g, costs, goal, nullptr, PlanDirection::Assembly, o,
                "no sequence of feasible joins completes the product from this configuration");
}

}  // namespace asmplan
