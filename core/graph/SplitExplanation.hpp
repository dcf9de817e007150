// Why a split is feasible or not (concepts §3): for each candidate
// direction, which part of the moving side is blocked by which part of the
// other; plus the csp test of both sides and any override of the model.
#pragma once

#include <utility>
#include <vector>

#include "core/model/PartSet.hpp"
#include "core/graph/ProductAnalysis.hpp"

namespace asmplan {

struct DirectionVerdict {
  int direction = 0;  // index into the analysis' directions
  bool free = false;  // the first side can leave the second along it
  std::vector<std::pair<int, int>> blocks;  // (part of the first side, part of the second that blocks it)
};

struct SplitExplanation {
  PartSet first, second;
  bool firstConnected = false, secondConnected = false;
  bool firstStable = true, secondStable = true;
  // Why a side is unstable: "declared unstable", or what falls out of it
  // under gravity ("pin falls along -z out of block (held by block)").
  std::string firstUnstable, secondUnstable;
  bool geometric = false;  // false: no geometry (every split is feasible unless overridden)
  const SplitOverride* override = nullptr;
  std::vector<DirectionVerdict> directions;  // the first side moving along each direction
  std::vector<std::pair<int, int>> overlaps;  // interpenetrating pairs across the split
  bool feasible = false;  // the planner's verdict: both sides csp and the operation feasible
};

SplitExplanation explainSplit(const ProductAnalysis& analysis, const PartSet& first, const PartSet& second);

}  // namespace asmplan
