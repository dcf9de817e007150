// Where a contact graph falls apart: the gaps that would join its
// components. Between each two components, the closest pair of parts (one
// in each) and their distance; of these, the fewest and shortest that join
// every component (a minimum spanning tree over the components), so the
// longest of them is the least contact tolerance that connects the product.
#pragma once

#include <vector>

#include "core/mesh/Mesh.hpp"

namespace asmplan {

struct ComponentGap {
  int a = 0, b = 0;       // part indices, in different components
  double distance = 0;    // between their meshes
};

// meshes: every part, in one frame; components: a partition of their
// indices. The gaps, shortest first: components.size() - 1 of them.
std::vector<ComponentGap> componentGaps(const std::vector<TriangleMesh>& meshes,
                                        const std::vector<std::vector<int>>& components);

}  // namespace asmplan
