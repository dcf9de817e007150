#include "app/BatchPipeline.hpp"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include "app/ChildProcess.hpp"
#include "app/StopSignal.hpp"
#include "core/batch/BatchResults.hpp"
#include "core/support/InputError.hpp"
#include "core/support/TemporaryOutput.hpp"

namespace asmplan::app {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void appendText(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::app | std::ios::binary) << text;
}

// What a failed command said: from its last "asmplan: " message to the end,
// without that prefix (the lines before are progress and warnings).
std::string messageOf(const std::string& err) {
  std::size_t at = std::string::npos;
  for (std::size_t p = 0; p < err.size();) {
    if (err.compare(p, 9, "asmplan: ") == 0) at = p;
    const auto nl = err.find('\n', p);
    if (nl == std::string::npos) break;
    p = nl + 1;
  }
  std::string m = at == std::string::npos ? err : err.substr(at + 9);
  while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
  if (m.size() > 4000) m = m.substr(0, 4000) + "...";
  return m;
}

std::string secondsText(double s) {
  std::ostringstream o;
  o << s;
  return o.str();
}

// The parts and liaisons of a product.json, when it reads as JSON.
void addSizes(const fs::path& product, ordered_json& record) {
  std::ifstream in(product / "product.json");
  const ordered_json j = ordered_json::parse(in, nullptr, false, true);
  if (!j.is_object()) return;
  if (j.contains("parts") && j["parts"].is_array()) record["parts"] = j["parts"].size();
  if (j.contains("liaisons") && j["liaisons"].is_array()) record["liaisons"] = j["liaisons"].size();
}

// A copy of the folder at `to` (replacing one there), made beside it and
// renamed into place.
void copyFolder(const fs::path& from, const fs::path& to) {
  const fs::path staging = to.parent_path() / ("." + to.filename().string() + ".copy-" + std::to_string(::getpid()));
  TemporaryOutput temporary(staging);
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  fs::remove_all(staging, ec);
  fs::copy(from, staging, fs::copy_options::recursive, ec);
  if (ec) throw InputError(to.string(), "", "cannot be written: " + ec.message());
  temporary.commit([&] {
    fs::remove_all(to, ec);
    fs::rename(staging, to, ec);
  });
  if (ec) throw InputError(to.string(), "", "cannot be written: " + ec.message());
}

// The run of one product: its stages in order, what they cost, and where
// it stopped.
class ProductRun {
 public:
  ProductRun(const BatchEntry& e, const BatchSettings& s)
      : settings_(s),
        binary_(asmplanBinary()),
        scratch_(s.out / (".batch-" + std::to_string(::getpid()))),
        scratchGuard_(scratch_),
        start_(std::chrono::steady_clock::now()) {
    fs::create_directories(s.out / "logs");
    fs::create_directories(scratch_);
    log_ = s.out / "logs" / (e.name + ".log");
    std::ofstream(log_, std::ios::trunc);
    record_["product"] = e.name;
    record_["source"] = e.listed.string();
    record_["kind"] = e.kind == BatchEntry::Kind::Product ? "product" : "meshes";
    record_["status"] = batch_status::kOk;
  }
  // Runs the stage's command; false when the product stops here (recorded).
  bool run(const char* stage, const std::vector<std::string>& args, const fs::path& out = {}) {
    std::string line = "$ asmplan";
    for (const auto& a : args) line += " " + a;
    appendText(log_, line + "\n");
    const fs::path stdoutFile = out.empty() ? scratch_ / (std::string(stage) + ".out") : out;
    const fs::path stderrFile = scratch_ / (std::string(stage) + ".err");
    std::error_code ec;
    fs::remove(stderrFile, ec);
    double left = 0;
    if (settings_.timeoutSeconds > 0) left = std::max(0.001, settings_.timeoutSeconds - elapsed());
    const ChildOutcome o = runChild(binary_, args, stdoutFile, stderrFile, left);
    const std::string err = readText(stderrFile);
    appendText(log_, err);
    output_ = readText(stdoutFile);
    auto& times = record_["seconds"];
    times[stage] = times.contains(stage) ? times[stage].get<double>() + o.seconds : o.seconds;
    peak_ = std::max(peak_, o.peakBytes);
    if (o.stopped || stopRequested()) {
      stopped_ = true;
      return false;
    }
    if (o.exitCode == 0) return true;
    namespace st = batch_status;
    record_["stage"] = stage;
    if (o.timedOut) {
      record_["status"] = st::kTimeout;
      record_["reason"] = "the product ran out of its --timeout of " + secondsText(settings_.timeoutSeconds) + " s";
    } else if (o.signal != 0) {
      record_["status"] = st::kCrashed;
      record_["reason"] = std::string("the command was ended by signal ") + std::to_string(o.signal) + " (" +
                          ::strsignal(o.signal) + ")" + (o.signal == SIGKILL ? ", as by the out-of-memory killer" : "");
    } else {
      record_["status"] = o.exitCode == 3 ? st::kNoPlan : o.exitCode == 2 ? st::kFailed : st::kCrashed;
      std::string why = messageOf(err);
      if (why.empty()) why = "the command exited with code " + std::to_string(o.exitCode);
      record_["reason"] = why;
    }
    return false;
  }

