// Graph generation and exact counting on the synthetic families.
#include <benchmark/benchmark.h>

#include "core/counting/Counts.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/model/Synthetic.hpp"

namespace {

using namespace asmplan;

void reportGraph(benchmark::State& state, const AndOrGraph& g) {
  state.counters["nodes"] = static_cast<double>(g.nodeCount());
  state.counters["hyperarcs"] = static_cast<double>(g.hyperarcCount());
  state.counters["bytes_per_hyperarc"] =
      g.hyperarcCount() ? static_cast<double>(g.memoryBytes()) / static_cast<double>(g.hyperarcCount()) : 0.0;
}

void BM_BuildComplete(benchmark::State& state) {
  ProductAnalysis a(syntheticProduct("complete:" + std::to_string(state.range(0))));
  for (auto _ : state) {
    BuildResult r = a.buildGraph();
    benchmark::DoNotOptimize(r.graph.hyperarcCount());
    state.PauseTiming();
    reportGraph(state, r.graph);
    r = BuildResult{};  // free outside the timing
    state.ResumeTiming();
  }
}
BENCHMARK(BM_BuildComplete)->DenseRange(12, 16)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_CountComplete(benchmark::State& state) {
  ProductAnalysis a(syntheticProduct("complete:" + std::to_string(state.range(0))));
  const BuildResult r = a.buildGraph();
  for (auto _ : state) benchmark::DoNotOptimize(countAll(r.graph));
  reportGraph(state, r.graph);
}
BENCHMARK(BM_CountComplete)->DenseRange(12, 16)->Unit(benchmark::kMillisecond)->Iterations(1);

// The states alone (partitions of the parts into nodes), the longest part of
// `asmplan count` on real products: one-word part sets up to 64 parts.
void BM_CountStates(benchmark::State& state, const std::string& spec) {
  ProductAnalysis a(syntheticProduct(spec));
  const BuildResult r = a.buildGraph();
  for (auto _ : state) benchmark::DoNotOptimize(countStates(r.graph));
  reportGraph(state, r.graph);
}
BENCHMARK_CAPTURE(BM_CountStates, complete16, std::string("complete:16"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CountStates, chain60, std::string("chain:60"))->Unit(benchmark::kMillisecond);

// The up-front refusal of a graph too large to build: complete:N has 2^N - 1
// nodes, within the limits up to N = 24, but about 3^N / 2 hyperarcs, over
// 400 million from N = 19. The cost is the hyperarc estimate's.
void BM_RefusedForItsHyperarcs(benchmark::State& state) {
  ProductAnalysis a(syntheticProduct("complete:" + std::to_string(state.range(0))));
  for (auto _ : state) {
    const BuildResult r = a.buildGraph();
    if (r.status != BuildStatus::LimitReached || r.hyperarcsEstimated == 0) state.SkipWithError("not refused up front");
    state.counters["hyperarcs_estimated"] = r.hyperarcsEstimated;
  }
}
BENCHMARK(BM_RefusedForItsHyperarcs)->Arg(20)->Arg(24)->Unit(benchmark::kMillisecond);

// Build and count together: the figure a user waits for.
void BM_BuildAndCount(benchmark::State& state, const std::string& spec) {
  ProductAnalysis a(syntheticProduct(spec));
  for (auto _ : state) {
    const BuildResult r = a.buildGraph();
    benchmark::DoNotOptimize(countAll(r.graph));
    reportGraph(state, r.graph);
  }
}
BENCHMARK_CAPTURE(BM_BuildAndCount, complete15, std::string("complete:15"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_BuildAndCount, chain50, std::string("chain:50"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildAndCount, chain100, std::string("chain:100"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildAndCount, chain200, std::string("chain:200"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_BuildAndCount, chain400, std::string("chain:400"))->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_BuildChain(benchmark::State& state) {
  ProductAnalysis a(syntheticProduct("chain:" + std::to_string(state.range(0))));
  for (auto _ : state) {
    const BuildResult r = a.buildGraph();
    benchmark::DoNotOptimize(r.graph.hyperarcCount());
    reportGraph(state, r.graph);
  }
}
BENCHMARK(BM_BuildChain)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);

void BM_CountChain(benchmark::State& state) {
  ProductAnalysis a(syntheticProduct("chain:" + std::to_string(state.range(0))));
  const BuildResult r = a.buildGraph();
  for (auto _ : state) benchmark::DoNotOptimize(countAll(r.graph));
}
BENCHMARK(BM_CountChain)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);

// The same counts with big integers throughout (the reference path).
void BM_CountChainBig(benchmark::State& state) {
  ProductAnalysis a(syntheticProduct("chain:" + std::to_string(state.range(0))));
  const BuildResult r = a.buildGraph();
  for (auto _ : state) {
    benchmark::DoNotOptimize(countTreesBig(r.graph));
    benchmark::DoNotOptimize(countSequencesBig(r.graph));
  }
}
BENCHMARK(BM_CountChainBig)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
