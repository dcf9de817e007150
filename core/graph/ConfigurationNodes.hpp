// A configuration (a state of the assembly: its parts in blocks, as
// "a+b,c,d") as nodes of the AND/OR graph: where a recovery search starts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

// The node ids of the configuration `text`; throws InputError(source,
// place, reason) for a malformed one, and naming the blocks that are not
// nodes of the graph.
std::vector<std::uint32_t> configurationNodes(const AndOrGraph& g, const Product& p, const std::string& text,
                                              const std::string& source, const std::string& place);

}  // namespace asmplan
