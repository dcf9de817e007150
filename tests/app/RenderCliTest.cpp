// asmplan render as a user runs it: the three formats, checked by their own
// tools, and every error path.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "render/gl/Image.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

using test::shell;

struct Outcome {
  int code;
  std::string err;
};

Outcome render(const std::string& args) {
  const auto dir = test::tempDir();
  const int code = shell(std::string(ASMPLAN_BINARY) + " render " + args + " > /dev/null 2> " + (dir / "err").string());
  return {code, test::readFile(dir / "err")};
}

using test::simple;

TEST(CliRender, PngSvgAndDotOfTheSameDiagram) {
  const auto dir = test::tempDir();
  const std::string base = simple() + " --highlight best --highlight release:stick";
  ASSERT_EQ(render(base + " --out " + (dir / "g.png").string()).code, 0);
  const auto img = render::readPng((dir / "g.png").string());
  EXPECT_GT(img.width, 800);
  EXPECT_GT(img.height, 600);
  ASSERT_EQ(render(base + " --out " + (dir / "g.svg").string()).code, 0);
  EXPECT_EQ(shell("xmllint --noout " + (dir / "g.svg").string()), 0) << "the SVG is not well-formed";
  EXPECT_NE(test::readFile(dir / "g.svg").find("release stick: cost 7"), std::string::npos);
  ASSERT_EQ(render(base + " --out " + (dir / "g.gv") .string() + " --format dot").code, 0);
  EXPECT_EQ(shell("dot -Tcanon " + (dir / "g.gv").string() + " > /dev/null"), 0) << "Graphviz's dot refuses the DOT";
  EXPECT_NE(test::readFile(dir / "g.gv").find("pos="), std::string::npos) << "the DOT carries the layout";
}

TEST(CliRender, DotCarriesLabelsAndHighlightsThatGraphvizDraws) {
  const auto dir = test::tempDir();
  ASSERT_EQ(render(simple() + " --highlight best --format dot --out " + (dir / "g.dot").string()).code, 0);
  const std::string dot = test::readFile(dir / "g.dot");
  EXPECT_NE(dot.find("n0  dof 1\\ncap+stick+"), std::string::npos) << "card labels";
  EXPECT_NE(dot.find("label=\"h0: 5\""), std::string::npos) << "hyperarc labels";
  EXPECT_NE(dot.find("color=\"#e67800\""), std::string::npos) << "tree 1 of the best plans, orange";
  EXPECT_NE(dot.find("color=\"#006edc\""), std::string::npos) << "tree 2, blue";
  ASSERT_EQ(shell("dot -Tpng " + (dir / "g.dot").string() + " -o " + (dir / "g.png").string()), 0);
  const auto img = render::readPng((dir / "g.png").string());
  int orange = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) orange += img.at(x, y)[0] > 200 && img.at(x, y)[1] > 90 && img.at(x, y)[1] < 150 && img.at(x, y)[2] < 40;
  EXPECT_GT(orange, 200) << "Graphviz draws the highlight";
}

TEST(CliRender, TiedPlansEachInTheirColourAndPlanNumbers) {
  const auto dir = test::tempDir();
  ASSERT_EQ(render(simple() + " --highlight best --out " + (dir / "g.svg").string()).code, 0);
  const std::string svg = test::readFile(dir / "g.svg");
  EXPECT_NE(svg.find("tree 1 (plan 1)"), std::string::npos);
  EXPECT_NE(svg.find("tree 2"), std::string::npos);
  // --tree N: the N-th cheapest plan; past the last, refused.
  const Outcome third = render(simple() + " --tree 3 --out " + (dir / "t.svg").string());
  EXPECT_EQ(third.code, 0) << third.err;
  EXPECT_NE(test::readFile(dir / "t.svg").find("plan 3 of the cheapest: cost 12"), std::string::npos);
  const Outcome past = render(simple() + " --tree 9 --out " + (dir / "t.svg").string());
  EXPECT_EQ(past.code, 2);
  EXPECT_NE(past.err.find("the product has 8 assembly plans: give 1 to 8"), std::string::npos) << past.err;
}

TEST(CliRender, FullDrawsALargeGraphWholeAndSaysWhatItTakes) {
  const auto dir = test::tempDir();
  // star:8 has 135 nodes: summarised without --full (and fewer hyperarcs
  // than chain:14's 105 nodes have, for Graphviz to lay out).
  ASSERT_EQ(render("--synthetic star:8 --format svg --out " + (dir / "s.svg").string()).code, 0);
  EXPECT_NE(test::readFile(dir / "s.svg").find("summarised"), std::string::npos);
  const Outcome full = render("--synthetic star:8 --full --format svg --out " + (dir / "f.svg").string());
  ASSERT_EQ(full.code, 0) << full.err;
  EXPECT_EQ(test::readFile(dir / "f.svg").find("summarised"), std::string::npos);
  EXPECT_NE(test::readFile(dir / "f.svg").find(">n134<"), std::string::npos) << "the last node drawn";
  EXPECT_NE(full.err.find("drawing all 135 nodes"), std::string::npos) << full.err;
  const Outcome huge = render("--synthetic complete:12 --full --out " + (dir / "h.png").string());
  EXPECT_EQ(huge.code, 2);
  EXPECT_NE(huge.err.find("a full drawing can show legibly"), std::string::npos) << huge.err;
}

