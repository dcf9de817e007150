// asmplan view PRODUCT: the interactive viewer, in a window on the X
// display, or headless with --script FILE --out DIR, replaying a script of
// semantic actions (app/ViewerScript.hpp, docs/viewer.md). Both run the
// same Viewer and ViewerSession; a window only adds real input and a screen.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "app/BuildMessage.hpp"
#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/NumberCheck.hpp"
#include "app/GraphSession.hpp"
#include "app/StopSignal.hpp"
#include "app/ViewerScript.hpp"
#include "app/ViewerSession.hpp"
#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/support/InputError.hpp"
#include "core/search/NoPlanReason.hpp"
#include "render/viewer/ScreenWindow.hpp"
#include "render/viewer/Viewer.hpp"

namespace asmplan::app {

namespace {

struct ViewOptions {
  GraphSession session;
  std::string script, out;
  bool window = false;
  int antialias = 0;  // 0: 2 headless, 1 in a window
  int width = 1280, height = 720;
  std::size_t maxStates = 5000000;
};

std::string readText(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a folder, not a script");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read the script");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The --out folder this run created, removed on the way out if it holds
// nothing (the run failed before its first screenshot).
struct RemovedIfEmpty {
  std::string dir;
  ~RemovedIfEmpty() {
    std::error_code ec;
    if (!dir.empty() && std::filesystem::is_empty(dir, ec)) std::filesystem::remove(dir, ec);
  }
};

// Runs the viewer: actions from a script or from the panels, frames to the
// window or to screenshots.
class ViewerDriver {
 public:
  ViewerDriver(const Product& p, const AndOrGraph& g, ViewerSession& session, int width, int height, int antialias,
               render::ScreenWindow* window)
      : p_(p), g_(g), session_(session), antialias_(antialias), window_(window) {
    makeViewer(width, height);
  }

  render::Viewer& viewer() { return *viewer_; }

  // A new size: a new viewer (the panels' fonts follow the height), with
  // the same content and playhead.
  void makeViewer(int width, int height) {
    render::ViewerOptions o;
    o.width = width;
    o.height = height;
    o.antialias = antialias_;
    o.sidebar = true;
    const double t = viewer_ ? viewer_->time() : 0;
    viewer_ = std::make_unique<render::Viewer>(p_, g_, o);
    viewer_->setContent(session_.content());
    viewer_->setTime(t);
  }

  // Carries out an action of the script (size, play, mouse and screenshot
  // are the driver's own). Script errors propagate (exit 2).
  void run(const ScriptAction& a, const std::string& outDir) {
    switch (a.kind) {
      case ScriptAction::Size:
        if (window_) window_->resize(std::stoi(a.args[0]), std::stoi(a.args[1]));
        makeViewer(std::stoi(a.args[0]), std::stoi(a.args[1]));
        break;
      case ScriptAction::Play:
        viewer_->setTime(std::stod(a.args[0]));
        break;
      case ScriptAction::Mouse:
      case ScriptAction::Type:
      case ScriptAction::Key:
        replay(inputSteps(a));
        break;
      case ScriptAction::Screenshot: {
        const render::Image img = window_ ? (frame(), window_->grab()) : (viewer_->update(input_, 0), viewer_->render());
        render::writePng(img, (std::filesystem::path(outDir) / (a.args[0] + ".png")).string());
        break;
      }
      default:
        show(a, session_.apply(a));
        break;
    }
    if (window_) frame();
  }

  // One frame with this input: the panels' requests carried out, the frame
  // drawn (and shown, in a window).
  void frame(const render::ViewerInput& in, double dt) {
    viewer_->update(in, dt);
    for (const std::string& line : viewer_->takeRequests()) {
      if (line == "quit") {  // q or Escape
        quit_ = true;
        continue;
      }
      try {
        const auto actions = parseViewerScript(line, "the panels");
        for (const auto& a : actions) show(a, session_.apply(a));
      } catch (const InputError& e) {  // a panel's request cannot be done: say so, go on
        refuse(e.reason());
      } catch (const std::exception& e) {
        refuse(e.what());
      }
    }
    if (window_) window_->show(viewer_->render());
  }
  void frame() { frame(input_, 0); }

  // What the panels asked for cannot be done: the sidebar says why, the
  // view stays as it was.
  void refuse(const std::string& why) {
    render::ViewerContent c = viewer_->content();
    c.info = {"cannot do that: " + why};
    const double t = viewer_->time();
    viewer_->setContent(c);
    viewer_->setTime(t);
  }

