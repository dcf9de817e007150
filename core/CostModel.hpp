// The default cost of a hyperarc (reference §4): the complexity of the
// operation that the join establishes (the largest among the liaisons between
// different children) plus the internal DOF of every child.
#pragma once

#include <span>
#include <vector>

#include "core/PartSet.hpp"
#include "core/Product.hpp"

namespace asmplan {

enum class CostKind { Assembly, Disassembly };

class CostModel {
 public:
  explicit CostModel(const Product& p);

  // The operation (index into Product::operations) established by joining
  // the children: the liaison types between different children, largest
  // complexity first. -1 when no liaison joins them.
  template <int W>
  int operation(std::span<const BasicPartSet<W>> children) const {
    BasicPartSet<W> all;
    for (const auto& c : children) all |= c;
    for (int o : byComplexity_) {
      const auto& adj = opAdjacency_[o];
      for (const auto& c : children) {
        const BasicPartSet<W> others = all.minus(c);
        bool found = false;
        c.forEach([&](int i) { found = found || widen<W>(adj[i]).intersects(others); });
        if (found) return o;
      }
    }
    return -1;
  }

  int complexity(int op, CostKind kind = CostKind::Assembly) const {
    return kind == CostKind::Assembly ? ops_[op].complexity : ops_[op].disassemblyComplexity;
  }

 private:
  std::vector<Operation> ops_;
  std::vector<std::vector<PartSet>> opAdjacency_;  // [operation][part]
  std::vector<int> byComplexity_;
};

}  // namespace asmplan
