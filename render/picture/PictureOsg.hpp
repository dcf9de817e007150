// Draws a Picture into pixels with OSG on the offscreen context. Internal.
#pragma once

#include <osg/Node>

#include "render/picture/Picture.hpp"

namespace asmplan::render {

// The picture as OSG drawables in picture points (an orthographic camera
// over 0..width, 0..height shows it), text glyphs sized for pixelsPerPoint.
// The items are painted in order through render bins firstBin, firstBin+1...
osg::ref_ptr<osg::Node> pictureNode(const Picture& picture, double pixelsPerPoint, int firstBin = 0);

// The picture at `scale` pixels per point; supersample 1 to 4.
Image rasterize(const Picture& picture, double scale, int supersample = 2);

}  // namespace asmplan::render
