// Stability from geometry (core/feasibility/Stability.hpp): a subassembly is a node only
// if, held by its base or its largest part, nothing of it falls along
// gravity. On a fixture of a base plate, two pins standing in blind holes
// of the base, a block over them (the pins pass its holes with clearance)
// and a lid resting on the pins' ends, no plan hangs a pin or stands pins
// on an upside-down lid: every subassembly that holds a pin holds the base.
#include "core/feasibility/Stability.hpp"

#include <array>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "core/mesh/MeshWriter.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductImport.hpp"
#include "core/graph/SplitExplanation.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

// The closed surface of a set of filled cubic cells (cell size `cell`,
// corner `origin`): the faces between a filled and an empty cell, facing the
// empty one. Filled cells must not touch along an edge only.
TriangleMesh cells(const std::vector<std::array<int, 3>>& filled, double cell, const Eigen::Vector3d& origin) {
  std::map<std::array<int, 3>, bool> in;
  for (const auto& c : filled) in[c] = true;
  TriangleMesh m;
  std::map<std::array<int, 3>, std::uint32_t> ids;
  auto vertex = [&](int x, int y, int z) {
    auto [it, fresh] = ids.emplace(std::array<int, 3>{x, y, z}, static_cast<std::uint32_t>(m.vertices.size()));
    if (fresh) m.vertices.push_back(origin + cell * Eigen::Vector3d(x, y, z));
    return it->second;
  };
  for (const auto& c : filled)
    for (int axis = 0; axis < 3; ++axis)
      for (int side : {0, 1}) {
        std::array<int, 3> n = c;
        n[static_cast<std::size_t>(axis)] += side ? 1 : -1;
        if (in.count(n)) continue;
        // The face's corners, counter-clockwise seen from outside.
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        std::array<std::array<int, 3>, 4> q;
        for (int k = 0; k < 4; ++k) {
          q[static_cast<std::size_t>(k)] = c;
          q[static_cast<std::size_t>(k)][static_cast<std::size_t>(axis)] += side;
        }
        q[1][static_cast<std::size_t>(u)] += 1;
        q[2][static_cast<std::size_t>(u)] += 1;
        q[2][static_cast<std::size_t>(v)] += 1;
        q[3][static_cast<std::size_t>(v)] += 1;
        std::array<std::uint32_t, 4> id;
        for (int k = 0; k < 4; ++k) id[static_cast<std::size_t>(k)] = vertex(q[static_cast<std::size_t>(k)][0], q[static_cast<std::size_t>(k)][1], q[static_cast<std::size_t>(k)][2]);
        if (side) {
          m.triangles.push_back({id[0], id[1], id[2]});
          m.triangles.push_back({id[0], id[2], id[3]});
        } else {
          m.triangles.push_back({id[0], id[2], id[1]});
          m.triangles.push_back({id[0], id[3], id[2]});
        }
      }
  return m;
}

// A plate of 12 x 6 cells of 5 mm, `layers` high from z0, without the
// cells (2, 2) and (9, 2) in the layers listed as holed.
TriangleMesh plate(double z0, int layers, const std::vector<int>& holed) {
  std::vector<std::array<int, 3>> filled;
  for (int z = 0; z < layers; ++z)
    for (int x = 0; x < 12; ++x)
      for (int y = 0; y < 6; ++y) {
        const bool hole = std::find(holed.begin(), holed.end(), z) != holed.end() && y == 2 && (x == 2 || x == 9);
        if (!hole) filled.push_back({x, y, z});
      }
  return cells(filled, 5, {0, 0, z0});
}

TriangleMesh pinAt(double x, double y) {
  TriangleMesh m = test::lathe({{0, 5}, {2, 5}, {2, 30}, {0, 30}}, 24);
  for (auto& v : m.vertices) v += Eigen::Vector3d(x, y, 0);
  return m;
}