  // The interactive loop: until the window is closed or a signal asks.
  void loop() {
    using Clock = std::chrono::steady_clock;
    auto last = Clock::now();
    int still = 0;  // frames since the last event
    while (!quit_ && !stopRequested() && window_->poll(input_)) {
      if (window_->width() != viewer_->width() || window_->height() != viewer_->height())
        makeViewer(std::max(window_->width(), 64), std::max(window_->height(), 64));
      const auto now = Clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      still = window_->changed() ? 0 : still + 1;
      if (still > 2 && !viewer_->playing()) {  // nothing moves: the frame shown stays right
        std::this_thread::sleep_for(std::chrono::milliseconds(15));
        continue;
      }
      frame(input_, std::min(dt, 0.25));
      // At most 60 frames a second; idle when nothing moves.
      const auto spent = Clock::now() - now;
      const auto budget = std::chrono::milliseconds(viewer_->playing() ? 16 : 30);
      if (spent < budget && !window_->pending()) std::this_thread::sleep_for(budget - spent);
    }
  }

 private:
  void show(const ScriptAction&, bool storyboardChanged) {
    const double t = viewer_->time();
    viewer_->setContent(session_.content());
    if (!storyboardChanged) viewer_->setTime(t);
  }

  // A mouse or keyboard action as frames of input, from the input as it is.
  std::vector<render::ViewerInput> inputSteps(const ScriptAction& a) const {
    std::vector<render::ViewerInput> steps;
    render::ViewerInput in = input_;
    in.wheel = 0;
    in.text.clear();
    auto at = [&](double x, double y) {
      in.mouseX = x, in.mouseY = y;
      steps.push_back(in);
    };
    if (a.kind == ScriptAction::Type) {
      in.text = a.args[0];
      steps.push_back(in);
      in.text.clear();
      steps.push_back(in);
      return steps;
    }
    if (a.kind == ScriptAction::Key) {
      const auto key = static_cast<std::size_t>(keyNamed(a.args[0]));
      for (int n = 0; n < std::stoi(a.args[1]); ++n) {
        in.keys[key] = true;
        steps.push_back(in);
        in.keys[key] = false;
        steps.push_back(in);
      }
      return steps;
    }
    const double x0 = std::stod(a.args[1]), y0 = std::stod(a.args[2]);
    if (a.args[0] == "click") {
      at(x0, y0);
      in.buttons[0] = true;
      at(x0, y0);
      in.buttons[0] = false;
      at(x0, y0);
    } else if (a.args[0] == "drag") {
      const double x1 = std::stod(a.args[3]), y1 = std::stod(a.args[4]);
      const std::size_t b = a.args[5] == "left" ? 0 : a.args[5] == "right" ? 1 : 2;
      at(x0, y0);
      in.buttons[b] = true;
      at(x0, y0);
      const int moves = 8;
      for (int k = 1; k <= moves; ++k) at(std::round(x0 + (x1 - x0) * k / moves), std::round(y0 + (y1 - y0) * k / moves));
      in.buttons[b] = false;
      at(x1, y1);
    } else {  // wheel
      at(x0, y0);
      in.wheel = std::stod(a.args[3]);
      at(x0, y0);
      in.wheel = 0;
      at(x0, y0);
    }
    return steps;
  }

  static render::ViewerKey keyNamed(const std::string& name) {
    using K = render::ViewerKey;
    static const std::vector<std::pair<std::string, K>> keys{
        {"Backspace", K::Backspace}, {"Delete", K::Delete}, {"Enter", K::Enter}, {"Left", K::Left}, {"Right", K::Right},
        {"Home", K::Home},           {"End", K::End},       {"Tab", K::Tab},     {"Escape", K::Escape}};
    for (const auto& [n, k] : keys)
      if (n == name) return k;
    return K::Escape;  // the script parser accepts only the names above
  }

  // Headless, each step is a frame; in a window, each step's changes go
  // through the X server and come back as events, a frame at a time.
  void replay(const std::vector<render::ViewerInput>& steps) {
    if (!window_) {
      for (const auto& s : steps) frame(s, 0);
      input_ = steps.back();
      return;
    }
    render::ViewerInput sent = input_;
    for (const auto& s : steps) {
      if (s.mouseX != sent.mouseX || s.mouseY != sent.mouseY)
        window_->sendMotion(static_cast<int>(s.mouseX), static_cast<int>(s.mouseY));
      for (int b = 0; b < 3; ++b)
        if (s.buttons[static_cast<std::size_t>(b)] != sent.buttons[static_cast<std::size_t>(b)])
          window_->sendButton(b == 0 ? 1 : b == 1 ? 3 : 2, s.buttons[static_cast<std::size_t>(b)]);
      for (int n = 0; n < static_cast<int>(std::abs(s.wheel)); ++n) {
        window_->sendButton(s.wheel > 0 ? 4 : 5, true);
        window_->sendButton(s.wheel > 0 ? 4 : 5, false);
      }
      for (std::size_t k = 0; k < s.keys.size(); ++k)
        if (s.keys[k] != sent.keys[k]) window_->sendKey(static_cast<render::ViewerKey>(k), s.keys[k]);
      if (!s.text.empty()) window_->sendText(s.text);
      sent = s;
      window_->sync();
      do {
        window_->poll(input_);
        frame(input_, 0);
      } while (window_->pending());
    }
  }

