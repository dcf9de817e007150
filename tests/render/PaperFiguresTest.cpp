// The two figures besides the AND/OR diagram: the graph of assembly states of
// the example product (its golden is a scene's, SceneGoldenTest.cpp) and the
// bar chart of workstation actions (compared with its golden here), with
// checks of their geometry (layers, labels clear of boxes and of each other, edges clear of
// boxes) that do not depend on pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <tuple>

#include "core/counting/StateGraph.hpp"
#include "core/model/Synthetic.hpp"
#include "render/diagram/BarChart.hpp"
#include "render/diagram/Diagram.hpp"
#include "render/gl/RenderError.hpp"
#include "render/diagram/StateGraphDiagram.hpp"
#include "render/diagram/StateGraphPicture.hpp"
#include "tests/support/GoldenImage.hpp"
#include "tests/support/SimpleProduct.hpp"

namespace asmplan {
namespace {

using Box = render::StateGraphPicture::Box;

const StateGraph& simpleStates() {
  static const StateGraph s = *buildStateGraph(test::simpleGraph(), 1000);
  return s;
}

bool overlap(const Box& a, const Box& b, double gap = 0) {
  return a.x < b.x + b.w + gap && b.x < a.x + a.w + gap && a.y < b.y + b.h + gap && b.y < a.y + a.h + gap;
}

bool inside(const render::Point& p, const Box& b, double inset) {
  return p.x > b.x + inset && p.x < b.x + b.w - inset && p.y > b.y + inset && p.y < b.y + b.h - inset;
}

TEST(PaperFigures, SimpleStateGraphHasOneLayerPerNumberOfBlocks) {
  const auto& g = test::simpleGraph();
  const auto built = buildStateGraph(g, 1000);
  ASSERT_TRUE(built.has_value());
  ASSERT_EQ(built->configurations.size(), 11u);
  const auto p = render::paintStateGraph(g, simpleStates(), {});
  // 4 parts: 4, 3, 2 and 1 blocks.
  EXPECT_EQ(p.layers, 4);
  ASSERT_EQ(p.states.size(), 11u);
  std::set<long> rows;
  for (const auto& b : p.states) rows.insert(std::lround(b.y + b.h / 2));
  EXPECT_EQ(rows.size(), 4u) << "the boxes of a layer share a row";
  // The whole product on top, the single parts at the bottom.
  const auto& s = simpleStates();
  const Box top = p.states[*s.final()], bottom = p.states[*s.initial()];
  for (const auto& b : p.states) {
    EXPECT_LE(b.y + b.h / 2, top.y + top.h / 2 + 0.01);
    EXPECT_GE(b.y + b.h / 2, bottom.y + bottom.h / 2 - 0.01);
  }
  EXPECT_EQ(p.layerOf[*s.final()], 0);
  EXPECT_EQ(p.layerOf[*s.initial()], 3);
}

TEST(PaperFigures, SimpleStateGraphLabelsAndEdgesStayClear) {
  const auto& s = simpleStates();
  const auto p = render::paintStateGraph(test::simpleGraph(), s, {});
  ASSERT_EQ(p.labels.size(), s.edges.size());
  ASSERT_EQ(p.edges.size(), s.edges.size());
  for (std::size_t i = 0; i < p.labels.size(); ++i) {
    for (std::size_t j = i + 1; j < p.labels.size(); ++j)
      EXPECT_FALSE(overlap(p.labels[i], p.labels[j], 1)) << "labels of edges " << i << " and " << j << " touch";
    for (std::size_t k = 0; k < p.states.size(); ++k)
      EXPECT_FALSE(overlap(p.labels[i], p.states[k], 1)) << "label of edge " << i << " touches box s" << k;
  }
  for (std::size_t i = 0; i < p.states.size(); ++i)
    for (std::size_t j = i + 1; j < p.states.size(); ++j)
      EXPECT_FALSE(overlap(p.states[i], p.states[j], 4)) << "boxes s" << i << " and s" << j;
  for (std::size_t e = 0; e < p.edges.size(); ++e) {
    const auto& curve = p.edges[e];
    ASSERT_GE(curve.size(), 4u);
    // From the configuration below up to the one the join makes.
    const Box from = p.states[s.edges[e].from], to = p.states[s.edges[e].to];
    EXPECT_LT(curve.front().y, curve.back().y);
    EXPECT_NEAR(curve.front().y, from.y + from.h, 1.5) << "edge " << e << " leaves the top of s" << s.edges[e].from;
    EXPECT_NEAR(curve.back().y, to.y, 1.5) << "edge " << e << " arrives at the bottom of s" << s.edges[e].to;
    for (const auto& q : curve) {
      for (std::size_t k = 0; k < p.states.size(); ++k)
        EXPECT_FALSE(inside(q, p.states[k], 1.5)) << "edge " << e << " passes under box s" << k;
      for (std::size_t l = 0; l < p.labels.size(); ++l)
        if (l != e) {
          EXPECT_FALSE(inside(q, p.labels[l], 0.5)) << "edge " << e << " passes under label " << l;
        }
    }
  }
}

TEST(PaperFigures, SimpleStateGraphImage) {
  const auto& g = test::simpleGraph();
  const auto img = render::renderStateGraphImage(g, simpleStates(), {});
  const auto p = render::paintStateGraph(g, simpleStates(), {});
  EXPECT_EQ(img.width, std::lround(p.picture.width * p.scale));
  EXPECT_EQ(img.height, std::lround(p.picture.height * p.scale));
  EXPECT_GT(img.width, 800);
  EXPECT_LT(img.width, 2400);
  EXPECT_GT(img.height, 500);
  EXPECT_LT(img.height, 2000);
  EXPECT_EQ(img.rgba, render::renderStateGraphImage(g, simpleStates(), {}).rgba) << "pixels differ between runs";
}

TEST(PaperFigures, LargeStateGraphsAreRefused) {
  ProductAnalysis a(syntheticProduct("complete:6"));  // 203 configurations
  const auto built = a.buildGraph();
  const auto s = buildStateGraph(built.graph, 1000);
  ASSERT_TRUE(s.has_value());
  ASSERT_GT(s->configurations.size(), render::kMaxDrawnStates);
  try {
    render::renderStateGraphImage(built.graph, *s, {});
    FAIL() << "no error";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 60"), std::string::npos) << e.what();
  }
}

render::BarChart actionsChart() {
  render::BarChart c;
  c.title = "simple: workstation actions by plan representation";
  c.subtitle = "the average over the 24 arrival orders of the parts";
  c.yLabel = "average actions per arrival order";
  c.categories = {"fixed sequence", "precedence diagram", "AND/OR graph"};
  c.values = {9.833, 9.167, 8.000};
  c.valueLabels = {"9.833", "9.167", "8.000"};
  return c;
}

TEST(PaperFigures, ActionsChart) {
  const auto img = render::renderBarChart(actionsChart(), 720, 480);
  EXPECT_EQ(img.width, 720);
  EXPECT_EQ(img.height, 480);
  EXPECT_TRUE(test::matchesGolden(img, "actions-chart"));
  // Three bars, in the first three highlight colours, left to right: the
  // runs of one saturated colour along a row a third of the way up.
  const int y = 480 * 2 / 3;
  std::vector<std::tuple<int, int, int>> bars;
  for (int x = 0, run = 0; x < img.width; ++x) {
    const auto* q = img.at(x, y);
    const bool saturated = std::max({q[0], q[1], q[2]}) - std::min({q[0], q[1], q[2]}) > 80;
    const bool same = x > 0 && std::equal(q, q + 3, img.at(x - 1, y));
    run = saturated && same ? run + 1 : 0;
    if (run == 40) bars.emplace_back(q[0], q[1], q[2]);
  }
  ASSERT_EQ(bars.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& c = render::highlightColours()[i];
    EXPECT_EQ(bars[i], std::make_tuple(int(c.r), int(c.g), int(c.b))) << "bar " << i << " is not " << c.name;
  }
}

TEST(PaperFigures, BarChartRefusesMismatchedSizes) {
  auto c = actionsChart();
  c.values.pop_back();
  EXPECT_THROW(render::renderBarChart(c, 720, 480), std::invalid_argument);
  c = actionsChart();
  c.valueLabels = {"1"};
  EXPECT_THROW(render::renderBarChart(c, 720, 480), std::invalid_argument);
  c = actionsChart();
  c.valueLabels.clear();  // no labels is fine
  EXPECT_EQ(render::renderBarChart(c, 480, 320, 1).width, 480);
  EXPECT_THROW(render::renderBarChart(actionsChart(), 100, 100), std::invalid_argument);
  c = actionsChart();
  c.yMin = 5, c.yMax = 4;
  EXPECT_THROW(render::renderBarChart(c, 720, 480), std::invalid_argument);
}

}  // namespace
}  // namespace asmplan
