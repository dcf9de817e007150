// The plans' JSON writer (docs/plan-json.md) on the simple product: the
// document says what the search found (status, cost, each plan's hyperarcs
// and steps in order), the ties and the orders only when asked, and a search
// without a plan gives its reason and no plans.
#include "core/io/PlanJson.hpp"

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/PoseJson.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "tests/support/SimpleProduct.hpp"

namespace asmplan {
namespace {

using test::simple_product::g;
using test::simple_product::p;

nlohmann::json written(const PlanResult& r, const PlanJsonOptions& o) {
  std::ostringstream out;
  writePlanJson(out, g(), p(), r, o);
  EXPECT_EQ(out.str().back(), '\n');
  return nlohmann::json::parse(out.str());
}

TEST(PlanJson, SaysWhatTheSearchFound) {
  PlanOptions po;
  po.all = true;
  const PlanResult r = bestAssemblyPlans(g(), p(), po);
  ASSERT_EQ(r.status, PlanStatus::Solved);
  PlanJsonOptions o;
  o.ties = true;
  const nlohmann::json j = written(r, o);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["cost"], 11);
  EXPECT_EQ(j["optimal_trees"], r.optimalTrees.str());
  ASSERT_EQ(j["plans"].size(), r.plans.size());
  for (std::size_t k = 0; k < r.plans.size(); ++k) {
    const Plan& plan = r.plans[k];
    const nlohmann::json& pj = j["plans"][k];
    EXPECT_EQ(pj["cost"], plan.cost);
    EXPECT_EQ(pj["hyperarcs"].get<std::vector<std::uint32_t>>(), plan.hyperarcs);
    EXPECT_FALSE(pj.contains("sequences"));
    ASSERT_EQ(pj["steps"].size(), plan.steps.size());
    for (std::size_t s = 0; s < plan.steps.size(); ++s) {
      const nlohmann::json& sj = pj["steps"][s];
      const std::uint32_t h = plan.steps[s].hyperarc;
      EXPECT_EQ(sj["hyperarc"], h);
      EXPECT_EQ(sj["weight"], plan.steps[s].weight);
      EXPECT_EQ(sj["parent"].size(), g().nodeParts(g().arcParent(h)).count());
      EXPECT_EQ(sj["children"].size(), g().arcChildren(h).size());
      EXPECT_EQ(sj["operation"], g().operationNames[g().arcOperation(h)]);
    }
  }
  EXPECT_EQ(j["search"]["nodes"], g().nodeCount());
  EXPECT_FALSE(written(r, PlanJsonOptions{}).contains("optimal_trees")) << "ties only when asked";
}

TEST(PlanJson, ListsTheOrdersWhenAsked) {
  const PlanResult r = bestAssemblyPlans(g(), p(), PlanOptions{});
  PlanJsonOptions o;
  o.sequences = true;
  o.maxSequences = 1;
  const nlohmann::json pj = written(r, o)["plans"][0];
  ASSERT_EQ(pj["sequences"].size(), 1u);
  EXPECT_EQ(pj["sequences"][0].size(), pj["steps"].size());
  EXPECT_EQ(pj["sequences_complete"], planSequences(g(), r.plans[0], r.direction, 1).complete);
}

TEST(PlanJson, AReleaseMovesPartsAway) {
  const PlanResult r = releasePlans(g(), p(), parsePartSet(p(), "stick", "release", "stick"), PlanOptions{});
  ASSERT_EQ(r.status, PlanStatus::Solved);
  PlanJsonOptions o;
  o.motions = MotionKind::Disassembly;
  const nlohmann::json step = written(r, o)["plans"][0]["steps"][0];
  const nlohmann::json& pose = step["poses"][0];
  const Part& part = p().parts[static_cast<std::size_t>(p().partIndex(pose["part"].get<std::string>()))];
  // Taking apart starts from the assembled pose and ends away from it.
  EXPECT_EQ(pose["before"], nlohmann::json(poseJson(part.pose)));
  EXPECT_NE(pose["after"]["translation"], pose["before"]["translation"]);
}

TEST(PlanJson, NoPlanGivesItsReason) {
  PlanResult r;
  r.status = PlanStatus::NoPlan;
  r.reason = "the parts cannot be separated";
  r.method = "ao*";
  const nlohmann::json j = written(r, PlanJsonOptions{});
  EXPECT_EQ(j["status"], "no-plan");
  EXPECT_EQ(j["reason"], r.reason);
  EXPECT_FALSE(j.contains("plans"));
  EXPECT_FALSE(j.contains("cost"));
}

}  // namespace
}  // namespace asmplan
