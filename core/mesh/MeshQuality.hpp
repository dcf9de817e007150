// Whether a mesh is a closed, consistently oriented surface facing outward,
// as the blocking tests, the erosion of shallow overlaps and the fastener
// test assume; and the one fix that is safe to make: turning a closed mesh
// that is inside out the right way out.
#pragma once

#include <cstddef>
#include <string>

#include "core/mesh/Mesh.hpp"

namespace asmplan {

struct MeshQuality {
  std::size_t openEdges = 0;         // edges of one triangle only: the surface has holes
  std::size_t nonManifoldEdges = 0;  // edges of three triangles or more
  std::size_t misorientedEdges = 0;  // edges whose two triangles run them the same way
  double volume = 0;                 // signed: negative when the triangles face inward

  bool closed() const { return openEdges == 0 && nonManifoldEdges == 0 && misorientedEdges == 0; }
};

MeshQuality meshQuality(const TriangleMesh& m);

// Turns `m` the right way out when it is closed and inside out. Returns what
// a user should know, in one sentence ("" when the mesh is a closed,
// outward surface).
std::string orientAndCheck(TriangleMesh& m);

}  // namespace asmplan
