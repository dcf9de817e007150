// What a robot program needs of each step of a plan: which subassembly
// moves, the way it travels (a unit vector), whether it screws, and the
// poses of its parts before and after the step. Taken from the plan's
// storyboard (core/animation/Storyboard), the motion the animation plays, and written
// in the product's frame with the rest of the step's subassembly in its
// assembled pose (the fixture's frame), so that the poses do not depend on
// where the animation laid the parts out.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "core/graph/AndOrGraph.hpp"
#include "core/search/Plan.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

struct PartMotion {
  int part = 0;
  Eigen::Isometry3d before = Eigen::Isometry3d::Identity(), after = Eigen::Isometry3d::Identity();
};

struct StepMotion {
  std::uint32_t hyperarc = 0;
  PartSet moving;                 // the parts that move (one child, or a group's parts)
  Eigen::Vector3d travel = Eigen::Vector3d::UnitZ();  // unit: the way they move during the step
  double distance = 0;            // how far, in the product's units
  // A release step then steps aside, out of the way of the steps after it:
  // a second leg across `travel` (zero for joins).
  Eigen::Vector3d aside = Eigen::Vector3d::Zero();
  double asideDistance = 0;
  bool screw = false;             // turns about `travel` through `axisPoint` as it advances
  Eigen::Vector3d axisPoint = Eigen::Vector3d::Zero();
  double turns = 0;
  std::vector<PartMotion> parts;  // the moving parts, in product order
};

enum class MotionKind { Assembly, Disassembly };

// One entry per hyperarc of the plan, in the order of plan.steps. Assembly
// (and recovery): each step joins, the moving side arriving; Disassembly
// (release): each step splits, the moving side leaving.
std::vector<StepMotion> stepMotions(const AndOrGraph& g, const Product& p, const Plan& plan, MotionKind kind);

}  // namespace asmplan
