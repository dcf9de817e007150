// The cluster proposal (core/search/ClusterProposal) on small products built from
// boxes, where the right answer can be seen: a tower of plates with pins on
// top, planned in levels of a few units.
#include "core/search/ClusterProposal.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/counting/Counts.hpp"
#include "core/model/Hierarchy.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

using test::box;

// Six plates stacked along z, each a little smaller than the one below (so
// no two have the same mesh), and four identical pins standing on the top
// plate. Each plate rests on the one below (planar, place); each pin on the
// top plate.
Product tower(bool pins) {
  std::vector<std::pair<std::string, TriangleMesh>> parts;
  for (int k = 0; k < 6; ++k)
    parts.emplace_back("plate" + std::to_string(k), box({0, 0, 1.0 * k}, {20.0 - k, 20.0 - k, 1.0 * k + 1}));
  if (pins)
    for (int k = 0; k < 4; ++k)
      parts.emplace_back("pin" + std::to_string(k), box({1.0 + 3 * k, 1, 6}, {2.0 + 3 * k, 2, 9}));
  Product p = test::meshProduct(parts);
  for (int k = 0; k + 1 < 6; ++k)
    test::addLiaison(p, "plate" + std::to_string(k), "plate" + std::to_string(k + 1),
                     Joint{}, "place");
  if (pins)
    for (int k = 0; k < 4; ++k) test::addLiaison(p, "plate5", "pin" + std::to_string(k), Joint{}, "place");
  return p;
}

TEST(ClusterProposal, IdenticalPinsOnOnePlateAreOneGroup) {
  const Product p = tower(true);
  const ProductAnalysis a(p);
  ClusterOptions o;
  o.maxUnits = 20;  // no subassemblies needed
  const ClusterProposal c = proposeClusters(a, o);
  ASSERT_EQ(c.interchangeable.size(), 1u);
  EXPECT_EQ(p.partSetName(c.interchangeable[0].set.parts), "pin0+pin1+pin2+pin3");
  // Resting on the plate, they can leave it together (upwards, or sliding off).
  EXPECT_NE(c.interchangeable[0].evidence.find("joined to plate5, all leaving along"), std::string::npos)
      << c.interchangeable[0].evidence;
  EXPECT_TRUE(c.subassemblies.empty());
}

TEST(ClusterProposal, EveryLevelKeepsAtMostMaxUnitsAndEachSubassemblyLeavesInOnePiece) {
  Product p = tower(true);
  const ProductAnalysis a(p);
  ClusterOptions o;
  o.maxUnits = 3;
  const ClusterProposal c = proposeClusters(a, o);
  EXPECT_TRUE(c.unresolved.empty());
  ASSERT_FALSE(c.subassemblies.empty());
  for (const auto& s : c.subassemblies) p.subassemblies.push_back(s.set);
  for (const auto& g : c.interchangeable) p.interchangeable.push_back(g.set);
  const Hierarchy h(p);  // valid: nested or disjoint, connected
  for (std::size_t l = 0; l < h.levels().size(); ++l) {
    const auto& level = h.levels()[l];
    EXPECT_LE(level.units.size(), 3u) << level.name;
    if (l == 0) continue;
    // It leaves the rest of its parent level along some direction.
    const PartSet rest = h.levels()[static_cast<std::size_t>(level.parent)].parts.minus(level.parts);
    bool leaves = false;
    for (int d = 0; d < a.blocking()->directionCount(); ++d)
      leaves = leaves || a.blocking()->free(d, level.parts, rest) || a.blocking()->free(d, rest, level.parts);
    EXPECT_TRUE(leaves) << level.name;
  }
  // And the product plans with them.
  const ProductAnalysis clustered(p);
  const BuildResult r = clustered.buildGraph();
  ASSERT_EQ(r.status, BuildStatus::Complete) << r.message;
  EXPECT_GT(countTrees(r.graph), 0);
}

// Nested subassemblies (the tower needs several levels of 3 units) are told
// apart: each is named after a part of its own, not in a subassembly nested
// in it, and its evidence names the level it is taken out of by its final
// name.
TEST(ClusterProposal, NestedSubassembliesHaveDistinctNamesAndNameTheirLevel) {
  const Product p = tower(false);
  const ProductAnalysis a(p);
  ClusterOptions o;
  o.maxUnits = 3;
  const ClusterProposal c = proposeClusters(a, o);
  ASSERT_GE(c.subassemblies.size(), 2u);
  std::set<std::string> names;
  for (std::size_t k = 0; k < c.subassemblies.size(); ++k) {
    const ProposedSet& s = c.subassemblies[k];
    EXPECT_TRUE(names.insert(s.set.name).second) << s.set.name << " twice";
    const std::string prefix = "sub" + std::to_string(k + 1) + "_";
    ASSERT_EQ(s.set.name.rfind(prefix, 0), 0u) << s.set.name;
    const int part = p.partIndex(s.set.name.substr(prefix.size()));
    ASSERT_GE(part, 0) << s.set.name;
    EXPECT_TRUE(s.set.parts.test(part)) << s.set.name;
    std::string level = "the product";
    int smallest = p.partCount() + 1;
    for (const auto& other : c.subassemblies) {
      const bool inside = s.set.parts.subsetOf(other.set.parts) && !(s.set.parts == other.set.parts);
      if (inside && other.set.parts.count() < smallest) smallest = other.set.parts.count(), level = other.set.name;
      if (other.set.parts.subsetOf(s.set.parts) && !(other.set.parts == s.set.parts)) {
        EXPECT_FALSE(other.set.parts.test(part)) << s.set.name << " is named after a part of " << other.set.name;
      }
    }
    EXPECT_NE(s.evidence.find("rest of " + level + " "), std::string::npos) << s.evidence;
    EXPECT_EQ(s.evidence.find('\x1f'), std::string::npos) << s.evidence;
  }
}

// Without groups, the clustered graph is part of the flat one: every node
// it has, the flat graph has, and it has no more trees.
TEST(ClusterProposal, ClusteredGraphIsPartOfTheFlatGraph) {
  Product p = tower(false);
  const ProductAnalysis flat(p);
  const BuildResult all = flat.buildGraph();
  ASSERT_EQ(all.status, BuildStatus::Complete);
  ClusterOptions o;
  o.maxUnits = 3;
  const ClusterProposal c = proposeClusters(flat, o);
  ASSERT_TRUE(c.interchangeable.empty());
  ASSERT_FALSE(c.subassemblies.empty());
  for (const auto& s : c.subassemblies) p.subassemblies.push_back(s.set);
  const ProductAnalysis clustered(p);
  const BuildResult r = clustered.buildGraph();
  ASSERT_EQ(r.status, BuildStatus::Complete);
  EXPECT_LT(r.graph.nodeCount(), all.graph.nodeCount());
  for (std::size_t n = 0; n < r.graph.nodeCount(); ++n) EXPECT_GE(all.graph.findNode(r.graph.nodeParts(n)), 0);
  EXPECT_GT(countTrees(r.graph), 0);
  EXPECT_LE(countTrees(r.graph), countTrees(all.graph));
}

}  // namespace
}  // namespace asmplan
