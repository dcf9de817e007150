#include "core/mesh/CollisionQueries.hpp"

namespace asmplan {

bool collides(const std::shared_ptr<const CollisionModel>& a, const std::shared_ptr<const CollisionModel>& b) {
  return a && b && collisionQueries().collide(*a, Eigen::Isometry3d::Identity(), *b, Eigen::Isometry3d::Identity(), {}, nullptr);
}

}  // namespace asmplan
