// Says why a product has no assembly plan, in words a user can act on.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/model/Product.hpp"
#include "core/graph/ProductAnalysis.hpp"

namespace asmplan {

// Whether every node can be taken down to single parts, per node (bottom-up).
std::vector<bool> completableNodes(const AndOrGraph& g);

// The nodes that cannot be taken apart: subassemblies of two parts or more
// without a hyperarc (what render and view mark "stuck").
std::vector<std::uint32_t> stuckNodes(const AndOrGraph& g);

// Empty when a plan exists; otherwise one sentence (or a few) saying why not.
std::string noPlanReason(const Product& p, const BuildResult& r);
// The same for a built graph: which subassemblies cannot be taken apart.
std::string noPlanReason(const Product& p, const AndOrGraph& g);

// The parts to show when no plan exists: the pairs that can never be
// separated (core/feasibility/Interlock.hpp), the parts outside the largest
// component of a liaison graph that falls apart, the parts that fall out
// of a whole product that does not stand, or the smallest subassembly
// that cannot be taken apart. Empty when a plan exists or nothing smaller
// than the whole product is at fault.
PartSet noPlanParts(const ProductAnalysis& a, const BuildResult& r);

}  // namespace asmplan
