#include "render/diagram/Diagram.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "render/diagram/DiagramLayout.hpp"
#include "render/diagram/DiagramPainter.hpp"
#include "render/picture/Picture.hpp"
#include "render/picture/PictureOsg.hpp"
#include "render/picture/PictureSvg.hpp"
#include "render/gl/RenderError.hpp"
#include "render/picture/Thumbnails.hpp"
#include "render/picture/Style.hpp"

namespace asmplan::render {

const std::vector<HighlightColour>& highlightColours() {
  static const std::vector<HighlightColour> c{{230, 120, 0, "orange"},  {0, 110, 220, "blue"},
                                              {0, 160, 80, "green"},    {170, 40, 170, "purple"},
                                              {200, 30, 40, "red"},     {0, 150, 160, "teal"}};
  return c;
}

namespace {

using namespace style;
constexpr double kThumb = 84, kCardW = 112;
// A card's part names wrap over up to this many lines (the card grows),
// the last cut with an ellipsis only beyond them.
constexpr int kNameLines = 5;

Colour colourOf(std::size_t highlight, std::uint8_t alpha = 255) {
  const auto& c = highlightColours()[highlight % highlightColours().size()];
  return {c.r, c.g, c.b, alpha};
}

// Lines of at most `width` points: names joined by '+', broken after a '+';
// at most `lines` lines, the last one cut with an ellipsis when needed.
std::vector<std::string> wrapNames(const std::vector<std::string>& names, double width, int lines) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string piece = names[i] + (i + 1 < names.size() ? "+" : "");
    if (!cur.empty() && textWidth(cur + piece, kLabel) > width) {
      out.push_back(cur);
      cur.clear();
    }
    cur += piece;
  }
  if (!cur.empty()) out.push_back(cur);
  auto cut = [&](std::string s) {
    while (!s.empty() && textWidth(s + "\u2026", kLabel) > width) {
      s.pop_back();
      while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();
    }
    return s + "\u2026";
  };
  for (auto& l : out)
    if (textWidth(l, kLabel) > width) l = cut(l);
  if (static_cast<int>(out.size()) > lines) {
    out.resize(static_cast<std::size_t>(lines));
    out.back() = cut(out.back());
  }
  return out;
}

struct Card {
  std::uint32_t node;  // or a layer summary when summary >= 0
  int summaryLayer = -1;
  std::string heading;
  std::vector<std::string> lines;
  int layer = 0;
};


std::vector<std::string> nodeNames(const AndOrGraph& g, std::uint32_t n) {
  std::vector<std::string> v;
  g.nodeParts(n).forEach([&](int i) { v.push_back(g.partNames[static_cast<std::size_t>(i)]); });
  return v;
}

double pixelScale(const Picture& pic, const DiagramOptions& o) {
  if (o.width > 0 || o.height > 0)
    return std::min(o.width > 0 ? o.width / pic.width : 1e9, o.height > 0 ? o.height / pic.height : 1e9);
  // 1.5 pixels a point, less when that would pass 8192 pixels on a side.
  return std::min({1.5, 8192 / pic.width, 8192 / pic.height});
}

}  // namespace

struct DiagramPainter::Caches {
  std::map<std::string, DiagramLayout> layouts;  // by the DOT source
  std::map<std::tuple<std::uint32_t, int, std::uint8_t, std::uint8_t, std::uint8_t, bool>, Image> thumbnails;
  std::optional<ThumbnailRenderer> thumbs;
  int thumbPx = 0;
};

DiagramPainter::DiagramPainter(const Product& p, const AndOrGraph& g) : p_(p), g_(g), caches_(std::make_unique<Caches>()) {}
DiagramPainter::~DiagramPainter() = default;

