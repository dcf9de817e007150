// The plot of a batch's summary (DIR/summary.png): each product's time, and
// the size of its AND/OR graph, against its number of parts, marked by how
// it ended. Drawn by `asmplan batch`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/gl/Image.hpp"

namespace asmplan::app {

// `latest`: the latest record of each product (core/batch/BatchResults).
// nullopt when no record has both a number of parts and a time.
std::optional<render::Image> batchPlot(const std::vector<nlohmann::ordered_json>& latest, const std::string& title);

}  // namespace asmplan::app
