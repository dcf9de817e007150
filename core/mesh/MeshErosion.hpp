// Erosion of a closed triangle mesh: every vertex moved inwards so that each
// adjacent face plane moves by about `delta`. Eroding both parts of a pair
// by half the contact tolerance leaves a gap of one tolerance where they
// touched, so touching faces neither block a motion that slides along them
// nor one that leaves them (blocking, and the animation's collision tests).
#pragma once

#include "core/mesh/Mesh.hpp"

namespace asmplan {

TriangleMesh erode(const TriangleMesh& in, double delta);

}  // namespace asmplan
