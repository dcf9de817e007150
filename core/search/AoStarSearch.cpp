#include "core/search/AoStarSearch.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/search/ExhaustiveSearch.hpp"

namespace asmplan {

AoStarSearch::AoStarSearch(const AndOrGraph& g, const ArcCosts& arcCost, const std::vector<char>& goal,
                           Heuristic heuristic)
    : g_(g), arcCost_(arcCost), goal_(goal), h_(std::move(heuristic)) {
  const std::size_t n = g.nodeCount();
  f_.assign(n, 0);
  state_.assign(n, 0);
  solved_.assign(n, 0);
  marked_.assign(n, -1);
  parentHead_.assign(n, kNoLink);
}

void AoStarSearch::touch(std::size_t v) {
  if (state_[v]) return;
  state_[v] = 1;
  if (goal_[v]) {
    f_[v] = 0;
    solved_[v] = 1;
  } else if (g_.firstArc(v) == g_.lastArc(v)) {
    f_[v] = kNoCost;  // a dead end: nothing below it reaches the goals
    solved_[v] = 1;
  } else {
    f_[v] = std::min(h_(v), kNoCost);
  }
}

void AoStarSearch::expand(std::size_t v) {
  state_[v] = 2;
  ++expanded_;
  for (std::uint32_t h = g_.firstArc(v); h < g_.lastArc(v); ++h)
    for (std::uint32_t c : g_.arcChildren(h)) {
      touch(c);
      parentLink_.emplace_back(static_cast<std::uint32_t>(v), parentHead_[c]);
      parentHead_[c] = static_cast<std::uint32_t>(parentLink_.size() - 1);
    }
}

// Recomputes v's cost from its hyperarcs, then its ancestors' while anything
// changes. Costs never decrease (pathmax: a revised cost below the old lower
// bound keeps the old one), so a change only matters to parents whose chosen
// hyperarc holds the node. Children have larger ids: the largest pending id
// goes first, so every node is revised after its children.
void AoStarSearch::revise(std::size_t start) {
  auto& pending = pending_;  // (empty between calls)
  pending.push(start);
  while (!pending.empty()) {
    const std::size_t v = pending.top();
    pending.pop();
    while (!pending.empty() && pending.top() == v) pending.pop();
    Cost best = kNoCost;
    std::int64_t bestArc = -1;
    bool bestSolved = false;
    for (std::uint32_t h = g_.firstArc(v); h < g_.lastArc(v); ++h) {
      const Cost c = arcTotal(g_, arcCost_, f_, h);
      if (c > best) continue;
      bool allSolved = true;
      for (std::uint32_t k : g_.arcChildren(h)) allSolved = allSolved && solved_[k];
      // Among equal costs prefer a hyperarc already solved: it ends the search sooner.
      if (c < best || (allSolved && !bestSolved && c < kNoCost)) {
        best = c;
        bestArc = h;
        bestSolved = allSolved;
      }
    }
    const bool nowSolved = best >= kNoCost || bestSolved;
    const Cost revised = std::max(best, f_[v]);
    if (revised == f_[v] && nowSolved == static_cast<bool>(solved_[v]) && bestArc == marked_[v]) continue;
    f_[v] = revised;
    marked_[v] = bestArc;
    solved_[v] = nowSolved;
    for (std::uint32_t link = parentHead_[v]; link != kNoLink; link = parentLink_[link].second) {
      const std::uint32_t p = parentLink_[link].first;
      if (state_[p] != 2 || solved_[p] || marked_[p] < 0) continue;
      const auto kids = g_.arcChildren(static_cast<std::size_t>(marked_[p]));
      if (std::find(kids.begin(), kids.end(), static_cast<std::uint32_t>(v)) != kids.end()) pending.push(p);
    }
  }
}

// An unexpanded, unsolved node of the current best partial plan below root.
long long AoStarSearch::findTip(std::size_t root) {
  auto& stack = tips_;
  stack.assign(1, root);
  while (!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    if (solved_[v]) continue;
    if (state_[v] != 2) return static_cast<long long>(v);
    if (marked_[v] < 0) continue;
    const auto kids = g_.arcChildren(static_cast<std::size_t>(marked_[v]));
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(*it);
  }
  return -1;
}

Cost AoStarSearch::solve(std::size_t root) {
  touch(root);
  bool revisedWithoutTip = false;
  while (!solved_[root] && f_[root] < kNoCost) {
    const long long tip = findTip(root);
    if (tip < 0) {
      // Every node of the partial plan is expanded: only a revision can
      // still change it. Revising twice without a tip would be a bug.
      if (revisedWithoutTip) throw std::logic_error("AO*: the best partial plan has no tip to expand");
      revisedWithoutTip = true;
      revise(root);
      continue;
    }
    revisedWithoutTip = false;
    expand(static_cast<std::size_t>(tip));
    revise(static_cast<std::size_t>(tip));
  }
  return f_[root];
}

std::vector<std::uint32_t> AoStarSearch::optimalArcs(std::size_t v) {
  const Cost best = solve(v);
  std::vector<std::uint32_t> out;
  if (best >= kNoCost || goal_[v]) return out;
  for (std::uint32_t h = g_.firstArc(v); h < g_.lastArc(v); ++h) {
    // A lower bound above the optimum rules the hyperarc out unsolved.
    if (arcTotal(g_, arcCost_, f_, h) > best) continue;
    for (std::uint32_t c : g_.arcChildren(h)) solve(c);
    if (arcTotal(g_, arcCost_, f_, h) == best) out.push_back(h);
  }
  return out;
}

std::int64_t AoStarSearch::firstOptimalArc(std::size_t v) {
  const Cost best = solve(v);
  if (best >= kNoCost || goal_[v]) return -1;
  for (std::uint32_t h = g_.firstArc(v); h < g_.lastArc(v); ++h) {
    if (arcTotal(g_, arcCost_, f_, h) > best) continue;
    for (std::uint32_t c : g_.arcChildren(h)) solve(c);
    if (arcTotal(g_, arcCost_, f_, h) == best) return h;
  }
  return marked_[v];  // not reached: the marked hyperarc is optimal
}

}  // namespace asmplan
