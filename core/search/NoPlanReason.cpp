#include "core/search/NoPlanReason.hpp"

#include <algorithm>

#include "core/support/Remedy.hpp"

namespace asmplan {

namespace {

std::string blockedSplitRemedy() { return remedyClause(Remedy::ExplainSplit, " (", " shows what blocks a split)"); }

}  // namespace

std::vector<bool> completableNodes(const AndOrGraph& g) {
  std::vector<bool> ok(g.nodeCount(), false);
  for (std::size_t v = g.nodeCount(); v-- > 0;) {
    if (g.nodeSize(v) == 1) {
      ok[v] = true;
      continue;
    }
    for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v) && !ok[v]; ++h) {
      bool all = true;
      for (std::uint32_t c : g.arcChildren(h)) all = all && ok[c];
      ok[v] = all;
    }
  }
  return ok;
}

std::string noPlanReason(const Product& p, const BuildResult& r) {
  if (r.status == BuildStatus::NotAssemblable) {
    const auto comps = liaisonComponents(p);
    if (comps.size() > 1) {
      std::string m = "the liaison graph is not connected: it has " + std::to_string(comps.size()) + " components (";
      for (std::size_t k = 0; k < comps.size(); ++k) {
        if (k == 4) {
          m += ", ...";
          break;
        }
        m += (k ? ", " : "") + p.partSetName(comps[k]);
      }
      return m + "); add the liaisons that join them";
    }
    return r.message;
  }
  if (r.status == BuildStatus::LimitReached || r.status == BuildStatus::TimeLimit) return r.message;
  return noPlanReason(p, r.graph);
}

std::vector<std::uint32_t> stuckNodes(const AndOrGraph& g) {
  std::vector<std::uint32_t> stuck;
  for (std::uint32_t v = 0; v < g.nodeCount(); ++v)
    if (g.nodeSize(v) > 1 && g.firstArc(v) == g.lastArc(v)) stuck.push_back(v);
  return stuck;
}

std::string noPlanReason(const Product& p, const AndOrGraph& g) {
  if (g.nodeCount() == 0) return "the graph is empty";
  const auto ok = completableNodes(g);
  if (ok[0]) return "";
  if (g.firstArc(0) == g.lastArc(0))
    return "no split of the whole product is feasible" + blockedSplitRemedy();
  std::string m = "every split of the whole product leads to a subassembly that cannot be taken apart:";
  int listed = 0;
  for (std::uint32_t v : stuckNodes(g)) {
    if (listed == 3) break;
    m += (listed ? "," : "") + std::string(" ") + p.partSetName(g.nodeParts(v));
    ++listed;
  }
  if (listed)
    m += std::string(listed == 1 ? " has" : " have") + " no feasible split" + blockedSplitRemedy();
  if (!p.subassemblies.empty() || !p.interchangeable.empty())
    m += "; only splits that keep the declared subassemblies and groups of interchangeable parts whole are "
         "considered: review them in product.json";
  return m;
}

PartSet noPlanParts(const ProductAnalysis& a, const BuildResult& r) {
  const Product& p = a.product();
  if (r.status == BuildStatus::NotAssemblable) {
    if (!a.inseparablePairs().empty()) {
      PartSet pairs;
      for (auto [i, j] : a.inseparablePairs()) pairs.set(i), pairs.set(j);
      return pairs;
    }
    auto comps = liaisonComponents(p);
    if (comps.size() > 1) {
      std::stable_sort(comps.begin(), comps.end(), [](const PartSet& x, const PartSet& y) { return x.count() > y.count(); });
      return p.allParts().minus(comps.front());
    }
    return a.stability().fall(p.allParts()).falling;
  }
  if (r.status != BuildStatus::Complete) return {};
  const AndOrGraph& g = r.graph;
  if (g.nodeCount() == 0 || completableNodes(g)[0]) return {};
  PartSet stuck;
  for (std::size_t v = 1; v < g.nodeCount(); ++v)
    if (g.nodeSize(v) > 1 && g.firstArc(v) == g.lastArc(v) && (stuck.none() || g.nodeParts(v).count() < stuck.count()))
      stuck = g.nodeParts(v);
  return stuck;
}

}  // namespace asmplan
