#include "core/DirectionalBlocking.hpp"

#include "core/MeshErosion.hpp"

#include <map>
#include <memory>
#include <stdexcept>

#include <Eigen/SVD>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>

namespace asmplan {

namespace {

// Oriented bounding-volume trees: FCL collides them in place. (For AABB
// trees it copies both models on every query.)
using Model = fcl::BVHModel<fcl::OBBd>;

// Signed volume of a closed mesh: negative when its normals point inwards.
std::shared_ptr<Model> makeModel(const std::vector<Eigen::Vector3d>& vs,
                                 const std::vector<std::array<std::uint32_t, 3>>& ts) {
  auto model = std::make_shared<Model>();
  std::vector<fcl::Vector3d> v(vs.begin(), vs.end());
  std::vector<fcl::Triangle> t;
  t.reserve(ts.size());
  for (const auto& x : ts) t.emplace_back(x[0], x[1], x[2]);
  model->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  model->addSubModel(v, t);
  model->endModel();
  return model;
}

// The surface swept by the silhouette edges of `m` translating by `length`
// along d. Together with the reverse sweep of the other part, it meets the
// other part exactly when the translation collides (a first contact is a
// vertex of one part on a face of the other, or an edge on an edge).
std::shared_ptr<Model> silhouetteSweep(const TriangleMesh& m, const Eigen::Vector3d& d, double length) {
  std::vector<Eigen::Vector3d> faceNormal(m.triangles.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& t = m.triangles[f];
    faceNormal[f] = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
  }
  auto sign = [&](std::size_t f) {
    const double s = faceNormal[f].dot(d);
    const double eps = 1e-12 * faceNormal[f].norm();
    return s > eps ? 1 : (s < -eps ? -1 : 0);
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& t = m.triangles[f];
    for (int k = 0; k < 3; ++k) edges[std::minmax(t[k], t[(k + 1) % 3])].push_back(f);
  }
  std::vector<Eigen::Vector3d> vs;
  std::vector<std::array<std::uint32_t, 3>> ts;
  const Eigen::Vector3d shift = d * length;
  for (const auto& [e, faces] : edges) {
    bool silhouette = faces.size() != 2;
    if (!silhouette) silhouette = sign(faces[0]) != sign(faces[1]) || sign(faces[0]) == 0;
    if (!silhouette) continue;
    const auto base = static_cast<std::uint32_t>(vs.size());
    const Eigen::Vector3d& a = m.vertices[e.first];
    const Eigen::Vector3d& b = m.vertices[e.second];
    vs.push_back(a);
    vs.push_back(b);
    vs.push_back(b + shift);
    vs.push_back(a + shift);
    ts.push_back({base, base + 1, base + 2});
    ts.push_back({base, base + 2, base + 3});
  }
  if (ts.empty()) return nullptr;
  return makeModel(vs, ts);
}

bool collides(const std::shared_ptr<Model>& a, const std::shared_ptr<Model>& b) {
  if (!a || !b) return false;
  fcl::CollisionObjectd oa(a), ob(b);
  fcl::CollisionRequestd request;
  request.num_max_contacts = 1;
  fcl::CollisionResultd result;
  fcl::collide(&oa, &ob, request, result);
  return result.isCollision();
}

// Conservative cull: j can only block i along d if their shadows on the plane
// normal to d overlap and some of j lies ahead of i.
bool mayBlock(const Eigen::AlignedBox3d& bi, const Eigen::AlignedBox3d& bj, const Eigen::Vector3d& d) {
  Eigen::Vector3d u = d.unitOrthogonal();
  Eigen::Vector3d w = d.cross(u);
  auto range = [](const Eigen::AlignedBox3d& b, const Eigen::Vector3d& axis) {
    double lo = 1e300, hi = -1e300;
    for (int c = 0; c < 8; ++c) {
      const double x = b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)).dot(axis);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    return std::pair{lo, hi};
  };
  for (const auto& axis : {u, w}) {
    auto [a0, a1] = range(bi, axis);
    auto [b0, b1] = range(bj, axis);
    if (a1 < b0 || b1 < a0) return false;
  }
  auto [i0, i1] = range(bi, d);
  auto [j0, j1] = range(bj, d);
  (void)i1;
  (void)j0;
  return j1 > i0;
}

}  // namespace

DirectionalBlocking DirectionalBlocking::compute(const Product& p, const DirectionSet& directions) {
  DirectionalBlocking b;
  b.parts_ = p.partCount();
  b.dirs_ = directions.size();
  b.blockers_.assign(static_cast<std::size_t>(b.parts_) * b.dirs_, PartSet{});

  // Eroded meshes in the global frame.
  std::vector<TriangleMesh> meshes;
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<std::shared_ptr<Model>> models;
  Eigen::AlignedBox3d scene;
  for (const auto& part : p.parts) {
    if (!part.mesh) throw std::logic_error("DirectionalBlocking: part " + part.name + " has no mesh");
    meshes.push_back(erode(part.mesh->transformed(part.pose), p.contactTolerance / 2));
    boxes.push_back(meshes.back().bounds());
    scene.extend(boxes.back());
    models.push_back(makeModel(meshes.back().vertices, meshes.back().triangles));
  }
  const double length = 2.0 * scene.diagonal().norm() + 1.0;  // past everything

  const int n = b.parts_;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (boxes[i].intersects(boxes[j]) && collides(models[i], models[j])) b.overlaps_.push_back({i, j});
    }
  }
  auto overlapping = [&](int i, int j) {
    for (auto [a, c] : b.overlaps_)
      if ((a == i && c == j) || (a == j && c == i)) return true;
    return false;
  };

  // Sweeps are built lazily: many pairs are culled by their boxes.
  std::vector<std::shared_ptr<Model>> sweeps(static_cast<std::size_t>(n) * b.dirs_);
  std::vector<char> built(sweeps.size(), 0);
  auto sweep = [&](int part, int d) -> const std::shared_ptr<Model>& {
    const std::size_t k = static_cast<std::size_t>(d) * n + part;
    if (!built[k]) {
      sweeps[k] = silhouetteSweep(meshes[part], directions.vectors[d], length);
      built[k] = 1;
    }
    return sweeps[k];
  };

  for (int d = 0; d < b.dirs_; ++d) {
    const int od = directions.opposite[d];
    const Eigen::Vector3d& dv = directions.vectors[d];
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        // i moving along d against j fixed; the same relative motion as j
        // moving along -d against i.
        bool blocked = overlapping(i, j);
        if (!blocked && mayBlock(boxes[i], boxes[j], dv)) {
          ++b.sweeps_;
          blocked = collides(sweep(i, d), models[j]) || collides(sweep(j, od), models[i]);
        }
        if (blocked) {
          b.blockers_[static_cast<std::size_t>(d) * n + i].set(j);
          b.blockers_[static_cast<std::size_t>(od) * n + j].set(i);
        }
      }
    }
  }
  return b;
}

}  // namespace asmplan
