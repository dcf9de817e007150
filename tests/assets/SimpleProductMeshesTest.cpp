// The committed meshes of the simple product are exactly what the generator writes.
#include <cstdlib>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "core/mesh/MeshLoader.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

TEST(SimpleProductMeshes, GeneratorReproducesTheCommittedFiles) {
  const auto out = test::tempDir();
  const std::string cmd = std::string(ASMPLAN_MAKE_SIMPLE) + " " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* part : {"cap", "stick", "receptacle", "handle"}) {
    const auto committed = test::simpleProductDir() / "meshes" / (std::string(part) + ".obj");
    EXPECT_EQ(test::readFile(out / (std::string(part) + ".obj")), test::readFile(committed)) << part;
  }
}

TEST(SimpleProductMeshes, GeneratorTakesNoOptionForAFolder) {
  // --help prints the usage and writes nothing (it once wrote the meshes
  // into a folder named "--help"); another option is refused.
  const auto dir = test::tempDir();
  const std::string in = "cd '" + dir.string() + "' && " + ASMPLAN_MAKE_SIMPLE;
  EXPECT_EQ(test::shell(in + " --help > out 2> err"), 0);
  EXPECT_EQ(test::readFile(dir / "out"), "usage: asmplan-make-simple OUTDIR\n");
  EXPECT_EQ(test::shell(in + " -o x > out 2> err"), 2);
  EXPECT_EQ(test::readFile(dir / "err"), "usage: asmplan-make-simple OUTDIR\n");
  EXPECT_EQ(test::shell(in + " --out > out 2> err"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "--help"));
  EXPECT_FALSE(std::filesystem::exists(dir / "--out"));
}

TEST(SimpleProductMeshes, MeshesAreClosedAndShapedAsTheReferenceSays) {
  auto bounds = [](const char* part) {
    return loadMesh((test::simpleProductDir() / "meshes" / (std::string(part) + ".obj")).string()).bounds();
  };
  const auto tube = bounds("receptacle");
  EXPECT_NEAR(tube.min().z(), 0, 1e-9);
  EXPECT_NEAR(tube.max().z(), 100, 1e-9);
  EXPECT_NEAR(tube.max().x(), 12, 1e-6);
  const auto stick = bounds("stick");
  EXPECT_NEAR(stick.max().x(), 4, 1e-6);
  EXPECT_NEAR(stick.max().z(), 100, 1e-9);
  const auto cap = bounds("cap");  // in its own frame; placed at z = 90
  EXPECT_NEAR(cap.max().z() - cap.min().z(), 15, 1e-9);
  const auto handle = bounds("handle");
  EXPECT_LT(handle.min().z(), 0);
  EXPECT_NEAR(handle.max().z(), 10, 1e-9);
  // Closed: every edge is shared by exactly two triangles.
  for (const char* part : {"cap", "stick", "receptacle", "handle"}) {
    const auto m = loadMesh((test::simpleProductDir() / "meshes" / (std::string(part) + ".obj")).string());
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k) ++edges[std::minmax(t[k], t[(k + 1) % 3])];
    for (const auto& [e, count] : edges) ASSERT_EQ(count, 2) << part;
  }
}

}  // namespace
}  // namespace asmplan
