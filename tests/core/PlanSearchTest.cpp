#include "core/search/PlanSearch.hpp"

#include <algorithm>
#include <functional>
#include <set>

#include <gtest/gtest.h>

#include "core/search/AoStarSearch.hpp"
#include "core/support/InputError.hpp"
#include "core/search/ExhaustiveSearch.hpp"
#include "core/search/KBestTrees.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/counting/StateGraph.hpp"
#include "core/model/Synthetic.hpp"
#include "tests/support/SimpleProduct.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

// Every tree below v down to goal nodes, with its cost: plain recursion.
std::vector<std::pair<Cost, std::vector<std::uint32_t>>> allTrees(const AndOrGraph& g, const ArcCosts& cost,
                                                                   const std::vector<char>& goal, std::size_t v) {
  if (goal[v]) return {{0, {}}};
  std::vector<std::pair<Cost, std::vector<std::uint32_t>>> out;
  for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h) {
    std::vector<std::pair<Cost, std::vector<std::uint32_t>>> partial{{cost[h], {h}}};
    for (std::uint32_t c : g.arcChildren(h)) {
      const auto sub = allTrees(g, cost, goal, c);
      std::vector<std::pair<Cost, std::vector<std::uint32_t>>> next;
      for (const auto& a : partial)
        for (const auto& b : sub) {
          auto t = a;
          t.first += b.first;
          t.second.insert(t.second.end(), b.second.begin(), b.second.end());
          next.push_back(std::move(t));
        }
      partial = std::move(next);
    }
    out.insert(out.end(), partial.begin(), partial.end());
  }
  return out;
}

std::set<std::vector<std::uint32_t>> optimalSet(std::vector<std::pair<Cost, std::vector<std::uint32_t>>> trees) {
  std::set<std::vector<std::uint32_t>> out;
  if (trees.empty()) return out;
  Cost best = trees[0].first;
  for (const auto& t : trees) best = std::min(best, t.first);
  for (auto& t : trees)
    if (t.first == best) {
      std::sort(t.second.begin(), t.second.end());
      out.insert(t.second);
    }
  return out;
}

struct SimplePlans : ::testing::Test {
  static ProductAnalysis& analysis() { return test::simpleAnalysis(); }
  static const AndOrGraph& graph() { return test::simpleGraph(); }
  static const Product& product() { return analysis().product(); }
  // A plan as its joins "A+B" in step order, to read without hyperarc ids.
  static std::vector<std::string> joins(const Plan& plan) {
    std::vector<std::string> out;
    for (const auto& st : plan.steps) {
      std::string s;
      for (auto c : graph().arcChildren(st.hyperarc))
        s += (s.empty() ? "" : " + ") + product().partSetName(graph().nodeParts(c));
      out.push_back(s);
    }
    return out;
  }
};

TEST_F(SimplePlans, BestCostIsElevenWithTwoOptimalTrees) {
  PlanOptions o;
  o.all = true;
  const PlanResult r = bestAssemblyPlans(graph(), product(), o);
  ASSERT_EQ(r.status, PlanStatus::Solved);
  EXPECT_EQ(r.cost, 11);
  EXPECT_EQ(r.method, "ao*");
  EXPECT_EQ(r.optimalTrees, 2);
  ASSERT_EQ(r.plans.size(), 2u);
  std::set<std::vector<std::string>> plans;
  for (const auto& p : r.plans) {
    EXPECT_EQ(p.cost, 11);
    plans.insert(joins(p));
  }
  EXPECT_EQ(plans, (std::set<std::vector<std::string>>{
                       {"receptacle + handle", "receptacle+handle + stick", "stick+receptacle+handle + cap"},
                       {"cap + receptacle", "cap+receptacle + stick", "cap+stick+receptacle + handle"}}));
}

