#include "core/graph/AndOrGraph.hpp"

#include <algorithm>

namespace asmplan {

PartSet AndOrGraph::nodeParts(std::size_t n) const {
  PartSet s;
  for (int k = 0; k < words_; ++k) s.w[k] = masks_[n * words_ + k];
  return s;
}

int AndOrGraph::nodeSize(std::size_t n) const {
  int c = 0;
  for (int k = 0; k < words_; ++k) c += std::popcount(masks_[n * words_ + k]);
  return c;
}

long long AndOrGraph::findNode(const PartSet& s) const {
  // Nodes are sorted by size (descending), then in product order: binary
  // search the layer of s.
  const int size = s.count();
  if (size == 0 || nodeCount() == 0) return -1;
  std::size_t lo = 0, hi = nodeCount();
  // First node whose size is <= size.
  {
    std::size_t a = 0, b = nodeCount();
    while (a < b) {
      const std::size_t m = (a + b) / 2;
      if (nodeSize(m) > size) a = m + 1;
      else b = m;
    }
    lo = a;
  }
  {
    std::size_t a = lo, b = nodeCount();
    while (a < b) {
      const std::size_t m = (a + b) / 2;
      if (nodeSize(m) >= size) a = m + 1;
      else b = m;
    }
    hi = a;
  }
  while (lo < hi) {
    const std::size_t m = (lo + hi) / 2;
    const PartSet x = nodeParts(m);
    if (x == s) return static_cast<long long>(m);
    if (x.lexLess(s)) lo = m + 1;
    else hi = m;
  }
  return -1;
}

std::string AndOrGraph::nodeName(std::size_t n) const {
  std::string s;
  nodeParts(n).forEach([&](int i) { s += (s.empty() ? "" : "+") + partNames[i]; });
  return s;
}

std::uint32_t AndOrGraph::arcParent(std::size_t h) const {
  auto it = std::upper_bound(arcBegin_.begin(), arcBegin_.end(), static_cast<std::uint32_t>(h));
  return static_cast<std::uint32_t>(it - arcBegin_.begin() - 1);
}

int AndOrGraph::maxArity() const {
  if (childBegin_.empty()) return hyperarcCount() ? 2 : 0;
  std::uint32_t m = 0;
  for (std::size_t h = 0; h < hyperarcCount(); ++h) m = std::max(m, childBegin_[h + 1] - childBegin_[h]);
  return static_cast<int>(m);
}

std::size_t AndOrGraph::memoryBytes() const {
  return masks_.capacity() * 8 + dof_.capacity() * 2 + arcBegin_.capacity() * 4 + childBegin_.capacityBytes() +
         children_.capacityBytes() + weight_.capacityBytes() + direction_.capacityBytes() +
         operation_.capacityBytes() + moving_.capacityBytes();
}

}  // namespace asmplan
