// The AND/OR graph as a diagram (the classic figure): a card per node with a
// picture of its subassembly and its label, a k-connector per hyperarc with
// its id and weight, layers by subassembly size, highlighted trees in
// distinct colours with a legend. PNG through OSG, SVG from the same
// picture, DOT from the same layout input.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "render/gl/Image.hpp"

namespace asmplan::render {

struct DiagramHighlight {
  std::string name;                               // for the legend: "best plans (cost 11)"
  std::vector<std::vector<std::uint32_t>> trees;  // each tree's hyperarcs, drawn in the highlight's colour
  std::vector<std::uint32_t> marked;     // nodes marked as well (a configuration's blocks; alone: what is at fault)
};

struct DiagramOptions {
  std::string title;                           // default: the product's name and counts
  std::vector<DiagramHighlight> highlights;    // at most kMaxHighlights, colours in this order
  std::vector<std::uint32_t> tree;             // non-empty: draw only this tree's hyperarcs
  std::string treeName;                        // what the tree is, for the title
  bool thumbnails = true;                      // ignored for products without geometry
  bool fitThumbnails = false;                  // each thumbnail fills its card (default: one scale, the product's)
  bool full = false;                           // every node and hyperarc even past kMaxDrawnNodes (up to kMaxFullNodes)
  int width = 0, height = 0;                   // pixels; 0: from the layout (both 0: 1.5 px a point)
  int antialias = 2;                           // supersampling factor, 1 (off) to 4
};

inline constexpr std::size_t kMaxHighlights = 6;
// Graphs larger than this are drawn summarised: a card per layer with its
// counts, and the first tree of each highlight in full.
inline constexpr std::size_t kMaxDrawnNodes = 80, kMaxDrawnHyperarcs = 250;
// --full draws at most this many: beyond, Graphviz takes minutes and the
// picture, at most 8192 pixels a side, has cards too small to read.
inline constexpr std::size_t kMaxFullNodes = 2000, kMaxFullHyperarcs = 8000;

enum class DiagramFormat { Png, Svg, Dot };

// The diagram in the format, as the bytes of the file. Throws RenderError
// when the machine cannot render (PNG only needs GL; SVG needs it for the
// thumbnails unless they are off).
std::string renderDiagram(const Product& p, const AndOrGraph& g, const DiagramOptions& o, DiagramFormat format);

// The PNG's pixels.
Image renderDiagramImage(const Product& p, const AndOrGraph& g, const DiagramOptions& o);

// The highlight colours, in order (RGB), and their names for the legend.
struct HighlightColour {
  std::uint8_t r, g, b;
  const char* name;
};
const std::vector<HighlightColour>& highlightColours();

}  // namespace asmplan::render
