#include "core/support/LargeArray.hpp"

#include <cstdint>

#include <gtest/gtest.h>

namespace asmplan {
namespace {

TEST(LargeArray, GrowsKeepingItsElements) {
  LargeArray<std::uint32_t> a;
  EXPECT_TRUE(a.empty());
  for (std::uint32_t i = 0; i < 3'000'000; ++i) a.push_back(i * 7);
  ASSERT_EQ(a.size(), 3'000'000u);
  for (std::uint32_t i = 0; i < a.size(); i += 9973) ASSERT_EQ(a[i], i * 7);
  EXPECT_GE(a.capacityBytes(), a.size() * sizeof(std::uint32_t));
  a.shrinkToFit();
  EXPECT_LT(a.capacityBytes(), a.size() * sizeof(std::uint32_t) + 4096);
  EXPECT_EQ(a[2'999'999], 2'999'999u * 7);
}

TEST(LargeArray, ResizeZeroFillsAndCopiesAreDeep) {
  LargeArray<std::uint16_t> a;
  a.resize(10);
  for (auto x : a) EXPECT_EQ(x, 0);
  a[3] = 42;
  LargeArray<std::uint16_t> b = a;
  b[3] = 7;
  EXPECT_EQ(a[3], 42);
  LargeArray<std::uint16_t> c = std::move(b);
  EXPECT_EQ(c[3], 7);
  EXPECT_EQ(b.size(), 0u);  // NOLINT: moved-from is empty
  a.resize(2);
  a.resize(5);
  EXPECT_EQ(a[4], 0);
  a.clear();
  a.shrinkToFit();
  EXPECT_EQ(a.capacityBytes(), 0u);
}

}  // namespace
}  // namespace asmplan