TEST_F(SimplePlans, StepsHaveLevelsAndFormOneSequence) {
  const PlanResult r = bestAssemblyPlans(graph(), product(), {});
  ASSERT_EQ(r.plans.size(), 1u);
  const Plan& p = r.plans[0];
  ASSERT_EQ(p.steps.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(p.steps[k].level, k);  // a chain: one join at a time
  const auto seqs = planSequences(graph(), p, PlanDirection::Assembly, 100);
  EXPECT_TRUE(seqs.complete);
  EXPECT_EQ(seqs.sequences.size(), 1u);
}

TEST_F(SimplePlans, KBestComeInCostOrder) {
  PlanOptions o;
  o.k = 8;
  const PlanResult r = bestAssemblyPlans(graph(), product(), o);
  ASSERT_EQ(r.plans.size(), 8u);  // every tree
  const auto costs = hyperarcCosts(graph(), product(), CostKind::Assembly);
  std::vector<char> goal(graph().nodeCount());
  for (std::size_t v = 0; v < goal.size(); ++v) goal[v] = graph().nodeSize(v) == 1;
  auto brute = allTrees(graph(), costs, goal, 0);
  std::vector<Cost> want;
  for (const auto& t : brute) want.push_back(t.first);
  std::sort(want.begin(), want.end());
  std::vector<Cost> got;
  std::set<std::vector<std::uint32_t>> distinct;
  for (const auto& p : r.plans) {
    got.push_back(p.cost);
    distinct.insert(p.hyperarcs);
  }
  EXPECT_EQ(got, want);
  EXPECT_EQ(distinct.size(), 8u);
  o.k = 100;
  EXPECT_EQ(bestAssemblyPlans(graph(), product(), o).plans.size(), 8u);
}

TEST_F(SimplePlans, ReleasingTheStickCostsSeven) {
  const PartSet stick = parsePartSet(product(), "stick", "", "");
  PlanOptions o;
  o.all = true;
  const PlanResult r = releasePlans(graph(), product(), stick, o);
  ASSERT_EQ(r.status, PlanStatus::Solved);
  // Unscrew the cap (5) and pull the stick out of the tube (2), or the same
  // through the handle.
  EXPECT_EQ(r.cost, 7);
  EXPECT_EQ(r.optimalTrees, 2);
  for (const auto& p : r.plans) {
    ASSERT_EQ(p.steps.size(), 2u);
    EXPECT_EQ(p.steps[0].level, 0);
    EXPECT_EQ(graph().arcParent(p.steps[0].hyperarc), 0u);  // a disassembly starts at the root
    EXPECT_EQ(p.steps[1].level, 1);
  }
  const PlanResult cap = releasePlans(graph(), product(), parsePartSet(product(), "cap", "", ""), {});
  EXPECT_EQ(cap.cost, 5);
  const PlanResult both = releasePlans(graph(), product(), parsePartSet(product(), "cap+handle", "", ""), {});
  EXPECT_EQ(both.cost, 5 + 6);  // cap off, then the handle off the tube with the stick in it
}

TEST_F(SimplePlans, DisassemblyWeightsAreUsedWhereDefined) {
  Product p = loadProduct(test::simpleProductDir().string());
  for (auto& op : p.operations)
    if (op.name == "screw") op.disassemblyComplexity = 10;  // seized threads
  ProductAnalysis a(std::move(p));
  const auto built = a.buildGraph();
  const PlanResult r = releasePlans(built.graph, a.product(), parsePartSet(a.product(), "cap", "", ""), {});
  EXPECT_EQ(r.cost, 10 + 1);  // the screw's disassembly complexity + the DOF of stick+receptacle+handle
}

TEST_F(SimplePlans, RecoveryFromEveryConfiguration) {
  const auto sg = buildStateGraph(graph(), 100);
  ASSERT_TRUE(sg);
  const auto costs = hyperarcCosts(graph(), product(), CostKind::Assembly);
  for (const auto& conf : sg->configurations) {
    std::vector<char> goal(graph().nodeCount(), 0);
    for (auto b : conf) goal[b] = 1;
    const auto brute = allTrees(graph(), costs, goal, 0);
    const PlanResult r = recoveryPlans(graph(), product(), conf, {});
    if (brute.empty()) {
      EXPECT_EQ(r.status, PlanStatus::NoPlan);
      continue;
    }
    ASSERT_EQ(r.status, PlanStatus::Solved);
    Cost best = brute[0].first;
    for (const auto& t : brute) best = std::min(best, t.first);
    EXPECT_EQ(r.cost, best);
    // The plan's leaves are exactly the configuration's blocks.
    std::set<std::uint32_t> leaves(conf.begin(), conf.end());
    for (const auto& st : r.plans[0].steps)
      for (auto c : graph().arcChildren(st.hyperarc)) EXPECT_TRUE(leaves.count(c) || graph().firstArc(c) != graph().lastArc(c));
  }
  // From single parts it is the best plan; from the whole product, nothing to do.
  EXPECT_EQ(recoveryPlans(graph(), product(), sg->configurations.front(), {}).cost, 11);
  const PlanResult done = recoveryPlans(graph(), product(), {0}, {});
  EXPECT_EQ(done.cost, 0);
  ASSERT_EQ(done.plans.size(), 1u);
  EXPECT_TRUE(done.plans[0].steps.empty());
}

TEST(PlanSearch, ConfigurationsAreValidated) {
  const Product p = loadProduct(test::simpleProductDir().string());
  EXPECT_EQ(parseConfiguration(p, "cap+stick,receptacle,handle", "", "").size(), 3u);
  auto error = [&](const std::string& text) {
    try {
      parseConfiguration(p, text, "--from", "x");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("cap,stick,receptacle").find("leaves out handle"), std::string::npos);
  EXPECT_NE(error("cap+stick,stick,receptacle,handle").find("stick appears in more than one block"), std::string::npos);
  EXPECT_NE(error("cap,,stick").find("empty block"), std::string::npos);
  EXPECT_NE(error("cap,stik,receptacle,handle").find("unknown part \"stik\""), std::string::npos);
}

TEST(PlanSearch, NoPlanIsAStatusWithAReason) {
  Product p = syntheticProduct("chain:4");
  auto isP1 = [](const PartSet& s) { return s.count() == 1 && s.lowest() == 0; };
  SplitFeasibility none([isP1](const PartSet& moving, const PartSet& fixed) {
    return isP1(moving) || isP1(fixed) ? kInfeasible : kFeasibleNoDirection;
  });
  const auto r = buildAndOrGraph(p, none, DirectionSet{});
  // p1 can never be split off: no plan, but p1+p2 is a configuration block.
  const PlanResult best = bestAssemblyPlans(r.graph, p, {});
  EXPECT_EQ(best.status, PlanStatus::NoPlan);
  EXPECT_FALSE(best.reason.empty());
  const long long p12 = r.graph.findNode(parsePartSet(p, "p1+p2", "", ""));
  const long long p3 = r.graph.findNode(parsePartSet(p, "p3", "", ""));
  const long long p4 = r.graph.findNode(parsePartSet(p, "p4", "", ""));
  ASSERT_GE(p12, 0);
  ASSERT_GE(p3, 0);
  ASSERT_GE(p4, 0);
  const PlanResult rec = recoveryPlans(r.graph, p, {static_cast<std::uint32_t>(p12), static_cast<std::uint32_t>(p3),
                                                    static_cast<std::uint32_t>(p4)},
                                       {});
  EXPECT_EQ(rec.status, PlanStatus::Solved);
  EXPECT_EQ(rec.cost, 2);
}

// AO* and the exhaustive programme agree on every node, and on ties.
void crossCheck(const AndOrGraph& g, const Product& p, const std::string& what) {
  SCOPED_TRACE(what);
  const auto costs = hyperarcCosts(g, p, CostKind::Assembly);
  std::vector<char> goal(g.nodeCount());
  for (std::size_t v = 0; v < goal.size(); ++v) goal[v] = g.nodeSize(v) == 1;
  const NodeCosts exact = exhaustiveCosts(g, costs, goal);
  const PlanHeuristic bound(g, p, CostKind::Assembly, true);
  for (std::size_t v = 0; v < g.nodeCount(); ++v) ASSERT_LE(bound(v), exact.cost[v]) << "inadmissible at " << v;
  AoStarSearch ao(g, costs, goal, [&](std::size_t v) { return bound(v); });
  EXPECT_EQ(ao.solve(0), exact.cost[0]);
  EXPECT_LE(ao.expanded(), exact.expanded);
  for (std::size_t v = 0; v < g.nodeCount(); ++v) {
    ASSERT_EQ(ao.solve(v), exact.cost[v]) << "node " << v;
    std::vector<std::uint32_t> tight;
    if (!goal[v] && exact.cost[v] < kNoCost)
      for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h)
        if (arcTotal(g, costs, exact.cost, h) == exact.cost[v]) tight.push_back(h);
    ASSERT_EQ(ao.optimalArcs(v), tight) << "node " << v;
  }
}

// The best plan by its definition (concepts §5): from the root down, the
// lowest-numbered hyperarc whose cost, with its children's optimal costs
// from the exhaustive programme, is the node's optimum.
std::vector<std::uint32_t> canonicalBest(const AndOrGraph& g, const ArcCosts& costs, const std::vector<char>& goal) {
  const NodeCosts exact = exhaustiveCosts(g, costs, goal);
  std::vector<std::uint32_t> tree;
  std::vector<std::size_t> stack{0};
  while (!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    if (goal[v]) continue;
    for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h)
      if (arcTotal(g, costs, exact.cost, h) == exact.cost[v]) {
        tree.push_back(h);
        for (std::uint32_t c : g.arcChildren(h)) stack.push_back(c);
        break;
      }
  }
  std::sort(tree.begin(), tree.end());
  return tree;
}

