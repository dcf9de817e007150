// The greedy disassembly (core/GreedyDisassembly.hpp): the simple product
// comes apart; a chain whose two-part subassemblies are declared glued is
// stuck on one of them, and the message says which split is forbidden;
// whether it came apart agrees with the AND/OR graph built flat.
#include "core/GreedyDisassembly.hpp"

#include <gtest/gtest.h>

#include "core/PartSetSyntax.hpp"
#include "core/PlanSearch.hpp"
#include "core/ProductLoader.hpp"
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

TEST(GreedyDisassembly, GluedChainIsStuckAndSaysWhy) {
  const auto dir = test::tempDir();
  std::filesystem::create_directories(dir / "chain");
  std::filesystem::copy(test::simpleProductDir() / "meshes", dir / "chain" / "meshes");
  const std::string parts = R"("parts": [{"name": "a", "mesh": "meshes/cap.obj"},
              {"name": "b", "mesh": "meshes/cap.obj", "pose": {"translation": [0, 0, 30]}},
              {"name": "c", "mesh": "meshes/cap.obj", "pose": {"translation": [0, 0, 60]}}],
    "liaisons": [{"parts": ["a", "b"], "joint": {"type": "rigid"}, "operation": "screw"},
                 {"parts": ["b", "c"], "joint": {"type": "rigid"}, "operation": "screw"}])";
  test::writeFile(dir / "chain" / "product.json", R"({"name": "chain", )" + parts + R"(,
    "splits": [{"split": "a|b", "feasible": false, "reason": "glued"},
               {"split": "b|c", "feasible": false, "reason": "glued"}]})");
  const ProductAnalysis glued(loadProduct((dir / "chain" / "product.json").string()));
  const GreedyDisassembly g = greedyDisassembly(glued);
  EXPECT_EQ(g.outcome, GreedyDisassembly::Stuck) << "every order tried: a first, then c first";
  const Product& p = glued.product();
  EXPECT_TRUE(g.stuck == parsePartSet(p, "b+c", "test", "") || g.stuck == parsePartSet(p, "a+b", "test", "")) << p.partSetName(g.stuck);
  EXPECT_NE(g.why.find("product.json declares that split infeasible (glued)"), std::string::npos) << g.why;
  EXPECT_FALSE(plans(glued));

  // One glued pair only: it comes apart the other way round.
  test::writeFile(dir / "chain" / "product.json", R"({"name": "chain", )" + parts + R"(,
    "splits": [{"split": "a|b", "feasible": false, "reason": "glued"}]})");
  const ProductAnalysis half(loadProduct((dir / "chain" / "product.json").string()));
  EXPECT_EQ(greedyDisassembly(half).outcome, GreedyDisassembly::Apart);
  EXPECT_TRUE(plans(half));
}

}  // namespace
}  // namespace asmplan
