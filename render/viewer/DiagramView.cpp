#include "render/viewer/DiagramView.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <osg/Geode>
#include <osg/Geometry>

#include "render/picture/PictureOsg.hpp"
#include "render/viewer/ColumnCamera.hpp"

namespace asmplan::render {

DiagramView::DiagramView(const Product& p, const AndOrGraph& g, const ViewerLayout& layout)
    : p_(p), g_(g), layout_(layout), painter_(p, g), camera_(columnCamera(1)) {
  camera_->setClearColor(osg::Vec4(1, 1, 1, 1));
  if (layout_.split) setupTexture();
}

void DiagramView::setupTexture() {
  const int tw = layout_.diagramWidth() * layout_.s, th = layout_.height * layout_.s;
  texture_ = new osg::Texture2D;
  texture_->setTextureSize(tw, th);
  texture_->setInternalFormat(GL_RGBA8);
  texture_->setSourceFormat(GL_RGBA);
  texture_->setSourceType(GL_UNSIGNED_BYTE);
  texture_->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);  // pixel for pixel
  texture_->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
  texture_->setResizeNonPowerOfTwoHint(false);
  texture_->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
  texture_->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
  rtt_ = new osg::Camera;
  rtt_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  rtt_->setRenderOrder(osg::Camera::PRE_RENDER);
  rtt_->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  rtt_->attach(osg::Camera::COLOR_BUFFER, texture_.get());
  rtt_->setViewport(0, 0, tw, th);
  rtt_->setClearColor(osg::Vec4(1, 1, 1, 1));
  rtt_->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  rtt_->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  rtt_->setViewMatrix(osg::Matrixd::identity());
  osg::ref_ptr<osg::Geometry> quad = osg::createTexturedQuadGeometry(osg::Vec3(0, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0));
  quad->setUseDisplayList(false);
  osg::StateSet* ss = quad->getOrCreateStateSet();
  ss->setTextureAttributeAndModes(0, texture_.get());
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  auto geode = osg::ref_ptr<osg::Geode>(new osg::Geode);
  geode->addDrawable(quad.get());
  camera_->addChild(geode.get());
  camera_->setProjectionMatrixAsOrtho2D(0, 1, 0, 1);
  camera_->setViewMatrix(osg::Matrixd::identity());
}

void DiagramView::show() {
  if (diagramNode_ && rtt_) rtt_->removeChild(diagramNode_.get());
  diagramNode_ = nullptr;
  follows_ = true;
}

// The diagram with the plan highlighted, once per content (and zoom).
void DiagramView::paint(const ViewerContent& c) {
  DiagramOptions d;
  d.width = layout_.diagramWidth();
  d.height = layout_.height;
  d.title = p_.name + ": AND/OR graph";
  DiagramHighlight plan{"the plan", {{}}, {}}, running{"now", {{}}, {}};
  for (const StoryStep& st : c.storyboard.steps)
    if (st.kind == StoryStep::Join || st.kind == StoryStep::Split) plan.trees[0].push_back(st.hyperarc);
  plan.marked = c.markedNodes;
  if (!c.markedName.empty()) plan = {c.markedName, {}, c.markedNodes};  // no plan: the stuck nodes
  const bool planned = !plan.trees.empty() && !plan.trees[0].empty();
  if (planned || !plan.marked.empty()) d.highlights.push_back(plan);
  if (planned) d.highlights.push_back(running);  // in the legend; drawn by the overlay
  diagram_ = painter_.paint(d);
  zoomBuilt_ = zoom_;
  if (diagramNode_) rtt_->removeChild(diagramNode_.get());
  diagramNode_ = pictureNode(diagram_.picture, viewScale() * layout_.s);
  rtt_->addChild(diagramNode_.get());
  shownStep_ = -2;
}

