#include "core/mesh/RayHits.hpp"

#include <algorithm>
#include <cmath>

namespace asmplan {

std::vector<double> rayHits(const TriangleMesh& m, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  std::vector<double> hits;
  for (const auto& t : m.triangles) {  // Moller and Trumbore's test
    const Eigen::Vector3d &a = m.vertices[t[0]], e1 = m.vertices[t[1]] - a, e2 = m.vertices[t[2]] - a;
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-12) continue;
    const Eigen::Vector3d q = o - a;
    const double u = q.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d r = q.cross(e1);
    const double v = d.dot(r) / det;
    if (v < 0 || u + v > 1) continue;
    if (const double s = e2.dot(r) / det; s > 0) hits.push_back(s);
  }
  return hits;
}

bool insideSolid(const TriangleMesh& m, const Eigen::Vector3d& point, const Eigen::Vector3d& across) {
  // Three rays near `across`, tilted by odd amounts, vote: a ray through an
  // edge or a vertex counts a crossing twice (a lathed mesh has vertices
  // exactly on the axes a caller would choose).
  const Eigen::Vector3d tilts[] = {{0.0123, 0.0345, -0.0217}, {-0.0291, 0.0173, 0.0311}, {0.0237, -0.0197, 0.0143}};
  int odd = 0;
  for (const Eigen::Vector3d& t : tilts) odd += rayHits(m, point, (across.normalized() + t).normalized()).size() % 2;
  return odd >= 2;
}

double extent(const TriangleMesh& m, const Eigen::Vector3d& axis) {
  double lo = 1e300, hi = -1e300;
  for (const auto& v : m.vertices) lo = std::min(lo, v.dot(axis)), hi = std::max(hi, v.dot(axis));
  return hi - lo;
}

}  // namespace asmplan
