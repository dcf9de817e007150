// Shared by graph and count: load the product, build its AND/OR graph and
// say, with exit code 3, when no plan exists.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "app/ProductArgument.hpp"
#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/counting/Counts.hpp"

namespace asmplan::app {

struct GraphSession {
  ProductArgument product;
  int maxArity = 2;
  BuildOptions limits;
  std::uint64_t memoryBytes = 0;  // --max-memory; 0: the default budget
  double timeLimit = 0;           // --time-limit in seconds; 0: none
  Deadline deadline;              // from the start of build(): for the searches after it too

  void addTo(CLI::App* sub);

  std::unique_ptr<ProductAnalysis> analysis;
  BuildResult built;
  // Loads and builds. Returns kOk, or an exit code after printing why
  // (the graph is not buildable at all).
  int build();
  // After counting: prints why no plan exists when the root has no tree;
  // returns kNoPlan then, kOk otherwise.
  int checkPlanExists(const GraphCounts& counts) const;
};

}  // namespace asmplan::app
