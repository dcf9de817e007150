// Plain OBJ files read without assimp (core/mesh/PlainObj.hpp) give, to
// the bit, the mesh assimp gives; everything else goes to assimp.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/mesh/MeshLoader.hpp"
#include "core/mesh/PlainObj.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;

// Same vertices, bit for bit, in the same order, and the same triangles.
void expectSameMesh(const TriangleMesh& a, const TriangleMesh& b, const std::string& what) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size()) << what;
  for (std::size_t v = 0; v < a.vertices.size(); ++v)
    ASSERT_TRUE(a.vertices[v] == b.vertices[v]) << what << ": vertex " << v;
  EXPECT_EQ(a.triangles, b.triangles) << what;
}

fs::path objFile(const std::string& name, const std::string& text) {
  const fs::path path = test::tempDir() / (name + ".obj");
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(PlainObj, TheRepositorysAndTheSharedDatasObjFilesReadAsAssimpReadsThem) {
  std::vector<fs::path> roots{test::sourceRoot() / "assets", test::sourceRoot() / "tests"};
  const fs::path shared = test::sourceRoot().parent_path() / "shared" / "data";
  if (fs::exists(shared)) roots.push_back(shared);
  else std::printf("../shared/data is absent: its OBJ files are not compared\n");
  int plain = 0, other = 0;
  for (const auto& root : roots)
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (entry.path().extension() != ".obj") continue;
      const std::string path = entry.path().string();
      const auto mine = readPlainObj(path, {});
      if (!mine) {
        ++other;
        continue;
      }
      ++plain;
      expectSameMesh(*mine, loadMeshWithAssimp(path), path);
    }
  std::printf("%d plain OBJ files compared, %d left to assimp\n", plain, other);
  // The generators write plain files: the simple and bolted products' eight.
  EXPECT_GE(plain, 8);
  for (const char* part : {"cap", "handle", "receptacle", "stick"})
    EXPECT_TRUE(readPlainObj((test::simpleProductDir() / "meshes" / (std::string(part) + ".obj")).string(), {})) << part;
}

TEST(PlainObj, NumbersParseAsAssimpParsesThem) {
  // Written every way a decimal can be: digits before and after the point,
  // long fractions, signs, exponents; three numbers a vertex, a triangle of
  // three fresh vertices each.
  std::mt19937_64 random(20261224);
  std::string text = "# numbers\no numbers\n";
  const int triangles = 400;
  for (int t = 0; t < triangles; ++t) {
    for (int v = 0; v < 3; ++v) {
      text += "v";
      for (int c = 0; c < 3; ++c) {
        const int k = 3 * (3 * t + v) + c;  // a distinct integer part keeps vertices apart
        char word[80];
        const unsigned long long fraction = random() % 10'000'000'000'000'000ull;
        switch (random() % 6) {
          case 0: std::snprintf(word, sizeof word, "%d.%06llu", k, fraction % 1'000'000); break;
          case 1: std::snprintf(word, sizeof word, "-%d.%llu", k, fraction); break;
          case 2: std::snprintf(word, sizeof word, "+%d.%019llu", k, fraction); break;
          case 3: std::snprintf(word, sizeof word, "%d.%llue-%d", k, fraction % 100000, static_cast<int>(random() % 3)); break;
          case 4: std::snprintf(word, sizeof word, "%d.%lluE+1", k, fraction % 1000); break;
          default: std::snprintf(word, sizeof word, "%d.", k); break;
        }
        text += std::string(" ") + word;
      }
      text += "\n";
    }
    text += "f " + std::to_string(3 * t + 1) + " " + std::to_string(3 * t + 2) + " " + std::to_string(3 * t + 3) + "\n";
  }
  const std::string path = objFile("numbers", text).string();
  const auto mine = readPlainObj(path, {});
  ASSERT_TRUE(mine);
  EXPECT_EQ(mine->triangles.size(), static_cast<std::size_t>(triangles));
  expectSameMesh(*mine, loadMeshWithAssimp(path), path);
}

TEST(PlainObj, AnythingElseIsLeftToAssimp) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  struct Case {
    const char* name;
    std::string text;
  };
  const std::vector<Case> cases{
      {"normals", tri + "vn 0 0 1\nf 1 2 3\n"},
      {"slashes", tri + "f 1/1 2/2 3/3\n"},
      {"quad", tri + "v 1 1 0\nf 1 2 4 3\n"},
      {"negative", tri + "f -3 -2 -1\n"},
      {"zero", tri + "f 0 1 2\n"},
      {"ahead", tri + "f 1 2 4\nv 1 1 0\n"},
      {"material", "usemtl red\n" + tri + "f 1 2 3\n"},
      {"group", "g one\n" + tri + "f 1 2 3\n"},
      {"two objects", "o a\n" + tri + "f 1 2 3\no b\nv 0 0 1\nf 1 2 4\n"},
      {"comma", "v 0 0 0\nv 1,5 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"junk", "v 0 0 0\nv 1.5x 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"four numbers", "v 0 0 0 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"nan", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"indented", " v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"continued", "v 0 0 \\\n0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"no faces", tri},
      {"huge", "v 0 0 0\nv 1e12 0 0\nv 0 1 0\nf 1 2 3\n"},
      // One float step apart: assimp joins the two, an exact weld would not.
      {"near twins", "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 10.000001 0 0\nv 10 10 0\nf 1 2 3\nf 4 5 3\n"},
  };
  for (const auto& c : cases) {
    const std::string path = objFile("case", c.text).string();
    EXPECT_FALSE(readPlainObj(path, {})) << c.name;
    // loadMesh then reads it with assimp: the same mesh, or the same error.
    std::string viaLoadMesh, viaAssimp;
    TriangleMesh a, b;
    try { a = loadMesh(path); } catch (const std::exception& e) { viaLoadMesh = e.what(); }
    try { b = loadMeshWithAssimp(path); } catch (const std::exception& e) { viaAssimp = e.what(); }
    EXPECT_EQ(viaLoadMesh, viaAssimp) << c.name;
    if (viaAssimp.empty()) expectSameMesh(a, b, c.name);
  }
  // The near twins, joined by assimp: four vertices.
  EXPECT_EQ(loadMesh(objFile("twins", cases.back().text).string()).vertices.size(), 4u);
}

TEST(PlainObj, TheTriangleLimitHoldsAsForAssimp) {
  MeshLimits limits;
  limits.maxTriangles = 1;
  const std::string path = objFile("two", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n").string();
  EXPECT_FALSE(readPlainObj(path, limits));
  EXPECT_TRUE(readPlainObj(path, {}));
  try {
    loadMesh(path, limits);
    ADD_FAILURE() << "over the limit";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("the mesh has 2 triangles, more than the limit of 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace asmplan