std::filesystem::path fixture() {
  const auto dir = test::tempDir() / "fixture";
  if (std::filesystem::exists(dir)) return dir;
  std::filesystem::create_directories(dir);
  writeStl(plate(0, 2, {1}), (dir / "base.stl").string());        // blind holes from z 5
  writeStl(plate(10, 2, {0, 1}), (dir / "block.stl").string());   // through holes
  writeStl(pinAt(12.5, 12.5), (dir / "pin_left.stl").string());   // r 2 in 5 mm holes: clearance
  writeStl(pinAt(47.5, 12.5), (dir / "pin_right.stl").string());  // z 5 to 30
  writeStl(test::box({5, 5, 30}, {55, 20, 35}), (dir / "lid.stl").string());
  return dir;
}

TEST(Stability, ImportProposesGravityAndTheBaseFromTheGeometry) {
  const ImportedProduct imp = importProduct(fixture().string(), {});
  const Product& p = imp.product;
  ASSERT_TRUE(p.hasGravity) << imp.stabilityEvidence;
  EXPECT_EQ(p.gravity, -Eigen::Vector3d::UnitZ());
  ASSERT_GE(p.base, 0);
  EXPECT_EQ(p.parts[static_cast<std::size_t>(p.base)].name, "base") << imp.stabilityEvidence;
  EXPECT_TRUE(imp.fasteners.empty());  // plain pins in clearance holes are no screws
  EXPECT_EQ(p.liaisons.size(), 5u);    // base-block, base-pins, lid-pins: the pins clear the block's holes
}

TEST(Stability, FixtureNeverHangsAPinOrStandsPinsOnTheLid) {
  ImportedProduct imp = importProduct(fixture().string(), {});
  const int base = imp.product.partIndex("base");
  const PartSet pins = parsePartSet(imp.product, "pin_left+pin_right", "test", "");
  auto nodesWithAPinButNoBase = [&](const Product& p) {
    const ProductAnalysis a(p);
    const BuildResult r = a.buildGraph();
    EXPECT_EQ(r.status, BuildStatus::Complete) << r.message;
    int n = 0;
    for (std::size_t k = 0; k < r.graph.nodeCount(); ++k) {
      const PartSet s = r.graph.nodeParts(k);
      if (s.count() > 1 && s.intersects(pins) && !s.test(base)) ++n;
    }
    return n;
  };
  EXPECT_EQ(nodesWithAPinButNoBase(imp.product), 0);
  imp.product.hasGravity = false;  // without stability the lid carries pins
  EXPECT_GT(nodesWithAPinButNoBase(imp.product), 0);
}

TEST(Stability, ExplainSaysWhatFallsAndWhatHoldsIt) {
  const ImportedProduct imp = importProduct(fixture().string(), {});
  const ProductAnalysis a(imp.product);
  const Product& p = a.product();
  const SplitExplanation e = explainSplit(a, parsePartSet(p, "lid+pin_left", "test", ""), parsePartSet(p, "base+block+pin_right", "test", ""));
  EXPECT_EQ(e.firstUnstable, "pin_left falls along -z out of lid (held by lid, its largest part)");
  EXPECT_TRUE(e.secondStable) << e.secondUnstable;
  EXPECT_FALSE(e.feasible);
}

TEST(Stability, RigidLiaisonsHoldWhatWouldFall) {
  // A small block under a large one: held by the large one, it falls,
  // unless the two are rigidly joined.
  Product p = test::meshProduct({{"small", test::box({0, 0, 0}, {2, 2, 2})}, {"large", test::box({-5, -5, 2}, {5, 5, 4})}});
  test::addLiaison(p, "small", "large", Joint{}, "place");
  p.liaisons[0].joint.type = JointType::Planar;
  p.hasGravity = true;
  {
    const ProductAnalysis a(p);
    EXPECT_FALSE(a.stability().stable(p.allParts()));
    EXPECT_EQ(a.buildGraph().status, BuildStatus::NotAssemblable);
  }
  p.liaisons[0].joint.type = JointType::Rigid;
  {
    const ProductAnalysis a(p);
    EXPECT_TRUE(a.stability().stable(p.allParts()));
  }
  // Upside up, the small block stands on the large one.
  p.gravity = Eigen::Vector3d::UnitZ();
  p.liaisons[0].joint.type = JointType::Planar;
  {
    const ProductAnalysis a(p);
    EXPECT_TRUE(a.stability().stable(p.allParts()));
  }
}

}  // namespace
}  // namespace asmplan
