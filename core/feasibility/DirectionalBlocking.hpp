// Directional blocking (concepts §3): for every ordered pair of parts (i, j)
// and every candidate direction d, whether j blocks i when i translates along
// d to infinity. Computed once from the meshes with FCL, stored as bitsets.
#pragma once

#include <utility>
#include <vector>

#include "core/feasibility/Directions.hpp"
#include "core/model/PartSet.hpp"
#include "core/model/Product.hpp"
#include "core/support/WorkerThreads.hpp"

namespace asmplan {

// How deep an interpenetration may be, as a share of the smaller part's
// least extent, to count as modelled interference rather than a real overlap.
inline constexpr double kShallowShare = 0.1;

class DirectionalBlocking {
 public:
  // Every part needs a mesh. Touching within p.contactTolerance does not block.
  static DirectionalBlocking compute(const Product& p, const DirectionSet& directions,
                                     unsigned threads = machineThreads());

  int partCount() const { return parts_; }
  int directionCount() const { return dirs_; }
  // The parts that block part i moving along direction d.
  const PartSet& blockers(int d, int i) const { return blockers_[static_cast<std::size_t>(d) * parts_ + i]; }
  // Pairs (i < j) that interpenetrate in the assembled pose by more than the
  // tolerance; such pairs block each other in every direction.
  const std::vector<std::pair<int, int>>& overlaps() const { return overlaps_; }
  // Pairs (i < j) that interpenetrate a little (modelled interference such
  // as threads or press fits): they are tested as fitting with zero
  // clearance, each mesh shrunk by half of `depth`.
  struct ShallowOverlap {
    int a, b;
    double depth;
  };
  const std::vector<ShallowOverlap>& shallowOverlaps() const { return shallow_; }
  // Deep pairs whose liaison declares a fit (product.json "fit"): tested
  // with `inner` drawn in towards the fit's axis by `depth`.
  struct Fit {
    int a, b, inner;
    double depth;
  };
  const std::vector<Fit>& fits() const { return fits_; }
  // Deep pairs whose liaison says "overlap": "ignore": they never block each other.
  const std::vector<std::pair<int, int>>& ignoredOverlaps() const { return ignored_; }

  // The interpenetrating pairs alone (the first step of compute, without
  // the sweeps): for import, which reads the deep ones as fits.
  struct Overlaps {
    std::vector<std::pair<int, int>> deep;  // what overlaps() returns
    std::vector<ShallowOverlap> shallow;
    std::vector<Fit> fits;
    std::vector<std::pair<int, int>> ignored;
  };
  static Overlaps findOverlaps(const Product& p);
  // Number of pair-direction sweeps that reached FCL (the others were culled).
  long long sweepsTested() const { return sweeps_; }

  // Whether `moving` can leave `fixed` along d: no part of `moving` is
  // blocked by a part of `fixed`. A few word operations per moving part.
  template <int W>
  bool free(int d, const BasicPartSet<W>& moving, const BasicPartSet<W>& fixed) const {
    const PartSet* row = &blockers_[static_cast<std::size_t>(d) * parts_];
    bool blocked = false;
    moving.forEach([&](int i) {
      if (!blocked) blocked = widen<W>(row[i]).intersects(fixed);
    });
    return !blocked;
  }

 private:
  friend class BlockingCache;  // reads and writes the fields below (core/feasibility/BlockingCache.hpp)

  int parts_ = 0, dirs_ = 0;
  std::vector<PartSet> blockers_;
  std::vector<std::pair<int, int>> overlaps_;
  std::vector<ShallowOverlap> shallow_;
  std::vector<Fit> fits_;
  std::vector<std::pair<int, int>> ignored_;
  long long sweeps_ = 0;
};

}  // namespace asmplan
