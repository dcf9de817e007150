#include "core/search/WeightTerms.hpp"

namespace asmplan {

WeightTerms weightTerms(const AndOrGraph& g, const Product& p, std::size_t hyperarc) {
  WeightTerms t;
  const int op = g.arcOperation(hyperarc);
  if (op >= 0 && op < static_cast<int>(p.operations.size())) {
    t.operation = p.operations[op].name;
    t.complexity = p.operations[op].complexity;
  }
  for (std::uint32_t c : g.arcChildren(hyperarc)) {
    t.childDof.push_back(g.nodeDof(c));
    t.dof += g.nodeDof(c);
  }
  return t;
}

}  // namespace asmplan
