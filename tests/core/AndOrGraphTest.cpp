#include "core/graph/AndOrGraph.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/io/GraphJson.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/model/Synthetic.hpp"
#include "tests/support/SimpleProduct.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

struct Simple : ::testing::Test {
  static ProductAnalysis& analysis() { return test::simpleAnalysis(); }
  static const AndOrGraph& graph() { return test::simpleGraph(); }
  static std::string name(std::size_t node) { return analysis().product().partSetName(graph().nodeParts(node)); }
  // "children" of each hyperarc as "A|B" (smaller id first) -> weight.
  static std::map<std::string, int> weights() {
    std::map<std::string, int> w;
    for (std::size_t h = 0; h < graph().hyperarcCount(); ++h) {
      const auto kids = graph().arcChildren(h);
      w[name(kids[0]) + "|" + name(kids[1])] = graph().arcWeight(h);
    }
    return w;
  }
};

TEST_F(Simple, HasTwelveNodesAndFifteenBinaryHyperarcs) {
  EXPECT_EQ(graph().nodeCount(), 12u);
  EXPECT_EQ(graph().hyperarcCount(), 15u);
  EXPECT_EQ(graph().maxArity(), 2);
  EXPECT_EQ(name(0), "cap+stick+receptacle+handle");
  EXPECT_EQ(graph().nodeDof(0), 1);
  // The subassembly with cap and handle but no stick is never reached: the
  // stick would be trapped.
  EXPECT_LT(graph().findNode(parsePartSet(analysis().product(), "cap+stick+handle", "", "")), 0);
  EXPECT_LT(graph().findNode(parsePartSet(analysis().product(), "cap+receptacle+handle", "", "")), 0);
}

TEST_F(Simple, NodesAreLayeredBySizeInProductOrder) {
  std::vector<std::string> names;
  for (std::size_t n = 0; n < graph().nodeCount(); ++n) names.push_back(name(n));
  EXPECT_EQ(names, (std::vector<std::string>{"cap+stick+receptacle+handle", "cap+stick+receptacle",
                                             "stick+receptacle+handle", "cap+stick", "cap+receptacle",
                                             "stick+receptacle", "stick+handle", "receptacle+handle", "cap", "stick",
                                             "receptacle", "handle"}));
  for (std::size_t n = 0; n < graph().nodeCount(); ++n)
    EXPECT_EQ(graph().findNode(graph().nodeParts(n)), static_cast<long long>(n));
}

TEST_F(Simple, HyperarcWeightsFollowReferenceSection7) {
  auto w = weights();
  EXPECT_EQ(w.size(), 15u);
  EXPECT_EQ(w.at("cap+stick+receptacle|handle"), 5);
  EXPECT_EQ(w.at("stick+receptacle+handle|cap"), 5);
  EXPECT_EQ(w.at("cap+stick|receptacle+handle"), 7);
  EXPECT_EQ(w.at("cap+receptacle|stick+handle"), 7);
  EXPECT_EQ(w.at("stick+receptacle|cap"), 6);     // screw cap onto the tube with the stick in it
  EXPECT_EQ(w.at("stick+receptacle|handle"), 6);
  EXPECT_EQ(w.at("cap+stick|receptacle"), 7);      // cap+stick joined with the bare tube
  EXPECT_EQ(w.at("stick+handle|receptacle"), 7);
  EXPECT_EQ(w.at("cap+receptacle|stick"), 2);      // insert the stick into a one-ended tube
  EXPECT_EQ(w.at("receptacle+handle|stick"), 2);
  EXPECT_EQ(w.at("stick|receptacle"), 2);          // ... or into the bare tube
  EXPECT_EQ(w.at("cap|stick"), 1);                 // seat the stick
  EXPECT_EQ(w.at("stick|handle"), 1);
  EXPECT_EQ(w.at("cap|receptacle"), 4);            // screw onto the bare tube
  EXPECT_EQ(w.at("receptacle|handle"), 4);
}

