// The ticks of the charts' axes (render/diagram/BarChart, ScatterPlot): round
// steps of a linear axis, powers of ten of a logarithmic one, and their
// labels.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace asmplan::render {

// A round step near `raw` (> 0): 1, 2, 2.5 or 5 times a power of ten, and
// the decimals its multiples need.
std::pair<double, int> roundStep(double raw);

// v with `decimals` decimals ("-0" is "0").
std::string fixedText(double v, int decimals);

// The powers of ten from the one at or below lo to the one at or above hi
// (lo, hi > 0), at least two.
std::vector<double> decades(double lo, double hi);

// A power of ten as a label: "0.01", "1", "100", "10k", "1M", "1e12".
std::string decadeText(double v);

}  // namespace asmplan::render
