#include "core/feasibility/Stability.hpp"

namespace asmplan {

Stability::Stability(const Product& p, const DirectionSet& directions, const DirectionalBlocking* blocking) {
  if (!p.hasGravity || !blocking) return;
  gravity_ = directions.find(p.gravity);
  if (gravity_ < 0) return;
  gravityName_ = directions.names[static_cast<std::size_t>(gravity_)];
  base_ = p.base;
  for (const auto& part : p.parts) {
    double v = 0;
    if (part.mesh)
      for (const auto& t : part.mesh->triangles)
        v += part.mesh->vertices[t[0]].dot(part.mesh->vertices[t[1]].cross(part.mesh->vertices[t[2]]));
    volume_.push_back(std::abs(v) / 6);
  }
  supports_.assign(static_cast<std::size_t>(p.partCount()), PartSet{});
  // j keeps i up when j blocks i falling.
  for (int i = 0; i < p.partCount(); ++i)
    blocking->blockers(gravity_, i).forEach([&](int j) { supports_[static_cast<std::size_t>(j)].set(i); });
  for (const auto& l : p.liaisons)
    if ((l.joint.type == JointType::Rigid && !l.seat) || l.hasFit || l.overlapIgnored) {
      supports_[static_cast<std::size_t>(l.a)].set(l.b);
      supports_[static_cast<std::size_t>(l.b)].set(l.a);
    }
}

Stability::Fall Stability::fall(const PartSet& s) const {
  Fall f;
  if (!active() || s.count() < 2) return f;
  f.heldBy = holder(s);
  f.falling = s.minus(held(s, f.heldBy));
  return f;
}

std::string Stability::explain(const Product& p, const PartSet& s) const {
  const Fall f = fall(s);
  if (f.falling.none()) return "";
  const PartSet rest = s.minus(f.falling);
  return p.partSetName(f.falling) + (f.falling.count() == 1 ? " falls" : " fall") + " along " +
         gravityName_ + " out of " + p.partSetName(rest) + " (held by " +
         p.parts[static_cast<std::size_t>(f.heldBy)].name +
         (f.heldBy == p.base ? ", the base" : ", its largest part") + ")";
}

}  // namespace asmplan
