// asmplan view PRODUCT --script FILE --out DIR: the viewer, headless, driven
// by a script of semantic actions (app/ViewerScript.hpp, docs/viewer.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/GraphSession.hpp"
#include "app/PlanSelection.hpp"
#include "app/ViewerScript.hpp"
#include "core/ArrivalOrders.hpp"
#include "core/FixedSequence.hpp"
#include "core/InputError.hpp"
#include "core/JsonReader.hpp"
#include "core/PartSetSyntax.hpp"
#include "core/PlanSearch.hpp"
#include "core/PrecedenceDiagram.hpp"
#include "core/SplitExplanation.hpp"
#include "core/Storyboard.hpp"
#include "core/Workstation.hpp"
#include "render/Animation.hpp"
#include "render/RenderError.hpp"

namespace asmplan::app {

namespace {

struct ViewOptions {
  GraphSession session;
  std::string script, out;
};

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read the script");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// What the viewer shows: a plan playing, and what the user asked about.
struct ViewerState {
  int width = 1280, height = 720;
  Storyboard storyboard;
  std::string mode;             // for the caption: "plan 1 of ...", "release stick"
  std::vector<std::string> panel;
  double time = 0;
  PartSet shown;
  std::vector<std::pair<PartSet, std::array<float, 3>>> tints;
  std::vector<std::uint32_t> marked;
};

}  // namespace

Command addViewCommand(CLI::App& app) {
  auto opts = std::make_shared<ViewOptions>();
  CLI::App* sub = app.add_subcommand("view", "the viewer, headless: replay a script of actions, write screenshots");
  opts->session.addTo(sub);
  sub->add_option("--script", opts->script, "the actions to replay (docs/viewer.md)")->required();
  sub->add_option("--out", opts->out, "the folder for the screenshots")->required();
  return {sub, [opts]() -> int {
            const auto actions = parseViewerScript(readText(opts->script), opts->script);
            GraphSession& s = opts->session;
            if (int rc = s.build(); rc != kOk) return rc;
            const AndOrGraph& g = s.built.graph;
            const Product& p = s.analysis->product();
            if (!p.hasGeometry) throw InputError(p.sourceFile, "", "this product has no geometry (meshes) to view");
            std::filesystem::create_directories(opts->out);
            const std::string& file = opts->script;
            ViewerState v;
            // The plans, cheapest first, for the panel and `plan N`.
            PlanOptions ko;
            ko.k = 5;
            const PlanResult kbest = bestAssemblyPlans(g, p, ko);
            if (kbest.status != PlanStatus::Solved) {
              std::cerr << "asmplan: " << p.name << ": no assembly plan: " << kbest.reason << "\n";
              return kNoPlan;
            }
            auto listPlans = [&](int selected) {
              std::vector<std::string> lines;
              for (std::size_t k = 0; k < kbest.plans.size(); ++k) {
                std::string arcs;
                for (std::uint32_t h : kbest.plans[k].hyperarcs) arcs += (arcs.empty() ? "h" : " h") + std::to_string(h);
                lines.push_back(std::string(static_cast<int>(k) + 1 == selected ? "> " : "  ") + std::to_string(k + 1) +
                                ". cost " + std::to_string(kbest.plans[k].cost) + "  (" + arcs + ")");
              }
              return lines;
            };
            auto selectPlan = [&](int n, int line) {
              PlanOptions o;
              o.k = static_cast<std::size_t>(n);
              const PlanResult r = n <= 5 ? kbest : bestAssemblyPlans(g, p, o);
              if (static_cast<int>(r.plans.size()) < n)
                throw InputError(file, "line " + std::to_string(line),
                                 "plan " + std::to_string(n) + ": the product has only " + std::to_string(r.plans.size()) +
                                     " plans");
              v = ViewerState{v.width, v.height, assemblyStoryboard(g, p, r.plans[static_cast<std::size_t>(n - 1)]),
                              "plan " + std::to_string(n) + ", cost " + std::to_string(r.plans[static_cast<std::size_t>(n - 1)].cost),
                              listPlans(n), 0, {}, {}, {}};
            };
            selectPlan(1, 0);
            int shots = 0;
            for (const auto& a : actions) {
              const std::string place = "line " + std::to_string(a.line);
              switch (a.kind) {
                case ScriptAction::Size:
                  v.width = std::stoi(a.args[0]);
                  v.height = std::stoi(a.args[1]);
                  break;
                case ScriptAction::Plan:
                  selectPlan(std::stoi(a.args[0]), a.line);
                  break;
                case ScriptAction::Release: {
                  const PartSet parts = parsePartSet(p, a.args[0], file, place);
                  const PlanResult r = releasePlans(g, p, parts, {});
                  if (r.status != PlanStatus::Solved) throw InputError(file, place, "no disassembly frees " + a.args[0] + ": " + r.reason);
                  v.storyboard = releaseStoryboard(g, p, r.plans[0], parts);
                  v.mode = "release " + p.partSetName(parts) + ", cost " + std::to_string(r.cost);
                  v.panel = {"release " + p.partSetName(parts) + ": cost " + std::to_string(r.cost),
                             std::to_string(r.plans[0].steps.size()) + " splits, then the part is taken out"};
                  v.time = 0, v.shown = {}, v.tints = {}, v.marked = {};
                  break;
                }
                case ScriptAction::Break: {
                  const PartSet block = parsePartSet(p, a.args[0], file, place);
                  if (g.findNode(block) < 0) throw InputError(file, place, a.args[0] + " is not a subassembly of the AND/OR graph");
                  // The pieces, and the rest of the product as it stood.
                  std::string config = a.args[1];
                  const PartSet rest = p.allParts().minus(block);
                  if (rest.any()) config += "," + p.partSetName(rest);
                  const auto ids = configurationNodes(g, p, config, file, place);
                  const PlanResult r = recoveryPlans(g, p, ids, {});
                  if (r.status != PlanStatus::Solved) throw InputError(file, place, "the product cannot be finished from " + config + ": " + r.reason);
                  v.storyboard = recoveryStoryboard(g, p, r.plans[0]);
                  v.mode = "recovery from " + config + ", cost " + std::to_string(r.cost);
                  v.panel = {"error: " + p.partSetName(block) + " fell into " + a.args[1],
                             "recovery: cost " + std::to_string(r.cost) + ", " + std::to_string(r.plans[0].steps.size()) + " joins"};
                  v.time = 0, v.shown = {}, v.tints = {}, v.marked = ids;
                  break;
                }
                case ScriptAction::Play:
                  v.time = std::min(std::stod(a.args[0]), v.storyboard.duration);
                  break;
                case ScriptAction::Click: {
                  const auto n = static_cast<std::size_t>(std::stoul(a.args[0]));
                  if (n >= g.nodeCount())
                    throw InputError(file, place, "no node n" + a.args[0] + " (the graph has " + std::to_string(g.nodeCount()) + ")");
                  v.shown = g.nodeParts(n);
                  v.marked = {static_cast<std::uint32_t>(n)};
                  v.panel = {"n" + a.args[0] + ": " + g.nodeName(n), "internal degrees of freedom: " + std::to_string(g.nodeDof(n)),
                             std::to_string(g.lastArc(n) - g.firstArc(n)) + (g.lastArc(n) - g.firstArc(n) == 1 ? " way" : " ways") + " to split it"};
                  break;
                }
                case ScriptAction::Explain: {
                  const auto [first, second] = parseSplit(p, a.args[0], file, place);
                  const SplitExplanation e = explainSplit(*s.analysis, first, second);
                  PartSet blockers;
                  for (const auto& d : e.directions)
                    for (const auto& [i, j] : d.blocks) blockers.set(j);
                  // The product at rest, assembled.
                  v.storyboard = Storyboard{};
                  v.storyboard.chains.assign(static_cast<std::size_t>(p.partCount()), {});
                  v.time = 0;
                  v.mode = "why " + a.args[0] + " is " + (e.feasible ? "feasible" : "infeasible");
                  v.shown = first | second;
                  v.marked = {};
                  v.tints = {{first, {0.2f, 0.45f, 0.9f}}, {blockers, {0.9f, 0.15f, 0.1f}}};
                  v.panel = {p.partSetName(first) + " leaving " + p.partSetName(second) + ": " +
                                 (e.feasible ? "feasible" : "infeasible"),
                             "blue: moving side; red: parts that block it"};
                  if (blockers.any()) v.panel.push_back("blocked by " + p.partSetName(blockers));
                  break;
                }
                case ScriptAction::Schedule: {
                  const std::string spec = a.args[0] == "random" ? "sample:1:" + a.args[1] : a.args[0];
                  const ArrivalOrder order = arrivalOrders(p, spec, file + ": " + place)[0];
                  const JoinIndex joins(g);
                  const Plan& best = kbest.plans[0];  // the k-best list starts with the best plan
                  const FixedSequenceRule fixed(sequenceOfPlan(best));
                  const PrecedenceRule precedence(g, p, diagramOfTree(g, p, best));
                  const AndOrRule andor;
                  std::string names;
                  for (int i : order) names += (names.empty() ? "" : ",") + p.parts[static_cast<std::size_t>(i)].name;
                  v.panel = {"arrival order " + names + ", 2 manipulators"};
                  v.storyboard = Storyboard{};
                  v.storyboard.chains.assign(static_cast<std::size_t>(p.partCount()), {});
                  v.time = 0, v.shown = {}, v.tints = {}, v.marked = {};
                  v.mode = "opportunistic scheduling";
                  for (const MateRule* rule : std::initializer_list<const MateRule*>{&fixed, &precedence, &andor}) {
                    Workstation ws(joins, *rule, 2, 5000000);
                    std::vector<WorkstationAction> trace;
                    const auto n = ws.leastActions(order, &trace);
                    std::string line = std::string(rule->name()) + ": " + (n ? std::to_string(*n) + " actions" : "cannot finish");
                    int buffered = 0;
                    for (const auto& t : trace) buffered += t.kind == WorkstationAction::Buffer;
                    if (n) line += " (" + std::to_string(buffered) + " put in the buffer)";
                    v.panel.push_back(line);
                    if (rule == &andor && n)
                      for (const auto& t : trace) v.panel.push_back("    " + actionText(g, t));
                  }
                  break;
                }
                case ScriptAction::Screenshot: {
                  render::AnimationOptions o;
                  o.width = v.width;
                  o.height = v.height;
                  o.split = true;
                  o.title = v.mode;
                  o.panelTitle = "asmplan view";
                  o.panel = v.panel;
                  o.shown = v.shown;
                  o.tints = v.tints;
                  o.markedNodes = v.marked;
                  try {
                    render::AnimationRenderer r(p, g, v.storyboard, o);
                    render::writePng(r.frame(v.time), (std::filesystem::path(opts->out) / (a.args[0] + ".png")).string());
                  } catch (const render::RenderError& e) {
                    std::cerr << "asmplan: view: " << e.what() << "\n";
                    return kBadInput;
                  }
                  ++shots;
                  break;
                }
              }
            }
            std::cout << "wrote " << shots << " screenshot" << (shots == 1 ? "" : "s") << " into " << opts->out << "\n";
            return kOk;
          }};
}

}  // namespace asmplan::app
