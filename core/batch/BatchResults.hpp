// The record file of a batch, DIR/results.jsonl: one JSON object a line,
// one line a product run (docs/batch.md lists the fields). Lines are only
// ever appended, each whole under a lock of the file, so that several
// workers (GNU parallel, a Slurm job array) share one file, and a run that
// was stopped keeps what it finished.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace asmplan {

// A record's "status": every chosen stage ran; the product has no assembly
// plan (the input is fine); a stage refused the input; the product ran out
// of its --timeout; a stage stopped on a bug or a signal.
namespace batch_status {
inline constexpr const char* kOk = "ok";
inline constexpr const char* kNoPlan = "no-plan";
inline constexpr const char* kFailed = "failed";
inline constexpr const char* kTimeout = "timeout";
inline constexpr const char* kCrashed = "crashed";
}  // namespace batch_status

// Every record, in the order written. A line that is not a JSON object
// with a "product" (the torn end of a write cut off) is skipped. A missing
// file has none.
std::vector<nlohmann::ordered_json> readBatchResults(const std::filesystem::path& file);

// The latest record of each product, in the order products first appear.
std::vector<nlohmann::ordered_json> latestBatchResults(const std::vector<nlohmann::ordered_json>& records);

// Appends `record` as one line, holding an exclusive lock (flock) of the
// file meanwhile; if the file ends inside a line, that line is ended first.
// Throws InputError when the file cannot be written.
void appendBatchResult(const std::filesystem::path& file, const nlohmann::ordered_json& record);

// Runs `f` holding the exclusive lock of `file` (created if missing), for a
// reader that must not see a line half-written, such as the summary.
void withBatchResultsLocked(const std::filesystem::path& file, const std::function<void()>& f);

}  // namespace asmplan
