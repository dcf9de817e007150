// Reads a mesh file (OBJ, STL, PLY, glTF, ... through assimp) into one
// triangle mesh, all of the file's meshes merged in the file's frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/Mesh.hpp"

namespace asmplan {

// What a mesh file may hold, checked before it can exhaust memory or break
// the geometry: the file's size (before it is read), its triangles, and the
// size of its coordinates (beyond a billion units, a unit or export error).
struct MeshLimits {
  std::uintmax_t maxFileBytes = 512ull << 20;  // 512 MiB: a binary STL of 10 million triangles
  std::size_t maxTriangles = 5'000'000;
  double maxCoordinate = 1e9;
};

// Throws InputError(path, "", reason) when the file is missing, unreadable,
// not a mesh, has no triangles, has non-finite or huge coordinates, or is
// beyond the limits.
TriangleMesh loadMesh(const std::string& path, const MeshLimits& limits = {});
// The same, always through assimp: loadMesh reads plain OBJ files itself
// (core/mesh/PlainObj.hpp), and this is what its tests compare with.
TriangleMesh loadMeshWithAssimp(const std::string& path, const MeshLimits& limits = {});

// The parts of a multi-mesh file (glTF, OBJ groups, ...): one per node of
// the file's scene that holds triangles, named after the node (or FILE_k
// when the node has no name or its name is taken), in the file's frame.
// Throws InputError like loadMesh.
std::vector<std::pair<std::string, TriangleMesh>> loadMeshParts(const std::string& path, const MeshLimits& limits = {});

// Merges vertices at exactly the same position and drops the triangles that
// collapse or have no area. Formats like STL repeat every vertex per triangle; without
// welding, no two triangles share an edge.
TriangleMesh weldVertices(const TriangleMesh& mesh);

}  // namespace asmplan
