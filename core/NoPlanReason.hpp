// Says why a product has no assembly plan, in words a user can act on.
#pragma once

#include <string>

#include "core/AndOrGraphBuilder.hpp"
#include "core/Product.hpp"

namespace asmplan {

// Whether every node can be taken down to single parts, per node (bottom-up).
std::vector<bool> completableNodes(const AndOrGraph& g);

// Empty when a plan exists; otherwise one sentence (or a few) saying why not.
std::string noPlanReason(const Product& p, const BuildResult& r);
// The same for a built graph: which subassemblies cannot be taken apart.
std::string noPlanReason(const Product& p, const AndOrGraph& g);

}  // namespace asmplan
