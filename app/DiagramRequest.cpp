#include "app/DiagramRequest.hpp"

#include "app/PlanSelection.hpp"
#include "core/InputError.hpp"

namespace asmplan::app {

render::DiagramOptions diagramOptions(const AndOrGraph& g, const Product& p, const DiagramRequest& r,
                                      std::string& reason) {
  render::DiagramOptions o;
  reason.clear();
  if (r.highlights.size() > render::kMaxHighlights)
    throw InputError("--highlight", std::to_string(r.highlights.size()) + " given",
                     "at most " + std::to_string(render::kMaxHighlights) + " highlights (one colour each)");
  if (!r.tree.empty()) {
    const PlanSelection sel = selectPlans(g, p, r.tree, "--tree");
    if (!sel.found) {
      reason = sel.reason;
      return o;
    }
    o.tree = sel.trees.front();
    o.treeName = sel.name + (sel.trees.size() > 1 ? ", the first of them" : "");
    o.highlights.push_back({sel.name, {o.tree}, sel.marked});
  }
  for (const auto& spec : r.highlights) {
    const PlanSelection sel = selectPlans(g, p, spec, "--highlight");
    if (!sel.found) {
      reason = sel.reason;
      return o;
    }
    o.highlights.push_back({sel.name, sel.trees, sel.marked});
  }
  return o;
}

}  // namespace asmplan::app
