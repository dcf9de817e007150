// asmplan graph PRODUCT [--json] [--out FILE]: the AND/OR graph and its counts.
#include <iostream>
#include <map>

#include "app/Command.hpp"
#include "app/ThreadCount.hpp"
#include "app/ExitCodes.hpp"
#include "app/OutputTarget.hpp"
#include "app/NumberCheck.hpp"
#include "app/GraphSession.hpp"
#include "core/support/AtomicFile.hpp"
#include "core/io/GraphJson.hpp"
#include "core/support/InputError.hpp"
#include "core/counting/StateGraph.hpp"

namespace asmplan::app {

namespace {

struct GraphOptions {
  GraphSession session;
  bool json = false;
  bool states = false;
  std::size_t maxStates = 100000;
  std::string out;
};

void printSummary(std::ostream& os, const Product& p, const AndOrGraph& g, const GraphCounts& c) {
  os << p.name << ": " << p.partCount() << " parts, " << p.liaisons.size() << " liaisons\n";
  os << "AND/OR graph: " << c.nodes << " nodes, " << c.hyperarcs << " hyperarcs";
  const int arity = g.maxArity();
  os << (arity <= 2 ? " (binary)" : " (up to " + std::to_string(arity) + " children)") << "\n";
  std::map<int, int, std::greater<>> layers;
  for (std::size_t n = 0; n < g.nodeCount(); ++n) ++layers[g.nodeSize(n)];
  os << "  nodes by size:";
  for (auto [size, count] : layers) os << " " << size << ":" << count;
  os << "\n  trees (assembly plans): " << c.trees << "\n  sequences: " << c.sequences << "\n  states: " << c.states
     << "\n";
  constexpr std::size_t kListed = 40;
  if (g.hyperarcCount() > kListed) return;
  os << "hyperarcs:\n";
  for (std::size_t n = 0, h = 0; n < g.nodeCount(); ++n) {
    for (; h < g.lastArc(n); ++h) {
      const auto kids = g.arcChildren(h);
      os << "  h" << h << "  " << p.partSetName(g.nodeParts(n)) << " -> ";
      for (std::size_t k = 0; k < kids.size(); ++k) os << (k ? " | " : "") << p.partSetName(g.nodeParts(kids[k]));
      os << "  " << g.operationNames[g.arcOperation(h)] << " w=" << g.arcWeight(h);
      const auto d = g.arcDirection(h);
      if (d != kNoDirection)
        os << "  (" << p.partSetName(g.nodeParts(kids[g.arcMovingChild(h)])) << " leaves along " << g.directionNames[d]
           << ")";
      os << "\n";
    }
  }
}

}  // namespace

Command addGraphCommand(CLI::App& app) {
  auto opts = std::make_shared<GraphOptions>();
  CLI::App* sub = app.add_subcommand("graph", "build the AND/OR graph of all assembly plans and count it");
  opts->session.addTo(sub);
  sub->add_flag("--json", opts->json, "print the graph as JSON (see docs/graph-json.md)");
  sub->add_option("-o,--out", opts->out, "also write the JSON graph to this file (- : to standard output, alone)");
  sub->add_flag("--states", opts->states, "include the graph of assembly states in the JSON (small products)");
  checkNumber(sub->add_option("--max-states", opts->maxStates, "refuse --states beyond this many configurations")
                  ->capture_default_str(),
              1, 1e7, true, "N");
  return {sub, [opts]() -> int {
            if (!opts->out.empty()) checkOutputTarget(opts->out);  // before the build, which can take long
            GraphSession& s = opts->session;
            if (int rc = s.build(); rc != kOk) return rc;
            const GraphCounts counts = countAll(s.built.graph, threadCount());
            const Product& p = s.analysis->product();
            std::optional<StateGraph> states;
            if (opts->states) {
              if (counts.states > opts->maxStates)
                throw InputError("", "--states",
                                 "the graph of assembly states has " + counts.states.str() +
                                     " configurations, more than --max-states " + std::to_string(opts->maxStates) +
                                     "; asmplan count reports its size without building it");
              states = buildStateGraph(s.built.graph, opts->maxStates);
            }
            const StateGraph* sg = states ? &*states : nullptr;
            if (isStandardOutput(opts->out)) {  // the JSON alone, for a pipe
              writeGraphJson(std::cout, s.built.graph, counts, p, sg);
              std::cout.flush();
              return s.checkPlanExists(counts);
            }
            if (!opts->out.empty())
              writeFileAtomically(opts->out,
                                  [&](std::ostream& os) { writeGraphJson(os, s.built.graph, counts, p, sg); });
            if (opts->json) writeGraphJson(std::cout, s.built.graph, counts, p, sg);
            else printSummary(std::cout, p, s.built.graph, counts);
            std::cout.flush();
            return s.checkPlanExists(counts);
          }};
}

}  // namespace asmplan::app
