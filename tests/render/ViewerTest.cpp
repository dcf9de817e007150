// The headless viewer: the tour script's screenshots against their goldens,
// and script errors that exit 2 naming the line.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "app/ViewerScript.hpp"
#include "core/InputError.hpp"
#include "render/Image.hpp"
#include "tests/support/GoldenImage.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string view(const std::string& script, const std::filesystem::path& out, const std::filesystem::path& err) {
  return std::string(ASMPLAN_BINARY) + " view " + test::simpleProductDir().string() + " --script " + script +
         " --out " + out.string() + " > /dev/null 2> " + err.string();
}

TEST(Viewer, TourScreenshotsMatchTheirGoldens) {
  const auto dir = test::tempDir();
  const std::string script = (test::sourceRoot() / "tests/scripts/simple-tour.view").string();
  ASSERT_EQ(shell(view(script, dir / "shots", dir / "err")), 0) << test::readFile(dir / "err");
  for (const std::string name : {"best-plan", "third-plan", "release-stick", "recover", "node-3", "explain-stick", "schedule"}) {
    const auto img = render::readPng((dir / "shots" / (name + ".png")).string());
    EXPECT_EQ(img.width, 1280);
    EXPECT_TRUE(test::matchesGolden(img, "view-" + name));
  }
}

TEST(Viewer, ScriptErrorsNameTheLine) {
  auto message = [](const std::string& text) {
    try {
      app::parseViewerScript(text, "tour.view");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("plan 1\n\nfly away\n").find("tour.view: line 3: unknown action \"fly\""), std::string::npos);
  EXPECT_NE(message("plan zero").find("line 1"), std::string::npos);
  EXPECT_NE(message("play -1").find("play SECONDS"), std::string::npos);
  EXPECT_NE(message("size 10 10").find("64 to 4096"), std::string::npos);
  EXPECT_NE(message("break cap+stick").find("break BLOCK into CONFIG"), std::string::npos);
  EXPECT_NE(message("screenshot ../x").find("no '/'"), std::string::npos);
  EXPECT_EQ(message("# comment\nplan 2  # the second\nclick n3\nexplain a|b\n"), "accepted");
  // Errors found when the script runs name the line too, and exit 2.
  const auto dir = test::tempDir();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"plan 1\nrelease bolt\n", "line 2: unknown part \"bolt\""},
      {"plan 99\n", "line 1: plan 99: the product has only"},
      {"click n40\n", "line 1: no node n40"},
      {"break cap+handle into cap,handle\n", "line 1: cap+handle is not a subassembly"},
      {"teleport\n", "line 1: unknown action"},
      {"schedule cap,stick\n", "line 1"},
  };
  for (const auto& [text, want] : cases) {
    test::writeFile(dir / "s.view", text);
    EXPECT_EQ(shell(view((dir / "s.view").string(), dir / "out", dir / "err")), 2) << text;
    EXPECT_NE(test::readFile(dir / "err").find(want), std::string::npos) << text << ": " << test::readFile(dir / "err");
  }
}

}  // namespace
}  // namespace asmplan
