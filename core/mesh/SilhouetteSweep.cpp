#include "core/mesh/SilhouetteSweep.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include <fcl/geometry/bvh/detail/BV_fitter_base.h>

#include "core/mesh/FclMesh.hpp"

namespace asmplan {

namespace {

// Fits each node of a sweep's tree with a box whose axes are a fixed frame:
// the direction of motion and two axes across it (the coordinate axes when
// the motion is along one), longest side first (FCL's splitter halves a node
// across its box's first axis). A sweep is a band of long quadrilaterals
// along the motion, which such a box fits about as well as FCL's own fit, an
// eigen-decomposition of each node's covariance that took two thirds of a
// sweep's build. The boxes only prune: whether two trees collide is decided
// by their triangles, the same whichever boxes hold them.
class FrameBoxFitter final : public fcl::detail::BVFitterBase<fcl::OBBd> {
 public:
  // The model's vertices, given here in the frame's coordinates once (FCL's
  // set() passes them without their count).
  FrameBoxFitter(const Eigen::Matrix3d& frame, const std::vector<Eigen::Vector3d>& vertices) : frame_(frame) {
    local_.reserve(vertices.size());
    for (const auto& v : vertices) {
      const Eigen::Vector3d l = frame.transpose() * v;
      local_.push_back({l.x(), l.y(), l.z()});
    }
  }
  void set(fcl::Vector3d*, fcl::Triangle* triangles, fcl::BVHModelType) override { triangles_ = triangles; }
  void set(fcl::Vector3d*, fcl::Vector3d*, fcl::Triangle* triangles, fcl::BVHModelType) override { triangles_ = triangles; }
  fcl::OBBd fit(unsigned int* primitives, int count) override {
    constexpr double inf = std::numeric_limits<double>::infinity();
    double lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
    for (int k = 0; k < count; ++k) {
      const fcl::Triangle& t = triangles_[primitives[k]];
      for (std::size_t c = 0; c < 3; ++c) {
        const auto& p = local_[t[c]];
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
      }
    }
    double half[3], mid[3];
    for (int a = 0; a < 3; ++a) half[a] = (hi[a] - lo[a]) / 2, mid[a] = (hi[a] + lo[a]) / 2;
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return half[a] > half[b]; });
    fcl::OBBd box;
    box.To = frame_ * Eigen::Vector3d(mid[0], mid[1], mid[2]);
    for (int i = 0; i < 3; ++i) {
      box.axis.col(i) = frame_.col(order[static_cast<std::size_t>(i)]);
      box.extent[i] = half[order[static_cast<std::size_t>(i)]];
    }
    if (box.axis.determinant() < 0) box.axis.col(2) = -box.axis.col(2);  // right-handed
    return box;
  }
  void clear() override {}

 private:
  Eigen::Matrix3d frame_;
  std::vector<std::array<double, 3>> local_;
  fcl::Triangle* triangles_ = nullptr;
};

// An orthonormal frame whose first axis is the unit vector d: the identity
// (reordered) when d is a coordinate axis, else d with the coordinate axis
// furthest from it made perpendicular, and their cross product.
Eigen::Matrix3d frameAlong(const Eigen::Vector3d& d) {
  int across = 0;
  d.cwiseAbs().minCoeff(&across);
  const Eigen::Vector3d u = (Eigen::Vector3d::Unit(across) - d * d[across]).normalized();
  Eigen::Matrix3d f;
  f.col(0) = d;
  f.col(1) = u;
  f.col(2) = d.cross(u);
  return f;
}

}  // namespace

std::shared_ptr<SweepModel> makeSweepModel(const std::vector<Eigen::Vector3d>& vs,
                                           const std::vector<std::array<std::uint32_t, 3>>& ts) {
  return fclModel<fcl::OBBd>(vs, ts);
}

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

// The surface swept by the silhouette edges of `m` translating by `length`
// along d. Together with the reverse sweep of the other part, it meets the
// other part exactly when the translation collides (a first contact is a
// vertex of one part on a face of the other, or an edge on an edge).
std::shared_ptr<SweepModel> silhouetteSweep(const TriangleMesh& m, const EdgeTable& table, const Eigen::Vector3d& d,
                                            double length, SweepBoxes boxes) {
  auto sign = [&](std::int64_t f) {
    const Eigen::Vector3d& n = table.faceNormal[static_cast<std::size_t>(f)];
    const double s = n.dot(d);
    const double eps = 1e-12 * n.norm();
    return s > eps ? 1 : (s < -eps ? -1 : 0);
  };
  std::vector<Eigen::Vector3d> vs;
  std::vector<std::array<std::uint32_t, 3>> ts;
  const Eigen::Vector3d shift = d * length;
  for (const auto& e : table.edges) {
    bool silhouette = e.right < 0;
    if (!silhouette) silhouette = sign(e.left) != sign(e.right) || sign(e.left) == 0;
    if (!silhouette) continue;
    const auto base = static_cast<std::uint32_t>(vs.size());
    const Eigen::Vector3d& a = m.vertices[e.a];
    const Eigen::Vector3d& b = m.vertices[e.b];
    vs.push_back(a);
    vs.push_back(b);
    vs.push_back(b + shift);
    vs.push_back(a + shift);
    ts.push_back({base, base + 1, base + 2});
    ts.push_back({base, base + 2, base + 3});
  }
  if (ts.empty()) return nullptr;
  if (boxes == SweepBoxes::Covariance) return makeSweepModel(vs, ts);
  return fclModel<fcl::OBBd>(vs, ts, std::make_shared<FrameBoxFitter>(frameAlong(d), vs));
}

}  // namespace asmplan
