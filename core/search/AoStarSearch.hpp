// AO*: exact best-first search of an AND/OR graph from a root down to goal
// nodes, guided by an admissible heuristic (Martelli and Montanari 1973;
// Nilsson, "Principles of Artificial Intelligence", 1980). Only the nodes on
// the way of the current best partial plan are expanded; with a good
// heuristic that is far fewer than the whole graph.
#pragma once

#include <functional>
#include <queue>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/search/PlanCosts.hpp"

namespace asmplan {

class AoStarSearch {
 public:
  using Heuristic = std::function<Cost(std::size_t node)>;

  // goal[v]: v needs no operation. heuristic(v) must not exceed v's true cost.
  AoStarSearch(const AndOrGraph& g, const ArcCosts& arcCost, const std::vector<char>& goal,
               Heuristic heuristic);

  // The exact cost of the cheapest tree below v (kNoCost if none). Later
  // calls reuse what earlier ones expanded.
  Cost solve(std::size_t v);
  // The hyperarcs of v that lead to optimal trees (cost + children's exact
  // costs == solve(v)), in id order. Solves what it needs to.
  std::vector<std::uint32_t> optimalArcs(std::size_t v);

  // After solve(v): the hyperarc of v's optimal tree that the search chose
  // (-1 for goals and dead ends). Following it from a solved node gives one
  // optimal tree without further search.
  std::int64_t chosenArc(std::size_t v) const { return marked_[v]; }
  // The lowest-numbered optimal hyperarc of v (-1 for goals and dead ends):
  // the tie-break that makes "the best plan" one tree everywhere. Solves
  // only the hyperarcs numbered below it that might tie.
  std::int64_t firstOptimalArc(std::size_t v);

  std::size_t expanded() const { return expanded_; }

 private:
  void touch(std::size_t v);
  void expand(std::size_t v);
  void revise(std::size_t v);
  long long findTip(std::size_t root);

  const AndOrGraph& g_;
  const ArcCosts& arcCost_;
  const std::vector<char>& goal_;
  Heuristic h_;
  std::vector<Cost> f_;             // exact once solved, else a lower bound
  std::vector<std::uint8_t> state_;  // 0 unseen, 1 seen, 2 expanded
  std::vector<std::uint8_t> solved_;
  std::vector<std::int64_t> marked_;  // best hyperarc, -1 none
  // The parents of expanded nodes' children, a list per child in one
  // array: parentLink_[parentHead_[v]] = (a parent of v, the next link).
  static constexpr std::uint32_t kNoLink = 0xFFFFFFFFu;
  std::vector<std::uint32_t> parentHead_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> parentLink_;
  std::size_t expanded_ = 0;
  // Kept between calls, for their memory: revise's queue, findTip's stack.
  std::priority_queue<std::size_t> pending_;
  std::vector<std::size_t> tips_;
};

}  // namespace asmplan
