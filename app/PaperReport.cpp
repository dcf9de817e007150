#include "app/BuildMessage.hpp"
#include "app/PaperReport.hpp"

#include "app/AverageText.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <optional>
#include <sstream>

#include "app/AnimationRequest.hpp"
#include "app/AverageText.hpp"
#include "app/DiagramRequest.hpp"
#include "app/ProductArgument.hpp"
#include "app/Scenes.hpp"
#include "app/ThreadCount.hpp"
#include "app/ScheduleChart.hpp"
#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/graph/ConfigurationNodes.hpp"
#include "core/scheduling/ArrivalOrders.hpp"
#include "core/support/AtomicFile.hpp"
#include "core/search/ClusterProposal.hpp"
#include "core/counting/FamilySizes.hpp"
#include "core/scheduling/FixedSequence.hpp"
#include "core/support/InputError.hpp"
#include "core/graph/JoinIndex.hpp"
#include "core/search/NoPlanReason.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/scheduling/PrecedenceDiagram.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ImportedPlanning.hpp"
#include "core/io/ProductImport.hpp"
#include "core/scheduling/RepresentationComparison.hpp"
#include "core/counting/StateGraph.hpp"
#include "core/counting/StorageComparison.hpp"
#include "core/search/WeightTerms.hpp"
#include "core/scheduling/Workstation.hpp"
#include "render/video/Animation.hpp"
#include "render/video/AnimationExport.hpp"
#include "render/diagram/Diagram.hpp"
#include "render/gl/Image.hpp"
#include "render/diagram/StateGraphDiagram.hpp"

namespace asmplan::app {

namespace {

namespace fs = std::filesystem;

// The paper's example, as concepts §7 and the paper set it.
constexpr const char* kReleased = "stick";
constexpr const char* kBrokenState = "cap+stick,receptacle,handle";
constexpr const char* kBrokenBlock = "cap+stick+receptacle";  // what fell apart into cap+stick and receptacle
// Table V: a product of ../shared/data is planned flat when the whole product
// has at most this many candidate splits (estimated), else in the
// subassemblies `asmplan cluster --write` proposes.
constexpr double kFlatSplits = 1e5;
// The animations: GIFs for a page, large enough for the captions to clear the product.
constexpr int kGifWidth = 640, kGifHeight = 360;
constexpr double kGifFps = 10;

std::string shellBlock(const std::vector<std::string>& commands) {
  std::string s = "```sh\n";
  for (const auto& c : commands) s += c + "\n";
  return s + "```\n\n";
}

// A configuration after each join of a sequence, from the single parts.
std::vector<std::vector<std::uint32_t>> statesAlong(const AndOrGraph& g, const std::vector<std::uint32_t>& sequence) {
  std::vector<std::uint32_t> blocks;
  for (int i = 0; i < g.partCount(); ++i) blocks.push_back(static_cast<std::uint32_t>(g.findNode(PartSet::single(i))));
  std::sort(blocks.begin(), blocks.end());
  std::vector<std::vector<std::uint32_t>> out{blocks};
  for (std::uint32_t h : sequence) {
    for (std::uint32_t c : g.arcChildren(h)) blocks.erase(std::find(blocks.begin(), blocks.end(), c));
    blocks.push_back(g.arcParent(h));
    std::sort(blocks.begin(), blocks.end());
    out.push_back(blocks);
  }
  return out;
}

std::string blocksText(const AndOrGraph& g, const std::vector<std::uint32_t>& blocks) {
  std::string s;
  for (std::uint32_t b : blocks) s += (s.empty() ? "" : ", ") + g.nodeName(b);
  return s;
}

std::string arcNames(const std::vector<std::uint32_t>& arcs) {
  std::string s;
  for (std::uint32_t h : arcs) s += (s.empty() ? "" : ", ") + ("h" + std::to_string(h));
  return s;
}

std::string arcIds(const std::vector<std::uint32_t>& arcs) {
  std::string s;
  for (std::uint32_t h : arcs) s += (s.empty() ? "" : ",") + std::to_string(h);
  return s;
}

std::string splitText(const AndOrGraph& g, std::size_t h) {
  std::string kids;
  for (std::uint32_t c : g.arcChildren(h)) kids += (kids.empty() ? "" : " \\| ") + g.nodeName(c);  // a table cell
  return g.nodeName(g.arcParent(h)) + " → " + kids;
}

class Report {
 public:
  Report(const fs::path& dir, const PaperReportOptions& o, std::ostream& log) : dir_(dir), o_(o), log_(log) {}

