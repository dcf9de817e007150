// Edge crossings of the AND/OR diagram (render/diagram/LayoutCrossings): counted
// right on drawn curves, and fewer for the highlighted plan once the
// layout orders its nodes for it.
#include "render/diagram/LayoutCrossings.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "app/DiagramRequest.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "render/diagram/DiagramPainter.hpp"
#include "tests/support/SimpleProduct.hpp"

namespace asmplan {
namespace {

using render::Point;

// A straight edge as a one-segment Bezier.
std::vector<Point> line(Point a, Point b) {
  return {a, {a.x + (b.x - a.x) / 3, a.y + (b.y - a.y) / 3}, {a.x + 2 * (b.x - a.x) / 3, a.y + 2 * (b.y - a.y) / 3}, b};
}

TEST(LayoutCrossings, CountsCurvesThatCrossNotEdgesThatMeet) {
  render::DiagramLayout lay;
  // Junction 0: its parent edge, and two children edges from its foot.
  lay.up = {line({0, 100}, {0, 50}), line({100, 100}, {100, 50})};
  lay.down = {{line({0, 50}, {100, 0}), line({0, 50}, {0, 0})}, {line({100, 50}, {0, 0})}};
  // The two long diagonals cross once, at (50, 25); the edges meeting at
  // (0, 50), (100, 50) and the child at (0, 0) do not count.
  const auto c = render::countCrossings(lay, {true, false});
  EXPECT_EQ(c.all, 1);
  EXPECT_EQ(c.highlighted, 1);
  EXPECT_EQ(render::countCrossings(lay, {false, false}).highlighted, 0);
}

// The crossings of the diagram `asmplan render --highlight SPECS` draws,
// with the node order chosen for the highlights or dot's order of the input.
render::LayoutCrossings crossingsOf(const Product& p, const AndOrGraph& g, const std::vector<std::string>& specs,
                                    bool ordered) {
  std::string reason;
  render::DiagramOptions o = app::diagramOptions(g, p, {specs, ""}, reason);
  o.thumbnails = false;
  render::DiagramPainter painter(p, g);
  render::DiagramPicture pic = painter.paint(o);
  std::vector<bool> hl;
  for (const auto& st : pic.input.upStyle) hl.push_back(st.penwidth > 1);
  render::LayoutInput in = pic.input;
  in.orderForHighlights = ordered;
  return render::countCrossings(render::layoutDiagram(in), hl);
}

TEST(LayoutCrossings, ThePlanCrossesLessWhenTheLayoutOrdersForIt) {
  const Product& p = test::simpleAnalysis().product();
  const AndOrGraph& g = test::simpleGraph();
  const std::vector<std::vector<std::string>> cases{{"best"}, {"release:stick"}, {"recover:cap+stick,receptacle,handle"}};
  for (const auto& specs : cases) {
    const auto before = crossingsOf(p, g, specs, false), after = crossingsOf(p, g, specs, true);
    std::cout << specs[0] << ": " << before.all << " crossings (" << before.highlighted << " of the highlights) -> "
              << after.all << " (" << after.highlighted << ")\n";
    EXPECT_LE(after.highlighted, before.highlighted) << specs[0];
    if (specs[0] != "release:stick") {
      EXPECT_LT(after.highlighted, before.highlighted) << specs[0];
    }
  }
}

}  // namespace
}  // namespace asmplan
