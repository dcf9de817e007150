// Interpenetrating meshes as an engineer reads them (core/feasibility/Interference.hpp):
// a pin pressed into an undersized bore and a bolt whose thread is modelled
// into its nut are fits along their axis; a conical face through a plate is
// a modelling defect. The blocking relation honours what product.json says
// of such a pair: a "fit" slides along its axis only, an ignored overlap
// never blocks.
#include "core/feasibility/Interference.hpp"

#include <gtest/gtest.h>

#include "core/feasibility/DirectionalBlocking.hpp"
#include "core/feasibility/Directions.hpp"
#include "core/mesh/MeshErosion.hpp"
#include "core/mesh/MeshWriter.hpp"
#include "core/io/ProductImport.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

// A pin of radius 5 in a sleeve whose bore has radius 4: 1 mm of
// interference all round, more than erosion takes for modelling noise.
TriangleMesh pin() { return test::lathe({{0, -5}, {5, -5}, {5, 25}, {0, 25}}, 48); }
TriangleMesh sleeve() { return test::lathe({{4, 0}, {15, 0}, {15, 20}, {4, 20}}, 48); }

// A ringed thread: the bolt's radius runs 4, 5, 4, ... every millimetre
// along z, and the nut's bore 4.5, 3.5, 4.5, ... half a period out of
// phase, so that their flanks cross (1.5 deep at the bolt's crests).
TriangleMesh bolt() {
  std::vector<std::pair<double, double>> profile{{0, -4}, {4, -4}};
  for (int z = -3; z <= 14; ++z) profile.push_back({z % 2 == 0 ? 4.0 : 5.0, z});
  profile.push_back({4, 15});
  profile.push_back({0, 15});
  return test::lathe(profile, 48);
}
TriangleMesh nut() {
  std::vector<std::pair<double, double>> profile{{4.5, 0}, {10, 0}, {10, 10}};
  for (int z = 10; z >= 1; --z) profile.push_back({z % 2 == 0 ? 4.5 : 3.5, z});
  return test::lathe(profile, 48);
}

Interference analyse(const TriangleMesh& a, const TriangleMesh& b) {
  return analyseInterference(erode(a, 0.05), erode(b, 0.05), 0.4);
}

TEST(Interference, PressedPinIsAFitAlongItsAxis) {
  const Interference f = analyse(pin(), sleeve());
  ASSERT_EQ(f.shape, Interference::Fit) << f.evidence;
  EXPECT_FALSE(f.threaded);
  EXPECT_GT(std::abs(f.axis.z()), 0.999);
  EXPECT_LT(Eigen::Vector2d(f.point.x(), f.point.y()).norm(), 0.05);  // the axis through the centre
  EXPECT_EQ(f.inner, 0);                                              // the pin is inside
  EXPECT_GT(f.depth, 0.9);  // the interference less the erosion
  EXPECT_LT(f.depth, 1.4);
  EXPECT_NE(f.evidence.find("press fit"), std::string::npos) << f.evidence;
}

TEST(Interference, ModelledThreadIsAThreadedFit) {
  const Interference f = analyse(nut(), bolt());
  ASSERT_EQ(f.shape, Interference::Fit) << f.evidence;
  EXPECT_TRUE(f.threaded) << f.evidence;
  EXPECT_GT(std::abs(f.axis.z()), 0.999);
  EXPECT_EQ(f.inner, 1);  // the bolt, second here
  EXPECT_GT(f.depth, 0.9);
  EXPECT_LE(f.depth, kFitDepthShare * f.radius);
}

TEST(Interference, ConicalFaceThroughAPlateIsADefect) {
  // A cone standing through a plate: its faces cross the plate on one
  // slope only, and no draw towards the axis frees them.
  const auto cone = test::lathe({{0, 0}, {20, 0}, {0, 20}}, 48);
  const auto plate = test::box({-30, -30, 8}, {30, 30, 10});
  const Interference f = analyse(cone, plate);
  EXPECT_EQ(f.shape, Interference::Other) << f.evidence;
  const std::string advice = overlapAdvice("cone", "plate", f);
  EXPECT_NE(advice.find("\"overlap\": \"ignore\""), std::string::npos) << advice;
}