TEST_F(Simple, EveryHyperarcRecordsItsSeparationDirection) {
  const auto& g = graph();
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h) {
    ASSERT_NE(g.arcDirection(h), kNoDirection);
    const Eigen::Vector3d d = g.directions[g.arcDirection(h)];
    EXPECT_NEAR(std::abs(d.z()), 1.0, 1e-12) << "everything leaves along the axis";
    // The moving child leaves along d: the cap goes up, the handle down.
    const std::string moving = name(g.arcChildren(h)[g.arcMovingChild(h)]);
    if (moving == "cap") {
      EXPECT_GT(d.z(), 0);
    }
    if (moving == "handle") {
      EXPECT_LT(d.z(), 0);
    }
  }
  const std::string op = g.operationNames[g.arcOperation(g.firstArc(0))];
  EXPECT_EQ(op, "screw");
}

TEST_F(Simple, JsonFollowsTheContractAndIsDeterministic) {
  const GraphCounts c = countAll(graph());
  std::ostringstream a, b;
  writeGraphJson(a, graph(), c, analysis().product());
  const BuildResult again = analysis().buildGraph();
  writeGraphJson(b, again.graph, countAll(again.graph), analysis().product());
  EXPECT_EQ(a.str(), b.str());
  const auto j = nlohmann::json::parse(a.str());
  EXPECT_EQ(j["product"], "simple");
  EXPECT_EQ(j["parts"], nlohmann::json({"cap", "stick", "receptacle", "handle"}));
  ASSERT_EQ(j["nodes"].size(), 12u);
  EXPECT_EQ(j["nodes"][0]["id"], 0);
  EXPECT_EQ(j["nodes"][0]["parts"], nlohmann::json({"cap", "stick", "receptacle", "handle"}));
  EXPECT_EQ(j["nodes"][0]["dof"], 1);
  ASSERT_EQ(j["hyperarcs"].size(), 15u);
  const auto& h0 = j["hyperarcs"][0];
  EXPECT_EQ(h0["parent"], 0);
  EXPECT_EQ(h0["operation"], "screw");
  EXPECT_EQ(h0["weight"], 5);
  EXPECT_TRUE(h0["direction"].is_array());
  EXPECT_EQ(j["counts"], nlohmann::json::parse(R"({"nodes": 12, "hyperarcs": 15, "trees": "8",
                                                   "sequences": "10", "states": "11"})"));
}

TEST(AndOrGraph, OverridesForbidAndAllowSplits) {
  Product p = loadProduct(test::simpleProductDir().string());
  // Forbid screwing the cap onto the bare tube; allow pulling the stick out
  // of the closed tube (as if the cap had a hole).
  SplitOverride forbid;
  std::tie(forbid.first, forbid.second) = parseSplit(p, "cap|receptacle", "", "");
  forbid.feasible = false;
  forbid.reason = "the thread needs the stick as a guide";
  SplitOverride allow;
  std::tie(allow.first, allow.second) = parseSplit(p, "stick|cap+receptacle+handle", "", "");
  allow.feasible = true;
  allow.reason = "the cap has a hole";
  allow.direction = Eigen::Vector3d::UnitZ();
  p.splitOverrides = {forbid, allow};
  ProductAnalysis a(std::move(p));
  const BuildResult r = a.buildGraph();
  const auto& g = r.graph;
  const Product& q = a.product();
  // cap+receptacle is still reached (from the root) but cannot be taken apart.
  const long long cr = g.findNode(parsePartSet(q, "cap+receptacle", "", ""));
  ASSERT_GE(cr, 0);
  EXPECT_EQ(g.firstArc(cr), g.lastArc(cr));
  const long long crh = g.findNode(parsePartSet(q, "cap+receptacle+handle", "", ""));
  ASSERT_GE(crh, 0);
  std::ostringstream os;
  writeGraphJson(os, g, countAll(g), q);
  EXPECT_NE(os.str().find("\"override\": \"the cap has a hole\""), std::string::npos);
  EXPECT_NE(os.str().find("\"reason\": \"the thread needs the stick as a guide\""), std::string::npos);
  // The stick leaves along the override's direction.
  bool found = false;
  for (std::uint32_t h = g.firstArc(0); h < g.lastArc(0); ++h) {
    const auto kids = g.arcChildren(h);
    if (g.nodeParts(kids[g.arcMovingChild(h)]) == parsePartSet(q, "stick", "", "")) {
      found = true;
      EXPECT_EQ(g.directions[g.arcDirection(h)], Eigen::Vector3d::UnitZ());
    }
  }
  EXPECT_TRUE(found);
}

