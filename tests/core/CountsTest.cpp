#include "core/counting/Counts.hpp"

#include <gtest/gtest.h>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/counting/ModularCounts.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/counting/StateGraph.hpp"
#include "core/model/Synthetic.hpp"
#include "tests/support/BruteForce.hpp"

namespace asmplan {
namespace {

BigInt factorial(int n) {
  BigInt f = 1;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}
BigInt pow2(int n) { return BigInt(1) << n; }
BigInt doubleFactorial(int n) {  // n!!, with (-1)!! = 1
  BigInt f = 1;
  for (int i = n; i > 1; i -= 2) f *= i;
  return f;
}
BigInt bell(int n) {  // Bell triangle
  std::vector<BigInt> row{1};
  for (int i = 1; i < n; ++i) {
    std::vector<BigInt> next{row.back()};
    for (const auto& x : row) next.push_back(next.back() + x);
    row = std::move(next);
  }
  return row.back();
}
BigInt catalan(int n) { return factorial(2 * n) / (factorial(n + 1) * factorial(n)); }

GraphCounts countsOf(const std::string& spec) {
  ProductAnalysis a(syntheticProduct(spec));
  const auto r = a.buildGraph();
  EXPECT_EQ(r.status, BuildStatus::Complete);
  return countAll(r.graph);
}

TEST(Counts, ReferenceValuesOfBellNumbers) {
  EXPECT_EQ(bell(9), 21147);
  EXPECT_EQ(bell(15), BigInt("1382958545"));
}

TEST(Counts, CompleteFamilyClosedForms) {
  for (int n = 1; n <= 15; ++n) {
    const GraphCounts c = countsOf("complete:" + std::to_string(n));
    EXPECT_EQ(c.nodes, (std::uint64_t{1} << n) - 1) << n;
    BigInt arcs = 1;  // (3^n - 2^(n+1) + 1) / 2
    for (int i = 0; i < n; ++i) arcs *= 3;
    EXPECT_EQ(BigInt(c.hyperarcs), (arcs - pow2(n + 1) + 1) / 2) << n;
    EXPECT_EQ(c.trees, doubleFactorial(2 * n - 3)) << n;
    EXPECT_EQ(c.sequences, factorial(n) * factorial(n - 1) / pow2(n - 1)) << n;
    EXPECT_EQ(c.states, bell(n)) << n;
  }
}

TEST(Counts, ChainFamilyClosedForms) {
  for (int n = 1; n <= 15; ++n) {
    const GraphCounts c = countsOf("chain:" + std::to_string(n));
    EXPECT_EQ(c.nodes, static_cast<std::uint64_t>(n * (n + 1) / 2)) << n;
    std::uint64_t arcs = 0;
    for (int k = 1; k <= n; ++k) arcs += static_cast<std::uint64_t>((n - k + 1) * (k - 1));
    EXPECT_EQ(c.hyperarcs, arcs) << n;
    EXPECT_EQ(c.trees, catalan(n - 1)) << n;
    EXPECT_EQ(c.sequences, factorial(n - 1)) << n;
    EXPECT_EQ(c.states, pow2(n - 1)) << n;
  }
}

TEST(Counts, StarFamilyClosedForms) {
  for (int n = 1; n <= 15; ++n) {
    const GraphCounts c = countsOf("star:" + std::to_string(n));
    EXPECT_EQ(BigInt(c.nodes), pow2(n - 1) + n - 1) << n;
    EXPECT_EQ(BigInt(c.hyperarcs), n >= 2 ? BigInt(n - 1) * pow2(n - 2) : BigInt(0)) << n;
    EXPECT_EQ(c.trees, factorial(n - 1)) << n;
    EXPECT_EQ(c.sequences, factorial(n - 1)) << n;
    EXPECT_EQ(c.states, pow2(n - 1)) << n;
  }
}

TEST(Counts, LargeChainCountsAreExactBigIntegers) {
  const GraphCounts c = countsOf("chain:120");
  EXPECT_EQ(c.trees, catalan(119));
  EXPECT_EQ(c.sequences, factorial(119));
  EXPECT_EQ(c.states, pow2(119));
}

// The two 8-part examples of concepts §2 whose AND/OR graph is one tree.
GraphCounts singleTree(const std::function<bool(const PartSet&, const PartSet&)>& allowed) {
  Product p = syntheticProduct("chain:8");
  SplitFeasibility f([&](const PartSet& moving, const PartSet& fixed) {
    return allowed(moving, fixed) ? kFeasibleNoDirection : kInfeasible;
  });
  const auto r = buildAndOrGraph(p, f, DirectionSet{});
  EXPECT_EQ(r.status, BuildStatus::Complete);
  return countAll(r.graph);
}

TEST(Counts, SingleTreeSplittingOffOnePartAtATime) {
  // Only the last part of a subassembly may leave it.
  const GraphCounts c = singleTree([](const PartSet& moving, const PartSet& fixed) {
    return moving.count() == 1 && moving.lowest() > fixed.indices().back();
  });
  EXPECT_EQ(c.nodes, 15u);
  EXPECT_EQ(c.trees, 1);
  EXPECT_EQ(c.sequences, 1);
  // 8 states, not the 9 often quoted (concepts §2): the singletons, then
  // {p1..pk} with the rest single for k = 2..8, one per step of the only
  // sequence.
  EXPECT_EQ(c.states, 8);
}

TEST(Counts, SingleTreeSplittingIntoHalves) {
  const GraphCounts c = singleTree(
      [](const PartSet& moving, const PartSet& fixed) { return moving.count() == fixed.count(); });
  EXPECT_EQ(c.nodes, 15u);
  EXPECT_EQ(c.trees, 1);
  EXPECT_EQ(c.sequences, 80);
  EXPECT_EQ(c.states, 26);
}

// A deterministic pseudo-random feasibility, symmetric in its two sides.
bool hashedFeasible(std::uint32_t a, std::uint32_t b, std::uint64_t seed, int percent) {
  std::uint64_t x = (std::uint64_t{std::min(a, b)} << 32 | std::max(a, b)) ^ seed;
  x ^= x >> 31;
  x *= 0x9E3779B97F4A7C15ull;
  x ^= x >> 29;
  return static_cast<int>(x % 100) < percent;
}

TEST(Counts, MatchBruteForceOnRandomProducts) {
  int checked = 0;
  for (int n = 2; n <= 8; ++n) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const double degree = 1.0 + static_cast<double>((seed * 7 + n) % 5) * 0.5;
      const double maxDegree = n - 1;
      const double minDegree = 2.0 * (n - 1) / n;
      const double d = std::clamp(degree, minDegree, maxDegree);
      Product p = syntheticProduct("random:" + std::to_string(n) + ":" + std::to_string(d) + ":" + std::to_string(seed));
      p.operations = {{"screw", 4, 4}, {"insert", 2, 2}, {"place", 1, 1}};
      for (std::size_t k = 0; k < p.liaisons.size(); ++k) p.liaisons[k].operation = static_cast<int>((k + seed) % 3);
      // A few unstable subassemblies.
      for (std::uint32_t m = 3; m < (1u << n) - 1; m += 7 + static_cast<std::uint32_t>(seed)) {
        if (std::popcount(m) >= 2 && hashedFeasible(m, m, seed, 15)) {
          PartSet s;
          s.w[0] = m;
          p.unstable.push_back(s);
        }
      }
      const int percent = 55 + static_cast<int>(seed % 4) * 10;
      for (int arity : {2, 3}) {
        SplitFeasibility f([&](const PartSet& moving, const PartSet& fixed) {
          return hashedFeasible(static_cast<std::uint32_t>(moving.w[0]), static_cast<std::uint32_t>(fixed.w[0]), seed,
                                percent)
                     ? kFeasibleNoDirection
                     : kInfeasible;
        });
        BuildOptions o;
        o.maxArity = arity;
        const auto r = buildAndOrGraph(p, f, DirectionSet{}, o);
        const auto brute = test::bruteGraph(
            p, [&](test::Mask a, test::Mask b) { return hashedFeasible(a, b, seed, percent); }, arity);
        const test::Mask root = (test::Mask{1} << n) - 1;
        SCOPED_TRACE("n=" + std::to_string(n) + " seed=" + std::to_string(seed) + " arity=" + std::to_string(arity));
        if (brute.nodes.empty()) {
          EXPECT_NE(r.status, BuildStatus::Complete);
          continue;
        }
        ASSERT_EQ(r.status, BuildStatus::Complete);
        const auto& g = r.graph;
        ASSERT_EQ(g.nodeCount(), brute.nodes.size());
        std::vector<test::BruteArc> arcs;
        for (std::size_t h = 0; h < g.hyperarcCount(); ++h) {
          test::BruteArc a{static_cast<test::Mask>(g.nodeParts(g.arcParent(h)).w[0]), {}, g.arcWeight(h)};
          for (auto c : g.arcChildren(h)) a.children.push_back(static_cast<test::Mask>(g.nodeParts(c).w[0]));
          std::sort(a.children.begin(), a.children.end());
          arcs.push_back(a);
        }
        std::sort(arcs.begin(), arcs.end());
        ASSERT_EQ(arcs.size(), brute.arcs.size());
        for (std::size_t k = 0; k < arcs.size(); ++k) {
          EXPECT_EQ(arcs[k].parent, brute.arcs[k].parent);
          EXPECT_EQ(arcs[k].children, brute.arcs[k].children);
          EXPECT_EQ(arcs[k].weight, brute.arcs[k].weight);
        }
        const GraphCounts c = countAll(g);
        EXPECT_EQ(c.trees, test::bruteTrees(brute, root));
        EXPECT_EQ(c.sequences, test::bruteSequences(brute, root));
        EXPECT_EQ(c.states, test::bruteStates(brute, n));
        if (arity == 2) {
          const auto sg = buildStateGraph(g, 1u << 20);
          ASSERT_TRUE(sg);
          EXPECT_EQ(BigInt(sg->configurations.size()), c.states);
          EXPECT_EQ(sg->countPaths(), c.sequences);
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 60);
}

TEST(StateGraph, SimpleShapedChainHasPathsEqualToSequences) {
  ProductAnalysis a(syntheticProduct("complete:5"));
  const auto r = a.buildGraph();
  const auto sg = buildStateGraph(r.graph, 1000);
  ASSERT_TRUE(sg);
  EXPECT_EQ(sg->configurations.size(), 52u);  // B(5)
  EXPECT_EQ(sg->configurations[0].size(), 5u);
  ASSERT_TRUE(sg->final());
  EXPECT_EQ(sg->countPaths(), countSequences(r.graph));
  EXPECT_FALSE(buildStateGraph(r.graph, 51));
}

}  // namespace
}  // namespace asmplan

namespace asmplan {
namespace {

TEST(Counts, MultiModularPathAgreesWithBigIntegers) {
  for (const char* spec : {"complete:1", "complete:2", "complete:9", "chain:2", "chain:60", "chain:150", "star:12",
                           "random:12:3:1", "random:14:2.5:2", "random:16:2.2:3", "chain:30", "random:9:8:4"}) {
    ProductAnalysis a(syntheticProduct(spec));
    const auto r = a.buildGraph();
    const auto m = countTreesAndSequencesModular(r.graph);
    ASSERT_TRUE(m) << spec;
    EXPECT_EQ(m->trees, countTreesBig(r.graph)) << spec;
    EXPECT_EQ(m->sequences, countSequencesBig(r.graph)) << spec;
    EXPECT_EQ(countTrees(r.graph), m->trees) << spec;  // each alone, through the modular path
    EXPECT_EQ(countSequences(r.graph), m->sequences) << spec;
    // The groups of primes after the first take the small nodes' counts
    // from their digits, one worker or a pipeline of several.
    for (unsigned threads : {1u, 3u}) {
      const auto mt = countTreesAndSequencesModular(r.graph, true, true, threads);
      ASSERT_TRUE(mt) << spec;
      EXPECT_EQ(mt->trees, m->trees) << spec << ", " << threads << " threads";
      EXPECT_EQ(mt->sequences, m->sequences) << spec << ", " << threads << " threads";
    }
  }
}

TEST(Counts, MultiModularPathHandlesDeadEndsAndNoPlan) {
  Product p = syntheticProduct("chain:6");
  SplitFeasibility none([](const PartSet&, const PartSet&) { return kInfeasible; });
  const auto r = buildAndOrGraph(p, none, DirectionSet{});
  const auto m = countTreesAndSequencesModular(r.graph);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->trees, 0);
  EXPECT_EQ(m->sequences, 0);
  // p1 and p2 can never be separated, and every plan must separate them:
  // the graph has nodes and hyperarcs but no plan.
  SplitFeasibility keep([](const PartSet& moving, const PartSet& fixed) {
    const PartSet both = moving | fixed;
    return both.test(0) && both.test(1) && moving.test(0) != moving.test(1) ? kInfeasible : kFeasibleNoDirection;
  });
  const auto k = buildAndOrGraph(p, keep, DirectionSet{});
  EXPECT_GT(k.graph.hyperarcCount(), 0u);
  const auto mk = countTreesAndSequencesModular(k.graph);
  ASSERT_TRUE(mk);
  EXPECT_EQ(mk->trees, 0);
  EXPECT_EQ(mk->sequences, 0);
  EXPECT_EQ(countTreesBig(k.graph), 0);
}

}  // namespace
}  // namespace asmplan
