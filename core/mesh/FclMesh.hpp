// Triangle meshes as FCL bounding-volume trees, and the collision test on
// them, shared by the blocking relation (OBB trees: FCL collides them in
// place) and contact detection (OBB-RSS trees, which also answer distance
// queries). Internal to core.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>

namespace asmplan {

// fitter: how each node's bounding volume is fitted (FCL's own when null).
template <typename BV>
std::shared_ptr<fcl::BVHModel<BV>> fclModel(const std::vector<Eigen::Vector3d>& vertices,
                                            const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                            std::shared_ptr<fcl::detail::BVFitterBase<BV>> fitter = nullptr) {
  auto model = std::make_shared<fcl::BVHModel<BV>>();
  if (fitter) model->bv_fitter = std::move(fitter);
  std::vector<fcl::Vector3d> v(vertices.begin(), vertices.end());
  std::vector<fcl::Triangle> t;
  t.reserve(triangles.size());
  for (const auto& x : triangles) t.emplace_back(x[0], x[1], x[2]);
  model->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  model->addSubModel(v, t);
  model->endModel();
  return model;
}

// Whether the two meshes intersect; a missing model meets nothing.
template <typename BV>
bool fclCollide(const std::shared_ptr<fcl::BVHModel<BV>>& a, const std::shared_ptr<fcl::BVHModel<BV>>& b) {
  if (!a || !b) return false;
  fcl::CollisionObjectd oa(a), ob(b);
  fcl::CollisionRequestd request;
  request.num_max_contacts = 1;
  fcl::CollisionResultd result;
  fcl::collide(&oa, &ob, request, result);
  return result.isCollision();
}

}  // namespace asmplan
