// The viewer (the tour and mouse scripts' screenshots are scenes, compared
// with their goldens in SceneGoldenTest.cpp): its keys and clicks, the windowed mode under Xvfb showing exactly what the headless one draws,
// and script errors that exit 2 naming the line.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/ViewerScript.hpp"
#include "app/ViewerSession.hpp"
#include "core/support/InputError.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/animation/Storyboard.hpp"
#include "render/gl/Image.hpp"
#include "render/viewer/Viewer.hpp"
#include "tests/support/GoldenImage.hpp"
#include "tests/support/SimpleProduct.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

using test::shell;

std::string view(const std::string& script, const std::filesystem::path& out, const std::filesystem::path& err) {
  return std::string(ASMPLAN_BINARY) + " view " + test::simpleProductDir().string() + " --script " + script +
         " --out " + out.string() + " > /dev/null 2> " + err.string();
}

// The interactive keys: q and Escape ask to quit, space plays and pauses,
// the arrows go from step to step, r resets; none of them while a text
// field has the keyboard.
TEST(Viewer, KeysQuitPlayStepAndReset) {
  const auto& g = test::simpleGraph();
  const auto& p = test::simpleAnalysis().product();
  render::ViewerOptions o;
  o.width = 640;
  o.height = 360;
  o.antialias = 1;
  o.sidebar = true;
  render::Viewer v(p, g, o);
  render::ViewerContent c;
  c.storyboard = assemblyStoryboard(g, p, bestAssemblyPlans(g, p, {}).plans.front());
  const auto& steps = c.storyboard.steps;
  v.setContent(c);
  auto press = [&](render::ViewerKey k) {
    render::ViewerInput in;
    in.keys[static_cast<std::size_t>(k)] = true;
    v.update(in, 0);
    v.update(render::ViewerInput{}, 0);
  };
  auto type = [&](const std::string& text) {
    render::ViewerInput in;
    in.text = text;
    v.update(in, 0);
    v.update(render::ViewerInput{}, 0);
  };
  v.update(render::ViewerInput{}, 0);
  press(render::ViewerKey::Right);
  EXPECT_DOUBLE_EQ(v.time(), steps[0].start);
  press(render::ViewerKey::Right);
  EXPECT_DOUBLE_EQ(v.time(), steps[1].start);
  press(render::ViewerKey::Left);
  EXPECT_DOUBLE_EQ(v.time(), steps[0].start);
  type(" ");
  EXPECT_TRUE(v.playing());
  type(" ");
  EXPECT_FALSE(v.playing());
  type("r");
  EXPECT_EQ(v.time(), 0);
  EXPECT_TRUE(v.takeRequests().empty());
  type("q");
  EXPECT_EQ(v.takeRequests(), std::vector<std::string>{"quit"});
  press(render::ViewerKey::Escape);
  EXPECT_EQ(v.takeRequests(), std::vector<std::string>{"quit"});
}

// The sidebar's fields say what is shown, whether a click or a script asked
// for it: after a scripted release, explanation, schedule or break, the
// panel's button asks for that same action again (not for the fields'
// defaults, the cap and the plan's first split).
TEST(Viewer, PanelsFollowScriptedActions) {
  const auto& g = test::simpleGraph();
  const auto& analysis = test::simpleAnalysis();
  app::ViewerSession session(analysis, g, "tour.view");
  render::ViewerOptions o;  // 1280x720, as the mouse script's coordinates
  o.antialias = 1;
  o.sidebar = true;
  render::Viewer v(analysis.product(), g, o);
  auto act = [&](const std::string& line) {
    for (const auto& a : app::parseViewerScript(line + "\n", "tour.view")) session.apply(a);
    v.setContent(session.content());
    v.update(render::ViewerInput{}, 0);
  };
  auto click = [&](double x, double y) {
    render::ViewerInput in;
    in.mouseX = x, in.mouseY = y;
    v.update(in, 0);
    in.buttons[0] = true;
    v.update(in, 0);
    in.buttons[0] = false;
    v.update(in, 0);
    return v.takeRequests();
  };
  using Lines = std::vector<std::string>;
  act("plan 1");
  act("release stick");
  EXPECT_EQ(click(230, 228), Lines{"release stick"});  // Release
  act("explain stick|cap+receptacle+handle");
  EXPECT_EQ(click(259, 444), Lines{"explain stick|cap+receptacle+handle"});  // Explain
  act("schedule random 7");
  const std::string drawn = session.content().info[0].substr(std::string("arrival order ").size());
  EXPECT_EQ(click(45, 390), Lines{"schedule " + drawn});  // Schedule: the order drawn
  act("break cap+stick+receptacle+handle into cap+stick,receptacle,handle");
  EXPECT_EQ(click(253, 309), Lines{"break cap+stick+receptacle+handle into cap+stick,receptacle,handle"});  // Break
}

