#include "core/graph/JoinIndex.hpp"

#include <algorithm>
#include <vector>

namespace asmplan {

JoinIndex::JoinIndex(const AndOrGraph& g) : g_(g) {
  std::size_t binary = 0;
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h) binary += g.arcChildren(h).size() == 2;
  if (binary > 0) {
    std::size_t cap = 16;
    while (cap < 2 * binary) cap *= 2;
    slots_.resize(cap);
    for (std::size_t n = 0; n < g.nodeCount(); ++n)
      for (std::uint32_t h = g.firstArc(n); h < g.lastArc(n); ++h) {
        const auto c = g.arcChildren(h);
        if (c.size() != 2) continue;
        const std::uint64_t key = pairKey(c[0], c[1]);
        std::size_t s = slotOf(key, cap - 1);
        while (slots_[s].key != kNoKey) s = (s + 1) & (cap - 1);
        slots_[s] = {key, {h, static_cast<std::uint32_t>(n)}};
      }
  }
  childBegin_.assign(g.nodeCount() + 1, 0);
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h)
    for (std::uint32_t c : g.arcChildren(h)) ++childBegin_[c + 1];
  for (std::size_t n = 0; n < g.nodeCount(); ++n) childBegin_[n + 1] += childBegin_[n];
  withChild_.resize(childBegin_.back());
  std::vector<std::uint32_t> fill(childBegin_.begin(), childBegin_.end() - 1);
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h)
    for (std::uint32_t c : g.arcChildren(h)) withChild_[fill[c]++] = static_cast<std::uint32_t>(h);
}

long long JoinIndex::find(std::span<const std::uint32_t> children) const {
  if (children.size() < 2) return -1;
  if (children.size() == 2) {
    const Join* j = findPair(children[0], children[1]);
    return j ? static_cast<long long>(j->hyperarc) : -1;
  }
  PartSet all;
  for (std::uint32_t c : children) {
    const PartSet s = g_.nodeParts(c);
    if (all.intersects(s)) return -1;
    all |= s;
  }
  const long long parent = g_.findNode(all);
  if (parent < 0) return -1;
  std::vector<std::uint32_t> want(children.begin(), children.end());
  std::sort(want.begin(), want.end());
  for (std::uint32_t h = g_.firstArc(parent); h < g_.lastArc(parent); ++h) {
    const auto c = g_.arcChildren(h);
    if (c.size() != want.size()) continue;
    std::vector<std::uint32_t> have(c.begin(), c.end());
    std::sort(have.begin(), have.end());
    if (have == want) return h;
  }
  return -1;
}

}  // namespace asmplan
