// The throughput of asmplan batch on the real assemblies of ../shared/data
// (aplan/ and more/, from their meshes: import, cluster when needed, graph,
// plan), timed from outside as a user meets it: one worker (the batch
// alone, its commands on every core), and two workers of one core each
// (ASMPLAN_THREADS=1), sharing the list either by --share 1/2 and 2/2 (as two
// Slurm array tasks) or one product a job through GNU parallel -j2 (as
// docs/batch.md shows). A fresh folder of results each time, no cache of
// blocking relations (ASMPLAN_CACHE=off). Skipped without ../shared/data.
//
//   build/bin/asmplan_bench_batch --benchmark_min_time=1x
#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(ASMPLAN_SOURCE_DIR).parent_path() / "shared" / "data";

std::size_t recordLines(const fs::path& out) {
  std::ifstream in(out / "results.jsonl");
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

enum class Workers { One, TwoShares, TwoParallel };

void BM_BatchSharedData(benchmark::State& state, Workers workers) {
  if (!fs::exists(kData)) return state.SkipWithError("../shared/data is absent");
  if (workers == Workers::TwoParallel && shell("command -v parallel > /dev/null") != 0)
    return state.SkipWithError("GNU parallel is not installed");
  const std::string bin = ASMPLAN_BINARY;
  const std::string lists = (kData / "aplan").string() + " " + (kData / "more").string();
  const fs::path out = fs::temp_directory_path() / ("asmplan-bench-batch-" + std::to_string(getpid()));
  std::size_t products = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
    const std::string env = "ASMPLAN_CACHE=off ";
    const std::string batch = bin + " batch " + lists + " --out " + out.string() + " --no-summary";
    std::string cmd;
    switch (workers) {
      case Workers::One:
        cmd = env + batch;
        break;
      case Workers::TwoShares:
        cmd = "(" + env + "ASMPLAN_THREADS=1 " + batch + " --share 1/2 & " + env + "ASMPLAN_THREADS=1 " + batch +
              " --share 2/2 & wait)";
        break;
      case Workers::TwoParallel:
        cmd = bin + " batch " + lists + " --list | " + env + "ASMPLAN_THREADS=1 parallel -j2 " + bin +
              " batch {} --out " + out.string() + " --no-summary";
        break;
    }
    if (shell(cmd + " > /dev/null 2>&1") != 0) return state.SkipWithError("the batch failed");
    products = recordLines(out);
  }
  fs::remove_all(out);
  state.counters["products"] = static_cast<double>(products);
  state.counters["products_per_s"] =
      benchmark::Counter(static_cast<double>(products) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_BatchSharedData, one_worker, Workers::One)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_BatchSharedData, two_workers_shares, Workers::TwoShares)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_BatchSharedData, two_workers_gnu_parallel, Workers::TwoParallel)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