  void write() {
    md_ << kPaperReportMarker << "\n\n";
    loadSimple();
    header();
    tableOne();
    simpleProduct();
    figureFour();
    figureTwo();
    trees();
    tableTwo();
    tableThree();
    figureThirteen();
    figureFourteen();
    tableFour();
    tableFive();
    animations();
    writeFileAtomically((dir_ / "index.md").string(), [&](std::ostream& out) { out << md_.str(); });
  }

 private:
  std::string simple() const { return o_.simpleProduct; }

  void say(const std::string& what) { log_ << "reproduce: " << what << "\n" << std::flush; }

  void header() {
    md_ << "# The 1990 AND/OR-graph paper, reproduced by asmplan\n\n"
        << "L. S. Homem de Mello and A. C. Sanderson, \"AND/OR graph representation of assembly plans\", "
           "IEEE Transactions on Robotics and Automation 6(2), 1990, set out the representation that asmplan "
           "implements. This report regenerates its tables and figures from the code: nothing in it is typed in "
           "by hand. It was written by\n\n"
        << shellBlock({"asmplan reproduce --out DIR"})
        << "run from the root of the repository (the simple product is `" << simple() << "`"
        << (o_.data.empty() ? "" : "; the real assemblies of Table V are read from `" + o_.data + "`")
        << "). Each item gives the command that produces it alone. The definitions (cost model, searches, "
           "scheduling rules) are those of the repository's `docs/concepts.md`; where the paper's numbering of nodes, "
           "hyperarcs and trees differs, the figures here use asmplan's (nodes by size, hyperarcs by parent; "
           "trees by cost).\n\n"
        << "Contents: [Table I](#table-i-sizes-of-the-two-graphs) · [the simple product](#the-simple-product) · "
           "[Fig. 4](#fig-4-the-andor-graph-and-the-graph-of-assembly-states) · "
           "[Fig. 2](#fig-2-the-assembly-sequences) · [Figs. 5-12](#figs-5-12-the-assembly-trees) · "
           "[Table II](#table-ii-hyperarc-weights) · [Table III](#table-iii-the-cost-of-every-tree) · "
           "[Fig. 13](#fig-13-the-best-disassemblies-that-release-the-stick) · "
           "[Fig. 14](#fig-14-recovery-after-an-execution-error) · "
           "[Table IV](#table-iv-opportunistic-scheduling) · [Table V](#table-v-storage) · "
           "[animations](#animations)\n\n";
  }

  void tableOne() {
    say("Table I: complete:N and chain:N, N = 1.." + std::to_string(o_.familyParts));
    const auto rows = familySizeTable(o_.familyParts);
    md_ << "## Table I: sizes of the two graphs\n\n"
        << "Nodes of the graph of assembly states (configurations) and of the AND/OR graph (subassemblies), for "
           "strongly connected assemblies (every pair of parts in contact: `complete:N`) and weakly connected "
           "ones (a chain of parts: `chain:N`), in which every connected subassembly is stable and every split "
           "is feasible. Each figure is computed by building the family's AND/OR graph and counting it exactly; "
           "beside it, its closed form. A mismatch would show as ≠.\n\n"
        << shellBlock({"asmplan count --synthetic complete:N    # nodes, and states: the state graph's nodes",
                       "asmplan count --synthetic chain:N"})
        << "| N | strongly connected: states | B(N) | AND/OR nodes | 2^N − 1 | weakly connected: states | "
           "2^(N−1) | AND/OR nodes | N(N+1)/2 |\n"
        << "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    auto cell = [](const BigInt& computed, const BigInt& closed) {
      return computed.str() + " | " + (computed == closed ? "" : "≠ ") + closed.str();
    };
    for (const auto& r : rows)
      md_ << "| " << r.parts << " | " << cell(r.strongStates, r.strongStatesClosed) << " | "
          << cell(r.strongNodes, r.strongNodesClosed) << " | " << cell(r.weakStates, r.weakStatesClosed) << " | "
          << cell(r.weakNodes, r.weakNodesClosed) << " |\n";
    md_ << "\nThe AND/OR graph grows as 2^N against the Bell numbers for the states of strongly connected "
           "assemblies, and as N² against 2^N for weakly connected ones.\n\n";
  }

