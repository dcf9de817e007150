// Exact counts of an AND/OR graph (concepts §2), as big integers, computed
// by dynamic programmes over the graph, never by listing plans one by one.
#pragma once

#include <cstdint>

#include <boost/multiprecision/cpp_int.hpp>

#include "core/graph/AndOrGraph.hpp"
#include "core/support/WorkerThreads.hpp"

namespace asmplan {

using BigInt = boost::multiprecision::cpp_int;

struct GraphCounts {
  std::uint64_t nodes = 0;
  std::uint64_t hyperarcs = 0;
  BigInt trees;      // assembly plans: trees from the root down to the singletons
  BigInt sequences;  // assembly sequences: paths of the graph of assembly states
  BigInt states;     // configurations whose every block is a node
};

// Trees below the root. t(leaf) = 1; t(n) = sum over its hyperarcs of the
// product of the children's counts.
BigInt countTrees(const AndOrGraph& g);

// Sequences: each tree contributes its linear extensions (the orders in which
// its operations can run), summed over all trees.
BigInt countSequences(const AndOrGraph& g);

// States: partitions of all parts into blocks that are nodes.
BigInt countStates(const AndOrGraph& g);

// threads: for the multi-modular trees and sequences (the same counts for any number).
GraphCounts countAll(const AndOrGraph& g, unsigned threads = machineThreads());

// The same recurrences in big-integer arithmetic throughout: the reference
// for the multi-modular path (ModularCounts.hpp), and the path for
// k-connectors.
BigInt countTreesBig(const AndOrGraph& g);
BigInt countSequencesBig(const AndOrGraph& g);

}  // namespace asmplan