DiagramPicture DiagramPainter::paint(const DiagramOptions& options) {
  const Product& p = p_;
  const AndOrGraph& g = g_;
  DiagramOptions o = options;
  const bool treeMode = !o.tree.empty();
  if (!p.hasGeometry) o.thumbnails = false;
  // Which hyperarcs and nodes are drawn.
  std::set<std::uint32_t> arcs, nodes;
  bool summary = false;
  if (treeMode) {
    arcs.insert(o.tree.begin(), o.tree.end());
  } else if ((g.nodeCount() <= kMaxDrawnNodes && g.hyperarcCount() <= kMaxDrawnHyperarcs) ||
             (o.full && g.nodeCount() <= kMaxFullNodes && g.hyperarcCount() <= kMaxFullHyperarcs)) {
    for (std::uint32_t h = 0; h < g.hyperarcCount(); ++h) arcs.insert(h);
  } else {
    summary = true;
    for (auto& hl : o.highlights) {
      if (hl.trees.size() > 1) {
        hl.name += ", the first tree shown";
        hl.trees.resize(1);
      }
      for (const auto& t : hl.trees) arcs.insert(t.begin(), t.end());
    }
  }
  nodes.insert(0);
  for (std::uint32_t h : arcs) {
    nodes.insert(g.arcParent(h));
    for (std::uint32_t c : g.arcChildren(h)) nodes.insert(c);
  }
  for (const auto& hl : o.highlights)
    for (std::uint32_t m : hl.marked) nodes.insert(m);
  if (!treeMode && !summary)
    for (std::uint32_t n = 0; n < g.nodeCount(); ++n) nodes.insert(n);

  // Layers: one per subassembly size present, the largest on top.
  std::set<int, std::greater<>> sizes;
  for (std::uint32_t n = 0; n < g.nodeCount(); ++n) sizes.insert(g.nodeSize(n));
  std::map<int, int> layerOf;
  for (int s : sizes) layerOf.emplace(s, static_cast<int>(layerOf.size()));

  const double cardH = o.thumbnails ? 6 + kThumb + 4 + kLine + 2 * kLine + 6 : 6 + 3 * kLine + 6;
  std::vector<Card> cards;
  std::map<std::uint32_t, int> cardOf;
  for (std::uint32_t n : nodes) {
    Card c;
    c.node = n;
    c.layer = layerOf[g.nodeSize(n)];
    c.heading = "n" + std::to_string(n) + (g.nodeDof(n) > 0 ? "  dof " + std::to_string(g.nodeDof(n)) : "");
    c.lines = wrapNames(nodeNames(g, n), kCardW - 8, kNameLines);
    cardOf[n] = static_cast<int>(cards.size());
    cards.push_back(c);
  }
  if (summary) {
    std::map<int, std::size_t> perSize;
    for (std::uint32_t n = 0; n < g.nodeCount(); ++n) ++perSize[g.nodeSize(n)];
    for (const auto& [size, count] : perSize) {
      Card c;
      c.node = 0;
      c.summaryLayer = layerOf[size];
      c.layer = layerOf[size];
      c.heading = "size " + std::to_string(size);
      c.lines = {std::to_string(count) + " node" + (count == 1 ? "" : "s")};
      cards.push_back(c);
    }
  }

  DiagramPicture b;
  LayoutInput& in = b.input;
  for (const auto& c : cards)
    in.cards.push_back({kCardW,
                        c.summaryLayer >= 0 ? 6 + 3 * kLine + 6
                                            : cardH + kLine * static_cast<double>(std::max<int>(0, static_cast<int>(c.lines.size()) - 2)),
                        treeMode ? -1 : c.layer});
  std::vector<std::uint32_t> arcList(arcs.begin(), arcs.end());
  const auto costText = [&](std::uint32_t h) { return "h" + std::to_string(h) + ": " + std::to_string(g.arcWeight(h)); };
  std::set<std::uint32_t> highlightedArcs;
  for (const auto& hl : o.highlights)
    for (const auto& tree : hl.trees) highlightedArcs.insert(tree.begin(), tree.end());
  for (std::uint32_t h : arcList) {
    in.highlighted.push_back(highlightedArcs.count(h) > 0);
    LayoutInput::Junction j;
    j.parent = cardOf[g.arcParent(h)];
    for (std::uint32_t c : g.arcChildren(h)) j.children.push_back(cardOf[c]);
    j.width = textWidth(costText(h), kArcLabel) + 8;
    j.height = kArcLabel + 6;
    in.junctions.push_back(j);
  }
  // Long edges pass through one dot rank per layer, each pass as wide as the
  // node separation: with many hyperarcs a small separation keeps the
  // diagram from growing wide (cards and junction boxes still never overlap).
  // With few, taller gaps between the ranks give the curves room to climb,
  // so that no edge runs along the top of a card on its way to another.
  if (in.junctions.size() > 40)
    in.nodeSeparation = 0.05;
  else
    in.rankSeparation = 0.6;
  std::string key = dotSource(in);
  for (bool lit : in.highlighted) key += lit ? '1' : '0';
  auto found = caches_->layouts.find(key);
  if (found == caches_->layouts.end()) {
    if (caches_->layouts.size() > 64) caches_->layouts.clear();
    found = caches_->layouts.emplace(key, layoutDiagram(in)).first;
  }
  const DiagramLayout& lay = found->second;

  // The picture: title on top, the layout, the legend below.
  Picture& pic = b.picture;
  std::vector<std::string> legend;
  for (std::size_t k = 0; k < o.highlights.size(); ++k)
    legend.push_back(o.highlights[k].name +
                     (o.highlights[k].marked.empty() || o.highlights[k].trees.empty() ? "" : "; its blocks tinted"));
  const double titleH = 46, legendH = legend.empty() ? 18 : 14 + 16.0 * static_cast<double>(legend.size());
  std::string title = o.title;
  if (title.empty()) {
    title = p.name + ": AND/OR graph, " + std::to_string(g.nodeCount()) + " nodes, " +
            std::to_string(g.hyperarcCount()) + " hyperarcs";
    if (treeMode) title = p.name + ": " + (o.treeName.empty() ? "one plan" : o.treeName);
  }
  std::string subtitle = treeMode ? std::to_string(arcs.size()) + " hyperarcs of " + std::to_string(g.hyperarcCount())
                                  : "layers by subassembly size; each hyperarc labelled id: weight";
  if (summary)
    subtitle = "summarised (more than " + std::to_string(kMaxDrawnNodes) + " nodes or " +
               std::to_string(kMaxDrawnHyperarcs) + " hyperarcs; --full draws it all): a card per layer, the first tree of "
               "each highlight in full";
  const double minW = std::max(textWidth(title, 15, true), textWidth(subtitle, 9)) + 2 * kMargin;
  double legendW = 0;
  for (const auto& l : legend) legendW = std::max(legendW, textWidth(l, 9) + 30);
  pic.width = std::max({lay.width + 2 * kMargin, minW, legendW + 2 * kMargin});
  pic.height = lay.height + 2 * kMargin + titleH + legendH;
  const Placement place{(pic.width - lay.width) / 2, kMargin + legendH};

  // Which highlights each hyperarc and node belongs to.
  std::map<std::uint32_t, std::vector<std::size_t>> arcHl, nodeHl, markHl;
  for (std::size_t k = 0; k < o.highlights.size(); ++k) {
    std::set<std::uint32_t> inHighlight;
    for (const auto& t : o.highlights[k].trees) inHighlight.insert(t.begin(), t.end());
    for (std::uint32_t h : inHighlight) {
      arcHl[h].push_back(k);
      nodeHl[g.arcParent(h)].push_back(k);
      for (std::uint32_t c : g.arcChildren(h)) nodeHl[c].push_back(k);
    }
    for (std::uint32_t m : o.highlights[k].marked) markHl[m].push_back(k);
  }
  for (auto* m : {&arcHl, &nodeHl, &markHl})
    for (auto& [n, v] : *m) v.erase(std::unique(v.begin(), v.end()), v.end());  // k ascending: duplicates adjacent

  // The same labels and colours for the exported DOT, so that Graphviz draws
  // the diagram too (its first highlight's colour where several share).
  auto hex = [](const Colour& c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
    return std::string(buf);
  };
  auto styled = [&](const std::vector<std::size_t>* hl, std::string label, std::string fill) {
    LayoutInput::Style st;
    st.label = std::move(label);
    st.fill = std::move(fill);
    if (hl && !hl->empty()) st.colour = hex(colourOf(hl->front())), st.penwidth = 2.5;
    return st;
  };
  auto find = [](const auto& m, std::uint32_t k) -> const std::vector<std::size_t>* {
    const auto it = m.find(k);
    return it == m.end() ? nullptr : &it->second;
  };
  in.cardStyle.clear();
  for (const Card& cd : cards) {
    std::string label = cd.heading;
    for (const auto& l : cd.lines) label += "\n" + l;
    const auto* mk = cd.summaryLayer >= 0 ? nullptr : find(markHl, cd.node);
    in.cardStyle.push_back(styled(cd.summaryLayer >= 0 ? nullptr : find(nodeHl, cd.node), label,
                                  mk && !mk->empty() ? hex(colourOf(mk->front(), 255)) + "3c" : "#fcfcfc"));
  }
  in.junctionStyle.clear();
  in.upStyle.clear();
  in.downStyle.clear();
  for (std::uint32_t h : arcList) {
    const auto* hl = find(arcHl, h);
    in.junctionStyle.push_back(styled(hl, costText(h), "#ffffff"));
    in.upStyle.push_back(styled(hl, "", ""));
    in.downStyle.emplace_back(g.arcChildren(h).size(), styled(hl, "", ""));
  }

  // Edges first, highlighted ones as stripes (widest first), then junctions.
  for (std::size_t i = 0; i < arcList.size(); ++i) {
    const std::uint32_t h = arcList[i];
    const auto& hl = arcHl[h];
    std::vector<std::vector<Point>> paths{place.curve(lay.up[i])};
    for (const auto& d : lay.down[i]) paths.push_back(place.curve(d));
    const Point jc = place.at(lay.junction[i]);
    b.arcs[h] = {paths, jc.x - in.junctions[i].width / 2, jc.y - in.junctions[i].height / 2, in.junctions[i].width,
                 in.junctions[i].height};
    if (hl.empty()) {
      for (const auto& path : paths) pic.items.push_back(Picture::Line{path, kGrey, 1.0});
    } else {
      for (std::size_t k = 0; k < hl.size(); ++k)
        for (const auto& path : paths)
          pic.items.push_back(Picture::Line{path, colourOf(hl[k]), 2.5 + 2.5 * static_cast<double>(hl.size() - 1 - k)});
    }
  }
  for (std::size_t i = 0; i < arcList.size(); ++i) {
    const std::uint32_t h = arcList[i];
    const auto& hl = arcHl[h];
    const Point c = place.at(lay.junction[i]);
    const double w = in.junctions[i].width, jh = in.junctions[i].height;
    // The k-connector: an arc across the child lines where they leave the
    // junction (its bottom centre, dot's south port).
    const Point foot{c.x, c.y - jh / 2};
    const double r = 16;
    std::vector<double> angles;
    for (const auto& d : lay.down[i]) {
      for (const auto& q : place.curve(d))
        if (std::hypot(q.x - foot.x, q.y - foot.y) >= r) {
          angles.push_back(std::atan2(q.y - foot.y, q.x - foot.x));
          break;
        }
    }
    if (angles.size() >= 2) {
      const double lo = *std::min_element(angles.begin(), angles.end()),
                   hi = *std::max_element(angles.begin(), angles.end());
      std::vector<Point> arc;
      for (int k = 0; k <= 24; ++k) {
        const double t = lo + (hi - lo) * k / 24.0;
        arc.push_back({foot.x + r * std::cos(t), foot.y + r * std::sin(t)});
      }
      pic.items.push_back(Picture::Line{arc, hl.empty() ? kInk : colourOf(hl[0]), hl.empty() ? 1.2 : 2.2});
    }
    pic.items.push_back(Picture::Rect{c.x - w / 2, c.y - jh / 2, w, jh, kWhite,
                                      hl.empty() ? kBorder : colourOf(hl[0]), hl.empty() ? 0.8 : 1.6});
    pic.items.push_back(Picture::Text{c.x, c.y - kArcLabel / 2 + 1.2, costText(h), kArcLabel, kInk,
                                      Picture::Align::Centre, !hl.empty()});
  }

  // Cards, with thumbnails.
  const double scale = pixelScale(pic, o);
  b.scale = scale;
  const int thumbPx = std::clamp(static_cast<int>(std::lround(kThumb * scale * 1.5)), 16, 1024);
  if (caches_->thumbPx != thumbPx) {
    caches_->thumbnails.clear();
    caches_->thumbs.reset();
    caches_->thumbPx = thumbPx;
  }
  for (std::size_t i = 0; i < cards.size(); ++i) {
    const Card& cd = cards[i];
    const Point c = place.at(lay.card[i]);
    const double w = in.cards[i].width, h = in.cards[i].height;
    const double x0 = c.x - w / 2, y0 = c.y - h / 2;
    const auto& hl = cd.summaryLayer >= 0 ? std::vector<std::size_t>{} : nodeHl[cd.node];
    const auto& mk = cd.summaryLayer >= 0 ? std::vector<std::size_t>{} : markHl[cd.node];
    Colour fill = kCardFill;
    if (!mk.empty()) fill = colourOf(mk[0], 60);
    pic.items.push_back(Picture::Rect{x0, y0, w, h, fill, kBorder, hl.empty() ? 1.0 : 0.0});
    b.cards.push_back({cd.node, cd.summaryLayer >= 0, x0, y0, w, h});
    for (std::size_t k = 0; k < hl.size(); ++k) {
      const double inset = 1.5 + 3.0 * static_cast<double>(k);
      pic.items.push_back(Picture::Rect{x0 + inset - 3, y0 + inset - 3, w - 2 * inset + 6, h - 2 * inset + 6, fill,
                                        colourOf(hl[k]), 2.6, false});
    }
    const double pad = 6 + 3.0 * static_cast<double>(hl.size() > 1 ? hl.size() - 1 : 0);
    double y = y0 + h - pad - kLabel;
    pic.items.push_back(Picture::Text{x0 + pad, y, cd.heading, kLabel, kInk, Picture::Align::Left, true});
    if (cd.summaryLayer < 0 && !mk.empty())
      pic.items.push_back(Picture::Text{x0 + w - pad, y, o.highlights[mk[0]].trees.empty() ? "stuck" : "block", kLabel,
                                        colourOf(mk[0]), Picture::Align::Right, true});
    if (o.thumbnails && cd.summaryLayer < 0) {
      {
        const std::uint8_t r = fill.a == 255 ? fill.r : static_cast<std::uint8_t>((fill.r * fill.a + 255 * (255 - fill.a)) / 255);
        const std::uint8_t gg = fill.a == 255 ? fill.g : static_cast<std::uint8_t>((fill.g * fill.a + 255 * (255 - fill.a)) / 255);
        const std::uint8_t bb = fill.a == 255 ? fill.b : static_cast<std::uint8_t>((fill.b * fill.a + 255 * (255 - fill.a)) / 255);
        const auto tk = std::make_tuple(cd.node, thumbPx, r, gg, bb, o.fitThumbnails);
        auto t = caches_->thumbnails.find(tk);
        if (t == caches_->thumbnails.end()) {
          if (!caches_->thumbs) caches_->thumbs.emplace(p, thumbPx);
          t = caches_->thumbnails
                  .emplace(tk, caches_->thumbs->render(g.nodeParts(cd.node), {r, gg, bb}, o.fitThumbnails))
                  .first;
        }
        pic.images.push_back(t->second);
        const double ty = y - 4 - kThumb;
        pic.items.push_back(Picture::Bitmap{c.x - kThumb / 2, ty, kThumb, kThumb, static_cast<int>(pic.images.size() - 1)});
        y = ty;
      }
    }
    for (const auto& line : cd.lines) {
      y -= kLine;
      pic.items.push_back(Picture::Text{c.x, y + 1, line, kLabel, kInk, Picture::Align::Centre, false});
    }
  }

  // Title and legend.
  pic.items.push_back(Picture::Text{kMargin, pic.height - kMargin - 12, title, 15, kInk, Picture::Align::Left, true});
  pic.items.push_back(Picture::Text{kMargin, pic.height - kMargin - 28, subtitle, 9, kNote,
                                    Picture::Align::Left, false});
  double ly = kMargin + legendH - 16;
  for (std::size_t k = 0; k < legend.size(); ++k, ly -= 16) {
    pic.items.push_back(Picture::Line{{{kMargin, ly + 3}, {kMargin + 20, ly + 3}}, colourOf(k), 3});
    pic.items.push_back(Picture::Text{kMargin + 26, ly, legend[k], 9, kInk, Picture::Align::Left, false});
  }
  return b;
}