  void loadSimple() {
    say("the simple product: " + simple());
    ProductArgument arg;
    arg.path = simple();
    analysis_ = arg.load();
    const Product& named = p();
    std::string names;
    bool paper = named.partCount() == 4;
    for (const auto& part : named.parts) names += (names.empty() ? "" : ", ") + part.name;
    for (const char* part : {"cap", "stick", "receptacle", "handle"}) paper = paper && named.partIndex(part) >= 0;
    if (!paper)
      throw InputError(simple(), "--simple",
                       "is not the paper's simple product: it needs the four parts cap, stick, receptacle and handle "
                       "(this one has " + names + ")");
    BuildResult built = analysis_->buildGraph();
    if (built.status != BuildStatus::Complete) throw InputError(simple(), "", buildMessage(built));
    g_ = std::move(built.graph);
    counts_ = countAll(g_, threadCount());
    if (counts_.trees.is_zero()) throw InputError(simple(), "", "no assembly plan: " + noPlanReason(p(), g_));
  }
  const Product& p() const { return analysis_->product(); }

  void simpleProduct() {
    md_ << "## The simple product\n\n"
        << "Four parts on one axis: a tube (`receptacle`), a `cap` and a `handle` screwed onto its ends, and a "
           "`stick` inside, seated in sockets of the cap and the handle. Once the cap and the handle are both "
           "on, the stick is trapped. Its liaisons, with the joint that each leaves and the operation that "
           "makes it:\n\n"
        << "| liaison | joint (relative DOF) | operation (complexity) |\n| --- | --- | --- |\n";
    for (const auto& l : p().liaisons) {
      const auto& op = p().operations[static_cast<std::size_t>(l.operation)];
      md_ << "| " << p().parts[static_cast<std::size_t>(l.a)].name << "-" << p().parts[static_cast<std::size_t>(l.b)].name
          << " | " << jointTypeName(l.joint.type) << " (" << jointFreedom(l.joint.type) << ") | " << op.name << " ("
          << op.complexity << ") |\n";
    }
    md_ << "\nFrom the geometry alone (directional blocking of the meshes), its AND/OR graph has **" << counts_.nodes
        << " nodes** and **" << counts_.hyperarcs << " hyperarcs**, **" << counts_.trees.str() << " trees** and **"
        << counts_.sequences.str() << " sequences**; its graph of assembly states has **" << counts_.states.str()
        << " states**.\n\n"
        << shellBlock({"asmplan graph " + simple(), "asmplan count " + simple() + " --json"});
  }

  void diagram(const std::string& file, const DiagramRequest& r, const std::string& title) {
    std::string reason;
    render::DiagramOptions d = diagramOptions(g_, p(), r, reason);
    if (!reason.empty()) throw InputError(simple(), "", reason);
    d.title = title;
    const std::string bytes = render::renderDiagram(p(), g_, d, render::DiagramFormat::Png);
    writeFileAtomically((dir_ / file).string(), [&](std::ostream& out) { out << bytes; });
  }

  std::string renderCommand(const std::string& file, const DiagramRequest& r, const std::string& title) const {
    return renderScene(file, {simple()}, r, title).commandLine(file);
  }

  void figureFour() {
    say("Fig. 4: the AND/OR graph and the graph of assembly states");
    diagram("fig04-and-or-graph.png", {}, "");
    const auto states = buildStateGraph(g_, render::kMaxDrawnStates);
    if (!states) throw InputError(simple(), "", "the graph of assembly states is too large to draw");
    writePng(render::renderStateGraphImage(g_, *states, {}), (dir_ / "fig04-state-graph.png").string());
    md_ << "## Fig. 4: the AND/OR graph and the graph of assembly states\n\n"
        << "The AND/OR graph: a card per node (its subassembly, drawn in the assembled pose, and the node's "
           "internal degrees of freedom when it has any), a k-connector per hyperarc labelled with its id and "
           "weight. The whole product is on top; a hyperarc points from a subassembly to the subassemblies it is "
           "split into by one feasible operation.\n\n"
        << shellBlock({renderCommand("fig04-and-or-graph.png", {}, "")})
        << "![The AND/OR graph of the simple product](fig04-and-or-graph.png)\n\n"
        << "The graph of assembly states of the same product, drawn beside it for comparison: a node per configuration (a "
           "partition of the parts into subassemblies that are nodes of the AND/OR graph) and an edge per "
           "join, labelled with the hyperarc that makes it. It has " << states->configurations.size()
        << " nodes and " << states->edges.size() << " edges against the AND/OR graph's " << counts_.nodes
        << " nodes and " << counts_.hyperarcs << " hyperarcs; its paths from the single parts to the whole "
        << "product are the " << states->countPaths().str() << " assembly sequences.\n\n"
        << shellBlock({Scene{"", {"render", simple(), "--states"}, "", {}}.commandLine("fig04-state-graph.png"),
                       "asmplan graph " + simple() + " --json --states    # the same, as JSON"})
        << "![The graph of assembly states of the simple product](fig04-state-graph.png)\n\n";
  }

