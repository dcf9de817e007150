// The checks of a mesh against its limits (core/mesh/MeshLoader.hpp) that
// every reader makes as it reads: the number of triangles, and each
// vertex's coordinates. Each throws InputError(path, place, reason).
#pragma once

#include <string>

#include "core/mesh/MeshLoader.hpp"

namespace asmplan {

void checkTriangleCount(const std::string& path, unsigned long long triangles, const MeshLimits& limits);
// `place`: where in the file (a node's name), or empty.
void checkVertexCoordinates(const std::string& path, const std::string& place, unsigned index, double x, double y,
                            double z, const MeshLimits& limits);

}  // namespace asmplan
