// From an imported product to its graph (core/io/ImportedPlanning): flat
// when the whole product has few candidate splits, else in the proposed
// clusters, with the same graph as the steps taken one by one; nothing
// planned for a product in pieces.
#include "core/io/ImportedPlanning.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/mesh/MeshWriter.hpp"
#include "core/search/ClusterProposal.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

TEST(ImportedPlanning, FewSplitsArePlannedFlat) {
  ImportOptions io;
  io.stability = false;
  const ImportedProduct imp = importProduct(test::simpleProductDir().string(), io);
  const ImportedPlanning r = planImported(imp);
  EXPECT_EQ(r.components, 1u);
  EXPECT_FALSE(r.clustered);
  ASSERT_TRUE(r.analysis);
  ASSERT_EQ(r.built.status, BuildStatus::Complete);
  const BuildResult alone = ProductAnalysis(imp.product).buildGraph();
  EXPECT_EQ(r.built.graph.nodeCount(), alone.graph.nodeCount());
  EXPECT_EQ(r.built.graph.hyperarcCount(), alone.graph.hyperarcCount());
}

TEST(ImportedPlanning, ManySplitsArePlannedInTheProposedClusters) {
  const auto truck = test::sourceRoot() / "../shared/data/aplan/008_toy_truck";
  if (!std::filesystem::exists(truck)) GTEST_SKIP() << "no " << truck << " (the shared data lives beside the repository)";
  const ImportedProduct imp = importProduct(truck.string(), {});
  ImportedPlanningOptions o;
  o.threads = 2;
  const ImportedPlanning r = planImported(imp, o);
  ASSERT_TRUE(r.clustered) << "61 parts: more than 1e5 candidate splits";
  ASSERT_EQ(r.built.status, BuildStatus::Complete) << r.built.message;
  // The same as proposing the clusters, declaring them and planning anew.
  const ClusterProposal c = proposeClusters(ProductAnalysis(imp.product, 2));
  EXPECT_EQ(r.subassemblies, c.subassemblies.size());
  EXPECT_EQ(r.groups, c.interchangeable.size());
  Product declared = imp.product;
  for (const auto& s : c.subassemblies) declared.subassemblies.push_back(s.set);
  for (const auto& s : c.interchangeable) declared.interchangeable.push_back(s.set);
  const BuildResult anew = ProductAnalysis(declared, 2).buildGraph();
  EXPECT_EQ(r.built.graph.nodeCount(), anew.graph.nodeCount());
  EXPECT_EQ(r.built.graph.hyperarcCount(), anew.graph.hyperarcCount());
}

TEST(ImportedPlanning, AProductInPiecesIsNotPlanned) {
  const auto dir = test::tempDir() / "apart";
  std::filesystem::create_directories(dir);
  writeStl(test::lathe({{0, 0}, {5, 0}, {5, 5}, {0, 5}}), (dir / "a.stl").string());
  writeStl(test::lathe({{0, 50}, {5, 50}, {5, 55}, {0, 55}}), (dir / "b.stl").string());
  const ImportedProduct imp = importProduct(dir.string(), {});
  const ImportedPlanning r = planImported(imp);
  EXPECT_EQ(r.components, 2u);
  EXPECT_FALSE(r.analysis);
}

}  // namespace
}  // namespace asmplan