  // Every tree in cost order (ties in the fixed order of the k-best search),
  // with its sequences.
  void collectTrees() {
    PlanOptions every;
    every.k = static_cast<std::size_t>(counts_.trees);
    const PlanResult r = bestAssemblyPlans(g_, p(), every);
    plans_ = r.plans;
    for (const auto& plan : plans_) sequences_.push_back(planSequences(g_, plan, PlanDirection::Assembly, 1000).sequences);
  }

  void figureTwo() {
    collectTrees();
    md_ << "## Fig. 2: the assembly sequences\n\n"
        << "Every assembly sequence of the simple product, as the configurations it passes through from the "
           "single parts to the whole product (the paths of the graph of assembly states), with the tree of "
           "Figs. 5-12 that it belongs to.\n\n"
        << shellBlock({"asmplan plan " + simple() + " --k " + counts_.trees.str() + " --sequences"})
        << "| sequence | configurations | tree |\n| ---: | --- | ---: |\n";
    std::size_t k = 0;
    for (std::size_t t = 0; t < plans_.size(); ++t)
      for (const auto& seq : sequences_[t]) {
        std::string path;
        for (const auto& blocks : statesAlong(g_, seq)) path += (path.empty() ? "" : " → ") + ("{" + blocksText(g_, blocks) + "}");
        md_ << "| " << ++k << " | " << path << " | " << t + 1 << " |\n";
      }
    md_ << "\n" << k << " sequences in all, as counted (" << counts_.sequences.str() << ").\n\n";
  }

  std::string treeSpec(std::size_t t) const { return "tree:" + arcIds(plans_[t].hyperarcs); }

  void trees() {
    say("Figs. 5-12: the " + std::to_string(plans_.size()) + " trees");
    md_ << "## Figs. 5-12: the assembly trees\n\n"
        << "Each tree of the AND/OR graph is one assembly plan; its independent operations can run in any order "
           "or at the same time, so a tree stands for one or more sequences. Here they are in cost order.\n\n";
    for (std::size_t t = 0; t < plans_.size(); ++t) {
      const std::string file = "fig" + std::string(t + 5 < 10 ? "0" : "") + std::to_string(t + 5) + "-tree-" +
                               std::to_string(t + 1) + ".png";
      const DiagramRequest r{{}, treeSpec(t)};
      const std::string title = p().name + ": assembly tree " + std::to_string(t + 1) + " of " +
                                std::to_string(plans_.size()) + " (Fig. " + std::to_string(t + 5) + "), cost " +
                                std::to_string(plans_[t].cost);
      diagram(file, r, title);
      md_ << "### Tree " << t + 1 << " (Fig. " << t + 5 << "): cost " << plans_[t].cost << ", hyperarcs "
          << arcNames(plans_[t].hyperarcs) << "\n\n"
          << shellBlock({renderCommand(file, r, title)}) << "![Tree " << t + 1 << "](" << file << ")\n\n"
          << "Its " << sequences_[t].size() << (sequences_[t].size() == 1 ? " sequence" : " sequences")
          << " (the mates in order, as `asmplan schedule --fixed` takes them):\n\n";
      for (const auto& seq : sequences_[t]) md_ << "- `" << fixedSequenceText(g_, FixedSequence{seq}) << "`\n";
      md_ << "\n";
    }
  }

  void tableTwo() {
    md_ << "## Table II: hyperarc weights\n\n"
        << "The weight of a hyperarc is the complexity of the operation that its join establishes (the largest "
           "among the liaisons between different children: screw 4, insert 2, place 1) plus the internal degrees "
           "of freedom of each child (loose subassemblies are harder to handle).\n\n"
        << shellBlock({"asmplan graph " + simple() + "    # each hyperarc with its operation and weight",
                       "asmplan graph " + simple() + " --json    # with each node's dof"})
        << "| hyperarc | split | operation | complexity | DOF of the children | weight |\n"
        << "| --- | --- | --- | ---: | ---: | ---: |\n";
    for (std::size_t h = 0; h < g_.hyperarcCount(); ++h) {
      const WeightTerms w = weightTerms(g_, p(), h);
      std::string dof;
      for (int d : w.childDof) dof += (dof.empty() ? "" : " + ") + std::to_string(d);
      md_ << "| h" << h << " | " << splitText(g_, h) << " | " << w.operation << " | " << w.complexity << " | "
          << dof << " | " << g_.arcWeight(h) << (w.sum() == g_.arcWeight(h) ? "" : " ≠ " + std::to_string(w.sum()))
          << " |\n";
    }
    md_ << "\n";
  }

