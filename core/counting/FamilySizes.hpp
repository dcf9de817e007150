// The sizes of the two graphs for the synthetic families, N = 1, 2, ...
// (the paper's Table I): the graph of assembly states against the AND/OR
// graph, for strongly connected assemblies (every pair of parts in contact,
// complete:N) and weakly connected ones (a chain of parts, chain:N). Each
// figure is computed by building the family's AND/OR graph and counting it,
// and is given beside its closed form (concepts §2).
#pragma once

#include <vector>

#include "core/counting/Counts.hpp"

namespace asmplan {

struct FamilySizeRow {
  int parts = 0;
  // complete:N
  BigInt strongStates, strongNodes;              // computed
  BigInt strongStatesClosed, strongNodesClosed;  // B(N), 2^N - 1
  // chain:N
  BigInt weakStates, weakNodes;              // computed
  BigInt weakStatesClosed, weakNodesClosed;  // 2^(N-1), N(N+1)/2
};

// The Bell number B(n): the set partitions of n elements (Bell's triangle).
BigInt bellNumber(int n);

// Rows for N = 1..maxParts (at most 20; complete:N has about 3^N / 2 hyperarcs,
// 21 million for N = 16).
std::vector<FamilySizeRow> familySizeTable(int maxParts);

}  // namespace asmplan
