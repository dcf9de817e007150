// asmplan._render: the pictures of the Python module (docs/python.md,
// "Pictures"), a second extension with the renderer (OSG on OSMesa,
// Graphviz), which asmplan loads at the first picture asked for, so that
// `import asmplan` does not load the renderer's two hundred libraries. It
// takes the Graph objects of asmplan._asmplan (one pybind11 type registry
// for both modules).
#include <cctype>
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "app/AnimationRequest.hpp"
#include "app/DiagramRequest.hpp"
#include "app/python/Handles.hpp"
#include "core/support/InputError.hpp"
#include "render/diagram/Diagram.hpp"
#include "render/gl/RenderError.hpp"
#include "render/video/AnimationExport.hpp"

namespace py = pybind11;

namespace asmplan::python {

namespace {

struct Drawing {
  render::DiagramOptions options;
  std::string reason;  // a named plan that does not exist
};

Drawing drawing(const GraphHandle& g, const std::vector<std::string>& highlights, const std::string& tree, int width,
                int height, int antialias, bool thumbnails, bool fitThumbnails, bool full, const std::string& title) {
  if (antialias < 1 || antialias > 4) throw py::value_error("antialias: must be from 1 to 4, got " + std::to_string(antialias));
  for (int v : {width, height})
    if (v != 0 && (v < 64 || v > 8192)) throw py::value_error("width and height: from 64 to 8192 pixels, or 0, not " + std::to_string(v));
  Drawing d;
  app::DiagramRequest request{highlights, tree};
  d.options = app::diagramOptions(*g.graph, g.product(), request, d.reason);
  d.options.width = width;
  d.options.height = height;
  d.options.antialias = antialias;
  d.options.thumbnails = thumbnails;
  d.options.fitThumbnails = fitThumbnails;
  d.options.full = full;
  if (!title.empty()) d.options.title = title;
  if (!d.reason.empty()) throw std::runtime_error(d.reason);
  return d;
}

struct Animation {
  app::AnimationScene scene;
  render::AnimationOptions options;
};

Animation animation(const GraphHandle& g, const std::string& plan, int width, int height, double fps,
                    double durationScale, int antialias, bool orbit, const std::string& layout, bool overlay) {
  const Product& p = g.product();
  if (!p.hasGeometry) throw InputError(p.sourceFile, "", "this product has no geometry (meshes) to animate");
  if (width < 64 || width > 4096 || height < 64 || height > 4096)
    throw py::value_error("width and height: from 64 to 4096 pixels, not " + std::to_string(width) + "x" +
                          std::to_string(height));
  if (!(fps >= 1 && fps <= 120)) throw py::value_error("fps: must be from 1 to 120");
  if (!(durationScale >= 0.1 && durationScale <= 10)) throw py::value_error("duration_scale: must be from 0.1 to 10");
  if (antialias < 1 || antialias > 4) throw py::value_error("antialias: must be from 1 to 4");
  if (layout != "3d" && layout != "split") throw py::value_error("layout: \"" + layout + "\" is neither 3d nor split");
  Animation a;
  StoryboardOptions so;
  so.durationScale = durationScale;
  a.scene = app::animationScene(*g.graph, p, plan, so);
  if (!a.scene.reason.empty()) throw std::runtime_error(p.name + ": " + a.scene.reason);
  a.options.width = width;
  a.options.height = height;
  a.options.fps = fps;
  a.options.antialias = antialias;
  a.options.orbit = orbit;
  a.options.overlay = overlay;
  a.options.split = layout == "split";
  a.options.title = a.scene.title;
  return a;
}

// The image's pixels as a height x width x 4 array over its own memory.
py::array rgbaArray(std::unique_ptr<render::Image> image) {
  const std::vector<py::ssize_t> shape{image->height, image->width, 4};
  auto* raw = image.release();
  py::capsule owner(raw, [](void* p) { delete static_cast<render::Image*>(p); });
  return py::array_t<std::uint8_t>(shape, raw->rgba.data(), owner);
}

render::DiagramFormat formatOf(const std::string& f) {
  if (f == "png") return render::DiagramFormat::Png;
  if (f == "svg") return render::DiagramFormat::Svg;
  if (f == "dot") return render::DiagramFormat::Dot;
  throw py::value_error("format: \"" + f + "\" is none of png, svg, dot");
}

}  // namespace

}  // namespace asmplan::python

