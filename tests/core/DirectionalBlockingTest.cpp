#include "core/feasibility/DirectionalBlocking.hpp"

#include <gtest/gtest.h>

#include "core/io/ProductLoader.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

using Eigen::Vector3d;
using test::box;

struct Blocking {
  Product product;
  DirectionSet dirs;
  DirectionalBlocking b;
  explicit Blocking(Product p) : product(std::move(p)), dirs(candidateDirections(product)),
                                 b(DirectionalBlocking::compute(product, dirs)) {}
  // Whether `blocker` blocks `part` moving along the named direction.
  bool blocks(const std::string& part, const std::string& blocker, const std::string& dir) const {
    int d = -1;
    for (int k = 0; k < dirs.size(); ++k)
      if (dirs.names[k] == dir) d = k;
    EXPECT_GE(d, 0) << dir;
    return b.blockers(d, product.partIndex(part)).test(product.partIndex(blocker));
  }
};

TEST(DirectionalBlocking, PegInHoleLeavesOnlyAlongTheAxis) {
  // A peg of radius 3 in a zero-clearance hole through a block: the peg can
  // slide out along +z and -z, nowhere else.
  const auto peg = test::lathe({{0, -5}, {3, -5}, {3, 15}, {0, 15}});
  const auto block = test::lathe({{3, 0}, {10, 0}, {10, 10}, {3, 10}});
  Blocking k(test::meshProduct({{"peg", peg}, {"block", block}}));
  EXPECT_FALSE(k.blocks("peg", "block", "+z"));
  EXPECT_FALSE(k.blocks("peg", "block", "-z"));
  for (const char* d : {"+x", "-x", "+y", "-y"}) {
    EXPECT_TRUE(k.blocks("peg", "block", d)) << d;
    EXPECT_TRUE(k.blocks("block", "peg", d)) << d;
  }
  EXPECT_TRUE(k.b.overlaps().empty());
}

TEST(DirectionalBlocking, StackedBlocksBlockOnlyDownwards) {
  Blocking k(test::meshProduct({{"bottom", box({0, 0, 0}, {10, 10, 5})}, {"top", box({0, 0, 5}, {10, 10, 10})}}));
  EXPECT_TRUE(k.blocks("top", "bottom", "-z"));
  EXPECT_FALSE(k.blocks("top", "bottom", "+z"));
  // Touching faces do not block a motion that slides along them.
  for (const char* d : {"+x", "-x", "+y", "-y"}) EXPECT_FALSE(k.blocks("top", "bottom", d)) << d;
  EXPECT_TRUE(k.blocks("bottom", "top", "+z"));
  EXPECT_FALSE(k.blocks("bottom", "top", "-z"));
}

// Interpenetration by 0.2 mm (a modelled interference, under a tenth of the
// 5 mm box's height) is tested as a fit with
// zero clearance: the top box still rests on the bottom one. An overlap of
// 3 mm is real and blocks in every direction.
TEST(DirectionalBlocking, ShallowOverlapIsAZeroClearanceFit) {
  Blocking k(test::meshProduct({{"bottom", box({0, 0, 0}, {10, 10, 5})}, {"top", box({0, 0, 4.8}, {10, 10, 10})}}));
  ASSERT_EQ(k.b.shallowOverlaps().size(), 1u);
  EXPECT_TRUE(k.b.overlaps().empty());
  EXPECT_DOUBLE_EQ(k.b.shallowOverlaps()[0].depth, 0.4);  // four tolerances: the first depth tried
  EXPECT_FALSE(k.blocks("top", "bottom", "+z"));
  EXPECT_TRUE(k.blocks("top", "bottom", "-z"));
  EXPECT_FALSE(k.blocks("top", "bottom", "+x"));

  Blocking deep(test::meshProduct({{"bottom", box({0, 0, 0}, {10, 10, 5})}, {"top", box({0, 0, 2}, {10, 10, 10})}}));
  EXPECT_TRUE(deep.b.shallowOverlaps().empty());
  ASSERT_EQ(deep.b.overlaps().size(), 1u);
  for (const char* d : {"+x", "-x", "+y", "-y", "+z", "-z"}) EXPECT_TRUE(deep.blocks("top", "bottom", d)) << d;
}