  const std::string& output() const { return output_; }
  ordered_json& record() { return record_; }
  bool stopped() const { return stopped_; }
  const fs::path& scratch() const { return scratch_; }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  ordered_json finish() {
    record_["total_seconds"] = elapsed();
    record_["peak_memory"] = peak_;
    record_["outputs"] = outputs_;
    return record_;
  }
  void output(const char* what, const fs::path& file) {
    outputs_[what] = file.lexically_relative(settings_.out).generic_string();
  }

 private:
  const BatchSettings& settings_;
  fs::path binary_, scratch_;
  TemporaryOutput scratchGuard_;  // removed when the run ends, or at a forced exit
  fs::path log_;
  std::chrono::steady_clock::time_point start_;
  ordered_json record_, outputs_ = ordered_json::object();
  std::string output_;
  std::uint64_t peak_ = 0;
  bool stopped_ = false;
};

std::vector<std::string> withMemory(std::vector<std::string> args, const BatchSettings& s) {
  if (!s.maxMemory.empty()) args.insert(args.end(), {"--max-memory", s.maxMemory});
  return args;
}

// Moves a finished output from the scratch folder into place.
void publish(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  fs::rename(from, to, ec);
  if (ec) throw InputError(to.string(), "", "cannot be written: " + ec.message());
}

}  // namespace

std::optional<ordered_json> runBatchProduct(const BatchEntry& entry, const BatchSettings& s) {
  ProductRun run(entry, s);
  const BatchStages& st = s.stages;
  const fs::path copy = s.out / "products" / entry.name;
  fs::path work = entry.source;
  run.record()["parts"] = nullptr;  // keeps the field order of docs/batch.md; filled below
  run.record()["liaisons"] = nullptr;
  run.output("log", s.out / "logs" / (entry.name + ".log"));
  auto done = [&]() -> std::optional<ordered_json> {
    if (run.stopped()) return std::nullopt;
    if (run.record()["parts"].is_null()) addSizes(work, run.record());
    return run.finish();
  };

  if (entry.kind == BatchEntry::Kind::Meshes) {
    if (!run.run("import", {"import", entry.source.string(), "--out", copy.string(), "--replace", "--no-check"}))
      return done();
    work = copy;
    run.output("product", copy);
  }
  addSizes(work, run.record());

  if (st.cluster) {
    if (!run.run("cluster", {"cluster", work.string(), "--json"})) return done();
    const ordered_json proposal = ordered_json::parse(run.output(), nullptr, false);
    const bool proposes = proposal.is_object() && ((proposal.contains("subassemblies") && !proposal["subassemblies"].empty()) ||
                                                   (proposal.contains("interchangeable") && !proposal["interchangeable"].empty()));
    const bool tooLarge = proposal.is_object() && proposal.contains("splits_estimated_flat") &&
                          proposal["splits_estimated_flat"].is_number() &&
                          proposal["splits_estimated_flat"].get<double>() > s.maxSplits;
    if (proposes && tooLarge) {
      if (work != copy) {
        copyFolder(work, copy);
        work = copy;
        run.output("product", copy);
      }
      if (!run.run("cluster", {"cluster", work.string(), "--write"})) return done();
      run.record()["clustered"] = true;
    } else {
      run.record()["clustered"] = false;
    }
  }

  if (st.graph) {
    const bool ok = run.run("graph", withMemory({"count", work.string(), "--json"}, s));
    const ordered_json counts = ordered_json::parse(run.output(), nullptr, false);
    if (counts.is_object()) run.record()["counts"] = counts;
    if (!ok) return done();
  }

  if (st.plan) {
    const fs::path staged = run.scratch() / "plan.json";
    if (!run.run("plan", withMemory({"plan", work.string(), "--json"}, s), staged)) return done();
    const ordered_json plan = ordered_json::parse(run.output(), nullptr, false);
    if (plan.is_object() && plan.contains("cost")) run.record()["best_cost"] = plan["cost"];
    const fs::path file = s.out / "plans" / (entry.name + ".json");
    publish(staged, file);
    run.output("plan", file);
  }

  if (st.render) {
    const fs::path file = s.out / "diagrams" / (entry.name + ".png");
    if (!run.run("render", withMemory({"render", work.string(), "--highlight", "best", "--out", file.string()}, s)))
      return done();
    run.output("diagram", file);
  }

  if (st.animate) {
    const fs::path file = s.out / "animations" / (entry.name + ".mp4");
    if (!run.run("animate", withMemory({"animate", work.string(), "--out", file.string()}, s))) return done();
    run.output("animation", file);
  }
  return done();
}

}  // namespace asmplan::app
