// Reads a mesh file (OBJ, STL, PLY, glTF, ... through assimp) into one
// triangle mesh, all of the file's meshes merged in the file's frame.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/Mesh.hpp"

namespace asmplan {

// Throws InputError(path, "", reason) when the file is missing, unreadable,
// not a mesh, has no triangles or has non-finite coordinates.
TriangleMesh loadMesh(const std::string& path);

// The parts of a multi-mesh file (glTF, OBJ groups, ...): one per node of
// the file's scene that holds triangles, named after the node (or FILE_k
// when the node has no name or its name is taken), in the file's frame.
// Throws InputError like loadMesh.
std::vector<std::pair<std::string, TriangleMesh>> loadMeshParts(const std::string& path);

// Merges vertices at exactly the same position and drops the triangles that
// collapse or have no area. Formats like STL repeat every vertex per triangle; without
// welding, no two triangles share an edge.
TriangleMesh weldVertices(const TriangleMesh& mesh);

}  // namespace asmplan
