// Probing a closed mesh along lines: where a ray crosses it, and how far
// the mesh reaches along an axis. For guesses about shape at import (a pin
// in a hole or a sleeve on a shaft, a rod in a bore, a long bolt).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/mesh/Mesh.hpp"

namespace asmplan {

// The distances t > 0 at which the ray o + t d crosses a triangle of m.
std::vector<double> rayHits(const TriangleMesh& m, const Eigen::Vector3d& o, const Eigen::Vector3d& d);

// Whether the point lies inside m's solid: an odd number of crossings of
// rays from it, in directions close to `across`.
bool insideSolid(const TriangleMesh& m, const Eigen::Vector3d& point, const Eigen::Vector3d& across);

// The extent of m along a unit axis (highest minus lowest vertex).
double extent(const TriangleMesh& m, const Eigen::Vector3d& axis);

}  // namespace asmplan
