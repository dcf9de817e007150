#include "render/gl/OffscreenRenderer.hpp"

#include <algorithm>
#include <utility>

#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>

namespace asmplan::render {

namespace {

// OSG has no OSMesa window system: an embedded window whose make-current
// really makes our context current.
class OsMesaWindow : public osgViewer::GraphicsWindowEmbedded {
 public:
  OsMesaWindow(osg::GraphicsContext::Traits* traits, GlContext& context)
      : osgViewer::GraphicsWindowEmbedded(traits), context_(context) {}
  bool valid() const override { return true; }
  bool realizeImplementation() override { return true; }
  bool isRealizedImplementation() const override { return true; }
  bool makeCurrentImplementation() override { return context_.makeCurrent(); }
  bool releaseContextImplementation() override { return true; }
  void swapBuffersImplementation() override {}

 private:
  GlContext& context_;
};

}  // namespace

OffscreenRenderer::OffscreenRenderer(int width, int height, int supersample)
    : width_(width), height_(height), supersample_(std::clamp(supersample, 1, 4)) {
  context_ = std::make_unique<GlContext>(width * supersample_, height * supersample_);
  osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
  traits->width = width * supersample_;
  traits->height = height * supersample_;
  traits->doubleBuffer = false;
  window_ = new OsMesaWindow(traits.get(), *context_);
  viewer_ = std::make_unique<osgViewer::Viewer>();
  viewer_->setThreadingModel(osgViewer::Viewer::SingleThreaded);
  viewer_->setKeyEventSetsDone(0);
  osg::Camera* cam = viewer_->getCamera();
  cam->setGraphicsContext(window_.get());
  cam->setViewport(0, 0, traits->width, traits->height);
  cam->setDrawBuffer(GL_FRONT);  // no FBO: OSMesa draws to the front buffer
  cam->setReadBuffer(GL_FRONT);
  cam->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  viewer_->setCameraManipulator(nullptr);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (viewer_) viewer_->setSceneData(nullptr);
}

void OffscreenRenderer::resize(int width, int height) {
  width_ = width;
  height_ = height;
  context_->resize(width * supersample_, height * supersample_);
  window_->resized(0, 0, width * supersample_, height * supersample_);
  viewer_->getCamera()->setViewport(0, 0, width * supersample_, height * supersample_);
}

osg::Camera* OffscreenRenderer::camera() { return viewer_->getCamera(); }

Image OffscreenRenderer::render(osg::Node* scene, Image reuse) {
  viewer_->setSceneData(scene);
  if (!viewer_->isRealized()) viewer_->realize();
  viewer_->frame(time_);
  time_ += 1.0 / 30.0;
  glFinish();
  return downsampleGlRows(context_->pixels(), context_->width(), context_->height(), supersample_, std::move(reuse));
}

}  // namespace asmplan::render