TEST(DirectionalBlocking, PartTrappedBetweenTwoOthers) {
  // A slider in a channel closed at both ends along x: blocked along +-x by
  // the end walls and along -z by the floor, free upwards.
  Product p = test::meshProduct({{"floor", box({-20, -5, -2}, {20, 5, 0})},
                                 {"left", box({-20, -5, 0}, {-10, 5, 10})},
                                 {"right", box({10, -5, 0}, {20, 5, 10})},
                                 {"slider", box({-10, -5, 0}, {10, 5, 5})}});
  Blocking k(std::move(p));
  EXPECT_TRUE(k.blocks("slider", "right", "+x"));
  EXPECT_FALSE(k.blocks("slider", "left", "+x"));
  EXPECT_TRUE(k.blocks("slider", "left", "-x"));
  EXPECT_TRUE(k.blocks("slider", "floor", "-z"));
  for (const char* part : {"floor", "left", "right"}) EXPECT_FALSE(k.blocks("slider", part, "+z")) << part;
}

TEST(DirectionalBlocking, DistantPartsAndSideBySidePartsDoNotBlock) {
  Blocking k(test::meshProduct({{"a", box({0, 0, 0}, {1, 1, 1})},
                                {"b", box({1, 0, 0}, {2, 1, 1})},
                                {"far", box({0, 50, 0}, {1, 51, 1})}}));
  EXPECT_TRUE(k.blocks("a", "b", "+x"));
  EXPECT_FALSE(k.blocks("a", "b", "-x"));
  for (const char* d : {"+y", "-y", "+z", "-z"}) EXPECT_FALSE(k.blocks("a", "b", d)) << d;
  EXPECT_TRUE(k.blocks("a", "far", "+y"));  // far lies ahead along +y
  EXPECT_FALSE(k.blocks("a", "far", "-y"));
  EXPECT_FALSE(k.blocks("a", "far", "+x"));
}

TEST(DirectionalBlocking, SmallPartInFrontOfALargeFaceBlocks) {
  // The small part never crosses the large part's edges' sweep: only the
  // reverse sweep of its own edges finds the face.
  Blocking k(test::meshProduct({{"plate", box({-50, -50, 0}, {50, 50, 1})}, {"pin", box({0, 0, 10}, {1, 1, 11})}}));
  EXPECT_TRUE(k.blocks("plate", "pin", "+z"));
  EXPECT_TRUE(k.blocks("pin", "plate", "-z"));
  EXPECT_FALSE(k.blocks("plate", "pin", "-z"));
}

TEST(DirectionalBlocking, InterpenetratingPartsAreReported) {
  Blocking k(test::meshProduct({{"a", box({0, 0, 0}, {2, 2, 2})}, {"b", box({1, 1, 1}, {3, 3, 3})}}));
  ASSERT_EQ(k.b.overlaps().size(), 1u);
  for (const char* d : {"+x", "-x", "+y", "-y", "+z", "-z"}) EXPECT_TRUE(k.blocks("a", "b", d)) << d;
}

TEST(DirectionalBlocking, SimpleProductTrapsTheStick) {
  Blocking k(loadProduct(test::simpleProductDir().string()));
  EXPECT_EQ(k.dirs.size(), 6);  // the joint axes are all z
  EXPECT_TRUE(k.blocks("stick", "cap", "+z"));
  EXPECT_TRUE(k.blocks("stick", "handle", "-z"));
  EXPECT_FALSE(k.blocks("stick", "receptacle", "+z"));
  EXPECT_FALSE(k.blocks("stick", "receptacle", "-z"));
  EXPECT_TRUE(k.blocks("stick", "receptacle", "+x"));
  EXPECT_FALSE(k.blocks("cap", "receptacle", "+z"));
  EXPECT_TRUE(k.blocks("cap", "receptacle", "-z"));
  EXPECT_TRUE(k.b.overlaps().empty());
}

}  // namespace
}  // namespace asmplan
