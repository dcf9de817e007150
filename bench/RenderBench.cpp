// The renderer: the simple product's diagram at 1920x1080 with thumbnails,
// a thumbnail alone, and larger graphs (drawn in full or summarised).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/support/JsonReader.hpp"
#include "core/mesh/MeshLoader.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/model/Synthetic.hpp"
#include "render/diagram/Diagram.hpp"
#include "render/picture/Thumbnails.hpp"
#include "bench/AplanProduct.hpp"

namespace {

using namespace asmplan;

render::DiagramOptions bestHighlighted(const AndOrGraph& g, const Product& p, int w, int h) {
  PlanOptions all;
  all.all = true;
  all.maxListed = 100;
  const PlanResult r = bestAssemblyPlans(g, p, all);
  render::DiagramOptions o;
  o.width = w;
  o.height = h;
  render::DiagramHighlight hl;
  hl.name = "best plans";
  for (const auto& plan : r.plans) hl.trees.push_back(plan.hyperarcs);
  o.highlights.push_back(hl);
  return o;
}

void BM_SimpleDiagram1080p(benchmark::State& state) {
  ProductAnalysis a(loadProduct(std::string(ASMPLAN_SOURCE_DIR) + "/assets/products/simple"));
  const BuildResult r = a.buildGraph();
  const auto o = bestHighlighted(r.graph, a.product(), 1920, 1080);
  for (auto _ : state) benchmark::DoNotOptimize(render::renderDiagramImage(a.product(), r.graph, o));
}
BENCHMARK(BM_SimpleDiagram1080p)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_Thumbnail256(benchmark::State& state) {
  const Product p = loadProduct(std::string(ASMPLAN_SOURCE_DIR) + "/assets/products/simple");
  render::ThumbnailRenderer t(p, 256);
  for (auto _ : state) benchmark::DoNotOptimize(t.render(p.allParts()));
}
BENCHMARK(BM_Thumbnail256)->Unit(benchmark::kMillisecond);

void BM_SyntheticDiagram(benchmark::State& state, std::string spec) {
  ProductAnalysis a(syntheticProduct(spec));
  const BuildResult r = a.buildGraph();
  const auto o = bestHighlighted(r.graph, a.product(), 0, 0);
  for (auto _ : state) benchmark::DoNotOptimize(render::renderDiagramImage(a.product(), r.graph, o));
  state.counters["nodes"] = static_cast<double>(r.graph.nodeCount());
  state.counters["hyperarcs"] = static_cast<double>(r.graph.hyperarcCount());
}
BENCHMARK_CAPTURE(BM_SyntheticDiagram, random8_in_full, std::string("random:8:2.2:7"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_SyntheticDiagram, random9_summarised, std::string("random:9:2.4:2"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_SyntheticDiagram, complete12_summarised, std::string("complete:12"))->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_AplanDiagram(benchmark::State& state, std::string folder) {
  const std::filesystem::path dir = std::filesystem::path(ASMPLAN_SOURCE_DIR) / "../shared/data/aplan" / folder;
  if (!std::filesystem::exists(dir / "manifest.json")) {
    state.SkipWithError(("no data at " + dir.string()).c_str());
    return;
  }
  ProductAnalysis a(bench::aplanProduct(dir));
  const BuildResult r = a.buildGraph();
  const auto o = bestHighlighted(r.graph, a.product(), 0, 0);
  for (auto _ : state) benchmark::DoNotOptimize(render::renderDiagramImage(a.product(), r.graph, o));
  state.counters["nodes"] = static_cast<double>(r.graph.nodeCount());
  state.counters["hyperarcs"] = static_cast<double>(r.graph.hyperarcCount());
}
BENCHMARK_CAPTURE(BM_AplanDiagram, pen_in_full, std::string("001_bourjault_pen_simple"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AplanDiagram, shear_mold_summarised, std::string("004_shear_mold"))->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