TEST(Interference, TouchingPartsDoNotInterpenetrate) {
  const auto lower = test::box({0, 0, 0}, {10, 10, 5}), upper = test::box({0, 0, 5}, {10, 10, 10});
  EXPECT_EQ(analyse(lower, upper).area, 0);
}

struct Blocking {
  Product product;
  DirectionSet dirs;
  DirectionalBlocking b;
  explicit Blocking(Product p)
      : product(std::move(p)), dirs(candidateDirections(product)), b(DirectionalBlocking::compute(product, dirs)) {}
  bool blocks(const std::string& part, const std::string& blocker, const std::string& dir) const {
    int d = -1;
    for (int k = 0; k < dirs.size(); ++k)
      if (dirs.names[static_cast<std::size_t>(k)] == dir) d = k;
    EXPECT_GE(d, 0) << dir;
    return b.blockers(d, product.partIndex(part)).test(product.partIndex(blocker));
  }
};

Product pinInSleeve() {
  Product p = test::meshProduct({{"pin", pin()}, {"sleeve", sleeve()}});
  test::addLiaison(p, "pin", "sleeve", Joint{}, "place");
  return p;
}

TEST(Interference, DeclaredFitSlidesAlongItsAxisOnly) {
  Product p = pinInSleeve();
  {
    Blocking k(p);  // nothing declared: the overlap blocks everything
    ASSERT_EQ(k.b.overlaps().size(), 1u);
    for (const char* d : {"+z", "-z", "+x", "-x"}) EXPECT_TRUE(k.blocks("pin", "sleeve", d)) << d;
  }
  p.liaisons[0].hasFit = true;
  p.liaisons[0].fit.axis = Eigen::Vector3d::UnitZ();
  {
    Blocking k(p);
    EXPECT_TRUE(k.b.overlaps().empty());
    ASSERT_EQ(k.b.fits().size(), 1u);
    EXPECT_EQ(k.b.fits()[0].inner, 0);  // found from the geometry: the pin
    for (const char* d : {"+z", "-z"}) {
      EXPECT_FALSE(k.blocks("pin", "sleeve", d)) << d;
      EXPECT_FALSE(k.blocks("sleeve", "pin", d)) << d;
    }
    for (const char* d : {"+x", "-x"}) EXPECT_TRUE(k.blocks("pin", "sleeve", d)) << d;
  }
  p.liaisons[0].hasFit = false;
  p.liaisons[0].overlapIgnored = true;
  {
    Blocking k(p);
    ASSERT_EQ(k.b.ignoredOverlaps().size(), 1u);
    for (const char* d : {"+z", "-z", "+x", "-x"}) EXPECT_FALSE(k.blocks("pin", "sleeve", d)) << d;
  }
}

TEST(Interference, ImportScrewsAModelledThreadAlongItsAxis) {
  const auto dir = test::tempDir() / "threaded";
  std::filesystem::create_directories(dir);
  writeStl(bolt(), (dir / "bolt.stl").string());
  writeStl(nut(), (dir / "nut.stl").string());
  const ImportedProduct imp = importProduct(dir.string(), {});
  const Product& p = imp.product;
  ASSERT_EQ(p.liaisons.size(), 1u);
  const Liaison& l = p.liaisons[0];
  EXPECT_EQ(p.operations[static_cast<std::size_t>(l.operation)].name, "screw") << imp.evidence[0];
  EXPECT_EQ(l.joint.type, JointType::Rigid);
  ASSERT_TRUE(l.hasFit);
  EXPECT_EQ(p.parts[static_cast<std::size_t>(l.fit.inside)].name, "bolt");
  EXPECT_GT(std::abs(l.fit.axis.z()), 0.999);
  EXPECT_TRUE(imp.overlaps.empty());
  // And the product it writes reads back with the fit.
  const std::string json = importedProductJson(imp, {"meshes/bolt.stl", "meshes/nut.stl"});
  EXPECT_NE(json.find("\"fit\""), std::string::npos);
  EXPECT_NE(json.find("\"inside\": \"bolt\""), std::string::npos);
}

}  // namespace
}  // namespace asmplan
