#include "core/animation/StepMotions.hpp"

#include <map>

#include "core/animation/Storyboard.hpp"

namespace asmplan {

std::vector<StepMotion> stepMotions(const AndOrGraph& g, const Product& p, const Plan& plan, MotionKind kind) {
  const Storyboard sb = kind == MotionKind::Assembly ? assemblyStoryboard(g, p, plan)
                                                     : releaseStoryboard(g, p, plan, PartSet{});
  std::map<std::uint32_t, const StoryStep*> byArc;
  for (const StoryStep& s : sb.steps)
    if (s.kind == StoryStep::Join || s.kind == StoryStep::Split) byArc[s.hyperarc] = &s;
  std::vector<StepMotion> out;
  for (const PlanStep& ps : plan.steps) {
    const auto it = byArc.find(ps.hyperarc);
    if (it == byArc.end()) continue;
    const StoryStep& s = *it->second;
    StepMotion m;
    m.hyperarc = ps.hyperarc;
    m.moving = s.moving;
    // A join brings the moving side back against the way it left.
    m.travel = s.kind == StoryStep::Join ? -s.direction : s.direction;
    m.distance = s.distance;
    m.aside = s.side;
    m.asideDistance = s.sideDistance;
    m.screw = s.screw;
    m.axisPoint = s.axisPoint;
    m.turns = s.turns;
    // The frame of the step: the rest of the parent, which moves as one body.
    const PartSet rest = g.nodeParts(g.arcParent(ps.hyperarc)).minus(s.moving);
    auto fixture = [&](double t) {
      if (rest.none()) return Eigen::Isometry3d::Identity();
      const int f = rest.lowest();
      return Eigen::Isometry3d(sb.pose(p, f, t) * p.parts[static_cast<std::size_t>(f)].pose.inverse());
    };
    const Eigen::Isometry3d atStart = fixture(s.start).inverse(), atEnd = fixture(s.end).inverse();
    s.moving.forEach([&](int i) {
      PartMotion pm;
      pm.part = i;
      pm.before = atStart * sb.pose(p, i, s.start);
      pm.after = atEnd * sb.pose(p, i, s.end);
      m.parts.push_back(pm);
    });
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace asmplan
