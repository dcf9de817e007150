// asmplan render PRODUCT --out FILE [--highlight SPEC]... [--tree SPEC]
//                [--width W] [--height H] [--format png|svg|dot] [--no-thumbnails] [--title T]
#include <cctype>
#include <filesystem>
#include <iostream>

#include "app/BuildMessage.hpp"
#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/OutputTarget.hpp"
#include "app/NumberCheck.hpp"
#include "app/GraphSession.hpp"
#include "app/DiagramRequest.hpp"
#include "core/support/ByteSize.hpp"
#include "core/support/InputError.hpp"
#include "core/search/NoPlanReason.hpp"
#include "core/counting/StateGraph.hpp"
#include "render/diagram/Diagram.hpp"
#include "render/gl/Image.hpp"
#include "render/diagram/StateGraphDiagram.hpp"

namespace asmplan::app {

namespace {

struct RenderOptions {
  GraphSession session;
  std::string out, format, tree, title;
  std::vector<std::string> highlights;
  int width = 0, height = 0, antialias = 2;
  bool noThumbnails = false, fitThumbnails = false, full = false, states = false;
};

render::DiagramFormat formatOf(const std::string& format, const std::string& out) {
  std::string f = format;
  if (f.empty()) {
    const std::string ext = std::filesystem::path(out).extension().string();
    f = ext.empty() ? "png" : ext.substr(1);
  }
  for (char& c : f) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));  // .PNG too
  if (f == "png") return render::DiagramFormat::Png;
  if (f == "svg") return render::DiagramFormat::Svg;
  if (f == "dot") return render::DiagramFormat::Dot;
  throw InputError(format.empty() ? "--out" : "--format", format.empty() ? out : format,
                   "unknown format \"" + f + "\" (png, svg or dot)");
}

