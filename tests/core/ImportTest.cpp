// Import from meshes (core/io/ProductImport.hpp) on the Bourjault pens of
// ../shared/data/aplan, with expectations from their geometry: the pen is a
// coaxial stack along x (ink in the cartridge, the cartridge in the head,
// the head in the body, the button and the cap on the body's ends), so
// every contact is a cylindrical fit about the x axis, the contacts form a
// tree, and a coaxial fit stops each part moving across the axis against
// its neighbours. The detailed pen is the same pen: the same liaisons.
// Smoke tests import every assembly of the data and compute its blocking.
#include <algorithm>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/feasibility/DirectionalBlocking.hpp"
#include "core/feasibility/Directions.hpp"
#include "core/support/InputError.hpp"
#include "core/mesh/MeshWriter.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/io/ProductImport.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/mesh/RayHits.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

std::filesystem::path data(const std::string& folder) { return test::sourceRoot() / "../shared/data/aplan" / folder; }

#define REQUIRE_DATA(folder)                                                                     \
  if (!std::filesystem::exists(data(folder) / "manifest.json"))                                   \
  GTEST_SKIP() << "no " << data(folder) << " (the shared data lives beside the repository)"

std::set<std::pair<std::string, std::string>> liaisonNames(const Product& p) {
  std::set<std::pair<std::string, std::string>> s;
  for (const auto& l : p.liaisons) s.insert(std::minmax(p.parts[static_cast<std::size_t>(l.a)].name, p.parts[static_cast<std::size_t>(l.b)].name));
  return s;
}

TEST(Import, PenIsACoaxialStack) {
  REQUIRE_DATA("001_bourjault_pen_simple");
  const ImportedProduct imp = importProduct(data("001_bourjault_pen_simple").string(), {});
  const Product& p = imp.product;
  ASSERT_EQ(p.partCount(), 6);
  EXPECT_DOUBLE_EQ(p.contactTolerance, 0.1);  // a pen is far smaller than 1000 mm: the 0.1 mm floor
  const std::set<std::pair<std::string, std::string>> expected{
      {"cartridge_001", "ink_001"}, {"cartridge_001", "head_001"}, {"body_001", "head_001"},
      {"body_001", "button_001"},   {"body_001", "cap_001"}};
  EXPECT_EQ(liaisonNames(p), expected);
  ASSERT_EQ(imp.components.size(), 1u);  // five contacts joining six parts: a tree
  for (std::size_t k = 0; k < imp.contacts.size(); ++k) {
    const Contact& c = imp.contacts[k];
    EXPECT_EQ(c.kind, Contact::Cylindrical) << imp.evidence[k];
    EXPECT_GT(std::abs(c.axis.x()), 0.9999) << imp.evidence[k];  // about x, snapped
    EXPECT_EQ(p.liaisons[k].joint.type, JointType::Cylindrical);
    EXPECT_EQ(p.operations[static_cast<std::size_t>(p.liaisons[k].operation)].name, "insert");
  }
  EXPECT_TRUE(imp.fasteners.empty());  // nothing small holds two parts: no screws in a pen
  // Across the axis, each part is held by the parts it fits with.
  DirectionSet dirs;
  dirs.add(Eigen::Vector3d::UnitY());
  dirs.add(Eigen::Vector3d::UnitZ());
  const DirectionalBlocking b = DirectionalBlocking::compute(p, dirs);
  for (const auto& l : p.liaisons)
    for (int d = 0; d < dirs.size(); ++d) {
      EXPECT_TRUE(b.blockers(d, l.a).test(l.b)) << p.parts[static_cast<std::size_t>(l.a)].name << " along " << dirs.names[static_cast<std::size_t>(d)];
      EXPECT_TRUE(b.blockers(d, l.b).test(l.a)) << p.parts[static_cast<std::size_t>(l.b)].name << " along " << dirs.names[static_cast<std::size_t>(d)];
    }
  // It plans: every node is a connected subassembly of the tree (at most its
  // 24 subtrees), and the whole pen has a plan.
  ProductAnalysis a(p);
  const BuildResult r = a.buildGraph();
  EXPECT_EQ(r.status, BuildStatus::Complete);
  EXPECT_LE(r.graph.nodeCount(), 24u);
  EXPECT_GT(r.graph.hyperarcCount(), 0u);
}

TEST(Import, DetailedPenHasTheSameLiaisons) {
  REQUIRE_DATA("001_bourjault_pen_simple");
  REQUIRE_DATA("002_bourjault_pen_complex");
  const ImportedProduct simple = importProduct(data("001_bourjault_pen_simple").string(), {});
  const ImportedProduct complex = importProduct(data("002_bourjault_pen_complex").string(), {});
  EXPECT_EQ(liaisonNames(simple.product), liaisonNames(complex.product));
}

