// The viewer's frame in columns: the sidebar (interactive only), the 3D
// view and the diagram, in output pixels; the size unit of the panels; and
// which column a point falls in. Shared by the views, the panels and the
// mouse, so that each draws and hit-tests the same columns.
#pragma once

#include <algorithm>

namespace asmplan::render {

struct ViewerLayout {
  enum class Region { None, Sidebar, View3d, Diagram };

  int width = 1280, height = 720;
  int s = 1;             // supersampling
  bool sidebar = false;  // the interactive panels on the left
  bool split = true;     // the diagram on the right

  int sidebarWidth() const { return sidebar ? std::clamp(width / 4, std::min(240, width / 3), 480) : 0; }
  int diagramWidth() const {
    if (!split) return 0;
    return sidebar ? (width - sidebarWidth()) / 2 : width * 9 / 20;
  }
  int viewWidth() const { return std::max(64, width - sidebarWidth() - diagramWidth()); }
  // The panels' unit of size, in supersampled pixels: a pixel at 720 lines.
  float unit() const { return static_cast<float>(s) * std::clamp(static_cast<float>(height) / 720.0f, 0.6f, 1.6f); }

  Region regionAt(double x, double y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return Region::None;
    if (x < sidebarWidth()) return Region::Sidebar;
    if (x < sidebarWidth() + viewWidth()) return Region::View3d;
    return Region::Diagram;
  }
};

}  // namespace asmplan::render