  const Product& p_;
  const AndOrGraph& g_;
  ViewerSession& session_;
  int antialias_;
  render::ScreenWindow* window_;
  std::unique_ptr<render::Viewer> viewer_;
  render::ViewerInput input_;
  bool quit_ = false;  // q or Escape was pressed
};

}  // namespace

Command addViewCommand(CLI::App& app) {
  auto opts = std::make_shared<ViewOptions>();
  CLI::App* sub = app.add_subcommand("view", "the interactive viewer: a window, or headless from a script of actions");
  opts->session.addTo(sub);
  sub->add_option("--script", opts->script, "replay these actions (docs/viewer.md); headless unless --window");
  sub->add_option("-o,--out", opts->out, "the folder for the script's screenshots");
  sub->add_flag("--window", opts->window, "with --script: replay it in a window on the X display");
  checkNumber(sub->add_option("--antialias", opts->antialias, "supersampling factor (default 2 headless, 1 in a window)"),
              1, 4, true, "N");
  checkNumber(sub->add_option("--width", opts->width, "the window's width in pixels (default 1280)"), 64, 4096, true,
              "PIXELS");
  checkNumber(sub->add_option("--height", opts->height, "the window's height in pixels (default 720)"), 64, 4096, true,
              "PIXELS");
  checkNumber(sub->add_option("--max-states", opts->maxStates,
                              "at most this many search states for one arrival order when scheduling")
                  ->capture_default_str(),
              1000, 2e8, true, "N");
  return {sub, [opts]() -> int {
            const bool scripted = !opts->script.empty(), windowed = !scripted || opts->window;
            if (scripted && opts->out.empty()) throw InputError("--out", "", "a script needs --out DIR for its screenshots");
            if (!scripted && !opts->out.empty()) throw InputError("--out", "", "screenshots come from a script: give --script FILE");
            const auto actions = scripted ? parseViewerScript(readText(opts->script), opts->script) : std::vector<ScriptAction>{};
            GraphSession& s = opts->session;
            // A product that does not plan is shown all the same: at rest,
            // the parts at fault in red, its graph as far as it goes (the
            // whole product alone when it cannot be taken apart at all).
            const int rc = s.build();
            const bool unsplit = rc == kNoPlan && s.built.status == BuildStatus::NotAssemblable;
            if (rc != kOk && !unsplit) return rc;
            const Product& p = s.analysis->product();
            const AndOrGraph whole = unsplit ? wholeProductGraph(p, s.analysis->directions()) : AndOrGraph{};
            const AndOrGraph& g = unsplit ? whole : s.built.graph;
            ViewerSession session(*s.analysis, g, scripted ? opts->script : std::string("the panels"), opts->maxStates);
            if (!session.hasPlan()) {
              const std::string why = unsplit ? buildMessage(s.built) : noPlanReason(p, g);
              if (!unsplit) std::cerr << "asmplan: no assembly plan exists for " << p.name << ": " << why << "\n";
              session.showNoPlan(why, noPlanParts(*s.analysis, s.built));
            }
            const int antialias = opts->antialias ? opts->antialias : windowed ? 1 : 2;
            RemovedIfEmpty createdOut;
            {
              std::optional<render::ScreenWindow> window;
              if (windowed) window.emplace(opts->width, opts->height, "asmplan view: " + p.name);
              // Only once the window is open: a failure before leaves nothing
              // behind; a script that fails before its first screenshot leaves
              // no empty folder either.
              if (std::error_code ec; scripted && !std::filesystem::is_directory(opts->out, ec)) {
                if (!std::filesystem::create_directories(opts->out, ec) || ec)
                  throw InputError("--out", "", "cannot create the folder " + opts->out + ": " +
                                                    (ec ? ec.message() : "a file of that name exists"));
                createdOut.dir = opts->out;
              }
              ViewerDriver driver(p, g, session, opts->width, opts->height, antialias, window ? &*window : nullptr);
              if (!scripted) {
                catchStopSignals();
                driver.loop();
                return stopRequested() ? 128 + stopSignal() : kOk;
              }
              if (window) driver.frame();
              int shots = 0;
              for (const auto& a : actions) {
                driver.run(a, opts->out);
                shots += a.kind == ScriptAction::Screenshot;
              }
              std::cout << "wrote " << shots << " screenshot" << (shots == 1 ? "" : "s") << " into " << opts->out << "\n";
              createdOut.dir.clear();  // kept
            }
            return kOk;
          }};
}

}  // namespace asmplan::app