// The running step's hyperarc over the plan, in the second highlight
// colour: its lines as stripes inside the plan's, its junction and cards
// framed (as the diagram draws a second highlight).
void DiagramView::paintRunning(const ViewerContent& c, int step) {
  if (overlayNode_) rtt_->removeChild(overlayNode_.get());
  overlayNode_ = nullptr;
  rttDirty_ = true;
  shownStep_ = step;
  if (step < 0) return;
  const StoryStep& st = c.storyboard.steps[static_cast<std::size_t>(step)];
  if (st.kind != StoryStep::Join && st.kind != StoryStep::Split) return;
  const auto arc = diagram_.arcs.find(st.hyperarc);
  if (arc == diagram_.arcs.end()) return;
  const auto& colours = highlightColours();
  const Colour plan{colours[0].r, colours[0].g, colours[0].b}, now{colours[1].r, colours[1].g, colours[1].b};
  Picture over;
  over.width = diagram_.picture.width, over.height = diagram_.picture.height;
  for (const auto& path : arc->second.paths) over.items.push_back(Picture::Line{path, plan, 5.0});
  for (const auto& path : arc->second.paths) over.items.push_back(Picture::Line{path, now, 2.5});
  const DiagramArc& j = arc->second;
  over.items.push_back(Picture::Rect{j.x, j.y, j.w, j.h, {}, now, 1.6, false});
  std::vector<std::uint32_t> nodes{g_.arcParent(st.hyperarc)};
  for (std::uint32_t ch : g_.arcChildren(st.hyperarc)) nodes.push_back(ch);
  for (const auto& card : diagram_.cards)
    if (!card.summary && std::find(nodes.begin(), nodes.end(), card.node) != nodes.end())
      over.items.push_back(Picture::Rect{card.x + 1.5, card.y + 1.5, card.w - 3, card.h - 3, {}, now, 2.6, false});
  overlayNode_ = pictureNode(over, viewScale() * layout_.s, 1 << 20);  // painted after the diagram
  rtt_->addChild(overlayNode_.get());
}

// Output pixels per picture point when the whole diagram fits.
double DiagramView::fitScale() const {
  const Picture& pic = diagram_.picture;
  if (pic.width <= 0 || pic.height <= 0) return 1;
  return std::min(layout_.diagramWidth() / pic.width, layout_.height / pic.height);
}

// Output pixels per picture point at zoom 1: the whole diagram where its
// text is legible so, otherwise as large as legible text needs (labels of
// 8.5 points about 9 pixels high at 720 lines), the window following
// what is shown.
double DiagramView::baseScale() const {
  return std::max(fitScale(), 1.1 * std::clamp(static_cast<double>(layout_.height) / 720.0, 0.6, 1.6));
}

// Where the window looks when it follows: the running step's hyperarc (its
// junction, its parent and its children) or, at rest, the marked nodes, or
// the whole product's card; kept inside the picture.
void DiagramView::follow(const ViewerContent& c, double now, int step) {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  auto add = [&](double x, double y, double w, double h) {
    lo[0] = std::min(lo[0], x), lo[1] = std::min(lo[1], y);
    hi[0] = std::max(hi[0], x + w), hi[1] = std::max(hi[1], y + h);
  };
  auto addNode = [&](std::uint32_t n) {
    for (const auto& card : diagram_.cards)
      if (!card.summary && card.node == n) add(card.x, card.y, card.w, card.h);
  };
  const double f = viewScale(), hw = layout_.diagramWidth() / (2 * f), hh = layout_.height / (2 * f);
  // Between two steps, the one just done stays in view.
  const auto& steps = c.storyboard.steps;
  auto moves = [&](int k) {
    const StoryStep::Kind kind = steps[static_cast<std::size_t>(k)].kind;
    return kind == StoryStep::Join || kind == StoryStep::Split;
  };
  if (step < 0 || !moves(step))
    for (int k = 0; k < static_cast<int>(steps.size()) && steps[static_cast<std::size_t>(k)].start <= now; ++k)
      if (moves(k)) step = k;
  const StoryStep* st = step >= 0 && moves(step) ? &steps[static_cast<std::size_t>(step)] : nullptr;
  const auto arc = st ? diagram_.arcs.find(st->hyperarc) : diagram_.arcs.end();
  if (arc != diagram_.arcs.end()) {
    const DiagramArc& j = arc->second;
    add(j.x, j.y, j.w, j.h);
    addNode(g_.arcParent(st->hyperarc));
    for (std::uint32_t ch : g_.arcChildren(st->hyperarc)) addNode(ch);
    if (hi[0] - lo[0] > 2 * hw || hi[1] - lo[1] > 2 * hh) {  // more than the window holds: the junction
      lo[0] = j.x, lo[1] = j.y;
      hi[0] = j.x + j.w, hi[1] = j.y + j.h;
    }
  } else {
    for (std::uint32_t n : c.markedNodes) addNode(n);
    if (lo[0] > hi[0]) addNode(0);
  }
  if (lo[0] > hi[0]) return;
  const double W = diagram_.picture.width, H = diagram_.picture.height;
  auto centre = [](double want, double half, double size) {
    return 2 * half >= size ? size / 2 : std::clamp(want, half, size - half);
  };
  pan_.x() = centre((lo[0] + hi[0]) / 2, hw, W) - W / 2;
  pan_.y() = centre((lo[1] + hi[1]) / 2, hh, H) - H / 2;
}