TEST(AndOrGraph, UnstableSubassembliesAreNotNodes) {
  Product p = syntheticProduct("complete:4");
  p.unstable.push_back(parsePartSet(p, "p1+p2", "", ""));
  ProductAnalysis a(std::move(p));
  const auto r = a.buildGraph();
  EXPECT_EQ(r.graph.nodeCount(), 14u);
  EXPECT_LT(r.graph.findNode(parsePartSet(a.product(), "p1+p2", "", "")), 0);
}

TEST(AndOrGraph, DisconnectedProductIsNotAssemblable) {
  Product p = syntheticProduct("chain:4");
  p.liaisons.erase(p.liaisons.begin() + 1);  // p2-p3
  ProductAnalysis a(std::move(p));
  const auto r = a.buildGraph();
  EXPECT_EQ(r.status, BuildStatus::NotAssemblable);
  EXPECT_EQ(r.graph.nodeCount(), 0u);
}

TEST(AndOrGraph, LimitsStopTheBuildWithAStatus) {
  ProductAnalysis a(syntheticProduct("complete:10"));
  BuildOptions o;
  o.maxHyperarcs = 1000;
  const auto r = a.buildGraph(o);
  EXPECT_EQ(r.status, BuildStatus::LimitReached);
  EXPECT_NE(r.message.find("1000 hyperarcs"), std::string::npos);
  EXPECT_EQ(r.limit, BuildLimit::Hyperarcs);
}

TEST(AndOrGraph, KConnectorsJoinThreeOrMoreChildren) {
  ProductAnalysis a(syntheticProduct("complete:4"));
  BuildOptions o;
  o.maxArity = 4;
  const auto r = a.buildGraph(o);
  // Every partition of every subset into 2..4 blocks: subsets of size 2 have
  // 1 (6 subsets), of size 3 have S(3,2)+S(3,3) = 4 (4 subsets), the whole
  // has S(4,2)+S(4,3)+S(4,4) = 7+6+1 = 14.
  EXPECT_EQ(r.graph.hyperarcCount(), 6u * 1 + 4u * 4 + 14u);
  EXPECT_EQ(r.graph.maxArity(), 4);
}

TEST(AndOrGraph, WideProductsUseWiderBitsets) {
  for (const char* spec : {"chain:70", "chain:130", "star:9", "chain:300"}) {
    ProductAnalysis a(syntheticProduct(spec));
    const auto r = a.buildGraph();
    ASSERT_EQ(r.status, BuildStatus::Complete) << spec;
    const int n = a.product().partCount();
    if (std::string(spec).rfind("chain", 0) == 0) {
      EXPECT_EQ(r.graph.nodeCount(), static_cast<std::size_t>(n) * (n + 1) / 2) << spec;
    }
    for (std::size_t v = 0; v < r.graph.nodeCount(); v += 97)
      EXPECT_EQ(r.graph.findNode(r.graph.nodeParts(v)), static_cast<long long>(v));
  }
}

