#include "core/mesh/MeshLoader.hpp"
#include "core/mesh/MeshQuality.hpp"

#include <gtest/gtest.h>

#include "core/support/InputError.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

// An ASCII STL of the unit cube: every triangle repeats its vertices.
std::string cubeStl() {
  const TriangleMesh m = test::box({0, 0, 0}, {1, 1, 1});
  std::string s = "solid cube\n";
  for (const auto& t : m.triangles) {
    s += "facet normal 0 0 0\nouter loop\n";
    for (auto i : t) {
      const auto& v = m.vertices[i];
      s += "vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
    }
    s += "endloop\nendfacet\n";
  }
  return s + "endsolid cube\n";
}

TEST(MeshLoader, WeldsTheRepeatedVerticesOfStl) {
  const auto d = test::tempDir();
  test::writeFile(d / "cube.stl", cubeStl());
  const TriangleMesh m = loadMesh((d / "cube.stl").string());
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
}

TEST(MeshLoader, WeldingDropsCollapsedTriangles) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {-0.0, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 3, 1}, {4, 0, 2}};
  const TriangleMesh w = weldVertices(m);
  EXPECT_EQ(w.vertices.size(), 3u);
  ASSERT_EQ(w.triangles.size(), 1u);
}

TEST(MeshLoader, RejectsWhatIsNotAMesh) {
  const auto d = test::tempDir();
  test::writeFile(d / "notes.obj", "");
  EXPECT_THROW(loadMesh((d / "notes.obj").string()), InputError);
  EXPECT_THROW(loadMesh((d / "missing.stl").string()), InputError);
  test::writeFile(d / "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  try {
    loadMesh((d / "flat.obj").string());
    FAIL() << "a mesh of one degenerate triangle was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no triangles"), std::string::npos) << e.what();
  }
}


std::string loadError(const std::filesystem::path& file, const MeshLimits& limits = {}) {
  try {
    loadMesh(file.string(), limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Coordinates beyond a billion units, NaN, a file or a mesh beyond the
// limits: each refused with the file and the reason, before it can break
// the geometry or exhaust memory (the limits are lowered here so that the
// test files stay small; the defaults are 512 MiB and 5 million triangles).
TEST(MeshLoader, RefusesHugeOrNonFiniteCoordinatesAndMeshesBeyondTheLimits) {
  const auto d = test::tempDir();
  test::writeFile(d / "far.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string far = loadError(d / "far.obj");
  EXPECT_NE(far.find("far.obj: vertex 1 has a coordinate of 1e+30, beyond 1e+09"), std::string::npos) << far;
  test::writeFile(d / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(loadError(d / "nan.obj").find("non-finite"), std::string::npos) << loadError(d / "nan.obj");
  test::writeFile(d / "cube.stl", cubeStl());
  MeshLimits small;
  small.maxTriangles = 11;
  const std::string many = loadError(d / "cube.stl", small);
  EXPECT_NE(many.find("the mesh has 12 triangles, more than the limit of 11"), std::string::npos) << many;
  MeshLimits tiny;
  tiny.maxFileBytes = 100;
  const std::string big = loadError(d / "cube.stl", tiny);
  EXPECT_NE(big.find("more than the limit"), std::string::npos) << big;
  EXPECT_EQ(loadError(d / "cube.stl"), "");
  // The multi-mesh reader applies the same limits.
  EXPECT_THROW(loadMeshParts((d / "cube.stl").string(), small), InputError);
  EXPECT_THROW(loadMeshParts((d / "far.obj").string()), InputError);
}


// Found by fuzzing (tests/fuzz/regressions/mesh): an OFF file with a
// malformed face made assimp abort in its post-processing; with assimp's
// own validation first, it loads or is refused, and never stops the process.
TEST(MeshLoader, MalformedOffFaceDoesNotAbort) {
  const std::string input = test::readFile(test::sourceRoot() / "tests/fuzz/regressions/mesh/off-face-index-out-of-range");
  ASSERT_FALSE(input.empty());
  const auto d = test::tempDir();
  test::writeFile(d / "bad.off", input.substr(1));  // the first byte chose the format
  const std::string why = loadError(d / "bad.off");
  EXPECT_TRUE(why.empty() || why.find("bad.off") != std::string::npos) << why;
}


// A closed outward box is fine; inside out it is turned back and said so;
// a hole, a fin (an edge of three triangles) or one flipped triangle are
// reported by count and left alone.
TEST(MeshQuality, ClosedOutwardInsideOutOpenAndNonManifold) {
  const TriangleMesh good = test::box({0, 0, 0}, {1, 2, 3});
  MeshQuality q = meshQuality(good);
  EXPECT_TRUE(q.closed());
  EXPECT_NEAR(q.volume, 6.0, 1e-12);
  TriangleMesh same = good;
  EXPECT_EQ(orientAndCheck(same), "");
  EXPECT_EQ(same.triangles, good.triangles);

  TriangleMesh inverted = good;
  for (auto& t : inverted.triangles) std::swap(t[0], t[1]);
  EXPECT_NEAR(meshQuality(inverted).volume, -6.0, 1e-12);
  EXPECT_NE(orientAndCheck(inverted).find("inside out"), std::string::npos);
  EXPECT_NEAR(meshQuality(inverted).volume, 6.0, 1e-12);
  EXPECT_TRUE(meshQuality(inverted).closed());

  TriangleMesh holed = good;
  holed.triangles.pop_back();
  q = meshQuality(holed);
  EXPECT_EQ(q.openEdges, 3u);
  EXPECT_EQ(q.nonManifoldEdges, 0u);
  TriangleMesh holedInverted = holed;
  for (auto& t : holedInverted.triangles) std::swap(t[0], t[1]);
  const TriangleMesh before = holedInverted;
  EXPECT_NE(orientAndCheck(holedInverted).find("(3 edges border holes)"), std::string::npos);
  EXPECT_EQ(holedInverted.triangles, before.triangles);  // an open mesh has no inside to tell: left alone

  TriangleMesh fin = good;
  fin.triangles.push_back(good.triangles[0]);
  EXPECT_EQ(meshQuality(fin).nonManifoldEdges, 3u);
  EXPECT_NE(orientAndCheck(fin).find("3 edges are shared by three triangles or more"), std::string::npos);

  TriangleMesh flipped = good;
  std::swap(flipped.triangles[4][0], flipped.triangles[4][1]);
  q = meshQuality(flipped);
  EXPECT_EQ(q.misorientedEdges, 3u);
  EXPECT_FALSE(q.closed());
  EXPECT_NE(orientAndCheck(flipped).find("3 edges join triangles facing opposite ways"), std::string::npos);
}

}  // namespace
}  // namespace asmplan
