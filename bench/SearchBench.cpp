// AO* against the exhaustive bottom-up programme: time and expanded nodes.
#include <benchmark/benchmark.h>

#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/model/Synthetic.hpp"

namespace {

using namespace asmplan;

// A synthetic family with the operations of a real product, so that
// weights differ and the heuristic is a bound, not the exact cost.
Product weighted(const std::string& spec) {
  Product p = syntheticProduct(spec);
  p.operations = {{"screw", 4, 4}, {"insert", 2, 2}, {"place", 1, 1}};
  for (std::size_t k = 0; k < p.liaisons.size(); ++k) p.liaisons[k].operation = static_cast<int>((k * 7) % 3);
  return p;
}

void run(benchmark::State& state, const Product& p, bool exhaustive) {
  ProductAnalysis a(p);
  const BuildResult r = a.buildGraph();
  PlanOptions o;
  if (exhaustive) o.k = 1;  // k-best runs the exhaustive programme
  Cost cost = 0;
  std::size_t expanded = 0;
  for (auto _ : state) {
    const PlanResult res = bestAssemblyPlans(r.graph, a.product(), o);
    cost = res.cost;
    expanded = res.expanded;
    benchmark::DoNotOptimize(res);
  }
  // (Counters set once: a counter is a map lookup by name, which the loop
  // would otherwise time along with the search.)
  state.counters["cost"] = static_cast<double>(cost);
  state.counters["expanded"] = static_cast<double>(expanded);
  state.counters["nodes"] = static_cast<double>(r.graph.nodeCount());
}

void BM_AoStar(benchmark::State& state, std::string spec) { run(state, weighted(spec), false); }
void BM_Exhaustive(benchmark::State& state, std::string spec) { run(state, weighted(spec), true); }

#define BOTH(name, spec)                                                                       \
  BENCHMARK_CAPTURE(BM_AoStar, name, std::string(spec))->Unit(benchmark::kMillisecond);        \
  BENCHMARK_CAPTURE(BM_Exhaustive, name, std::string(spec))->Unit(benchmark::kMillisecond)

BOTH(complete12, "complete:12");
BOTH(complete13, "complete:13");
BOTH(complete14, "complete:14");
BOTH(chain100, "chain:100");
BOTH(chain200, "chain:200");
BOTH(chain400, "chain:400");
BOTH(random16, "random:16:3:1");

void BM_SimpleProduct(benchmark::State& state, bool exhaustive) {
  run(state, loadProduct(ASMPLAN_SOURCE_DIR "/assets/products/simple"), exhaustive);
}
BENCHMARK_CAPTURE(BM_SimpleProduct, aostar, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SimpleProduct, exhaustive, true)->Unit(benchmark::kMicrosecond);

// The whole question from the product folder: load it, its blocking
// relation, its graph, the best plan (what bench/python_overhead.py times
// from Python beside it).
void BM_SimpleProductFromFolder(benchmark::State& state) {
  Cost cost = 0;
  for (auto _ : state) {
    ProductAnalysis a(loadProduct(ASMPLAN_SOURCE_DIR "/assets/products/simple"));
    const BuildResult r = a.buildGraph();
    cost = bestAssemblyPlans(r.graph, a.product(), PlanOptions{}).cost;
    benchmark::DoNotOptimize(cost);
  }
  state.counters["cost"] = static_cast<double>(cost);
}
BENCHMARK(BM_SimpleProductFromFolder)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
