// Exact tree and sequence counts of binary AND/OR graphs by multi-modular
// arithmetic: the recurrences run modulo several primes below 2^62, and the
// Chinese remainder theorem recovers the integer. A first pass in floating
// point bounds every node's counts, which fixes how many primes the result
// needs and how many each node's own counts need. Each hyperarc then costs
// one 64x64-bit product per prime instead of a big-integer multiplication,
// for the primes its node needs; a node's residues for the primes beyond
// follow from its counts' mixed-radix digits.
#pragma once

#include <optional>

#include "core/graph/AndOrGraph.hpp"
#include "core/counting/Counts.hpp"
#include "core/support/WorkerThreads.hpp"

namespace asmplan {

struct TreeSequenceCounts {
  BigInt trees, sequences;
};

// nullopt when the graph has k-connectors, or when the bound overflows long
// double (callers then use the big-integer recurrences). A count not asked
// for is not computed and comes back as 0. The primes are shared among
// `threads` workers (the counts are the same for any number).
std::optional<TreeSequenceCounts> countTreesAndSequencesModular(const AndOrGraph& g, bool trees = true,
                                                                bool sequences = true,
                                                                unsigned threads = machineThreads());

}  // namespace asmplan
