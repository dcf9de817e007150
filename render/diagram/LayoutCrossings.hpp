// How many times the edges of a laid-out AND/OR diagram cross: the measure
// of a layout's readability that the node order is chosen for.
#pragma once

#include <vector>

#include "render/diagram/DiagramLayout.hpp"

namespace asmplan::render {

struct LayoutCrossings {
  long long all = 0;          // crossings between two drawn edges
  long long highlighted = 0;  // of those, the ones where a highlighted edge crosses another
};

// Counted on the flattened curves: two edges cross where their curves
// intersect away from the cards and junctions they start or end at (edges
// that meet at a shared card or junction do not cross there). A junction
// is highlighted when `highlighted[h]` is true (missing: false); its edges
// then are.
LayoutCrossings countCrossings(const DiagramLayout& lay, const std::vector<bool>& highlighted);

}  // namespace asmplan::render
