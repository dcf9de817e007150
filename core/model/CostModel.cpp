#include "core/model/CostModel.hpp"

#include <algorithm>
#include <numeric>

namespace asmplan {

CostModel::CostModel(const Product& p) : ops_(p.operations) {
  opAdjacency_.assign(ops_.size(), std::vector<PartSet>(p.parts.size()));
  for (const auto& l : p.liaisons) {
    opAdjacency_[l.operation][l.a].set(l.b);
    opAdjacency_[l.operation][l.b].set(l.a);
  }
  for (const auto& l : p.liaisons) {
    if (single_ == -1) single_ = l.operation;
    else if (single_ != l.operation) single_ = -2;
  }
  if (single_ < 0) single_ = -1;
  byComplexity_.resize(ops_.size());
  std::iota(byComplexity_.begin(), byComplexity_.end(), 0);
  std::stable_sort(byComplexity_.begin(), byComplexity_.end(),
                   [&](int a, int b) { return ops_[a].complexity > ops_[b].complexity; });
}

}  // namespace asmplan
