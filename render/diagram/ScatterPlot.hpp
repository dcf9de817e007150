// A scatter plot in the charts' style (render/diagram/BarChart): one or more
// panels side by side, each with its own axes (linear or logarithmic) and
// series of points, one marker shape and colour a series, and one legend of
// the series above them. Drawn headless by OSG.
#pragma once

#include <string>
#include <vector>

#include "render/gl/Image.hpp"

namespace asmplan::render {

struct ScatterPlot {
  enum class Marker { Square, Triangle, Cross };
  struct Point {
    double x, y;
  };
  struct Series {
    std::string name;  // in the legend (the first panel's series name it)
    Marker marker = Marker::Square;
    int colour = 0;  // index into highlightColours()
    std::vector<Point> points;
  };
  struct Panel {
    std::string title, xLabel, yLabel;
    bool logY = false;  // y on a logarithmic scale (its values must be above 0)
    std::vector<Series> series;
  };
  std::string title, subtitle;
  std::vector<Panel> panels;
};

// The plot in exactly width x height pixels (320x200 to 8192x8192), drawn at
// 1.5 pixels a point, supersampled by `antialias` (1 to 4). Throws
// std::invalid_argument for a plot without panels, a panel without points,
// a value that is not finite, a y at or below 0 on a logarithmic axis, or a
// size out of range or too small; RenderError when the machine cannot render.
Image renderScatterPlot(const ScatterPlot& p, int width, int height, int antialias = 2);

}  // namespace asmplan::render
