// The animation's storyboard, without GL: poses at the start and the end,
// parallel steps overlapping, and no two parts colliding at sampled times
// (FCL on meshes eroded by half the contact tolerance, as for blocking).
#include "core/animation/Storyboard.hpp"

#include <gtest/gtest.h>

#include "core/mesh/CollisionQueries.hpp"
#include "core/mesh/MeshErosion.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/search/PlanSearch.hpp"
#include "tests/support/SimpleProduct.hpp"

namespace asmplan {
namespace {

using test::simple_product::g;
using test::simple_product::p;

Plan planOf(std::vector<std::uint32_t> arcs, PlanDirection dir = PlanDirection::Assembly) {
  return makePlan(g(), hyperarcCosts(g(), p(), dir == PlanDirection::Assembly ? CostKind::Assembly : CostKind::Disassembly),
                  std::move(arcs), dir);
}

// Each part's eroded mesh in its own frame.
std::vector<std::shared_ptr<const CollisionModel>> models() {
  std::vector<std::shared_ptr<const CollisionModel>> out;
  for (const auto& part : p().parts) {
    const TriangleMesh m = erode(*part.mesh, p().contactTolerance / 2);
    out.push_back(collisionQueries().model(m.vertices, m.triangles, BoundingVolume::ObbRss));
  }
  return out;
}

// The first sampled time at which two parts collide, or -1.
double firstCollision(const Storyboard& sb) {
  static const auto ms = models();
  const int n = p().partCount();
  for (int k = 0; k <= 240; ++k) {
    const double t = sb.duration * k / 240.0;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        if (collisionQueries().collide(*ms[i], sb.pose(p(), i, t), *ms[j], sb.pose(p(), j, t), {}, nullptr)) {
          ADD_FAILURE() << p().parts[i].name << " and " << p().parts[j].name << " collide at t=" << t;
          return t;
        }
      }
  }
  return -1;
}

double gapToAssembled(const Storyboard& sb, double t) {
  double worst = 0;
  for (int i = 0; i < p().partCount(); ++i)
    worst = std::max(worst, (sb.pose(p(), i, t).matrix() - p().parts[i].pose.matrix()).norm());
  return worst;
}

TEST(Storyboard, EveryTreeAssemblesFromAnExplodedLayoutWithoutCollisions) {
  // The eight trees of the simple product, including both optimal ones.
  const std::vector<std::vector<std::uint32_t>> trees{{0, 7, 14}, {3, 6, 11}, {1, 10, 14}, {2, 11, 13},
                                                      {0, 8, 13}, {0, 9, 13}, {3, 4, 12}, {3, 5, 10}};
  for (const auto& t : trees) {
    const Storyboard sb = assemblyStoryboard(g(), p(), planOf(t));
    EXPECT_LT(gapToAssembled(sb, sb.duration), 1e-9) << "final poses are the assembled ones";
    EXPECT_GT(gapToAssembled(sb, 0), 1.0) << "parts start apart";
    EXPECT_EQ(firstCollision(sb), -1);
    EXPECT_EQ(sb.steps.size(), 3u);
  }
}

TEST(Storyboard, ParallelStepsOverlapAndDependentOnesFollow) {
  const Storyboard sb = assemblyStoryboard(g(), p(), planOf({1, 10, 14}));
  ASSERT_EQ(sb.steps.size(), 3u);
  // h10 (cap|stick) and h14 (receptacle|handle) are independent; h1 joins their results.
  const auto& a = sb.steps[0];
  const auto& b = sb.steps[1];
  const auto& c = sb.steps[2];
  EXPECT_LT(std::max(a.start, b.start), std::min(a.end, b.end)) << "parallel steps overlap";
  EXPECT_GE(c.start, std::max(a.end, b.end));
  EXPECT_EQ(c.hyperarc, 1u);
  // Durations follow the weights: the screw (weight 4) lasts longer than the placement (weight 1).
  const StoryStep& screw = a.hyperarc == 14 ? a : b;
  const StoryStep& place = a.hyperarc == 14 ? b : a;
  EXPECT_GT(screw.end - screw.start, place.end - place.start);
  EXPECT_TRUE(screw.screw);
  EXPECT_FALSE(place.screw);
  EXPECT_EQ(sb.stepAt((screw.start + screw.end) / 2) >= 0, true);
}

TEST(Storyboard, HeldSubassembliesMoveAsOneRigidBody) {
  const Storyboard sb = assemblyStoryboard(g(), p(), planOf({1, 10, 14}));
  const StoryStep& last = sb.steps[2];
  const double t = (last.start + last.end) / 2;
  // cap and stick were joined: their relative pose is the assembled one.
  const int cap = p().partIndex("cap"), stick = p().partIndex("stick");
  const Eigen::Isometry3d rel = sb.pose(p(), cap, t).inverse() * sb.pose(p(), stick, t);
  const Eigen::Isometry3d want = p().parts[cap].pose.inverse() * p().parts[stick].pose;
  EXPECT_LT((rel.matrix() - want.matrix()).norm(), 1e-9);
}

TEST(Storyboard, ScrewsTurnAsTheyAdvance) {
  const Storyboard sb = assemblyStoryboard(g(), p(), planOf({1, 10, 14}));
  const StoryStep& screw = sb.steps[0].hyperarc == 14 ? sb.steps[0] : sb.steps[1];
  const int handle = p().partIndex("handle");
  const Eigen::Isometry3d mid = sb.pose(p(), handle, screw.start + 0.3 * (screw.end - screw.start));
  const Eigen::Matrix3d r = (mid * p().parts[handle].pose.inverse()).rotation();
  EXPECT_GT((r - Eigen::Matrix3d::Identity()).norm(), 1e-3) << "turned mid-way";
  EXPECT_LT(((r * screw.direction) - screw.direction).norm(), 1e-9) << "about its axis";
}

TEST(Storyboard, ReleaseTakesTheFreedPartOut) {
  for (const std::string name : {"cap", "stick", "receptacle", "handle", "cap+handle"}) {
    const PartSet part = parsePartSet(p(), name, "test", "");
    PlanOptions o;
    o.all = true;
    const PlanResult r = releasePlans(g(), p(), part, o);
    ASSERT_EQ(r.status, PlanStatus::Solved);
    for (const Plan& plan : r.plans) {
      const Storyboard sb = releaseStoryboard(g(), p(), plan, part);
      EXPECT_LT(gapToAssembled(sb, 0), 1e-9) << "it starts assembled";
      EXPECT_EQ(sb.steps.back().kind, StoryStep::Lift);
      EXPECT_EQ(sb.highlighted, part);
      EXPECT_EQ(firstCollision(sb), -1) << name;
      part.forEach([&](int i) {
        EXPECT_GT((sb.pose(p(), i, sb.duration).translation() - p().parts[i].pose.translation()).norm(), 1.0) << name;
      });
    }
  }
}

// The cheapest recoveries from a configuration "a+b,c,...".
PlanResult recoveryFrom(const std::string& config) {
  std::vector<std::uint32_t> ids;
  for (const auto& b : parseConfiguration(p(), config, "test", ""))
    ids.push_back(static_cast<std::uint32_t>(g().findNode(b)));
  return recoveryPlans(g(), p(), ids, {});
}

TEST(Storyboard, RecoveryFallsApartThenFinishes) {
  const PlanResult r = recoveryFrom("cap+stick,receptacle,handle");
  ASSERT_EQ(r.status, PlanStatus::Solved);
  const Storyboard sb = recoveryStoryboard(g(), p(), r.plans[0], p().allParts());
  EXPECT_EQ(sb.steps.front().kind, StoryStep::FallApart);
  EXPECT_LT(gapToAssembled(sb, 0), 1e-9) << "assembled before the error";
  EXPECT_GT(gapToAssembled(sb, sb.fallEnd), 1.0) << "apart after it";
  EXPECT_LT(gapToAssembled(sb, sb.duration), 1e-9) << "assembled again at the end";
  // The pose is continuous where the fall hands over to the joins.
  for (int i = 0; i < p().partCount(); ++i)
    EXPECT_LT((sb.pose(p(), i, sb.fallEnd - 1e-9).matrix() - sb.pose(p(), i, sb.fallEnd + 1e-9).matrix()).norm(), 1e-5);
  // cap and stick stay together: one block.
  const int cap = p().partIndex("cap"), stick = p().partIndex("stick");
  const double t = sb.fallEnd;
  const Eigen::Isometry3d rel = sb.pose(p(), cap, t).inverse() * sb.pose(p(), stick, t);
  EXPECT_LT((rel.matrix() - (p().parts[cap].pose.inverse() * p().parts[stick].pose).matrix()).norm(), 1e-9);
  EXPECT_EQ(firstCollision(sb), -1);
}

// The error of concepts §7: cap+stick+receptacle falls apart into cap+stick
// and receptacle while the handle waits beside it.
TEST(Storyboard, RecoveryStartsFromTheBlockThatFellApart) {
  const PlanResult r = recoveryFrom("cap+stick,receptacle,handle");
  ASSERT_EQ(r.status, PlanStatus::Solved);
  const PartSet broken = parsePartSet(p(), "cap+stick+receptacle", "test", "");
  const Storyboard sb = recoveryStoryboard(g(), p(), r.plans[0], broken);
  ASSERT_EQ(sb.steps.front().kind, StoryStep::FallApart);
  EXPECT_TRUE(sb.steps.front().moving == broken);
  const auto moved = [&](int i, double t) { return (sb.pose(p(), i, t).matrix() - p().parts[i].pose.matrix()).norm(); };
  const int handle = p().partIndex("handle");
  for (double t : {0.0, sb.fallStart, (sb.fallStart + sb.fallEnd) / 2, sb.fallEnd}) {
    // The handle sits where the recovery starts it, before, during and after the fall.
    EXPECT_LT((sb.pose(p(), handle, t).matrix() - sb.pose(p(), handle, sb.fallEnd).matrix()).norm(), 1e-9) << t;
    EXPECT_GT(moved(handle, t), 1.0) << t;
  }
  // The block is assembled until it falls, and apart after.
  for (const char* name : {"cap", "stick", "receptacle"}) {
    const int i = p().partIndex(name);
    EXPECT_LT(moved(i, 0), 1e-9) << name;
    EXPECT_LT(moved(i, sb.fallStart), 1e-9) << name;
  }
  EXPECT_GT(moved(p().partIndex("receptacle"), sb.fallEnd) + moved(p().partIndex("cap"), sb.fallEnd), 1.0);
  EXPECT_LT(gapToAssembled(sb, sb.duration), 1e-9) << "assembled at the end";
  EXPECT_EQ(firstCollision(sb), -1);
}

}  // namespace
}  // namespace asmplan