TEST(CliRender, SizeAndTreeAlone) {
  const auto dir = test::tempDir();
  ASSERT_EQ(render(simple() + " --highlight best --width 1920 --height 1080 --out " + (dir / "a.png").string()).code, 0);
  const auto a = render::readPng((dir / "a.png").string());
  EXPECT_EQ(a.width, 1920);
  EXPECT_EQ(a.height, 1080);
  ASSERT_EQ(render(simple() + " --tree recover:cap+stick,receptacle,handle --out " + (dir / "t.png").string()).code, 0);
  ASSERT_EQ(render("--synthetic complete:9 --highlight best --out " + (dir / "s.png").string()).code, 0);
}

// A product that does not plan is drawn as far as its graph goes, the
// subassemblies that cannot be taken apart marked "stuck": a chain of three
// caps whose overrides glue what is left after either end comes off; and
// two caps in one place, which cannot be split at all (one card).
TEST(CliRender, ProductWithoutAPlanIsDrawnWithWhatIsStuck) {
  const auto dir = test::tempDir();
  test::writeChain(dir, test::gluedChainSplits());
  const std::string chain = (dir / "chain").string();
  ASSERT_EQ(render(chain + " --out " + (dir / "chain.svg").string()).code, 0);
  const std::string svg = test::readFile(dir / "chain.svg");
  EXPECT_NE(svg.find("chain: no assembly plan"), std::string::npos);
  EXPECT_NE(svg.find("no plan: the stuck cards cannot be taken apart (at fault: a+b)"), std::string::npos);
  std::size_t stuck = 0;
  for (std::size_t at = svg.find(">stuck<"); at != std::string::npos; at = svg.find(">stuck<", at + 1)) ++stuck;
  EXPECT_EQ(stuck, 2u) << "a+b and b+c";
  ASSERT_EQ(render(chain + " --out " + (dir / "chain.png").string()).code, 0);
  EXPECT_GT(render::readPng((dir / "chain.png").string()).width, 300);
  EXPECT_EQ(render(chain + " --tree best --out " + (dir / "best.png").string()).code, 3);
  EXPECT_FALSE(std::filesystem::exists(dir / "best.png"));

  std::filesystem::create_directories(dir / "twins");
  std::filesystem::copy(test::simpleProductDir() / "meshes", dir / "twins" / "meshes");
  test::writeFile(dir / "twins" / "product.json", R"({"name": "twins",
    "parts": [{"name": "a", "mesh": "meshes/cap.obj"}, {"name": "b", "mesh": "meshes/cap.obj"}],
    "liaisons": [{"parts": ["a", "b"], "joint": {"type": "rigid"}, "operation": "screw"}]})");
  const Outcome twins = render((dir / "twins").string() + " --out " + (dir / "twins.svg").string());
  ASSERT_EQ(twins.code, 0) << twins.err;
  EXPECT_NE(twins.err.find("a and b interpenetrate"), std::string::npos) << twins.err;  // why, on standard error
  const std::string one = test::readFile(dir / "twins.svg");
  EXPECT_NE(one.find("(at fault: a+b)"), std::string::npos);
  EXPECT_NE(one.find(">stuck<"), std::string::npos);
}

TEST(CliRender, BadInputExitsTwoAndKeepsTheOldFile) {
  const auto dir = test::tempDir();
  const auto out = dir / "keep.png";
  test::writeFile(out, "old");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--highlight nonsense", "expected best, N (the N-th cheapest plan), release:PART"},
      {"--highlight tree:0,99", "no hyperarc h99"},
      {"--highlight tree:0", "unsplit"},
      {"--highlight tree:0,7,14,3", "two hyperarcs split"},
      {"--highlight release:bolt", "unknown part \"bolt\""},
      {"--highlight recover:cap+handle,stick,receptacle", "not a node of the AND/OR graph"},
      {"--tree recover:cap,stick", "leaves out"},
      {"--format jpeg", "unknown format \"jpeg\""},
      {"--width 9000", "--width"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome r = render(simple() + " " + args + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(test::readFile(out), "old") << args;
  }
  // A missing folder is made, as mkdir -p would.
  const Outcome nodir = render(simple() + " --out " + (dir / "no" / "such" / "x.png").string());
  EXPECT_EQ(nodir.code, 0) << nodir.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "no" / "such" / "x.png"));
  std::filesystem::remove_all(dir / "no");
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "a temporary file was left";
}

}  // namespace
}  // namespace asmplan
