#include "core/io/ProductLoader.hpp"

#include <gtest/gtest.h>

#include "core/support/InputError.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

using test::tempDir;
using test::writeFile;

const char* kCube =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

// A folder with two cube meshes and the given product.json text.
std::filesystem::path productWith(const std::string& json) {
  auto d = tempDir();
  writeFile(d / "a.obj", kCube);
  writeFile(d / "b.obj", kCube);
  writeFile(d / "product.json", json);
  return d;
}

std::string twoParts(const std::string& partsExtra = "", const std::string& liaisons = "",
                     const std::string& top = "") {
  return R"({"name": "t", )" + top + R"("parts": [{"name": "a", "mesh": "a.obj")" + partsExtra +
         R"(}, {"name": "b", "mesh": "b.obj"}], "liaisons": [)" +
         (liaisons.empty() ? R"({"parts": ["a", "b"], "joint": {"type": "rigid"}, "operation": "place"})" : liaisons) +
         "]}";
}

// Loads and returns the error message; fails the test when loading succeeds.
std::string errorOf(const std::filesystem::path& dir) {
  try {
    loadProduct(dir.string());
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "loading succeeded";
  return "";
}

TEST(ProductLoader, LoadsTheSimpleProduct) {
  const Product p = loadProduct(test::simpleProductDir().string());
  EXPECT_EQ(p.name, "simple");
  ASSERT_EQ(p.partCount(), 4);
  EXPECT_EQ(p.parts[0].name, "cap");
  EXPECT_EQ(p.parts[1].name, "stick");
  EXPECT_EQ(p.parts[2].name, "receptacle");
  EXPECT_EQ(p.parts[3].name, "handle");
  EXPECT_EQ(p.liaisons.size(), 5u);
  EXPECT_NEAR(p.parts[0].pose.translation().z(), 90.0, 1e-12);
  for (const auto& part : p.parts) {
    ASSERT_TRUE(part.mesh);
    EXPECT_GT(part.mesh->triangles.size(), 50u);
  }
}

TEST(ProductLoader, PartsNamingOneMeshFileShareItsMeshAndEachHasItsWarning) {
  // An open surface (one triangle): each part that names it is warned.
  auto d = productWith(R"({"name": "t", "parts": [{"name": "a", "mesh": "a.obj"}, {"name": "b", "mesh": "./pin.obj"},
                                                 {"name": "c", "mesh": "pin.obj"}]})");
  writeFile(d / "pin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const Product p = loadProduct(d.string());
  ASSERT_EQ(p.partCount(), 3);
  EXPECT_EQ(p.parts[1].mesh, p.parts[2].mesh);  // loaded once
  EXPECT_NE(p.parts[0].mesh, p.parts[1].mesh);
  EXPECT_EQ(p.parts[1].mesh->triangles.size(), 1u);
  ASSERT_EQ(p.warnings.size(), 2u);
  EXPECT_NE(p.warnings[0].find("parts[1].mesh: mesh \"./pin.obj\": not a closed surface"), std::string::npos) << p.warnings[0];
  EXPECT_NE(p.warnings[1].find("parts[2].mesh: mesh \"pin.obj\": not a closed surface"), std::string::npos) << p.warnings[1];
}

TEST(ProductLoader, AcceptsTheFileOrItsFolder) {
  const auto d = productWith(twoParts());
  EXPECT_EQ(loadProduct(d.string()).partCount(), 2);
  EXPECT_EQ(loadProduct((d / "product.json").string()).partCount(), 2);
}

TEST(ProductLoader, MalformedJsonGivesLineAndColumn) {
  const auto d = productWith("{\"name\": \"t\",\n  \"parts\": [,]}");
  const std::string m = errorOf(d);
  EXPECT_NE(m.find("product.json: line 2, column 13: malformed JSON"), std::string::npos) << m;
}

TEST(ProductLoader, NamesUnknownPartInLiaison) {
  const auto d = productWith(twoParts("", R"({"parts": ["a", "c"], "joint": {"type": "rigid"}, "operation": "place"})"));
  EXPECT_NE(errorOf(d).find("product.json: liaisons[0].parts[1]: unknown part \"c\""), std::string::npos) << errorOf(d);
}

