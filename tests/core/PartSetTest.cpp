#include "core/model/PartSet.hpp"

#include <gtest/gtest.h>

namespace asmplan {
namespace {

TEST(PartSet, SetTestCountAndLowestAcrossWords) {
  PartSet s;
  s.set(3);
  s.set(70);
  s.set(511);
  EXPECT_TRUE(s.test(3));
  EXPECT_TRUE(s.test(70));
  EXPECT_FALSE(s.test(4));
  EXPECT_EQ(s.count(), 3);
  EXPECT_EQ(s.lowest(), 3);
  s.reset(3);
  EXPECT_EQ(s.lowest(), 70);
  EXPECT_EQ(s.indices(), (std::vector<int>{70, 511}));
  EXPECT_EQ(PartSet{}.lowest(), -1);
}

TEST(PartSet, FirstNFillsExactlyNParts) {
  for (int n : {0, 1, 63, 64, 65, 128, 300, 512}) {
    const PartSet s = PartSet::firstN(n);
    EXPECT_EQ(s.count(), n);
    if (n > 0) {
      EXPECT_TRUE(s.test(n - 1));
    }
    if (n < 512) {
      EXPECT_FALSE(s.test(n));
    }
  }
}

TEST(PartSet, SetAlgebra) {
  PartSet a = PartSet::firstN(5), b;
  b.set(3);
  b.set(9);
  EXPECT_EQ((a & b).indices(), std::vector<int>{3});
  EXPECT_EQ((a | b).count(), 6);
  EXPECT_EQ(a.minus(b).indices(), (std::vector<int>{0, 1, 2, 4}));
  EXPECT_TRUE(PartSet::single(2).subsetOf(a));
  EXPECT_FALSE(b.subsetOf(a));
  EXPECT_TRUE(a.intersects(b));
  EXPECT_FALSE(PartSet::single(9).intersects(a));
}

TEST(PartSet, LexOrderComparesSortedIndexLists) {
  auto set = [](std::initializer_list<int> xs) {
    PartSet s;
    for (int x : xs) s.set(x);
    return s;
  };
  EXPECT_TRUE(set({0, 1, 3}).lexLess(set({0, 2, 3})));
  EXPECT_FALSE(set({0, 2, 3}).lexLess(set({0, 1, 3})));
  EXPECT_TRUE(set({0, 3}).lexLess(set({1, 2})));
  EXPECT_TRUE(set({5, 100}).lexLess(set({5, 200})));
  EXPECT_FALSE(set({1, 2}).lexLess(set({1, 2})));
}

TEST(PartSet, WidenKeepsLowWords) {
  PartSet s;
  s.set(1);
  s.set(65);
  const auto narrow = widen<2>(s);
  EXPECT_TRUE(narrow.test(65));
  EXPECT_EQ(widen<8>(narrow), s);
}

}  // namespace
}  // namespace asmplan
