// Which manipulator performs each action of a workstation schedule, for a
// timeline with one lane per arm. The schedule (Workstation) counts actions
// and leaves the arms anonymous; any assignment that is consistent gives the
// same count. This one is deterministic: an acquire or a retrieve takes the
// lowest-numbered free arm, a buffer action is done by the arm holding the
// subassembly, and a mate uses the arms holding its children, the product
// staying in the lowest-numbered of them.
#pragma once

#include <span>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/scheduling/Workstation.hpp"

namespace asmplan {

// For each action, the arms (0-based) it uses, the one that ends up
// holding the result first. Throws std::invalid_argument when the trace is
// not a legal schedule for `arms` arms (a free arm missing, a subassembly
// not held).
std::vector<std::vector<int>> assignArms(const AndOrGraph& g, std::span<const WorkstationAction> trace, int arms);

}  // namespace asmplan
