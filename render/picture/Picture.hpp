// A 2D vector picture in points (y up, origin lower left): rectangles,
// polylines, arcs as polylines, text and embedded images. The diagram is
// built once as a Picture, then drawn by OSG into pixels or written as SVG,
// so both formats show the same layout.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "render/picture/Point.hpp"
#include "render/gl/Image.hpp"

namespace asmplan::render {

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

struct Picture {
  struct Rect {
    double x, y, w, h;  // lower left corner and size
    Colour fill, stroke;
    double strokeWidth = 1;
    bool filled = true;
  };
  struct Line {
    std::vector<Point> points;
    Colour colour;
    double width = 1;
  };
  enum class Align { Left, Centre, Right };
  struct Text {
    double x, y;  // baseline anchor
    std::string text;
    double size = 10;
    Colour colour;
    Align align = Align::Left;
    bool bold = false;
  };
  struct Bitmap {
    double x, y, w, h;
    int image;  // index into images
  };
  using Item = std::variant<Rect, Line, Text, Bitmap>;

  double width = 0, height = 0;
  Colour background{255, 255, 255, 255};
  std::vector<Item> items;  // painted in order
  std::vector<Image> images;
};

// The width of `text` in DejaVu Sans at `size` points (an estimate from the
// font's advance widths, for placing labels).
double textWidth(const std::string& text, double size, bool bold = false);

// Points along a cubic Bezier chain (1 + 3k control points).
std::vector<Point> flattenBezier(const std::vector<Point>& control, int stepsPerSegment = 12);

// A layout placed in a picture: its points moved by (dx, dy), its Bezier
// edges flattened on the way (the diagrams' cards, junctions and edges).
struct Placement {
  double dx = 0, dy = 0;
  Point at(Point q) const { return {q.x + dx, q.y + dy}; }
  std::vector<Point> curve(const std::vector<Point>& control) const;
};

}  // namespace asmplan::render