// The up-front estimate of the whole product's candidate splits (Knuth's
// estimator of the enumeration): near the closed forms, and a product far
// beyond the limit refused at once with the estimate in the message.
TEST(BuildLimits, SplitEstimateFollowsTheClosedForms) {
  auto estimate = [](const std::string& spec, double limit) {
    ProductAnalysis a(syntheticProduct(spec));
    BuildOptions o;
    o.maxRootSplits = limit;
    return a.buildGraph(o);
  };
  // complete:N: every subset holding the first part is connected: 2^(N-1)
  // of them. Refused just below that, built just above.
  for (int n : {10, 16, 20}) {
    const double exact = std::ldexp(1.0, n - 1);
    const BuildResult refused = estimate("complete:" + std::to_string(n), exact / 2);
    ASSERT_EQ(refused.status, BuildStatus::LimitReached) << n;
    EXPECT_NEAR(refused.splitsEstimated / exact, 1.0, 0.25) << n;
    EXPECT_NE(refused.message.find("candidate splits"), std::string::npos);
    EXPECT_EQ(refused.limit, BuildLimit::Splits);
    if (n <= 16) {
      EXPECT_EQ(estimate("complete:" + std::to_string(n), exact * 2).status, BuildStatus::Complete) << n;
    }
  }
  // chain:N from an end: the N prefixes, exactly (the tree has one path).
  const BuildResult chain = estimate("chain:30", 10);
  ASSERT_EQ(chain.status, BuildStatus::LimitReached);
  EXPECT_DOUBLE_EQ(chain.splitsEstimated, 30.0);
  // complete:60 is refused in milliseconds, not after hours.
  const BuildResult huge = estimate("complete:60", 1e8);
  ASSERT_EQ(huge.status, BuildStatus::LimitReached);
  EXPECT_GT(huge.splitsEstimated, 1e16);
}

// The up-front estimate of the nodes: the connected subassemblies of the
// liaison graph, against their closed forms and against a count by brute
// force; a product beyond --max-nodes or the memory budget refused before
// anything is built.
TEST(BuildLimits, NodeEstimateFollowsTheConnectedSubassemblies) {
  auto refusedWith = [](const std::string& spec, std::uint64_t maxNodes) {
    ProductAnalysis a(syntheticProduct(spec));
    BuildOptions o;
    o.maxNodes = maxNodes;
    return a.buildGraph(o);
  };
  // chain:N: N(N+1)/2, exactly (each enumeration is one path).
  const BuildResult chain = refusedWith("chain:40", 100);
  ASSERT_EQ(chain.status, BuildStatus::LimitReached);
  EXPECT_DOUBLE_EQ(chain.nodesEstimated, 40.0 * 41 / 2);
  EXPECT_EQ(chain.nodesFound, 0u);  // refused before building
  EXPECT_NE(chain.message.find("up to about 820 nodes"), std::string::npos) << chain.message;
  EXPECT_EQ(chain.limit, BuildLimit::Nodes);
  // complete:N: 2^N - 1. star:N: the 2^(N-1) sets with the hub and N-1 leaves.
  for (int n : {10, 14, 18}) {
    const BuildResult c = refusedWith("complete:" + std::to_string(n), 10);
    EXPECT_NEAR(c.nodesEstimated / (std::ldexp(1.0, n) - 1), 1.0, 0.25) << n;
    const BuildResult s = refusedWith("star:" + std::to_string(n), 10);
    EXPECT_NEAR(s.nodesEstimated / (std::ldexp(1.0, n - 1) + n - 1), 1.0, 0.25) << n;
  }
  // Random liaison graphs over 9 parts: the estimate against every subset
  // tested for connectivity.
  std::uint64_t seed = 7;
  for (int trial = 0; trial < 20; ++trial) {
    Product p = syntheticProduct("complete:9");
    std::vector<Liaison> kept;
    for (const auto& l : p.liaisons) {
      seed = seed * 6364136223846793005ull + 1442695040888963407ull;
      if ((seed >> 33) % 3 == 0 || l.b == l.a + 1) kept.push_back(l);  // a path keeps it connected
    }
    p.liaisons = kept;
    const auto adj = p.adjacency();
    double exact = 0;
    for (std::uint32_t m = 1; m < (1u << 9); ++m) {
      PartSet s;
      for (int i = 0; i < 9; ++i)
        if (m >> i & 1) s.set(i);
      exact += isConnected(adj, s) ? 1 : 0;
    }
    ProductAnalysis a(std::move(p));
    BuildOptions o;
    o.maxNodes = 1;
    const BuildResult r = a.buildGraph(o);
    EXPECT_NEAR(r.nodesEstimated / exact, 1.0, 0.2) << trial << ": " << exact;
  }
}

