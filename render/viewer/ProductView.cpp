#include "render/viewer/ProductView.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Light>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/Material>

#include "render/picture/Style.hpp"
#include "render/viewer/ColumnCamera.hpp"

namespace asmplan::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

osg::Matrixd toOsg(const Eigen::Isometry3d& m) {
  osg::Matrixd r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(j, i) = m.matrix()(i, j);  // OSG is row-vector: transposed
  return r;
}

// The screen's right for a view along d, z up; looking straight down (or
// up), +x.
Eigen::Vector3d rightOf(const Eigen::Vector3d& d) {
  return std::abs(d.z()) > 0.999 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d(d.cross(Eigen::Vector3d::UnitZ()).normalized());
}

// A part's state drawn see-through in a colour: blended, in the
// transparent bin, not hiding what is behind it.
osg::ref_ptr<osg::StateSet> seeThrough(const std::array<float, 3>& col, float alpha) {
  auto state = osg::ref_ptr<osg::StateSet>(new osg::StateSet);
  auto m = osg::ref_ptr<osg::Material>(new osg::Material);
  m->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(col[0], col[1], col[2], alpha));
  m->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(col[0] * 0.4f, col[1] * 0.4f, col[2] * 0.4f, alpha));
  state->setAttributeAndModes(m.get(), osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
  state->setAttributeAndModes(new osg::BlendFunc(osg::BlendFunc::SRC_ALPHA, osg::BlendFunc::ONE_MINUS_SRC_ALPHA),
                              osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
  auto depth = osg::ref_ptr<osg::Depth>(new osg::Depth);
  depth->setWriteMask(false);
  state->setAttributeAndModes(depth.get(), osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
  state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  return state;
}

}  // namespace

ProductView::ProductView(const Product& p, const AndOrGraph& g, const ViewerOptions& o, const ViewerLayout& layout)
    : p_(p), g_(g), o_(o), layout_(layout), scene_(p), camera_(columnCamera(0)) {
  auto world = osg::ref_ptr<osg::Group>(new osg::Group);
  auto model = osg::ref_ptr<osg::LightModel>(new osg::LightModel);
  model->setAmbientIntensity(osg::Vec4(0.35f, 0.35f, 0.38f, 1.0f));
  model->setTwoSided(true);
  world->getOrCreateStateSet()->setAttributeAndModes(model.get());
  for (int i = 0; i < p.partCount(); ++i) {
    auto t = osg::ref_ptr<osg::MatrixTransform>(new osg::MatrixTransform);
    t->addChild(scene_.part(i));
    transforms_.push_back(t);
    world->addChild(t.get());
  }
  // A head light, as osgViewer gives its master camera (which the 3D
  // view, a camera of its own, does not inherit).
  auto light = osg::ref_ptr<osg::Light>(new osg::Light(0));
  light->setPosition(osg::Vec4(0, 0, 1, 0));
  light->setAmbient(osg::Vec4(0.05f, 0.05f, 0.05f, 1));
  light->setDiffuse(osg::Vec4(0.8f, 0.8f, 0.8f, 1));
  light->setSpecular(osg::Vec4(1, 1, 1, 1));
  auto head = osg::ref_ptr<osg::LightSource>(new osg::LightSource);
  head->setLight(light.get());
  head->setReferenceFrame(osg::LightSource::ABSOLUTE_RF);
  camera_->addChild(head.get());
  camera_->getOrCreateStateSet()->setMode(GL_LIGHT0, osg::StateAttribute::ON);
  camera_->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::ON);
  camera_->addChild(world.get());
}

