// What an animation says about its storyboard at a time: the caption of the
// step running ("step 2 of 3: screw cap into receptacle  (weight 5)"), or of
// the pause between steps, and the cost of the steps finished so far. The
// viewer's overlay shows them; a frame's text depends on the time alone.
#pragma once

#include <string>
#include <vector>

#include "core/animation/Storyboard.hpp"
#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "core/search/PlanCosts.hpp"

namespace asmplan {

// Per step of the storyboard, its weight: a join's hyperarc weight, a
// split's disassembly weight (from `disassembly`, per hyperarc), 0 for a
// fall or a lift.
std::vector<long long> storyWeights(const Storyboard& sb, const AndOrGraph& g, const ArcCosts& disassembly);

// The caption at time t. Steps are numbered as `asmplan plan` prints them:
// joins and splits only.
std::string storyCaption(const Storyboard& sb, const AndOrGraph& g, const Product& p,
                         const std::vector<long long>& weights, double t);

// The weights of the steps finished by time t: a step counts once it is done.
long long costSoFar(const Storyboard& sb, const std::vector<long long>& weights, double t);

}  // namespace asmplan
