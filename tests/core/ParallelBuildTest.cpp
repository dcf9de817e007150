// The graph built by several threads (BuildOptions::threads) is the one
// thread's, array for array: on the synthetic families at each set width, on
// the simple product's geometry and on the real assemblies, and where a
// limit, the deadline or the progress callback meets the build halfway.
#include <array>
#include <atomic>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/graph/SubsetTable.hpp"
#include "core/io/ProductImport.hpp"
#include "core/model/Synthetic.hpp"
#include "core/support/ThreadCrew.hpp"
#include "tests/support/SimpleProduct.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

// Every array of the two graphs, compared (the first difference reported).
void expectSameGraph(const AndOrGraph& a, const AndOrGraph& b) {
  ASSERT_EQ(a.nodeCount(), b.nodeCount());
  ASSERT_EQ(a.hyperarcCount(), b.hyperarcCount());
  ASSERT_EQ(a.wordsPerSet(), b.wordsPerSet());
  for (std::size_t v = 0; v < a.nodeCount(); ++v) {
    ASSERT_EQ(a.nodeParts(v), b.nodeParts(v)) << "node " << v;
    ASSERT_EQ(a.nodeDof(v), b.nodeDof(v)) << "node " << v;
    ASSERT_EQ(a.firstArc(v), b.firstArc(v)) << "node " << v;
  }
  for (std::size_t h = 0; h < a.hyperarcCount(); ++h) {
    const auto ca = a.arcChildren(h), cb = b.arcChildren(h);
    ASSERT_TRUE(std::equal(ca.begin(), ca.end(), cb.begin(), cb.end())) << "hyperarc " << h;
    ASSERT_EQ(a.arcWeight(h), b.arcWeight(h)) << "hyperarc " << h;
    ASSERT_EQ(a.arcOperation(h), b.arcOperation(h)) << "hyperarc " << h;
    ASSERT_EQ(a.arcMovingChild(h), b.arcMovingChild(h)) << "hyperarc " << h;
    ASSERT_EQ(a.arcMovesTogether(h), b.arcMovesTogether(h)) << "hyperarc " << h;
    ASSERT_EQ(a.arcDirection(h), b.arcDirection(h)) << "hyperarc " << h;
  }
}

// Several threads from the first level of more than one node on, however
// small the graph.
BuildResult buildWith(const ProductAnalysis& a, unsigned threads, BuildOptions o = {}) {
  o.threads = threads;
  o.threadsFromNodes = 0;
  return a.buildGraph(o);
}

void expectSameOutcome(const BuildResult& one, const BuildResult& many) {
  EXPECT_EQ(one.status, many.status);
  EXPECT_EQ(one.message, many.message);
  EXPECT_EQ(one.limit, many.limit);
  EXPECT_EQ(one.nodesFound, many.nodesFound);
  EXPECT_EQ(one.nodesExpanded, many.nodesExpanded);
  EXPECT_EQ(one.hyperarcsMade, many.hyperarcsMade);
  expectSameGraph(one.graph, many.graph);
}

TEST(ParallelBuild, SyntheticFamiliesAreBuiltAsByOneThread) {
  // One, two, four and eight words a set; the direct table (up to 22
  // parts) and the hashed one; sparse, dense and random liaisons.
  std::vector<std::string> specs = {"complete:10", "star:9", "chain:30", "random:20:2:7", "chain:70", "chain:140"};
  if (!test::sanitized()) specs.push_back("chain:257");
  for (const auto& spec : specs) {
    SCOPED_TRACE(spec);
    const ProductAnalysis a(syntheticProduct(spec), 1);
    const BuildResult one = buildWith(a, 1);
    ASSERT_EQ(one.status, BuildStatus::Complete) << one.message;
    for (unsigned threads : {2u, 3u}) expectSameOutcome(one, buildWith(a, threads));
  }
  // By default the threads start once the build has found 1024 nodes:
  // chain:70 (2485) begins on one thread and ends on two.
  const ProductAnalysis chain(syntheticProduct("chain:70"), 1);
  BuildOptions two;
  two.threads = 2;
  expectSameOutcome(buildWith(chain, 1), chain.buildGraph(two));
}

TEST(ParallelBuild, GeometryIsBuiltAsByOneThread) {
  const ProductAnalysis& a = test::simpleAnalysis();
  const BuildResult one = buildWith(a, 1);
  ASSERT_EQ(one.status, BuildStatus::Complete);
  expectSameOutcome(one, buildWith(a, 2));
  expectSameOutcome(one, buildWith(a, 5));
}

// Real assemblies as imported (flat, with gravity where the import finds
// it): two small ones, and the shear mould (126 parts) outside the
// sanitizers.
TEST(ParallelBuild, RealAssembliesAreBuiltAsByOneThread) {
  const auto root = test::sourceRoot() / "../shared/data";
  if (!std::filesystem::exists(root / "aplan")) GTEST_SKIP() << "no " << root << " (the shared data lives beside the repository)";
  for (const char* name : {"aplan/001_bourjault_pen_simple", "more/asap_beam", "aplan/004_shear_mold"}) {
    const auto dir = root / name;
    const auto source = std::filesystem::exists(dir / "manifest.json") ? dir : dir / "meshes";
    if (!test::runsRealAssembly(source)) continue;
    SCOPED_TRACE(name);
    const ProductAnalysis a(importProduct(source.string(), {}).product);
    const BuildResult one = buildWith(a, 1);
    ASSERT_EQ(one.status, BuildStatus::Complete) << one.message;
    expectSameOutcome(one, buildWith(a, 2));
  }
}

