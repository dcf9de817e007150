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

#include "core/mesh/CollisionQueries.hpp"
#include "core/mesh/Mesh.hpp"

namespace asmplan {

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

// The surface swept by the silhouette edges of `m` translating by `length`
// along the unit vector d (two triangles a silhouette edge, none for an edge
// along d), as a collision model of oriented boxes (FCL collides them in
// place; AABB trees it copies on every query); null when m has no
// silhouette. The interlock report names the first contact FCL finds in it:
// the report's text (docs/paper, docs/errors.md) depends on this tree.
std::shared_ptr<const CollisionModel> silhouetteSweep(const TriangleMesh& m, const EdgeTable& table,
                                                      const Eigen::Vector3d& d, double length);

// The same surface as triangles, for a FrameTree (core/mesh/FrameTree.hpp);
// empty when m has no silhouette.
std::vector<std::array<Eigen::Vector3d, 3>> silhouetteSweepTriangles(const TriangleMesh& m, const EdgeTable& table,
                                                                     const Eigen::Vector3d& d, double length);

}  // namespace asmplan
