// The steps' motions that plan --json gives the next tool: for every plan of
// the simple product (assembly, release, recovery), each step moves one
// child of its hyperarc along a unit vector the planner found free, and its
// parts' poses before and after are the assembled poses and those poses
// moved back along it.
#include "core/animation/StepMotions.hpp"

#include <gtest/gtest.h>

#include "core/model/PartSetSyntax.hpp"
#include "core/search/PlanSearch.hpp"
#include "tests/support/SimpleProduct.hpp"

namespace asmplan {
namespace {

using test::simple_product::g;
using test::simple_product::p;

void expectSound(const Plan& plan, MotionKind kind, const std::string& what) {
  SCOPED_TRACE(what);
  const std::vector<StepMotion> motions = stepMotions(g(), p(), plan, kind);
  ASSERT_EQ(motions.size(), plan.steps.size());
  for (std::size_t k = 0; k < motions.size(); ++k) {
    const StepMotion& m = motions[k];
    EXPECT_EQ(m.hyperarc, plan.steps[k].hyperarc);
    bool isChild = false;
    for (std::uint32_t c : g().arcChildren(m.hyperarc)) isChild = isChild || g().nodeParts(c) == m.moving;
    EXPECT_TRUE(isChild) << "h" << m.hyperarc << " moves " << p().partSetName(m.moving);
    EXPECT_NEAR(m.travel.norm(), 1.0, 1e-12);
    EXPECT_GT(m.distance, 0);
    if (kind == MotionKind::Assembly) {
      EXPECT_EQ(m.asideDistance, 0);
    } else if (m.asideDistance > 0) {
      EXPECT_NEAR(m.aside.dot(m.travel), 0, 1e-9) << "aside is across the travel";
    }
    ASSERT_EQ(static_cast<int>(m.parts.size()), m.moving.count());
    for (const PartMotion& pm : m.parts) {
      const Eigen::Isometry3d& assembled = p().parts[static_cast<std::size_t>(pm.part)].pose;
      const Eigen::Isometry3d& there = kind == MotionKind::Assembly ? pm.after : pm.before;
      const Eigen::Isometry3d& away = kind == MotionKind::Assembly ? pm.before : pm.after;
      EXPECT_TRUE(there.isApprox(assembled, 1e-9)) << "h" << m.hyperarc << ": not assembled";
      // Away: the assembled pose moved against (assembly) or along (release)
      // the travel; the screws turn whole turns, so no rotation is left.
      const Eigen::Vector3d shift = away.translation() - assembled.translation();
      const double sign = kind == MotionKind::Assembly ? -1 : 1;
      EXPECT_TRUE(shift.isApprox(sign * m.distance * m.travel + m.asideDistance * m.aside, 1e-6))
          << "h" << m.hyperarc << ": moved by " << shift.transpose();
      EXPECT_TRUE(away.linear().isApprox(assembled.linear(), 1e-9));
    }
    // A free direction: the planner's blocking lets the moving side leave
    // the rest of the parent along it (travel for a release, against it for
    // an assembly).
    const Eigen::Vector3d leave = kind == MotionKind::Assembly ? Eigen::Vector3d(-m.travel) : m.travel;
    const int d = test::simpleAnalysis().directions().find(leave);
    ASSERT_GE(d, 0);
    const PartSet rest = g().nodeParts(g().arcParent(m.hyperarc)).minus(m.moving);
    m.moving.forEach([&](int i) { EXPECT_TRUE((test::simpleAnalysis().blocking()->blockers(d, i) & rest).none()); });
  }
}

TEST(StepMotions, EveryPlanOfTheSimpleProductMovesAlongFreeDirections) {
  PlanOptions all;
  all.all = true;
  for (const Plan& plan : bestAssemblyPlans(g(), p(), all).plans) expectSound(plan, MotionKind::Assembly, "best");
  PlanOptions every;
  every.k = 8;
  for (const Plan& plan : bestAssemblyPlans(g(), p(), every).plans) expectSound(plan, MotionKind::Assembly, "k");
  const PartSet stick = parsePartSet(p(), "stick", "test", "");
  for (const Plan& plan : releasePlans(g(), p(), stick, all).plans) expectSound(plan, MotionKind::Disassembly, "release");
}

}  // namespace
}  // namespace asmplan