TEST(ProductLoader, RejectsDuplicatePartNames) {
  const auto d = productWith(R"({"name": "t", "parts": [{"name": "a", "mesh": "a.obj"}, {"name": "a", "mesh": "b.obj"}]})");
  EXPECT_NE(errorOf(d).find("parts[1].name: duplicate part name \"a\" (also parts[0])"), std::string::npos) << errorOf(d);
}

TEST(ProductLoader, RejectsLiaisonOfPartWithItself) {
  const auto d = productWith(twoParts("", R"({"parts": ["a", "a"], "joint": {"type": "rigid"}, "operation": "place"})"));
  EXPECT_NE(errorOf(d).find("liaisons[0].parts: a liaison of part \"a\" with itself"), std::string::npos) << errorOf(d);
}

TEST(ProductLoader, RejectsMissingMesh) {
  auto d = tempDir();
  writeFile(d / "b.obj", kCube);
  writeFile(d / "product.json", twoParts());
  EXPECT_NE(errorOf(d).find("parts[0].mesh: mesh \"a.obj\": the mesh file does not exist"), std::string::npos)
      << errorOf(d);
}

TEST(ProductLoader, RejectsUnreadableMesh) {
  auto d = productWith(twoParts());
  writeFile(d / "a.obj", "this is not a mesh at all\x01\x02");
  EXPECT_NE(errorOf(d).find("parts[0].mesh: mesh \"a.obj\""), std::string::npos) << errorOf(d);
  std::filesystem::remove(d / "a.obj");
  std::filesystem::create_directory(d / "a.obj");
  EXPECT_NE(errorOf(d).find("parts[0].mesh: mesh \"a.obj\": is a folder"), std::string::npos) << errorOf(d);
}

TEST(ProductLoader, RejectsMeshWithoutTriangles) {
  auto d = productWith(twoParts());
  writeFile(d / "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_NE(errorOf(d).find("parts[0].mesh: mesh \"a.obj\""), std::string::npos) << errorOf(d);
}

TEST(ProductLoader, RejectsNonFiniteNumbers) {
  const auto d = productWith(twoParts(R"(, "pose": {"translation": [0, 1e999, 0]})"));
  EXPECT_NE(errorOf(d).find("product.json: line 1"), std::string::npos) << errorOf(d);
  EXPECT_NE(errorOf(d).find("not finite"), std::string::npos) << errorOf(d);
  const auto e = productWith(twoParts(R"(, "pose": {"translation": [0, "x", 0]})"));
  EXPECT_NE(errorOf(e).find("parts[0].pose.translation[1]: expected a number"), std::string::npos) << errorOf(e);
}

TEST(ProductLoader, RejectsRotationThatIsNotARotation) {
  const auto d = productWith(twoParts(R"(, "pose": {"rotation": [[1, 0, 0], [0, 2, 0], [0, 0, 1]]})"));
  EXPECT_NE(errorOf(d).find("parts[0].pose.rotation: not a rotation"), std::string::npos) << errorOf(d);
  const auto r = productWith(twoParts(R"(, "pose": {"rotation": [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]})"));
  EXPECT_NE(errorOf(r).find("not a rotation: the determinant is -1"), std::string::npos) << errorOf(r);
  const auto q = productWith(twoParts(R"(, "pose": {"quaternion": [0, 0, 0, 2]})"));
  EXPECT_NE(errorOf(q).find("parts[0].pose.quaternion: not a rotation"), std::string::npos) << errorOf(q);
}