// --states: the graph of assembly states, as a PNG.
int renderStates(const AndOrGraph& g, const RenderOptions& opts) {
  const auto states = buildStateGraph(g, render::kMaxDrawnStates);
  if (!states)
    throw InputError("--states", "", "the graph of assembly states has more than " +
                                         std::to_string(render::kMaxDrawnStates) +
                                         " configurations, too many to draw (asmplan count gives their number)");
  render::StateGraphDiagramOptions o;
  o.title = opts.title;
  o.antialias = opts.antialias;
  writeOutput(opts.out, render::encodePng(render::renderStateGraphImage(g, *states, o)));
  return kOk;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto opts = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand("render", "draw the AND/OR graph (or one plan) as a diagram: PNG, SVG or DOT");
  opts->session.addTo(sub);
  sub->add_option("-o,--out", opts->out, "the file to write (its extension gives the format), or - for standard output")
      ->required();
  sub->add_option("--highlight", opts->highlights,
                  "highlight trees: best, release:PART[+PART], recover:CONFIG, tree:IDS (repeatable)");
  sub->add_option("--tree", opts->tree, "draw one plan alone: best, release:PART, recover:CONFIG or tree:IDS");
  checkNumber(sub->add_option("--width", opts->width, "image width in pixels (default: from the layout)"), 64, 8192,
              true, "PIXELS");
  checkNumber(sub->add_option("--height", opts->height, "image height in pixels"), 64, 8192, true, "PIXELS");
  checkNumber(sub->add_option("--antialias", opts->antialias, "supersampling factor: 1 (off) to 4")->capture_default_str(),
              1, 4, true, "N");
  sub->add_option("--format", opts->format, "png, svg or dot (default: from --out)");
  sub->add_flag("--no-thumbnails", opts->noThumbnails, "cards without the pictures of the subassemblies");
  sub->add_flag("--full", opts->full,
                "draw every node and hyperarc of a large graph (up to 2000 nodes and 8000 hyperarcs), not the summary");
  sub->add_flag("--fit-thumbnails", opts->fitThumbnails,
                "each picture fills its card (default: one scale for all, the whole product's)");
  sub->add_option("--title", opts->title, "the diagram's title");
  sub->add_flag("--states", opts->states, "draw the graph of assembly states instead (PNG; small products)")
      ->excludes("--highlight")
      ->excludes("--tree");
  return {sub, [opts]() -> int {
            const render::DiagramFormat format = formatOf(opts->format, opts->out);
            if (opts->states && format != render::DiagramFormat::Png)
              throw InputError(opts->format.empty() ? "--out" : "--format",
                               opts->format.empty() ? opts->out : opts->format,
                               "the graph of assembly states is drawn as PNG only");
            checkOutputTarget(opts->out);  // before building and drawing, which can take long
            GraphSession& s = opts->session;
            // A product that does not plan is drawn all the same, as far as
            // its graph goes (the whole product alone when it cannot be
            // taken apart at all), what is at fault tinted.
            const int rc = s.build();
            const bool unsplit = rc == kNoPlan && s.built.status == BuildStatus::NotAssemblable;
            if (rc != kOk && !unsplit) return rc;
            const Product& p = s.analysis->product();
            const AndOrGraph whole = unsplit ? wholeProductGraph(p, s.analysis->directions()) : AndOrGraph{};
            const AndOrGraph& g = unsplit ? whole : s.built.graph;
            if (opts->states) return unsplit ? rc : renderStates(g, *opts);
            std::string reason;
            render::DiagramOptions o = diagramOptions(g, p, {opts->highlights, opts->tree}, reason);
            if (!reason.empty()) {
              std::cerr << "asmplan: " << p.name << ": " << reason << "\n";
              return kNoPlan;
            }
            const std::string noPlan = unsplit ? buildMessage(s.built) : noPlanReason(p, g);
            if (!noPlan.empty() && o.highlights.size() < render::kMaxHighlights) {
              render::DiagramHighlight h;
              h.marked = stuckNodes(g);
              const PartSet fault = noPlanParts(*s.analysis, s.built);
              h.name = "no plan: the stuck cards cannot be taken apart" +
                       (fault.any() ? " (at fault: " + p.partSetName(fault) + ")" : std::string());
              o.highlights.push_back(h);
              if (opts->title.empty()) o.title = p.name + ": no assembly plan";
            }
            if (!opts->title.empty()) o.title = opts->title;
            o.thumbnails = !opts->noThumbnails;
            o.fitThumbnails = opts->fitThumbnails;
            o.full = opts->full;
            if (opts->full && (g.nodeCount() > render::kMaxFullNodes || g.hyperarcCount() > render::kMaxFullHyperarcs))
              throw InputError("--full", "",
                               "the graph has " + std::to_string(g.nodeCount()) + " nodes and " +
                                   std::to_string(g.hyperarcCount()) + " hyperarcs, more than the " +
                                   std::to_string(render::kMaxFullNodes) + " and " +
                                   std::to_string(render::kMaxFullHyperarcs) +
                                   " a full drawing can show legibly (Graphviz would take minutes): draw the summary, "
                                   "or one plan with --tree");
            if (opts->full && g.nodeCount() > render::kMaxDrawnNodes) {
              // Up front: the memory of the cards' pictures and of the image (at most 8192 pixels a side).
              const double thumbs = format == render::DiagramFormat::Dot ? 0 : static_cast<double>(g.nodeCount()) * 126 * 126 * 4;
              const double image =
                  format == render::DiagramFormat::Png ? 8192.0 * 8192 * 4 * opts->antialias * opts->antialias : 0;
              std::cerr << "asmplan: " << p.name << ": drawing all " << g.nodeCount() << " nodes and "
                        << g.hyperarcCount() << " hyperarcs: up to about " << byteSizeText(thumbs + image)
                        << " of memory; Graphviz takes longer the larger the graph (minutes near 2000 nodes)\n";
            }
            o.width = opts->width;
            o.height = opts->height;
            o.antialias = opts->antialias;
            const std::string bytes = render::renderDiagram(p, g, o, format);
            writeOutput(opts->out, bytes, noPlan.empty() ? "" : " (no plan: the cards marked stuck cannot be taken apart)");
            return kOk;
          }};
}

}  // namespace asmplan::app
