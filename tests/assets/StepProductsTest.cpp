// The committed STEP and IGES examples are what asmplan-make-step writes.
// Not byte for byte: OCCT 7.6's STEP writer orders the colours' styled items
// by the shapes' addresses in memory, which change from run to run; so the
// regenerated files are read and must give the same assemblies.
#include <cstdlib>

#include <gtest/gtest.h>

#include "core/io/CadAssembly.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

TEST(StepProducts, GeneratorRegeneratesTheCommittedAssemblies) {
  const auto out = test::tempDir();
  const std::string cmd = std::string(ASMPLAN_MAKE_STEP) + " " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* file : {"simple.step", "bracket.step", "nested.step", "simple.igs"}) {
    SCOPED_TRACE(file);
    const CadAssembly fresh = readCadAssembly((out / file).string());
    const CadAssembly kept = readCadAssembly((test::sourceRoot() / "assets/products/step" / file).string());
    EXPECT_EQ(fresh.name, kept.name);
    EXPECT_EQ(fresh.sourceUnit, kept.sourceUnit);
    EXPECT_EQ(fresh.warnings, kept.warnings);
    ASSERT_EQ(fresh.parts.size(), kept.parts.size());
    for (std::size_t i = 0; i < kept.parts.size(); ++i) {
      const CadPart &f = fresh.parts[i], &k = kept.parts[i];
      EXPECT_EQ(f.name, k.name);
      EXPECT_EQ(f.shape, k.shape) << k.name;
      EXPECT_EQ(f.colour, k.colour) << k.name;
      EXPECT_EQ(f.mesh.triangles.size(), k.mesh.triangles.size()) << k.name;
      EXPECT_LT((f.mesh.bounds().min() - k.mesh.bounds().min()).norm(), 1e-9) << k.name;
      EXPECT_LT((f.mesh.bounds().max() - k.mesh.bounds().max()).norm(), 1e-9) << k.name;
    }
    ASSERT_EQ(fresh.subassemblies.size(), kept.subassemblies.size());
    for (std::size_t i = 0; i < kept.subassemblies.size(); ++i) {
      EXPECT_EQ(fresh.subassemblies[i].name, kept.subassemblies[i].name);
      EXPECT_EQ(fresh.subassemblies[i].parent, kept.subassemblies[i].parent);
      EXPECT_EQ(fresh.subassemblies[i].parts, kept.subassemblies[i].parts);
    }
  }
}

}  // namespace
}  // namespace asmplan
