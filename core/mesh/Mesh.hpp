// A triangle mesh: shared vertices and index triples, in one frame.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace asmplan {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  Eigen::AlignedBox3d bounds() const {
    Eigen::AlignedBox3d b;
    for (const auto& v : vertices) b.extend(v);
    return b;
  }
  // The same mesh with every vertex mapped by `pose`.
  TriangleMesh transformed(const Eigen::Isometry3d& pose) const {
    TriangleMesh m = *this;
    for (auto& v : m.vertices) v = pose * v;
    return m;
  }
};

}  // namespace asmplan
