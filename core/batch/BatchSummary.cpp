#include "core/batch/BatchSummary.hpp"

#include <cstdio>
#include <sstream>

#include "core/batch/BatchResults.hpp"
#include "core/support/ByteSize.hpp"

namespace asmplan {

using nlohmann::ordered_json;

namespace {

std::string text(const ordered_json& r, const char* key) {
  if (!r.contains(key)) return "";
  const auto& v = r[key];
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v.get<double>());
    return buf;
  }
  return v.dump();
}

std::string count(const ordered_json& r, const char* key) {
  return r.contains("counts") && r["counts"].is_object() ? text(r["counts"], key) : "";
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.2f" : "%.1f", s);
  return buf;
}

// A reason in one table cell: its first line, cut at 120 characters, the
// cell separator escaped.
std::string cell(std::string s) {
  if (const auto nl = s.find('\n'); nl != std::string::npos) s = s.substr(0, nl);
  if (s.size() > 120) {
    std::size_t cut = 117;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    s = s.substr(0, cut) + "...";
  }
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

BatchTally batchTally(const std::vector<ordered_json>& latest) {
  namespace st = batch_status;
  BatchTally t;
  for (const auto& r : latest) {
    ++t.products;
    const std::string s = text(r, "status");
    if (s == st::kOk) ++t.ok;
    else if (s == st::kNoPlan) ++t.noPlan;
    else if (s == st::kTimeout) ++t.timeout;
    else if (s == st::kCrashed) ++t.crashed;
    else ++t.failed;
    if (r.contains("total_seconds") && r["total_seconds"].is_number()) t.seconds += r["total_seconds"].get<double>();
  }
  return t;
}

std::string tallyText(const BatchTally& t) {
  std::string s = std::to_string(t.products) + (t.products == 1 ? " product" : " products");
  std::string parts;
  auto add = [&](std::size_t n, const char* what) {
    if (n > 0) parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  };
  add(t.ok, "ok");
  add(t.noPlan, "no plan");
  add(t.failed, "failed");
  add(t.timeout, "timed out");
  add(t.crashed, "crashed");
  return parts.empty() ? s : s + ": " + parts;
}

std::string batchSummaryMarkdown(const std::vector<ordered_json>& latest, const std::string& title) {
  const BatchTally t = batchTally(latest);
  std::ostringstream md;
  md << "# " << title << "\n\n"
     << tallyText(t) << "; " << seconds(t.seconds) << " s of product runs in all. "
     << "Every run is a line of results.jsonl; this table shows the latest of each product.\n\n"
     << "| product | parts | status | nodes | hyperarcs | best cost | seconds | peak memory | reason |\n"
     << "|---|--:|---|--:|--:|--:|--:|--:|---|\n";
  for (const auto& r : latest) {
    const std::string stage = text(r, "stage"), reason = text(r, "reason");
    const std::string why = reason.empty() ? "" : (stage.empty() ? "" : stage + ": ") + reason;
    md << "| " << cell(text(r, "product")) << " | " << text(r, "parts") << (r.value("clustered", false) ? " (clustered)" : "")
       << " | " << text(r, "status") << " | " << count(r, "nodes") << " | " << count(r, "hyperarcs") << " | "
       << text(r, "best_cost") << " | "
       << (r.contains("total_seconds") && r["total_seconds"].is_number() ? seconds(r["total_seconds"].get<double>()) : "")
       << " | "
       << (r.contains("peak_memory") && r["peak_memory"].is_number() ? byteSizeText(r["peak_memory"].get<double>()) : "")
       << " | " << cell(why) << " |\n";
  }
  return md.str();
}

}  // namespace asmplan
