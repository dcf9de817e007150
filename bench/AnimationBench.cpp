// Export of the simple product's best plan at 1280x720 and 30 fps, encode
// included: frames per second of wall time (target at least 30).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/search/PlanSearch.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductLoader.hpp"
#include "render/video/AnimationExport.hpp"

namespace {

using namespace asmplan;

void BM_ExportSimpleBest(benchmark::State& state, render::AnimationOutput kind, std::string ext) {
  ProductAnalysis a(loadProduct(std::string(ASMPLAN_SOURCE_DIR) + "/assets/products/simple"));
  const BuildResult r = a.buildGraph();
  const PlanResult best = bestAssemblyPlans(r.graph, a.product(), {});
  const Storyboard sb = assemblyStoryboard(r.graph, a.product(), best.plans[0]);
  render::AnimationOptions o;
  const auto out = std::filesystem::temp_directory_path() / ("asmplan-bench" + ext);
  int frames = 0;
  for (auto _ : state) {
    render::AnimationRenderer anim(a.product(), r.graph, sb, o);
    frames = render::exportAnimation(anim, out.string(), kind).frames;
  }
  std::filesystem::remove(out);
  state.counters["frames"] = frames;
  state.counters["fps"] = benchmark::Counter(frames * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_ExportSimpleBest, mp4_1280x720, render::AnimationOutput::Mp4, std::string(".mp4"))
    ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
