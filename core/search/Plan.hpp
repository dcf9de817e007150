// One plan: a tree of hyperarcs from a root down to goal nodes, with its
// steps in an order that can be executed and the level of each step
// (steps of one level can run at the same time).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/search/PlanCosts.hpp"

namespace asmplan {

enum class PlanDirection {
  Assembly,     // steps are joins, children before parents
  Disassembly,  // steps are splits, from the root down
};

struct PlanStep {
  std::uint32_t hyperarc = 0;
  int level = 0;
  Cost weight = 0;
};

struct Plan {
  Cost cost = 0;
  std::vector<std::uint32_t> hyperarcs;  // ascending ids
  std::vector<PlanStep> steps;           // an executable order, by level
};

// Builds the plan of the given tree. `arcs` holds each tree hyperarc once.
Plan makePlan(const AndOrGraph& g, const ArcCosts& arcCost, std::vector<std::uint32_t> arcs,
              PlanDirection direction);

// A step as the command line prints it: "join cap + stick -> cap+stick"
// (assembly), "split cap+stick -> cap | stick" (disassembly).
std::string stepText(const AndOrGraph& g, std::uint32_t h, PlanDirection direction);

// Every executable order of the plan's steps (linear extensions of the
// tree), at most `limit` of them; `complete` says whether all were listed.
struct SequenceList {
  std::vector<std::vector<std::uint32_t>> sequences;  // hyperarc ids in order
  bool complete = true;
};
SequenceList planSequences(const AndOrGraph& g, const Plan& plan, PlanDirection direction, std::size_t limit);

}  // namespace asmplan
