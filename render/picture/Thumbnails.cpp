#include "render/picture/Thumbnails.hpp"

#include "render/gl/OffscreenRenderer.hpp"
#include "render/picture/ProductScene.hpp"

namespace asmplan::render {

struct ThumbnailRenderer::Impl {
  ProductScene scene;
  OffscreenRenderer renderer;
  double wholeHalf;
  Impl(const Product& p, int size) : scene(p), renderer(size, size, 2), wholeHalf(scene.halfSize(p.allParts())) {}
};

ThumbnailRenderer::ThumbnailRenderer(const Product& p, int size) : impl_(std::make_unique<Impl>(p, size)) {}
ThumbnailRenderer::~ThumbnailRenderer() = default;

Image ThumbnailRenderer::render(const PartSet& s, const std::array<std::uint8_t, 3>& background, bool fit) {
  osg::Matrixd view, projection;
  impl_->scene.frame(s, 1.0, view, projection, 0.08, fit ? 0.0 : impl_->wholeHalf);
  osg::Camera* cam = impl_->renderer.camera();
  cam->setViewMatrix(view);
  cam->setProjectionMatrix(projection);
  cam->setClearColor(osg::Vec4(background[0] / 255.0f, background[1] / 255.0f, background[2] / 255.0f, 1.0f));
  auto group = impl_->scene.subassembly(s);
  return impl_->renderer.render(group.get());
}

}  // namespace asmplan::render
