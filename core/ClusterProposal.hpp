// Proposes a hierarchy for a product too large to plan flat (reference §2 at
// real scale): groups of interchangeable parts and nested subassemblies, from
// the contact graph and the blocking relation. The result is a suggestion
// for product.json ("subassemblies", "interchangeable"), each entry with the
// evidence behind it, for the user to review.
#pragma once

#include <string>
#include <vector>

#include "core/DirectionalBlocking.hpp"
#include "core/Product.hpp"

namespace asmplan {

struct ClusterOptions {
  int maxUnits = 14;  // most units (parts, groups, subassemblies) planned together at one level
};

struct ProposedSet {
  NamedPartSet set;
  std::string evidence;  // why it was proposed
};

struct ClusterProposal {
  std::vector<ProposedSet> interchangeable;
  std::vector<ProposedSet> subassemblies;  // largest first
  // Levels that still have more than maxUnits units, and why no subassembly
  // could be taken out of them.
  std::vector<std::string> unresolved;
};

// Groups: parts with the same mesh (triangles, area, volume) and the same
// role (liaison partners outside the group, by the same operations) that can
// leave the rest of the product together along one direction. Subassemblies:
// while a level has more than maxUnits units, the most balanced connected
// set of units that can leave the rest of the level along one direction in
// one piece (a closure of the blocking relation) and leaves a connected rest
// becomes one unit; then each such subassembly is treated the same way.
ClusterProposal proposeClusters(const Product& p, const DirectionSet& directions, const DirectionalBlocking& blocking,
                                const ClusterOptions& options = {});

}  // namespace asmplan
