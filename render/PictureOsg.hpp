// Draws a Picture into pixels with OSG on the offscreen context. Internal.
#pragma once

#include "render/Picture.hpp"

namespace asmplan::render {

// The picture at `scale` pixels per point; supersample 1 to 4.
Image rasterize(const Picture& picture, double scale, int supersample = 2);

}  // namespace asmplan::render
