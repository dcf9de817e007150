// A quick look at whether a product comes apart, from the blocking relation
// alone, without building its AND/OR graph: take off, again and again, the
// smallest part or group that can leave the rest along a candidate direction
// (a part and what blocks it that way, with the parts that would otherwise
// hang on nothing), as long as both sides stay connected
// and stable; take each group apart the same way; on a dead end, try the
// other moves. Coming apart proves that a plan exists; a dead end names a set
// of parts that no split separates: where to look when a product too large
// to build flat may have no plan.
#pragma once

#include <string>
#include <vector>

#include "core/model/PartSet.hpp"
#include "core/graph/ProductAnalysis.hpp"

namespace asmplan {

struct GreedyDisassembly {
  enum Outcome {
    Apart,    // it came apart: the product has a plan
    Stuck,    // every order of such moves ends at a set none splits
    Unknown,  // the search gave up (it tries a few thousand sets)
  };
  Outcome outcome = Unknown;
  PartSet stuck;    // not Apart: the first set met that no move splits
  std::string why;  // what holds it, for messages
};

// Needs geometry (the blocking relation); without it, Apart when the liaison
// graph is connected. At most about a second for a hundred parts.
// `whole`: sets of parts that stay whole (subassemblies to check): a move
// takes all of such a set or none of it, except inside the set itself.
GreedyDisassembly greedyDisassembly(const ProductAnalysis& analysis, const std::vector<PartSet>& whole = {});

}  // namespace asmplan