void ProductView::show(const ViewerContent& c) {
  const Storyboard& sb = c.storyboard;
  for (int i = 0; i < p_.partCount(); ++i) {
    osg::MatrixTransform* t = transforms_[static_cast<std::size_t>(i)].get();
    t->setStateSet(nullptr);
    auto paint = [&](const std::array<float, 3>& col, float glow) {
      auto m = osg::ref_ptr<osg::Material>(new osg::Material);
      m->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(col[0], col[1], col[2], 1.0f));
      m->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(col[0] * 0.4f, col[1] * 0.4f, col[2] * 0.4f, 1.0f));
      m->setEmission(osg::Material::FRONT_AND_BACK, osg::Vec4(col[0] * glow, col[1] * glow, col[2] * glow, 1.0f));
      t->getOrCreateStateSet()->setAttributeAndModes(m.get(), osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
    };
    if (sb.highlighted.test(i)) paint(style::kReleased, 0.35f);  // the released part glows
    std::array<float, 3> colour = p_.parts[static_cast<std::size_t>(i)].colour;
    for (const auto& [parts, tint] : c.tints)
      if (parts.test(i)) paint(tint, 0.2f), colour = tint;
    if (c.translucent.test(i)) t->setStateSet(seeThrough(colour, 0.55f).get());
    t->setNodeMask(c.shown.any() && !c.shown.test(i) ? 0u : ~0u);
  }
  ghosted_.assign(transforms_.size(), 0);
  baseState_.assign(transforms_.size(), nullptr);
  frame(c);
}