// The window, on a virtual X server: the script's mouse actions travel
// through the X server (XTest) and its screenshots are read back from the
// window, and they equal the headless frames drawn without supersampling.
TEST(Viewer, WindowUnderXvfbShowsTheHeadlessFrames) {
  ASSERT_EQ(shell("command -v xvfb-run > /dev/null"), 0) << "xvfb-run is missing: scripts/install-deps installs xvfb";
  const auto dir = test::tempDir();
  const std::string script = (test::sourceRoot() / "tests/scripts/simple-mouse.view").string();
  const std::string window = "xvfb-run -a -s '-screen 0 1600x1000x24' " + std::string(ASMPLAN_BINARY) + " view " +
                             test::simpleProductDir().string() + " --window --script " + script + " --out " +
                             (dir / "window").string() + " > /dev/null 2> " + (dir / "err").string();
  ASSERT_EQ(shell(window), 0) << test::readFile(dir / "err");
  ASSERT_EQ(shell(view(script + " --antialias 1", dir / "headless", dir / "err")), 0) << test::readFile(dir / "err");
  for (const std::string name : {"mouse-plan-2", "mouse-orbit", "mouse-diagram", "mouse-node", "mouse-schedule", "keyboard-schedule", "keyboard-bad-break"}) {
    const auto a = render::readPng((dir / "window" / (name + ".png")).string());
    const auto b = render::readPng((dir / "headless" / (name + ".png")).string());
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    EXPECT_EQ(a.rgba, b.rgba) << name << ": the window shows other pixels than the headless viewer draws";
  }
  // The interactive loop on its own X server: it runs until Ctrl-C (exit 130).
  const std::string loop = "Xvfb -displayfd 3 -screen 0 1600x1000x24 3> " + (dir / "display").string() +
                           " 2> /dev/null & xpid=$!; for i in $(seq 50); do [ -s " + (dir / "display").string() +
                           " ] && break; sleep 0.1; done; DISPLAY=:$(cat " + (dir / "display").string() +
                           ") timeout --preserve-status -s INT 4 " + std::string(ASMPLAN_BINARY) + " view " +
                           test::simpleProductDir().string() + " 2> " + (dir / "err").string() +
                           "; code=$?; kill $xpid; exit $code";
  EXPECT_EQ(shell("bash -c '" + loop + "'"), 130) << test::readFile(dir / "err");
  EXPECT_EQ(test::readFile(dir / "err"), "");
  // Without an X display the window cannot open: exit 2, one clear line.
  const std::string none = "env -u DISPLAY " + std::string(ASMPLAN_BINARY) + " view " +
                           test::simpleProductDir().string() + " > /dev/null 2> " + (dir / "err").string();
  EXPECT_EQ(shell(none), 2);
  EXPECT_NE(test::readFile(dir / "err").find("cannot open the X display (DISPLAY is not set)"), std::string::npos)
      << test::readFile(dir / "err");
}

// A product without a plan is shown: the parts at fault in red, the reason
// in the panel and on standard error; explain works, plan says why not.
TEST(Viewer, ProductWithoutAPlanIsShownWithWhatIsStuck) {
  const auto dir = test::tempDir();
  test::writeChain(dir, test::gluedChainSplits());
  auto run = [&](const std::string& script) {
    test::writeFile(dir / "s.view", script);
    return shell(std::string(ASMPLAN_BINARY) + " view " + (dir / "chain").string() + " --script " +
                 (dir / "s.view").string() + " --out " + (dir / "shots").string() + " > /dev/null 2> " +
                 (dir / "err").string());
  };
  ASSERT_EQ(run("screenshot stuck\nexplain a|b\nscreenshot explain\n"), 0) << test::readFile(dir / "err");
  EXPECT_NE(test::readFile(dir / "err").find("no assembly plan exists for chain"), std::string::npos);
  auto red = [&](const std::string& name) {  // strongly red pixels in the 3D view, right of the sidebar
    const auto img = render::readPng((dir / "shots" / (name + ".png")).string());
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = img.width / 4; x < img.width * 5 / 8; ++x) {
        const std::uint8_t* px = img.at(x, y);
        n += px[0] > 120 && px[1] < 60 && px[2] < 60;
      }
    return n;
  };
  EXPECT_GT(red("stuck"), 10000) << "the parts at fault, a and b, are drawn in red";
  // Explain draws the blockers see-through, so fewer strongly red pixels.
  EXPECT_GT(red("explain"), 3000) << "b blocks a, drawn in red";
  EXPECT_EQ(run("plan 1\n"), 2);
  EXPECT_NE(test::readFile(dir / "err").find("s.view: line 1: the product has no assembly plan: every split"),
            std::string::npos)
      << test::readFile(dir / "err");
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
  EXPECT_NE(message("mouse click 10").find("mouse click X Y"), std::string::npos);
  EXPECT_NE(message("mouse drag 1 2 3 4 sideways").find("line 1"), std::string::npos);
  EXPECT_NE(message("mouse wheel 1 2 999").find("mouse wheel X Y N"), std::string::npos);
  EXPECT_EQ(message("mouse click 10 20\nmouse drag 1 2 3 4\nmouse drag 1 2 3 4 right\nmouse wheel 5 5 -2\n"), "accepted");
  EXPECT_NE(message("key Space").find("key Backspace|Delete"), std::string::npos);
  EXPECT_NE(message("key End 0").find("line 1"), std::string::npos);
  EXPECT_NE(message("type").find("type TEXT"), std::string::npos);
  EXPECT_EQ(message("type a,b c\nkey Backspace 3\nkey Enter\n"), "accepted");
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
      {"plan 1\nexplain cap|bolt\n", "line 2: unknown part \"bolt\""},
  };
  for (const auto& [text, want] : cases) {
    test::writeFile(dir / "s.view", text);
    EXPECT_EQ(shell(view((dir / "s.view").string(), dir / "out", dir / "err")), 2) << text;
    EXPECT_NE(test::readFile(dir / "err").find(want), std::string::npos) << text << ": " << test::readFile(dir / "err");
  }
}

}  // namespace
}  // namespace asmplan
