#include "app/ViewerSession.hpp"

#include <algorithm>
#include <optional>
#include <set>

#include "core/scheduling/ArmAssignment.hpp"
#include "core/scheduling/ArrivalOrders.hpp"
#include "core/scheduling/FixedSequence.hpp"
#include "core/support/InputError.hpp"
#include "core/search/NoPlanReason.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/scheduling/PrecedenceDiagram.hpp"
#include "core/scheduling/RepresentationComparison.hpp"
#include "core/graph/ConfigurationNodes.hpp"
#include "core/graph/SplitExplanation.hpp"
#include "core/animation/Storyboard.hpp"
#include "core/scheduling/Workstation.hpp"

namespace asmplan::app {

namespace {

constexpr std::size_t kListed = 5;  // plans in the list
constexpr int kArms = 2;
constexpr std::size_t kInfoLines = 8;  // the reason for no plan, in the info panel

}  // namespace

ViewerSession::ViewerSession(const ProductAnalysis& analysis, const AndOrGraph& g, std::string file,
                             std::size_t maxStates)
    : maxStates_(maxStates), analysis_(analysis), p_(analysis.product()), g_(g), file_(std::move(file)) {
  if (!p_.hasGeometry) throw InputError(p_.sourceFile, "", "this product has no geometry (meshes) to view");
  PlanOptions ko;
  ko.k = kListed;
  kbest_ = bestAssemblyPlans(g_, p_, ko);
  if (hasPlan()) selectPlan(1, "line 0");
}

void ViewerSession::showNoPlan(const std::string& why, const PartSet& fault) {
  noPlan_ = why;
  c_ = {};
  c_.title = "no assembly plan";
  c_.info = {fault.any() ? "at fault (red): " + p_.partSetName(fault) : "no assembly plan"};
  // The reason, a line an item, each item up to its first "; " (what is
  // wrong, before how to fix it): the sidebar wraps them; the whole text
  // went to standard error.
  bool cut = false;
  for (std::size_t at = 0; at < why.size();) {
    const std::size_t end = std::min(why.find('\n', at), why.size());
    std::string line = why.substr(at, end - at);
    if (const std::size_t semi = line.find("; "); semi != std::string::npos) line.resize(semi), cut = true;
    if (c_.info.size() > kInfoLines) {
      c_.info.push_back("... and more");
      cut = true;
      break;
    }
    c_.info.push_back(line);
    at = end + 1;
  }
  if (cut) c_.info.push_back("(the whole reason, with its fix, is on standard error)");
  if (fault.any()) c_.tints = {{fault, {0.85f, 0.1f, 0.1f}}};
  c_.markedNodes = stuckNodes(g_);
  c_.markedName = "no plan: the stuck cards cannot be taken apart";
}

// The plans by what they do, not by hyperarc ids: plan 1 as the parts it
// adds, step by step (the smaller side of each join); each other plan by
// its steps that plan 1 does not have, so that tied plans read apart.
void ViewerSession::listPlans(int selected) {
  // A step by the piece it adds (its smallest child, when only one is that
  // small), else by the subassembly it makes.
  auto added = [&](std::uint32_t h) {
    PartSet smallest = p_.allParts();
    int ties = 0;
    for (std::uint32_t c : g_.arcChildren(h)) {
      const int n = g_.nodeParts(c).count();
      if (n < smallest.count()) smallest = g_.nodeParts(c), ties = 1;
      else if (n == smallest.count()) ++ties;
    }
    if (ties > 1) smallest = g_.nodeParts(g_.arcParent(h));
    const std::string name = p_.partSetName(smallest);
    if (name.size() <= 24 || smallest.count() == 1) return name;
    return p_.parts[static_cast<std::size_t>(smallest.lowest())].name + "+" + std::to_string(smallest.count() - 1) +
           " more";
  };
  c_.plans.clear();
  const std::set<std::uint32_t> first =
      kbest_.plans.empty() ? std::set<std::uint32_t>{}
                           : std::set<std::uint32_t>(kbest_.plans[0].hyperarcs.begin(), kbest_.plans[0].hyperarcs.end());
  for (std::size_t k = 0; k < kbest_.plans.size(); ++k) {
    std::string steps;
    for (const PlanStep& st : kbest_.plans[k].steps)
      if (k == 0 || !first.count(st.hyperarc)) steps += (steps.empty() ? "" : ", ") + added(st.hyperarc);
    c_.plans.push_back(std::to_string(k + 1) + ". cost " + std::to_string(kbest_.plans[k].cost) +
                       (k == 0 ? ": " : ", unlike 1: ") + steps);
  }
  c_.selectedPlan = selected - 1;
}

void ViewerSession::selectPlan(int n, const std::string& place) {
  PlanOptions o;
  o.k = static_cast<std::size_t>(n);
  const PlanResult r = static_cast<std::size_t>(n) <= kListed ? kbest_ : bestAssemblyPlans(g_, p_, o);
  if (static_cast<int>(r.plans.size()) < n)
    throw InputError(file_, place,
                     "plan " + std::to_string(n) + ": the product has only " + std::to_string(r.plans.size()) + " plans");
  const Plan& plan = r.plans[static_cast<std::size_t>(n - 1)];
  c_ = {};
  c_.storyboard = assemblyStoryboard(g_, p_, plan);
  c_.title = "plan " + std::to_string(n) + ", cost " + std::to_string(plan.cost);
  c_.info = {"plan " + std::to_string(n) + ": " + std::to_string(plan.steps.size()) + " joins, cost " +
             std::to_string(plan.cost)};
  listPlans(n <= static_cast<int>(kListed) ? n : 0);
}

bool ViewerSession::apply(const ScriptAction& a) {
  const std::string place = "line " + std::to_string(a.line);
  const std::string& file = file_;
  const Product& p = p_;
  const AndOrGraph& g = g_;
  const int selected = c_.selectedPlan + 1;
  auto needPlan = [&] {
    if (!hasPlan()) throw InputError(file, place, "the product has no assembly plan: " + (noPlan_.empty() ? kbest_.reason : noPlan_));
  };
  auto fresh = [&] {  // a new view, the plan list kept
    c_ = {};
    listPlans(selected);
  };
  switch (a.kind) {
    case ScriptAction::Plan:
      needPlan();
      selectPlan(std::stoi(a.args[0]), place);
      return true;
    case ScriptAction::Release: {
      const PartSet parts = parsePartSet(p, a.args[0], file, place);
      const PlanResult r = releasePlans(g, p, parts, {});
      if (r.status != PlanStatus::Solved) throw InputError(file, place, "no disassembly frees " + a.args[0] + ": " + r.reason);
      fresh();
      c_.storyboard = releaseStoryboard(g, p, r.plans[0], parts);
      c_.title = "release " + p.partSetName(parts) + ", cost " + std::to_string(r.cost);
      c_.info = {"release " + p.partSetName(parts) + ": cost " + std::to_string(r.cost),
                 std::to_string(r.plans[0].steps.size()) + " splits, then the part is taken out"};
      c_.asked.release = p.partSetName(parts);
      return true;
    }
    case ScriptAction::Break: {
      const PartSet block = parsePartSet(p, a.args[0], file, place);
      if (g.findNode(block) < 0) throw InputError(file, place, a.args[0] + " is not a subassembly of the AND/OR graph");
      // The pieces: the block, cut in two or more; then the rest of the
      // product as it stood.
      const std::string& pieces = a.args[1];
      PartSet seen;
      const auto texts = splitTrimmed(pieces, ',');
      for (const std::string& t : texts) {
        const PartSet piece = parsePartSet(p, t, file, place);
        if (!piece.subsetOf(block))
          throw InputError(file, place, "the piece " + t + " is not inside the block " + p.partSetName(block));
        if (piece.intersects(seen))
          throw InputError(file, place, p.partSetName(piece & seen) + " is in more than one piece of \"" + pieces + "\"");
        seen |= piece;
      }
      if (!(seen == block))
        throw InputError(file, place, "the pieces leave out " + p.partSetName(block.minus(seen)) + " of the block");
      if (texts.size() < 2)
        throw InputError(file, place, "a block falls into two pieces or more, got \"" + pieces + "\"");
      std::string config = pieces;
      const PartSet rest = p.allParts().minus(block);
      if (rest.any()) config += "," + p.partSetName(rest);
      const auto ids = configurationNodes(g, p, config, file, place);
      const PlanResult r = recoveryPlans(g, p, ids, {});
      if (r.status != PlanStatus::Solved)
        throw InputError(file, place, "the product cannot be finished from " + config + ": " + r.reason);
      fresh();
      c_.storyboard = recoveryStoryboard(g, p, r.plans[0], block);
      c_.title = "recovery from " + config + ", cost " + std::to_string(r.cost);
      c_.info = {"error: " + p.partSetName(block) + " fell into " + a.args[1],
                 "recovery: cost " + std::to_string(r.cost) + ", " + std::to_string(r.plans[0].steps.size()) + " joins"};
      c_.markedNodes = ids;
      c_.asked.block = g.findNode(block);
      c_.asked.pieces = pieces;
      return true;
    }
    case ScriptAction::Click: {
      const auto n = static_cast<std::size_t>(std::stoul(a.args[0]));
      if (n >= g.nodeCount())
        throw InputError(file, place, "no node n" + a.args[0] + " (the graph has " + std::to_string(g.nodeCount()) + ")");
      // The subassembly alone, at rest: the title and the caption speak of
      // it, not of the plan shown before.
      fresh();
      c_.shown = g.nodeParts(n);
      c_.markedNodes = {static_cast<std::uint32_t>(n)};
      c_.title = "n" + a.args[0] + ": " + g.nodeName(n);
      const std::size_t ways = g.lastArc(n) - g.firstArc(n);
      c_.info = {"n" + a.args[0] + ": " + g.nodeName(n), "internal degrees of freedom: " + std::to_string(g.nodeDof(n)),
                 std::to_string(ways) + (ways == 1 ? " way" : " ways") + " to split it"};
      return true;
    }
    case ScriptAction::Explain: {
      const auto [first, second] = parseSplit(p, a.args[0], file, place);
      const SplitExplanation e = explainSplit(analysis_, first, second);
      PartSet blockers;
      for (const auto& d : e.directions)
        for (const auto& [i, j] : d.blocks) blockers.set(j);
      fresh();  // the product at rest, assembled
      c_.title = "why " + a.args[0] + " is " + (e.feasible ? "feasible" : "infeasible");
      c_.shown = first | second;
      c_.tints = {{first, {0.2f, 0.45f, 0.9f}}, {blockers, {0.9f, 0.15f, 0.1f}}};
      c_.translucent = second;  // the moving side shows through what holds and blocks it
      c_.info = {p.partSetName(first) + " leaving " + p.partSetName(second) + ": " + (e.feasible ? "feasible" : "infeasible"),
                 "blue: moving side; red, see-through: parts that block it"};
      if (blockers.any()) c_.info.push_back("blocked by " + p.partSetName(blockers));
      c_.asked.split = a.args[0];
      return true;
    }
    case ScriptAction::Schedule: {
      needPlan();
      const std::string spec = a.args[0] == "random" ? "sample:1:" + a.args[1] : a.args[0];
      const ArrivalOrder order = arrivalOrders(p, spec, file + ": " + place)[0];
      const JoinIndex joins(g);
      // The fixed sequence and the precedence diagram of the selected plan.
      const int planNo = selected >= 1 ? selected : 1;
      const Plan& plan = kbest_.plans[static_cast<std::size_t>(planNo - 1)];
      auto tooLarge = [&](const WorkstationLimit& e) {
        return InputError(file, place, std::string(e.what()) + " (raise --max-states, or use fewer parts)");
      };
      std::optional<RepresentationComparison> compared;
      try {
        compared.emplace(g, p, joins, sequenceOfPlan(plan), diagramOfTree(g, p, plan), kArms, maxStates_);
      } catch (const WorkstationLimit& e) {
        throw tooLarge(e);
      }
      RepresentationComparison& reps = *compared;
      std::string names;
      for (int i : order) names += (names.empty() ? "" : ",") + p.parts[static_cast<std::size_t>(i)].name;
      fresh();
      c_.title = "opportunistic scheduling, " + std::to_string(kArms) + " manipulators";
      c_.info = {"arrival order " + names, "sequence and diagram of plan " + std::to_string(planNo)};
      c_.asked.order = names;
      for (int r = 0; r < RepresentationComparison::kCount; ++r) {
        std::vector<WorkstationAction> trace;
        std::optional<int> n;
        try {
          n = reps.leastActions(r, order, &trace);
        } catch (const WorkstationLimit& e) {
          throw tooLarge(e);
        }
        render::ScheduleChart chart;
        chart.name = RepresentationComparison::title(r);
        chart.arms = kArms;
        if (!n) {
          chart.summary = "cannot finish";
        } else {
          int buffered = 0;
          for (const auto& t : trace) buffered += t.kind == WorkstationAction::Buffer;
          chart.summary = std::to_string(*n) + " actions, " + std::to_string(buffered) + " put in the buffer";
          const auto arms = assignArms(g, trace, kArms);
          for (std::size_t k = 0; k < trace.size(); ++k) {
            const WorkstationAction& t = trace[k];
            render::ScheduleChart::Action act;
            using K = render::ScheduleChart::Action::Kind;
            act.kind = t.kind == WorkstationAction::Acquire  ? K::Acquire
                       : t.kind == WorkstationAction::Buffer ? K::Buffer
                       : t.kind == WorkstationAction::Retrieve ? K::Retrieve
                                                               : K::Mate;
            act.label = t.kind == WorkstationAction::Mate ? "h" + std::to_string(t.item) : g.nodeName(t.item);
            act.arms = arms[k];
            chart.actions.push_back(act);
          }
        }
        c_.info.push_back(chart.name + ": " + chart.summary + (reps.obstacle(r).empty() ? "" : ": " + reps.obstacle(r)));
        c_.schedules.push_back(chart);
      }
      return true;
    }
    case ScriptAction::Size:
    case ScriptAction::Play:
    case ScriptAction::Mouse:
    case ScriptAction::Type:
    case ScriptAction::Key:
    case ScriptAction::Screenshot:
      break;
  }
  return false;
}

}  // namespace asmplan::app
