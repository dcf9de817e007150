// The surface a mesh's silhouette sweeps when the mesh translates along a
// direction: with the other part's sweep the opposite way, it meets the other
// part exactly when the translation collides. The directional blocking and
// the interlock report test motions with it. Internal to core.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <fcl/geometry/bvh/BVH_model.h>

#include "core/mesh/Mesh.hpp"

namespace asmplan {

// Oriented bounding-volume trees: FCL collides them in place. (For AABB
// trees it copies both models on every query.)
using SweepModel = fcl::BVHModel<fcl::OBBd>;

std::shared_ptr<SweepModel> makeSweepModel(const std::vector<Eigen::Vector3d>& vs,
                                           const std::vector<std::array<std::uint32_t, 3>>& ts);

// A mesh's edges with the faces on each side, computed once per part: the
// silhouette for a direction is then a scan of this table.
struct EdgeTable {
  struct Edge {
    std::uint32_t a, b;
    std::int64_t left = -1, right = -1;  // faces; right -1: a boundary edge, or one of more than two faces
  };
  std::vector<Edge> edges;
  std::vector<Eigen::Vector3d> faceNormal;
};

EdgeTable edgeTable(const TriangleMesh& m);

// How the nodes of a sweep's tree are boxed. AlongMotion: in a frame along
// the motion, cheap to fit; whether a sweep meets a part is the same either
// way, so the blocking relation uses it. Covariance: FCL's own fit, for the
// interlock report, which names the first contact FCL finds: a different
// tree would find another point of the same contact, and the report's text
// (docs/paper, docs/errors.md) would change.
enum class SweepBoxes { AlongMotion, Covariance };

// The surface swept by the silhouette edges of `m` translating by `length`
// along the unit vector d; null when m has no silhouette.
std::shared_ptr<SweepModel> silhouetteSweep(const TriangleMesh& m, const EdgeTable& table, const Eigen::Vector3d& d,
                                            double length, SweepBoxes boxes = SweepBoxes::AlongMotion);

}  // namespace asmplan