std::vector<std::uint32_t> sortedArcs(std::vector<std::uint32_t> arcs) {
  std::sort(arcs.begin(), arcs.end());
  return arcs;
}

// "The best plan" is one tree whatever is asked: alone, with its ties, or
// first of the k cheapest.
void expectOneBestPlan(const AndOrGraph& g, const Product& p, const std::string& what) {
  SCOPED_TRACE(what);
  const auto costs = hyperarcCosts(g, p, CostKind::Assembly);
  std::vector<char> goal(g.nodeCount());
  for (std::size_t v = 0; v < goal.size(); ++v) goal[v] = g.nodeSize(v) == 1;
  const PlanResult single = bestAssemblyPlans(g, p, {});
  if (single.status != PlanStatus::Solved) return;
  const auto want = canonicalBest(g, costs, goal);
  EXPECT_EQ(sortedArcs(single.plans.front().hyperarcs), want);
  PlanOptions all;
  all.all = true;
  all.maxListed = 20;
  EXPECT_EQ(sortedArcs(bestAssemblyPlans(g, p, all).plans.front().hyperarcs), want);
  for (std::size_t k : {1, 2, 5}) {
    PlanOptions ko;
    ko.k = k;
    const PlanResult kb = bestAssemblyPlans(g, p, ko);
    EXPECT_EQ(sortedArcs(kb.plans.front().hyperarcs), want) << "k " << k;
    for (std::size_t i = 1; i < kb.plans.size(); ++i) EXPECT_LE(kb.plans[i - 1].cost, kb.plans[i].cost);
    std::set<std::vector<std::uint32_t>> distinct;
    for (const auto& plan : kb.plans) distinct.insert(sortedArcs(plan.hyperarcs));
    EXPECT_EQ(distinct.size(), kb.plans.size()) << "k " << k;
  }
}

