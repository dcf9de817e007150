#include "app/DiagramRequest.hpp"

#include <algorithm>

#include "app/PlanSelection.hpp"
#include "core/support/InputError.hpp"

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
  std::vector<PlanSelection> selections;
  for (const auto& spec : r.highlights) {
    PlanSelection sel = selectPlans(g, p, spec, "--highlight");
    if (!sel.found) {
      reason = sel.reason;
      return o;
    }
    selections.push_back(std::move(sel));
  }
  // Tied plans each in a colour of their own while colours last (the first
  // is plan 1, as plan prints it); the rest of a selection shares the last.
  const std::size_t used = o.highlights.size() + selections.size();
  std::size_t spare = used < render::kMaxHighlights ? render::kMaxHighlights - used : 0;
  for (const PlanSelection& sel : selections) {
    const std::size_t n = sel.trees.size();
    const std::size_t own = n <= 1 ? 1 : std::min(n, 1 + spare);
    spare -= own - 1;
    for (std::size_t k = 0; k < own; ++k) {
      const bool rest = k + 1 == own && own < n;
      std::vector<std::vector<std::uint32_t>> trees(sel.trees.begin() + static_cast<std::ptrdiff_t>(k),
                                                    rest ? sel.trees.end() : sel.trees.begin() + static_cast<std::ptrdiff_t>(k + 1));
      const std::string which = n <= 1 ? ""
                                : rest ? ", trees " + std::to_string(k + 1) + "-" + std::to_string(n)
                                       : ", tree " + std::to_string(k + 1) + (k == 0 ? " (plan 1)" : "");
      o.highlights.push_back({sel.name + which, trees, k == 0 ? sel.marked : std::vector<std::uint32_t>{}});
    }
  }
  return o;
}

}  // namespace asmplan::app