// Every corner of every part at sampled moments: the camera keeps them
// all in view, so nothing leaves the frame.
void ProductView::frame(const ViewerContent& c) {
  reach_.clear();
  const Storyboard& sb = c.storyboard;
  const int samples = 120;
  Eigen::AlignedBox3d box;
  for (int k = 0; k <= samples; ++k) {
    const double t = sb.duration * k / samples;
    for (int i = 0; i < p_.partCount(); ++i) {
      const Part& part = p_.parts[static_cast<std::size_t>(i)];
      if (!part.mesh || (c.shown.any() && !c.shown.test(i))) continue;
      const Eigen::AlignedBox3d b = part.mesh->bounds();
      const Eigen::Isometry3d m = sb.pose(p_, i, t);
      for (int corner = 0; corner < 8; ++corner) {
        reach_.push_back(m * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
        box.extend(reach_.back());
      }
    }
    if (sb.duration <= 0) break;
  }
  if (box.isEmpty()) box.extend(Eigen::Vector3d::Zero()), box.extend(Eigen::Vector3d::Ones());
  centre_ = box.center();
  radius_ = std::max(box.diagonal().norm() / 2, 1e-6);
  stepReach_.clear();
  finalReach_.clear();
  if (!o_.followSteps) return;
  auto corners = [&](int i, double t, std::vector<Eigen::Vector3d>& out) {
    const Part& part = p_.parts[static_cast<std::size_t>(i)];
    if (!part.mesh || (c.shown.any() && !c.shown.test(i))) return;
    const Eigen::AlignedBox3d b = part.mesh->bounds();
    const Eigen::Isometry3d m = sb.pose(p_, i, t);
    for (int corner = 0; corner < 8; ++corner)
      out.push_back(m * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  };
  // A join: the subassembly it makes, and the moving side over the second
  // half of its approach (it comes into the frame and settles); a split
  // mirrors it. The parts being worked on then fill the frame.
  for (const StoryStep& st : sb.steps) {
    std::vector<Eigen::Vector3d> pts;
    const bool arc = st.kind == StoryStep::Join || st.kind == StoryStep::Split;
    // A lift or a fall: every part, the product around what moves.
    const PartSet parts = arc ? g_.nodeParts(g_.arcParent(st.hyperarc)) : p_.allParts();
    const double from = st.kind == StoryStep::Join ? 0.45 : 0, to = st.kind == StoryStep::Split ? 0.55 : 1;
    for (int k = 0; k <= 8; ++k) {
      const double share = from + (to - from) * k / 8;
      parts.forEach([&](int i) { corners(i, st.start + (st.end - st.start) * share, pts); });
    }
    if (arc) parts.forEach([&](int i) { corners(i, st.kind == StoryStep::Join ? st.end : st.start, pts); });
    stepReach_.push_back(std::move(pts));
  }
  for (int i = 0; i < p_.partCount(); ++i) corners(i, sb.duration, finalReach_);
}

// followSteps: the points to frame at time t: the steps running then (or
// about to start), else the next step, else the whole at the end.
const std::vector<Eigen::Vector3d>* ProductView::framedAt(const Storyboard& sb, double t,
                                                          std::vector<Eigen::Vector3d>& scratch) const {
  const auto& steps = sb.steps;
  constexpr double lead = 0.35;
  scratch.clear();
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (steps[k].start - lead <= t && t <= steps[k].end)
      scratch.insert(scratch.end(), stepReach_[k].begin(), stepReach_[k].end());
  if (!scratch.empty()) return &scratch;
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (steps[k].start > t) return &stepReach_[k];
  return &finalReach_;
}

Eigen::Vector3d ProductView::viewDirection() const {
  return o_.viewDirection.squaredNorm() > 0 ? Eigen::Vector3d(o_.viewDirection.normalized())
                                            : ProductScene::viewDirection();
}

void ProductView::draw(const Storyboard& sb, double t, double topShare, double bottomShare) {
  for (int i = 0; i < p_.partCount(); ++i)
    transforms_[static_cast<std::size_t>(i)]->setMatrix(
        toOsg(sb.pose(p_, i, t) * p_.parts[static_cast<std::size_t>(i)].pose.inverse()));
  if (o_.followSteps) ghostHiders(sb, t);
  placeCamera(sb, t, topShare, bottomShare);
}

void ProductView::placeCamera(const Storyboard& sb, double t, double top, double bottom) {
  const int V = layout_.viewWidth(), height = layout_.height, s = layout_.s;
  Eigen::Vector3d d = viewDirection();
  double turn = yaw_;
  if (o_.orbit) turn += 2 * kPi * t / 24.0;
  d = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * d;
  Eigen::Vector3d right = rightOf(d);
  d = Eigen::AngleAxisd(pitch_, right) * d;
  const Eigen::Vector3d up = right.cross(d).normalized();
  double lo[2] = {-radius_, -radius_}, hi[2] = {radius_, radius_};
  Eigen::Vector3d mid = centre_;
  if (!o_.orbit) {
    auto extent = [&](const std::vector<Eigen::Vector3d>& pts, double* l, double* h) {
      l[0] = l[1] = 1e300;
      h[0] = h[1] = -1e300;
      for (const auto& q : pts) {
        const double x = (q - centre_).dot(right), y = (q - centre_).dot(up);
        l[0] = std::min(l[0], x), h[0] = std::max(h[0], x), l[1] = std::min(l[1], y), h[1] = std::max(h[1], y);
      }
      if (pts.empty()) l[0] = l[1] = -1, h[0] = h[1] = 1;
    };
    if (o_.followSteps && !stepReach_.empty()) {
      // The framing of the last half second, averaged: the camera eases
      // from one step's framing to the next instead of jumping.
      constexpr int kSamples = 8;
      lo[0] = lo[1] = hi[0] = hi[1] = 0;
      std::vector<Eigen::Vector3d> scratch;
      for (int j = 0; j < kSamples; ++j) {
        double l[2], h[2];
        extent(*framedAt(sb, t - 0.07 * j, scratch), l, h);
        for (int a = 0; a < 2; ++a) lo[a] += l[a] / kSamples, hi[a] += h[a] / kSamples;
      }
    } else {
      extent(reach_, lo, hi);
    }
    mid = centre_ + right * (lo[0] + hi[0]) / 2 + up * (lo[1] + hi[1]) / 2;
  }
  const double aspect = static_cast<double>(V) / height;
  const double usable = std::max(1 - top - bottom, 0.25);
  double hw = std::max((hi[0] - lo[0]) / 2, 1e-6) / 0.96, hh = std::max((hi[1] - lo[1]) / 2, 1e-6) / usable;
  if (hw / hh < aspect) hw = hh * aspect;
  else hh = hw / aspect;
  // Shift the view so that the drawing sits between the title and the caption.
  const double shift = (bottom - top) * hh;
  hw /= zoom_;
  hh /= zoom_;
  halfW_ = hw, halfH_ = hh;
  const Eigen::Vector3d look = mid - up * shift - right * pan_.x() - up * pan_.y();
  const Eigen::Vector3d eye = look - d * radius_ * 4;
  camera_->setViewport(layout_.sidebarWidth() * s, 0, V * s, height * s);
  camera_->setViewMatrixAsLookAt(osg::Vec3d(eye.x(), eye.y(), eye.z()), osg::Vec3d(look.x(), look.y(), look.z()),
                                 osg::Vec3d(up.x(), up.y(), up.z()));
  camera_->setProjectionMatrixAsOrtho(-hw, hw, -hh, hh, radius_ * 1.0, radius_ * 7.0);
  const auto& bg = style::kViewBackground;
  camera_->setClearColor(osg::Vec4(bg[0], bg[1], bg[2], 1.0f));
}

// The parts between the camera and a part that the running step moves,
// drawn translucent while it moves: the stick inside the tube, a screw
// behind a plate. Judged on boxes in the view plane: a still part whose
// box covers part of a moving one's and reaches nearer the eye.
void ProductView::ghostHiders(const Storyboard& sb, double now) {
  if (baseState_.size() != transforms_.size()) {
    baseState_.assign(transforms_.size(), nullptr);
    ghosted_.assign(transforms_.size(), 0);
  }
  PartSet moving, still;
  for (const StoryStep& st : sb.steps)
    if (st.start <= now && now <= st.end && (st.kind == StoryStep::Join || st.kind == StoryStep::Split)) {
      moving |= st.moving;
      still |= g_.nodeParts(g_.arcParent(st.hyperarc)).minus(st.moving);
    }
  const Eigen::Vector3d d = viewDirection();
  const Eigen::Vector3d right = rightOf(d);
  const Eigen::Vector3d up = right.cross(d).normalized();
  struct Extent {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  };
  auto extentOf = [&](int i) {
    Extent e;
    const Part& part = p_.parts[static_cast<std::size_t>(i)];
    if (!part.mesh) return e;
    const Eigen::AlignedBox3d b = part.mesh->bounds();
    const Eigen::Isometry3d m = sb.pose(p_, i, now);
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d q = m * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
      const double v[3] = {q.dot(right), q.dot(up), q.dot(d)};
      for (int a = 0; a < 3; ++a) e.lo[a] = std::min(e.lo[a], v[a]), e.hi[a] = std::max(e.hi[a], v[a]);
    }
    return e;
  };
  std::vector<Extent> movingExtents;
  moving.forEach([&](int i) { movingExtents.push_back(extentOf(i)); });
  for (int i = 0; i < p_.partCount(); ++i) {
    bool hides = false;
    if (still.test(i)) {
      const Extent e = extentOf(i);
      for (const Extent& m : movingExtents)
        hides = hides || (e.lo[0] < m.hi[0] && m.lo[0] < e.hi[0] && e.lo[1] < m.hi[1] && m.lo[1] < e.hi[1] &&
                          e.lo[2] < m.lo[2] + 0.5 * (m.hi[2] - m.lo[2]));
    }
    osg::MatrixTransform* t = transforms_[static_cast<std::size_t>(i)].get();
    if (hides == static_cast<bool>(ghosted_[static_cast<std::size_t>(i)])) continue;
    ghosted_[static_cast<std::size_t>(i)] = hides;
    if (!hides) {
      t->setStateSet(baseState_[static_cast<std::size_t>(i)].get());
      continue;
    }
    baseState_[static_cast<std::size_t>(i)] = t->getStateSet();
    t->setStateSet(seeThrough(p_.parts[static_cast<std::size_t>(i)].colour, 0.28f).get());
  }
}

void ProductView::turn(double dx, double dy) {
  yaw_ -= dx * 0.01;
  pitch_ = std::clamp(pitch_ + dy * 0.01, -1.45, 1.45);
}

void ProductView::pan(double dx, double dy) {
  pan_.x() -= dx * 2 * halfW_ / layout_.viewWidth();
  pan_.y() += dy * 2 * halfH_ / layout_.height;
}

void ProductView::zoomBy(double factor) { zoom_ = std::clamp(zoom_ * factor, 0.2, 40.0); }

void ProductView::reset() {
  yaw_ = pitch_ = 0;
  zoom_ = 1;
  pan_.setZero();
}

}  // namespace asmplan::render
