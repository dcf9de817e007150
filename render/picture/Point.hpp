// A point of a 2D picture or layout, in points (1/72 inch), y up.
#pragma once

namespace asmplan::render {

struct Point {
  double x = 0, y = 0;  // points, y up
};

}  // namespace asmplan::render