// A limit met in the middle of a level stops the build where one thread
// stops it, with the same sizes reached.
TEST(ParallelBuild, LimitsStopItWhereOneThreadStops) {
  const ProductAnalysis a(syntheticProduct("chain:60"), 1);  // 1830 nodes, 35990 hyperarcs
  BuildOptions arcs, nodes, bytes;
  arcs.maxHyperarcs = 30000;
  nodes.maxNodes = 1500;
  bytes.maxBytes = 1e6;
  for (const BuildOptions& o : {arcs, nodes, bytes}) {
    const BuildResult one = buildWith(a, 1, o);
    ASSERT_EQ(one.status, BuildStatus::LimitReached) << one.message;
    EXPECT_GT(one.hyperarcsMade, 0u);
    expectSameOutcome(one, buildWith(a, 2, o));
  }
}

TEST(ParallelBuild, ProgressIsReportedAsByOneThread) {
  const ProductAnalysis a(syntheticProduct("chain:80"), 1);
  auto calls = [&](unsigned threads) {
    std::vector<std::array<std::uint64_t, 3>> seen;
    BuildOptions o;
    o.progress = [&](std::uint64_t expanded, std::uint64_t found, std::uint64_t made) {
      seen.push_back({expanded, found, made});
    };
    EXPECT_EQ(buildWith(a, threads, o).status, BuildStatus::Complete);
    return seen;
  };
  const auto one = calls(1);
  EXPECT_EQ(one.size(), 3u);  // 3240 nodes
  EXPECT_EQ(calls(2), one);
}

TEST(ParallelBuild, DeadlineStopsIt) {
  const ProductAnalysis a(syntheticProduct("chain:120"), 1);
  BuildOptions o;
  o.deadline = Deadline::in(1e-9);
  const BuildResult r = buildWith(a, 2, o);
  EXPECT_EQ(r.status, BuildStatus::TimeLimit);
  EXPECT_EQ(r.graph.nodeCount(), 0u);
}

TEST(ThreadCrew, RunsEachJobOnEveryMemberAndPassesOnItsErrors) {
  ThreadCrew crew(3);
  EXPECT_EQ(crew.members(), 3u);
  for (int round = 0; round < 200; ++round) {
    std::atomic<unsigned> seen{0};
    crew.run([&](unsigned m) { seen.fetch_or(1u << m); });
    ASSERT_EQ(seen.load(), 7u) << "round " << round;
  }
  for (unsigned thrower : {0u, 2u}) {
    std::atomic<int> ran{0};
    EXPECT_THROW(crew.run([&](unsigned m) {
                   ++ran;
                   if (m == thrower) throw std::runtime_error("member");
                 }),
                 std::runtime_error);
    EXPECT_EQ(ran.load(), 3);  // the others still finished their share
  }
  std::atomic<int> after{0};
  crew.run([&](unsigned) { ++after; });
  EXPECT_EQ(after.load(), 3);
  ThreadCrew alone(1);
  unsigned member = 9;
  alone.run([&](unsigned m) { member = m; });
  EXPECT_EQ(member, 0u);
}

// The table's read-only lookup, and its bound on the bytes it will hold.
TEST(SubsetTable, FindReadsWithoutAddingAndBytesAfterBoundsTheGrowth) {
  using Table = SubsetTable<2, false>;
  Table table(100);
  const auto keys = zobristKeys(100);
  auto set = [](std::uint64_t k) {  // the parts of k's bits, and part 99
    BasicPartSet<2> s;
    for (int i = 0; i < 64; ++i)
      if (k >> i & 1) s.set(i);
    s.set(99);
    return s;
  };
  auto key = [&](const BasicPartSet<2>& s) {
    std::uint64_t z = 0;
    s.forEach([&](int i) { z ^= keys[static_cast<std::size_t>(i)]; });
    return z;
  };
  EXPECT_EQ(table.find(set(1), key(set(1))), Table::kUnknown);
  table.state(table.slot(set(1), key(set(1)))) = 42;
  EXPECT_EQ(table.find(set(1), key(set(1))), 42);
  EXPECT_EQ(table.find(set(2), key(set(2))), Table::kUnknown);
  EXPECT_EQ(table.bytesAfter(0), table.bytes());
  std::uint64_t next = 2;
  for (std::size_t more : {1u, 10u, 3000u, 5000u}) {
    const std::size_t bound = table.bytesAfter(more);
    for (std::size_t k = 0; k < more; ++k, ++next) table.state(table.slot(set(next), key(set(next)))) = 0;
    EXPECT_LE(table.bytes(), bound) << more << " more keys";
  }
}

}  // namespace
}  // namespace asmplan
