#include "core/scheduling/ScheduleRun.hpp"

#include <sstream>

#include "core/graph/JoinIndex.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/support/InputError.hpp"

namespace asmplan {

std::optional<double> ScheduleResult::average(std::size_t representation, bool onlinePolicy) const {
  long long sum = 0, count = 0;
  for (const auto& row : onlinePolicy ? online : exact)
    if (row[representation].actions) sum += *row[representation].actions, ++count;
  if (count == 0) return std::nullopt;
  return static_cast<double>(sum) / static_cast<double>(count);
}

std::string ScheduleResult::ordersKind() const {
  return ordersText == "all" || ordersText.rfind("sample:", 0) == 0 ? ordersText : "listed";
}

ScheduleResult scheduleArrivalOrders(const AndOrGraph& g, const Product& p, const ScheduleRequest& q) {
  if (p.partCount() > 64)
    throw InputError(p.sourceFile, "",
                     "schedule handles products of up to 64 parts; this one has " + std::to_string(p.partCount()));
  ScheduleResult r;
  r.ordersText = q.orders.empty() ? (p.partCount() <= 8 ? "all" : "sample:1000:1") : q.orders;
  auto orders = arrivalOrders(p, r.ordersText, "--orders");
  const JoinIndex joins(g);

  if (q.fixed.empty() || q.precedence.empty()) {
    const PlanResult best = bestAssemblyPlans(g, p, {});
    if (best.status != PlanStatus::Solved) {
      r.status = ScheduleResult::Status::NoPlan;
      r.noPlanReason = best.reason;
      return r;
    }
    r.sequence = sequenceOfPlan(best.plans[0]);
    r.diagram = diagramOfTree(g, p, best.plans[0]);
  }
  if (!q.fixed.empty()) r.sequence = parseFixedSequence(p, joins, q.fixed, "--fixed");
  if (!q.precedence.empty()) r.diagram = parsePrecedenceDiagram(p, q.precedence, "--precedence");

  std::optional<RepresentationComparison> reps;
  try {
    reps.emplace(g, p, joins, r.sequence, r.diagram, q.arms, q.maxStates);
  } catch (const WorkstationLimit& e) {
    throw InputError(p.sourceFile, "", std::string(e.what()) + " (raise --max-states, or use fewer parts)");
  }

  r.requested = orders.size();
  r.exact.resize(orders.size());
  if (q.online) r.online.resize(orders.size());
  std::size_t done = 0;
  for (std::size_t o = 0; o < orders.size() && !q.deadline.expired(); ++o, ++done)
    for (int k = 0; k < RepresentationComparison::kCount; ++k) {
      const auto rk = static_cast<std::size_t>(k);
      try {
        auto& f = r.exact[o][rk];
        f.actions = reps->leastActions(k, orders[o], q.actions ? &f.trace : nullptr);
        if (q.online) {
          auto& on = r.online[o][rk];
          on.actions = reps->onlineActions(k, orders[o], q.actions ? &on.trace : nullptr);
        }
      } catch (const WorkstationLimit& e) {
        std::string order;
        for (int i : orders[o]) order += (order.empty() ? "" : ",") + p.parts[static_cast<std::size_t>(i)].name;
        throw InputError("--max-states", std::to_string(q.maxStates),
                         std::string(e.what()) + " (" + RepresentationComparison::key(k) + ", order " + order +
                             "); raise --max-states or use fewer parts");
      }
    }
  if (done < orders.size()) {
    if (done == 0)
      throw InputError("--time-limit", "", "the time limit ran out before the first arrival order was scheduled");
    std::ostringstream m;
    m << "the time limit of " << q.deadline.seconds() << " s ran out after " << done << " of " << orders.size()
      << " arrival orders: the figures are for those";
    r.partial = m.str();
    orders.resize(done);
    r.exact.resize(done);
    if (q.online) r.online.resize(done);
  }
  for (int k = 0; k < RepresentationComparison::kCount; ++k) r.obstacles[static_cast<std::size_t>(k)] = reps->obstacle(k);
  r.orders = std::move(orders);
  return r;
}

}  // namespace asmplan
