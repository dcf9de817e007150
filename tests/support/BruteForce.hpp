// Independent, slow reference implementations for small products (at most
// 12 parts): every subset and every set partition is enumerated plainly.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <vector>

#include "core/counting/Counts.hpp"
#include "core/model/Product.hpp"

namespace asmplan::test {

using Mask = std::uint32_t;

struct BruteArc {
  Mask parent;
  std::vector<Mask> children;  // ascending masks
  int weight;
  bool operator<(const BruteArc& o) const {
    return std::tie(parent, children, weight) < std::tie(o.parent, o.children, o.weight);
  }
};

struct BruteGraph {
  std::set<Mask> nodes;
  std::vector<BruteArc> arcs;  // sorted
};

// feasible(moving, fixed) must be symmetric in its arguments. For a
// k-connector (k >= 3), all blocks but at most one must be able to leave the rest.
BruteGraph bruteGraph(const Product& p, const std::function<bool(Mask, Mask)>& feasible, int maxArity);

// Trees, sequences (linear extensions of each tree, counted one by one) and
// states (every set partition checked).
BigInt bruteTrees(const BruteGraph& g, Mask root);
BigInt bruteSequences(const BruteGraph& g, Mask root);
BigInt bruteStates(const BruteGraph& g, int parts);

}  // namespace asmplan::test
