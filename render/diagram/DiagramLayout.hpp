// The layout of an AND/OR diagram, by Graphviz's dot engine: cards (nodes)
// in one layer per subassembly size, largest on top, and each hyperarc as a
// small junction box between its parent and its children, so that dot
// orders the layers to reduce crossings. Positions and edge splines are read
// back; Graphviz draws nothing. Internal to render/; no Graphviz types here.
#pragma once

#include <string>
#include <vector>

#include "render/picture/Point.hpp"

namespace asmplan::render {

struct LayoutInput {
  struct Card {
    double width = 0, height = 0;  // points
    int layer = 0;                 // 0 on top
  };
  struct Junction {
    int parent = 0;
    std::vector<int> children;
    double width = 0, height = 0;  // the label box, points
  };
  std::vector<Card> cards;
  std::vector<Junction> junctions;
  double rankSeparation = 0.35, nodeSeparation = 0.25;  // inches, as dot has them
  // The junctions of the highlighted trees (missing: not highlighted). With
  // orderForHighlights, the layout orders the nodes within their ranks so
  // that these edges cross as little as they can, before the others.
  std::vector<bool> highlighted;
  bool orderForHighlights = true;
  // How the exported DOT draws itself in Graphviz (`dot -Tpng`): labels and
  // colours. The layout ignores them (the boxes keep their sizes); empty:
  // boxes without labels.
  struct Style {
    std::string label;
    std::string colour = "#8c8c8c";  // the outline, or the edge
    std::string fill;                // empty: none
    double penwidth = 1;
  };
  std::vector<Style> cardStyle, junctionStyle;
  std::vector<Style> upStyle;                   // per junction: its edge from the parent
  std::vector<std::vector<Style>> downStyle;    // per junction: its edge to each child
};

struct DiagramLayout {
  double width = 0, height = 0;     // bounding box, origin at its lower left
  std::vector<Point> card;          // centres
  std::vector<Point> junction;      // centres
  // Cubic Bezier control points (1 + 3k points) of each edge, drawn from
  // the parent card to the junction and from the junction to each child.
  std::vector<std::vector<Point>> up;
  std::vector<std::vector<std::vector<Point>>> down;
  int variant = 0;  // the input order dot laid out (dotSource)
};

// The DOT text of the input (what dot lays out), its cards and junctions
// in the order of the variant (0: as given; see layoutDiagram).
std::string dotSource(const LayoutInput& in, int variant = 0);

// Lays out with dot. With orderForHighlights and a highlighted junction,
// dot lays out a few orders of the input (dot's crossing reduction depends
// on it) and the layout whose highlighted edges cross least is kept (then
// the one with the fewest crossings; render/diagram/LayoutCrossings). Throws
// RenderError when Graphviz fails.
DiagramLayout layoutDiagram(const LayoutInput& in);

// The DOT text with the positions dot computed (Graphviz's "dot" output).
std::string positionedDot(const LayoutInput& in);

}  // namespace asmplan::render
