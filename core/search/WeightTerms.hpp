// A hyperarc's default weight taken apart into its two terms (concepts §4,
// the paper's Table II): the complexity of the operation the join
// establishes, and the internal degrees of freedom of each child.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

struct WeightTerms {
  std::string operation;      // its name ("" when no liaison joins the children)
  int complexity = 0;         // of the operation, for assembly
  std::vector<int> childDof;  // per child, in the hyperarc's order
  int dof = 0;                // their sum
  int sum() const { return complexity + dof; }
};

WeightTerms weightTerms(const AndOrGraph& g, const Product& p, std::size_t hyperarc);

}  // namespace asmplan
