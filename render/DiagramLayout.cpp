#include "render/DiagramLayout.hpp"

#include <graphviz/gvc.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <sstream>

#include "render/RenderError.hpp"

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

std::string dotSource(const LayoutInput& in) {
  std::ostringstream os;
  os << "digraph andor {\n"
     << "  graph [newrank=true, rankdir=TB, ranksep=" << in.rankSeparation << ", nodesep=" << in.nodeSeparation
     << ", splines=spline, outputorder=edgesfirst];\n"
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
    for (std::size_t i = 0; i < in.cards.size(); ++i)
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
  for (std::size_t i = 0; i < in.cards.size(); ++i)
    os << "  n" << i << " [width=" << inches(in.cards[i].width) << ", height=" << inches(in.cards[i].height)
       << style(in.cardStyle, i) << "];\n";
  std::vector<std::size_t> perParent(in.cards.size(), 0);
  for (std::size_t h = 0; h < in.junctions.size(); ++h) {
    const auto& j = in.junctions[h];
    os << "  j" << h << " [width=" << inches(j.width) << ", height=" << inches(j.height) << style(in.junctionStyle, h)
       << "];\n";
    const int l = in.cards[static_cast<std::size_t>(j.parent)].layer;
    const int rankOffset = l >= 0 ? 1 + static_cast<int>(perParent[static_cast<std::size_t>(j.parent)]++ %
                                                          static_cast<std::size_t>(spread[static_cast<std::size_t>(l)]))
                                  : 1;
    auto edgeStyle = [](const LayoutInput::Style* st) {
      return st ? ", color=\"" + st->colour + "\", penwidth=" + std::to_string(st->penwidth) : std::string();
    };
    os << "  n" << j.parent << " -> j" << h << " [weight=4, headport=n, minlen=" << rankOffset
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

DiagramLayout layoutDiagram(const LayoutInput& in) {
  std::lock_guard<std::mutex> lock(graphvizMutex);
  const Laid laid(dotSource(in));
  DiagramLayout out;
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

std::string positionedDot(const LayoutInput& in) {
  std::lock_guard<std::mutex> lock(graphvizMutex);
  const Laid laid(dotSource(in));
  char* data = nullptr;
  unsigned int length = 0;
  if (gvRenderData(laid.gvc, laid.g, "dot", &data, &length) != 0 || !data)
    throw RenderError("Graphviz could not write the positioned DOT text");
  std::string out(data, length);
  gvFreeRenderData(data);
  return out;
}

}  // namespace asmplan::render
