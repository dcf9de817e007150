// The interactive viewer's frame time at 1280x720 without supersampling, as
// in a window: the sidebar's panels laid out, the 3D view orbiting under a
// mouse drag while the plan plays, the diagram beside it. For the simple
// product and for the largest assembly of ../shared/data (the centrifugal
// pump: 88 parts, 185k triangles). Target: at least 30 frames a second.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "bench/AplanProduct.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/animation/Storyboard.hpp"
#include "render/viewer/Viewer.hpp"

namespace {

using namespace asmplan;

void runFrames(benchmark::State& state, const Product& p, const AndOrGraph& g, const Storyboard& sb, bool split = true) {
  render::ViewerOptions o;
  o.antialias = 1;
  o.sidebar = true;
  o.split = split;
  render::Viewer viewer(p, g, o);
  render::ViewerContent c;
  c.storyboard = sb;
  viewer.setContent(c);
  viewer.setPlaying(true);
  render::ViewerInput in;
  in.mouseX = 500, in.mouseY = 300;
  viewer.update(in, 0);
  (void)viewer.render();  // the first frame compiles shaders and builds the font atlas
  in.buttons[0] = true;
  int frame = 0;
  for (auto _ : state) {
    in.mouseX = 500 + (frame % 200);  // an orbit drag across the 3D view
    viewer.update(in, 1.0 / 30);
    benchmark::DoNotOptimize(viewer.render());
    if (!viewer.playing()) viewer.setTime(0), viewer.setPlaying(true);
    ++frame;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  std::size_t triangles = 0;
  for (const auto& part : p.parts)
    if (part.mesh) triangles += part.mesh->triangles.size();
  state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_ViewerSimple(benchmark::State& state) {
  ProductAnalysis a(loadProduct(std::string(ASMPLAN_SOURCE_DIR) + "/assets/products/simple"));
  const BuildResult r = a.buildGraph();
  const PlanResult best = bestAssemblyPlans(r.graph, a.product(), {});
  runFrames(state, a.product(), r.graph, assemblyStoryboard(r.graph, a.product(), best.plans[0]));
}
BENCHMARK(BM_ViewerSimple)->Unit(benchmark::kMillisecond)->Iterations(150)->UseRealTime();

// The pump's graph cannot be built from a contact stand-in (88 parts); the
// viewer's cost is in drawing, so the parts are joined in a chain, in the
// data's order, into a graph of 3916 nodes (drawn summarised), and the
// meshes are the real ones.
void BM_ViewerLargestAssembly(benchmark::State& state, bool split) {
  const std::filesystem::path dir = std::filesystem::path(ASMPLAN_SOURCE_DIR) / "../shared/data/aplan/005_centrifugal_pump";
  if (!std::filesystem::exists(dir / "manifest.json")) {
    state.SkipWithError(("no data at " + dir.string()).c_str());
    return;
  }
  Product p = bench::aplanProduct(dir);
  p.liaisons.clear();
  for (int i = 0; i + 1 < p.partCount(); ++i) {
    Liaison l;
    l.a = i;
    l.b = i + 1;
    p.liaisons.push_back(l);
  }
  Product topology = p;  // the graph from the chain alone: no geometry, every split feasible
  for (auto& part : topology.parts) part.mesh.reset(), part.meshPath.clear();
  topology.hasGeometry = false;
  ProductAnalysis a(topology);
  const BuildResult r = a.buildGraph();
  const PlanResult best = bestAssemblyPlans(r.graph, a.product(), {});
  runFrames(state, p, r.graph, assemblyStoryboard(r.graph, p, best.plans[0]), split);
  state.counters["nodes"] = static_cast<double>(r.graph.nodeCount());
}
BENCHMARK_CAPTURE(BM_ViewerLargestAssembly, with_diagram, true)->Unit(benchmark::kMillisecond)->Iterations(60)->UseRealTime();
BENCHMARK_CAPTURE(BM_ViewerLargestAssembly, 3d_only, false)->Unit(benchmark::kMillisecond)->Iterations(60)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