// The graph's nodes and hyperarcs by part names: what two products with
// the same parts must share when they plan alike.
std::set<std::string> graphByNames(const Product& p, const AndOrGraph& g) {
  std::set<std::string> out;
  for (std::size_t n = 0; n < g.nodeCount(); ++n) out.insert(p.partSetName(g.nodeParts(n)));
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h) {
    std::vector<std::string> kids;
    for (std::uint32_t c : g.arcChildren(h)) kids.push_back(p.partSetName(g.nodeParts(c)));
    std::sort(kids.begin(), kids.end());
    std::string arc = p.partSetName(g.nodeParts(g.arcParent(h))) + " ->";
    for (const auto& k : kids) arc += " " + k;
    out.insert(arc);
  }
  return out;
}

// The project's own meshes, placed by assets/products/simple/manifest.json
// and imported from scratch, give the hand-written product's liaisons (the
// stick in the tube touches it nowhere: a part in a bore) and its AND/OR
// graph; with the gravity import proposes (-z, the handle the base) no
// node hangs the stick from the cap.
TEST(Import, SimpleProductFromItsMeshesPlansAsTheHandWrittenOne) {
  const Product written = loadProduct(test::simpleProductDir().string());
  ImportOptions flat;
  flat.stability = false;
  const ImportedProduct imp = importProduct(test::simpleProductDir().string(), flat);
  EXPECT_EQ(liaisonNames(imp.product), liaisonNames(written));
  EXPECT_TRUE(imp.overlaps.empty());
  const BuildResult a = ProductAnalysis(imp.product).buildGraph(), b = ProductAnalysis(written).buildGraph();
  ASSERT_EQ(a.status, BuildStatus::Complete);
  ASSERT_EQ(b.status, BuildStatus::Complete);
  EXPECT_EQ(graphByNames(imp.product, a.graph), graphByNames(written, b.graph));

  const ImportedProduct standing = importProduct(test::simpleProductDir().string(), {});
  const Product& p = standing.product;
  ASSERT_TRUE(p.hasGravity) << standing.stabilityEvidence;
  EXPECT_EQ(p.gravity, -Eigen::Vector3d::UnitZ());
  EXPECT_EQ(p.parts[static_cast<std::size_t>(p.base)].name, "handle");
  const BuildResult s = ProductAnalysis(p).buildGraph();
  ASSERT_EQ(s.status, BuildStatus::Complete);
  const auto nodes = graphByNames(p, s.graph);
  EXPECT_FALSE(nodes.count("cap+stick")) << "the stick hangs from the cap";
  EXPECT_TRUE(nodes.count("stick+handle"));  // the stick stands in the handle
  EXPECT_EQ(bestAssemblyPlans(s.graph, p, PlanOptions{}).status, PlanStatus::Solved);
}

TEST(Import, EveryAssemblyOfTheDataImports) {
  for (const std::string folder : {"001_bourjault_pen_simple", "002_bourjault_pen_complex", "003_multiplate_clutch",
                                   "004_shear_mold", "005_centrifugal_pump", "006_diaphragm_pump", "008_toy_truck"}) {
    if (!std::filesystem::exists(data(folder) / "manifest.json")) GTEST_SKIP() << "no " << data(folder);
    if (!test::runsRealAssembly(data(folder))) continue;
    const ImportedProduct imp = importProduct(data(folder).string(), {});
    const Product& p = imp.product;
    EXPECT_EQ(p.liaisons.size(), imp.contacts.size()) << folder;
    EXPECT_EQ(imp.evidence.size(), imp.contacts.size()) << folder;
    EXPECT_GE(p.liaisons.size(), static_cast<std::size_t>(p.partCount() - 1)) << folder << ": connected needs n-1";
    EXPECT_EQ(imp.components.size(), 1u) << folder << ": the contact graph is connected";
    for (const auto& l : p.liaisons) EXPECT_LT(l.a, l.b);
  }
}

