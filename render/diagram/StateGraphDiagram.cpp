#include "render/diagram/StateGraphDiagram.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "render/diagram/DiagramLayout.hpp"
#include "render/picture/Picture.hpp"
#include "render/picture/PictureOsg.hpp"
#include "render/gl/RenderError.hpp"
#include "render/diagram/StateGraphPicture.hpp"
#include "render/picture/Style.hpp"

namespace asmplan::render {

namespace {

// The diagrams' sizes and colours (render/picture/Style.hpp), and its own.
using namespace style;
constexpr double kPad = 6;
constexpr double kMaxTextW = 150, kMinTextW = 60, kIndent = 8, kArrowLen = 7, kArrowHalf = 2.9;
constexpr int kMaxLinesPerBlock = 3;
const Colour kArrow{105, 105, 105}, kTag{125, 125, 125};

// A block's part names joined by '+', broken after a '+' into lines of at
// most `width` points (continuation lines indented), at most
// kMaxLinesPerBlock lines, the last cut with an ellipsis when needed.
std::vector<std::string> blockLines(const std::vector<std::string>& names, double width) {
  auto fits = [&](const std::string& s, std::size_t line) {
    return textWidth(s, kLabel) <= width - (line > 0 ? kIndent : 0);
  };
  auto cut = [&](std::string s, std::size_t line) {
    while (!s.empty() && !fits(s + "\u2026", line)) {
      s.pop_back();
      while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();
    }
    return s + "\u2026";
  };
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string piece = names[i] + (i + 1 < names.size() ? "+" : "");
    if (!cur.empty() && !fits(cur + piece, out.size())) {
      out.push_back(cur);
      cur.clear();
    }
    cur += piece;
  }
  if (!cur.empty()) out.push_back(cur);
  for (std::size_t l = 0; l < out.size(); ++l)
    if (!fits(out[l], l)) out[l] = cut(out[l], l);
  if (out.size() > static_cast<std::size_t>(kMaxLinesPerBlock)) {
    out.resize(static_cast<std::size_t>(kMaxLinesPerBlock));
    out.back() = cut(out.back(), out.size() - 1);
  }
  return out;
}

std::vector<std::string> partNamesOf(const AndOrGraph& g, std::uint32_t node) {
  std::vector<std::string> v;
  g.nodeParts(node).forEach([&](int i) { v.push_back(g.partNames[static_cast<std::size_t>(i)]); });
  return v;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? "+" : "") + names[i];
  return s;
}

void validate(const AndOrGraph& g, const StateGraph& s) {
  if (s.configurations.empty()) throw RenderError("the graph of assembly states has no configuration to draw");
  if (s.configurations.size() > kMaxDrawnStates)
    throw RenderError("the graph of assembly states has " + std::to_string(s.configurations.size()) +
                      " configurations; at most " + std::to_string(kMaxDrawnStates) +
                      " are drawn (a larger picture is not readable)");
  for (const auto& c : s.configurations) {
    if (c.empty()) throw RenderError("a configuration of the state graph has no block");
    for (std::uint32_t b : c)
      if (b >= g.nodeCount())
        throw RenderError("the state graph names node " + std::to_string(b) + ", beyond the AND/OR graph's " +
                          std::to_string(g.nodeCount()) + " nodes");
  }
  for (const auto& e : s.edges) {
    if (e.from >= s.configurations.size() || e.to >= s.configurations.size())
      throw RenderError("an edge of the state graph joins a configuration that is not in it");
    if (e.hyperarc >= g.hyperarcCount())
      throw RenderError("an edge of the state graph names hyperarc " + std::to_string(e.hyperarc) +
                        ", beyond the AND/OR graph's " + std::to_string(g.hyperarcCount()) + " hyperarcs");
    if (s.configurations[e.to].size() >= s.configurations[e.from].size())
      throw RenderError("an edge of the state graph does not lower the number of blocks");
  }
}

