// asmplan count PRODUCT [--json]: exact counts of the AND/OR graph.
#include <iostream>

#include "app/Command.hpp"
#include "app/ThreadCount.hpp"
#include "app/ExitCodes.hpp"
#include "app/GraphSession.hpp"
#include "core/io/GraphJson.hpp"

namespace asmplan::app {

namespace {
struct CountOptions {
  GraphSession session;
  bool json = false;
};
}  // namespace

Command addCountCommand(CLI::App& app) {
  auto opts = std::make_shared<CountOptions>();
  CLI::App* sub = app.add_subcommand("count", "count nodes, hyperarcs, trees, sequences and states exactly");
  opts->session.addTo(sub);
  sub->add_flag("--json", opts->json, "print the counts object as JSON");
  return {sub, [opts]() -> int {
            GraphSession& s = opts->session;
            if (int rc = s.build(); rc != kOk) return rc;
            const GraphCounts c = countAll(s.built.graph, threadCount());
            if (opts->json) {
              std::cout << countsJson(c).dump() << "\n";
            } else {
              std::cout << s.analysis->product().name << ":\n  nodes: " << c.nodes << "\n  hyperarcs: " << c.hyperarcs
                        << "\n  trees: " << c.trees << "\n  sequences: " << c.sequences << "\n  states: " << c.states
                        << "\n";
            }
            std::cout.flush();
            return s.checkPlanExists(c);
          }};
}

}  // namespace asmplan::app
