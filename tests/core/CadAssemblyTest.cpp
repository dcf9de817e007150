// Reading STEP and IGES assemblies: the committed examples of
// assets/products/step (written by asmplan-make-step) come back as their
// parts, trees, colours and sizes, in millimetres, as closed outward meshes;
// bad files are refused with one clear message.
#include "core/io/CadAssembly.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "core/support/InputError.hpp"
#include "core/mesh/MeshQuality.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

constexpr double kDeflection = 0.02;  // the reader's chordal deflection, mm
const double kPi = std::acos(-1.0);

std::filesystem::path stepDir() { return test::sourceRoot() / "assets/products/step"; }

// Each committed file is read once per test run.
const CadAssembly& committed(const std::string& file) {
  static std::map<std::string, CadAssembly> cache;
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, readCadAssembly((stepDir() / file).string())).first;
  return it->second;
}

const CadPart& part(const CadAssembly& a, const std::string& name) {
  for (const auto& p : a.parts)
    if (p.name == name) return p;
  throw std::runtime_error("no part " + name);
}

std::vector<std::string> names(const CadAssembly& a) {
  std::vector<std::string> out;
  for (const auto& p : a.parts) out.push_back(p.name);
  return out;
}

std::string readError(const std::filesystem::path& path, const MeshLimits& limits = {}) {
  try {
    readCadAssembly(path.string(), limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Distance from p to the segment ab, and to the triangle abc.
double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}
double triangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.squaredNorm() > 0) {
    const Eigen::Vector3d q = p - n * (n.dot(p - a) / n.squaredNorm());
    if (n.dot((b - a).cross(q - a)) >= 0 && n.dot((c - b).cross(q - b)) >= 0 && n.dot((a - c).cross(q - c)) >= 0)
      return (p - q).norm();
  }
  return std::min({segmentDistance(p, a, b), segmentDistance(p, b, c), segmentDistance(p, c, a)});
}
double meshDistance(const Eigen::Vector3d& p, const TriangleMesh& m) {
  double best = INFINITY;
  for (const auto& t : m.triangles)
    best = std::min(best, triangleDistance(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
  return best;
}

// Points of a circle of radius r about the vertical axis through (x, y), at height z.
std::vector<Eigen::Vector3d> circle(double x, double y, double r, double z, int n = 24) {
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < n; ++k)
    out.emplace_back(x + r * std::cos(2 * kPi * (k + 0.5) / n), y + r * std::sin(2 * kPi * (k + 0.5) / n), z);
  return out;
}

void expectBox(const TriangleMesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double tolerance) {
  const auto b = m.bounds();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.min()[k], lo[k], tolerance) << "min, axis " << k;
    EXPECT_NEAR(b.max()[k], hi[k], tolerance) << "max, axis " << k;
  }
}

// ---- the simple product --------------------------------------------------

TEST(CadAssembly, SimpleProductComesBackAsItsFourNamedParts) {
  const CadAssembly& a = committed("simple.step");
  EXPECT_EQ(a.name, "simple");
  EXPECT_EQ(a.sourceUnit, "mm");
  EXPECT_EQ(names(a), (std::vector<std::string>{"cap", "stick", "receptacle", "handle"}));
  EXPECT_TRUE(a.subassemblies.empty());
  EXPECT_TRUE(a.warnings.empty());
  std::vector<int> shapes;
  for (const auto& p : a.parts) shapes.push_back(p.shape);
  EXPECT_EQ(shapes, (std::vector<int>{0, 1, 2, 3}));
}

TEST(CadAssembly, SimpleProductPartsHaveTheReferenceDimensions) {
  // The sizes of concepts §7 (assets/generators/SimpleProfiles.hpp), in the
  // assembled pose: meshes lie on or inside their solids, by at most the
  // deflection where a round surface passes between two vertices.
  const CadAssembly& a = committed("simple.step");
  const double t = kDeflection + 1e-6;
  expectBox(part(a, "receptacle").mesh, {-12, -12, 0}, {12, 12, 100}, t);
  expectBox(part(a, "stick").mesh, {-4, -4, 0}, {4, 4, 100}, t);
  expectBox(part(a, "cap").mesh, {-15, -15, 90}, {15, 15, 105}, t);
  expectBox(part(a, "handle").mesh, {-15, -15, -40}, {15, 15, 10}, t);
  // Heights come from flat faces: exact.
  EXPECT_NEAR(part(a, "cap").mesh.bounds().min().z(), 90, 1e-9);
  EXPECT_NEAR(part(a, "stick").mesh.bounds().max().z(), 100, 1e-9);
}

