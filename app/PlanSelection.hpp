// The trees a user names on the command line, for the renderer's
// --highlight and --tree: "best" (every optimal plan), "release:a+b",
// "recover:a+b,c,d" (a configuration), "tree:3,9,13" (hyperarc ids that
// form a tree from the whole product down to single parts) and
// "partial:0,7" (a tree from the whole product whose leaves may be any
// subassemblies: a partial disassembly, to draw).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"

namespace asmplan::app {

struct PlanSelection {
  std::string name;                          // for the legend and the title
  std::vector<std::vector<std::uint32_t>> trees;  // each tree's hyperarcs (best: every optimal one)
  std::vector<std::uint32_t> marked;         // recover: the configuration's blocks
  bool found = true;                         // false: no such plan (`reason` says why)
  std::string reason;
};

// Throws InputError(option, spec, reason) for a malformed spec.
PlanSelection selectPlans(const AndOrGraph& g, const Product& p, const std::string& spec, const std::string& option);

}  // namespace asmplan::app
