#include "core/feasibility/SplitFeasibility.hpp"

namespace asmplan {

SplitFeasibility::SplitFeasibility(const Product& p, const DirectionSet& directions,
                                   const DirectionalBlocking* blocking)
    : overrides_(&p.splitOverrides), directions_(&directions), blocking_(blocking) {}

const SplitOverride* SplitFeasibility::overrideFor(const PartSet& a, const PartSet& b) const {
  if (!overrides_) return nullptr;
  for (const auto& o : *overrides_)
    if ((o.first == a && o.second == b) || (o.first == b && o.second == a)) return &o;
  return nullptr;
}

const std::vector<SplitOverride>& SplitFeasibility::overrides() const {
  static const std::vector<SplitOverride> none;
  return overrides_ ? *overrides_ : none;
}

int SplitFeasibility::overrideResult(const SplitOverride& o, const PartSet& moving) const {
  if (!o.feasible) return kInfeasible;
  if (!o.direction || !directions_) return kFeasibleNoDirection;
  const int d = directions_->find(*o.direction);
  if (d < 0) return kFeasibleNoDirection;
  // The override's direction is how its first side leaves.
  return o.first == moving ? d : directions_->opposite[d];
}

}  // namespace asmplan
