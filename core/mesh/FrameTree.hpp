// Triangles in a tree of boxes whose sides follow the axes of a frame, and
// whether two such trees meet: the collision query of the blocking relation
// (a part against another's sweep, both boxed in the frame of the motion).
// Whether two trees meet is decided by FCL's triangle-triangle test on the
// triangles as given; the boxes, a little larger than their triangles, only
// prune pairs that cannot meet, so the answer is the test's over every pair.
// Internal to core.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace asmplan {

// An orthonormal frame (as columns) whose first axis is the unit vector d:
// the identity, reordered, when d is a coordinate axis; else d, the
// coordinate axis furthest from it made perpendicular to it, and their cross
// product.
Eigen::Matrix3d frameAlong(const Eigen::Vector3d& d);

// Whether the frame's axes are the coordinate axes in some order and sense:
// its boxes are then those of the identity frame.
bool isAxisFrame(const Eigen::Matrix3d& frame);

class FrameTree {
 public:
  using Triangle = std::array<Eigen::Vector3d, 3>;

  FrameTree() = default;
  // The triangles with their corners in world coordinates, boxed in `frame`.
  FrameTree(std::vector<Triangle> triangles, const Eigen::Matrix3d& frame);
  // A mesh's triangles.
  FrameTree(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<std::uint32_t, 3>>& triangles,
            const Eigen::Matrix3d& frame);

  bool empty() const { return nodes_.empty(); }
  std::size_t triangleCount() const { return triangles_.size(); }

  // Whether a triangle of this tree meets one of `other`, which must be
  // boxed in the same frame.
  bool meets(const FrameTree& other) const;

 private:
  struct Node {
    double lo[3], hi[3];   // the box, in the frame's coordinates
    std::uint32_t first;   // a leaf: its first triangle; else its first child (the second follows it)
    std::uint32_t count;   // a leaf: its number of triangles; else 0
  };
  void build(const Eigen::Matrix3d& frame);

  std::vector<Node> nodes_;
  std::vector<Triangle> triangles_;  // in the order of the leaves
};

}  // namespace asmplan
