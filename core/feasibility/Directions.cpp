#include "core/feasibility/Directions.hpp"

#include <charconv>
#include <cmath>

namespace asmplan {

namespace {

std::string shortNumber(double x) {
  if (std::abs(x) < 5e-13) x = 0;
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 4);
  return std::string(buf, r.ptr);
}

std::string directionName(const Eigen::Vector3d& v) {
  static const char* axes = "xyz";
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(v[k]) - 1.0) < 1e-12) {
      std::string name(2, v[k] > 0 ? '+' : '-');
      name[1] = axes[k];
      return name;
    }
  }
  return "(" + shortNumber(v[0]) + "," + shortNumber(v[1]) + "," + shortNumber(v[2]) + ")";
}

}  // namespace

void DirectionSet::add(Eigen::Vector3d v) {
  v.normalize();
  for (int k = 0; k < 3; ++k)
    if (std::abs(v[k]) < 1e-12) v[k] = 0.0;  // no "-0" and no drift
  if (find(v) >= 0) return;
  const int a = size();
  vectors.push_back(v);
  names.push_back(directionName(v));
  vectors.push_back(-v);
  names.push_back(directionName(-v));
  opposite.push_back(a + 1);
  opposite.push_back(a);
}

int DirectionSet::find(const Eigen::Vector3d& v) const {
  for (int i = 0; i < size(); ++i)
    if ((vectors[i] - v).norm() < 1e-9) return i;
  return -1;
}

DirectionSet candidateDirections(const Product& p) {
  DirectionSet set;
  set.add(Eigen::Vector3d::UnitX());
  set.add(Eigen::Vector3d::UnitY());
  set.add(Eigen::Vector3d::UnitZ());
  for (const auto& l : p.liaisons)
    if (jointHasAxis(l.joint.type)) set.add(l.joint.axis);
  for (const auto& l : p.liaisons)  // a thread or a press fit goes in along its axis
    if (l.hasFit) set.add(l.fit.axis);
  for (const auto& w : p.declaredWaysOut()) set.add(w.along);  // a path the model declares
  for (const auto& d : p.extraDirections) set.add(d);
  if (p.hasGravity) set.add(p.gravity);  // what falls, falls along it
  for (const auto& o : p.splitOverrides)
    if (o.direction) set.add(*o.direction);
  return set;
}

}  // namespace asmplan
