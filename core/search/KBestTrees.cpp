#include "core/search/KBestTrees.hpp"

#include <map>
#include <queue>
#include <set>

#include "core/search/ExhaustiveSearch.hpp"

namespace asmplan {

namespace {

struct Derivation {
  Cost cost;
  std::int64_t arc;  // -1: a goal node, no operation
  std::vector<std::uint32_t> ranks;
};

struct Candidate {
  Cost cost;
  std::uint32_t arc;
  std::vector<std::uint32_t> ranks;
  bool operator>(const Candidate& o) const {
    if (cost != o.cost) return cost > o.cost;
    if (arc != o.arc) return arc > o.arc;
    return ranks > o.ranks;
  }
};

class Enumerator {
 public:
  Enumerator(const AndOrGraph& g, const ArcCosts& arcCost, const std::vector<char>& goal,
             const std::vector<Cost>& nodeCost)
      : g_(g), arcCost_(arcCost), goal_(goal), nodeCost_(nodeCost), nodes_(g.nodeCount()) {}

  // The r-th cheapest tree below v, or null when v has fewer.
  const Derivation* get(std::size_t v, std::size_t r) {
    Node& n = nodes_[v];
    if (!n.started) start(v);
    while (nodes_[v].found.size() <= r && !nodes_[v].heap.empty()) next(v);
    return r < nodes_[v].found.size() ? &nodes_[v].found[r] : nullptr;
  }

  void collect(std::size_t v, std::size_t r, std::vector<std::uint32_t>& out) {
    const Derivation d = *get(v, r);
    if (d.arc < 0) return;
    out.push_back(static_cast<std::uint32_t>(d.arc));
    const auto kids = g_.arcChildren(static_cast<std::size_t>(d.arc));
    for (std::size_t i = 0; i < kids.size(); ++i) collect(kids[i], d.ranks[i], out);
  }

 private:
  struct Node {
    bool started = false;
    std::vector<Derivation> found;
    std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> heap;
    std::set<std::pair<std::uint32_t, std::vector<std::uint32_t>>> seen;
  };

  void start(std::size_t v) {
    Node& n = nodes_[v];
    n.started = true;
    if (goal_[v]) {
      n.found.push_back({0, -1, {}});
      return;
    }
    for (std::uint32_t h = g_.firstArc(v); h < g_.lastArc(v); ++h) {
      const Cost c = arcTotal(g_, arcCost_, nodeCost_, h);
      if (c >= kNoCost) continue;
      std::vector<std::uint32_t> ranks(g_.arcChildren(h).size(), 0);
      n.seen.insert({h, ranks});
      n.heap.push({c, h, std::move(ranks)});
    }
  }

  void next(std::size_t v) {
    Candidate top = nodes_[v].heap.top();
    nodes_[v].heap.pop();
    nodes_[v].found.push_back({top.cost, top.arc, top.ranks});
    const auto kids = g_.arcChildren(top.arc);
    for (std::size_t i = 0; i < kids.size(); ++i) {
      std::vector<std::uint32_t> ranks = top.ranks;
      ++ranks[i];
      if (nodes_[v].seen.count({top.arc, ranks})) continue;
      // Children may recurse into their own enumeration: no reference into
      // nodes_[v] is held across these calls.
      Cost c = arcCost_[top.arc];
      bool ok = true;
      for (std::size_t j = 0; j < kids.size() && ok; ++j) {
        const Derivation* d = get(kids[j], ranks[j]);
        ok = d != nullptr;
        if (ok) c += d->cost;
      }
      if (!ok) continue;
      nodes_[v].seen.insert({top.arc, ranks});
      nodes_[v].heap.push({c, top.arc, std::move(ranks)});
    }
  }

  const AndOrGraph& g_;
  const ArcCosts& arcCost_;
  const std::vector<char>& goal_;
  const std::vector<Cost>& nodeCost_;
  std::vector<Node> nodes_;
};

}  // namespace

std::vector<RankedTree> kBestTrees(const AndOrGraph& g, const ArcCosts& arcCost, const std::vector<char>& goal,
                                   const std::vector<Cost>& nodeCost, std::size_t root, std::size_t k) {
  Enumerator e(g, arcCost, goal, nodeCost);
  std::vector<RankedTree> out;
  for (std::size_t r = 0; r < k; ++r) {
    const Derivation* d = e.get(root, r);
    if (!d) break;
    RankedTree t;
    t.cost = d->cost;
    e.collect(root, r, t.hyperarcs);
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace asmplan
