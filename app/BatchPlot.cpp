#include "app/BatchPlot.hpp"

#include "core/batch/BatchResults.hpp"
#include "core/batch/BatchSummary.hpp"
#include "render/diagram/ScatterPlot.hpp"

namespace asmplan::app {

using nlohmann::ordered_json;
using render::ScatterPlot;

namespace {

// The series of a panel: ok, no plan, and the rest (failed, timed out, crashed).
std::vector<ScatterPlot::Series> seriesOf() {
  return {{"ok", ScatterPlot::Marker::Square, 0, {}},
          {"no plan", ScatterPlot::Marker::Triangle, 1, {}},
          {"failed, timed out or crashed", ScatterPlot::Marker::Cross, 2, {}}};
}

std::size_t seriesIndex(const std::string& status) {
  if (status == batch_status::kOk) return 0;
  if (status == batch_status::kNoPlan) return 1;
  return 2;
}

// A count of the record's "counts" (a number, or a big one as a string).
double countOf(const ordered_json& r, const char* key) {
  if (!r.contains("counts") || !r["counts"].is_object() || !r["counts"].contains(key)) return 0;
  const auto& v = r["counts"][key];
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) return std::strtod(v.get<std::string>().c_str(), nullptr);
  return 0;
}

}  // namespace

std::optional<render::Image> batchPlot(const std::vector<ordered_json>& latest, const std::string& title) {
  ScatterPlot::Panel time{"Time per product", "parts", "seconds, the whole pipeline (log scale)", true, seriesOf()};
  ScatterPlot::Panel size{"AND/OR graph", "parts", "nodes (log scale)", true, seriesOf()};
  std::size_t timed = 0, sized = 0;
  for (const auto& r : latest) {
    if (!r.contains("parts") || !r["parts"].is_number()) continue;
    const double parts = r["parts"].get<double>();
    const std::size_t s = seriesIndex(r.value("status", ""));
    const double seconds = r.value("total_seconds", 0.0);
    if (seconds > 0) {
      time.series[s].points.push_back({parts, seconds});
      ++timed;
    }
    if (const double nodes = countOf(r, "nodes"); nodes > 0) {
      size.series[s].points.push_back({parts, nodes});
      ++sized;
    }
  }
  if (timed == 0) return std::nullopt;
  ScatterPlot plot;
  plot.title = title;
  plot.subtitle = tallyText(batchTally(latest)) + " (the latest run of each)";
  plot.panels.push_back(std::move(time));
  if (sized > 0) plot.panels.push_back(std::move(size));
  return render::renderScatterPlot(plot, plot.panels.size() == 1 ? 720 : 1200, 560);
}

}  // namespace asmplan::app
