// The blocking relations' cache: a relation read back is the one computed,
// every input of the computation names another file, and a cache that is
// damaged or cannot be written never changes an answer.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/feasibility/BlockingCache.hpp"
#include "core/io/ProductLoader.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;

void expectSame(const DirectionalBlocking& a, const DirectionalBlocking& b) {
  ASSERT_EQ(a.partCount(), b.partCount());
  ASSERT_EQ(a.directionCount(), b.directionCount());
  for (int d = 0; d < a.directionCount(); ++d)
    for (int i = 0; i < a.partCount(); ++i) EXPECT_EQ(a.blockers(d, i), b.blockers(d, i)) << d << " " << i;
  EXPECT_EQ(a.overlaps(), b.overlaps());
  ASSERT_EQ(a.shallowOverlaps().size(), b.shallowOverlaps().size());
  for (std::size_t k = 0; k < a.shallowOverlaps().size(); ++k) {
    EXPECT_EQ(a.shallowOverlaps()[k].a, b.shallowOverlaps()[k].a);
    EXPECT_EQ(a.shallowOverlaps()[k].b, b.shallowOverlaps()[k].b);
    EXPECT_EQ(a.shallowOverlaps()[k].depth, b.shallowOverlaps()[k].depth);
  }
  ASSERT_EQ(a.fits().size(), b.fits().size());
  for (std::size_t k = 0; k < a.fits().size(); ++k) {
    EXPECT_EQ(a.fits()[k].a, b.fits()[k].a);
    EXPECT_EQ(a.fits()[k].inner, b.fits()[k].inner);
    EXPECT_EQ(a.fits()[k].depth, b.fits()[k].depth);
  }
  EXPECT_EQ(a.ignoredOverlaps(), b.ignoredOverlaps());
  EXPECT_EQ(a.sweepsTested(), b.sweepsTested());
}

// Every list of the relation holds something: a pin fitted in a sleeve, two
// blocks that overlap a little, and two that overlap by a modelling error.
Product everyKindOfPair() {
  Product p = test::meshProduct({{"pin", test::lathe({{0, -5}, {3, -5}, {3, 25}, {0, 25}})},
                                 {"sleeve", test::lathe({{2.5, 0}, {8, 0}, {8, 20}, {2.5, 20}})},
                                 {"left", test::box({20, 0, 0}, {30, 10, 10})},
                                 {"right", test::box({29.5, 0, 0}, {40, 10, 10})},
                                 {"ghost", test::box({20, 4, 4}, {40, 6, 6})}});
  test::addLiaison(p, "pin", "sleeve");
  p.liaisons.back().hasFit = true;
  p.liaisons.back().fit.axis = Eigen::Vector3d::UnitZ();
  test::addLiaison(p, "sleeve", "left");
  test::addLiaison(p, "left", "right");
  test::addLiaison(p, "right", "ghost");
  p.liaisons.back().overlapIgnored = true;
  return p;
}

TEST(BlockingCache, ARelationReadBackIsTheOneComputed) {
  const BlockingCache cache(test::tempDir() / "cache", "test");
  for (const Product& p : {loadProduct(test::simpleProductDir().string()), everyKindOfPair()}) {
    const DirectionSet dirs = candidateDirections(p);
    const DirectionalBlocking computed = DirectionalBlocking::compute(p, dirs);
    EXPECT_FALSE(cache.find(p, dirs));
    expectSame(cache.blocking(p, dirs, 2), computed);  // computed, and kept
    ASSERT_TRUE(fs::exists(cache.fileFor(p, dirs)));
    const auto read = cache.find(p, dirs);
    ASSERT_TRUE(read);
    expectSame(*read, computed);
    expectSame(cache.blocking(p, dirs, 1), computed);
  }
  const Product kinds = everyKindOfPair();
  const DirectionalBlocking b = DirectionalBlocking::compute(kinds, candidateDirections(kinds));
  EXPECT_EQ(b.fits().size(), 1u);
  EXPECT_EQ(b.shallowOverlaps().size(), 1u);
  EXPECT_EQ(b.ignoredOverlaps().size(), 1u);
}