TEST(BuildLimits, MemoryBudgetRefusesUpFrontOrStopsTheBuild) {
  ProductAnalysis a(syntheticProduct("complete:14"));
  BuildOptions o;
  o.maxBytes = 100e3;  // 16383 nodes of 40 bytes do not fit
  const BuildResult early = a.buildGraph(o);
  ASSERT_EQ(early.status, BuildStatus::LimitReached);
  EXPECT_GT(early.nodesEstimated, 10000);
  EXPECT_NE(early.message.find("memory budget"), std::string::npos) << early.message;
  EXPECT_EQ(early.limit, BuildLimit::Memory);
  // The nodes fit, the 2.4 million hyperarcs of 36 bytes do not: refused
  // up front for them (below); with k-connectors, whose hyperarcs are not
  // estimated, stopped on the way, with the sizes it reached.
  o.maxBytes = 8e6;
  const BuildResult refused = a.buildGraph(o);
  ASSERT_EQ(refused.status, BuildStatus::LimitReached);
  EXPECT_GT(refused.hyperarcsEstimated, 2e6);
  EXPECT_EQ(refused.nodesFound, 0u);
  o.maxArity = 3;
  const BuildResult late = a.buildGraph(o);
  ASSERT_EQ(late.status, BuildStatus::LimitReached);
  EXPECT_EQ(late.nodesEstimated, 0);
  EXPECT_GT(late.hyperarcsMade, 100000u);
  EXPECT_LT(late.hyperarcsMade * 36, 8'000'000u);
  EXPECT_NE(late.message.find("outgrew the memory budget of 7.6 MiB"), std::string::npos) << late.message;
  EXPECT_EQ(late.limit, BuildLimit::Memory);
  o.maxArity = 2;
  o.maxBytes = 0;
  EXPECT_EQ(a.buildGraph(o).status, BuildStatus::Complete);
}

