// What identifies a part's mesh up to its pose, for recognising identical
// parts (interchangeable fasteners): triangle count, surface area and
// enclosed volume.
#pragma once

#include <cstddef>
#include <string>

#include "core/mesh/Mesh.hpp"

namespace asmplan {

struct MeshShape {
  std::size_t triangles = 0;
  double area = 0, volume = 0;
};

MeshShape meshShape(const TriangleMesh& m);
// Same triangle count, area and volume within 1e-3 of each other.
bool sameShape(const MeshShape& a, const MeshShape& b);
// "192 triangles, area 1.2e+03, volume 4.5e+03", for messages.
std::string shapeText(const MeshShape& s);

}  // namespace asmplan
