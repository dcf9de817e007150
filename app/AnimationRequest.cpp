#include "app/AnimationRequest.hpp"

#include "app/PlanSelection.hpp"
#include "core/support/InputError.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/search/PlanCosts.hpp"

namespace asmplan::app {

namespace {

// The block that fell apart before a recovery from the configuration whose
// blocks are the nodes `blocks`: a subassembly of the graph that holds two or
// more of them and cuts through none.
PartSet brokenBlock(const AndOrGraph& g, const Product& p, const std::vector<std::uint32_t>& blocks,
                    const std::string& text) {
  if (text.empty()) return p.allParts();
  const std::string place = "\"" + text + "\"";
  const PartSet block = parsePartSet(p, text, "--broken", place);
  int inside = 0;
  for (std::uint32_t node : blocks) {
    const PartSet b = g.nodeParts(node);
    if (b.subsetOf(block))
      ++inside;
    else if (b.intersects(block))
      throw InputError("--broken", place,
                       "cuts through the block " + p.partSetName(b) + " of the configuration: the block that fell "
                       "apart is made of whole blocks of it");
  }
  if (inside < 2)
    throw InputError("--broken", place,
                     "holds one block of the configuration: a block that falls apart falls into two pieces or more");
  if (g.findNode(block) < 0)
    throw InputError("--broken", place,
                     "is not a subassembly of the AND/OR graph (not connected, unstable, or never reached by "
                     "feasible splits), so it was never assembled");
  return block;
}

}  // namespace

AnimationScene animationScene(const AndOrGraph& g, const Product& p, const std::string& spec,
                              const StoryboardOptions& o, const std::string& broken) {
  AnimationScene scene;
  const bool recovery = spec.rfind("recover:", 0) == 0;
  if (!broken.empty() && !recovery)
    throw InputError("--broken", "\"" + broken + "\"",
                     "only a recovery (--plan recover:CONFIG) starts from a block that fell apart");
  if (spec.rfind("partial:", 0) == 0)
    throw InputError("--plan", "\"" + spec + "\"",
                     "a partial tree is drawn (asmplan render --tree), not played: give release:PART to play a "
                     "disassembly");
  const PlanSelection sel = selectPlans(g, p, spec, "--plan");
  if (!sel.found) {
    scene.reason = sel.reason;
    return scene;
  }
  scene.title = sel.name + (sel.trees.size() > 1 ? ", showing the first" : "");
  if (spec.rfind("release:", 0) == 0) {
    const PartSet released = parsePartSet(p, spec.substr(8), "--plan", "\"" + spec + "\"");
    const Plan plan =
        makePlan(g, hyperarcCosts(g, p, CostKind::Disassembly), sel.trees.front(), PlanDirection::Disassembly);
    scene.storyboard = releaseStoryboard(g, p, plan, released, o);
  } else {
    const Plan plan = makePlan(g, hyperarcCosts(g, p, CostKind::Assembly), sel.trees.front(), PlanDirection::Assembly);
    scene.storyboard = recovery ? recoveryStoryboard(g, p, plan, brokenBlock(g, p, sel.marked, broken), o)
                                : assemblyStoryboard(g, p, plan, o);
  }
  return scene;
}

}  // namespace asmplan::app
