// Generates the AND/OR graph top-down from the whole product, with
// memoisation over subassemblies held as bitsets (concepts §2).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/CostModel.hpp"
#include "core/support/Deadline.hpp"
#include "core/model/Product.hpp"
#include "core/feasibility/SplitFeasibility.hpp"
#include "core/feasibility/Stability.hpp"

namespace asmplan {

// The estimate behind maxRootSplits: the candidate splits of the whole
// product (flat) or of its largest level (with declared subassemblies or
// interchangeable parts), and the name of that level ("" for the product).
struct SplitEstimate {
  double splits = 0;
  std::string level;
  // The connected subassemblies of every level, estimated the same way: an
  // upper bound of the graph's nodes (geometry removes some).
  double nodes = 0;
};

struct BuildOptions {
  int maxArity = 2;  // 2: binary hyperarcs; K > 2 also allows k-connectors up to K children
  // Defaults sized for a 24 GiB machine: a hyperarc takes 16 bytes.
  std::uint64_t maxNodes = 20'000'000;
  std::uint64_t maxHyperarcs = 400'000'000;
  // Before anything is built, the number of candidate splits of the whole
  // product (connected subassemblies holding its first part) is estimated;
  // above this the build is refused at once: it would run for hours.
  double maxRootSplits = 1e8;
  // The memory the build may use, in bytes (nodes, hyperarcs and the
  // memoisation table, as counted by the builder); 0: no limit. Before the
  // build, the graph's nodes are estimated from the liaison graph (its
  // connected subassemblies, an upper bound): a product whose estimate
  // exceeds maxNodes or this budget is refused at once.
  double maxBytes = 0;
  // Subassemblies of at least this many parts (flat products with
  // geometry) are split by enumerating, per direction, the connected sets
  // that can leave the rest (closed under the blocking relation) rather
  // than every connected set: the same hyperarcs, far fewer candidates.
  int closureSplitsFrom = 2;
  // The subassembly the graph is built from (none: the whole product); a
  // declared subassembly's own graph, for instance.
  PartSet root;
  // false: a node that is one of the root level's declared subassemblies is
  // a leaf of the graph (not split), so that a level can be planned over its
  // units alone (cluster proposals: recoveryPlans from the units).
  bool expandRootUnits = true;
  // The threads that expand the nodes of a level at once (0: one, or the
  // ProductAnalysis's count when it builds). The graph is the same, byte for
  // byte, for any count. Each thread holds what it found (the hyperarcs, 16
  // bytes each, and the subassemblies first seen) until it is committed,
  // beside the budget below: about 4 MiB, or one node's when it has more.
  // A caller's SplitFeasibility predicate, declared subassemblies and
  // k-connectors are built on one thread.
  unsigned threads = 0;
  // Until the build has found this many nodes, it runs on one thread: the
  // threads would take longer to start than a small graph's levels (a
  // millisecond of the simple product's count).
  std::uint64_t threadsFromNodes = 1024;
  // Stability under gravity (null, or inactive: every connected
  // subassembly not declared unstable is stable).
  const Stability* stability = nullptr;
  // When it expires the build stops and reports what it had built.
  Deadline deadline;
  // Called now and then during long builds (at most every 1024 expanded
  // nodes) with the nodes expanded so far, the nodes found and the
  // hyperarcs made. Unset: no calls.
  std::function<void(std::uint64_t expanded, std::uint64_t found, std::uint64_t hyperarcs)> progress;
  // Called once the build has passed the up-front refusals, before it
  // starts, with the estimate they used (to say how long it may take).
  std::function<void(const SplitEstimate&)> started;
};

enum class BuildStatus {
  Complete,
  NotAssemblable,  // the whole product is not a connected, stable subassembly
  LimitReached,    // a limit (nodes, hyperarcs, memory, splits) hit or foreseen: no graph
  TimeLimit,       // the deadline expired: no graph, the sizes reached are in the result
};

// Which of the options' limits a LimitReached build met (None for other
// outcomes and for the limits no option sets, such as a subassembly beyond
// the enumerable): a caller names its own way of raising it.
enum class BuildLimit { None, Splits, Nodes, Hyperarcs, Memory };

struct BuildResult {
  AndOrGraph graph;
  BuildStatus status = BuildStatus::Complete;
  std::string message;  // why, when not Complete
  BuildLimit limit = BuildLimit::None;
  double splitsEstimated = 0;  // set when refused up front for maxRootSplits
  double nodesEstimated = 0;   // the estimate of the nodes, when refused up front for it
  double hyperarcsEstimated = 0;  // the estimate of the hyperarcs, when refused up front for it
  // How far the build got (when stopped by a limit or the deadline).
  std::uint64_t nodesFound = 0, nodesExpanded = 0, hyperarcsMade = 0;
};

// The estimate behind the up-front refusals, without building.
SplitEstimate estimateCandidateSplits(const Product& p);

// The graph of `p` under `feasibility`; weights from the default cost model.
// Directions in the result are those of `directions` (may be empty for
// products without geometry).
BuildResult buildAndOrGraph(const Product& p, const SplitFeasibility& feasibility, const DirectionSet& directions,
                            const BuildOptions& options = {});

// The graph of a product that cannot be taken apart at all (a build that
// ended NotAssemblable): its one node, the whole product, without hyperarcs.
// What `render` draws to show such a product.
AndOrGraph wholeProductGraph(const Product& p, const DirectionSet& directions);

}  // namespace asmplan
