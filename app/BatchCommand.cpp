// asmplan batch LIST... --out DIR [--stages S] [--share K/N] [--timeout SECONDS]
//               [--max-memory BYTES] [--retry] [--list] [--no-summary]
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "app/BatchPipeline.hpp"
#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/NumberCheck.hpp"
#include "app/StopSignal.hpp"
#include "core/batch/BatchList.hpp"
#include "core/batch/BatchResults.hpp"
#include "core/batch/BatchSummary.hpp"
#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/support/AtomicFile.hpp"
#include "core/support/ByteSize.hpp"
#include "core/support/InputError.hpp"

namespace asmplan::app {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

struct BatchOptions {
  std::vector<std::string> lists, stages{"import", "cluster", "graph", "plan"};
  std::string out, share, maxMemory;
  double timeout = 0;
  bool retry = false, listOnly = false, noSummary = false, summaryOnly = false;
};

BatchStages stagesOf(const std::vector<std::string>& names) {
  const std::set<std::string> s(names.begin(), names.end());
  BatchStages st;
  st.import = s.count("import");
  st.cluster = s.count("cluster");
  st.graph = s.count("graph");
  st.plan = s.count("plan");
  st.render = s.count("render");
  st.animate = s.count("animate");
  return st;
}

// "K/N" with 1 <= K <= N.
std::pair<std::size_t, std::size_t> shareOf(const std::string& text) {
  const auto slash = text.find('/');
  std::size_t k = 0, n = 0;
  try {
    std::size_t used = 0;
    if (slash != std::string::npos) {
      k = std::stoul(text.substr(0, slash), &used);
      if (used != slash) k = 0;
      const std::string rest = text.substr(slash + 1);
      n = std::stoul(rest, &used);
      if (used != rest.size()) n = 0;
    }
  } catch (const std::exception&) {
    k = n = 0;
  }
  if (k < 1 || n < 1 || k > n)
    throw InputError("--share", text, "give K/N, the K-th of N shares of the list, with 1 <= K <= N (as 2/8)");
  return {k, n};
}

std::string oneLine(const ordered_json& r) {
  std::ostringstream o;
  o << r.value("product", "") << ": " << r.value("status", "");
  if (r.contains("parts") && r["parts"].is_number()) o << ", " << r["parts"].get<long long>() << " parts";
  if (r.value("clustered", false)) o << " (clustered)";
  if (r.contains("counts") && r["counts"].contains("nodes")) o << ", " << r["counts"]["nodes"].dump() << " nodes";
  if (r.contains("best_cost")) o << ", best cost " << r["best_cost"].dump();
  char secs[32];
  std::snprintf(secs, sizeof secs, "%.2f", r.value("total_seconds", 0.0));
  o << " (" << secs << " s, " << byteSizeText(r.value("peak_memory", 0.0)) << ")";
  if (r.contains("reason")) {
    std::string why = r["reason"].get<std::string>();
    if (const auto nl = why.find('\n'); nl != std::string::npos) why = why.substr(0, nl) + " ...";
    o << ": " << r.value("stage", "") << ": " << why;
  }
  return o.str();
}

}  // namespace

