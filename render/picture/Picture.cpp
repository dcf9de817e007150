#include "render/picture/Picture.hpp"

namespace asmplan::render {

double textWidth(const std::string& text, double size, bool bold) {
  // DejaVu Sans advance widths, in em (from the font's metrics), by class.
  double em = 0;
  for (unsigned char c : text) {
    if ((c & 0xC0) == 0x80) continue;  // UTF-8 continuation byte
    if (c >= '0' && c <= '9') em += 0.636;
    else if (c >= 'a' && c <= 'z') em += (c == 'i' || c == 'l' || c == 'j') ? 0.278 : (c == 'm' || c == 'w') ? 0.95 : 0.6;
    else if (c >= 'A' && c <= 'Z') em += (c == 'I') ? 0.295 : (c == 'M' || c == 'W') ? 0.9 : 0.72;
    else if (c == ' ') em += 0.318;
    else if (c == '+' || c == '=' || c == '<' || c == '>') em += 0.838;
    else if (c == '|' || c == '.' || c == ',' || c == ':' || c == ';') em += 0.337;
    else em += 0.6;
  }
  return em * size * (bold ? 1.1 : 1.0);
}

std::vector<Point> Placement::curve(const std::vector<Point>& control) const {
  std::vector<Point> out;
  for (const auto& q : flattenBezier(control)) out.push_back(at(q));
  return out;
}

std::vector<Point> flattenBezier(const std::vector<Point>& c, int steps) {
  std::vector<Point> out;
  if (c.empty()) return out;
  out.push_back(c[0]);
  for (std::size_t i = 0; i + 3 < c.size(); i += 3) {
    const Point &p0 = c[i], &p1 = c[i + 1], &p2 = c[i + 2], &p3 = c[i + 3];
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps, u = 1 - t;
      const double a = u * u * u, b = 3 * u * u * t, d = 3 * u * t * t, e = t * t * t;
      out.push_back({a * p0.x + b * p1.x + d * p2.x + e * p3.x, a * p0.y + b * p1.y + d * p2.y + e * p3.y});
    }
  }
  return out;
}

}  // namespace asmplan::render
