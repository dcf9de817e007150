// The collision queries through FCL (core/mesh/CollisionQueries.hpp): an
// archive member of its own, which the command line's modules leave out
// (they define collisionQueries() themselves, app/FclOnDemand.cpp).
#include <utility>

#include <fcl/fcl.h>

#include "core/mesh/CollisionQueries.hpp"

namespace asmplan {

namespace {

class FclModel final : public CollisionModel {
 public:
  explicit FclModel(std::shared_ptr<fcl::CollisionGeometryd> geometry) : geometry(std::move(geometry)) {}
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
};

const std::shared_ptr<fcl::CollisionGeometryd>& geometry(const CollisionModel& m) {
  return static_cast<const FclModel&>(m).geometry;
}

template <typename BV>
std::shared_ptr<fcl::CollisionGeometryd> tree(const std::vector<Eigen::Vector3d>& vertices,
                                              const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  auto model = std::make_shared<fcl::BVHModel<BV>>();
  std::vector<fcl::Vector3d> v(vertices.begin(), vertices.end());
  std::vector<fcl::Triangle> t;
  t.reserve(triangles.size());
  for (const auto& x : triangles) t.emplace_back(x[0], x[1], x[2]);
  model->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  model->addSubModel(v, t);
  model->endModel();
  return model;
}

class FclQueries final : public CollisionQueries {
 public:
  std::shared_ptr<const CollisionModel> model(const std::vector<Eigen::Vector3d>& vertices,
                                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                              BoundingVolume volume) const override {
    return std::make_shared<FclModel>(volume == BoundingVolume::Obb ? tree<fcl::OBBd>(vertices, triangles)
                                                                    : tree<fcl::OBBRSSd>(vertices, triangles));
  }

  bool collide(const CollisionModel& a, const Eigen::Isometry3d& poseA, const CollisionModel& b,
               const Eigen::Isometry3d& poseB, const CollisionQuery& query,
               std::vector<CollisionContact>* contacts) const override {
    const fcl::CollisionObjectd oa(geometry(a), poseA), ob(geometry(b), poseB);
    fcl::CollisionRequestd request;
    request.num_max_contacts = query.most;
    request.enable_contact = query.points;
    fcl::CollisionResultd result;
    fcl::collide(&oa, &ob, request, result);
    if (contacts)
      for (std::size_t k = 0; k < result.numContacts(); ++k) {
        const auto& c = result.getContact(k);
        contacts->push_back({c.b1, c.b2, query.points ? Eigen::Vector3d(c.pos) : Eigen::Vector3d::Zero()});
      }
    return result.isCollision();
  }

  double distance(const CollisionModel& a, const CollisionModel& b) const override {
    const fcl::CollisionObjectd oa(geometry(a)), ob(geometry(b));
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(&oa, &ob, request, result);
    return result.min_distance;
  }

  std::vector<char> ballsMeet(const std::vector<Eigen::Vector3d>& centres, double radius,
                              const CollisionModel& model) const override {
    const auto sphere = std::make_shared<fcl::Sphered>(radius);
    const fcl::CollisionObjectd target(geometry(model));
    std::vector<char> out;
    out.reserve(centres.size());
    for (const Eigen::Vector3d& centre : centres) {
      fcl::Transform3d at = fcl::Transform3d::Identity();
      at.translation() = centre;
      const fcl::CollisionObjectd ball(sphere, at);
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      fcl::collide(&ball, &target, request, result);
      out.push_back(result.isCollision());
    }
    return out;
  }
};

}  // namespace

const CollisionQueries& collisionQueries() {
  static const FclQueries queries;
  return queries;
}

}  // namespace asmplan
