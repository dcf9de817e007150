#include "render/video/Animation.hpp"

#include <algorithm>
#include <utility>
#include <cmath>

#include "render/viewer/Viewer.hpp"

namespace asmplan::render {

// A fixed-rate animation is the viewer without its sidebar, the clock set
// for each frame and no input.
struct AnimationRenderer::Impl {
  double fps, duration;
  Viewer viewer;

  static ViewerOptions viewerOptions(const AnimationOptions& a) {
    ViewerOptions v;
    v.width = a.width;
    v.height = a.height;
    v.antialias = a.antialias;
    v.split = a.split;
    v.overlay = a.overlay;
    v.orbit = a.orbit;
    v.fps = a.fps;
    v.panelTitle = a.panelTitle;
    v.followSteps = a.followSteps;
    v.viewDirection = a.viewDirection;
    return v;
  }

  Impl(const Product& p, const AndOrGraph& g, const Storyboard& sb, const AnimationOptions& o)
      : fps(o.fps), duration(sb.duration), viewer(p, g, viewerOptions(o)) {
    ViewerContent c;
    c.storyboard = sb;
    c.title = o.title;
    c.info = o.panel;
    c.shown = o.shown;
    c.tints = o.tints;
    c.markedNodes = o.markedNodes;
    viewer.setContent(std::move(c));
  }
};

AnimationRenderer::AnimationRenderer(const Product& p, const AndOrGraph& g, const Storyboard& sb,
                                     const AnimationOptions& o)
    : impl_(std::make_unique<Impl>(p, g, sb, o)) {}
AnimationRenderer::~AnimationRenderer() = default;

int AnimationRenderer::frameCount() const {
  return std::max(1, static_cast<int>(std::floor(impl_->duration * impl_->fps)) + 1);
}
double AnimationRenderer::timeOf(int frame) const { return frame / impl_->fps; }
Image AnimationRenderer::frame(double t, Image reuse) {
  impl_->viewer.setTime(t);
  impl_->viewer.update(ViewerInput{}, 1.0 / impl_->fps);
  return impl_->viewer.render(std::move(reuse));
}

}  // namespace asmplan::render
