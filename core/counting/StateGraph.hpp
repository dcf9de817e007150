// The graph of assembly states (concepts §2): nodes are configurations
// (partitions of all parts into AND/OR nodes), edges join k blocks into one
// by a hyperarc. Built explicitly for small products; countStates() counts it
// for all.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/counting/Counts.hpp"

namespace asmplan {

struct StateGraph {
  // Each configuration is its blocks' node ids, ascending. Ordered by number
  // of blocks (most first: the initial configuration of singletons is 0),
  // then by their id lists.
  std::vector<std::vector<std::uint32_t>> configurations;
  struct Edge {
    std::uint32_t from, to, hyperarc;
  };
  std::vector<Edge> edges;  // by `from`, then `hyperarc`
  int parts = 0;

  // The configuration of single parts, if every part is a node.
  std::optional<std::size_t> initial() const;
  // The configuration of the whole product (one block, node 0), if any.
  std::optional<std::size_t> final() const;
  // Paths from the initial to the final configuration: the sequences.
  BigInt countPaths() const;
};

// nullopt when the graph would have more than maxStates configurations.
std::optional<StateGraph> buildStateGraph(const AndOrGraph& g, std::size_t maxStates);

}  // namespace asmplan
