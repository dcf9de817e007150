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


// The unit cube as PLY: ASCII, or binary in either byte order, with float
// vertices and quads listed with a uchar count and int indices.
std::string cubePly(const std::string& format) {
  const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int q[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::string s = "ply\nformat " + format + " 1.0\ncomment a cube\nelement vertex 8\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  const bool big = format == "binary_big_endian";
  auto bytes = [&](const void* p, int n) {
    const auto* b = static_cast<const char*>(p);
    for (int k = 0; k < n; ++k) s += b[big ? n - 1 - k : k];  // this machine is little-endian
  };
  for (const auto& p : v)
    if (format == "ascii") {
      s += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
    } else {
      for (double c : p) {
        const float f = static_cast<float>(c);
        bytes(&f, 4);
      }
    }
  for (const auto& f : q)
    if (format == "ascii") {
      s += "4 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + " " +
           std::to_string(f[3]) + "\n";
    } else {
      s += '\4';
      for (int i : f) bytes(&i, 4);
    }
  return s;
}

TEST(MeshLoader, ReadsPlyInEachFormat) {
  const auto d = test::tempDir();
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    test::writeFile(d / "cube.ply", cubePly(format));
    ASSERT_EQ(loadError(d / "cube.ply"), "") << format;
    const TriangleMesh m = loadMesh((d / "cube.ply").string());
    EXPECT_EQ(m.triangles.size(), 12u) << format;
    EXPECT_EQ(m.vertices.size(), 8u) << format;
  }
}

// Found by fuzzing: assimp allocates for a PLY file's declared counts before
// it reads them, and a file of a few hundred bytes declaring 400 million
// vertices, or a face listing two billion indices, took gigabytes. They are
// refused before assimp reads the file, as are counts past the face limit.
TEST(MeshLoader, RefusesPlyCountsTheFileCannotHold) {
  const auto d = test::tempDir();
  auto refused = [&](const std::string& text, const std::string& expected) {
    test::writeFile(d / "bad.ply", text);
    const std::string why = loadError(d / "bad.ply");
    EXPECT_NE(why.find("bad.ply: " + expected), std::string::npos) << expected << " / " << why;
  };
  // The file with the first `what` replaced by `with`, or its last face's
  // line (ASCII) replaced by `line`.
  auto edit = [](std::string text, const std::string& what, const std::string& with) {
    return text.replace(text.find(what), what.size(), with);
  };
  auto lastFace = [](std::string text, const std::string& line) {
    return text.replace(text.rfind('\n', text.size() - 2) + 1, std::string::npos, line + "\n");
  };
  const std::string cube = cubePly("ascii"), binary = cubePly("binary_little_endian");
  refused(edit(cube, "vertex 8", "vertex 400000000"),
          "the PLY header declares 400000000 vertex elements, more than a file of");
  refused(lastFace(cube, "2000000000 3 0 4 7"), "the PLY face 6 lists 2000000000 items, more than the rest of the file holds");
  refused(cube.substr(0, cube.size() - 10), "the PLY file ends inside its 6 face elements");
  std::string longBinaryFace = binary;
  longBinaryFace[binary.size() - 17] = '\xff';  // the last face's count: 255 indices, 16 bytes left
  refused(longBinaryFace, "the PLY face 6 lists 255 items, more than the rest of the file holds");
  refused(edit(binary, "vertex 8", "vertex 90"), "the PLY file ends inside its 90 vertex elements");
  // A header the walk cannot follow is refused too: assimp's reader crashed
  // on a binary header cut before its end_header line, and looped for ever
  // on a control character (found by fuzzing).
  const std::string invalid = "the PLY header is not valid: ";
  refused(cube.substr(0, cube.find("end_header")), invalid + "it has no end_header line");
  refused(edit(cube, "\nend_header", " end_header"), invalid + "it has no end_header line");
  refused(std::string("ply\0\0-\n", 7) + cube.substr(4), invalid + "its first line is not \"ply\"");
  refused("solid cube\n", invalid + "its first line is not \"ply\"");
  refused(edit(cube, "vertex_indices", "vertex_indices\2"), invalid + "line 9 holds a control character");
  refused(edit(cube, "float x", "real x"), invalid + "line 5 has an unknown property type");
  refused(edit(cube, "vertex 8", "vertex"), invalid + "line 4 is not \"element NAME COUNT\"");
  refused(edit(cube, "ascii", "text"), invalid + "its format is not ascii, binary_little_endian or binary_big_endian");
  refused(edit(cube, "comment", "remark"), invalid + "line 3 starts with \"remark\"");
  refused(lastFace(cube, "-4 3 0 4 7"), "the PLY face 6's list length \"-4\" is not a count");
  // A face without vertices made assimp abort the process (found by fuzzing).
  refused(lastFace(cube, "0"), "the PLY face 6 lists no vertices");
  refused(binary.substr(0, binary.size() - 17) + '\0', "the PLY face 6 lists no vertices");
  test::writeFile(d / "cube.ply", cube);
  MeshLimits small;
  small.maxTriangles = 5;
  const std::string faces = loadError(d / "cube.ply", small);
  EXPECT_NE(faces.find("the mesh has 6 triangles, more than the limit of 5"), std::string::npos) << faces;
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
