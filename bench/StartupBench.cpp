// The asmplan process as a user meets it: start-up, the command, its output
// and exit, timed from outside (posix_spawn to waitpid), median of 10. Each
// case also counts the shared libraries the process loaded, modules included
// (the dynamic loader's own report, LD_DEBUG=files, taken once and untimed).
// Without the cache of blocking relations (ASMPLAN_CACHE=off), so that each
// run computes what it needs, except the cases named "cached": those read
// the relation from a cache a first, untimed run filled, as a second
// command on the same product does.
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

extern char** environ;

namespace {

// Runs asmplan with these arguments, output to /dev/null; its exit code.
int runAsmplan(const std::vector<std::string>& args, const std::vector<std::string>& extraEnv = {}) {
  std::vector<std::string> argv{ASMPLAN_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  env.insert(env.end(), extraEnv.begin(), extraEnv.end());
  std::vector<char*> cenv;
  for (auto& e : env) cenv.push_back(e.data());
  cenv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, cargv[0], &actions, nullptr, cargv.data(), cenv.data());
  posix_spawn_file_actions_destroy(&actions);
  if (failed) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The shared objects the dynamic loader mapped for this command line.
int loadedLibraries(const std::vector<std::string>& args, std::vector<std::string> env) {
  const auto base = std::filesystem::temp_directory_path() / ("asmplan-startup-" + std::to_string(getpid()));
  env.push_back("LD_DEBUG=files");
  env.push_back("LD_DEBUG_OUTPUT=" + base.string());
  runAsmplan(args, env);
  std::set<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(base.parent_path())) {
    if (e.path().filename().string().rfind(base.filename().string() + ".", 0) != 0) continue;
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      const auto at = line.find("file=");
      if (at == std::string::npos || line.find("generating link map") == std::string::npos) continue;
      files.insert(line.substr(at + 5, line.find(' ', at) - at - 5));
    }
    std::filesystem::remove(e.path());
  }
  return static_cast<int>(files.size());
}

void BM_ProcessIn(benchmark::State& state, const std::vector<std::string>& args, const std::string& cache) {
  const std::vector<std::string> env{"ASMPLAN_CACHE=" + cache};
  if (cache != "off" && runAsmplan(args, env) != 0) {
    state.SkipWithError("asmplan failed");
    return;
  }
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const int code = runAsmplan(args, env);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (code != 0) {
      state.SkipWithError("asmplan failed");
      return;
    }
  }
  state.counters["libraries"] = loadedLibraries(args, env);
}

void BM_Process(benchmark::State& state, const std::vector<std::string>& args) { BM_ProcessIn(state, args, "off"); }

// The same with a cache of its own, filled by a first run.
void BM_ProcessCached(benchmark::State& state, const std::vector<std::string>& args) {
  const auto cache = std::filesystem::temp_directory_path() / ("asmplan-startup-cache-" + std::to_string(getpid()));
  BM_ProcessIn(state, args, cache.string());
  std::filesystem::remove_all(cache);
}

const std::string kSimple = std::string(ASMPLAN_SOURCE_DIR) + "/assets/products/simple";

#define ASMPLAN_PROCESS(name, ...)                                                                 \
  BENCHMARK_CAPTURE(BM_Process, name, std::vector<std::string>{__VA_ARGS__})                       \
      ->UseManualTime()->Repetitions(10)->ReportAggregatesOnly(true)->Iterations(1)->Unit(benchmark::kMillisecond)

#define ASMPLAN_PROCESS_CACHED(name, ...)                                                          \
  BENCHMARK_CAPTURE(BM_ProcessCached, name, std::vector<std::string>{__VA_ARGS__})                 \
      ->UseManualTime()->Repetitions(10)->ReportAggregatesOnly(true)->Iterations(1)->Unit(benchmark::kMillisecond)

// A product whose meshes are STL files, which the planning module reads
// through the assimp module it opens on demand (app/AssimpOnDemand.cpp):
// the pen of ../shared/data, imported once into a temporary folder, untimed.
void BM_CountStlProduct(benchmark::State& state) {
  const auto source = std::filesystem::path(ASMPLAN_SOURCE_DIR) / "../shared/data/aplan/001_bourjault_pen_simple";
  const auto product = std::filesystem::temp_directory_path() / ("asmplan-startup-pen-" + std::to_string(getpid()));
  if (!std::filesystem::exists(source)) {
    state.SkipWithError("no ../shared/data beside the repository");
    return;
  }
  if (runAsmplan({"import", source.string(), "--out", product.string(), "--no-check", "--replace"}) != 0) {
    state.SkipWithError("the import of the pen failed");
    return;
  }
  BM_Process(state, {"count", product.string(), "--json"});
  std::filesystem::remove_all(product);
}
BENCHMARK(BM_CountStlProduct)
    ->Name("BM_Process/count_pen_stl_json")
    ->UseManualTime()->Repetitions(10)->ReportAggregatesOnly(true)->Iterations(1)->Unit(benchmark::kMillisecond);

ASMPLAN_PROCESS(help, "--help");
ASMPLAN_PROCESS(version, "--version");
ASMPLAN_PROCESS(count_simple_json, "count", kSimple, "--json");
ASMPLAN_PROCESS(plan_simple_json, "plan", kSimple, "--json");
ASMPLAN_PROCESS_CACHED(count_simple_json_cached, "count", kSimple, "--json");
ASMPLAN_PROCESS_CACHED(plan_simple_json_cached, "plan", kSimple, "--json");
ASMPLAN_PROCESS(blocking_simple, "blocking", kSimple);
ASMPLAN_PROCESS(count_complete16_json, "count", "--synthetic", "complete:16", "--json");
ASMPLAN_PROCESS(count_chain400_json, "count", "--synthetic", "chain:400", "--json");
ASMPLAN_PROCESS(render_help, "render", "--help");

}  // namespace

BENCHMARK_MAIN();
