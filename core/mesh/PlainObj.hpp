// OBJ files of triangles and nothing else, read without assimp.
//
// Most OBJ files a planner meets are plain: comments, one object name,
// vertices of three coordinates and triangles of vertex numbers (asmplan
// writes them so, and so do most exporters of triangle meshes). assimp reads
// every OBJ file through a 16 MiB buffer that it allocates and fills for
// each file: a third of `asmplan count` on the simple product, and more
// under the sanitizers, whose allocator maps fresh memory for each buffer.
// A plain file is read here as assimp reads it, to the bit: the numbers by
// assimp's own parser (Assimp::fast_atoreal_move, as single-precision
// floats), each face's vertices in order, then welded as loadMesh welds
// assimp's vertices. Internal to core.
#pragma once

#include <optional>
#include <string>

#include "core/mesh/MeshLoader.hpp"

namespace asmplan {

// The mesh loadMesh would return, or nothing when the file is not plain, or
// when assimp might read it differently or refuse it: anything else on a
// line (normals, texture coordinates, materials, groups, polygons, negative
// or out-of-range vertex numbers, ...), a second object, no triangles, a
// coordinate loadMesh refuses, more triangles than the limit, or two
// vertices a few float steps apart, which assimp's vertex joining merges.
// loadMesh then reads the file with assimp, which also words any error.
std::optional<TriangleMesh> readPlainObj(const std::string& path, const MeshLimits& limits);

}  // namespace asmplan
