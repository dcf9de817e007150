// Proposes a hierarchy for a product too large to plan flat (concepts §2 at
// real scale): groups of interchangeable parts and nested subassemblies, from
// the contact graph and the blocking relation. The result is a suggestion
// for product.json ("subassemblies", "interchangeable"), each entry with the
// evidence behind it, for the user to review.
#pragma once

#include <string>
#include <vector>

#include "core/support/Deadline.hpp"
#include "core/search/PlanCosts.hpp"
#include "core/graph/ProductAnalysis.hpp"

namespace asmplan {

struct ClusterOptions {
  int maxUnits = 14;  // most units (parts, groups, subassemblies) planned together at one level
  // How many candidate subassemblies are tried at each step, most balanced
  // first: each is built on its own, and with the rest when that is the
  // level's last step.
  int candidatesTried = 8;
  // At most this many trial builds of a level (the search backs off from a
  // product where nothing plans), and no longer than the deadline.
  int maxTrials = 300;
  Deadline deadline;
  // A product with at most this many candidate splits is first built flat,
  // within flatCheckSeconds: with no plan flat, no cluster can give one.
  double flatCheckSplits = 1e7;
  double flatCheckSeconds = 30;
};

struct ProposedSet {
  NamedPartSet set;
  std::string evidence;  // why it was proposed
};

struct ClusterProposal {
  std::vector<ProposedSet> interchangeable;
  std::vector<ProposedSet> subassemblies;  // largest first
  // Why no proposal plans (a level that keeps more than maxUnits units, or
  // a level that has no plan): empty when `plans`.
  std::vector<std::string> unresolved;
  // Candidates tried and rejected, and why.
  std::vector<std::string> rejected;
  bool plans = false;  // the product plans with this proposal
  Cost cost = 0;       // and its best plan costs this
};

// Groups: parts with the same mesh (triangles, area, volume) and the same
// role (liaison partners outside the group, by the same operations) that can
// leave the rest of the product together along one direction. Subassemblies:
// while a level has more than maxUnits units, the most balanced connected
// set of units that can leave the rest of the level along one direction in
// one piece (a closure of the blocking relation) and leaves a connected rest
// becomes one unit; then each such subassembly is treated the same way.
// Every subassembly proposed is checked while proposing: it can itself be
// taken apart, and the level it leaves still plans with it as one unit; so
// the proposal always plans, or `unresolved` says why none was found.
ClusterProposal proposeClusters(const ProductAnalysis& analysis, const ClusterOptions& options = {});

}  // namespace asmplan
