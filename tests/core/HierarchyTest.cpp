// Declared subassemblies and interchangeable parts (core/model/Hierarchy and the
// builder's levels), checked against counts of the levels built on their own.
#include "core/model/Hierarchy.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/counting/Counts.hpp"
#include "core/io/GraphJson.hpp"
#include "core/support/InputError.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/animation/Storyboard.hpp"
#include "core/model/Synthetic.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

AndOrGraph everySplit(const Product& p) {
  const SplitFeasibility f(p, DirectionSet{}, nullptr);
  BuildResult r = buildAndOrGraph(p, f, DirectionSet{});
  EXPECT_EQ(r.status, BuildStatus::Complete) << r.message;
  return std::move(r.graph);
}

PartSet parts(const Product& p, const std::string& text) { return parsePartSet(p, text, "", ""); }

void declare(Product& p, const std::string& name, const std::string& text) {
  p.subassemblies.push_back({name, parts(p, text)});
}

// complete:7 with the cluster {p1,p2,p3}: the top level is complete over the
// 5 units C, p4..p7 and the cluster complete over its 3 parts, so the graph
// holds (2^5 - 1) + (2^3 - 1) - 1 nodes (C counted once) and its trees are
// those of complete:5 times those of complete:3.
TEST(Hierarchy, AClusterIsOnePartAboveAndPlannedOnItsOwnBelow) {
  Product p = syntheticProduct("complete:7");
  declare(p, "C", "p1+p2+p3");
  const AndOrGraph g = everySplit(p);
  EXPECT_EQ(g.nodeCount(), 31u + 7u - 1u);
  const AndOrGraph top = everySplit(syntheticProduct("complete:5"));
  const AndOrGraph below = everySplit(syntheticProduct("complete:3"));
  EXPECT_EQ(countTrees(g), countTrees(top) * countTrees(below));
  // No node cuts through the cluster.
  const PartSet c = parts(p, "p1+p2+p3");
  for (std::size_t n = 0; n < g.nodeCount(); ++n) {
    const PartSet s = g.nodeParts(n);
    const PartSet both = s & c;
    EXPECT_TRUE(both.none() || both == c || both == s) << g.nodeName(n);
  }
  // The best plan builds the cluster before joining it to anything.
  const PlanResult best = bestAssemblyPlans(g, p, {});
  ASSERT_EQ(best.status, PlanStatus::Solved);
  EXPECT_GE(g.findNode(c), 0);
}

// Nested: chain:8 with A = p1..p6 holding B = p2..p4. Levels: top (A, p7,
// p8: a chain of 3 units), A (p1, B, p5, p6: a chain of 4), B (a chain of 3).
// Chain nodes are n(n+1)/2 per level; A and B are each counted once.
TEST(Hierarchy, NestedClustersPlanLevelByLevel) {
  Product p = syntheticProduct("chain:8");
  declare(p, "B", "p2+p3+p4");
  declare(p, "A", "p1+p2+p3+p4+p5+p6");
  const Hierarchy h(p);
  ASSERT_EQ(h.levels().size(), 3u);
  EXPECT_EQ(h.levels()[1].name, "A");
  EXPECT_EQ(h.levels()[2].parent, 1);
  EXPECT_EQ(h.levels()[1].units.size(), 4u);
  EXPECT_EQ(h.levelOf(parts(p, "p3+p4")), 2);
  EXPECT_EQ(h.levelOf(parts(p, "p1+p2+p3+p4")), 1);
  EXPECT_EQ(h.levelOf(parts(p, "p6+p7")), 0);
  const AndOrGraph g = everySplit(p);
  EXPECT_EQ(g.nodeCount(), 6u + 10u + 6u - 2u);
  const AndOrGraph c3 = everySplit(syntheticProduct("chain:3")), c4 = everySplit(syntheticProduct("chain:4"));
  EXPECT_EQ(countTrees(g), countTrees(c3) * countTrees(c4) * countTrees(c3));
}

// star:5 with the leaves p2..p5 interchangeable: the whole group is put in
// place by one hyperarc (base p1), so the graph is the root, p1 and the four
// leaves, with one tree and one sequence instead of star:5's 4! orders.
TEST(Hierarchy, InterchangeablePartsArePutInPlaceByOneOperation) {
  Product p = syntheticProduct("star:5");
  p.interchangeable.push_back({"leaves", parts(p, "p2+p3+p4+p5")});
  const AndOrGraph g = everySplit(p);
  ASSERT_EQ(g.nodeCount(), 6u);
  ASSERT_EQ(g.hyperarcCount(), 1u);
  EXPECT_TRUE(g.arcMovesTogether(0));
  EXPECT_EQ(g.arcChildren(0).size(), 5u);
  EXPECT_NE(g.nodeName(g.arcChildren(0)[g.arcMovingChild(0)]), "p1");
  const GraphCounts counts = countAll(g);
  EXPECT_EQ(counts.trees, BigInt(1));
  EXPECT_EQ(counts.sequences, BigInt(1));
  std::ostringstream json;
  writeGraphJson(json, g, counts, p);
  EXPECT_NE(json.str().find("\"moving_together\": true"), std::string::npos);

  // The storyboard moves the whole group in its one step.
  const PlanResult best = bestAssemblyPlans(g, p, {});
  ASSERT_EQ(best.status, PlanStatus::Solved);
  const Storyboard sb = assemblyStoryboard(g, p, best.plans[0]);
  ASSERT_EQ(sb.steps.size(), 1u);
  EXPECT_EQ(sb.steps[0].moving, parts(p, "p2+p3+p4+p5"));
}