// A bolt whose head is far wider than its shank (head radius 8, shank 3),
// through a plate into a block: its shank fits both holes, its head rests on
// the plate. It is a fastener, and its two liaisons are screwed; the plate
// resting on the block is placed.
TEST(Import, BoltWithAWideHeadIsAFastener) {
  const auto dir = test::tempDir() / "bolt";
  std::filesystem::create_directories(dir);
  writeStl(test::lathe({{0, 0}, {3, 0}, {3, 20}, {8, 20}, {8, 24}, {0, 24}}), (dir / "bolt.stl").string());
  writeStl(test::lathe({{3, 15}, {30, 15}, {30, 20}, {3, 20}}), (dir / "plate.stl").string());
  writeStl(test::lathe({{3, -5}, {30, -5}, {30, 15}, {3, 15}}), (dir / "block.stl").string());
  const ImportedProduct imp = importProduct(dir.string(), {});
  const Product& p = imp.product;
  ASSERT_EQ(imp.fasteners.size(), 1u);
  EXPECT_EQ(p.parts[static_cast<std::size_t>(imp.fasteners[0])].name, "bolt");
  ASSERT_EQ(p.liaisons.size(), 3u);
  for (const auto& l : p.liaisons) {
    const bool bolt = p.parts[static_cast<std::size_t>(l.a)].name == "bolt" || p.parts[static_cast<std::size_t>(l.b)].name == "bolt";
    EXPECT_EQ(p.operations[static_cast<std::size_t>(l.operation)].name, bolt ? "screw" : "place");
  }
}

// A bolt through clearance holes of two plates (its shank touches neither),
// its head on the upper plate, a nut on its end under the lower plate: both
// are fasteners, and every liaison they have is screwed and rigid (the
// nut's face on the lower plate is a seat), the plates are placed. With
// gravity along -z the nut, under the lower plate, falls until it is
// screwed on (a seat holds nothing before): the plan puts it on last. The nut's bore is drawn either 0.3 smaller than the shank
// (a shallow overlap, a zero-clearance fit) or as a ringed thread crossing
// the bolt's (1.5 deep: a fit found in the interpenetration).
TEST(Import, BoltInClearanceHolesAndItsNutAreFasteners) {
  for (const bool threaded : {false, true}) {
    const auto dir = test::tempDir() / (threaded ? "clearance-threaded" : "clearance");
    std::filesystem::create_directories(dir);
    std::vector<std::pair<double, double>> bolt{{0, -3}}, nut{{threaded ? 4.5 : 3.7, 0}, {10, 0}, {10, 10}};
    for (int z = -3; z <= 10; ++z) bolt.push_back({threaded && z % 2 != 0 ? 5.0 : 4.0, z});
    bolt.insert(bolt.end(), {{4, 30}, {8, 30}, {8, 34}, {0, 34}});
    for (int z = 10; z >= 1; --z) nut.push_back({threaded ? (z % 2 == 0 ? 4.5 : 3.5) : 3.7, z});
    writeStl(test::lathe(bolt, 48), (dir / "bolt.stl").string());
    writeStl(test::lathe(nut, 48), (dir / "nut.stl").string());
    writeStl(test::lathe({{5.5, 20}, {40, 20}, {40, 30}, {5.5, 30}}, 48), (dir / "upper.stl").string());
    writeStl(test::lathe({{5.5, 10}, {40, 10}, {40, 20}, {5.5, 20}}, 48), (dir / "lower.stl").string());
    const ImportedProduct imp = importProduct(dir.string(), {});
    const Product& p = imp.product;
    std::set<std::string> fasteners;
    for (int f : imp.fasteners) fasteners.insert(p.parts[static_cast<std::size_t>(f)].name);
    EXPECT_EQ(fasteners, (std::set<std::string>{"bolt", "nut"})) << threaded;
    ASSERT_EQ(p.liaisons.size(), 4u) << threaded;
    for (std::size_t k = 0; k < p.liaisons.size(); ++k) {
      const auto& l = p.liaisons[k];
      const std::string a = p.parts[static_cast<std::size_t>(l.a)].name, b = p.parts[static_cast<std::size_t>(l.b)].name;
      const bool placed = fasteners.count(a) == 0 && fasteners.count(b) == 0;
      EXPECT_EQ(l.seat, a == "lower" && b == "nut") << a << "-" << b;
      EXPECT_EQ(p.operations[static_cast<std::size_t>(l.operation)].name, placed ? "place" : "screw")
          << a << "-" << b << ": " << imp.evidence[k];
      EXPECT_EQ(l.joint.type, placed ? JointType::Planar : JointType::Rigid) << a << "-" << b;
      if (a == "bolt" && b == "nut") {
        EXPECT_EQ(l.hasFit, threaded) << imp.evidence[k];
        EXPECT_NE(imp.evidence[k].find("looks like a fastener"), std::string::npos) << imp.evidence[k];
      }
      if ((a == "nut" || b == "nut") && a != "bolt") {
        EXPECT_NE(imp.evidence[k].find("nut looks like a nut"), std::string::npos) << imp.evidence[k];
      }
      if (a == "bolt" && b == "upper") {
        EXPECT_NE(imp.evidence[k].find("its head rests here"), std::string::npos) << imp.evidence[k];
      }
    }
    EXPECT_TRUE(imp.overlaps.empty()) << threaded;
    Product standing = p;
    standing.hasGravity = true;
    standing.gravity = -Eigen::Vector3d::UnitZ();
    standing.base = -1;
    const BuildResult built = ProductAnalysis(standing).buildGraph();
    ASSERT_EQ(built.status, BuildStatus::Complete);
    const auto nodes = graphByNames(standing, built.graph);
    EXPECT_FALSE(nodes.count("lower+nut")) << "the nut hangs under the plate";
    EXPECT_TRUE(nodes.count("bolt+lower+upper"));  // the bolt through both plates, then the nut
    EXPECT_EQ(bestAssemblyPlans(built.graph, standing, PlanOptions{}).status, PlanStatus::Solved) << threaded;
  }
}

