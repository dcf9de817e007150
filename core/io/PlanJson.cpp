#include "core/io/PlanJson.hpp"

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "core/io/PoseJson.hpp"

namespace asmplan {

namespace {

nlohmann::ordered_json partsJson(const AndOrGraph& g, std::size_t node) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  g.nodeParts(node).forEach([&](int i) { a.push_back(g.partNames[i]); });
  return a;
}

double micrometres(double x) { return std::round(x * 1e6) / 1e6; }

// A step's motion for the next tool: what moves, the way it travels, and its
// parts' poses before and after.
void motionJson(nlohmann::ordered_json& sj, const Product& p, const StepMotion& m) {
  nlohmann::ordered_json moving = nlohmann::ordered_json::array();
  m.moving.forEach([&](int i) { moving.push_back(p.parts[static_cast<std::size_t>(i)].name); });
  sj["moving"] = moving;
  sj["travel"] = roundedVector(m.travel);
  sj["distance"] = micrometres(m.distance);
  if (m.asideDistance > 0) sj["aside"] = {{"travel", roundedVector(m.aside)}, {"distance", micrometres(m.asideDistance)}};
  if (m.screw) sj["screw"] = {{"axis_point", roundedVector(m.axisPoint)}, {"turns", m.turns}};
  nlohmann::ordered_json poses = nlohmann::ordered_json::array();
  for (const PartMotion& pm : m.parts)
    poses.push_back({{"part", p.parts[static_cast<std::size_t>(pm.part)].name},
                     {"before", poseJson(pm.before)},
                     {"after", poseJson(pm.after)}});
  sj["poses"] = poses;
}

nlohmann::ordered_json planJson(const AndOrGraph& g, const Product& p, const PlanResult& r, const Plan& plan,
                                const PlanJsonOptions& o) {
  nlohmann::ordered_json pj;
  pj["cost"] = plan.cost;
  pj["hyperarcs"] = plan.hyperarcs;
  std::map<std::uint32_t, StepMotion> motions;
  for (auto& m : stepMotions(g, p, plan, o.motions)) motions.emplace(m.hyperarc, std::move(m));
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (const auto& st : plan.steps) {
    nlohmann::ordered_json sj;
    sj["hyperarc"] = st.hyperarc;
    sj["parent"] = partsJson(g, g.arcParent(st.hyperarc));
    nlohmann::ordered_json kids = nlohmann::ordered_json::array();
    for (std::uint32_t c : g.arcChildren(st.hyperarc)) kids.push_back(partsJson(g, c));
    sj["children"] = kids;
    sj["operation"] = g.operationNames[g.arcOperation(st.hyperarc)];
    sj["weight"] = st.weight;
    sj["level"] = st.level;
    if (const auto m = motions.find(st.hyperarc); m != motions.end()) motionJson(sj, p, m->second);
    steps.push_back(sj);
  }
  pj["steps"] = steps;
  if (o.sequences) {
    const auto seqs = planSequences(g, plan, r.direction, o.maxSequences);
    pj["sequences"] = seqs.sequences;
    pj["sequences_complete"] = seqs.complete;
  }
  return pj;
}

}  // namespace

void writePlanJson(std::ostream& out, const AndOrGraph& g, const Product& p, const PlanResult& r,
                   const PlanJsonOptions& o) {
  nlohmann::ordered_json j;
  j["status"] = r.status == PlanStatus::Solved ? "solved" : "no-plan";
  if (r.status != PlanStatus::Solved) {
    j["reason"] = r.reason;
  } else {
    j["cost"] = r.cost;
    nlohmann::ordered_json plans = nlohmann::ordered_json::array();
    for (const auto& plan : r.plans) plans.push_back(planJson(g, p, r, plan, o));
    j["plans"] = plans;
    if (o.ties) {
      j["optimal_trees"] = r.optimalTrees.str();
      j["listed_all"] = r.listedAll;
    }
  }
  j["search"] = {{"method", r.method}, {"expanded", r.expanded}, {"nodes", g.nodeCount()}};
  out << j.dump(2) << "\n";
}

}  // namespace asmplan
