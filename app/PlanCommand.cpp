// asmplan plan PRODUCT [--release P | --from CONFIG] [--all] [--k N] [--json]
#include <iostream>
#include <map>

#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/GraphSession.hpp"
#include "app/NumberCheck.hpp"
#include "core/graph/ConfigurationNodes.hpp"
#include "core/support/InputError.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/io/PlanJson.hpp"

namespace asmplan::app {

namespace {

struct PlanCommandOptions {
  GraphSession session;
  std::string release, from;
  bool all = false, json = false, sequences = false;
  std::size_t k = 0, maxSequences = 100;
};

void printTree(std::ostream& os, const AndOrGraph& g, const std::map<std::uint32_t, std::uint32_t>& split,
               const ArcCosts& costs, std::uint32_t node, int depth) {
  os << std::string(2 * depth + 4, ' ') << g.nodeName(node);
  auto it = split.find(node);
  if (it == split.end()) {
    os << "\n";
    return;
  }
  const std::uint32_t h = it->second;
  os << "   [h" << h << " " << g.operationNames[g.arcOperation(h)] << ", weight " << costs[h] << "]\n";
  for (std::uint32_t c : g.arcChildren(h)) printTree(os, g, split, costs, c, depth + 1);
}

}  // namespace

Command addPlanCommand(CLI::App& app) {
  auto opts = std::make_shared<PlanCommandOptions>();
  CLI::App* sub = app.add_subcommand("plan", "find the best assembly plan, a repair disassembly, or a recovery");
  opts->session.addTo(sub);
  auto* rel = sub->add_option("--release", opts->release, "free these parts (a+b) by the cheapest disassembly");
  auto* from = sub->add_option("--from", opts->from,
                               "finish the product from this configuration (blocks a+b,c,d) after an error");
  rel->excludes(from);
  sub->add_flag("--all", opts->all, "list every optimal plan (ties)");
  checkNumber(sub->add_option("--k", opts->k, "list the k cheapest plans in cost order"), 1, 100000, true, "K");
  sub->add_flag("--sequences", opts->sequences, "list every executable order of each plan's steps");
  checkNumber(sub->add_option("--max-sequences", opts->maxSequences, "at most this many orders per plan")
                  ->capture_default_str(),
              1, 1e6, true, "N");
  sub->add_flag("--json", opts->json, "print the result as JSON");
  return {sub, [opts, rel, from]() -> int {
            GraphSession& s = opts->session;
            if (int rc = s.build(); rc != kOk) return rc;
            const AndOrGraph& g = s.built.graph;
            const Product& p = s.analysis->product();
            PlanOptions po;
            po.all = opts->all;
            po.k = opts->k;
            PlanResult r;
            std::string what = "best assembly plan";
            if (rel->count() > 0) {  // given, even empty: an empty set is an error
              const PartSet parts = parsePartSet(p, opts->release, "--release", "\"" + opts->release + "\"");
              r = releasePlans(g, p, parts, po);
              what = "cheapest disassembly releasing " + p.partSetName(parts);
            } else if (from->count() > 0) {
              const auto ids = configurationNodes(g, p, opts->from, "--from", "\"" + opts->from + "\"");
              r = recoveryPlans(g, p, ids, po);
              what = "cheapest completion from " + opts->from;
            } else {
              r = bestAssemblyPlans(g, p, po);
            }
            const auto costs = hyperarcCosts(g, p, rel->count() == 0 ? CostKind::Assembly : CostKind::Disassembly);
            if (opts->json) {
              PlanJsonOptions jo;
              jo.motions = rel->count() > 0 ? MotionKind::Disassembly : MotionKind::Assembly;
              jo.ties = opts->all;
              jo.sequences = opts->sequences;
              jo.maxSequences = opts->maxSequences;
              writePlanJson(std::cout, g, p, r, jo);
            } else if (r.status != PlanStatus::Solved) {
              // Said once, on standard error, below.
            } else {
              std::cout << p.name << ": " << what << ": cost " << r.cost << "  (" << r.method << ", " << r.expanded
                        << " of " << g.nodeCount() << " nodes expanded)\n";
              if (opts->all)
                std::cout << "optimal plans: " << r.optimalTrees << (r.listedAll ? "" : " (listing the first ones)")
                          << "\n";
              for (std::size_t k = 0; k < r.plans.size(); ++k) {
                const Plan& plan = r.plans[k];
                std::cout << "plan " << k + 1 << ", cost " << plan.cost << ":\n";
                std::map<std::uint32_t, std::uint32_t> split;
                for (std::uint32_t h : plan.hyperarcs) split[g.arcParent(h)] = h;
                if (plan.hyperarcs.empty()) std::cout << "    (nothing to do)\n";
                else printTree(std::cout, g, split, costs, 0, 0);
                Cost sofar = 0;
                for (std::size_t i = 0; i < plan.steps.size(); ++i) {
                  const auto& st = plan.steps[i];
                  sofar += st.weight;
                  std::cout << "  " << i + 1 << ". level " << st.level << ": " << stepText(g, st.hyperarc, r.direction)
                            << "  (" << g.operationNames[g.arcOperation(st.hyperarc)] << ", weight " << st.weight
                            << ", total " << sofar << ")\n";
                }
                if (opts->sequences) {
                  const auto seqs = planSequences(g, plan, r.direction, opts->maxSequences);
                  std::cout << "  " << seqs.sequences.size() << (seqs.complete ? "" : "+") << " orders:\n";
                  for (const auto& seq : seqs.sequences) {
                    std::cout << "   ";
                    for (std::uint32_t h : seq) std::cout << " h" << h;
                    std::cout << "\n";
                  }
                }
              }
              if (!opts->all && opts->k == 0) std::cout << "(--all lists every optimal plan, --k N the N cheapest)\n";
            }
            std::cout.flush();
            if (r.status != PlanStatus::Solved) {
              std::cerr << "asmplan: no " << what << " for " << p.name << ": " << r.reason << "\n";
              return kNoPlan;
            }
            return kOk;
          }};
}

}  // namespace asmplan::app
