#include "core/animation/Storyboard.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "core/mesh/CollisionQueries.hpp"
#include "core/mesh/MeshErosion.hpp"

namespace asmplan {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The global corners of the parts' bounding boxes (one point per part when
// it has no mesh).
std::vector<Eigen::Vector3d> corners(const Product& p, const PartSet& s) {
  std::vector<Eigen::Vector3d> out;
  s.forEach([&](int i) {
    const Part& part = p.parts[static_cast<std::size_t>(i)];
    if (!part.mesh) {
      out.push_back(part.pose.translation());
      return;
    }
    const Eigen::AlignedBox3d b = part.mesh->bounds();
    for (int k = 0; k < 8; ++k) out.push_back(part.pose * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
  });
  return out;
}

Eigen::Vector3d centre(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::AlignedBox3d b;
  for (const auto& q : pts) b.extend(q);
  if (b.isEmpty()) return Eigen::Vector3d::Zero();
  return b.center();
}

double extentAlong(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& d) {
  double lo = 1e300, hi = -1e300;
  for (const auto& q : pts) lo = std::min(lo, q.dot(d)), hi = std::max(hi, q.dot(d));
  return pts.empty() ? 1.0 : hi - lo;
}

double productSize(const Product& p) {
  Eigen::AlignedBox3d b;
  for (const auto& q : corners(p, p.allParts())) b.extend(q);
  return b.isEmpty() ? 1.0 : std::max(b.diagonal().norm(), 1e-9);
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

double settle(double x) {  // fast, then slowing down to rest
  x = std::clamp(x, 0.0, 1.0);
  return 1 - (1 - x) * (1 - x) * (1 - x);
}

// Whether `moving` can turn about the axis (direction through point) in
// its assembled pose without meeting `rest`: a screw or a turned cap can,
// a hex head beside a wall or two screws about one axis cannot (those
// advance without turning). Meshes eroded by half the contact tolerance,
// as for blocking; pairs that already overlap as assembled are left aside.
bool turnsFreely(const Product& p, const PartSet& moving, const PartSet& rest, const Eigen::Vector3d& axis,
                 const Eigen::Vector3d& point) {
  const CollisionQueries& queries = collisionQueries();
  std::map<int, std::shared_ptr<const CollisionModel>> models;
  auto model = [&](int i) -> const CollisionModel& {
    auto& m = models[i];
    if (!m) {
      const Part& part = p.parts[static_cast<std::size_t>(i)];
      const TriangleMesh e = erode(part.mesh->transformed(part.pose), p.contactTolerance / 2);
      m = queries.model(e.vertices, e.triangles, BoundingVolume::ObbRss);
    }
    return *m;
  };
  auto collide = [&](int i, int j, const Eigen::Isometry3d& turn) {
    return queries.collide(model(i), turn, model(j), Eigen::Isometry3d::Identity(), {}, nullptr);
  };
  bool free = true;
  moving.forEach([&](int i) {
    if (!free || !p.parts[static_cast<std::size_t>(i)].mesh) return;
    Eigen::AlignedBox3d reach;  // the part's box, and where its turn can take it
    const double radius = (p.parts[static_cast<std::size_t>(i)].pose * p.parts[static_cast<std::size_t>(i)].mesh->bounds().center() - point).norm() +
                          p.parts[static_cast<std::size_t>(i)].mesh->bounds().diagonal().norm() / 2;
    reach.extend(point - Eigen::Vector3d::Constant(radius));
    reach.extend(point + Eigen::Vector3d::Constant(radius));
    rest.forEach([&](int j) {
      if (!free || !p.parts[static_cast<std::size_t>(j)].mesh) return;
      const Part& other = p.parts[static_cast<std::size_t>(j)];
      Eigen::AlignedBox3d box;
      for (int k = 0; k < 8; ++k) box.extend(other.pose * other.mesh->bounds().corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
      if (!box.intersects(reach) || collide(i, j, Eigen::Isometry3d::Identity())) return;
      for (double degrees : {7.0, 15.0, 30.0, 45.0, 90.0, 180.0}) {
        Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
        turn.translate(point);
        turn.rotate(Eigen::AngleAxisd(degrees * kPi / 180, axis));
        turn.translate(-point);
        if (collide(i, j, turn)) {
          free = false;
          return;
        }
      }
    });
  });
  return free;
}

// The step of hyperarc h: what moves, along which direction, how far.
StoryStep stepOf(const AndOrGraph& g, const Product& p, std::uint32_t h, double gap, double turns) {
  StoryStep s;
  s.hyperarc = h;
  const auto kids = g.arcChildren(h);
  const std::uint32_t movingNode = kids[static_cast<std::size_t>(g.arcMovingChild(h))];
  const PartSet parent = g.nodeParts(g.arcParent(h));
  s.moving = g.nodeParts(movingNode);
  if (g.arcMovesTogether(h))  // the whole group of the moving part
    for (const auto& grp : p.interchangeable)
      if (grp.parts.intersects(s.moving)) s.moving = grp.parts & parent;
  const auto movingPts = corners(p, s.moving), parentPts = corners(p, parent),
             restPts = corners(p, parent.minus(s.moving));
  if (g.arcDirection(h) != kNoDirection) {
    s.direction = g.directions[g.arcDirection(h)].normalized();
  } else {
    const Eigen::Vector3d away = centre(movingPts) - centre(restPts);
    s.direction = away.norm() > 1e-9 ? away.normalized() : Eigen::Vector3d::UnitZ();
  }
  s.distance = extentAlong(parentPts, s.direction) + gap;
  const std::string& op = g.operationNames[static_cast<std::size_t>(g.arcOperation(h))];
  s.screw = op == "screw";
  s.axisPoint = centre(movingPts);
  s.turns = s.screw && turnsFreely(p, s.moving, parent.minus(s.moving), s.direction, s.axisPoint) ? std::round(turns) : 0;
  return s;
}

// For each tree hyperarc, the tree hyperarc that made its parent as a child
// (-1 for the root's).
std::map<std::uint32_t, long long> parentArcs(const AndOrGraph& g, const std::vector<std::uint32_t>& arcs) {
  std::map<std::uint32_t, std::uint32_t> madeBy;  // child node -> hyperarc
  for (std::uint32_t h : arcs)
    for (std::uint32_t c : g.arcChildren(h)) madeBy[c] = h;
  std::map<std::uint32_t, long long> out;
  for (std::uint32_t h : arcs) {
    auto it = madeBy.find(g.arcParent(h));
    out[h] = it == madeBy.end() ? -1 : static_cast<long long>(it->second);
  }
  return out;
}

void buildChains(Storyboard& sb, const Product& p, const std::map<std::uint32_t, long long>& up) {
  std::map<std::uint32_t, int> indexOf;
  for (std::size_t k = 0; k < sb.steps.size(); ++k)
    if (sb.steps[k].kind == StoryStep::Join || sb.steps[k].kind == StoryStep::Split)
      indexOf[sb.steps[k].hyperarc] = static_cast<int>(k);
  auto depth = [&](std::uint32_t h) {
    int d = 0;
    for (long long x = up.at(h); x >= 0; x = up.at(static_cast<std::uint32_t>(x))) ++d;
    return d;
  };
  sb.chains.assign(static_cast<std::size_t>(p.partCount()), {});
  for (int i = 0; i < p.partCount(); ++i) {
    std::vector<std::pair<int, int>> c;  // depth, step
    for (const auto& [h, k] : indexOf)
      if (sb.steps[static_cast<std::size_t>(k)].moving.test(i)) c.emplace_back(depth(h), k);
    for (std::size_t k = 0; k < sb.steps.size(); ++k)
      if (sb.steps[k].kind == StoryStep::Lift && sb.steps[k].moving.test(i)) c.emplace_back(-1, static_cast<int>(k));
    std::sort(c.begin(), c.end());
    for (const auto& [d, k] : c) sb.chains[static_cast<std::size_t>(i)].push_back(k);
  }
}

// The k-th of four directions across d, turning a quarter each time, so that
// the subassemblies a disassembly takes off end up apart.
Eigen::Vector3d sideways(const Eigen::Vector3d& d, int k) {
  Eigen::Vector3d a = d.cross(Eigen::Vector3d::UnitZ());
  if (a.norm() < 1e-6) a = d.cross(Eigen::Vector3d::UnitX());
  a.normalize();
  const Eigen::Vector3d b = d.cross(a).normalized();
  switch (k % 4) {
    case 0: return a;
    case 1: return b;
    case 2: return -a;
    default: return -b;
  }
}

double durationOf(const AndOrGraph& g, std::uint32_t h, const StoryboardOptions& o) {
  return std::clamp(o.secondsPerWeight * g.arcWeight(h), o.minimumStep, std::max(o.minimumStep, o.maximumStep)) *
         o.durationScale;
}

// Joins, children before parents, each as soon as its children exist. The
// exploded layout is built bottom-up: a moving child starts far enough along
// its direction to clear its sibling as laid out (with the sibling's own
// parts still apart), so that every part stands clear.
void scheduleJoins(Storyboard& sb, const AndOrGraph& g, const Product& p, const Plan& plan,
                   const StoryboardOptions& o, double begin) {
  const double gap = o.gap * productSize(p);
  std::map<std::uint32_t, double> ready;  // node -> when it is made
  std::vector<Eigen::Vector3d> offset(static_cast<std::size_t>(p.partCount()), Eigen::Vector3d::Zero());
  for (const auto& st : plan.steps) {
    StoryStep s = stepOf(g, p, st.hyperarc, gap, o.screwTurns);
    const PartSet fixed = g.nodeParts(g.arcParent(st.hyperarc)).minus(s.moving);
    double hiFixed = -1e300, loMoving = 1e300;
    for (int i = 0; i < p.partCount(); ++i) {
      if (!fixed.test(i) && !s.moving.test(i)) continue;
      for (const auto& q : corners(p, PartSet::single(i))) {
        const double x = (q + offset[static_cast<std::size_t>(i)]).dot(s.direction);
        if (fixed.test(i)) hiFixed = std::max(hiFixed, x);
        else loMoving = std::min(loMoving, x);
      }
    }
    if (hiFixed > -1e300 && loMoving < 1e300) s.distance = std::max(hiFixed - loMoving, 0.0) + gap;
    s.moving.forEach([&](int i) { offset[static_cast<std::size_t>(i)] += s.direction * s.distance; });
    s.kind = StoryStep::Join;
    s.level = st.level;
    double start = begin;
    for (std::uint32_t c : g.arcChildren(st.hyperarc))
      if (auto it = ready.find(c); it != ready.end()) start = std::max(start, it->second + o.pause * o.durationScale);
    s.start = start;
    s.end = start + durationOf(g, st.hyperarc, o);
    ready[g.arcParent(st.hyperarc)] = s.end;
    sb.steps.push_back(s);
  }
}

void finish(Storyboard& sb, const StoryboardOptions& o) {
  double end = 0;
  for (const auto& s : sb.steps) end = std::max(end, s.end);
  sb.duration = end + o.hold * o.durationScale;
}

}  // namespace

Eigen::Isometry3d Storyboard::pose(const Product& p, int part, double t) const {
  t = std::clamp(t, 0.0, duration);
  const Eigen::Isometry3d& assembled = p.parts[static_cast<std::size_t>(part)].pose;
  if (!fallOffset.empty() && t < fallEnd) {
    const double x =
        fallen.test(part) ? smoothstep((t - fallStart) / std::max(fallEnd - fallStart, 1e-9)) : 1.0;
    const Eigen::Vector3d& e = fallOffset[static_cast<std::size_t>(part)];
    // Apart, with a small drop on the way, as if it fell.
    const Eigen::Vector3d drop = Eigen::Vector3d::UnitZ() * (-0.25 * e.norm() * std::sin(kPi * x));
    return Eigen::Translation3d(e * x + drop) * assembled;
  }
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  for (int k : chains[static_cast<std::size_t>(part)]) {
    const StoryStep& s = steps[static_cast<std::size_t>(k)];
    const double x = (t - s.start) / std::max(s.end - s.start, 1e-9);
    // How far from its end position (Join) or from its start (Split, Lift).
    double away = 0;
    if (s.kind == StoryStep::Join) away = 1 - (s.screw ? smoothstep(x) : settle(x));
    else away = smoothstep(x);
    Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
    if (s.sideDistance > 0) {  // out along the direction, then aside
      a.translate(s.direction * s.distance * std::min(1.0, 2 * away) +
                  s.side * s.sideDistance * std::max(0.0, 2 * away - 1));
    } else {
      a.translate(s.direction * s.distance * away);
    }
    if (s.screw) {
      a.translate(s.axisPoint);
      a.rotate(Eigen::AngleAxisd(2 * kPi * s.turns * away, s.direction));
      a.translate(-s.axisPoint);
    }
    m = m * a;
  }
  return m * assembled;
}

int Storyboard::stepAt(double t) const {
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (t >= steps[k].start && t < steps[k].end) return static_cast<int>(k);
  return -1;
}

Storyboard assemblyStoryboard(const AndOrGraph& g, const Product& p, const Plan& plan, const StoryboardOptions& o) {
  Storyboard sb;
  sb.title = "assembly";
  scheduleJoins(sb, g, p, plan, o, o.hold * o.durationScale);
  buildChains(sb, p, parentArcs(g, plan.hyperarcs));
  finish(sb, o);
  return sb;
}

Storyboard releaseStoryboard(const AndOrGraph& g, const Product& p, const Plan& plan, const PartSet& released,
                             const StoryboardOptions& o) {
  Storyboard sb;
  sb.title = "release";
  sb.highlighted = released;
  const double size = productSize(p), gap = o.gap * size;
  std::map<std::uint32_t, double> freed;  // node -> when it stands alone
  freed[0] = o.hold * o.durationScale;
  for (const auto& st : plan.steps) {  // from the root down
    StoryStep s = stepOf(g, p, st.hyperarc, gap, o.screwTurns);
    s.kind = StoryStep::Split;
    s.level = st.level;
    auto it = freed.find(g.arcParent(st.hyperarc));
    s.start = (it == freed.end() ? o.hold * o.durationScale : it->second) + (it != freed.end() && g.arcParent(st.hyperarc) != 0 ? o.pause * o.durationScale : 0);
    s.end = s.start + 1.5 * durationOf(g, st.hyperarc, o);
    s.side = sideways(s.direction, static_cast<int>(sb.steps.size()));
    s.sideDistance = 0.6 * size;
    for (std::uint32_t c : g.arcChildren(st.hyperarc)) freed[c] = s.end;
    sb.steps.push_back(s);
  }
  // The freed parts are then taken out, aside from where the others went.
  double last = o.hold * o.durationScale;
  Eigen::Vector3d along = Eigen::Vector3d::UnitZ();
  for (const auto& s : sb.steps) {
    last = std::max(last, s.end);
    if (s.moving.intersects(released)) along = s.direction;
  }
  StoryStep lift;
  lift.kind = StoryStep::Lift;
  lift.moving = released;
  lift.direction = sideways(along, static_cast<int>(sb.steps.size()));
  lift.distance = 0.25 * productSize(p);
  lift.start = last + o.pause * o.durationScale;
  lift.end = lift.start + o.minimumStep * o.durationScale;
  sb.steps.push_back(lift);
  buildChains(sb, p, parentArcs(g, plan.hyperarcs));
  finish(sb, o);
  return sb;
}

Storyboard recoveryStoryboard(const AndOrGraph& g, const Product& p, const Plan& plan, const PartSet& broken,
                              const StoryboardOptions& o) {
  Storyboard sb;
  sb.title = "recovery";
  sb.fallen = broken;
  const double fall = std::max(o.minimumStep, 1.2) * o.durationScale;
  sb.fallStart = o.hold * o.durationScale;
  sb.fallEnd = sb.fallStart + fall;
  StoryStep f;
  f.kind = StoryStep::FallApart;
  f.moving = broken;
  f.start = sb.fallStart;
  f.end = sb.fallEnd;
  sb.steps.push_back(f);
  scheduleJoins(sb, g, p, plan, o, sb.fallEnd + o.pause * o.durationScale);
  buildChains(sb, p, parentArcs(g, plan.hyperarcs));
  // The fall ends where the joins begin: the recovery plan's exploded layout.
  sb.fallOffset.assign(static_cast<std::size_t>(p.partCount()), Eigen::Vector3d::Zero());
  for (int i = 0; i < p.partCount(); ++i)
    for (int k : sb.chains[static_cast<std::size_t>(i)]) {
      const StoryStep& s = sb.steps[static_cast<std::size_t>(k)];
      sb.fallOffset[static_cast<std::size_t>(i)] += s.direction * s.distance;
    }
  finish(sb, o);
  return sb;
}

}  // namespace asmplan