  void tableThree() {
    md_ << "## Table III: the cost of every tree\n\n"
        << "A tree's cost is the sum of its hyperarcs' weights. The best plans are found top-down with AO* "
           "(`asmplan plan --all`); all trees in cost order by the k-best search.\n\n"
        << shellBlock({"asmplan plan " + simple() + " --all", "asmplan plan " + simple() + " --k " +
                                                                   counts_.trees.str()})
        << "| tree | its joins, in an order they can run | weights | cost | sequences |\n"
        << "| ---: | --- | --- | ---: | ---: |\n";
    for (std::size_t t = 0; t < plans_.size(); ++t) {
      std::string arcs, weights;
      for (const auto& step : plans_[t].steps) {
        arcs += (arcs.empty() ? "" : ", ") + ("h" + std::to_string(step.hyperarc));
        weights += (weights.empty() ? "" : " + ") + std::to_string(step.weight);
      }
      md_ << "| " << t + 1 << " | " << arcs << " | " << weights << " | " << plans_[t].cost << " | "
          << sequences_[t].size() << " |\n";
    }
    const PlanResult best = bestAssemblyPlans(g_, p(), PlanOptions{true, 0, 1000});
    md_ << "\nThe best plans cost **" << best.cost << "**: " << best.plans.size() << " trees ("
        << (best.method == "ao*" ? "AO*" : best.method) << " expanded " << best.expanded << " of " << counts_.nodes
        << " nodes).\n\n";
  }

  void figureThirteen() {
    say("Fig. 13: the best disassemblies releasing the stick");
    PlanOptions two;
    two.k = 2;
    const PartSet stick = PartSet::single(p().partIndex(kReleased));
    const PlanResult r = releasePlans(g_, p(), stick, two);
    md_ << "## Fig. 13: the best disassemblies that release the stick\n\n"
        << "To repair the stick, the product is taken apart only as far as needed: the goal nodes are the "
           "single parts and every subassembly without the stick. The two cheapest such disassemblies:\n\n"
        << shellBlock({"asmplan plan " + simple() + " --release " + kReleased + " --k 2"});
    for (std::size_t k = 0; k < r.plans.size(); ++k) {
      const std::string file = "fig13-release-stick-" + std::to_string(k + 1) + ".png";
      const std::string title = p().name + ": releasing the stick, disassembly " + std::to_string(k + 1) + " of " +
                                std::to_string(r.plans.size()) + " (cost " + std::to_string(r.plans[k].cost) + ")";
      const DiagramRequest req{{}, "partial:" + arcIds(r.plans[k].hyperarcs)};
      diagram(file, req, title);
      std::string steps;
      for (const auto& s : r.plans[k].steps)
        steps += (steps.empty() ? "" : "; then ") + ("split " + splitText(g_, s.hyperarc) + " (" + g_.operationNames[g_.arcOperation(s.hyperarc)] + ", " + std::to_string(s.weight) + ")");
      md_ << "### Disassembly " << k + 1 << ": cost " << r.plans[k].cost << "\n\n" << steps << ".\n\n"
          << shellBlock({renderCommand(file, req, title)}) << "![Disassembly " << k + 1 << "](" << file << ")\n\n";
    }
  }

