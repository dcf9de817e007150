// The online workstation policy: no look-ahead, the next arrivals are not
// known. It knows the plan representation and what it holds and has
// buffered, and repeats, until the product is complete:
//
//  1. Among the mates the representation allows between subassemblies at
//     hand (held or buffered) and after which the product can still be
//     finished, take the one needing the fewest retrievals, then the lowest
//     weight, then the lowest hyperarc id. If all its subassemblies are held,
//     mate. Otherwise retrieve its first buffered subassembly, after putting
//     down (buffer) a held subassembly that is not part of it when no
//     manipulator is free.
//  2. With no such mate, acquire the next part.
//  Whenever a manipulator must be freed, the held subassembly put down is
//  the one that the fewest mates allowed now involve (counting the parts
//  still to come as single parts), then the one with the fewest parts, then
//  the one with the highest node id (the last in product order).
//
// Each round either mates or brings the chosen mate one subassembly closer,
// so the policy ends; it is never better than the exact figure.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/graph/JoinIndex.hpp"
#include "core/scheduling/MateCompletion.hpp"
#include "core/scheduling/MateRule.hpp"
#include "core/scheduling/Workstation.hpp"

namespace asmplan {

// The actions the online policy takes for this order; nullopt when the
// representation cannot complete the product at all.
std::optional<int> onlineActions(const JoinIndex& joins, const MateRule& rule, MateCompletion& completion, int arms,
                                 std::span<const int> order, std::vector<WorkstationAction>* trace = nullptr);

}  // namespace asmplan
