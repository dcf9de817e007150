#include "core/io/ScheduleJson.hpp"

namespace asmplan {

using J = nlohmann::ordered_json;

namespace {

J value(const std::optional<int>& v) { return v ? J(*v) : J(nullptr); }

}  // namespace

J scheduleJson(const AndOrGraph& g, const Product& p, const ScheduleRequest& q, const ScheduleResult& r) {
  const char* names[3] = {RepresentationComparison::key(0), RepresentationComparison::key(1),
                          RepresentationComparison::key(2)};
  auto averages = [&](bool online) {
    J a;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto v = r.average(k, online);
      a[names[k]] = v ? J(*v) : J(nullptr);
    }
    return a;
  };
  J j;
  if (!r.partial.empty())
    j["partial"] = {{"orders_done", r.orders.size()}, {"orders_requested", r.requested}, {"reason", r.partial}};
  j["arms"] = q.arms;
  j["product"] = p.name;
  j["fixed_sequence"] = fixedSequenceText(g, r.sequence);
  j["precedence_diagram"] = precedenceDiagramText(p, r.diagram);
  j["orders_kind"] = r.ordersKind();
  J list = J::array();
  for (std::size_t o = 0; o < r.orders.size(); ++o) {
    J e;
    J order = J::array();
    for (int i : r.orders[o]) order.push_back(p.parts[static_cast<std::size_t>(i)].name);
    e["order"] = order;
    for (std::size_t k = 0; k < 3; ++k) e[names[k]] = value(r.exact[o][k].actions);
    if (q.online) {
      J on;
      for (std::size_t k = 0; k < 3; ++k) on[names[k]] = value(r.online[o][k].actions);
      e["online"] = on;
    }
    J reasons = J::object();
    for (std::size_t k = 0; k < 3; ++k)
      if (!r.obstacles[k].empty()) reasons[names[k]] = r.obstacles[k];
    if (!reasons.empty()) e["reasons"] = reasons;
    if (q.actions) {
      J acts;
      for (std::size_t k = 0; k < 3; ++k) {
        J a = J::array();
        for (const auto& x : r.exact[o][k].trace) a.push_back(actionText(g, x));
        acts[names[k]] = a;
      }
      e["actions"] = acts;
    }
    list.push_back(e);
  }
  j["orders"] = list;
  j["average"] = averages(false);
  if (q.online) j["average"]["online"] = averages(true);
  return j;
}

}  // namespace asmplan
