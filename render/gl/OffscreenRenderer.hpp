// Renders OSG scenes into plain images, headless: a single-threaded
// osgViewer on a GlContext, drawing into the front buffer, optionally
// supersampled (drawn at k times the size, then averaged down), which gives
// antialiasing with the same pixels on every run. Internal to render/.
#pragma once

#include <memory>

#include <osg/Camera>
#include <osg/Node>

#include "render/gl/GlContext.hpp"
#include "render/gl/Image.hpp"

namespace osgViewer {
class Viewer;
}

namespace asmplan::render {

class OffscreenRenderer {
 public:
  // supersample: 1 (none) to 4; width * supersample at most GlContext::kMaxSize.
  OffscreenRenderer(int width, int height, int supersample = 2);
  ~OffscreenRenderer();

  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  // The camera of the view: set its view and projection matrices and clear
  // colour before render(). Its viewport follows the image size.
  osg::Camera* camera();

  // reuse: an image no longer needed, whose buffer the frame takes.
  Image render(osg::Node* scene, Image reuse = {});

  // Makes the GL context current (to release GL objects outside a frame).
  bool makeCurrent() { return context_->makeCurrent(); }

 private:
  int width_, height_, supersample_;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<osgViewer::Viewer> viewer_;
  osg::ref_ptr<osg::GraphicsContext> window_;
  double time_ = 0;
};

}  // namespace asmplan::render
