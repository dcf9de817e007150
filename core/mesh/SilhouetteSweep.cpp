#include "core/mesh/SilhouetteSweep.hpp"

#include <algorithm>
#include <utility>

namespace asmplan {

EdgeTable edgeTable(const TriangleMesh& m) {
  EdgeTable t;
  t.faceNormal.resize(m.triangles.size());
  std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::size_t>> all;
  all.reserve(m.triangles.size() * 3);
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& tr = m.triangles[f];
    t.faceNormal[f] = (m.vertices[tr[1]] - m.vertices[tr[0]]).cross(m.vertices[tr[2]] - m.vertices[tr[0]]);
    for (int k = 0; k < 3; ++k) all.push_back({std::minmax(tr[k], tr[(k + 1) % 3]), f});
  }
  std::sort(all.begin(), all.end());
  for (std::size_t k = 0; k < all.size();) {
    std::size_t e = k;
    while (e < all.size() && all[e].first == all[k].first) ++e;
    EdgeTable::Edge edge{all[k].first.first, all[k].first.second, static_cast<std::int64_t>(all[k].second), -1};
    if (e - k == 2) edge.right = static_cast<std::int64_t>(all[k + 1].second);
    t.edges.push_back(edge);
    k = e;
  }
  return t;
}

namespace {

// Calls f(a, b) for each edge of `m` on its silhouette seen along d: an edge
// between a face towards d and one away from it (or edgewise), or an edge of
// one face only. An edge along d is left out: it would sweep a segment, no
// area, and the segment is an edge of its neighbours' quads; FCL's triangle
// test takes such a flat triangle for meeting every triangle of its plane,
// however far.
template <typename F>
void forEachSilhouetteEdge(const TriangleMesh& m, const EdgeTable& table, const Eigen::Vector3d& d, F&& f) {
  auto sign = [&](std::int64_t face) {
    const Eigen::Vector3d& n = table.faceNormal[static_cast<std::size_t>(face)];
    const double s = n.dot(d);
    const double eps = 1e-12 * n.norm();
    return s > eps ? 1 : (s < -eps ? -1 : 0);
  };
  for (const auto& e : table.edges) {
    bool silhouette = e.right < 0;
    if (!silhouette) silhouette = sign(e.left) != sign(e.right) || sign(e.left) == 0;
    if (!silhouette) continue;
    const Eigen::Vector3d& a = m.vertices[e.a];
    const Eigen::Vector3d& b = m.vertices[e.b];
    if ((b - a).cross(d).squaredNorm() != 0) f(a, b);
  }
}

}  // namespace

// The surface swept by the silhouette edges of `m` translating by `length`
// along d. Together with the reverse sweep of the other part, it meets the
// other part exactly when the translation collides (a first contact is a
// vertex of one part on a face of the other, or an edge on an edge).
std::shared_ptr<const CollisionModel> silhouetteSweep(const TriangleMesh& m, const EdgeTable& table,
                                                      const Eigen::Vector3d& d, double length) {
  std::vector<Eigen::Vector3d> vs;
  std::vector<std::array<std::uint32_t, 3>> ts;
  const Eigen::Vector3d shift = d * length;
  forEachSilhouetteEdge(m, table, d, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const auto base = static_cast<std::uint32_t>(vs.size());
    vs.push_back(a);
    vs.push_back(b);
    vs.push_back(b + shift);
    vs.push_back(a + shift);
    ts.push_back({base, base + 1, base + 2});
    ts.push_back({base, base + 2, base + 3});
  });
  if (ts.empty()) return nullptr;
  return collisionQueries().model(vs, ts, BoundingVolume::Obb);
}

std::vector<std::array<Eigen::Vector3d, 3>> silhouetteSweepTriangles(const TriangleMesh& m, const EdgeTable& table,
                                                                     const Eigen::Vector3d& d, double length) {
  std::vector<std::array<Eigen::Vector3d, 3>> out;
  const Eigen::Vector3d shift = d * length;
  forEachSilhouetteEdge(m, table, d, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    out.push_back({a, b, b + shift});
    out.push_back({a, b + shift, a + shift});
  });
  return out;
}

}  // namespace asmplan
