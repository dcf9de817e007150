// The JSON form of a plan search's outcome (the contract in
// docs/plan-json.md): its status, cost, plans with their steps, each step's
// motion, and optionally the executable orders of each plan's steps.
// Deterministic: the same result gives the same bytes.
#pragma once

#include <cstddef>
#include <ostream>

#include "core/animation/StepMotions.hpp"
#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "core/search/PlanSearch.hpp"

namespace asmplan {

struct PlanJsonOptions {
  MotionKind motions = MotionKind::Assembly;  // Disassembly for a release
  bool ties = false;                          // the search listed every optimal plan: say how many there are
  bool sequences = false;                     // list each plan's executable orders
  std::size_t maxSequences = 100;             // at most this many a plan
};

// Writes the result as an indented JSON object and a newline.
void writePlanJson(std::ostream& out, const AndOrGraph& g, const Product& p, const PlanResult& r,
                   const PlanJsonOptions& o);

}  // namespace asmplan
