// A bar chart in the diagram's style (white background, the same title
// sizes, thin grey lines): a y axis with round ticks and light grid lines,
// one bar per category in the highlight colours, the category names under
// the bars and a label above each. Drawn headless by OSG.
#pragma once

#include <string>
#include <vector>

#include "render/gl/Image.hpp"

namespace asmplan::render {

struct BarChart {
  std::string title, subtitle, yLabel;
  std::vector<std::string> categories;  // one bar per category
  std::vector<double> values;
  std::vector<std::string> valueLabels;  // printed above each bar (e.g. "9.833"); empty: none
  double yMin = 0, yMax = 0;             // yMax 0: from the values (a round number above the largest)
};

// The chart in exactly width x height pixels (240x160 to 8192x8192), drawn
// at 1.5 pixels a point like the diagram (so its text has the diagram's
// sizes), supersampled by `antialias` (1 to 4). Throws std::invalid_argument
// for a chart without categories, sizes that do not match (values, and
// valueLabels unless it is empty), a value or bound that is not finite, a y
// range that is empty, a size out of range or too small for the bars;
// RenderError when the machine cannot render.
Image renderBarChart(const BarChart& c, int width, int height, int antialias = 2);

}  // namespace asmplan::render
