// Sound plans on the real assemblies of ../shared/data (aplan/ and more/):
// each is imported, clustered as `cluster --write` would, and planned; the
// best plan's animation storyboard is then checked on the real meshes, as
// the storyboard tests check the simple product's: no two parts collide at
// sampled times (meshes eroded by half the contact tolerance, pairs that
// already overlap in the assembled pose aside: modelled threads and fits),
// and each step's moving subassembly is free to leave the rest of its
// parent along the direction the step moves it.
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "core/search/ClusterProposal.hpp"
#include "core/mesh/CollisionQueries.hpp"
#include "core/mesh/MeshErosion.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductImport.hpp"
#include "core/animation/Storyboard.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

// The part pairs that collide at time t (boxes first).
std::set<std::pair<int, int>> collisions(const Product& p, const Storyboard& sb, double t,
                                         const std::vector<std::shared_ptr<const CollisionModel>>& models,
                                         const std::vector<Eigen::AlignedBox3d>& boxes) {
  const int n = p.partCount();
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Eigen::AlignedBox3d> placed;
  for (int i = 0; i < n; ++i) {
    poses.push_back(sb.pose(p, i, t));
    Eigen::AlignedBox3d b;
    for (int c = 0; c < 8; ++c) b.extend(poses.back() * boxes[static_cast<std::size_t>(i)].corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
    placed.push_back(b);
  }
  std::set<std::pair<int, int>> out;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (!placed[static_cast<std::size_t>(i)].intersects(placed[static_cast<std::size_t>(j)])) continue;
      if (collisionQueries().collide(*models[static_cast<std::size_t>(i)], poses[static_cast<std::size_t>(i)],
                                     *models[static_cast<std::size_t>(j)], poses[static_cast<std::size_t>(j)], {}, nullptr))
        out.insert({i, j});
    }
  return out;
}

TEST(RealPlans, BestPlansAnimateWithoutCollisionsAlongFreeDirections) {
  const auto root = test::sourceRoot() / "../shared/data";
  if (!std::filesystem::exists(root / "aplan")) GTEST_SKIP() << "no " << root << " (the shared data lives beside the repository)";
  std::set<std::string> planned, unplanned, withTies;
  for (const char* set : {"aplan", "more"})
    for (const auto& e : std::filesystem::directory_iterator(root / set)) {
      const auto source = std::filesystem::exists(e.path() / "manifest.json") ? e.path() : e.path() / "meshes";
      if (!e.is_directory() || !std::filesystem::exists(source) || !test::runsRealAssembly(source)) continue;
      const std::string name = e.path().filename().string();
      SCOPED_TRACE(name);
      Product p = importProduct(source.string(), {}).product;
      const ClusterProposal c = proposeClusters(ProductAnalysis(p));
      for (const auto& s : c.subassemblies) p.subassemblies.push_back(s.set);
      for (const auto& g : c.interchangeable) p.interchangeable.push_back(g.set);
      const ProductAnalysis a(p);
      const BuildResult built = a.buildGraph();
      const PlanResult best = built.status == BuildStatus::Complete ? bestAssemblyPlans(built.graph, p, {}) : PlanResult{};
      if (best.status != PlanStatus::Solved) {
        unplanned.insert(name);
        continue;
      }
      planned.insert(name);
      const AndOrGraph& g = built.graph;
      // One best plan, however asked: alone, with its ties, first of the k cheapest.
      {
        PlanOptions all;
        all.all = true;
        all.maxListed = 20;
        PlanOptions k3;
        k3.k = 3;
        auto sorted = [](std::vector<std::uint32_t> v) {
          std::sort(v.begin(), v.end());
          return v;
        };
        const auto first = sorted(best.plans.front().hyperarcs);
        const PlanResult ties = bestAssemblyPlans(g, p, all);
        EXPECT_EQ(sorted(ties.plans.front().hyperarcs), first) << ties.optimalTrees << " optimal trees";
        EXPECT_EQ(sorted(bestAssemblyPlans(g, p, k3).plans.front().hyperarcs), first);
        if (ties.optimalTrees > 1) withTies.insert(name);
      }
      const Storyboard sb = assemblyStoryboard(g, p, best.plans.front());
      // Each join: the moving child can leave the rest of its parent along
      // the step's direction (reversed: it arrives against it).
      const DirectionalBlocking& blocking = *a.blocking();
      for (const StoryStep& st : sb.steps) {
        if (st.kind != StoryStep::Join) continue;
        const int d = a.directions().find(st.direction);
        ASSERT_GE(d, 0) << "step of h" << st.hyperarc << " moves along a direction the planner did not sweep";
        const PartSet rest = g.nodeParts(g.arcParent(st.hyperarc)).minus(st.moving);
        st.moving.forEach([&](int i) {
          EXPECT_TRUE((blocking.blockers(d, i) & rest).none())
              << p.parts[static_cast<std::size_t>(i)].name << " is blocked along " << a.directions().names[static_cast<std::size_t>(d)]
              << " in h" << st.hyperarc;
        });
      }
      // No collisions at sampled times, but for pairs that overlap as assembled.
      std::vector<std::shared_ptr<const CollisionModel>> models;
      std::vector<Eigen::AlignedBox3d> boxes;
      for (const auto& part : p.parts) {
        const TriangleMesh m = erode(*part.mesh, p.contactTolerance / 2);
        models.push_back(collisionQueries().model(m.vertices, m.triangles, BoundingVolume::ObbRss));
        boxes.push_back(m.bounds());
      }
      const auto assembled = collisions(p, sb, sb.duration, models, boxes);
      const int samples = 60;
      for (int k = 0; k < samples; ++k) {
        const double t = sb.duration * k / samples;
        for (const auto& [i, j] : collisions(p, sb, t, models, boxes))
          if (!assembled.count({i, j})) {
            std::string running;
            for (const StoryStep& st : sb.steps)
              if (st.start <= t && t <= st.end && (st.moving.test(i) || st.moving.test(j)))
                running += " h" + std::to_string(st.hyperarc) + (st.screw ? " (screw)" : "") + " moves " +
                           p.partSetName(st.moving) + " along " + a.directions().names[static_cast<std::size_t>(std::max(0, a.directions().find(st.direction)))] + ";";
            ADD_FAILURE() << p.parts[static_cast<std::size_t>(i)].name << " and " << p.parts[static_cast<std::size_t>(j)].name
                          << " collide at t=" << t << " of " << sb.duration << " s:" << running;
            k = samples;
            break;
          }
      }
    }
  // The clutch's modelled overlaps and the centrifugal pump's trapped
  // bracket: import names both (tests/app/ClusterCliTest.cpp).
  if (test::sanitized()) {  // the small ones alone: every one plans
    EXPECT_TRUE(unplanned.empty());
    EXPECT_GE(planned.size(), 6u);
    return;
  }
  EXPECT_GE(withTies.size(), 3u) << "the bookcase, the table and the cube frame have tied best plans";
  EXPECT_EQ(unplanned, (std::set<std::string>{"003_multiplate_clutch", "005_centrifugal_pump"}));
  EXPECT_GE(planned.size(), 10u);
}

}  // namespace
}  // namespace asmplan