// A group inside a cluster: complete:6, cluster C = p1..p4 whose parts p3,
// p4 are interchangeable with the same partners (complete: everyone). The
// cluster's level has units p1, p2, G: binary splits never leave G alone.
TEST(Hierarchy, AGroupInsideAClusterStaysWhole) {
  Product p = syntheticProduct("complete:6");
  declare(p, "C", "p1+p2+p3+p4");
  p.interchangeable.push_back({"G", parts(p, "p3+p4")});
  const AndOrGraph g = everySplit(p);
  const PartSet grp = parts(p, "p3+p4");
  bool together = false;
  for (std::size_t n = 0; n < g.nodeCount(); ++n) {
    const PartSet s = g.nodeParts(n);
    if (s.count() > 1) {
      EXPECT_TRUE((s & grp).none() || (s & grp) == grp) << g.nodeName(n);
    }
    EXPECT_FALSE(s == grp);
  }
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h) together = together || g.arcMovesTogether(h);
  EXPECT_TRUE(together);
  EXPECT_EQ(bestAssemblyPlans(g, p, {}).status, PlanStatus::Solved);
}

std::string loadError(const std::string& extra) {
  const auto dir = test::tempDir() / ("h" + std::to_string(std::hash<std::string>{}(extra)));
  std::filesystem::create_directories(dir);
  test::writeFile(dir / "product.json", R"({"name": "t", "parts": [
      {"name": "a", "mesh": "a.stl"}, {"name": "b", "mesh": "b.stl"}, {"name": "c", "mesh": "c.stl"},
      {"name": "d", "mesh": "d.stl"}, {"name": "e", "mesh": "e.stl"}],
    "liaisons": [
      {"parts": ["a", "b"], "joint": {"type": "rigid"}, "operation": "place"},
      {"parts": ["b", "c"], "joint": {"type": "rigid"}, "operation": "place"},
      {"parts": ["c", "d"], "joint": {"type": "rigid"}, "operation": "screw"},
      {"parts": ["c", "e"], "joint": {"type": "rigid"}, "operation": "place"}])" +
                                              extra + "}");
  try {
    loadProduct((dir / "product.json").string(), LoadOptions{false});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Hierarchy, TheLoaderNamesWhatIsWrongWithADeclaration) {
  EXPECT_EQ(loadError(R"(, "subassemblies": [{"name": "ab", "parts": ["a", "b"]}])"), "");
  EXPECT_EQ(loadError(R"(, "interchangeable": [{"name": "ed", "parts": ["e", "b"]}])").find("different liaisons") !=
                std::string::npos,
            true);
  struct Case {
    std::string json, expect;
  } cases[] = {
      {R"(, "subassemblies": [{"name": "x", "parts": ["a", "zz"]}])", "subassemblies[0].parts[1]: unknown part \"zz\""},
      {R"(, "subassemblies": [{"name": "x", "parts": ["a", "a"]}])", "listed twice"},
      {R"(, "subassemblies": [{"name": "x", "parts": ["a"]}])", "at least two parts"},
      {R"(, "subassemblies": [{"name": "x", "parts": ["a", "c"]}])", "not connected"},
      {R"(, "subassemblies": [{"name": "x", "parts": ["a", "b", "c", "d", "e"]}])", "the whole product"},
      {R"(, "subassemblies": [{"name": "x", "parts": ["a", "b"]}, {"name": "y", "parts": ["b", "c"]}])",
       "subassemblies[1]: \"y\" and \"x\" share b without one holding the other"},
      {R"(, "subassemblies": [{"name": "x", "parts": ["a", "b"]}, {"name": "x", "parts": ["c", "d"]}])",
       "duplicate subassembly name"},
      {R"(, "subassemblies": [{"name": "x", "parts": ["a", "b"], "colour": 1}])", "colour"},
      {R"(, "interchangeable": [{"name": "g", "parts": ["d", "e"]}])", "different liaisons"},
      {R"(, "subassemblies": [{"name": "x", "parts": ["c", "d"]}], "interchangeable": [{"name": "g", "parts": ["d", "a"]}])",
       "lies partly inside the subassembly \"x\""},
  };
  for (const auto& c : cases) {
    const std::string e = loadError(c.json);
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.json << " -> " << e;
  }
}

// With meshes loaded, interchangeable parts must be the same mesh: the simple
// product's cap and handle are not.
TEST(Hierarchy, InterchangeablePartsNeedTheSameMesh) {
  Product p = loadProduct(test::simpleProductDir().string());
  p.interchangeable.push_back({"ends", parts(p, "cap+handle")});
  const std::string why = interchangeableProblem(p, 0);
  EXPECT_NE(why.find("different meshes"), std::string::npos) << why;
}

// k-connectors are not mixed with a hierarchy.
TEST(Hierarchy, KConnectorsAreRefusedWithAHierarchy) {
  Product p = syntheticProduct("complete:4");
  declare(p, "C", "p1+p2");
  BuildOptions o;
  o.maxArity = 3;
  EXPECT_THROW(buildAndOrGraph(p, SplitFeasibility(p, DirectionSet{}, nullptr), DirectionSet{}, o),
               std::invalid_argument);
}

}  // namespace
}  // namespace asmplan
