// The bolted plates of the README's walk-through: the committed meshes are
// what the generator writes, and imported from scratch they give the
// fasteners (the nuts' faces on the cover their seats), gravity along -z
// with the base plate held, and a plan.
#include <cstdlib>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/search/PlanSearch.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductImport.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

std::filesystem::path boltedDir() { return test::sourceRoot() / "assets" / "products" / "bolted"; }

TEST(BoltedPlates, GeneratorReproducesTheCommittedFiles) {
  const auto out = test::tempDir() / "bolted";
  const std::string cmd = std::string(ASMPLAN_MAKE_BOLTED) + " " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* part : {"base", "cover", "bolt", "nut"}) {
    const auto committed = boltedDir() / "meshes" / (std::string(part) + ".obj");
    EXPECT_EQ(test::readFile(out / (std::string(part) + ".obj")), test::readFile(committed)) << part;
  }
}

TEST(BoltedPlates, ImportFindsTheFastenersAndGravityAndPlans) {
  const ImportedProduct imp = importProduct(boltedDir().string(), {});
  const Product& p = imp.product;
  EXPECT_TRUE(p.warnings.empty()) << p.warnings.front();  // closed meshes
  std::set<std::string> fasteners;
  for (int f : imp.fasteners) fasteners.insert(p.parts[static_cast<std::size_t>(f)].name);
  EXPECT_EQ(fasteners, (std::set<std::string>{"bolt_1", "bolt_2", "nut_1", "nut_2"}));
  ASSERT_TRUE(p.hasGravity) << imp.stabilityEvidence;
  EXPECT_EQ(p.gravity, -Eigen::Vector3d::UnitZ());
  EXPECT_EQ(p.parts[static_cast<std::size_t>(p.base)].name, "base");
  const BuildResult built = ProductAnalysis(p).buildGraph();
  ASSERT_EQ(built.status, BuildStatus::Complete);
  const PlanResult best = bestAssemblyPlans(built.graph, p, PlanOptions{});
  ASSERT_EQ(best.status, PlanStatus::Solved);
  for (const auto& l : p.liaisons) {
    const std::string a = p.parts[static_cast<std::size_t>(l.a)].name, b = p.parts[static_cast<std::size_t>(l.b)].name;
    EXPECT_EQ(l.seat, a == "cover" && b.rfind("nut_", 0) == 0) << a << "-" << b;
  }
}

}  // namespace
}  // namespace asmplan