TEST(PlanSearch, TheBestPlanIsOneTreeWhateverIsAsked) {
  // Unit weights: every tree of a family ties.
  for (const char* spec : {"complete:6", "chain:9", "star:6", "random:7:2.5:1", "random:8:3:2"}) {
    ProductAnalysis a(syntheticProduct(spec));
    expectOneBestPlan(a.buildGraph().graph, a.product(), spec);
  }
  const Product simple = loadProduct(test::simpleProductDir().string());
  ProductAnalysis a(simple);
  expectOneBestPlan(a.buildGraph().graph, a.product(), "simple");
}

TEST(PlanSearch, AoStarMatchesExhaustiveOnRandomProductsAndFamilies) {
  for (const char* spec : {"complete:6", "chain:9", "star:6", "random:7:2.5:1", "random:8:3:2"}) {
    ProductAnalysis a(syntheticProduct(spec));
    crossCheck(a.buildGraph().graph, a.product(), spec);
  }
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const int n = 4 + static_cast<int>(seed % 5);
    Product p = syntheticProduct("random:" + std::to_string(n) + ":2.6:" + std::to_string(seed));
    p.operations = {{"screw", 4, 4}, {"insert", 2, 2}, {"place", 1, 1}};
    for (std::size_t k = 0; k < p.liaisons.size(); ++k) p.liaisons[k].operation = static_cast<int>((k * 7 + seed) % 3);
    SplitFeasibility f([seed](const PartSet& a, const PartSet& b) {
      std::uint64_t x = (a.w[0] * 0x9E3779B97F4A7C15ull) ^ (b.w[0] * 0xC2B2AE3D27D4EB4Full) ^ seed;
      x ^= x >> 29;
      x *= 0xBF58476D1CE4E5B9ull;
      return (x >> 40) % 10 < 7 ? kFeasibleNoDirection : kInfeasible;
    });
    const auto r = buildAndOrGraph(p, f, DirectionSet{});
    if (r.status != BuildStatus::Complete) continue;
    crossCheck(r.graph, p, "seed " + std::to_string(seed));
    expectOneBestPlan(r.graph, p, "seed " + std::to_string(seed));
    // And against every tree, brute force: the optimum and its ties.
    const auto costs = hyperarcCosts(r.graph, p, CostKind::Assembly);
    std::vector<char> goal(r.graph.nodeCount());
    for (std::size_t v = 0; v < goal.size(); ++v) goal[v] = r.graph.nodeSize(v) == 1;
    const auto brute = allTrees(r.graph, costs, goal, 0);
    PlanOptions o;
    o.all = true;
    const PlanResult res = bestAssemblyPlans(r.graph, p, o);
    if (brute.empty()) {
      EXPECT_EQ(res.status, PlanStatus::NoPlan);
      continue;
    }
    std::set<std::vector<std::uint32_t>> got;
    for (const auto& plan : res.plans) got.insert(plan.hyperarcs);
    EXPECT_EQ(got, optimalSet(brute));
    EXPECT_EQ(res.optimalTrees, BigInt(got.size()));
    EXPECT_TRUE(res.listedAll);
    // A shorter list: the first trees of the whole one, cut when it is.
    for (std::size_t limit : {1, 2, 3, 5}) {
      PlanOptions few = o;
      few.maxListed = limit;
      const PlanResult cut = bestAssemblyPlans(r.graph, p, few);
      ASSERT_EQ(cut.plans.size(), std::min(limit, res.plans.size())) << "limit " << limit;
      for (std::size_t i = 0; i < cut.plans.size(); ++i)
        EXPECT_EQ(cut.plans[i].hyperarcs, res.plans[i].hyperarcs) << "limit " << limit << ", plan " << i;
      EXPECT_EQ(cut.listedAll, res.plans.size() <= limit) << "limit " << limit;
      EXPECT_EQ(cut.optimalTrees, res.optimalTrees);
    }
    // k-best: the cost list of every tree, in order.
    PlanOptions ko;
    ko.k = brute.size() + 3;
    const PlanResult kb = bestAssemblyPlans(r.graph, p, ko);
    std::vector<Cost> want, have;
    for (const auto& t : brute) want.push_back(t.first);
    std::sort(want.begin(), want.end());
    for (const auto& plan : kb.plans) have.push_back(plan.cost);
    EXPECT_EQ(have, want);
  }
}

TEST(PlanSearch, ExactHeuristicExpandsOnlyOnePlanOnTheFamilies) {
  // Unit weights: the liaison bound is exact, so AO* expands one tree's nodes.
  ProductAnalysis a(syntheticProduct("complete:12"));
  const auto r = a.buildGraph();
  const PlanResult best = bestAssemblyPlans(r.graph, a.product(), {});
  EXPECT_EQ(best.cost, 11);
  EXPECT_LT(best.expanded, 50u);
  PlanOptions k;
  k.k = 1;
  const PlanResult ex = bestAssemblyPlans(r.graph, a.product(), k);
  EXPECT_EQ(ex.cost, 11);
  EXPECT_EQ(ex.expanded, r.graph.nodeCount() - 12);
}

}  // namespace
}  // namespace asmplan