  void figureFourteen() {
    say("Fig. 14: the recovery");
    const std::string spec = std::string("recover:") + kBrokenState;
    const std::vector<std::string> broken{kBrokenBlock, "cap+stick", "receptacle"};
    const PlanResult r = recoveryPlans(g_, p(), configurationNodes(g_, p(), kBrokenState, "recover", kBrokenState),
                                       PlanOptions{true, 0, 1000});
    const DiagramRequest req{{spec}, ""};
    const std::string title = p().name + ": recovery from {" + kBrokenState + "}, cost " + std::to_string(r.cost);
    diagram("fig14-recovery.png", req, title);
    md_ << "## Fig. 14: recovery after an execution error\n\n"
        << "During assembly, the subassembly " << broken[0] << " fell apart into " << broken[1] << " and "
        << broken[2] << ", so the workcell is in the configuration {" << kBrokenState << "}. A bottom-up search "
        << "of the AND/OR graph from those blocks (joins only, nothing undone) finds the cheapest way to finish: "
        << "the joins still to do cost **" << r.cost << "**";
    if (!r.plans.empty()) {
      std::string steps;
      for (const auto& s : r.plans[0].steps) {
        std::string kids;
        for (std::uint32_t c : g_.arcChildren(s.hyperarc)) kids += (kids.empty() ? "" : " + ") + g_.nodeName(c);
        steps += (steps.empty() ? "" : ", then ") + ("join " + kids);
      }
      md_ << " (" << steps << ")";
    }
    md_ << ". The blocks of the configuration are marked; the recovery tree is highlighted.\n\n"
        << shellBlock({"asmplan plan " + simple() + " --from " + shellWord(kBrokenState),
                       renderCommand("fig14-recovery.png", req, title)})
        << "![Recovery from cap+stick, receptacle, handle](fig14-recovery.png)\n\n";
  }

  void tableFour() {
    say("Table IV: opportunistic scheduling, 24 arrival orders");
    const JoinIndex joins(g_);
    const FixedSequence seq = parseFixedSequence(p(), joins, kSimpleFixedSequence, "fixed sequence");
    const PrecedenceDiagram diagram = parsePrecedenceDiagram(p(), kSimplePrecedence, "precedence diagram");
    RepresentationComparison reps(g_, p(), joins, seq, diagram, 2, 5000000);
    const auto orders = allOrders(p().partCount());
    std::vector<std::array<std::optional<int>, 3>> actions(orders.size());
    for (int r = 0; r < RepresentationComparison::kCount; ++r)
      for (std::size_t o = 0; o < orders.size(); ++o) actions[o][static_cast<std::size_t>(r)] = reps.leastActions(r, orders[o]);
    md_ << "## Table IV: opportunistic scheduling\n\n"
        << "A workstation with two manipulators and a parts buffer receives the four parts one at a time; each "
           "action (acquire, buffer, retrieve, mate) counts one. For each of the " << orders.size()
        << " arrival orders, the least number of actions that completes the product when the order is known, "
           "with three plan representations:\n\n"
        << "- the fixed sequence `" << kSimpleFixedSequence << "` (only its next mate is allowed);\n"
        << "- the precedence diagram `" << kSimplePrecedence << "` (a mate that establishes exactly one new diagram "
           "liaison, once that liaison's predecessors are established);\n"
        << "- the AND/OR graph (any hyperarc whose children are the two held subassemblies).\n\n"
        << shellBlock(scheduleChartScene("", {simple()}, kSimpleFixedSequence, kSimplePrecedence)
                          .commandLines("table4-average-actions.png", "--precedence"))
        << "| arrival order | fixed sequence | precedence diagram | AND/OR graph |\n| --- | ---: | ---: | ---: |\n";
    long long sum[3] = {0, 0, 0}, done[3] = {0, 0, 0};
    for (std::size_t o = 0; o < orders.size(); ++o) {
      std::string order;
      for (int i : orders[o]) order += (order.empty() ? "" : ", ") + p().parts[static_cast<std::size_t>(i)].name;
      md_ << "| " << order;
      for (std::size_t r = 0; r < 3; ++r) {
        md_ << " | " << (actions[o][r] ? std::to_string(*actions[o][r]) : "none");
        if (actions[o][r]) sum[r] += *actions[o][r], ++done[r];
      }
      md_ << " |\n";
    }
    std::array<std::optional<double>, 3> averages;
    md_ << "| **average** |";
    for (std::size_t r = 0; r < 3; ++r) {
      if (done[r]) averages[r] = static_cast<double>(sum[r]) / static_cast<double>(done[r]);
      md_ << " **" << averageText(averages[r]) << "** |";
    }
    md_ << "\n\nThe AND/OR graph lets the workstation take whichever mate the arrivals make possible, so it "
           "never needs more actions than the other two, and on average fewer.\n\n"
        << "![Average actions per representation](table4-average-actions.png)\n\n";
    writePng(scheduleChart(p().name, orders.size(), reps.arms(), averages), (dir_ / "table4-average-actions.png").string());
  }

