#include "core/search/PlanCosts.hpp"

#include <algorithm>

namespace asmplan {

ArcCosts::ArcCosts(const AndOrGraph& g, const Product& p, CostKind kind) : g_(&g) {
  if (kind == CostKind::Assembly) return;
  own_.resize(g.hyperarcCount());
  for (std::size_t h = 0; h < own_.size(); ++h) {
    std::int32_t w = p.operations[g.arcOperation(h)].disassemblyComplexity;
    for (std::uint32_t child : g.arcChildren(h)) w += g.nodeDof(child);
    own_[h] = w;
  }
}

ArcCosts hyperarcCosts(const AndOrGraph& g, const Product& p, CostKind kind) { return ArcCosts(g, p, kind); }

PlanHeuristic::PlanHeuristic(const AndOrGraph& g, const Product& p, CostKind kind, bool goalsAreSingletons)
    : g_(g), singletons_(goalsAreSingletons), arity_(std::max(2, g.maxArity())) {
  upwardStart_.assign(p.parts.size() + 1, 0);
  for (const auto& l : p.liaisons) ++upwardStart_[static_cast<std::size_t>(std::min(l.a, l.b)) + 1];
  for (std::size_t i = 1; i < upwardStart_.size(); ++i) upwardStart_[i] += upwardStart_[i - 1];
  upward_.resize(p.liaisons.size());
  std::vector<std::uint32_t> next(upwardStart_.begin(), upwardStart_.end() - 1);
  for (const auto& l : p.liaisons) {
    const auto& op = p.operations[l.operation];
    const int c = kind == CostKind::Assembly ? op.complexity : op.disassemblyComplexity;
    upward_[next[static_cast<std::size_t>(std::min(l.a, l.b))]++] = {std::max(l.a, l.b), c};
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
  std::vector<int>& inside = inside_;
  inside.clear();
  s.forEach([&](int i) {
    for (std::uint32_t k = upwardStart_[static_cast<std::size_t>(i)]; k < upwardStart_[static_cast<std::size_t>(i) + 1]; ++k)
      if (s.test(upward_[k].first)) inside.push_back(upward_[k].second);
  });
  if (inside.empty()) return 0;
  std::sort(inside.begin(), inside.end());
  if (!singletons_) return inside.front();
  const int m = (size - 1 + arity_ - 2) / (arity_ - 1);
  Cost bound = inside.back();
  for (int k = 0; k < m - 1 && k < static_cast<int>(inside.size()) - 1; ++k) bound += inside[k];
  return bound;
}

}  // namespace asmplan
