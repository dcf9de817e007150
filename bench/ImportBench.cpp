// Real products from ../shared/data/aplan: import (meshes read, contacts
// found and classified), the blocking relation over the planner's candidate
// directions, and the AND/OR graph where it can be built (or its refusal up
// front). Targets: the 88-part pump imported and its blocking computed in
// under 10 s; every product that can be planned, planned in under 30 s.
// BM_Pipeline: every product of ../shared/data (aplan/ and more/), the
// whole pipeline a user runs (import, cluster, plan with the clusters) in a
// child process of its own, so that its peak memory is its own. Targets:
// each in under 10 s and 2 GB.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/search/ClusterProposal.hpp"
#include "core/feasibility/DirectionalBlocking.hpp"
#include "core/feasibility/Directions.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/search/GreedyDisassembly.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductImport.hpp"

namespace {

using namespace asmplan;

std::filesystem::path folderOf(const std::string& name) {
  return std::filesystem::path(ASMPLAN_SOURCE_DIR) / "../shared/data/aplan" / name;
}

bool haveData(benchmark::State& state, const std::string& name) {
  if (std::filesystem::exists(folderOf(name) / "manifest.json")) return true;
  state.SkipWithError(("no data at " + folderOf(name).string()).c_str());
  return false;
}

void BM_Import(benchmark::State& state, std::string name) {
  if (!haveData(state, name)) return;
  std::size_t liaisons = 0;
  for (auto _ : state) liaisons = importProduct(folderOf(name).string(), {}).product.liaisons.size();
  state.counters["liaisons"] = static_cast<double>(liaisons);
}

void BM_Blocking(benchmark::State& state, std::string name) {
  if (!haveData(state, name)) return;
  const Product p = importProduct(folderOf(name).string(), {}).product;
  const DirectionSet dirs = candidateDirections(p);
  for (auto _ : state) benchmark::DoNotOptimize(DirectionalBlocking::compute(p, dirs));
  state.counters["directions"] = dirs.size();
  state.counters["parts"] = p.partCount();
}

// The greedy disassembly of the imported product (the blocking relation
// computed before the timing): what a refusal or the import's check adds.
void BM_Greedy(benchmark::State& state, std::string name) {
  if (!haveData(state, name)) return;
  const ProductAnalysis a(importProduct(folderOf(name).string(), {}).product);
  if (!a.inseparablePairs().empty()) {
    state.SkipWithError("pairs that can never be separated: nothing to take apart");
    return;
  }
  GreedyDisassembly g;
  for (auto _ : state) g = greedyDisassembly(a);
  state.counters["apart"] = g.outcome == GreedyDisassembly::Apart;
  state.counters["stuck_parts"] = static_cast<double>(g.stuck.count());
}

// The proposed clusters of the imported product (blocking included).
ClusterProposal proposal(const Product& p) {
  const ProductAnalysis a(p);
  return proposeClusters(a);
}

void BM_Cluster(benchmark::State& state, std::string name) {
  if (!haveData(state, name)) return;
  const Product p = importProduct(folderOf(name).string(), {}).product;
  ClusterProposal c;
  for (auto _ : state) c = proposal(p);
  state.counters["groups"] = static_cast<double>(c.interchangeable.size());
  state.counters["subassemblies"] = static_cast<double>(c.subassemblies.size());
}

// The graph and the best plan with the proposed clusters declared, from the
// imported product (blocking included).
void BM_PlanClustered(benchmark::State& state, std::string name) {
  if (!haveData(state, name)) return;
  Product p = importProduct(folderOf(name).string(), {}).product;
  const ClusterProposal c = proposal(p);
  for (const auto& s : c.subassemblies) p.subassemblies.push_back(s.set);
  for (const auto& g : c.interchangeable) p.interchangeable.push_back(g.set);
  BuildResult r;
  PlanResult best;
  for (auto _ : state) {
    ProductAnalysis a(p);
    r = a.buildGraph();
    if (r.status == BuildStatus::Complete) best = bestAssemblyPlans(r.graph, p, {});
  }
  state.counters["nodes"] = static_cast<double>(r.graph.nodeCount());
  state.counters["hyperarcs"] = static_cast<double>(r.graph.hyperarcCount());
  state.counters["planned"] = r.status == BuildStatus::Complete && best.status == PlanStatus::Solved ? 1 : 0;
  state.counters["cost"] = best.status == PlanStatus::Solved ? static_cast<double>(best.cost) : 0;
}

// The graph and the best plan, from the imported product (blocking included).
void BM_Plan(benchmark::State& state, std::string name) {
  if (!haveData(state, name)) return;
  const Product p = importProduct(folderOf(name).string(), {}).product;
  BuildResult r;
  for (auto _ : state) {
    ProductAnalysis a(p);
    r = a.buildGraph();
    if (r.status == BuildStatus::Complete) benchmark::DoNotOptimize(bestAssemblyPlans(r.graph, p, {}));
  }
  state.counters["nodes"] = static_cast<double>(r.graph.nodeCount());
  state.counters["hyperarcs"] = static_cast<double>(r.graph.hyperarcCount());
  state.counters["built"] = r.status == BuildStatus::Complete ? 1 : 0;
  state.counters["est_splits"] = r.splitsEstimated;
}

// The pipeline in a child: exit code 0 planned, 3 no plan; the cost
// through the pipe.
void BM_Pipeline(benchmark::State& state, std::string source) {
  double cost = 0, planned = 0, peakMb = 0;
  for (auto _ : state) {
    int fd[2];
    if (pipe(fd) != 0) {
      state.SkipWithError("no pipe");
      return;
    }
    const pid_t pid = fork();
    if (pid == 0) {
      close(fd[0]);
      long long c = -1;
      try {
        Product p = importProduct(source, {}).product;
        const ClusterProposal proposed = proposal(p);
        for (const auto& sub : proposed.subassemblies) p.subassemblies.push_back(sub.set);
        for (const auto& g : proposed.interchangeable) p.interchangeable.push_back(g.set);
        const BuildResult r = ProductAnalysis(p).buildGraph();
        if (r.status == BuildStatus::Complete)
          if (const PlanResult best = bestAssemblyPlans(r.graph, p, {}); best.status == PlanStatus::Solved) c = best.cost;
      } catch (const std::exception&) {
        c = -2;
      }
      const std::string text = std::to_string(c);
      if (write(fd[1], text.data(), text.size()) < 0) _exit(1);
      _exit(c >= 0 ? 0 : 3);
    }
    close(fd[1]);
    char buf[64] = {};
    const ssize_t n = read(fd[0], buf, sizeof buf - 1);
    close(fd[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    cost = n > 0 ? std::stod(std::string(buf, static_cast<std::size_t>(n))) : -3;
    planned = cost >= 0 ? 1 : 0;
    peakMb = static_cast<double>(usage.ru_maxrss) / 1024;
  }
  state.counters["planned"] = planned;
  state.counters["cost"] = cost;
  state.counters["peak_MB"] = peakMb;
}

// One BM_Pipeline per product found in ../shared/data.
[[maybe_unused]] const bool registered = [] {
  const auto root = std::filesystem::path(ASMPLAN_SOURCE_DIR) / "../shared/data";
  std::vector<std::filesystem::path> products;
  for (const char* set : {"aplan", "more"}) {
    if (!std::filesystem::exists(root / set)) continue;
    for (const auto& e : std::filesystem::directory_iterator(root / set))
      if (e.is_directory()) products.push_back(e.path());
  }
  std::sort(products.begin(), products.end());
  for (const auto& dir : products) {
    const auto source = std::filesystem::exists(dir / "manifest.json") ? dir : dir / "meshes";
    if (!std::filesystem::exists(source)) continue;
    benchmark::RegisterBenchmark(("BM_Pipeline/" + dir.filename().string()).c_str(), BM_Pipeline, source.string())
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
  }
  return true;
}();

#define PRODUCT(id, folder)                                                                                  \
  BENCHMARK_CAPTURE(BM_Import, id, std::string(folder))->Unit(benchmark::kMillisecond)->Iterations(1);       \
  BENCHMARK_CAPTURE(BM_Blocking, id, std::string(folder))->Unit(benchmark::kMillisecond)->Iterations(1);     \
  BENCHMARK_CAPTURE(BM_Greedy, id, std::string(folder))->Unit(benchmark::kMillisecond);                      \
  BENCHMARK_CAPTURE(BM_Cluster, id, std::string(folder))->Unit(benchmark::kMillisecond)->Iterations(1);      \
  BENCHMARK_CAPTURE(BM_PlanClustered, id, std::string(folder))->Unit(benchmark::kMillisecond)->Iterations(1);
PRODUCT(pen_simple, "001_bourjault_pen_simple")
PRODUCT(pen_complex, "002_bourjault_pen_complex")
PRODUCT(clutch, "003_multiplate_clutch")
PRODUCT(shear_mold, "004_shear_mold")
PRODUCT(centrifugal_pump, "005_centrifugal_pump")
PRODUCT(diaphragm_pump, "006_diaphragm_pump")
PRODUCT(toy_truck, "008_toy_truck")

BENCHMARK_CAPTURE(BM_Plan, pen_simple, std::string("001_bourjault_pen_simple"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Plan, pen_complex, std::string("002_bourjault_pen_complex"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Plan, shear_mold, std::string("004_shear_mold"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Plan, clutch_no_plan, std::string("003_multiplate_clutch"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Plan, diaphragm_pump_refused, std::string("006_diaphragm_pump"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Plan, toy_truck_refused, std::string("008_toy_truck"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Plan, centrifugal_pump_interlocked, std::string("005_centrifugal_pump"))->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
