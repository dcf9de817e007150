// What it takes to store every assembly plan of a product in each of three
// representations (in the manner of the paper's Table V):
//   - the AND/OR graph: its nodes, and an arc from each hyperarc to each of
//     its children;
//   - precedence diagrams: one per assembly tree, a node per operation (a
//     hyperarc of the tree) and an arc from each operation to the one that
//     uses its result (every operation but the last has one);
//   - fixed sequences: one per assembly sequence, a node per operation and
//     an arc from each operation to the next.
// Exact big integers from dynamic programmes over the graph (trees and
// sequences by their number of operations), never by listing plans.
#pragma once

#include "core/graph/AndOrGraph.hpp"
#include "core/counting/Counts.hpp"

namespace asmplan {

struct RepresentationSize {
  BigInt items;  // graphs, diagrams or sequences stored
  BigInt nodes;
  BigInt arcs;
};

struct StorageComparison {
  RepresentationSize andOr;       // items: 1 (0 for an empty graph)
  std::uint64_t hyperarcs = 0;    // of the AND/OR graph
  RepresentationSize precedence;  // items: the trees
  RepresentationSize fixed;       // items: the sequences
};

StorageComparison storageComparison(const AndOrGraph& g);

}  // namespace asmplan
