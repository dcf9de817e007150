#include "render/diagram/BarChart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "render/diagram/ChartTicks.hpp"
#include "render/diagram/Diagram.hpp"
#include "render/picture/Picture.hpp"
#include "render/picture/PictureOsg.hpp"
#include "render/picture/Style.hpp"

namespace asmplan::render {

namespace {

// The diagrams' margin and colours (render/picture/Style.hpp); a chart's
// own text sizes.
using style::kGrey, style::kInk, style::kMargin, style::kNote, style::kWhite;
using style::kChartScale, style::kChartTick, style::kChartText, style::kChartGrid;
constexpr double kNameLine = 11;

// Words into lines of at most `width` points (a word longer than that gets
// a line of its own).
std::vector<std::string> wrapWords(const std::string& text, double width, double size) {
  std::vector<std::string> out;
  std::string cur, word;
  auto flush = [&] {
    if (word.empty()) return;
    if (!cur.empty() && textWidth(cur + " " + word, size) > width) {
      out.push_back(cur);
      cur.clear();
    }
    cur += (cur.empty() ? "" : " ") + word;
    word.clear();
  };
  for (char ch : text) {
    if (ch == ' ')
      flush();
    else
      word += ch;
  }
  flush();
  if (!cur.empty()) out.push_back(cur);
  return out;
}

Colour barColour(std::size_t i) {
  const auto& c = highlightColours()[i % highlightColours().size()];
  return {c.r, c.g, c.b, 255};
}

}  // namespace

Image renderBarChart(const BarChart& c, int width, int height, int antialias) {
  if (c.categories.empty()) throw std::invalid_argument("a bar chart needs at least one category");
  if (c.values.size() != c.categories.size())
    throw std::invalid_argument("a bar chart needs one value per category: " + std::to_string(c.values.size()) +
                                " values for " + std::to_string(c.categories.size()) + " categories");
  if (!c.valueLabels.empty() && c.valueLabels.size() != c.categories.size())
    throw std::invalid_argument(
        "a bar chart needs one value label per category (or none): " + std::to_string(c.valueLabels.size()) +
        " labels for " + std::to_string(c.categories.size()) + " categories");
  if (width < 240 || height < 160 || width > 8192 || height > 8192)
    throw std::invalid_argument("a bar chart is from 240x160 to 8192x8192 pixels, not " + std::to_string(width) + "x" +
                                std::to_string(height));
  for (double v : c.values)
    if (!std::isfinite(v)) throw std::invalid_argument("a bar chart's values must be finite numbers");
  if (!std::isfinite(c.yMin) || !std::isfinite(c.yMax))
    throw std::invalid_argument("a bar chart's y range must be finite");

  // The y range and its ticks.
  const double hi = *std::max_element(c.values.begin(), c.values.end());
  double yMax = c.yMax;
  if (yMax != 0 && !(yMax > c.yMin))
    throw std::invalid_argument("a bar chart's y range is empty: from " + fixedText(c.yMin, 3) + " to " + fixedText(yMax, 3));
  const double span = yMax != 0 ? yMax - c.yMin : hi > c.yMin ? hi - c.yMin : 1;
  const auto [step, decimals] = roundStep(span / 5);
  if (yMax == 0) yMax = c.yMin + std::max(1.0, std::ceil(span / step - 1e-9)) * step;
  std::vector<double> ticks;
  for (double t = std::ceil(c.yMin / step - 1e-9) * step; t <= yMax + step * 1e-9; t += step) ticks.push_back(t);

  Picture pic;
  pic.width = width / kChartScale;
  pic.height = height / kChartScale;
  const std::size_t n = c.categories.size();

  // The frame: title and subtitle on top, the y label over the axis, the
  // tick labels left of it, the category names under it.
  double top = pic.height - kMargin;
  if (!c.title.empty()) {
    pic.items.push_back(Picture::Text{kMargin, top - 12, c.title, 15, kInk, Picture::Align::Left, true});
    top -= 18;
  }
  if (!c.subtitle.empty()) {
    pic.items.push_back(Picture::Text{kMargin, top - 10, c.subtitle, kChartText, kNote, Picture::Align::Left, false});
    top -= 14;
  }
  top -= 12;  // room between the heading and the y label
  double tickW = 0;
  for (double t : ticks) tickW = std::max(tickW, textWidth(fixedText(t, decimals), kChartTick));
  const double left = kMargin + tickW + 8, right = pic.width - kMargin;
  if (!c.yLabel.empty()) {
    pic.items.push_back(
        Picture::Text{left - tickW - 8, top - kChartText, c.yLabel, kChartText, kNote, Picture::Align::Left, false});
    top -= kChartText + 6;
  }
  const double plotTop = top - 14;  // the value labels above the highest bars
  const double slot = (right - left) / static_cast<double>(n);
  std::vector<std::vector<std::string>> names;
  std::size_t nameLines = 1;
  for (const auto& cat : c.categories) {
    names.push_back(wrapWords(cat, slot - 8, kChartText));
    nameLines = std::max(nameLines, names.back().size());
  }
  const double bottom = kMargin + kNameLine * static_cast<double>(nameLines) + 4;
  if (plotTop - bottom < 40 || slot < 16)
    throw std::invalid_argument("a bar chart of " + std::to_string(n) + " bars does not fit in " +
                                std::to_string(width) + "x" + std::to_string(height) + " pixels");
  auto yAt = [&](double v) {
    return bottom + (std::clamp(v, c.yMin, yMax) - c.yMin) / (yMax - c.yMin) * (plotTop - bottom);
  };

  // Grid, ticks and axes.
  for (double t : ticks) {
    const double y = yAt(t);
    if (std::abs(t - c.yMin) > step * 1e-6) pic.items.push_back(Picture::Line{{{left, y}, {right, y}}, kChartGrid, 0.8});
    pic.items.push_back(Picture::Line{{{left - 3, y}, {left, y}}, kGrey, 1.0});
    pic.items.push_back(
        Picture::Text{left - 5, y - kChartTick * 0.35, fixedText(t, decimals), kChartTick, kInk, Picture::Align::Right, false});
  }

  // Bars, their labels and names.
  const double barW = std::min(slot * 0.56, 110.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double cx = left + slot * (static_cast<double>(i) + 0.5), y = yAt(c.values[i]);
    if (y > bottom) pic.items.push_back(Picture::Rect{cx - barW / 2, bottom, barW, y - bottom, barColour(i), kInk, 0});
    if (!c.valueLabels.empty()) {
      // On a white patch, which keeps the grid lines out of the text.
      const double w = textWidth(c.valueLabels[i], kChartText, true) + 4;
      pic.items.push_back(Picture::Rect{cx - w / 2, y + 2, w, kChartText + 3, kWhite, kInk, 0});
      pic.items.push_back(Picture::Text{cx, y + 5, c.valueLabels[i], kChartText, kInk, Picture::Align::Centre, true});
    }
    double ny = bottom - 4 - kChartText;
    for (const auto& l : names[i]) {
      pic.items.push_back(Picture::Text{cx, ny, l, kChartText, kInk, Picture::Align::Centre, false});
      ny -= kNameLine;
    }
  }
  pic.items.push_back(Picture::Line{{{left, plotTop}, {left, bottom}, {right, bottom}}, kGrey, 1.0});

  const int factor = std::clamp(std::min(antialias, 16384 / std::max(width, height)), 1, 4);
  Image img = rasterize(pic, kChartScale, factor);
  if (img.width != width || img.height != height)
    throw std::logic_error("the bar chart came out " + std::to_string(img.width) + "x" + std::to_string(img.height));
  return img;
}

}  // namespace asmplan::render
