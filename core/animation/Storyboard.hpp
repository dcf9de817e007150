// The animation of a plan as pure data (no GL): a timed list of steps and,
// for any time, the pose of every part. Assembly starts from an exploded
// layout derived from the separation directions: each part sits away from
// its assembled pose by the sum, over the plan's hyperarcs that move it, of
// the direction in which the feasibility check separated it times a
// distance that clears its sibling. Each join then moves the moving
// subassembly back along that direction (a screw turns as it advances, a
// placement settles), held subassemblies move as one rigid body, and the
// steps that the tree allows in parallel play at the same time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/graph/AndOrGraph.hpp"
#include "core/search/Plan.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

struct StoryboardOptions {
  double secondsPerWeight = 0.3;  // a step lasts its weight times this ...
  double minimumStep = 0.8;       // ... but at least this long
  double maximumStep = 4.0;       // ... and at most this long (large subassemblies weigh 90 and more)
  double durationScale = 1.0;     // every duration multiplied by this
  double pause = 0.25;            // between a step and the one that uses its result
  double hold = 1.0;              // the still at the start and at the end
  double gap = 0.15;              // extra separation, as a share of the product's size
  double screwTurns = 2.0;        // turns of a screw while it advances
};

struct StoryStep {
  enum Kind { Join, Split, FallApart, Lift };
  Kind kind = Join;
  std::uint32_t hyperarc = 0;  // Join and Split; unused otherwise
  double start = 0, end = 0;   // seconds
  PartSet moving;              // the parts this step moves
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // the way `moving` leaves (unit)
  double distance = 0;         // how far it is (or goes) away
  // A split then steps aside, out of the way of the motions after it: a
  // second leg across `direction` (zero for joins).
  Eigen::Vector3d side = Eigen::Vector3d::Zero();
  double sideDistance = 0;
  bool screw = false;          // turns about `direction` through `axisPoint`
  Eigen::Vector3d axisPoint = Eigen::Vector3d::Zero();
  double turns = 0;
  int level = 0;               // steps of one level may run together
};

class Storyboard {
 public:
  std::vector<StoryStep> steps;  // by start time
  double duration = 0;
  std::string title;             // "best plan", "release stick", ...
  PartSet highlighted;           // parts to show highlighted (the released part)

  // The global pose of part i at time t (clamped to [0, duration]).
  Eigen::Isometry3d pose(const Product& p, int part, double t) const;

  // The step running at time t, or -1.
  int stepAt(double t) const;

  // Per part, the steps that move it, outermost (latest join) first.
  std::vector<std::vector<int>> chains;
  // FallApart offsets per part (recover: from assembled to the exploded layout).
  std::vector<Eigen::Vector3d> fallOffset;
  double fallStart = 0, fallEnd = 0;
  // The parts of the block that falls apart; the others are apart already,
  // in the blocks they were in when it fell.
  PartSet fallen;
};

// Assembly of an assembly plan (steps are joins).
Storyboard assemblyStoryboard(const AndOrGraph& g, const Product& p, const Plan& plan, const StoryboardOptions& o = {});

// A disassembly plan (release): splits from the root down, each moving child
// leaving along its direction; then `released` is taken out sideways and
// highlighted.
Storyboard releaseStoryboard(const AndOrGraph& g, const Product& p, const Plan& plan, const PartSet& released,
                             const StoryboardOptions& o = {});

// Recovery: the block `broken` (a union of blocks of the configuration the
// plan starts from: the whole product, or a subassembly that was assembled)
// falls apart into its blocks, laid out as the recovery plan's exploded
// layout, where the configuration's other blocks already are; then the
// recovery plan joins them all.
Storyboard recoveryStoryboard(const AndOrGraph& g, const Product& p, const Plan& plan, const PartSet& broken,
                              const StoryboardOptions& o = {});

}  // namespace asmplan
