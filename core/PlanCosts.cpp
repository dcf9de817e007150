#include "core/PlanCosts.hpp"

#include <algorithm>

namespace asmplan {

std::vector<Cost> hyperarcCosts(const AndOrGraph& g, const Product& p, CostKind kind) {
  std::vector<Cost> c(g.hyperarcCount());
  for (std::size_t h = 0; h < c.size(); ++h) {
    if (kind == CostKind::Assembly) {
      c[h] = g.arcWeight(h);
      continue;
    }
    Cost w = p.operations[g.arcOperation(h)].disassemblyComplexity;
    for (std::uint32_t child : g.arcChildren(h)) w += g.nodeDof(child);
    c[h] = w;
  }
  return c;
}

PlanHeuristic::PlanHeuristic(const AndOrGraph& g, const Product& p, CostKind kind, bool goalsAreSingletons)
    : g_(g), singletons_(goalsAreSingletons), arity_(std::max(2, g.maxArity())) {
  for (const auto& l : p.liaisons) {
    liaisons_.push_back({l.a, l.b});
    const auto& op = p.operations[l.operation];
    complexity_.push_back(kind == CostKind::Assembly ? op.complexity : op.disassemblyComplexity);
  }
  // Disassembly weights use the operation of the most complex liaison by
  // assembly complexity, so per-liaison disassembly values only bound it
  // from below through the smallest one.
  if (kind == CostKind::Disassembly) singletons_ = false;
}

Cost PlanHeuristic::operator()(std::size_t node) const {
  const PartSet s = g_.nodeParts(node);
  const int size = s.count();
  if (size <= 1) return 0;
  std::vector<int> inside;
  for (std::size_t k = 0; k < liaisons_.size(); ++k)
    if (s.test(liaisons_[k].first) && s.test(liaisons_[k].second)) inside.push_back(complexity_[k]);
  if (inside.empty()) return 0;
  std::sort(inside.begin(), inside.end());
  if (!singletons_) return inside.front();
  const int m = (size - 1 + arity_ - 2) / (arity_ - 1);
  Cost bound = inside.back();
  for (int k = 0; k < m - 1 && k < static_cast<int>(inside.size()) - 1; ++k) bound += inside[k];
  return bound;
}

}  // namespace asmplan
