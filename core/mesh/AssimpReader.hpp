// The mesh files that asmplan does not read itself (STL, PLY, OFF, glTF,
// OBJ files with groups, normals or polygons, ...) go to assimp, behind
// this interface. A program that links the core reads them directly
// (core/mesh/AssimpReader.cpp). The command line's modules reach assimp in
// a module of its own, loaded at the first such file
// (app/AssimpOnDemand.cpp): loading assimp with draco and minizip takes
// about 4 ms, which every command on plain OBJ meshes, and `--help`, would
// otherwise pay.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/mesh/Mesh.hpp"
#include "core/mesh/MeshLoader.hpp"

namespace asmplan {

class MeshFileReader {
 public:
  virtual ~MeshFileReader() = default;
  // The file's meshes merged in its frame, welded; the file already checked
  // against the limits that can be checked before reading it. Throws
  // InputError as loadMesh does.
  virtual TriangleMesh mesh(const std::string& path, const MeshLimits& limits) const = 0;
  // The file's parts, as loadMeshParts gives them.
  virtual std::vector<std::pair<std::string, TriangleMesh>> parts(const std::string& path,
                                                                  const MeshLimits& limits) const = 0;
};

// The reader through assimp. Defined once in the core and once for the
// command line's modules, which link the core without it.
const MeshFileReader& assimpReader();

}  // namespace asmplan
