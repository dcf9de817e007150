#include "core/io/ImportedPlanning.hpp"

#include "core/search/ClusterProposal.hpp"

namespace asmplan {

ImportedPlanning planImported(const ImportedProduct& imported, const ImportedPlanningOptions& options) {
  ImportedPlanning out;
  out.components = imported.components.size();
  if (out.components > 1) return out;
  auto flat = std::make_unique<ProductAnalysis>(imported.product, options.threads);
  if (estimateCandidateSplits(imported.product).splits <= options.flatSplits) {
    out.analysis = std::move(flat);
  } else {
    const ClusterProposal c = proposeClusters(*flat);
    Product clustered = imported.product;
    for (const auto& s : c.subassemblies) clustered.subassemblies.push_back(s.set);
    for (const auto& s : c.interchangeable) clustered.interchangeable.push_back(s.set);
    out.clustered = true;
    out.subassemblies = c.subassemblies.size();
    out.groups = c.interchangeable.size();
    // The same meshes and liaisons: the flat product's sweeps serve.
    out.analysis = std::make_unique<ProductAnalysis>(std::move(clustered), *flat);
  }
  out.built = out.analysis->buildGraph(options.build);
  return out;
}

}  // namespace asmplan
