// Pairs that no plan can separate (core/feasibility/Interlock.hpp): a pin with a head
// at each end through a ring is interlocked without any overlap; the planner
// refuses it at once, saying how far the pin goes and where it meets the
// ring, and plans it once product.json says the pin leaves along -z.
#include "core/feasibility/Interlock.hpp"

#include <gtest/gtest.h>

#include "core/search/PlanSearch.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

// The ring: a plate of radius 25 from z 0 to 5 with a hole of radius 5.
// The pin: a shank of radius 4 through it, a head of radius 7 below it
// (top at z -10) and one above it (bottom at z 20). It goes 10 up or 15
// down before a head meets the ring, and 1 sideways.
Product pinThroughRing() {
  const auto pin = test::lathe({{0, -14}, {7, -14}, {7, -10}, {4, -10}, {4, 20}, {7, 20}, {7, 24}, {0, 24}}, 48);
  const auto ring = test::lathe({{5, 0}, {25, 0}, {25, 5}, {5, 5}}, 48);
  Product p = test::meshProduct({{"pin", pin}, {"ring", ring}});
  test::addLiaison(p, "pin", "ring", Joint{});  // they do not touch: the liaison is the designer's
  return p;
}

TEST(Interlock, PinWithTwoHeadsThroughARingCannotBeSeparated) {
  const Product p = pinThroughRing();
  const ProductAnalysis a(p);
  ASSERT_EQ(a.inseparablePairs().size(), 1u);
  EXPECT_EQ(a.inseparablePairs()[0], std::make_pair(0, 1));
  EXPECT_TRUE(a.blocking()->overlaps().empty());  // an interlock, not an overlap

  const InterlockMove mv = farthestMove(p, 0, 1);
  EXPECT_EQ(mv.moving, 0);  // the pin, the smaller part
  EXPECT_LT((mv.direction - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9);
  EXPECT_NEAR(mv.travel, 15, 0.05);
  EXPECT_NEAR(mv.where.z(), 5, 0.2);  // on the ring's top face
  EXPECT_LE(Eigen::Vector2d(mv.where.x(), mv.where.y()).norm(), 7.1);  // under the upper head

  const BuildResult r = a.buildGraph();
  EXPECT_EQ(r.status, BuildStatus::NotAssemblable);
  EXPECT_NE(r.message.find("pin and ring interlock"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("15.0 along [0.000, 0.000, -1.000]"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("\"leaves\": {\"part\": \"pin\", \"along\": [0.000, 0.000, -1.000]}"), std::string::npos)
      << r.message;
}

TEST(Interlock, DeclaredWayOutMakesItPlan) {
  Product p = pinThroughRing();
  p.liaisons[0].hasLeaves = true;
  p.liaisons[0].leavesPart = 0;
  p.liaisons[0].leavesAlong = Eigen::Vector3d(0, 0, -1);
  const ProductAnalysis a(p);
  EXPECT_TRUE(a.inseparablePairs().empty());
  const DirectionalBlocking& b = *a.blocking();
  const int down = a.directions().find(Eigen::Vector3d(0, 0, -1)), up = a.directions().find(Eigen::Vector3d(0, 0, 1));
  EXPECT_FALSE(b.blockers(down, 0).test(1));  // the pin leaves the ring downwards
  EXPECT_FALSE(b.blockers(up, 1).test(0));    // and the ring the pin upwards
  EXPECT_TRUE(b.blockers(up, 0).test(1));     // the other ways stay blocked
  const BuildResult r = a.buildGraph();
  ASSERT_EQ(r.status, BuildStatus::Complete) << r.message;
  EXPECT_EQ(bestAssemblyPlans(r.graph, p, {}).status, PlanStatus::Solved);
}

// The same pair without a liaison between them, both held by a frame: the
// advice is an entry of the top-level "leaves", and with it the pin leaves.
TEST(Interlock, UnliaisedPairTakesATopLevelWayOut) {
  const auto pin = test::lathe({{0, -14}, {7, -14}, {7, -10}, {4, -10}, {4, 20}, {7, 20}, {7, 24}, {0, 24}}, 48);
  const auto ring = test::lathe({{5, 0}, {25, 0}, {25, 5}, {5, 5}}, 48);
  Product p = test::meshProduct({{"pin", pin}, {"ring", ring}, {"frame", test::box({100, 0, 0}, {110, 10, 10})}});
  test::addLiaison(p, "pin", "frame");
  test::addLiaison(p, "ring", "frame");
  {
    const ProductAnalysis a(p);
    ASSERT_EQ(a.inseparablePairs().size(), 1u);
    EXPECT_NE(a.inseparableReason().find("add {\"part\": \"pin\", \"from\": \"ring\", \"along\": [0.000, 0.000, "
                                         "-1.000]} to the product's \"leaves\""),
              std::string::npos)
        << a.inseparableReason();
  }
  p.waysOut.push_back({0, 1, Eigen::Vector3d(0, 0, -1)});
  const ProductAnalysis a(p);
  EXPECT_TRUE(a.inseparablePairs().empty());
  const int down = a.directions().find(Eigen::Vector3d(0, 0, -1)), up = a.directions().find(Eigen::Vector3d(0, 0, 1));
  EXPECT_FALSE(a.blocking()->blockers(down, 0).test(1));
  EXPECT_FALSE(a.blocking()->blockers(up, 1).test(0));
  EXPECT_TRUE(a.blocking()->blockers(up, 0).test(1));
}

TEST(Interlock, DeepOverlapIsInseparableAndNamedAsAnOverlap) {
  Product p = test::meshProduct({{"a", test::box({0, 0, 0}, {10, 10, 10})}, {"b", test::box({5, 0, 0}, {15, 10, 10})}});
  test::addLiaison(p, "a", "b");
  const ProductAnalysis a(p);
  ASSERT_EQ(a.inseparablePairs().size(), 1u);
  const std::string why = a.inseparableReason();
  EXPECT_NE(why.find("a and b interpenetrate"), std::string::npos) << why;
  EXPECT_NE(why.find("\"overlap\": \"ignore\""), std::string::npos) << why;
}

TEST(Interlock, AllowingSplitOverrideSeparatesThePair) {
  Product p = pinThroughRing();
  SplitOverride o;
  o.first = PartSet::single(0);
  o.second = PartSet::single(1);
  o.feasible = true;
  o.reason = "the pin is drawn out by hand";
  p.splitOverrides.push_back(o);
  const ProductAnalysis a(p);
  EXPECT_TRUE(a.inseparablePairs().empty());
  EXPECT_EQ(a.buildGraph().status, BuildStatus::Complete);
}

}  // namespace
}  // namespace asmplan