  struct StorageRow {
    std::string name, how;
    int parts = 0;
    StorageComparison size;
    std::string noPlan;  // why not, when it has no plan
  };

  static std::string storageCells(const StorageRow& r) {
    const auto& s = r.size;
    std::ostringstream m;
    m << s.andOr.nodes.str() << " | " << s.hyperarcs << " | " << s.andOr.arcs.str() << " | " << s.precedence.items.str()
      << " | " << s.precedence.nodes.str() << " | " << s.precedence.arcs.str() << " | " << s.fixed.items.str() << " | "
      << s.fixed.nodes.str() << " | " << s.fixed.arcs.str();
    return m.str();
  }

  StorageRow dataProduct(const fs::path& folder) {
    StorageRow row;
    row.name = folder.filename().string();
    say("Table V: " + row.name);
    ImportedProduct imported;
    try {
      imported = importProduct(folder.string(), {});
    } catch (const InputError& e) {  // one unreadable assembly leaves the rest of the table
      row.how = "not imported";
      row.noPlan = e.what();
      return row;
    }
    row.parts = imported.product.partCount();
    ImportedPlanningOptions po;
    po.flatSplits = kFlatSplits;
    po.threads = threadCount();
    const ImportedPlanning planned = planImported(imported, po);
    if (planned.components > 1) {
      row.how = "imported";
      row.noPlan = "its contact graph has " + std::to_string(planned.components) + " components";
      return row;
    }
    auto count = [](std::size_t n, const char* one, const char* many) {
      return std::to_string(n) + " " + (n == 1 ? one : many);
    };
    row.how = planned.clustered ? "imported, clustered (" + count(planned.subassemblies, "subassembly", "subassemblies") +
                                      ", " + count(planned.groups, "group", "groups") + ")"
                                : "imported, planned flat";
    const BuildResult& built = planned.built;
    if (built.status != BuildStatus::Complete) {
      row.noPlan = buildMessage(built);
      return row;
    }
    row.size = storageComparison(built.graph);
    if (row.size.precedence.items.is_zero()) row.noPlan = noPlanReason(planned.analysis->product(), built.graph);
    return row;
  }

  void tableFive() {
    std::vector<StorageRow> rows;
    StorageRow simpleRow;
    simpleRow.name = p().name + " (" + simple() + ")";
    simpleRow.how = "as written";
    simpleRow.parts = p().partCount();
    simpleRow.size = storageComparison(g_);
    rows.push_back(simpleRow);
    std::vector<fs::path> folders;
    if (o_.data.empty()) say("Table V: the simple product only; the real assemblies are left out: " + o_.dataLeftOut);
    if (!o_.data.empty()) {
      if (!fs::is_directory(o_.data))
        throw InputError(o_.data, "--data", "is not a folder of assemblies (give a folder, or none)");
      for (const auto& e : fs::directory_iterator(o_.data))
        if (e.is_directory()) folders.push_back(e.path());
      std::sort(folders.begin(), folders.end());
    }
    std::vector<StorageRow> failed;
    for (const auto& f : folders) {
      StorageRow r = dataProduct(f);
      (r.noPlan.empty() ? rows : failed).push_back(std::move(r));
    }
    md_ << "## Table V: storage\n\n"
        << "What it takes to store every assembly plan in each representation:\n\n"
        << "- the AND/OR graph: its nodes and hyperarcs, each hyperarc stored with its parent and an arc to each "
           "of its children;\n"
        << "- precedence graphs, one per tree: a node per operation and an arc from each operation to the one "
           "that uses its result (a tree of N − 1 binary operations has N − 2 arcs). This is the precedence "
           "diagram of a tree over its operations; Table IV's diagram is written over liaisons instead, and one "
           "such diagram can allow several trees;\n"
        << "- fixed sequences, one per sequence: a node per operation and an arc to the next.\n\n"
        << "Exact counts, computed from the graph without listing the plans.\n\n";
    if (!o_.data.empty())
      md_ << "Besides the simple product, every assembly of `" << o_.data << "` that can be planned: each is "
          << "imported from its meshes (liaisons from contacts), planned flat when the whole product has at most "
          << "1e5 candidate splits (connected subassemblies holding its first part, estimated from the liaison "
          << "graph), and otherwise in the subassemblies and groups of identical parts that "
          << "`asmplan cluster --write` proposes. A clustered product's graph is the one asmplan plans: each "
          << "declared subassembly is one unit of the level above it and is planned on its own below, and a group "
          << "of identical parts is put in place by one operation, so its trees have fewer operations than N − 1 "
          << "and some hyperarcs have more than two children.\n\n"
          << shellBlock({"asmplan count " + simple(), "asmplan import " + o_.data + "/NAME --out NAME",
                         "asmplan cluster NAME --write    # for the large ones", "asmplan count NAME"});
    else
      md_ << "Only the simple product: the real CAD assemblies that the paper's Table V sets beside it are left "
             "out, because "
          << o_.dataLeftOut
          << ". Give a folder with one assembly per subfolder (as `asmplan import` reads it) with `--data DIR` "
             "to add them.\n\n"
          << shellBlock({"asmplan count " + simple()});
    md_ << "| product | parts | how | AND/OR nodes | AND/OR hyperarcs | AND/OR arcs | precedence graphs | "
           "their nodes | their arcs | fixed sequences | their nodes | their arcs |\n"
        << "| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const auto& r : rows)
      md_ << "| " << r.name << " | " << r.parts << " | " << r.how << " | " << storageCells(r) << " |\n";
    md_ << "\n";
    if (!failed.empty()) {
      say("Table V leaves out " + std::to_string(failed.size()) + " of the " + std::to_string(folders.size()) +
          " assemblies of " + o_.data + ": they have no plan as imported (the report says why)");
      md_ << "Not in the table: asmplan could not import these, or finds no assembly plan for them as imported (the liaisons guessed from "
             "the contacts, and the proposed clusters, are where a user would look next, in the imported "
             "product.json). What it says:\n\n";
      for (const auto& r : failed) {  // a reason of several lines ("\n  - ...") as nested items
        const std::string sep = "\n  - ";
        std::size_t at = r.noPlan.find(sep);
        md_ << "- " << r.name << " (" << r.parts << " parts, " << r.how << "): `" << r.noPlan.substr(0, at) << "`\n";
        while (at != std::string::npos) {
          const std::size_t next = r.noPlan.find(sep, at + sep.size());
          md_ << "  - `" << r.noPlan.substr(at + sep.size(), next == std::string::npos ? next : next - at - sep.size())
              << "`\n";
          at = next;
        }
      }
      md_ << "\n";
    }
  }

