// The animation's captions and running cost on the simple product: an
// assembly numbers its joins as `asmplan plan` does and ends "done" with the
// plan's cost; a release says its splits and the part taken out; a recovery
// starts with the execution error.
#include "core/animation/StoryCaption.hpp"

#include <gtest/gtest.h>

#include "core/model/PartSetSyntax.hpp"
#include "core/search/PlanSearch.hpp"
#include "tests/support/SimpleProduct.hpp"

namespace asmplan {
namespace {

using test::simple_product::g;
using test::simple_product::p;

std::vector<long long> weightsOf(const Storyboard& sb) {
  return storyWeights(sb, g(), hyperarcCosts(g(), p(), CostKind::Disassembly));
}

double middle(const StoryStep& st) { return (st.start + st.end) / 2; }

TEST(StoryCaption, AnAssemblyCountsItsJoinsAndItsCost) {
  const PlanResult r = bestAssemblyPlans(g(), p(), PlanOptions{});
  ASSERT_EQ(r.status, PlanStatus::Solved);
  const Plan& plan = r.plans[0];
  const Storyboard sb = assemblyStoryboard(g(), p(), plan);
  const auto w = weightsOf(sb);
  ASSERT_EQ(w.size(), sb.steps.size());
  EXPECT_EQ(storyCaption(sb, g(), p(), w, 0), "ready");
  EXPECT_EQ(costSoFar(sb, w, 0), 0);
  const std::size_t n = sb.steps.size();
  for (std::size_t k = 0; k < n; ++k) {
    const StoryStep& st = sb.steps[k];
    const std::string caption = storyCaption(sb, g(), p(), w, middle(st));
    const std::string op = g().operationNames[g().arcOperation(st.hyperarc)];
    EXPECT_EQ(caption.rfind("step ", 0), 0u) << caption;
    EXPECT_NE(caption.find(" of " + std::to_string(n) + ": " + op + " " + p().partSetName(st.moving) + " into "),
              std::string::npos)
        << caption;
    EXPECT_NE(caption.find("  (weight " + std::to_string(g().arcWeight(st.hyperarc)) + ")"), std::string::npos)
        << caption;
  }
  EXPECT_EQ(storyCaption(sb, g(), p(), w, sb.duration), "done");
  EXPECT_EQ(costSoFar(sb, w, sb.duration), plan.cost) << "the weights add up to the plan's cost";
}

TEST(StoryCaption, AReleaseUndoesItsStepsThenLiftsThePart) {
  const PartSet stick = parsePartSet(p(), "stick", "test", "");
  const PlanResult r = releasePlans(g(), p(), stick, PlanOptions{});
  ASSERT_EQ(r.status, PlanStatus::Solved);
  const Storyboard sb = releaseStoryboard(g(), p(), r.plans[0], stick);
  const auto w = weightsOf(sb);
  EXPECT_NE(storyCaption(sb, g(), p(), w, middle(sb.steps.front())).find(": undo "), std::string::npos);
  EXPECT_EQ(storyCaption(sb, g(), p(), w, middle(sb.steps.back())), "released: stick is taken out");
  EXPECT_EQ(w.back(), 0) << "the lift weighs nothing";
  EXPECT_EQ(costSoFar(sb, w, sb.duration), r.cost) << "the disassembly weights add up to the release's cost";
}

TEST(StoryCaption, ARecoveryStartsWithTheError) {
  std::vector<std::uint32_t> ids;
  for (const auto& b : parseConfiguration(p(), "cap+stick,receptacle,handle", "test", ""))
    ids.push_back(static_cast<std::uint32_t>(g().findNode(b)));
  const PlanResult r = recoveryPlans(g(), p(), ids, PlanOptions{});
  ASSERT_EQ(r.status, PlanStatus::Solved);
  const Storyboard sb = recoveryStoryboard(g(), p(), r.plans[0], p().allParts());
  const auto w = weightsOf(sb);
  EXPECT_EQ(storyCaption(sb, g(), p(), w, middle(sb.steps.front())), "execution error: the product falls apart");
  EXPECT_EQ(storyCaption(sb, g(), p(), w, sb.fallEnd + 1e-6), "execution error: the product fell apart");
  EXPECT_EQ(storyCaption(sb, g(), p(), w, sb.duration), "done");
  EXPECT_EQ(costSoFar(sb, w, sb.duration), r.cost);
}

TEST(StoryCaption, NoStepsIsAtRest) {
  const Storyboard sb;
  EXPECT_EQ(storyCaption(sb, g(), p(), {}, 0), "at rest");
  EXPECT_EQ(costSoFar(sb, {}, 0), 0);
}

}  // namespace
}  // namespace asmplan
