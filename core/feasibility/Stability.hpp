// Stability from geometry: whether a subassembly holds together under
// gravity in the assembled orientation, without an operation. A product
// that names its gravity direction (product.json "stability") has only
// stable subassemblies as nodes: no plan hangs a pin from a block or stands
// pins on a lid.
//
// A subassembly is held by one of its parts, as a fixture or a gripper
// holds it: by the base (the fixture part) when it holds the base, otherwise
// by its largest part (by volume). From the held part, a part stays up when
// a part that stays up lies under it (blocks it moving along gravity, the
// blocking relation the planner computes) or is rigidly joined to it (a
// rigid liaison that is no fastener's seat, or a fit). What does not stay up falls: translating along
// gravity, it meets nothing that stays.
#pragma once

#include <string>
#include <vector>

#include "core/feasibility/DirectionalBlocking.hpp"
#include "core/feasibility/Directions.hpp"
#include "core/model/PartSet.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

class Stability {
 public:
  // Inactive (every connected subassembly stable) without a gravity
  // direction or without geometry. The gravity direction must be one of
  // `directions` (candidateDirections adds it).
  Stability(const Product& p, const DirectionSet& directions, const DirectionalBlocking* blocking);

  bool active() const { return gravity_ >= 0; }
  int gravityDirection() const { return gravity_; }  // index into the directions, or -1

  template <int W>
  bool stable(const BasicPartSet<W>& s) const {
    return !active() || s.count() < 2 || held(s, holder(s)) == s;
  }

  // The part that holds s: the base, or the largest part.
  template <int W>
  int holder(const BasicPartSet<W>& s) const {
    if (base_ >= 0 && s.test(base_)) return base_;
    int best = -1;
    s.forEach([&](int i) {
      if (best < 0 || volume_[static_cast<std::size_t>(i)] > volume_[static_cast<std::size_t>(best)]) best = i;
    });
    return best;
  }

  // What falls out of s (empty when s is stable) and the part that holds
  // the rest.
  struct Fall {
    PartSet falling;
    int heldBy = -1;
  };
  Fall fall(const PartSet& s) const;
  // "pin_left falls along -z out of block (held by block)", or "".
  std::string explain(const Product& p, const PartSet& s) const;

 private:
  // The parts of s that stay up when s is held by part r.
  template <int W>
  BasicPartSet<W> held(const BasicPartSet<W>& s, int r) const {
    BasicPartSet<W> up = BasicPartSet<W>::single(r), frontier = up;
    while (frontier.any()) {
      BasicPartSet<W> next;
      frontier.forEach([&](int i) { next |= widen<W>(supports_[static_cast<std::size_t>(i)]); });
      frontier = (next & s).minus(up);
      up |= frontier;
    }
    return up;
  }

  int gravity_ = -1, base_ = -1;
  std::string gravityName_;
  // supports_[i]: the parts that i keeps up: those it lies under along
  // gravity, and those rigidly joined to it.
  std::vector<PartSet> supports_;
  std::vector<double> volume_;
};

}  // namespace asmplan
