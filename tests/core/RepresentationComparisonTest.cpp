// The three-representation comparison (core/scheduling/RepresentationComparison): the
// same figures as each representation's own search and online policy, and
// the reasons found up front when no order can be completed.
#include "core/scheduling/RepresentationComparison.hpp"

#include <gtest/gtest.h>

#include "core/scheduling/ArrivalOrders.hpp"
#include "core/scheduling/OnlinePolicy.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/model/Synthetic.hpp"
#include "tests/support/SimpleProduct.hpp"

namespace asmplan {
namespace {

TEST(RepresentationComparison, GivesEachRepresentationsOwnFiguresForEveryOrder) {
  const AndOrGraph& g = test::simpleGraph();
  const Product& p = test::simpleAnalysis().product();
  const JoinIndex joins(g);
  const Plan best = bestAssemblyPlans(g, p, {}).plans.front();
  RepresentationComparison reps(g, p, joins, sequenceOfPlan(best), diagramOfTree(g, p, best), 2, 100000);
  const FixedSequenceRule fixed(sequenceOfPlan(best));
  const PrecedenceRule precedence(g, p, diagramOfTree(g, p, best));
  const AndOrRule andor;
  const MateRule* rules[3] = {&fixed, &precedence, &andor};
  for (int r = 0; r < RepresentationComparison::kCount; ++r) {
    EXPECT_EQ(reps.obstacle(r), "") << RepresentationComparison::key(r);
    EXPECT_STREQ(RepresentationComparison::key(r), rules[r]->name());
    Workstation own(joins, *rules[r], 2, 100000);
    MateCompletion completion(joins, *rules[r], 2, 100000);
    for (const ArrivalOrder& order : arrivalOrders(p, "all", "test")) {
      std::vector<WorkstationAction> a, b;
      EXPECT_EQ(reps.leastActions(r, order, &a), own.leastActions(order, &b));
      EXPECT_EQ(a.size(), b.size());
      EXPECT_EQ(reps.onlineActions(r, order), onlineActions(joins, *rules[r], completion, 2, order));
    }
  }
  EXPECT_STREQ(RepresentationComparison::title(RepresentationComparison::AndOr), "AND/OR graph");
}

// A plan with a ternary mate: its fixed sequence cannot be done with two
// manipulators (said at once, no order searched), and with three it can.
TEST(RepresentationComparison, SaysUpFrontWhyARepresentationCannotFinish) {
  ProductAnalysis a(syntheticProduct("star:4"));
  BuildOptions o;
  o.maxArity = 3;
  const BuildResult built = a.buildGraph(o);
  const AndOrGraph& g = built.graph;
  const Product& p = a.product();
  const JoinIndex joins(g);
  // A plan whose last mate joins three subassemblies.
  FixedSequence seq;
  for (std::uint32_t h = g.firstArc(0); h < g.lastArc(0) && seq.hyperarcs.empty(); ++h)
    if (g.arcChildren(h).size() == 3) {
      for (std::uint32_t c : g.arcChildren(h))
        if (g.nodeSize(c) == 2) seq.hyperarcs.push_back(g.firstArc(c));
      seq.hyperarcs.push_back(h);
    }
  ASSERT_FALSE(seq.hyperarcs.empty());
  const Plan best = bestAssemblyPlans(g, p, {}).plans.front();
  RepresentationComparison two(g, p, joins, seq, diagramOfTree(g, p, best), 2, 100000);
  EXPECT_NE(two.obstacle(RepresentationComparison::Fixed).find("of the sequence joins 3 subassemblies at once; the "
                                                                "workstation has 2 manipulators"),
            std::string::npos)
      << two.obstacle(RepresentationComparison::Fixed);
  const ArrivalOrder order = arrivalOrders(p, "all", "test").front();
  EXPECT_EQ(two.leastActions(RepresentationComparison::Fixed, order), std::nullopt);
  RepresentationComparison three(g, p, joins, seq, diagramOfTree(g, p, best), 3, 100000);
  EXPECT_EQ(three.obstacle(RepresentationComparison::Fixed), "");
  EXPECT_TRUE(three.leastActions(RepresentationComparison::Fixed, order).has_value());
}

}  // namespace
}  // namespace asmplan
