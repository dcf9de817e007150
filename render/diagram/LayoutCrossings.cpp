#include "render/diagram/LayoutCrossings.hpp"

#include <algorithm>
#include <cmath>

#include "render/picture/Picture.hpp"

namespace asmplan::render {

namespace {

struct Edge {
  std::vector<Point> path;
  bool highlighted = false;
  double lo[2], hi[2];  // bounding box
};

// Whether segments ab and cd cross at a point, and where.
bool segmentsCross(const Point& a, const Point& b, const Point& c, const Point& d, Point& at) {
  const double rx = b.x - a.x, ry = b.y - a.y, sx = d.x - c.x, sy = d.y - c.y;
  const double den = rx * sy - ry * sx;
  if (std::abs(den) < 1e-12) return false;  // parallel: overlapping runs are not crossings
  const double t = ((c.x - a.x) * sy - (c.y - a.y) * sx) / den, u = ((c.x - a.x) * ry - (c.y - a.y) * rx) / den;
  if (t < 0 || t >= 1 || u < 0 || u >= 1) return false;
  at = {a.x + t * rx, a.y + t * ry};
  return true;
}

bool near(const Point& p, const Point& q, double r) { return std::hypot(p.x - q.x, p.y - q.y) < r; }

}  // namespace

LayoutCrossings countCrossings(const DiagramLayout& lay, const std::vector<bool>& highlighted) {
  std::vector<Edge> edges;
  auto add = [&](const std::vector<Point>& control, bool hl) {
    Edge e;
    e.path = flattenBezier(control, 6);
    if (e.path.size() < 2) return;
    e.highlighted = hl;
    e.lo[0] = e.lo[1] = 1e300, e.hi[0] = e.hi[1] = -1e300;
    for (const Point& p : e.path) {
      e.lo[0] = std::min(e.lo[0], p.x), e.lo[1] = std::min(e.lo[1], p.y);
      e.hi[0] = std::max(e.hi[0], p.x), e.hi[1] = std::max(e.hi[1], p.y);
    }
    edges.push_back(std::move(e));
  };
  for (std::size_t h = 0; h < lay.up.size(); ++h) {
    const bool hl = h < highlighted.size() && highlighted[h];
    add(lay.up[h], hl);
    for (const auto& d : lay.down[h]) add(d, hl);
  }
  // Edges meeting at a card or junction touch there: a crossing within this
  // distance of an end of either edge is that meeting.
  const double kEnd = 4.0;
  LayoutCrossings out;
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t k = i + 1; k < edges.size(); ++k) {
      const Edge &a = edges[i], &b = edges[k];
      if (a.hi[0] < b.lo[0] || b.hi[0] < a.lo[0] || a.hi[1] < b.lo[1] || b.hi[1] < a.lo[1]) continue;
      long long n = 0;
      for (std::size_t s = 0; s + 1 < a.path.size(); ++s)
        for (std::size_t t = 0; t + 1 < b.path.size(); ++t) {
          Point at;
          if (!segmentsCross(a.path[s], a.path[s + 1], b.path[t], b.path[t + 1], at)) continue;
          if (near(at, a.path.front(), kEnd) || near(at, a.path.back(), kEnd) || near(at, b.path.front(), kEnd) ||
              near(at, b.path.back(), kEnd))
            continue;
          ++n;
        }
      out.all += n;
      if (a.highlighted || b.highlighted) out.highlighted += n;
    }
  return out;
}

}  // namespace asmplan::render
