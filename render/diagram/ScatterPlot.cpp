#include "render/diagram/ScatterPlot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/diagram/ChartTicks.hpp"
#include "render/diagram/Diagram.hpp"
#include "render/picture/Picture.hpp"
#include "render/picture/PictureOsg.hpp"
#include "render/picture/Style.hpp"

namespace asmplan::render {

namespace {

using style::kGrey, style::kInk, style::kMargin, style::kNote;
using style::kChartScale, style::kChartTick, style::kChartText, style::kChartGrid;
constexpr double kPanelGap = 34, kMark = 3.2;

Colour seriesColour(int i) {
  const auto& all = highlightColours();
  const auto& c = all[static_cast<std::size_t>(i) % all.size()];
  return {c.r, c.g, c.b, 255};
}

void mark(Picture& pic, ScatterPlot::Marker m, Colour c, double x, double y) {
  using M = ScatterPlot::Marker;
  const double r = kMark;
  switch (m) {
    case M::Square:
      pic.items.push_back(Picture::Rect{x - r, y - r, 2 * r, 2 * r, c, kInk, 0.6});
      break;
    case M::Triangle:
      pic.items.push_back(Picture::Line{{{x - r * 1.1, y - r * 0.8}, {x + r * 1.1, y - r * 0.8}, {x, y + r * 1.1},
                                         {x - r * 1.1, y - r * 0.8}},
                                        c, 1.4});
      break;
    case M::Cross:
      pic.items.push_back(Picture::Line{{{x - r, y - r}, {x + r, y + r}}, c, 1.6});
      pic.items.push_back(Picture::Line{{{x - r, y + r}, {x + r, y - r}}, c, 1.6});
      break;
  }
}

// An axis: where a value goes (0 to 1 along it) and its ticks.
struct Axis {
  double lo = 0, hi = 1;
  bool log = false;
  std::vector<double> ticks;
  std::vector<std::string> labels;
  double at(double v) const {
    return log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
  }
};

Axis axisOf(double lo, double hi, bool log) {
  Axis a;
  a.log = log;
  if (log) {
    a.ticks = decades(lo, hi);
    for (double t : a.ticks) a.labels.push_back(decadeText(t));
    a.lo = a.ticks.front();
    a.hi = a.ticks.back();
    return a;
  }
  if (lo >= 0 && lo <= hi * 0.5) lo = 0;  // from zero, unless that squeezes the points
  if (hi <= lo) hi = lo + 1;
  const auto [step, decimals] = roundStep((hi - lo) / 5);
  a.lo = std::floor(lo / step + 1e-9) * step;
  a.hi = std::max(a.lo + step, std::ceil(hi / step - 1e-9) * step);
  for (double t = a.lo; t <= a.hi + step * 1e-9; t += step) {
    a.ticks.push_back(t);
    a.labels.push_back(fixedText(t, decimals));
  }
  return a;
}

}  // namespace

Image renderScatterPlot(const ScatterPlot& p, int width, int height, int antialias) {
  if (p.panels.empty()) throw std::invalid_argument("a scatter plot needs at least one panel");
  if (width < 320 || height < 200 || width > 8192 || height > 8192)
    throw std::invalid_argument("a scatter plot is from 320x200 to 8192x8192 pixels, not " + std::to_string(width) +
                                "x" + std::to_string(height));
  Picture pic;
  pic.width = width / kChartScale;
  pic.height = height / kChartScale;

  // Heading, then the legend of the first panel's series on one line.
  double top = pic.height - kMargin;
  if (!p.title.empty()) {
    pic.items.push_back(Picture::Text{kMargin, top - 12, p.title, 15, kInk, Picture::Align::Left, true});
    top -= 18;
  }
  if (!p.subtitle.empty()) {
    pic.items.push_back(Picture::Text{kMargin, top - 10, p.subtitle, kChartText, kNote, Picture::Align::Left, false});
    top -= 14;
  }
  top -= 6;
  double lx = kMargin + kMark;
  for (const auto& s : p.panels.front().series) {
    mark(pic, s.marker, seriesColour(s.colour), lx, top - kChartText * 0.35 + 1);
    pic.items.push_back(Picture::Text{lx + kMark + 4, top - kChartText * 0.7, s.name, kChartText, kInk, Picture::Align::Left, false});
    lx += kMark * 2 + 4 + textWidth(s.name, kChartText) + 16;
  }
  top -= kChartText + 10;

  const double n = static_cast<double>(p.panels.size());
  const double panelW = (pic.width - 2 * kMargin - kPanelGap * (n - 1)) / n;
  // One x axis for every panel, so that they read side by side.
  double xlo = HUGE_VAL, xhi = -HUGE_VAL;
  std::vector<std::pair<double, double>> yRange;
  for (const auto& panel : p.panels) {
    double ylo = HUGE_VAL, yhi = -HUGE_VAL;
    for (const auto& s : panel.series)
      for (const auto& q : s.points) {
        if (!std::isfinite(q.x) || !std::isfinite(q.y))
          throw std::invalid_argument("a scatter plot's points must be finite numbers");
        if (panel.logY && q.y <= 0)
          throw std::invalid_argument("a logarithmic axis takes values above 0, not " + fixedText(q.y, 3));
        xlo = std::min(xlo, q.x), xhi = std::max(xhi, q.x), ylo = std::min(ylo, q.y), yhi = std::max(yhi, q.y);
      }
    if (ylo > yhi) throw std::invalid_argument("a scatter plot's panel \"" + panel.title + "\" has no points");
    yRange.emplace_back(ylo, yhi);
  }
  const Axis ax = axisOf(xlo, xhi, false);
  for (std::size_t k = 0; k < p.panels.size(); ++k) {
    const ScatterPlot::Panel& panel = p.panels[k];
    const Axis ay = axisOf(yRange[k].first, yRange[k].second, panel.logY);

    const double x0 = kMargin + static_cast<double>(k) * (panelW + kPanelGap);
    double ptop = top;
    if (!panel.title.empty()) {
      pic.items.push_back(Picture::Text{x0, ptop - 10, panel.title, 10.5, kInk, Picture::Align::Left, true});
      ptop -= 16;
    }
    double tickW = 0;
    for (const auto& l : ay.labels) tickW = std::max(tickW, textWidth(l, kChartTick));
    const double left = x0 + tickW + 8, right = x0 + panelW;
    if (!panel.yLabel.empty()) {
      pic.items.push_back(Picture::Text{x0, ptop - kChartText, panel.yLabel, kChartText, kNote, Picture::Align::Left, false});
      ptop -= kChartText + 8;
    }
    const double plotTop = ptop - 4, bottom = kMargin + kChartText + 6 + kChartTick + 6;
    if (plotTop - bottom < 40 || right - left < 60)
      throw std::invalid_argument("a scatter plot of " + std::to_string(p.panels.size()) + " panels does not fit in " +
                                  std::to_string(width) + "x" + std::to_string(height) + " pixels");
    auto X = [&](double v) { return left + ax.at(v) * (right - left); };
    auto Y = [&](double v) { return bottom + ay.at(v) * (plotTop - bottom); };

    for (std::size_t i = 0; i < ay.ticks.size(); ++i) {
      const double y = Y(ay.ticks[i]);
      if (i > 0) pic.items.push_back(Picture::Line{{{left, y}, {right, y}}, kChartGrid, 0.8});
      pic.items.push_back(Picture::Line{{{left - 3, y}, {left, y}}, kGrey, 1.0});
      pic.items.push_back(Picture::Text{left - 5, y - kChartTick * 0.35, ay.labels[i], kChartTick, kInk, Picture::Align::Right, false});
    }
    for (std::size_t i = 0; i < ax.ticks.size(); ++i) {
      const double x = X(ax.ticks[i]);
      pic.items.push_back(Picture::Line{{{x, bottom}, {x, bottom - 3}}, kGrey, 1.0});
      pic.items.push_back(Picture::Text{x, bottom - 5 - kChartTick, ax.labels[i], kChartTick, kInk, Picture::Align::Centre, false});
    }
    if (!panel.xLabel.empty())
      pic.items.push_back(Picture::Text{(left + right) / 2, kMargin - 4, panel.xLabel, kChartText, kNote,
                                        Picture::Align::Centre, false});
    for (const auto& s : panel.series)
      for (const auto& q : s.points) mark(pic, s.marker, seriesColour(s.colour), X(q.x), Y(q.y));
    pic.items.push_back(Picture::Line{{{left, plotTop}, {left, bottom}, {right, bottom}}, kGrey, 1.0});
  }

  const int factor = std::clamp(std::min(antialias, 16384 / std::max(width, height)), 1, 4);
  Image img = rasterize(pic, kChartScale, factor);
  if (img.width != width || img.height != height)
    throw std::logic_error("the scatter plot came out " + std::to_string(img.width) + "x" + std::to_string(img.height));
  return img;
}

}  // namespace asmplan::render
