// The collision queries on triangle meshes that go to FCL, behind this
// interface: the contacts of an import, the gaps between components, the
// crossings of interpenetrating parts, the interlock report and the turning
// test of the animation. A program that links the core queries FCL directly
// (core/mesh/FclQueries.cpp). The command line's modules reach FCL in a
// module of their own, loaded at the first such query
// (app/FclOnDemand.cpp): loading FCL with octomap and libccd takes about
// 4 ms, which count, plan and `--help` would otherwise pay. (The blocking
// relation needs no FCL: core/mesh/FrameTree.hpp.) Internal to core.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace asmplan {

// A triangle mesh as a tree of bounding volumes of the collision library.
class CollisionModel {
 public:
  virtual ~CollisionModel() = default;
};

enum class BoundingVolume {
  Obb,     // oriented boxes: collision only, tested in place
  ObbRss,  // oriented boxes and swept rectangles: collision and distance
};

// What a collision query reports besides whether the meshes meet.
struct CollisionQuery {
  std::size_t most = 1;  // the contacts (pairs of crossing triangles) it lists at most
  bool points = false;   // with a point of each
};

struct CollisionContact {
  std::intptr_t first = -1, second = -1;            // the triangles, by index in each mesh
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // only when the query asks for points
};

class CollisionQueries {
 public:
  virtual ~CollisionQueries() = default;
  virtual std::shared_ptr<const CollisionModel> model(const std::vector<Eigen::Vector3d>& vertices,
                                                      const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                                      BoundingVolume volume) const = 0;
  // Whether `a` and `b` (two models of one kind), moved by their poses, meet;
  // the contacts the query asks for into `contacts` (when not null), in the
  // order FCL finds them.
  virtual bool collide(const CollisionModel& a, const Eigen::Isometry3d& poseA, const CollisionModel& b,
                       const Eigen::Isometry3d& poseB, const CollisionQuery& query,
                       std::vector<CollisionContact>* contacts) const = 0;
  // The distance between two ObbRss models that do not meet.
  virtual double distance(const CollisionModel& a, const CollisionModel& b) const = 0;
  // For each centre, whether the ball of `radius` about it meets the model.
  virtual std::vector<char> ballsMeet(const std::vector<Eigen::Vector3d>& centres, double radius,
                                      const CollisionModel& model) const = 0;
};

// The queries through FCL. Defined once in the core and once for the command
// line's modules, which link the core without it.
const CollisionQueries& collisionQueries();

// Whether two models, in place, meet; a missing model meets nothing.
bool collides(const std::shared_ptr<const CollisionModel>& a, const std::shared_ptr<const CollisionModel>& b);

}  // namespace asmplan
