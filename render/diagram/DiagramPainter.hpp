// Builds the diagram's Picture (the layout by dot, the cards with their
// thumbnails) and remembers where each card is. It keeps the layouts and
// the thumbnails it made, so that the viewer, which repaints the diagram
// each time a highlight changes, lays out and renders thumbnails once.
// Internal to render/.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "render/diagram/Diagram.hpp"
#include "render/diagram/DiagramLayout.hpp"
#include "render/picture/Picture.hpp"

namespace asmplan::render {

struct DiagramCard {
  std::uint32_t node = 0;
  bool summary = false;     // a layer's summary card, not a node
  double x, y, w, h;        // lower left corner and size, picture points
};

struct DiagramArc {
  std::vector<std::vector<Point>> paths;  // parent to junction, junction to each child (picture points)
  double x, y, w, h;                      // the junction's label box
};

struct DiagramPicture {
  Picture picture;
  LayoutInput input;              // what dot laid out
  std::vector<DiagramCard> cards;
  std::map<std::uint32_t, DiagramArc> arcs;  // the hyperarcs drawn
  double scale = 1;               // pixels per point for the options' size
};

class DiagramPainter {
 public:
  // Both must outlive the painter.
  DiagramPainter(const Product& p, const AndOrGraph& g);
  ~DiagramPainter();

  // Throws RenderError when Graphviz or the thumbnails' renderer fail.
  DiagramPicture paint(const DiagramOptions& o);

 private:
  struct Caches;
  const Product& p_;
  const AndOrGraph& g_;
  std::unique_ptr<Caches> caches_;
};

}  // namespace asmplan::render
