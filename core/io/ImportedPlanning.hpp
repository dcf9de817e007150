// From an imported product to its AND/OR graph, with no choice left to a
// person: the product is planned flat when the whole of it has few enough
// candidate splits (estimated from its liaison graph), and otherwise in the
// subassemblies and groups of identical parts that the cluster proposal
// finds (core/search/ClusterProposal), as `asmplan cluster --write` would
// declare them. The report's Table V takes this way for each real assembly.
#pragma once

#include <cstddef>
#include <memory>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductImport.hpp"

namespace asmplan {

struct ImportedPlanningOptions {
  double flatSplits = 1e5;  // planned flat with at most this many candidate splits
  unsigned threads = 1;     // for the blocking relation
  BuildOptions build;       // the limits of the graph's build
};

struct ImportedPlanning {
  std::size_t components = 1;  // of the contact graph: more than one, and nothing was planned
  bool clustered = false;      // planned in proposed clusters (else flat)
  std::size_t subassemblies = 0, groups = 0;  // the clusters declared
  // The product as planned (with the clusters), analysed: null when
  // nothing was planned.
  std::unique_ptr<ProductAnalysis> analysis;
  BuildResult built;  // its graph, or why there is none
};

ImportedPlanning planImported(const ImportedProduct& imported, const ImportedPlanningOptions& options = {});

}  // namespace asmplan
