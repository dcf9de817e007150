// The greedy disassembly (core/search/GreedyDisassembly.hpp): the simple product
// comes apart; a chain whose two-part subassemblies are declared glued is
// stuck on one of them, and the message says which split is forbidden;
// whether it came apart agrees with the AND/OR graph built flat.
#include "core/search/GreedyDisassembly.hpp"

#include <gtest/gtest.h>

#include "core/model/Connectivity.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/io/ProductLoader.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

bool plans(const ProductAnalysis& a) {
  const BuildResult r = a.buildGraph();
  return r.status == BuildStatus::Complete && bestAssemblyPlans(r.graph, a.product(), {}).status == PlanStatus::Solved;
}

TEST(GreedyDisassembly, SimpleProductComesApart) {
  const ProductAnalysis a(loadProduct((test::simpleProductDir() / "product.json").string()));
  const GreedyDisassembly g = greedyDisassembly(a);
  EXPECT_EQ(g.outcome, GreedyDisassembly::Apart);
  EXPECT_TRUE(g.stuck.none());
  EXPECT_TRUE(plans(a));
}

// Sets kept whole (subassemblies to check): coming apart with a connected
// subset of the simple product kept whole agrees with planning the product
// with that subset declared a subassembly, for every such subset.
TEST(GreedyDisassembly, KeptWholeAgreesWithDeclaredSubassemblies) {
  const Product simple = loadProduct((test::simpleProductDir() / "product.json").string());
  const ProductAnalysis flat(simple);
  const auto adj = simple.adjacency();
  int apart = 0, stuck = 0;
  for (std::uint64_t m = 1; m < (1u << simple.partCount()) - 1; ++m) {
    PartSet s;
    s.w[0] = m;
    if (s.count() < 2 || !connectedSet(adj, s)) continue;
    Product declared = simple;
    declared.subassemblies.push_back({"kept", s});
    const ProductAnalysis a(declared, flat);
    const GreedyDisassembly g = greedyDisassembly(flat, {s});
    EXPECT_EQ(g.outcome == GreedyDisassembly::Apart, plans(a)) << simple.partSetName(s);
    (g.outcome == GreedyDisassembly::Apart ? apart : stuck)++;
  }
  EXPECT_GT(apart, 0);
  EXPECT_GT(stuck, 0) << "some subassemblies of the simple product leave no plan";
}

TEST(GreedyDisassembly, GluedChainIsStuckAndSaysWhy) {
  const auto dir = test::tempDir();
  const auto chain = test::writeChain(dir, test::gluedChainSplits());
  const ProductAnalysis glued(loadProduct((chain / "product.json").string()));
  const GreedyDisassembly g = greedyDisassembly(glued);
  EXPECT_EQ(g.outcome, GreedyDisassembly::Stuck) << "every order tried: a first, then c first";
  const Product& p = glued.product();
  EXPECT_TRUE(g.stuck == parsePartSet(p, "b+c", "test", "") || g.stuck == parsePartSet(p, "a+b", "test", ""))
      << p.partSetName(g.stuck);
  EXPECT_NE(g.why.find("product.json declares that split infeasible (glued)"), std::string::npos) << g.why;
  EXPECT_FALSE(plans(glued));

  // One glued pair only: it comes apart the other way round.
  test::writeChain(dir, R"([{"split": "a|b", "feasible": false, "reason": "glued"}])");
  const ProductAnalysis half(loadProduct((chain / "product.json").string()));
  EXPECT_EQ(greedyDisassembly(half).outcome, GreedyDisassembly::Apart);
  EXPECT_TRUE(plans(half));
}

}  // namespace
}  // namespace asmplan
