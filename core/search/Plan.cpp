#include "core/search/Plan.hpp"

#include <algorithm>
#include <functional>
#include <map>

namespace asmplan {

namespace {

// For each tree hyperarc, the tree hyperarcs directly below it (whose parent
// node is one of its children).
std::map<std::uint32_t, std::vector<std::uint32_t>> below(const AndOrGraph& g, const std::vector<std::uint32_t>& arcs) {
  std::map<std::uint32_t, std::uint32_t> byParent;  // node -> tree hyperarc splitting it
  for (std::uint32_t h : arcs) byParent[g.arcParent(h)] = h;
  std::map<std::uint32_t, std::vector<std::uint32_t>> out;
  for (std::uint32_t h : arcs) {
    auto& list = out[h];
    for (std::uint32_t c : g.arcChildren(h)) {
      auto it = byParent.find(c);
      if (it != byParent.end()) list.push_back(it->second);
    }
  }
  return out;
}

}  // namespace

Plan makePlan(const AndOrGraph& g, const ArcCosts& arcCost, std::vector<std::uint32_t> arcs,
              PlanDirection direction) {
  std::sort(arcs.begin(), arcs.end());
  Plan plan;
  plan.hyperarcs = arcs;
  const auto sub = below(g, arcs);
  // Assembly: a join's level is one more than the deepest join below it.
  // Disassembly: a split's level is its depth from the root.
  std::map<std::uint32_t, int> level;
  std::function<int(std::uint32_t)> height = [&](std::uint32_t h) {
    int l = 0;
    for (std::uint32_t k : sub.at(h)) l = std::max(l, height(k) + 1);
    return level[h] = l;
  };
  if (direction == PlanDirection::Assembly) {
    for (std::uint32_t h : arcs) height(h);
  } else {
    std::function<void(std::uint32_t, int)> depth = [&](std::uint32_t h, int d) {
      level[h] = d;
      for (std::uint32_t k : sub.at(h)) depth(k, d + 1);
    };
    // The root split is the one whose parent is no tree hyperarc's child.
    std::vector<std::uint32_t> children;
    for (const auto& [h, list] : sub) children.insert(children.end(), list.begin(), list.end());
    for (std::uint32_t h : arcs)
      if (std::find(children.begin(), children.end(), h) == children.end()) depth(h, 0);
  }
  for (std::uint32_t h : arcs) {
    plan.steps.push_back({h, level.at(h), arcCost[h]});
    plan.cost += arcCost[h];
  }
  // By level; within a level, larger subassemblies first for disassembly,
  // smaller first for assembly (parent ids grow as subassemblies shrink).
  std::stable_sort(plan.steps.begin(), plan.steps.end(), [&](const PlanStep& a, const PlanStep& b) {
    if (a.level != b.level) return a.level < b.level;
    const auto pa = g.arcParent(a.hyperarc), pb = g.arcParent(b.hyperarc);
    return direction == PlanDirection::Assembly ? pa > pb : pa < pb;
  });
  return plan;
}

SequenceList planSequences(const AndOrGraph& g, const Plan& plan, PlanDirection direction, std::size_t limit) {
  const auto sub = below(g, plan.hyperarcs);
  // prerequisites: assembly needs the joins below first; disassembly the split above.
  std::map<std::uint32_t, std::vector<std::uint32_t>> before;
  for (std::uint32_t h : plan.hyperarcs) before[h];
  for (const auto& [h, list] : sub)
    for (std::uint32_t k : list) {
      if (direction == PlanDirection::Assembly) before[h].push_back(k);
      else before[k].push_back(h);
    }
  SequenceList out;
  std::vector<std::uint32_t> current;
  std::map<std::uint32_t, bool> done;
  std::function<void()> go = [&]() {
    if (!out.complete) return;
    if (current.size() == plan.hyperarcs.size()) {
      if (out.sequences.size() >= limit) {
        out.complete = false;
        return;
      }
      out.sequences.push_back(current);
      return;
    }
    for (std::uint32_t h : plan.hyperarcs) {
      if (done[h]) continue;
      bool ready = true;
      for (std::uint32_t k : before[h]) ready = ready && done[k];
      if (!ready) continue;
      done[h] = true;
      current.push_back(h);
      go();
      current.pop_back();
      done[h] = false;
    }
  };
  go();
  return out;
}

std::string stepText(const AndOrGraph& g, std::uint32_t h, PlanDirection direction) {
  std::string kids;
  for (std::uint32_t c : g.arcChildren(h))
    kids += (kids.empty() ? "" : direction == PlanDirection::Assembly ? " + " : " | ") + g.nodeName(c);
  const std::string parent = g.nodeName(g.arcParent(h));
  return direction == PlanDirection::Assembly ? "join " + kids + " -> " + parent : "split " + parent + " -> " + kids;
}

}  // namespace asmplan