Image renderDiagramImage(const Product& p, const AndOrGraph& g, const DiagramOptions& o) {
  const DiagramPicture b = DiagramPainter(p, g).paint(o);
  const double scale = pixelScale(b.picture, o);
  if (b.picture.width * scale > 8192 || b.picture.height * scale > 8192)
    throw RenderError("the diagram would be " + std::to_string(static_cast<long>(b.picture.width * scale)) + "x" +
                      std::to_string(static_cast<long>(b.picture.height * scale)) +
                      " pixels, more than 8192 on a side: give a smaller --width or --height, or both");
  // Supersampling within the largest buffer Mesa draws into.
  const double side = std::max(b.picture.width, b.picture.height) * scale;
  const int factor = std::clamp(std::min(o.antialias, static_cast<int>(16384 / std::max(side, 1.0))), 1, 4);
  Image img = rasterize(b.picture, scale, factor);
  if (o.width > 0 && o.height > 0 && (img.width != o.width || img.height != o.height)) {
    // Letterbox into exactly the requested size.
    Image out(o.width, o.height);
    std::fill(out.rgba.begin(), out.rgba.end(), 255);
    const int dx = (o.width - img.width) / 2, dy = (o.height - img.height) / 2;
    for (int y = 0; y < img.height && y + dy < o.height; ++y)
      for (int x = 0; x < img.width && x + dx < o.width; ++x)
        std::copy(img.at(x, y), img.at(x, y) + 4, out.at(x + dx, y + dy));
    return out;
  }
  return img;
}

std::string renderDiagram(const Product& p, const AndOrGraph& g, const DiagramOptions& o, DiagramFormat format) {
  switch (format) {
    case DiagramFormat::Png: return encodePng(renderDiagramImage(p, g, o));
    case DiagramFormat::Svg: {
      const DiagramPicture b = DiagramPainter(p, g).paint(o);
      return pictureSvg(b.picture, o.title.empty() ? p.name : o.title);
    }
    case DiagramFormat::Dot: {
      DiagramOptions light = o;
      light.thumbnails = false;
      return positionedDot(DiagramPainter(p, g).paint(light).input);
    }
  }
  return {};
}

}  // namespace asmplan::render
