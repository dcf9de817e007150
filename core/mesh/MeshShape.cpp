#include "core/mesh/MeshShape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace asmplan {

MeshShape meshShape(const TriangleMesh& m) {
  MeshShape s;
  s.triangles = m.triangles.size();
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    s.area += 0.5 * (b - a).cross(c - a).norm();
    s.volume += a.dot(b.cross(c)) / 6.0;
  }
  s.volume = std::abs(s.volume);
  return s;
}

bool sameShape(const MeshShape& a, const MeshShape& b) {
  auto close = [](double x, double y) { return std::abs(x - y) <= 1e-3 * std::max(std::abs(x), std::abs(y)) + 1e-9; };
  return a.triangles == b.triangles && close(a.area, b.area) && close(a.volume, b.volume);
}

std::string shapeText(const MeshShape& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%zu triangles, area %.4g, volume %.4g", s.triangles, s.area, s.volume);
  return buf;
}

}  // namespace asmplan
