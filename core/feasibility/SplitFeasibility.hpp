// Whether a split of a subassembly is a feasible operation, and along which
// direction the moving side leaves. The graph builder only sees this class:
// geometry (directional blocking), "every split" (synthetic families), the
// model's overrides, or a caller's predicate.
#pragma once

#include <functional>

#include "core/feasibility/DirectionalBlocking.hpp"
#include "core/feasibility/Directions.hpp"
#include "core/model/PartSet.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

inline constexpr int kFeasibleNoDirection = -1;
inline constexpr int kInfeasible = -2;

class SplitFeasibility {
 public:
  // Returns a direction index, kFeasibleNoDirection or kInfeasible.
  using Predicate = std::function<int(const PartSet& moving, const PartSet& fixed)>;

  // Geometry when `blocking` is given, otherwise every split is feasible;
  // the product's split overrides apply on top of either.
  SplitFeasibility(const Product& p, const DirectionSet& directions, const DirectionalBlocking* blocking);
  // A caller's predicate decides every split (tests, custom models).
  explicit SplitFeasibility(Predicate predicate) : predicate_(std::move(predicate)) {}

  // The blocking relation when geometry alone decides (no caller's
  // predicate), else null: the builder enumerates feasible splits from it.
  const DirectionalBlocking* geometry() const { return predicate_ ? nullptr : blocking_; }
  // Whether check() may be called from several threads at once: always,
  // but for a caller's predicate (which need not be thread-safe).
  bool concurrent() const { return !predicate_; }
  // The model's split overrides (may be empty).
  const std::vector<SplitOverride>& overrides() const;

  // The override that names the split {a, b}, or null.
  const SplitOverride* overrideFor(const PartSet& a, const PartSet& b) const;

  template <int W>
  int check(const BasicPartSet<W>& moving, const BasicPartSet<W>& fixed) const {
    if (predicate_) return predicate_(widen<8>(moving), widen<8>(fixed));
    if (overrides_ && !overrides_->empty()) {
      if (const SplitOverride* o = overrideFor(widen<8>(moving), widen<8>(fixed))) return overrideResult(*o, widen<8>(moving));
    }
    if (!blocking_) return kFeasibleNoDirection;
    for (int d = 0; d < blocking_->directionCount(); ++d)
      if (blocking_->free(d, moving, fixed)) return d;
    return kInfeasible;
  }

 private:
  int overrideResult(const SplitOverride& o, const PartSet& moving) const;
  Predicate predicate_;
  const std::vector<SplitOverride>* overrides_ = nullptr;
  const DirectionSet* directions_ = nullptr;
  const DirectionalBlocking* blocking_ = nullptr;
};

}  // namespace asmplan
