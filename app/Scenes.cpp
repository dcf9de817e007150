#include "app/Scenes.hpp"

namespace asmplan::app {

namespace {

constexpr const char* kSimple = "assets/products/simple";

// A scene that writes one PNG, compared with tests/golden/NAME.png.
Scene picture(const std::string& name, std::vector<std::string> words) {
  const std::string file = name + ".png";
  return {name, std::move(words), file, {{file, "tests/golden/" + file}}};
}

// A scene that writes a folder of screenshots: each shot SHOT.png is
// compared with tests/golden/PREFIX-SHOT.png.
Scene screenshots(const std::string& name, std::vector<std::string> words, const std::string& prefix,
                  const std::vector<std::string>& shots) {
  Scene s{name, std::move(words), "shots", {}};
  for (const auto& shot : shots) s.goldens.push_back({"shots/" + shot + ".png", "tests/golden/" + prefix + shot + ".png"});
  return s;
}

Scene still(const std::string& name, const std::string& plan, const std::vector<std::string>& options) {
  Scene s = animateScene(name, {kSimple}, plan, "", options);
  return picture(name, s.words);
}

}  // namespace

std::string shellWord(const std::string& word) {
  bool plain = !word.empty();
  for (char c : word)
    plain = plain && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      std::string("_./+-").find(c) != std::string::npos);
  if (plain) return word;
  if (word.find_first_of("\"$`\\!") == std::string::npos) return "\"" + word + "\"";
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Scene::arguments(const std::string& out) const {
  std::string line;
  for (const auto& w : words) line += shellWord(w) + " ";
  return line + outFlag + " " + shellWord(out);
}

std::vector<std::string> Scene::commandLines(const std::string& out, const std::string& breakBefore) const {
  std::vector<std::string> lines{"asmplan"};
  std::vector<std::string> all = words;
  all.insert(all.end(), {outFlag, out});
  for (const auto& w : all) {
    if (w == breakBefore) lines.back() += " \\", lines.emplace_back("   ");
    lines.back() += " " + shellWord(w);
  }
  return lines;
}

Scene renderScene(const std::string& name, const std::vector<std::string>& product, const DiagramRequest& r,
                  const std::string& title) {
  Scene s{name, {"render"}, name + ".png", {}};
  s.words.insert(s.words.end(), product.begin(), product.end());
  for (const auto& h : r.highlights) s.words.insert(s.words.end(), {"--highlight", h});
  if (!r.tree.empty()) s.words.insert(s.words.end(), {"--tree", r.tree});
  if (!title.empty()) s.words.insert(s.words.end(), {"--title", title});
  return s;
}

Scene animateScene(const std::string& name, const std::vector<std::string>& product, const std::string& plan,
                   const std::string& broken, const std::vector<std::string>& options) {
  Scene s{name, {"animate"}, name, {}};
  s.words.insert(s.words.end(), product.begin(), product.end());
  s.words.insert(s.words.end(), {"--plan", plan});
  if (!broken.empty()) s.words.insert(s.words.end(), {"--broken", broken});
  s.words.insert(s.words.end(), options.begin(), options.end());
  return s;
}

Scene scheduleChartScene(const std::string& name, const std::vector<std::string>& product,
                         const std::string& fixed, const std::string& precedence) {
  Scene s{name, {"schedule"}, name + ".png", {}};
  s.words.insert(s.words.end(), product.begin(), product.end());
  s.words.insert(s.words.end(), {"--fixed", fixed, "--precedence", precedence});
  s.outFlag = "--chart";
  return s;
}

const std::vector<Scene>& goldenScenes() {
  static const std::vector<Scene> scenes = [] {
    const std::vector<std::string> simple{kSimple};
    const std::string recover = "recover:cap+stick,receptacle,handle";
    const std::vector<std::string> small{"--width", "640", "--height", "360"};
    auto at = [&](const std::string& seconds) {
      std::vector<std::string> o = small;
      o.insert(o.end(), {"--at", seconds});
      return o;
    };
    std::vector<Scene> s;
    // The AND/OR diagram, its highlights and one tree alone (docs/rendering.md).
    s.push_back(picture("simple-best", renderScene("", simple, {{"best"}, ""}).words));
    s.push_back(picture("simple-release-stick", renderScene("", simple, {{"release:stick"}, ""}).words));
    s.push_back(picture("simple-recover", renderScene("", simple, {{recover}, ""}).words));
    s.push_back(picture("simple-best-tree", renderScene("", simple, {{}, "best"}).words));
    s.push_back(picture("chain5-tree", renderScene("", {"--synthetic", "chain:5"}, {{"tree:3,4,13,17"}, ""}).words));
    s.push_back(picture("simple-state-graph", {"render", kSimple, "--states"}));
    // Stills of the animations (docs/animation.md): midway through a join,
    // at the end of the release, after the fall.
    s.push_back(still("animate-best", "best", at("2.7")));
    s.push_back(still("animate-release-stick", "release:stick", at("6.075")));
    s.push_back(still("animate-recover", recover, at("2.1")));
    s.push_back(still("animate-split", "best", {"--width", "960", "--height", "540", "--layout", "split", "--at", "2.7"}));
    // The viewer's scripted tours (docs/viewer.md): by commands, and by the mouse and keys alone.
    s.push_back(screenshots("view-tour", {"view", kSimple, "--script", "tests/scripts/simple-tour.view"}, "view-",
                            {"best-plan", "third-plan", "release-stick", "recover", "node-3", "explain-stick", "schedule"}));
    s.push_back(screenshots("view-mouse", {"view", kSimple, "--script", "tests/scripts/simple-mouse.view"}, "view-",
                            {"mouse-plan-2", "mouse-orbit", "mouse-diagram", "mouse-node", "mouse-schedule",
                             "keyboard-schedule", "keyboard-bad-break"}));
    // The report's chart of Table IV (docs/paper), as `asmplan reproduce` writes it too.
    Scene chart = scheduleChartScene("table4-average-actions", simple, kSimpleFixedSequence, kSimplePrecedence);
    chart.goldens = {{chart.output, "docs/paper/" + chart.output}};
    s.push_back(chart);
    // The README's animation.
    Scene gif = animateScene("readme-animation", simple, "best", "", {"--width", "640", "--height", "360", "--fps", "15"});
    gif.output = "simple-best.gif";
    gif.goldens = {{"simple-best.gif", "docs/images/simple-best.gif"}};
    s.push_back(gif);
    return s;
  }();
  return scenes;
}

}  // namespace asmplan::app