TEST(CadAssembly, MeshedVolumesAreThoseOfTheSolids) {
  const CadAssembly& a = committed("simple.step");
  const double stick = kPi * 4 * 4 * 100, tube = kPi * (12 * 12 - 8 * 8) * 100;
  EXPECT_NEAR(meshQuality(part(a, "stick").mesh).volume, stick, 0.005 * stick);
  EXPECT_NEAR(meshQuality(part(a, "receptacle").mesh).volume, tube, 0.005 * tube);
}

TEST(CadAssembly, ColoursAreThoseOfTheProduct) {
  const CadAssembly& a = committed("simple.step");
  auto expectColour = [&](const std::string& name, unsigned rgb) {
    const auto& c = part(a, name).colour;
    ASSERT_TRUE(c.has_value()) << name;
    EXPECT_NEAR((*c)[0], ((rgb >> 16) & 0xff) / 255.0, 1e-3) << name;
    EXPECT_NEAR((*c)[1], ((rgb >> 8) & 0xff) / 255.0, 1e-3) << name;
    EXPECT_NEAR((*c)[2], (rgb & 0xff) / 255.0, 1e-3) << name;
  };
  // assets/products/simple/product.json's colours.
  expectColour("cap", 0xc8402f);
  expectColour("stick", 0xe0b050);
  expectColour("receptacle", 0x7d8fa3);
  expectColour("handle", 0x3c3c46);
}

TEST(CadAssembly, MeshesAreClosedAndFaceOutward) {
  for (const char* file : {"simple.step", "bracket.step", "nested.step", "simple.igs"}) {
    for (const auto& p : committed(file).parts) {
      const MeshQuality q = meshQuality(p.mesh);
      EXPECT_TRUE(q.closed()) << file << ": " << p.name << ": " << q.openEdges << " open, " << q.nonManifoldEdges
                              << " non-manifold, " << q.misorientedEdges << " misoriented edges";
      EXPECT_GT(q.volume, 0) << file << ": " << p.name;
    }
  }
}

TEST(CadAssembly, TouchingSurfacesStayWithinTheContactTolerance) {
  // Points of the exact contact surfaces lie within the deflection of both
  // meshes, so the two meshes lie within 0.1 mm of each other there.
  const CadAssembly& a = committed("simple.step");
  auto expectNear = [&](const std::vector<Eigen::Vector3d>& points, const char* x, const char* y) {
    for (const auto& p : points) {
      EXPECT_LE(meshDistance(p, part(a, x).mesh), kDeflection + 1e-6) << x << " at " << p.transpose();
      EXPECT_LE(meshDistance(p, part(a, y).mesh), kDeflection + 1e-6) << y << " at " << p.transpose();
    }
  };
  for (double z : {91.0, 95.0, 99.0}) expectNear(circle(0, 0, 12, z), "cap", "receptacle");  // the cap's skirt on the tube
  expectNear(circle(0, 0, 4, 97.5), "cap", "stick");                                        // the cap's socket
  expectNear(circle(0, 0, 4, 2.5), "handle", "stick");                                      // the handle's socket
  expectNear(circle(0, 0, 2, 0), "handle", "stick");                                        // the stick's end on the socket's floor
}

// ---- one shape, eight instances -------------------------------------------