TEST(ProductLoader, AcceptsUnitQuaternionAndRotationMatrix) {
  const auto d = productWith(twoParts(R"(, "pose": {"quaternion": [0, 0, 0.7071067811865476, 0.7071067811865476]})"));
  const Product p = loadProduct(d.string());
  EXPECT_NEAR((p.parts[0].pose.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
}

TEST(ProductLoader, RejectsUnknownFieldsAndTypes) {
  const auto d = productWith(twoParts(R"(, "colour": "red")"));
  EXPECT_NE(errorOf(d).find("parts[0].colour: a colour is"), std::string::npos) << errorOf(d);
  const auto e = productWith(twoParts(R"(, "color": "#ff0000")"));
  EXPECT_NE(errorOf(e).find("parts[0].color: unknown field \"color\""), std::string::npos) << errorOf(e);
  const auto j = productWith(
      twoParts("", R"({"parts": ["a", "b"], "joint": {"type": "hinge"}, "operation": "place"})"));
  EXPECT_NE(errorOf(j).find("liaisons[0].joint.type: unknown joint type \"hinge\""), std::string::npos) << errorOf(j);
  const auto o = productWith(
      twoParts("", R"({"parts": ["a", "b"], "joint": {"type": "rigid"}, "operation": "weld"})"));
  EXPECT_NE(errorOf(o).find("liaisons[0].operation: unknown operation \"weld\""), std::string::npos) << errorOf(o);
  const auto ax = productWith(twoParts(
      "", R"({"parts": ["a", "b"], "joint": {"type": "prismatic", "axis": [0, 0, 0]}, "operation": "place"})"));
  EXPECT_NE(errorOf(ax).find("liaisons[0].joint.axis: the direction vector is zero"), std::string::npos)
      << errorOf(ax);
}

TEST(ProductLoader, ReadsOptionalSections) {
  const auto d = productWith(twoParts(
      "", R"({"parts": ["a", "b"], "joint": {"type": "rigid"}, "operation": "glue"})",
      R"("operations": {"glue": 3}, "disassembly": {"operations": {"glue": 9}}, "directions": [[1, 1, 0]],
          "unstable": ["a+b"], "contact_tolerance": 0.2,
          "splits": [{"split": "a|b", "feasible": true, "reason": "flexible", "direction": [0, 0, 1]}], )"));
  const Product p = loadProduct(d.string());
  ASSERT_EQ(p.operations.size(), 4u);
  EXPECT_EQ(p.operations[3].name, "glue");
  EXPECT_EQ(p.operations[3].complexity, 3);
  EXPECT_EQ(p.operations[3].disassemblyComplexity, 9);
  EXPECT_TRUE(p.hasDisassemblyWeights);
  ASSERT_EQ(p.extraDirections.size(), 1u);
  EXPECT_NEAR(p.extraDirections[0].norm(), 1.0, 1e-12);
  ASSERT_EQ(p.unstable.size(), 1u);
  EXPECT_EQ(p.unstable[0].count(), 2);
  EXPECT_DOUBLE_EQ(p.contactTolerance, 0.2);
  ASSERT_EQ(p.splitOverrides.size(), 1u);
  EXPECT_TRUE(p.splitOverrides[0].feasible);
}

TEST(ProductLoader, SplitOverridesAreValidated) {
  const auto d = productWith(twoParts("", "", R"("splits": [{"split": "a|a", "feasible": false, "reason": "x"}], )"));
  EXPECT_NE(errorOf(d).find("splits[0].split: the two sides of \"a|a\" share a"), std::string::npos) << errorOf(d);
  const auto e = productWith(twoParts("", "", R"("splits": [{"split": "a|b", "feasible": false, "reason": ""}], )"));
  EXPECT_NE(errorOf(e).find("splits[0].reason: say why"), std::string::npos) << errorOf(e);
}

TEST(ProductLoader, DisconnectedProductLoads) {
  const auto d = productWith(R"({"name": "t", "parts": [{"name": "a", "mesh": "a.obj"}, {"name": "b", "mesh": "b.obj"}]})");
  const Product p = loadProduct(d.string());
  EXPECT_EQ(liaisonComponents(p).size(), 2u);
}

TEST(ProductLoader, MissingProductFileIsNamed) {
  auto d = tempDir();
  EXPECT_NE(errorOf(d).find("the folder has no product.json"), std::string::npos) << errorOf(d);
  EXPECT_NE(errorOf(d / "nothing").find("no such file or folder"), std::string::npos);
}

}  // namespace
}  // namespace asmplan
