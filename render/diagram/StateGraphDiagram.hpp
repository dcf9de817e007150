// The graph of assembly states (core/counting/StateGraph.hpp) as a picture: a box per
// configuration listing its blocks, one layer per number of blocks (the
// whole product on top, the single parts at the bottom, as in the AND/OR
// diagram), and an arrow per join, from a configuration to the one the join
// makes, labelled with its hyperarc. Laid out by Graphviz's dot, drawn by OSG.
#pragma once

#include <cstddef>
#include <string>

#include "core/graph/AndOrGraph.hpp"
#include "core/counting/StateGraph.hpp"
#include "render/gl/Image.hpp"

namespace asmplan::render {

struct StateGraphDiagramOptions {
  std::string title;     // default: "<product>: graph of assembly states, N states, E edges"
  std::string subtitle;  // default: a one-line explanation of boxes and edges
  int antialias = 2;     // supersampling factor, 1 (off) to 4
};

// Larger state graphs are refused: their pictures would not be readable.
inline constexpr std::size_t kMaxDrawnStates = 60;

// The picture's pixels, at 1.5 pixels a point (less when a side would pass
// 8192 pixels). Throws RenderError when the state graph has no
// configuration or more than kMaxDrawnStates, when it does not belong to g
// (a block or an edge out of range), or when the machine cannot render.
Image renderStateGraphImage(const AndOrGraph& g, const StateGraph& s, const StateGraphDiagramOptions& o);

}  // namespace asmplan::render