TEST(CadAssembly, EightBoltsShareOneShape) {
  const CadAssembly& a = committed("bracket.step");
  EXPECT_EQ(names(a), (std::vector<std::string>{"base", "bracket", "bolt", "bolt_2", "bolt_3", "bolt_4", "bolt_5",
                                                "bolt_6", "bolt_7", "bolt_8"}));
  const CadPart& first = part(a, "bolt");
  EXPECT_NE(first.shape, part(a, "base").shape);
  EXPECT_NE(first.shape, part(a, "bracket").shape);
  EXPECT_NE(part(a, "base").shape, part(a, "bracket").shape);
  std::vector<Eigen::Vector3d> centres;
  for (std::size_t i = 2; i < a.parts.size(); ++i) {
    const CadPart& bolt = a.parts[i];
    EXPECT_EQ(bolt.shape, first.shape) << bolt.name;
    EXPECT_EQ(bolt.mesh.triangles.size(), first.mesh.triangles.size()) << bolt.name;
    EXPECT_NEAR(meshQuality(bolt.mesh).volume, meshQuality(first.mesh).volume, 1e-6) << bolt.name;
    centres.push_back(bolt.mesh.bounds().center());
    EXPECT_NEAR(bolt.mesh.bounds().min().z(), -8, 1e-9) << bolt.name;
    EXPECT_NEAR(bolt.mesh.bounds().max().z(), 11.5, 1e-9) << bolt.name;
  }
  // Each at its hole: four along each long side of the bracket.
  ASSERT_EQ(centres.size(), 8u);
  int k = 0;
  for (double y : {-20.0, 20.0})
    for (double x : {-45.0, -15.0, 15.0, 45.0}) {
      EXPECT_NEAR(centres[static_cast<std::size_t>(k)].x(), x, 0.5) << a.parts[static_cast<std::size_t>(k) + 2].name;
      EXPECT_NEAR(centres[static_cast<std::size_t>(k)].y(), y, 0.5) << a.parts[static_cast<std::size_t>(k) + 2].name;
      ++k;
    }
}

TEST(CadAssembly, BoltsSitInTheirHolesWithinTheContactTolerance) {
  const CadAssembly& a = committed("bracket.step");
  for (std::size_t i = 2; i < a.parts.size(); ++i) {
    const Eigen::Vector3d centre = a.parts[i].mesh.bounds().center();  // evaluated: center() refers to the box
    // The shank in the base plate's threaded hole.
    for (const auto& p : circle(centre.x(), centre.y(), 2.5, -4)) {
      EXPECT_LE(meshDistance(p, a.parts[i].mesh), kDeflection + 1e-6) << a.parts[i].name;
      EXPECT_LE(meshDistance(p, part(a, "base").mesh), kDeflection + 1e-6) << a.parts[i].name;
    }
  }
}

// ---- nested subassemblies, in metres ---------------------------------------