// A filled arrowhead with its tip at `tip`, pointing along `dir` (unit),
// drawn as a fan of strokes from the tip to its base (the Picture has no
// filled polygons).
void arrowhead(Picture& pic, Point tip, Point dir, Colour colour) {
  const Point base{tip.x - dir.x * kArrowLen, tip.y - dir.y * kArrowLen}, n{-dir.y, dir.x};
  constexpr int kStrokes = 9;
  for (int k = 0; k < kStrokes; ++k) {
    const double t = -1 + 2.0 * k / (kStrokes - 1);
    const double shrink = kArrowHalf - 0.45;  // the strokes' round ends stay within the outline
    const Point b{base.x + dir.x * 0.45 + n.x * shrink * t, base.y + dir.y * 0.45 + n.y * shrink * t};
    pic.items.push_back(Picture::Line{{{tip.x - dir.x * 0.4, tip.y - dir.y * 0.4}, b}, colour, 0.9});
  }
}

double pixelScale(const Picture& pic) { return std::min({1.5, 8192 / pic.width, 8192 / pic.height}); }

}  // namespace

using Box = StateGraphPicture::Box;

StateGraphPicture paintStateGraph(const AndOrGraph& g, const StateGraph& s, const StateGraphDiagramOptions& o) {
  validate(g, s);
  StateGraphPicture out;
  const std::size_t n = s.configurations.size();

  // Layers: one per number of blocks, the fewest (the whole product) on top.
  std::set<std::size_t> counts;
  for (const auto& c : s.configurations) counts.insert(c.size());
  std::map<std::size_t, int> layerOfCount;
  for (std::size_t c : counts) layerOfCount.emplace(c, static_cast<int>(layerOfCount.size()));
  out.layers = static_cast<int>(layerOfCount.size());
  for (const auto& c : s.configurations) out.layerOf.push_back(layerOfCount[c.size()]);

  // One width for every box: the longest block name, within limits.
  double textW = kMinTextW;
  for (const auto& c : s.configurations)
    for (std::uint32_t b : c) textW = std::max(textW, textWidth(joined(partNamesOf(g, b)), kLabel));
  textW = std::min(textW, kMaxTextW);
  const auto fin = s.final(), init = s.initial();
  auto tag = [&](std::size_t i) -> std::string {
    if (init && *init == i) return "initial";
    if (fin && *fin == i) return "final";
    return "";
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::string heading = "s" + std::to_string(i), t = tag(i);
    const double w = textWidth(heading, kLabel, true) + (t.empty() ? 0 : 8 + textWidth(t, kLabel));
    textW = std::max(textW, std::min(w, kMaxTextW));
  }
  const double boxW = textW + 2 * kPad;

  // Each box's lines (a block after another starts flush left, its
  // continuation lines indented), and one height per layer.
  std::vector<std::vector<std::pair<std::string, bool>>> lines(n);  // text, continuation
  std::vector<std::size_t> layerLines(static_cast<std::size_t>(out.layers), 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t b : s.configurations[i]) {
      const auto ls = blockLines(partNamesOf(g, b), textW);
      for (std::size_t k = 0; k < ls.size(); ++k) lines[i].emplace_back(ls[k], k > 0);
    }
    auto& m = layerLines[static_cast<std::size_t>(out.layerOf[i])];
    m = std::max(m, lines[i].size());
  }
  auto boxH = [&](std::size_t i) {
    return 2 * kPad + kLine * static_cast<double>(1 + layerLines[static_cast<std::size_t>(out.layerOf[i])]) + 2;
  };

  // The layout: each edge a small label box between the two configurations
  // (a junction with one child, as the AND/OR diagram's hyperarcs), so that
  // dot keeps the labels apart from each other and from the boxes.
  LayoutInput in;
  for (std::size_t i = 0; i < n; ++i) in.cards.push_back({boxW, boxH(i), out.layerOf[i]});
  const auto labelText = [&](const StateGraph::Edge& e) { return "h" + std::to_string(e.hyperarc); };
  for (const auto& e : s.edges) {
    LayoutInput::Junction j;
    j.parent = static_cast<int>(e.to);
    j.children = {static_cast<int>(e.from)};
    j.width = textWidth(labelText(e), kArcLabel) + 8;
    j.height = kArcLabel + 6;
    in.junctions.push_back(j);
  }
  in.rankSeparation = 0.6;  // inches: room for the curves to climb between layers
  if (in.junctions.size() > 40) in.nodeSeparation = 0.12;
  const DiagramLayout lay = layoutDiagram(in);

  // Title on top, the layout, a legend line below.
  Picture& pic = out.picture;
  const std::string title = !o.title.empty() ? o.title
                                             : g.productName + ": graph of assembly states, " + std::to_string(n) +
                                                   " states, " + std::to_string(s.edges.size()) + " edges";
  const std::string subtitle =
      !o.subtitle.empty() ? o.subtitle
                          : "a box per configuration (its subassemblies); an edge per join, labelled with its hyperarc";
  std::string legend = "a join, towards the configuration it makes";
  if (init && fin) {
    const BigInt paths = s.countPaths();
    legend += ";  " + paths.str() + " path" + (paths == 1 ? "" : "s") + " from s" + std::to_string(*init) +
              " (single parts) to s" + std::to_string(*fin) + " (the whole product): the assembly sequences";
  }
  const double titleH = 46, legendH = 30, legendX = kMargin + 26;
  const double minW = std::max({textWidth(title, 15, true), textWidth(subtitle, 9), 26 + textWidth(legend, 9)});
  pic.width = std::max(lay.width, minW) + 2 * kMargin;
  pic.height = lay.height + 2 * kMargin + titleH + legendH;
  const Placement place{(pic.width - lay.width) / 2, kMargin + legendH};

  // Boxes first, so that no edge can hide under one.
  for (std::size_t i = 0; i < n; ++i) {
    const Point c = place.at(lay.card[i]);
    const double w = in.cards[i].width, h = in.cards[i].height, x0 = c.x - w / 2, y0 = c.y - h / 2;
    out.states.push_back({x0, y0, w, h});
    pic.items.push_back(Picture::Rect{x0, y0, w, h, kCardFill, kBorder, 1.0});
    double y = y0 + h - kPad - kLabel;
    pic.items.push_back(Picture::Text{x0 + kPad, y, "s" + std::to_string(i), kLabel, kInk, Picture::Align::Left, true});
    if (const std::string t = tag(i); !t.empty())
      pic.items.push_back(Picture::Text{x0 + w - kPad, y, t, kLabel, kTag, Picture::Align::Right, false});
    y -= 2;
    for (const auto& [text, continued] : lines[i]) {
      y -= kLine;
      pic.items.push_back(
          Picture::Text{x0 + kPad + (continued ? kIndent : 0), y, text, kLabel, kInk, Picture::Align::Left, false});
    }
  }

  // The labels, where dot put them.
  for (std::size_t k = 0; k < s.edges.size(); ++k) {
    const Point c = place.at(lay.junction[k]);
    const double w = in.junctions[k].width, h = in.junctions[k].height;
    out.labels.push_back({c.x - w / 2, c.y - h / 2, w, h});
  }

  // Edges: from the top of the configuration up to its label, then on to
  // the bottom of the configuration the join makes. Each piece is a curve
  // leaving and arriving vertically, its ends spread along the box's side in
  // the order of the labels; a piece that would cross a box or another
  // label keeps dot's spline, which goes around them.
  const auto ends = [&](bool top) {
    std::vector<std::vector<std::size_t>> byBox(n);  // edges by box, in label order
    for (std::size_t k = 0; k < s.edges.size(); ++k) byBox[top ? s.edges[k].from : s.edges[k].to].push_back(k);
    std::vector<double> x(s.edges.size());
    for (std::size_t i = 0; i < n; ++i) {
      auto& v = byBox[i];
      std::stable_sort(v.begin(), v.end(),
                       [&](std::size_t a, std::size_t b) { return out.labels[a].x < out.labels[b].x; });
      const double cx = out.states[i].x + out.states[i].w / 2;
      const double gap = v.size() > 1 ? std::min(24.0, (out.states[i].w - 20) / static_cast<double>(v.size() - 1)) : 0;
      for (std::size_t j = 0; j < v.size(); ++j)
        x[v[j]] = cx + (static_cast<double>(j) - (static_cast<double>(v.size()) - 1) / 2) * gap;
    }
    return x;
  };
  const std::vector<double> tailX = ends(true), headX = ends(false);
  const auto clear = [&](const std::vector<Point>& pts, std::size_t own) {
    for (const auto& q : pts) {
      for (const auto& b : out.states)
        if (q.x > b.x + 1.5 && q.x < b.x + b.w - 1.5 && q.y > b.y + 1.5 && q.y < b.y + b.h - 1.5) return false;
      for (std::size_t l = 0; l < out.labels.size(); ++l) {
        const auto& b = out.labels[l];
        if (l != own && q.x > b.x - 1 && q.x < b.x + b.w + 1 && q.y > b.y - 1 && q.y < b.y + b.h + 1) return false;
      }
    }
    return true;
  };
  const auto vertical = [](Point a, Point b) {
    const double d = (b.y - a.y) / 2;
    return flattenBezier({a, {a.x, a.y + d}, {b.x, b.y - d}, b}, 24);
  };
  for (std::size_t k = 0; k < s.edges.size(); ++k) {
    const auto& e = s.edges[k];
    const Box &from = out.states[e.from], &to = out.states[e.to], &label = out.labels[k];
    const Point tail{tailX[k], from.y + from.h}, head{headX[k], to.y};
    const Point labelBottom{label.x + label.w / 2, label.y}, labelTop{label.x + label.w / 2, label.y + label.h};
    std::vector<Point> lower, upper;
    if (tail.y < labelBottom.y) lower = vertical(tail, labelBottom);
    if (lower.empty() || !clear(lower, k)) {
      lower = place.curve(lay.down[k].empty() ? std::vector<Point>{} : lay.down[k][0]);
      std::reverse(lower.begin(), lower.end());
    }
    if (labelTop.y < head.y) upper = vertical(labelTop, head);
    if (upper.empty() || !clear(upper, k)) {
      upper = place.curve(lay.up[k]);
      std::reverse(upper.begin(), upper.end());
    }
    if (lower.size() >= 2) pic.items.push_back(Picture::Line{lower, kGrey, 1.0});
    if (upper.size() >= 2) {
      pic.items.push_back(Picture::Line{upper, kGrey, 1.0});
      const Point tip = upper.back();
      Point back = upper.front();
      for (std::size_t i = upper.size(); i-- > 0;)
        if (std::hypot(upper[i].x - tip.x, upper[i].y - tip.y) >= kArrowLen) {
          back = upper[i];
          break;
        }
      const double len = std::hypot(tip.x - back.x, tip.y - back.y);
      if (len > 0) arrowhead(pic, tip, {(tip.x - back.x) / len, (tip.y - back.y) / len}, kArrow);
    }
    std::vector<Point> curve = lower;
    curve.insert(curve.end(), upper.begin(), upper.end());
    out.edges.push_back(curve);
  }
  for (std::size_t k = 0; k < s.edges.size(); ++k) {
    const Box& b = out.labels[k];
    pic.items.push_back(Picture::Rect{b.x, b.y, b.w, b.h, kWhite, kBorder, 0.8});
    pic.items.push_back(Picture::Text{b.x + b.w / 2, b.y + b.h / 2 - kArcLabel / 2 + 1.2, labelText(s.edges[k]),
                                      kArcLabel, kInk, Picture::Align::Centre, false});
  }

  // Title, subtitle and the legend line.
  pic.items.push_back(Picture::Text{kMargin, pic.height - kMargin - 12, title, 15, kInk, Picture::Align::Left, true});
  pic.items.push_back(
      Picture::Text{kMargin, pic.height - kMargin - 28, subtitle, 9, kNote, Picture::Align::Left, false});
  const double ly = kMargin + 6;
  pic.items.push_back(Picture::Line{{{kMargin, ly + 3}, {kMargin + 20 - kArrowLen + 1, ly + 3}}, kGrey, 1.0});
  arrowhead(pic, {kMargin + 20, ly + 3}, {1, 0}, kArrow);
  pic.items.push_back(Picture::Text{legendX, ly, legend, 9, kInk, Picture::Align::Left, false});
  out.scale = pixelScale(pic);
  return out;
}

Image renderStateGraphImage(const AndOrGraph& g, const StateGraph& s, const StateGraphDiagramOptions& o) {
  const StateGraphPicture p = paintStateGraph(g, s, o);
  const double side = std::max(p.picture.width, p.picture.height) * p.scale;
  const int factor = std::clamp(std::min(o.antialias, static_cast<int>(16384 / std::max(side, 1.0))), 1, 4);
  return rasterize(p.picture, p.scale, factor);
}

}  // namespace asmplan::render
