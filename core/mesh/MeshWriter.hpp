// Writes a triangle mesh as a binary STL file (what import writes for the
// parts it takes out of a multi-mesh file).
#pragma once

#include <string>

#include "core/mesh/Mesh.hpp"

namespace asmplan {

// Throws std::runtime_error when the file cannot be written.
void writeStl(const TriangleMesh& mesh, const std::string& path);

}  // namespace asmplan