TEST(BlockingCache, EveryInputOfTheComputationNamesAnotherFile) {
  const BlockingCache cache(test::tempDir() / "cache", "test");
  const Product base = everyKindOfPair();
  const DirectionSet dirs = candidateDirections(base);
  const fs::path file = cache.fileFor(base, dirs);
  EXPECT_EQ(cache.fileFor(base, dirs), file);
  EXPECT_EQ(file.parent_path(), cache.folder());
  auto differs = [&](const char* what, const Product& p, const DirectionSet& d, const BlockingCache& c) {
    EXPECT_NE(c.fileFor(p, d).filename(), file.filename()) << what;
  };
  const BlockingCache other(cache.folder(), "another build");
  differs("program", base, dirs, other);
  Product p = base;
  p.contactTolerance = 0.2;
  differs("tolerance", p, dirs, cache);
  p = base;
  p.parts[2].pose.translation().x() += 1e-9;
  differs("pose", p, dirs, cache);
  p = base;
  {
    TriangleMesh m = *p.parts[3].mesh;
    m.vertices[0].z() += 1e-9;
    p.parts[3].mesh = std::make_shared<const TriangleMesh>(m);
  }
  differs("mesh", p, dirs, cache);
  p = base;
  p.liaisons[0].fit.axis = Eigen::Vector3d(0, 1, 1).normalized();
  differs("fit axis", p, dirs, cache);
  p = base;
  p.liaisons[0].fit.point.x() = 1;
  differs("fit point", p, dirs, cache);
  p = base;
  p.liaisons[0].fit.inside = 1;
  differs("fit inner part", p, dirs, cache);
  p = base;
  p.liaisons[0].hasFit = false;
  differs("no fit", p, dirs, cache);
  p = base;
  p.liaisons[3].overlapIgnored = false;
  differs("overlap", p, dirs, cache);
  p = base;
  p.waysOut.push_back({2, 1, Eigen::Vector3d::UnitZ()});
  differs("way out", p, dirs, cache);
  DirectionSet more = dirs;
  more.add(Eigen::Vector3d(1, 1, 0));
  differs("directions", base, more, cache);
  // What the relation does not depend on leaves the name as it is.
  p = base;
  p.parts[0].name = "peg";
  p.parts[0].colour = {1, 0, 0};
  EXPECT_EQ(cache.fileFor(p, dirs), file);
}

TEST(BlockingCache, ADamagedFileIsComputedAnewAndReplaced) {
  const BlockingCache cache(test::tempDir() / "cache", "test");
  const Product p = everyKindOfPair();
  const DirectionSet dirs = candidateDirections(p);
  const DirectionalBlocking computed = cache.blocking(p, dirs, 2);
  const fs::path file = cache.fileFor(p, dirs);
  const std::string whole = test::readFile(file);
  for (const std::size_t at : {std::size_t{0}, std::size_t{60}, whole.size() / 2, whole.size() - 1}) {
    std::string damaged = whole;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x20);
    test::writeFile(file, damaged);
    EXPECT_FALSE(cache.find(p, dirs)) << "byte " << at;
  }
  for (const std::size_t size : {std::size_t{0}, std::size_t{7}, whole.size() - 1}) {
    test::writeFile(file, whole.substr(0, size));
    EXPECT_FALSE(cache.find(p, dirs)) << size << " bytes";
  }
  test::writeFile(file, whole + "x");
  EXPECT_FALSE(cache.find(p, dirs));
  expectSame(cache.blocking(p, dirs, 2), computed);
  EXPECT_EQ(test::readFile(file), whole);  // replaced
  // The same bytes under another product's name are not taken for it.
  Product q = p;
  q.contactTolerance = 0.05;
  fs::copy_file(file, cache.fileFor(q, dirs));
  EXPECT_FALSE(cache.find(q, dirs));
}

TEST(BlockingCache, AFolderThatCannotBeWrittenHoldsNothing) {
  const fs::path blocker = test::tempDir() / "not-a-folder";
  test::writeFile(blocker, "a file where the cache's folder would be\n");
  const BlockingCache cache(blocker / "cache", "test");
  const Product p = loadProduct(test::simpleProductDir().string());
  const DirectionSet dirs = candidateDirections(p);
  expectSame(cache.blocking(p, dirs, 2), DirectionalBlocking::compute(p, dirs));
  EXPECT_FALSE(cache.find(p, dirs));
  EXPECT_EQ(test::readFile(blocker), "a file where the cache's folder would be\n");
}

TEST(BlockingCache, TheFolderKeepsTheMostRecentlyUsedRelations) {
  const fs::path folder = test::tempDir() / "cache";
  const Product p = everyKindOfPair();
  const DirectionSet dirs = candidateDirections(p);
  const DirectionalBlocking b = DirectionalBlocking::compute(p, dirs);
  const BlockingCache first(folder, "build 0"), second(folder, "build 1");
  first.keep(p, dirs, b);
  second.keep(p, dirs, b);
  const auto old = fs::file_time_type::clock::now() - std::chrono::hours(24);
  fs::last_write_time(first.fileFor(p, dirs), old);
  fs::last_write_time(second.fileFor(p, dirs), old);
  ASSERT_TRUE(first.find(p, dirs));  // used again: now the most recent
  for (int k = 2; k <= BlockingCache::kMaxFiles; ++k) BlockingCache(folder, "build " + std::to_string(k)).keep(p, dirs, b);
  int files = 0;
  for (const auto& e : fs::directory_iterator(folder)) files += e.path().extension() == ".blocking";
  EXPECT_EQ(files, BlockingCache::kMaxFiles);
  EXPECT_TRUE(fs::exists(first.fileFor(p, dirs)));
  EXPECT_FALSE(fs::exists(second.fileFor(p, dirs)));
  for (const auto& e : fs::directory_iterator(folder)) EXPECT_EQ(e.path().extension(), ".blocking") << e.path();
}

}  // namespace
}  // namespace asmplan