  void animation(const std::string& file, const std::string& spec, const std::string& broken = "") {
    const AnimationScene scene = animationScene(g_, p(), spec, {}, broken);
    if (!scene.reason.empty()) throw InputError(simple(), "", scene.reason);
    render::AnimationOptions ao;
    ao.width = kGifWidth;
    ao.height = kGifHeight;
    ao.fps = kGifFps;
    ao.title = scene.title;
    render::AnimationRenderer renderer(p(), g_, scene.storyboard, ao);
    render::exportAnimation(renderer, (dir_ / file).string(), render::AnimationOutput::Gif);
  }

  void animations() {
    say("the animations");
    const std::vector<std::string> size{"--width", std::to_string(kGifWidth), "--height", std::to_string(kGifHeight),
                                        "--fps", std::to_string(static_cast<int>(kGifFps))};
    animation("best-plan.gif", "best");
    animation("recovery.gif", std::string("recover:") + kBrokenState, kBrokenBlock);
    md_ << "## Animations\n\n"
        << "The best plan, played on the 3D product:\n\n"
        << shellBlock({animateScene("", {simple()}, "best", "", size).commandLine("best-plan.gif")})
        << "![The best plan](best-plan.gif)\n\n"
        << "The recovery of Fig. 14: the animation starts with " << kBrokenBlock
        << " assembled and the handle beside it; it falls apart, leaving the configuration {" << kBrokenState
        << "}; then the joins finish the product:\n\n"
        << shellBlock({animateScene("", {simple()}, std::string("recover:") + kBrokenState, kBrokenBlock, size)
                           .commandLine("recovery.gif")})
        << "![The recovery](recovery.gif)\n";
  }

  fs::path dir_;
  const PaperReportOptions& o_;
  std::ostream& log_;
  std::ostringstream md_;
  std::unique_ptr<ProductAnalysis> analysis_;
  AndOrGraph g_;
  GraphCounts counts_;
  std::vector<Plan> plans_;
  std::vector<std::vector<std::vector<std::uint32_t>>> sequences_;
};

}  // namespace

void writePaperReport(const std::string& dir, const PaperReportOptions& o, std::ostream& log) {
  Report(dir, o, log).write();
}

}  // namespace asmplan::app