PYBIND11_MODULE(_render, m) {
  using namespace asmplan;
  using namespace asmplan::python;
  m.doc() = "asmplan's pictures: the AND/OR diagram and its trees (loaded at the first picture)";
  py::register_exception<render::RenderError>(m, "RenderError", PyExc_RuntimeError);
  py::module_::import("asmplan._asmplan");  // the Graph type, and InputError's translation
  m.def(
      "diagram",
      [](const GraphHandle& g, const std::vector<std::string>& highlights, const std::string& tree, int width,
         int height, int antialias, bool thumbnails, bool fitThumbnails, bool full, const std::string& title,
         const std::string& format) {
        const Drawing d = drawing(g, highlights, tree, width, height, antialias, thumbnails, fitThumbnails, full, title);
        const auto f = formatOf(format);
        std::string bytes;
        {
          py::gil_scoped_release released;
          bytes = render::renderDiagram(g.product(), *g.graph, d.options, f);
        }
        return py::bytes(bytes);
      },
      py::arg("graph"), py::arg("highlights"), py::arg("tree"), py::arg("width"), py::arg("height"),
      py::arg("antialias"), py::arg("thumbnails"), py::arg("fit_thumbnails"), py::arg("full"), py::arg("title"),
      py::arg("format"));
  m.def(
      "diagram_rgba",
      [](const GraphHandle& g, const std::vector<std::string>& highlights, const std::string& tree, int width,
         int height, int antialias, bool thumbnails, bool fitThumbnails, bool full, const std::string& title) {
        const Drawing d = drawing(g, highlights, tree, width, height, antialias, thumbnails, fitThumbnails, full, title);
        auto image = std::make_unique<render::Image>();
        {
          py::gil_scoped_release released;
          *image = render::renderDiagramImage(g.product(), *g.graph, d.options);
        }
        return rgbaArray(std::move(image));
      },
      py::arg("graph"), py::arg("highlights"), py::arg("tree"), py::arg("width"), py::arg("height"),
      py::arg("antialias"), py::arg("thumbnails"), py::arg("fit_thumbnails"), py::arg("full"), py::arg("title"));
  m.def(
      "animate",
      [](const GraphHandle& g, const std::string& out, const std::string& plan, int width, int height, double fps,
         double durationScale, int antialias, bool orbit, const std::string& layout, bool overlay) {
        const Animation a = animation(g, plan, width, height, fps, durationScale, antialias, orbit, layout, overlay);
        std::string ext = out.size() >= 4 ? out.substr(out.size() - 4) : "";
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        const render::AnimationOutput kind = ext == ".mp4"   ? render::AnimationOutput::Mp4
                                             : ext == ".gif" ? render::AnimationOutput::Gif
                                                             : render::AnimationOutput::Frames;
        if (kind == render::AnimationOutput::Mp4 && (width % 2 || height % 2))
          throw InputError("width/height", std::to_string(width) + "x" + std::to_string(height),
                           "an MP4 (H.264, yuv420p) needs an even width and height");
        std::optional<py::error_already_set> interrupted;
        render::ExportResult r;
        try {
          py::gil_scoped_release released;
          render::AnimationRenderer renderer(g.product(), *g.graph, a.scene.storyboard, a.options);
          r = render::exportAnimation(renderer, out, kind, [&](int, int) {
            py::gil_scoped_acquire held;
            if (PyErr_CheckSignals() != 0) {
              interrupted.emplace();
              throw std::runtime_error("interrupted");
            }
          });
        } catch (const std::runtime_error&) {
          if (interrupted) throw std::move(*interrupted);
          throw;
        }
        py::dict d;
        d["frames"] = r.frames;
        d["seconds"] = a.scene.storyboard.duration;
        d["codec"] = r.codec;
        return d;
      },
      py::arg("graph"), py::arg("out"), py::arg("plan"), py::arg("width"), py::arg("height"), py::arg("fps"),
      py::arg("duration_scale"), py::arg("antialias"), py::arg("orbit"), py::arg("layout"), py::arg("overlay"));
  for (const bool png : {true, false})
    m.def(
        png ? "frame" : "frame_rgba",
        [png](const GraphHandle& g, std::optional<double> at, const std::string& plan, int width, int height,
              int antialias, bool orbit, const std::string& layout, bool overlay) -> py::object {
          const Animation a = animation(g, plan, width, height, 30, 1, antialias, orbit, layout, overlay);
          const double t = at.value_or(a.scene.storyboard.duration);
          if (!(t >= 0 && t <= a.scene.storyboard.duration))
            throw py::value_error("at: from 0 to the animation's " + std::to_string(a.scene.storyboard.duration) +
                                  " s");
          auto image = std::make_unique<render::Image>();
          {
            py::gil_scoped_release released;
            render::AnimationRenderer renderer(g.product(), *g.graph, a.scene.storyboard, a.options);
            *image = renderer.frame(t);
          }
          if (png) return py::bytes(render::encodePng(*image));
          return rgbaArray(std::move(image));
        },
        py::arg("graph"), py::arg("at"), py::arg("plan"), py::arg("width"), py::arg("height"),
        py::arg("antialias"), py::arg("orbit"), py::arg("layout"), py::arg("overlay"));
}