// The picture window the column shows: centre and half extents.
void DiagramView::window(double& cx, double& cy, double& hw, double& hh) const {
  const double f = viewScale();
  cx = diagram_.picture.width / 2 + pan_.x();
  cy = diagram_.picture.height / 2 + pan_.y();
  hw = layout_.diagramWidth() / (2 * f);
  hh = layout_.height / (2 * f);
}

void DiagramView::draw(const ViewerContent& c, double t, bool dragging) {
  if (!layout_.split) {
    camera_->setNodeMask(0);
    return;
  }
  if (!diagramNode_ || (std::abs(std::log(zoom_ / zoomBuilt_)) > std::log(1.6) && !dragging))
    paint(c);  // new content, or the text sharp at the new zoom
  const int step = c.storyboard.stepAt(t);
  if (step != shownStep_) paintRunning(c, step);
  if (follows_) follow(c, t, step);
  double cx, cy, hw, hh;
  window(cx, cy, hw, hh);
  const std::array<double, 4> w{cx, cy, hw, hh};
  if (w != rttWindow_) rttDirty_ = true;
  rttWindow_ = w;
  rtt_->setProjectionMatrixAsOrtho2D(cx - hw, cx + hw, cy - hh, cy + hh);
  rtt_->setNodeMask(rttDirty_ ? ~0u : 0u);  // drawn into the texture this frame, or kept
  rttDirty_ = false;
  const int s = layout_.s;
  camera_->setViewport((layout_.sidebarWidth() + layout_.viewWidth()) * s, 0, layout_.diagramWidth() * s,
                       layout_.height * s);
}

long long DiagramView::nodeAt(double x, double y) const {
  double cx, cy, hw, hh;
  window(cx, cy, hw, hh);
  const double u = (x - layout_.sidebarWidth() - layout_.viewWidth()) / layout_.diagramWidth(), v = y / layout_.height;
  const double px = cx - hw + 2 * hw * u, py = cy + hh - 2 * hh * v;
  for (const auto& card : diagram_.cards)
    if (!card.summary && px >= card.x && px <= card.x + card.w && py >= card.y && py <= card.y + card.h)
      return card.node;
  return -1;
}

void DiagramView::drag(double dx, double dy) {
  const double f = viewScale();
  pan_.x() -= dx / f;
  pan_.y() += dy / f;
  follows_ = false;
}

void DiagramView::zoomAt(double x, double y, double factor) {
  // Zoom about the point under the mouse.
  double cx, cy, hw, hh;
  window(cx, cy, hw, hh);
  const double u = (x - layout_.sidebarWidth() - layout_.viewWidth()) / layout_.diagramWidth() - 0.5,
               v = y / layout_.height - 0.5;
  // Out to a third of the whole diagram, in to 30 times the legible size.
  const double next = std::clamp(zoom_ * factor, std::min(0.3, fitScale() / baseScale() / 3), 30.0), ratio = zoom_ / next;
  follows_ = false;
  pan_.x() += 2 * hw * u * (1 - ratio);
  pan_.y() -= 2 * hh * v * (1 - ratio);
  zoom_ = next;
}

void DiagramView::reset() {
  zoom_ = 1;
  pan_.setZero();
  follows_ = true;
}

}  // namespace asmplan::render