// A dense liaison graph defeats the node estimate (complete:20 has a
// million nodes, well within the limits, but 1.7 billion hyperarcs): without
// geometry every split into two connected sides is a hyperarc, and their
// estimate refuses the build at once. It is close to the counts built.
TEST(BuildLimits, DenseGraphIsRefusedUpFrontForItsHyperarcs) {
  ProductAnalysis dense(syntheticProduct("complete:20"));
  const BuildResult r = dense.buildGraph();
  ASSERT_EQ(r.status, BuildStatus::LimitReached);
  EXPECT_EQ(r.nodesFound, 0u) << "refused before building";
  const double exact = (std::pow(3.0, 20) - std::pow(2.0, 21) + 1) / 2;  // 1 742 343 625
  EXPECT_NEAR(r.hyperarcsEstimated / exact, 1.0, 0.15);
  EXPECT_EQ(r.limit, BuildLimit::Hyperarcs);
  EXPECT_NE(r.message.find("the limit of 400000000 hyperarcs"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("--"), std::string::npos) << "the caller names its options: " << r.message;
  BuildOptions o;
  o.maxBytes = 1e9;
  o.maxHyperarcs = 4000000000u;
  const BuildResult budget = ProductAnalysis(syntheticProduct("complete:18")).buildGraph(o);  // 193 million, 7 GB
  ASSERT_EQ(budget.status, BuildStatus::LimitReached);
  EXPECT_NE(budget.message.find("memory budget"), std::string::npos) << budget.message;
  EXPECT_EQ(budget.limit, BuildLimit::Memory);
  for (const char* spec : {"complete:12", "chain:20", "star:12", "random:14:3:1", "random:16:5:2"}) {
    ProductAnalysis a(syntheticProduct(spec));
    o = BuildOptions{};
    o.maxHyperarcs = 1;
    const double estimate = a.buildGraph(o).hyperarcsEstimated;
    const BuildResult built = a.buildGraph();
    ASSERT_EQ(built.status, BuildStatus::Complete) << spec;
    const double real = static_cast<double>(built.graph.hyperarcCount());
    EXPECT_GT(estimate, 0.6 * real) << spec;
    EXPECT_LT(estimate, 1.6 * real) << spec;
  }
}

// A build that passed the refusals announces its estimate before it starts
// (the CLI then says when it may be long); a refused one does not.
TEST(BuildLimits, StartedReceivesTheEstimateOfTheBuild) {
  const Product p = syntheticProduct("random:14:3:1");
  ProductAnalysis a(p);
  std::vector<SplitEstimate> seen;
  BuildOptions o;
  o.started = [&](const SplitEstimate& e) { seen.push_back(e); };
  ASSERT_EQ(a.buildGraph(o).status, BuildStatus::Complete);
  ASSERT_EQ(seen.size(), 1u);
  const SplitEstimate alone = estimateCandidateSplits(p);
  EXPECT_EQ(seen[0].splits, alone.splits);
  EXPECT_EQ(seen[0].nodes, alone.nodes);
  EXPECT_GE(seen[0].nodes, static_cast<double>(a.buildGraph().graph.nodeCount()) * 0.9) << "an upper bound, estimated";
  o.maxRootSplits = 1;
  EXPECT_EQ(a.buildGraph(o).status, BuildStatus::LimitReached);
  EXPECT_EQ(seen.size(), 1u) << "not called when refused";
}

TEST(BuildLimits, EstimatesAreExactWhereNoStepHasAChoice) {
  // A chain's connected sets are its intervals: every random path of the
  // estimator is the same, so the estimate is exact (and one path long),
  // for one-word and eight-word part sets alike.
  for (int n : {5, 64, 300}) {
    const SplitEstimate e = estimateCandidateSplits(syntheticProduct("chain:" + std::to_string(n)));
    EXPECT_EQ(e.nodes, n * (n + 1) / 2.0) << n;
    EXPECT_EQ(e.splits, static_cast<double>(n)) << n;  // the prefixes, the whole chain included
  }
  // Where paths branch (a star's centre has every leaf next to it), it
  // stays an estimate of the 2^(n-1) + n - 1 connected sets.
  const SplitEstimate star = estimateCandidateSplits(syntheticProduct("star:12"));
  EXPECT_NEAR(star.nodes, 2048 + 11, 0.3 * (2048 + 11));
}

TEST(BuildLimits, DeadlineStopsTheBuildWithHowFarItGot) {
  ProductAnalysis a(syntheticProduct("complete:16"));
  BuildOptions o;
  o.deadline = Deadline::in(1e-9);  // over before the first check
  const BuildResult r = a.buildGraph(o);
  ASSERT_EQ(r.status, BuildStatus::TimeLimit);
  EXPECT_EQ(r.graph.nodeCount(), 0u);
  EXPECT_GE(r.nodesFound, 1u);
  EXPECT_GE(r.nodesExpanded, 1u);
  EXPECT_LE(r.nodesExpanded, r.nodesFound);
  EXPECT_NE(r.message.find("time limit of 1e-09 s ran out"), std::string::npos) << r.message;
  o.deadline = Deadline::in(600);
  EXPECT_EQ(a.buildGraph(o).status, BuildStatus::Complete);
  EXPECT_FALSE(Deadline().limited());
  EXPECT_FALSE(Deadline::in(0).expired());
}

}  // namespace
}  // namespace asmplan