TEST(CadAssembly, NestedSubassembliesKeepTheirTree) {
  const CadAssembly& a = committed("nested.step");
  EXPECT_EQ(a.name, "gearbox");
  // Instance names win over shape names, spaces become _.
  EXPECT_EQ(names(a), (std::vector<std::string>{"casing", "shaft", "front_wheel", "back_wheel", "cover"}));
  ASSERT_EQ(a.subassemblies.size(), 2u);
  EXPECT_EQ(a.subassemblies[0].name, "housing");
  EXPECT_EQ(a.subassemblies[0].parent, -1);
  EXPECT_EQ(a.subassemblies[0].parts, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(a.subassemblies[1].name, "rotor");
  EXPECT_EQ(a.subassemblies[1].parent, 0);
  EXPECT_EQ(a.subassemblies[1].parts, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(part(a, "front_wheel").shape, part(a, "back_wheel").shape);
  EXPECT_NE(part(a, "front_wheel").shape, part(a, "shaft").shape);
}

TEST(CadAssembly, MetreFileComesBackInMillimetres) {
  ASSERT_NE(test::readFile(stepDir() / "nested.step").find("SI_UNIT($,.METRE.)"), std::string::npos)
      << "nested.step is no longer written in metres";
  const CadAssembly& a = committed("nested.step");
  EXPECT_EQ(a.sourceUnit, "m");
  expectBox(part(a, "cover").mesh, {160, -50, 80}, {240, 50, 85}, 1e-6);
  expectBox(part(a, "casing").mesh, {160, -50, 0}, {240, 50, 80}, 1e-6);
}

TEST(CadAssembly, LocationsComposeDownTheTree) {
  // The shaft is made along z, turned onto the rotor's x axis, lifted by the
  // rotor's location in the housing, and the housing turned 90 degrees
  // about z and moved to x = 200: the shaft ends up along y.
  const CadAssembly& a = committed("nested.step");
  const double t = kDeflection + 1e-6;
  expectBox(part(a, "shaft").mesh, {195, -60, 35}, {205, 60, 45}, t);
  expectBox(part(a, "front_wheel").mesh, {175, -25, 15}, {225, -15, 65}, t);
  expectBox(part(a, "back_wheel").mesh, {175, 15, 15}, {225, 25, 65}, t);
}

// ---- IGES -------------------------------------------------------------------

TEST(CadAssembly, IgesKeepsTheBodiesAndTheirGeometryButNotTheNames) {
  // OCCT's IGES translation keeps no assembly and no part names: each body
  // is a part, in the file's order; the trimmed surfaces are sewn back into
  // closed solids.
  const CadAssembly& iges = committed("simple.igs");
  const CadAssembly& step = committed("simple.step");
  EXPECT_EQ(iges.sourceUnit, "mm");
  EXPECT_EQ(names(iges), (std::vector<std::string>{"part", "part_2", "part_3", "part_4"}));
  ASSERT_EQ(iges.parts.size(), step.parts.size());
  for (std::size_t i = 0; i < step.parts.size(); ++i) {
    const auto b = step.parts[i].mesh.bounds();
    expectBox(iges.parts[i].mesh, b.min(), b.max(), 2 * kDeflection);
  }
  ASSERT_TRUE(iges.parts[0].colour.has_value());
  EXPECT_NEAR((*iges.parts[0].colour)[0], 0xc8 / 255.0, 1e-3);
}

TEST(CadAssembly, IgesInCentimetresComesBackInMillimetres) {
  // The committed file with its global section's unit changed from mm to cm
  // (model scale, unit flag, unit name; the line keeps its 72 columns):
  // every length is ten times larger. (Inches would do as well, but meshing
  // 25 times larger parts at 0.02 mm takes seconds.)
  std::string text = test::readFile(stepDir() / "simple.igs");
  const std::string mm = "1.,2,2HMM,1,0.01,  ", cm = "1.,10,2HCM,1,0.01, ";
  const auto at = text.find(mm);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(text.find(mm, at + 1), std::string::npos);
  text.replace(at, mm.size(), cm);
  const auto d = test::tempDir();
  test::writeFile(d / "cm.igs", text);
  const CadAssembly a = readCadAssembly((d / "cm.igs").string());
  EXPECT_EQ(a.sourceUnit, "cm");
  ASSERT_EQ(a.parts.size(), 4u);
  expectBox(a.parts[1].mesh, {-40, -40, 0}, {40, 40, 1000}, kDeflection + 1e-6);  // the stick
}

// ---- refusals ---------------------------------------------------------------

TEST(CadAssembly, RecognisesCadFilesByTheirExtension) {
  for (const char* yes : {"a.step", "a.STP", "dir/a.Step", "a.iges", "a.IGS"}) EXPECT_TRUE(isCadFile(yes)) << yes;
  for (const char* no : {"a.obj", "a.stl", "step", "a.step.txt", "a"}) EXPECT_FALSE(isCadFile(no)) << no;
}

TEST(CadAssembly, RefusesAMissingFile) {
  const auto d = test::tempDir();
  EXPECT_EQ(readError(d / "gone.step"), (d / "gone.step").string() + ": the CAD file does not exist");
}

TEST(CadAssembly, RefusesWhatIsNotStepOrIges) {
  const auto d = test::tempDir();
  test::writeFile(d / "empty.step", "");
  EXPECT_EQ(readError(d / "empty.step"), (d / "empty.step").string() + ": the CAD file is empty");
  test::writeFile(d / "garbage.step", "hello, world\n");
  EXPECT_EQ(readError(d / "garbage.step"),
            (d / "garbage.step").string() + ": the STEP reader failed: the file is not STEP (ISO 10303-21) or is damaged");
  test::writeFile(d / "garbage.igs", "hello, world\n");
  EXPECT_EQ(readError(d / "garbage.igs"),
            (d / "garbage.igs").string() + ": the IGES reader failed: the file is not IGES or is damaged");
  // A STEP file cut short has no end of its data section.
  const std::string whole = test::readFile(stepDir() / "simple.step");
  test::writeFile(d / "cut.step", whole.substr(0, whole.size() / 2));
  EXPECT_NE(readError(d / "cut.step").find("the STEP reader failed: "), std::string::npos);
  test::writeFile(d / "cad.txt", whole);
  EXPECT_EQ(readError(d / "cad.txt"),
            (d / "cad.txt").string() + ": not a STEP or IGES file: the name must end in .step, .stp, .iges or .igs");
  std::filesystem::create_directory(d / "folder.step");
  EXPECT_EQ(readError(d / "folder.step"), (d / "folder.step").string() + ": is a folder, not a STEP or IGES file");
}

// A STEP file's frame around a data section.
std::string stepFile(const std::string& data) {
  return "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('t','',(''),(''),'','','');\n"
         "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n" +
         data + "ENDSEC;\nEND-ISO-10303-21;\n";
}

TEST(CadAssembly, RefusesAStepFileWithoutShapes) {
  const auto d = test::tempDir();
  test::writeFile(d / "nothing.step", stepFile(""));
  EXPECT_EQ(readError(d / "nothing.step"),
            (d / "nothing.step").string() + ": the file holds no shapes (no solids, surfaces or assemblies)");
  test::writeFile(d / "point.step", stepFile("#1 = CARTESIAN_POINT('',(0.,0.,0.));\n"));
  EXPECT_EQ(readError(d / "point.step"),
            (d / "point.step").string() + ": the file holds no shapes (no solids, surfaces or assemblies)");
}

TEST(CadAssembly, RefusesAFileWhosePartsHaveNoFaces) {
  // One part, "axis", of a single line: wireframe, nothing to mesh.
  const auto d = test::tempDir();
  test::writeFile(d / "wire.step", stepFile(R"(#1 = APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',2000,#2);
#2 = APPLICATION_CONTEXT('core data for automotive mechanical design processes');
#3 = SHAPE_DEFINITION_REPRESENTATION(#4,#10);
#4 = PRODUCT_DEFINITION_SHAPE('','',#5);
#5 = PRODUCT_DEFINITION('design','',#6,#9);
#6 = PRODUCT_DEFINITION_FORMATION('','',#7);
#7 = PRODUCT('axis','axis','',(#8));
#8 = PRODUCT_CONTEXT('',#2,'mechanical');
#9 = PRODUCT_DEFINITION_CONTEXT('part definition',#2,'design');
#10 = GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION('',(#11,#15),#23);
#11 = AXIS2_PLACEMENT_3D('',#12,#13,#14);
#12 = CARTESIAN_POINT('',(0.,0.,0.));
#13 = DIRECTION('',(0.,0.,1.));
#14 = DIRECTION('',(1.,0.,0.));
#15 = GEOMETRIC_CURVE_SET('',(#16));
#16 = TRIMMED_CURVE('',#17,(#21,PARAMETER_VALUE(0.)),(#22,PARAMETER_VALUE(10.)),.T.,.PARAMETER.);
#17 = LINE('',#18,#19);
#18 = CARTESIAN_POINT('',(0.,0.,0.));
#19 = VECTOR('',#20,1.);
#20 = DIRECTION('',(1.,0.,0.));
#21 = CARTESIAN_POINT('',(0.,0.,0.));
#22 = CARTESIAN_POINT('',(10.,0.,0.));
#23 = ( GEOMETRIC_REPRESENTATION_CONTEXT(3) GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#27))
  GLOBAL_UNIT_ASSIGNED_CONTEXT((#24,#25,#26)) REPRESENTATION_CONTEXT('Context #1','3D Context with UNIT and UNCERTAINTY') );
#24 = ( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.) );
#25 = ( NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.) );
#26 = ( NAMED_UNIT(*) SI_UNIT($,.STERADIAN.) SOLID_ANGLE_UNIT() );
#27 = UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-07),#24,'distance_accuracy_value','confusion accuracy');
)"));
  EXPECT_EQ(readError(d / "wire.step"),
            (d / "wire.step").string() + ": no part of the file has faces (only points, curves or empty shapes)");
}

TEST(CadAssembly, EnforcesTheMeshLimits) {
  const auto file = stepDir() / "simple.step";
  MeshLimits few;
  few.maxTriangles = 1000;
  EXPECT_EQ(readError(file, few), file.string() +
                                      ": cap: its mesh has 1076 triangles, more than the limit of 1000: simplify the part "
                                      "in the CAD tool");
  MeshLimits small;
  small.maxCoordinate = 50;
  EXPECT_EQ(readError(file, small), file.string() + ": cap: a coordinate of 105 mm, beyond 50 mm: a unit or export error");
  MeshLimits tiny;
  tiny.maxFileBytes = 1000;
  EXPECT_NE(readError(file, tiny).find(": the CAD file has "), std::string::npos);
}

}  // namespace
}  // namespace asmplan
