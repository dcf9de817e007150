// asmplan animate PRODUCT --plan best|N|release:PART|recover:CONFIG|tree:IDS --out FILE.mp4|FILE.gif|DIR/|FILE.png
//                 [--at SECONDS] [--fps N] [--width W] [--height H] [--duration-scale X] [--orbit] [--no-overlay] [--antialias N]
//                 [--layout 3d|split] [--camera iso|front|top|side|AZIMUTH,ELEVATION]
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/AnimationRequest.hpp"
#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/GraphSession.hpp"
#include "app/NumberCheck.hpp"
#include "app/ProgressLine.hpp"
#include "app/StopSignal.hpp"
#include "app/WrapText.hpp"
#include "core/support/AtomicFile.hpp"
#include "core/support/FileKinds.hpp"
#include "core/support/InputError.hpp"
#include "core/search/NoPlanReason.hpp"
#include "render/gl/Image.hpp"
#include "render/video/AnimationExport.hpp"

namespace asmplan::app {

namespace {

struct AnimateOptions {
  GraphSession session;
  std::string plan = "best", out, broken;
  double fps = 30, durationScale = 1;
  std::optional<double> at;  // FILE.png: the time of its one frame (default: the end)
  int width = 1280, height = 720, antialias = 2;
  bool orbit = false, noOverlay = false;
  std::string layout = "3d", camera = "iso";
};

// --camera iso|front|top|side|"AZIMUTH,ELEVATION": the way the camera looks
// (from the eye into the scene). The eye is at AZIMUTH degrees about the
// vertical from +x towards +y and ELEVATION degrees above the horizontal.
Eigen::Vector3d cameraDirection(const std::string& text) {
  if (text == "iso") return Eigen::Vector3d::Zero();  // the three-quarter view
  auto fromAngles = [](double azimuth, double elevation) {
    const double a = azimuth * M_PI / 180, e = elevation * M_PI / 180;
    return Eigen::Vector3d(-std::cos(e) * std::cos(a), -std::cos(e) * std::sin(a), -std::sin(e));
  };
  if (text == "front") return fromAngles(-90, 0);  // from -y
  if (text == "side") return fromAngles(0, 0);     // from +x
  if (text == "top") return fromAngles(0, 90);     // from +z, down
  const std::size_t comma = text.find(',');
  char* end = nullptr;
  if (comma != std::string::npos) {
    const std::string az = text.substr(0, comma), el = text.substr(comma + 1);
    const double a = std::strtod(az.c_str(), &end);
    const bool azOk = !az.empty() && end == az.c_str() + az.size();
    const double e = std::strtod(el.c_str(), &end);
    const bool elOk = !el.empty() && end == el.c_str() + el.size();
    if (azOk && elOk && std::isfinite(a) && std::isfinite(e)) {
      if (e < -90 || e > 90) throw InputError("--camera", "\"" + text + "\"", "the elevation is from -90 to 90 degrees");
      return fromAngles(a, e);
    }
  }
  throw InputError("--camera", "\"" + text + "\"",
                   "expected iso, front, top, side, or \"AZIMUTH,ELEVATION\" in degrees (\"30,20\")");
}

// Ctrl-C or a termination request stops the export between two frames; the
// temporary output is then removed, so nothing half-written remains.
struct Interrupted {};

// FILE.png: one frame, a still of the animation.
bool isStill(const std::string& out) { return lowerExtension(out) == ".png"; }

render::AnimationOutput outputOf(const std::string& out) {
  const std::string ext = lowerExtension(out);  // .MP4 too
  if (ext == ".mp4") return render::AnimationOutput::Mp4;
  if (ext == ".gif") return render::AnimationOutput::Gif;
  if (!out.empty() && (out.back() == '/' || ext.empty())) return render::AnimationOutput::Frames;
  throw InputError("--out", out, "write FILE.mp4, FILE.gif, a folder DIR/ for PNG frames, or FILE.png for one frame");
}

}  // namespace

Command addAnimateCommand(CLI::App& app) {
  auto opts = std::make_shared<AnimateOptions>();
  CLI::App* sub = app.add_subcommand("animate", "play a plan on the 3D product: MP4, GIF or PNG frames, headless");
  opts->session.addTo(sub);
  sub->add_option("--plan", opts->plan, "best, N (the N-th cheapest), release:PART[+PART], recover:CONFIG, tree:IDS, or none (the product as it is; with no plan, the parts at fault marked)")->capture_default_str();
  sub->add_option("--broken", opts->broken,
                  "recover: the block that fell apart into the configuration's blocks (default: the whole product)");
  sub->add_option("-o,--out", opts->out, "FILE.mp4, FILE.gif, DIR/ (PNG frames) or FILE.png (one frame, see --at)")
      ->required();
  checkNumber(sub->add_option("--at", opts->at, "with --out FILE.png: the time of the frame (default: the end)"), 0,
              1e6, false, "SECONDS");
  checkNumber(sub->add_option("--fps", opts->fps, "frames per second")->capture_default_str(), 1, 120, false, "FPS");
  checkNumber(sub->add_option("--width", opts->width, "frame width in pixels")->capture_default_str(), 64, 4096, true, "PIXELS");
  checkNumber(sub->add_option("--height", opts->height, "frame height in pixels")->capture_default_str(), 64, 4096, true, "PIXELS");
  checkNumber(sub->add_option("--duration-scale", opts->durationScale, "every step's duration multiplied by this")
                  ->capture_default_str(),
              0.1, 10, false, "FACTOR");
  checkNumber(sub->add_option("--antialias", opts->antialias, "supersampling factor: 1 (off) to 4")->capture_default_str(),
              1, 4, true, "N");
  sub->add_flag("--orbit", opts->orbit, "turn the view slowly about the vertical");
  sub->add_option("--layout", opts->layout, "3d, or split: the AND/OR diagram beside the 3D view")
      ->check(CLI::IsMember({"3d", "split"}))
      ->capture_default_str();
  sub->add_flag("--no-overlay", opts->noOverlay, "no caption, title or timeline");
  sub->add_option("--camera", opts->camera,
                  "iso (the three-quarter view), front, top, side, or \"AZIMUTH,ELEVATION\" in degrees")
      ->capture_default_str();
  return {sub, [opts]() -> int {
            catchStopSignals();
            const bool still = isStill(opts->out);
            if (opts->at && !still)
              throw InputError("--at", numberText(*opts->at), "one frame is a still: write it to --out FILE.png");
            const render::AnimationOutput kind = still ? render::AnimationOutput::Frames : outputOf(opts->out);
            if (still) checkOutputFile(opts->out);
            const Eigen::Vector3d view = cameraDirection(opts->camera);
            if (kind == render::AnimationOutput::Mp4 && (opts->width % 2 || opts->height % 2))
              throw InputError("--width/--height", std::to_string(opts->width) + "x" + std::to_string(opts->height),
                               "an MP4 (H.264, yuv420p) needs an even width and height");
            GraphSession& s = opts->session;
            const bool none = opts->plan == "none";
            // --plan none shows the product as it is, planned or not: with
            // no plan, the parts at fault marked and the reason beside.
            if (int rc = s.build(); rc != kOk && !(none && rc == kNoPlan)) return rc;
            const AndOrGraph& g = s.built.graph;
            const Product& p = s.analysis->product();
            if (!p.hasGeometry)
              throw InputError(p.sourceFile, "", "this product has no geometry (meshes) to animate");
            StoryboardOptions so;
            so.durationScale = opts->durationScale;
            AnimationScene scene;
            render::AnimationOptions ao;
            if (none) {
              scene.storyboard.duration = 4 * opts->durationScale;
              scene.storyboard.chains.resize(static_cast<std::size_t>(p.partCount()));
              const std::string why = noPlanReason(p, s.built);
              const PartSet marked = noPlanParts(*s.analysis, s.built);
              scene.title = why.empty() ? "the assembled product" : "no plan";
              scene.storyboard.title = scene.title;
              if (!why.empty()) {
                ao.panelTitle = marked.any() ? "no plan: " + p.partSetName(marked) + " (red)" : "no plan";
                ao.panel = wrapText(why, 60);
                if (marked.any()) ao.tints.push_back({marked, {0.85f, 0.1f, 0.1f}});
              }
            } else {
              scene = animationScene(g, p, opts->plan, so, opts->broken);
              if (!scene.reason.empty()) {
                std::cerr << "asmplan: " << p.name << ": " << scene.reason << "\n";
                return kNoPlan;
              }
            }
            const Storyboard& sb = scene.storyboard;
            ao.width = opts->width;
            ao.height = opts->height;
            ao.fps = opts->fps;
            ao.antialias = opts->antialias;
            ao.orbit = opts->orbit;
            ao.overlay = !opts->noOverlay;
            ao.split = opts->layout == "split";
            ao.title = scene.title;
            ao.viewDirection = view;
            if (still && opts->at && *opts->at > sb.duration)
              throw InputError("--at", numberText(*opts->at),
                               "after the end: the animation lasts " + numberText(sb.duration) + " s");
            try {
              if (stopRequested()) throw Interrupted{};
              render::AnimationRenderer animation(p, g, sb, ao);
              if (still) {
                const double t = opts->at.value_or(sb.duration);
                render::writePng(animation.frame(t), opts->out);
                std::cout << "wrote " << opts->out << ": the frame at " << numberText(t) << " s of "
                          << numberText(sb.duration) << " s\n";
                return kOk;
              }
              const auto started = std::chrono::steady_clock::now();
              auto elapsed = [&] {
                return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
              };
              ProgressLine line("animating");
              const auto r = render::exportAnimation(animation, opts->out, kind, [&](int done, int total) {
                if (stopRequested()) throw Interrupted{};
                char rate[48];
                std::snprintf(rate, sizeof rate, ", %.0f frames/s", done / std::max(elapsed(), 1e-6));
                line.update("frame " + std::to_string(done) + " of " + std::to_string(total) + rate,
                            total > 0 ? static_cast<double>(done) / total : -1);
              });
              const double took = elapsed();
              char timing[96];
              std::snprintf(timing, sizeof timing, " in %.1f s, %.0f frames/s", took, r.frames / std::max(took, 1e-6));
              std::cout << "wrote " << opts->out << ": " << r.frames << " frames, " << sb.duration << " s (" << r.codec
                        << ")" << timing << "\n";
            } catch (const Interrupted&) {
              std::cerr << "asmplan: animate: interrupted; nothing was written\n";
              return 128 + stopSignal();
            }
            return kOk;
          }};
}

}  // namespace asmplan::app
