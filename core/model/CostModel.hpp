// The default cost of a hyperarc (concepts §4): the complexity of the
// operation that the join establishes (the largest among the liaisons between
// different children) plus the internal DOF of every child.
#pragma once

#include <span>
#include <vector>

#include "core/model/PartSet.hpp"
#include "core/model/Product.hpp"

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
    // One operation type for every liaison (synthetic families, many real
    // products): any join of connected children establishes it.
    if (single_ >= 0) return single_;
    BasicPartSet<W> all;
    for (const auto& c : children) all |= c;
    // Every liaison between two children has an end outside the last child,
    // so the last child need not be scanned; of two, scan the smaller.
    std::size_t skip = children.size() - 1;
    if (children.size() == 2 && children[1].count() < children[0].count()) skip = 0;
    for (int o : byComplexity_) {
      const auto& adj = opAdjacency_[o];
      for (std::size_t k = 0; k < children.size(); ++k) {
        if (k == skip) continue;
        const BasicPartSet<W> others = all.minus(children[k]);
        bool found = false;
        children[k].forEach([&](int i) { found = found || widen<W>(adj[i]).intersects(others); });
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
  int single_ = -1;  // the only operation type of the liaisons, or -1
};

}  // namespace asmplan
