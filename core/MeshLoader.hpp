// Reads a mesh file (OBJ, STL, PLY, glTF, ... through assimp) into one
// triangle mesh, all of the file's meshes merged in the file's frame.
#pragma once

#include <string>

#include "core/Mesh.hpp"

namespace asmplan {

// Throws InputError(path, "", reason) when the file is missing, unreadable,
// not a mesh, has no triangles or has non-finite coordinates.
TriangleMesh loadMesh(const std::string& path);

// Merges vertices at exactly the same position and drops the triangles that
// collapse or have no area. Formats like STL repeat every vertex per triangle; without
// welding, no two triangles share an edge.
TriangleMesh weldVertices(const TriangleMesh& mesh);

}  // namespace asmplan
