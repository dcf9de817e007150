// Opportunistic scheduling: all 8! = 40320 arrival orders of 8-part
// products, for each plan representation, exact and online.
#include <benchmark/benchmark.h>

#include "core/scheduling/ArrivalOrders.hpp"
#include "core/scheduling/FixedSequence.hpp"
#include "core/scheduling/MateCompletion.hpp"
#include "core/scheduling/OnlinePolicy.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/scheduling/PrecedenceDiagram.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/model/Synthetic.hpp"
#include "core/scheduling/Workstation.hpp"

namespace {

using namespace asmplan;

enum class Kind { Fixed, Precedence, AndOr };

void run(benchmark::State& state, const std::string& spec, Kind kind, bool online) {
  ProductAnalysis a(syntheticProduct(spec));
  const BuildResult r = a.buildGraph();
  const AndOrGraph& g = r.graph;
  const PlanResult best = bestAssemblyPlans(g, a.product(), {});
  const JoinIndex joins(g);
  const FixedSequenceRule fixed(sequenceOfPlan(best.plans[0]));
  const PrecedenceRule precedence(g, a.product(), diagramOfTree(g, a.product(), best.plans[0]));
  const AndOrRule andor;
  const MateRule& rule = kind == Kind::Fixed ? static_cast<const MateRule&>(fixed)
                         : kind == Kind::Precedence ? static_cast<const MateRule&>(precedence)
                                                    : static_cast<const MateRule&>(andor);
  const auto orders = allOrders(g.partCount());
  for (auto _ : state) {
    long long sum = 0;
    std::size_t states = 0;
    if (online) {
      MateCompletion completion(joins, rule, 2, 50000000);
      for (const auto& o : orders) sum += onlineActions(joins, rule, completion, 2, o).value_or(0);
    } else {
      Workstation ws(joins, rule, 2, 50000000);
      for (const auto& o : orders) sum += ws.leastActions(o).value_or(0);
      states = ws.statesEvaluated();
    }
    state.counters["average"] = static_cast<double>(sum) / static_cast<double>(orders.size());
    state.counters["states"] = static_cast<double>(states);
  }
  state.counters["orders"] = static_cast<double>(orders.size());
}

#define ALL(name, spec)                                                                                        \
  BENCHMARK_CAPTURE(run, name##_fixed, std::string(spec), Kind::Fixed, false)->Unit(benchmark::kMillisecond);   \
  BENCHMARK_CAPTURE(run, name##_precedence, std::string(spec), Kind::Precedence, false)                        \
      ->Unit(benchmark::kMillisecond);                                                                         \
  BENCHMARK_CAPTURE(run, name##_andor, std::string(spec), Kind::AndOr, false)->Unit(benchmark::kMillisecond);   \
  BENCHMARK_CAPTURE(run, name##_andor_online, std::string(spec), Kind::AndOr, true)->Unit(benchmark::kMillisecond)

ALL(chain8, "chain:8");
ALL(star8, "star:8");
ALL(random8, "random:8:2.6:1");
ALL(complete8, "complete:8");

}  // namespace

BENCHMARK_MAIN();