// Inside a pin, outside through a sleeve's bore, even along rays aimed
// straight at the lathed meshes' vertices and edges (the axes a caller
// picks), which a single ray would count twice.
TEST(Import, InsideSolidIsNotFooledByVertices) {
  for (const int sides : {4, 8, 48}) {
    const TriangleMesh pin = test::lathe({{0, 0}, {5, 0}, {5, 30}, {0, 30}}, sides);
    const TriangleMesh sleeve = test::lathe({{5, 0}, {20, 0}, {20, 30}, {5, 30}}, sides);
    for (const Eigen::Vector3d& across : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 1, 0)}) {
      EXPECT_TRUE(insideSolid(pin, {0, 0, 15}, across)) << sides;
      EXPECT_FALSE(insideSolid(sleeve, {0, 0, 15}, across)) << sides;
      EXPECT_FALSE(insideSolid(pin, {0, 0, 40}, across)) << sides;
    }
  }
}

// A peg in a hole of the same section, both drawn with `sides` flat sides:
// a square, a hexagon or an octagon is a prismatic fit along the peg (it
// cannot turn), a finely meshed circle a cylindrical one.
TEST(Import, SquarePegIsPrismaticAndRoundPegCylindrical) {
  for (const int sides : {4, 6, 8, 32}) {
    const auto dir = test::tempDir() / ("peg" + std::to_string(sides));
    std::filesystem::create_directories(dir);
    writeStl(test::lathe({{0, 0}, {5, 0}, {5, 30}, {0, 30}}, sides), (dir / "peg.stl").string());
    writeStl(test::lathe({{5, 5}, {20, 5}, {20, 20}, {5, 20}}, sides), (dir / "block.stl").string());
    const ImportedProduct imp = importProduct(dir.string(), {});
    const Product& p = imp.product;
    ASSERT_EQ(p.liaisons.size(), 1u) << sides;
    const Joint& j = p.liaisons[0].joint;
    EXPECT_EQ(j.type, sides == 32 ? JointType::Cylindrical : JointType::Prismatic) << sides << ": " << imp.evidence[0];
    EXPECT_NEAR(std::abs(j.axis.z()), 1, 1e-9) << sides;
    EXPECT_EQ(p.operations[static_cast<std::size_t>(p.liaisons[0].operation)].name, "insert");
    if (sides != 32) {
      EXPECT_NE(imp.evidence[0].find(std::to_string(sides) + " flat sides"), std::string::npos) << imp.evidence[0];
    }
    // The product.json written reads back with the same joint.
    const auto out = dir / "product";
    std::filesystem::create_directories(out / "meshes");
    std::vector<std::string> meshes;
    for (const auto& part : p.parts) {
      writeStl(*part.mesh, (out / "meshes" / (part.name + ".stl")).string());
      meshes.push_back("meshes/" + part.name + ".stl");
    }
    test::writeFile(out / "product.json", importedProductJson(imp, meshes));
    const Product back = loadProduct(out.string());
    EXPECT_EQ(back.liaisons[0].joint.type, j.type);
    EXPECT_TRUE(back.liaisons[0].joint.axis.isApprox(j.axis));
  }
}

TEST(Import, BadSourcesNameTheProblem) {
  const auto dir = test::tempDir();
  EXPECT_THROW(importProduct((dir / "missing").string(), {}), InputError);
  std::filesystem::create_directories(dir / "empty");
  try {
    importProduct((dir / "empty").string(), {});
    FAIL() << "an empty folder imported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no meshes found"), std::string::npos) << e.what();
  }
  test::writeFile(dir / "m" / "manifest.json", R"({"parts": [{"name": "a"}]})");
  try {
    importProduct((dir / "m").string(), {});
    FAIL() << "a part without a mesh imported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parts[0]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace asmplan
