#include "render/diagram/DiagramLayout.hpp"

#include <graphviz/gvc.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <random>
#include <utility>
#include <sstream>

#include "render/diagram/LayoutCrossings.hpp"
#include "render/gl/RenderError.hpp"

namespace asmplan::render {

namespace {

std::mutex graphvizMutex;  // libgvc keeps global state

std::string inches(double points) {
  std::ostringstream os;
  os.precision(4);
  os << std::fixed << points / 72.0;
  return os.str();
}

// One Graphviz context and graph for the lifetime of a call.
struct Laid {
  GVC_t* gvc = nullptr;
  Agraph_t* g = nullptr;
  explicit Laid(const std::string& dot) {
    gvc = gvContext();
    if (!gvc) throw RenderError("Graphviz: no context");
    g = agmemread(dot.c_str());
    if (!g) {
      gvFreeContext(gvc);
      throw RenderError("Graphviz could not read the diagram's DOT text");
    }
    if (gvLayout(gvc, g, "dot") != 0) {
      agclose(g);
      gvFreeContext(gvc);
      throw RenderError("Graphviz's dot layout failed");
    }
  }
  ~Laid() {
    gvFreeLayout(gvc, g);
    agclose(g);
    gvFreeContext(gvc);
  }
  Agnode_t* node(const std::string& name) const { return agnode(g, const_cast<char*>(name.c_str()), 0); }
};

std::vector<Point> spline(Agedge_t* e) {
  std::vector<Point> out;
  const splines* s = ED_spl(e);
  if (!s || s->size == 0) return out;
  const bezier& b = s->list[0];
  for (std::size_t i = 0; i < static_cast<std::size_t>(b.size); ++i) out.push_back({b.list[i].x, b.list[i].y});
  return out;
}

}  // namespace

namespace {

// Text inside a DOT string: quotes and backslashes escaped, lines as \n.
std::string dotEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace

std::string dotSource(const LayoutInput& in, int variant) {
  // Odd variants keep dot's first order within the ranks (the breadth-first
  // order of the input, from the top and from the bottom, whichever crosses
  // less) instead of reducing crossings from it.
  const bool asGiven = variant % 2 == 1;
  variant /= 2;
  // The order the cards (within their layers) and the junctions are given
  // to dot in: as they come for variant 0; the highlighted junctions first
  // for 1, last for 2; shuffled from the seed for the others.
  std::vector<std::size_t> cardOrder(in.cards.size()), junctionOrder(in.junctions.size());
  for (std::size_t i = 0; i < cardOrder.size(); ++i) cardOrder[i] = i;
  for (std::size_t h = 0; h < junctionOrder.size(); ++h) junctionOrder[h] = h;
  auto lit = [&](std::size_t h) { return h < in.highlighted.size() && in.highlighted[h]; };
  if (variant == 1 || variant == 2)
    std::stable_partition(junctionOrder.begin(), junctionOrder.end(), [&](std::size_t h) { return lit(h) == (variant == 1); });
  if (variant >= 3) {
    std::mt19937 random(static_cast<std::uint32_t>(variant));
    auto shuffle = [&](std::vector<std::size_t>& v) {  // Fisher-Yates, the same on every library
      for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[random() % i]);
    };
    shuffle(cardOrder);
    shuffle(junctionOrder);
  }
  std::ostringstream os;
  os << "digraph andor {\n"
     << "  graph [newrank=true, rankdir=TB, ranksep=" << in.rankSeparation << ", nodesep=" << in.nodeSeparation
     << ", splines=spline, outputorder=edgesfirst" << (asGiven ? ", mclimit=0.01" : "") << "];\n"
     << "  node [fixedsize=true, label=\"\", shape=box];\n"
     << "  edge [arrowhead=none];\n";
  int layers = 0;
  for (const auto& c : in.cards) layers = std::max(layers, c.layer + 1);
  // Junctions below a layer share ranks; when there are more than twice as
  // many of them as cards in the widest layer, they are spread over up to 4 ranks (round robin per parent)
  // so that the diagram does not grow only in width.
  std::vector<int> cardsIn(static_cast<std::size_t>(std::max(layers, 1)), 0), junctionsUnder(cardsIn.size(), 0);
  for (const auto& c : in.cards)
    if (c.layer >= 0) ++cardsIn[static_cast<std::size_t>(c.layer)];
  for (const auto& j : in.junctions) {
    const int l = in.cards[static_cast<std::size_t>(j.parent)].layer;
    if (l >= 0) ++junctionsUnder[static_cast<std::size_t>(l)];
  }
  std::vector<int> spread(cardsIn.size(), 1);
  int widest = 1;
  for (int c : cardsIn) widest = std::max(widest, c);
  for (std::size_t l = 0; l < cardsIn.size(); ++l)
    spread[l] = std::clamp((junctionsUnder[l] + 2 * widest - 1) / (2 * widest), 1, 4);
  // An invisible chain keeps the layers in order even where no edge joins them.
  for (int l = 0; l < layers; ++l) {
    os << "  { rank=same; L" << l << " [style=invis, width=0.01, height=0.01];";
    for (std::size_t i : cardOrder)
      if (in.cards[i].layer == l) os << " n" << i << ";";
    os << " }\n";
    if (l > 0) os << "  L" << l - 1 << " -> L" << l << " [style=invis, minlen=" << 1 + spread[static_cast<std::size_t>(l - 1)] << "];\n";
  }
  auto style = [](const std::vector<LayoutInput::Style>& styles, std::size_t i) {
    if (i >= styles.size()) return std::string();
    const LayoutInput::Style& st = styles[i];
    std::string out = ", label=\"" + dotEscaped(st.label) + "\", color=\"" + st.colour + "\", penwidth=" +
                      std::to_string(st.penwidth) + ", fontsize=8, fontname=\"DejaVu Sans\"";
    if (!st.fill.empty()) out += ", style=filled, fillcolor=\"" + st.fill + "\"";
    return out;
  };
  for (std::size_t i : cardOrder)
    os << "  n" << i << " [width=" << inches(in.cards[i].width) << ", height=" << inches(in.cards[i].height)
       << style(in.cardStyle, i) << "];\n";
  // Each junction's rank below its parent, round robin in the given order
  // (the same ranks whatever the variant).
  std::vector<std::size_t> perParent(in.cards.size(), 0), rankOf(in.junctions.size(), 1);
  for (std::size_t h = 0; h < in.junctions.size(); ++h) {
    const int l = in.cards[static_cast<std::size_t>(in.junctions[h].parent)].layer;
    if (l >= 0)
      rankOf[h] = 1 + perParent[static_cast<std::size_t>(in.junctions[h].parent)]++ %
                          static_cast<std::size_t>(spread[static_cast<std::size_t>(l)]);
  }
  for (std::size_t h : junctionOrder) {
    const auto& j = in.junctions[h];
    os << "  j" << h << " [width=" << inches(j.width) << ", height=" << inches(j.height) << style(in.junctionStyle, h)
       << "];\n";
    const std::size_t rankOffset = rankOf[h];
    auto edgeStyle = [](const LayoutInput::Style* st) {
      return st ? ", color=\"" + st->colour + "\", penwidth=" + std::to_string(st->penwidth) : std::string();
    };
    os << "  n" << j.parent << " -> j" << h << " [weight=4, tailport=s, headport=n, minlen=" << rankOffset
       << edgeStyle(h < in.upStyle.size() ? &in.upStyle[h] : nullptr) << "];\n";
    // Each edge enters its child at the middle of its top, not at a corner or a side.
    for (std::size_t k = 0; k < j.children.size(); ++k)
      os << "  j" << h << " -> n" << j.children[k] << " [tailport=s, headport=n"
         << edgeStyle(h < in.downStyle.size() && k < in.downStyle[h].size() ? &in.downStyle[h][k] : nullptr)
         << "];\n";
  }
  os << "}\n";
  return os.str();
}

namespace {

DiagramLayout layoutVariant(const LayoutInput& in, int variant) {
  const Laid laid(dotSource(in, variant));
  DiagramLayout out;
  out.variant = variant;
  const boxf bb = GD_bb(laid.g);
  out.width = bb.UR.x - bb.LL.x;
  out.height = bb.UR.y - bb.LL.y;
  auto at = [&](Agnode_t* n) { return Point{ND_coord(n).x - bb.LL.x, ND_coord(n).y - bb.LL.y}; };
  auto shift = [&](std::vector<Point> pts) {
    for (auto& p : pts) p.x -= bb.LL.x, p.y -= bb.LL.y;
    return pts;
  };
  for (std::size_t i = 0; i < in.cards.size(); ++i) out.card.push_back(at(laid.node("n" + std::to_string(i))));
  for (std::size_t h = 0; h < in.junctions.size(); ++h) {
    Agnode_t* j = laid.node("j" + std::to_string(h));
    out.junction.push_back(at(j));
    Agnode_t* parent = laid.node("n" + std::to_string(in.junctions[h].parent));
    std::vector<Point> up;
    for (Agedge_t* e = agfstin(laid.g, j); e; e = agnxtin(laid.g, e))
      if (agtail(e) == parent) up = shift(spline(e));
    out.up.push_back(up);
    std::vector<std::vector<Point>> down;
    for (int c : in.junctions[h].children) {
      Agnode_t* child = laid.node("n" + std::to_string(c));
      std::vector<Point> d;
      for (Agedge_t* e = agfstout(laid.g, j); e; e = agnxtout(laid.g, e))
        if (aghead(e) == child) d = shift(spline(e));
      down.push_back(d);
    }
    out.down.push_back(down);
  }
  return out;
}

// The variant whose layout crosses the highlighted edges least (then all
// edges least), of up to 40 (fewer for larger diagrams: about 600 junction
// layouts in all), for diagrams up to kOrderJunctions junctions with a
// highlight; otherwise dot's layout of the input as given.
constexpr std::size_t kOrderJunctions = 80;

DiagramLayout bestLayout(const LayoutInput& labelled) {
  // Laid out as boxes without labels (the same layout: the sizes are fixed).
  // Graphviz 2.42's text sizing reads a font name freed with an earlier
  // context when a second labelled graph is laid out in one process, so
  // only positionedDot's one final layout has labels.
  LayoutInput in = labelled;
  in.cardStyle.clear();
  in.junctionStyle.clear();
  in.upStyle.clear();
  in.downStyle.clear();
  const bool search = in.orderForHighlights && in.junctions.size() <= kOrderJunctions &&
                      std::find(in.highlighted.begin(), in.highlighted.end(), true) != in.highlighted.end();
  DiagramLayout best = layoutVariant(in, 0);
  if (!search) return best;
  const int variants = static_cast<int>(std::clamp<std::size_t>(600 / std::max<std::size_t>(in.junctions.size(), 1), 6, 40));
  LayoutCrossings fewest = countCrossings(best, in.highlighted);
  for (int v = 1; v < variants; ++v) {
    DiagramLayout lay = layoutVariant(in, v);
    const LayoutCrossings c = countCrossings(lay, in.highlighted);
    if (std::make_pair(c.highlighted, c.all) < std::make_pair(fewest.highlighted, fewest.all))
      fewest = c, best = std::move(lay);
  }
  return best;
}

}  // namespace

DiagramLayout layoutDiagram(const LayoutInput& in) {
  std::lock_guard<std::mutex> lock(graphvizMutex);
  return bestLayout(in);
}

std::string positionedDot(const LayoutInput& in) {
  std::lock_guard<std::mutex> lock(graphvizMutex);
  const Laid laid(dotSource(in, bestLayout(in).variant));
  char* data = nullptr;
  unsigned int length = 0;
  if (gvRenderData(laid.gvc, laid.g, "dot", &data, &length) != 0 || !data)
    throw RenderError("Graphviz could not write the positioned DOT text");
  std::string out(data, length);
  gvFreeRenderData(data);
  return out;
}

}  // namespace asmplan::render
