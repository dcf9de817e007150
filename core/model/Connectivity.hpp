// Reachability through the liaison graph, restricted to a set of parts.
#pragma once

#include <vector>

#include "core/model/PartSet.hpp"

namespace asmplan {

// The parts of `within` reachable from `start` through liaisons among
// parts of `within` (a breadth-first sweep, a frontier of bits at a time).
// adjacency[i] holds the parts that share a liaison with part i.
template <int W, int A>
BasicPartSet<W> reachable(const std::vector<BasicPartSet<A>>& adjacency, const BasicPartSet<W>& within, int start) {
  BasicPartSet<W> reached = BasicPartSet<W>::single(start), frontier = reached;
  while (frontier.any()) {
    BasicPartSet<W> next;
    frontier.forEach([&](int i) { next |= widen<W>(adjacency[i]); });
    next = (next & within).minus(reached);
    reached |= next;
    frontier = next;
  }
  return reached;
}

// Whether s is non-empty and connected through liaisons among its own parts.
template <int W, int A>
bool connectedSet(const std::vector<BasicPartSet<A>>& adjacency, const BasicPartSet<W>& s) {
  const int start = s.lowest();
  return start >= 0 && reachable(adjacency, s, start) == s;
}

}  // namespace asmplan