Command addBatchCommand(CLI::App& app, const FullModuleServices& full) {
  auto opts = std::make_shared<BatchOptions>();
  CLI::App* sub = app.add_subcommand(
      "batch", "run a pipeline over many products: one JSON line each in DIR/results.jsonl, resumable, and a summary");
  sub->add_option("LIST", opts->lists,
                  "a text file of product folders or mesh folders (one a line), a folder of them, or one of them")
      ->required();
  sub->add_option("-o,--out", opts->out, "the folder of results (created; a second run goes on where it stopped)");
  sub->add_option("--stages", opts->stages,
                  "the stages to run, in pipeline order, comma-separated: import, cluster, graph, plan, render, animate")
      ->delimiter(',')
      ->check(CLI::IsMember({"import", "cluster", "graph", "plan", "render", "animate"}))
      ->capture_default_str();
  sub->add_option("--share", opts->share,
                  "run only the K-th of N shares of the list: every N-th product from the K-th (one worker of N)")
      ->option_text("K/N");
  checkPositive(sub->add_option("--timeout", opts->timeout, "stop a product's pipeline after this many seconds"),
                "SECONDS");
  sub->add_option("--max-memory", opts->maxMemory, "the memory each product's AND/OR graph may take")
      ->transform(byteSizeOption())
      ->option_text("BYTES (as 8G or 512M; default each command's, 3/4 of the machine's)");
  sub->add_flag("--retry", opts->retry, "run again the products whose last run failed, timed out or crashed");
  sub->add_flag("--list", opts->listOnly, "print the products of the list (one path a line), run nothing");
  auto* noSummary = sub->add_flag("--no-summary", opts->noSummary, "do not write DIR/summary.md and DIR/summary.png");
  sub->add_flag("--summary-only", opts->summaryOnly,
                "run nothing: write the summary of the records so far (after the workers of a parallel run)")
      ->excludes(noSummary);
  return {sub,
          [opts, writePlot = full.writeBatchPlot]() -> int {
            const BatchList list = readBatchList(opts->lists);
            std::vector<BatchEntry> entries = list.entries;
            if (!opts->share.empty()) {
              const auto [k, n] = shareOf(opts->share);
              entries = batchShare(entries, k, n);
            }
            if (!list.ignored.empty()) {
              std::cerr << "asmplan: batch: left out " << list.ignored.size()
                        << (list.ignored.size() == 1 ? " folder that holds" : " folders that hold") << " no product:";
              for (const auto& f : list.ignored) std::cerr << " " << f.string();
              std::cerr << "\n";
            }
            if (opts->listOnly) {
              for (const auto& e : entries) std::cout << e.listed.string() << "\n";
              return kOk;
            }
            if (opts->out.empty()) throw InputError("--out", "", "give the folder of results: --out DIR");
            BatchSettings settings;
            settings.out = opts->out;
            settings.stages = stagesOf(opts->stages);
            settings.timeoutSeconds = opts->timeout;
            settings.maxMemory = opts->maxMemory;
            settings.maxSplits = BuildOptions{}.maxRootSplits;
            if (!settings.stages.import)
              for (const auto& e : entries)
                if (e.kind == BatchEntry::Kind::Meshes)
                  throw InputError(e.listed.string(), "",
                                   "is meshes, and the pipeline has no import stage to make a product of them "
                                   "(add import to --stages)");
            std::error_code ec;
            if (fs::exists(settings.out, ec) && !fs::is_directory(settings.out, ec))
              throw InputError(opts->out, "", "is a file: --out is the folder of results");
            fs::create_directories(settings.out, ec);
            if (ec) throw InputError(opts->out, "", "cannot be created: " + ec.message());
            const fs::path results = settings.out / "results.jsonl";
            withBatchResultsLocked(results, [] {});  // a record file that cannot be written says so before any run

            // What earlier runs finished is not run again.
            std::set<std::string> finished;
            for (const auto& r : latestBatchResults(readBatchResults(results))) {
              const std::string status = r.value("status", "");
              if (!opts->retry || status == batch_status::kOk || status == batch_status::kNoPlan)
                finished.insert(r["product"].get<std::string>());
            }
            std::vector<const BatchEntry*> todo;
            for (const auto& e : entries)
              if (!finished.count(e.name)) todo.push_back(&e);
            if (todo.size() < entries.size())
              std::cout << "batch: " << entries.size() - todo.size() << " of " << entries.size()
                        << " products are done in " << results.string()
                        << (opts->retry ? "" : " (--retry runs again those that failed)") << "\n";
            if (opts->summaryOnly) {
              if (!todo.empty())
                std::cout << "batch: " << todo.size() << " of " << entries.size()
                          << " products have no record yet (--summary-only runs none)\n";
              todo.clear();
            }

            catchStopSignals();  // Ctrl-C ends the product in flight, which is not recorded
            std::size_t i = 0;
            for (const BatchEntry* e : todo) {
              const auto record = runBatchProduct(*e, settings);
              if (!record) {
                std::cerr << "asmplan: batch: stopped after " << i << " of " << todo.size() << " products, recorded in " << results.string()
                          << "; the same command goes on from there\n";
                return 128 + stopSignal();
              }
              appendBatchResult(results, *record);
              std::cout << "[" << ++i << "/" << todo.size() << "] " << oneLine(*record) << std::endl;
            }

            if (opts->noSummary) return kOk;
            std::vector<ordered_json> latest;
            bool plotted = false;
            fs::path named = fs::absolute(settings.out).lexically_normal();
            if (!named.has_filename()) named = named.parent_path();
            const std::string title = "asmplan batch: " + named.filename().string();
            withBatchResultsLocked(results, [&] {
              latest = latestBatchResults(readBatchResults(results));
              writeFileAtomically((settings.out / "summary.md").string(),
                                  [&](std::ostream& o) { o << batchSummaryMarkdown(latest, title); });
              plotted = writePlot(latest, title, (settings.out / "summary.png").string());
            });
            std::cout << "wrote " << (settings.out / "summary.md").string()
                      << (plotted ? " and " + (settings.out / "summary.png").string() : "") << ": "
                      << tallyText(batchTally(latest)) << "\n";
            return kOk;
          },
          [opts, drawn = bool(full.writeBatchPlot)] { return !opts->noSummary && !opts->listOnly && !drawn; }};
}

}  // namespace asmplan::app
