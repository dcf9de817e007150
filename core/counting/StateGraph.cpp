#include "core/counting/StateGraph.hpp"

#include <algorithm>
#include <map>

namespace asmplan {

namespace {

struct TooMany {};

// Every partition of `rest` into node blocks, the block holding the lowest
// part chosen first.
void partitions(const AndOrGraph& g, const std::vector<std::vector<std::uint32_t>>& byLowest, const PartSet& rest,
                std::vector<std::uint32_t>& blocks, std::vector<std::vector<std::uint32_t>>& out, std::size_t max) {
  if (rest.none()) {
    if (out.size() >= max) throw TooMany{};
    auto c = blocks;
    std::sort(c.begin(), c.end());
    out.push_back(std::move(c));
    return;
  }
  for (std::uint32_t node : byLowest[rest.lowest()]) {
    const PartSet b = g.nodeParts(node);
    if (!b.subsetOf(rest)) continue;
    blocks.push_back(node);
    partitions(g, byLowest, rest.minus(b), blocks, out, max);
    blocks.pop_back();
  }
}

}  // namespace

std::optional<std::size_t> StateGraph::initial() const {
  if (!configurations.empty() && configurations[0].size() == static_cast<std::size_t>(parts)) return 0;
  return std::nullopt;
}

std::optional<std::size_t> StateGraph::final() const {
  for (std::size_t i = configurations.size(); i-- > 0;)
    if (configurations[i].size() == 1 && configurations[i][0] == 0) return i;
  return std::nullopt;
}

BigInt StateGraph::countPaths() const {
  const auto fin = final();
  const auto init = initial();
  if (!fin || !init) return 0;
  // Every edge lowers the number of blocks, so configuration order is topological.
  std::vector<BigInt> paths(configurations.size());
  paths[*init] = 1;
  for (const auto& e : edges) paths[e.to] += paths[e.from];
  return paths[*fin];
}

std::optional<StateGraph> buildStateGraph(const AndOrGraph& g, std::size_t maxStates) {
  StateGraph sg;
  sg.parts = g.partCount();
  if (g.nodeCount() == 0) return sg;
  std::vector<std::vector<std::uint32_t>> byLowest(g.partCount());
  for (std::size_t v = 0; v < g.nodeCount(); ++v)
    byLowest[g.nodeParts(v).lowest()].push_back(static_cast<std::uint32_t>(v));
  std::vector<std::uint32_t> blocks;
  try {
    partitions(g, byLowest, PartSet::firstN(g.partCount()), blocks, sg.configurations, maxStates);
  } catch (const TooMany&) {
    return std::nullopt;
  }
  std::sort(sg.configurations.begin(), sg.configurations.end(), [](const auto& a, const auto& b) {
    if (a.size() != b.size()) return a.size() > b.size();
    return a < b;
  });
  std::map<std::vector<std::uint32_t>, std::uint32_t> index;
  for (std::uint32_t i = 0; i < sg.configurations.size(); ++i) index.emplace(sg.configurations[i], i);

  // Hyperarcs by their smallest child id (children are sorted).
  std::vector<std::vector<std::uint32_t>> arcsByFirstChild(g.nodeCount());
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h)
    arcsByFirstChild[g.arcChildren(h)[0]].push_back(static_cast<std::uint32_t>(h));
  for (std::uint32_t i = 0; i < sg.configurations.size(); ++i) {
    const auto& conf = sg.configurations[i];
    std::vector<StateGraph::Edge> out;
    for (std::uint32_t b : conf) {
      for (std::uint32_t h : arcsByFirstChild[b]) {
        const auto kids = g.arcChildren(h);
        bool all = true;
        for (std::uint32_t c : kids) all = all && std::binary_search(conf.begin(), conf.end(), c);
        if (!all) continue;
        std::vector<std::uint32_t> next;
        for (std::uint32_t x : conf)
          if (std::find(kids.begin(), kids.end(), x) == kids.end()) next.push_back(x);
        next.push_back(g.arcParent(h));
        std::sort(next.begin(), next.end());
        out.push_back({i, index.at(next), h});
      }
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.hyperarc < b.hyperarc; });
    sg.edges.insert(sg.edges.end(), out.begin(), out.end());
  }
  return sg;
}

}  // namespace asmplan
