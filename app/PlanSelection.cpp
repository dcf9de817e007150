#include "app/PlanSelection.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/graph/ConfigurationNodes.hpp"
#include "core/support/InputError.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/search/PlanSearch.hpp"

namespace asmplan::app {

namespace {

// Checks that the ids form one tree from the root down to single parts (or,
// for a partial tree, down to any subassemblies).
void checkTree(const AndOrGraph& g, const std::vector<std::uint32_t>& arcs, const std::string& option,
               const std::string& spec, bool partial) {
  std::map<std::uint32_t, std::uint32_t> split;
  for (std::uint32_t h : arcs) {
    if (h >= g.hyperarcCount())
      throw InputError(option, spec, "no hyperarc h" + std::to_string(h) + " (the graph has " +
                                         std::to_string(g.hyperarcCount()) + ")");
    if (!split.emplace(g.arcParent(h), h).second)
      throw InputError(option, spec, "two hyperarcs split " + g.nodeName(g.arcParent(h)) + ": a tree splits each node once");
  }
  std::vector<std::uint32_t> stack{0};
  std::set<std::uint32_t> used;
  while (!stack.empty()) {
    const std::uint32_t n = stack.back();
    stack.pop_back();
    auto it = split.find(n);
    if (it == split.end()) {
      if (g.nodeSize(n) > 1 && !partial)
        throw InputError(option, spec, "the tree leaves " + g.nodeName(n) + " unsplit (it must reach single parts)");
      continue;
    }
    used.insert(it->second);
    for (std::uint32_t c : g.arcChildren(it->second)) stack.push_back(c);
  }
  for (std::uint32_t h : arcs)
    if (!used.count(h))
      throw InputError(option, spec, "h" + std::to_string(h) + " is not reached from the whole product through the others");
}

std::string costText(Cost c) { return std::to_string(c); }

}  // namespace

PlanSelection selectPlans(const AndOrGraph& g, const Product& p, const std::string& spec, const std::string& option) {
  PlanSelection s;
  PlanOptions all;
  all.all = true;
  all.maxListed = 100;
  auto take = [&](const PlanResult& r, const std::string& what) {
    if (r.status != PlanStatus::Solved) {
      s.found = false;
      s.reason = "no " + what + ": " + r.reason;
      s.name = what;
      return;
    }
    for (const auto& plan : r.plans) s.trees.push_back(plan.hyperarcs);
    const std::size_t n = r.plans.size();
    s.name = what + ": cost " + costText(r.cost) +
             (n > 1 ? " (" + std::to_string(n) + (r.listedAll ? "" : "+") + " optimal trees)" : "");
  };
  if (spec == "best") {
    take(bestAssemblyPlans(g, p, all), "best plan");
  } else if (!spec.empty() && spec.size() <= 6 && spec.find_first_not_of("0123456789") == std::string::npos) {
    // The N-th cheapest plan, as plan --k N lists them and the viewer's plan N.
    const std::size_t n = std::stoul(spec);
    if (n == 0) throw InputError(option, "\"" + spec + "\"", "plans are numbered from 1 (the best)");
    PlanOptions k;
    k.k = n;
    const PlanResult r = bestAssemblyPlans(g, p, k);
    if (r.status != PlanStatus::Solved) {
      s.found = false;
      s.reason = "no plan " + spec + ": " + r.reason;
      s.name = "plan " + spec;
      return s;
    }
    if (r.plans.size() < n)
      throw InputError(option, "\"" + spec + "\"",
                       "the product has " + std::to_string(r.plans.size()) + " assembly plans: give 1 to " +
                           std::to_string(r.plans.size()));
    s.trees.push_back(r.plans[n - 1].hyperarcs);
    s.name = "plan " + spec + " of the cheapest: cost " + costText(r.plans[n - 1].cost);
  } else if (spec.rfind("release:", 0) == 0) {
    const std::string parts = spec.substr(8);
    const PartSet set = parsePartSet(p, parts, option, "\"" + spec + "\"");
    take(releasePlans(g, p, set, all), "release " + p.partSetName(set));
  } else if (spec.rfind("recover:", 0) == 0) {
    const std::string config = spec.substr(8);
    s.marked = configurationNodes(g, p, config, option, "\"" + spec + "\"");
    take(recoveryPlans(g, p, s.marked, all), "recovery from " + config);
  } else if (spec.rfind("tree:", 0) == 0 || spec.rfind("partial:", 0) == 0) {
    const bool partial = spec[0] == 'p';
    const std::string ids = spec.substr(partial ? 8 : 5);
    std::vector<std::uint32_t> arcs;
    for (const std::string& written : splitTrimmed(ids, ',')) {
      const std::string item = !written.empty() && written[0] == 'h' ? written.substr(1) : written;  // as printed: h7
      if (item.empty() || item.size() > 9 || item.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(option, "\"" + spec + "\"",
                         "hyperarc ids are h7 or 7, separated by ',', got \"" + written + "\"");
      arcs.push_back(static_cast<std::uint32_t>(std::stoul(item)));
    }
    checkTree(g, arcs, option, "\"" + spec + "\"", partial);
    Cost cost = 0;
    for (std::uint32_t h : arcs) cost += g.arcWeight(h);
    std::sort(arcs.begin(), arcs.end());
    s.trees.push_back(arcs);
    s.name = (partial ? "partial tree " : "tree ") + ids + ": cost " + costText(cost);
  } else {
    throw InputError(option, "\"" + spec + "\"",
                     "expected best, N (the N-th cheapest plan), release:PART[+PART...], recover:CONFIGURATION, "
                     "tree:HYPERARC-IDS or "
                     "partial:HYPERARC-IDS");
  }
  return s;
}

}  // namespace asmplan::app
