// The named scenes (app/Scenes.hpp): each is drawn by its own asmplan
// command line, as a user would run it, and what it writes is compared with
// its golden: a PNG pixel by pixel (tests/support/GoldenImage.hpp), any
// other file byte for byte. With ASMPLAN_UPDATE_GOLDENS=1 the goldens are
// replaced instead (scripts/update-goldens).
#include <cstdlib>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "app/Scenes.hpp"
#include "tests/support/GoldenImage.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan::app {
// A scene in a test's name: its command line.
void PrintTo(const Scene& s, std::ostream* os) { *os << s.commandLine(s.output); }
}  // namespace asmplan::app

namespace asmplan {
namespace {

namespace fs = std::filesystem;
using app::Scene;

bool updating() {
  const char* u = std::getenv("ASMPLAN_UPDATE_GOLDENS");
  return u && std::string(u) == "1";
}

class SceneGolden : public ::testing::TestWithParam<Scene> {};

TEST_P(SceneGolden, ItsCommandDrawsItsGolden) {
  const Scene& s = GetParam();
  const fs::path dir = test::tempDir();
  // From the repository's root, where the scenes' paths start.
  const std::string cmd = "cd " + test::sourceRoot().string() + " && " + ASMPLAN_BINARY + " " +
                          s.arguments((dir / s.output).string()) + " > " + (dir / "log").string() + " 2>&1";
  ASSERT_EQ(test::shell(cmd), 0) << s.commandLine(s.output) << "\n" << test::readFile(dir / "log");
  for (const auto& g : s.goldens) {
    const fs::path written = dir / g.file, golden = test::sourceRoot() / g.golden;
    ASSERT_TRUE(fs::exists(written)) << s.name << " wrote no " << g.file;
    if (golden.extension() == ".png" && golden.parent_path() == test::sourceRoot() / "tests" / "golden") {
      EXPECT_TRUE(test::matchesGolden(render::readPng(written.string()), golden.stem().string()));
    } else if (updating()) {
      fs::copy_file(written, golden, fs::copy_options::overwrite_existing);
    } else {
      EXPECT_EQ(test::readFile(written), test::readFile(golden)) << g.file << " differs from " << g.golden;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneGolden, ::testing::ValuesIn(app::goldenScenes()),
                         [](const ::testing::TestParamInfo<Scene>& info) {
                           std::string n;
                           for (char c : info.param.name) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

// Every golden image belongs to a scene or to a test that draws it from
// code (the renderer's parts alone), and no two scenes share a golden.
TEST(Scenes, EveryGoldenHasOneOwner) {
  std::set<std::string> owned;
  for (const Scene& s : app::goldenScenes())
    for (const auto& g : s.goldens) EXPECT_TRUE(owned.insert(g.golden).second) << g.golden << " twice";
  const std::set<std::string> drawnFromCode{"tests/golden/simple-thumbnail.png", "tests/golden/actions-chart.png"};
  for (const auto& e : fs::directory_iterator(test::sourceRoot() / "tests" / "golden")) {
    if (e.path().extension() != ".png") continue;
    const std::string rel = "tests/golden/" + e.path().filename().string();
    EXPECT_TRUE(owned.count(rel) + drawnFromCode.count(rel) == 1) << rel << " has no scene";
  }
}

TEST(Scenes, CommandLinesQuoteWhatAShellWouldSplit) {
  EXPECT_EQ(app::shellWord("assets/products/simple"), "assets/products/simple");
  EXPECT_EQ(app::shellWord("cap+stick+receptacle"), "cap+stick+receptacle");
  EXPECT_EQ(app::shellWord("tree:0,7,14"), "\"tree:0,7,14\"");
  EXPECT_EQ(app::shellWord("simple: tree 1 (cost 11)"), "\"simple: tree 1 (cost 11)\"");
  EXPECT_EQ(app::shellWord("it's $5"), "'it'\\''s $5'");
  EXPECT_EQ(app::shellWord(""), "\"\"");
  const Scene s = app::renderScene("x", {"my product"}, {{"best", "release:stick"}, ""}, "a title");
  EXPECT_EQ(s.commandLine("x.png"),
            "asmplan render \"my product\" --highlight best --highlight \"release:stick\" --title \"a title\" --out x.png");
}

TEST(Scenes, CommandLinesBreakBeforeAWord) {
  const Scene s = app::scheduleChartScene("c", {"p"}, "a|b", "a-b < b-c");
  EXPECT_EQ(s.commandLine("c.png"), "asmplan schedule p --fixed \"a|b\" --precedence \"a-b < b-c\" --chart c.png");
  EXPECT_EQ(s.commandLines("c.png", "--precedence"),
            (std::vector<std::string>{"asmplan schedule p --fixed \"a|b\" \\", "    --precedence \"a-b < b-c\" --chart c.png"}));
  EXPECT_EQ(s.commandLines("c.png", "--absent"), std::vector<std::string>{s.commandLine("c.png")});
}

}  // namespace
}  // namespace asmplan
