// The state graph diagram as a Picture, with where each box, label and edge
// went (for the checks in the tests: no label over a box or another label,
// no edge under a box). Internal to render/.
#pragma once

#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/counting/StateGraph.hpp"
#include "render/picture/Picture.hpp"
#include "render/diagram/StateGraphDiagram.hpp"

namespace asmplan::render {

struct StateGraphPicture {
  struct Box {
    double x = 0, y = 0, w = 0, h = 0;  // lower left corner and size, picture points
  };
  Picture picture;
  std::vector<Box> states;                // by configuration index
  std::vector<Box> labels;                // by edge index: the "h<id>" boxes
  std::vector<std::vector<Point>> edges;  // by edge index: the drawn curve, from `from` to `to`
  std::vector<int> layerOf;               // by configuration index, 0 on top
  int layers = 0;
  double scale = 1.5;  // pixels per point
};

// Throws RenderError (see renderStateGraphImage).
StateGraphPicture paintStateGraph(const AndOrGraph& g, const StateGraph& s, const StateGraphDiagramOptions& o);

}  // namespace asmplan::render
