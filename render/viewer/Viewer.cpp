#include "render/viewer/Viewer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include <imgui.h>
#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Light>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/Texture2D>

#include "core/search/PlanCosts.hpp"
#include "core/animation/StoryCaption.hpp"
#include "render/diagram/DiagramPainter.hpp"
#include "render/gl/OffscreenRenderer.hpp"
#include "render/picture/PictureOsg.hpp"
#include "render/picture/ProductScene.hpp"
#include "render/viewer/PanelLayer.hpp"

namespace asmplan::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

osg::Matrixd toOsg(const Eigen::Isometry3d& m) {
  osg::Matrixd r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(j, i) = m.matrix()(i, j);  // OSG is row-vector: transposed
  return r;
}

}  // namespace

struct Viewer::Impl {
  enum class Region { None, Sidebar, View3d, Diagram };  // of the window, under the mouse

  const Product& p;
  const AndOrGraph& g;
  ViewerOptions o;
  ViewerContent c;
  int s = 1;  // supersampling
  std::vector<long long> weight;  // per step: its hyperarc's weight (disassembly weights for splits)
  ArcCosts disassembly;

  OffscreenRenderer renderer;
  ProductScene scene;
  DiagramPainter painter;
  osg::ref_ptr<osg::Group> root;
  osg::ref_ptr<osg::Camera> cam3d, camDiagram;
  std::vector<osg::ref_ptr<osg::MatrixTransform>> transforms;
  osg::ref_ptr<osg::Node> diagramNode;
  // The diagram is drawn into a texture only when it changes (a repaint, a
  // pan or a zoom); each frame shows that texture on one quad.
  osg::ref_ptr<osg::Camera> rtt;
  osg::ref_ptr<osg::Texture2D> diagramTexture;
  std::array<double, 4> rttWindow{};
  bool rttDirty = true;
  DiagramPicture diagram;
  osg::ref_ptr<osg::Node> overlayNode;  // the running step over it
  int diagramStep = -2;        // the step the overlay shows; -2: none yet
  double diagramZoomBuilt = 1;  // the zoom its text was sized for
  std::unique_ptr<PanelLayer> panelLayer;  // after the renderer: destroyed before it
  bool laidOut = false;

  double now = 0;
  bool playing = false;
  // The 3D view: the framing of what moves, turned and shifted by the user.
  std::vector<Eigen::Vector3d> reach;
  // followSteps: per storyboard step, the corners of its parent's parts
  // over the step; and those of the assembled whole, for the end.
  std::vector<std::vector<Eigen::Vector3d>> stepReach;
  std::vector<Eigen::Vector3d> finalReach;
  std::vector<osg::ref_ptr<osg::StateSet>> baseState;  // each part's state, before any ghosting
  std::vector<char> ghosted;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 1;
  double yaw = 0, pitch = 0, zoom = 1;
  Eigen::Vector2d pan = Eigen::Vector2d::Zero();  // world units along the view's right and up
  double halfW = 1, halfH = 1;                    // the last frame's half extents (world units)
  // The diagram view: zoom about the picture's centre and a shift in points.
  double dzoom = 1;
  Eigen::Vector2d dpan = Eigen::Vector2d::Zero();
  // The diagram's window follows what is shown (the running step, the
  // marked nodes) until the user pans or zooms it.
  bool diagramFollows = true;
  // Mouse state between frames.
  std::array<bool, 3> held{};
  std::array<bool, static_cast<std::size_t>(ViewerKey::Count)> keysBefore{};
  Region dragRegion = Region::None;
  int dragButton = -1;
  double pressX = 0, pressY = 0, lastX = 0, lastY = 0;
  bool dragMoved = false;
  std::vector<std::string> requests;
  // Sidebar fields.
  std::string release;  // the part (or parts) to release
  int breakBlock = 0, seed = 1;
  long long askedBlock = -1;  // the block last broken, offered even when the plan shown lacks it
  std::array<char, 4096> order{}, pieces{}, split{};
  std::uint32_t piecesFor = ~0u;

  Impl(const Product& prod, const AndOrGraph& graph, const ViewerOptions& opts)
      : p(prod), g(graph), o(opts), s(std::clamp(opts.antialias, 1, 4)),
        disassembly(hyperarcCosts(graph, prod, CostKind::Disassembly)), renderer(opts.width, opts.height, s),
        scene(prod), painter(prod, graph) {
    root = new osg::Group;
    cam3d = subCamera(0);
    camDiagram = subCamera(1);
    camDiagram->setClearColor(osg::Vec4(1, 1, 1, 1));
    if (o.split) setupDiagramTexture();
    root->addChild(cam3d.get());
    root->addChild(camDiagram.get());
    auto world = osg::ref_ptr<osg::Group>(new osg::Group);
    auto model = osg::ref_ptr<osg::LightModel>(new osg::LightModel);
    model->setAmbientIntensity(osg::Vec4(0.35f, 0.35f, 0.38f, 1.0f));
    model->setTwoSided(true);
    world->getOrCreateStateSet()->setAttributeAndModes(model.get());
    for (int i = 0; i < p.partCount(); ++i) {
      auto t = osg::ref_ptr<osg::MatrixTransform>(new osg::MatrixTransform);
      t->addChild(scene.part(i));
      transforms.push_back(t);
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
    cam3d->addChild(head.get());
    cam3d->getOrCreateStateSet()->setMode(GL_LIGHT0, osg::StateAttribute::ON);
    cam3d->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::ON);
    cam3d->addChild(world.get());
    std::string names;
    for (const auto& part : p.parts) names += (names.empty() ? "" : ",") + part.name;
    std::snprintf(order.data(), order.size(), "%s", names.c_str());
    if (p.partCount() >= 2)
      std::snprintf(split.data(), split.size(), "%s|%s", p.parts[0].name.c_str(),
                    p.partSetName(p.allParts().minus(PartSet::single(0))).c_str());
    panelLayer = std::make_unique<PanelLayer>(renderer, o.height, s);
    root->addChild(panelLayer->camera());
    renderer.camera()->setClearColor(osg::Vec4(0.86f, 0.87f, 0.90f, 1.0f));
  }

  void setupDiagramTexture() {
    const int tw = diagramWidth() * s, th = o.height * s;
    diagramTexture = new osg::Texture2D;
    diagramTexture->setTextureSize(tw, th);
    diagramTexture->setInternalFormat(GL_RGBA8);
    diagramTexture->setSourceFormat(GL_RGBA);
    diagramTexture->setSourceType(GL_UNSIGNED_BYTE);
    diagramTexture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);  // pixel for pixel
    diagramTexture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    diagramTexture->setResizeNonPowerOfTwoHint(false);
    diagramTexture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    diagramTexture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    rtt = new osg::Camera;
    rtt->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    rtt->setRenderOrder(osg::Camera::PRE_RENDER);
    rtt->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
    rtt->attach(osg::Camera::COLOR_BUFFER, diagramTexture.get());
    rtt->setViewport(0, 0, tw, th);
    rtt->setClearColor(osg::Vec4(1, 1, 1, 1));
    rtt->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    rtt->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    rtt->setViewMatrix(osg::Matrixd::identity());
    root->addChild(rtt.get());
    osg::ref_ptr<osg::Geometry> quad = osg::createTexturedQuadGeometry(osg::Vec3(0, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0));
    quad->setUseDisplayList(false);
    osg::StateSet* ss = quad->getOrCreateStateSet();
    ss->setTextureAttributeAndModes(0, diagramTexture.get());
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
    ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
    auto geode = osg::ref_ptr<osg::Geode>(new osg::Geode);
    geode->addDrawable(quad.get());
    camDiagram->addChild(geode.get());
    camDiagram->setProjectionMatrixAsOrtho2D(0, 1, 0, 1);
    camDiagram->setViewMatrix(osg::Matrixd::identity());
  }

  osg::ref_ptr<osg::Camera> subCamera(int order) {
    auto cam = osg::ref_ptr<osg::Camera>(new osg::Camera);
    cam->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    cam->setRenderOrder(osg::Camera::POST_RENDER, order);
    cam->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    cam->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    cam->setAllowEventFocus(false);
    return cam;
  }

  // The frame's columns, in output pixels: sidebar, 3D view, diagram.
  int sidebarWidth() const { return o.sidebar ? std::clamp(o.width / 4, std::min(240, o.width / 3), 480) : 0; }
  int diagramWidth() const {
    if (!o.split) return 0;
    return o.sidebar ? (o.width - sidebarWidth()) / 2 : o.width * 9 / 20;
  }
  int viewWidth() const { return std::max(64, o.width - sidebarWidth() - diagramWidth()); }
  float unit() const { return static_cast<float>(s) * std::clamp(static_cast<float>(o.height) / 720.0f, 0.6f, 1.6f); }

  Region regionAt(double x, double y) const {
    if (x < 0 || y < 0 || x >= o.width || y >= o.height) return Region::None;
    if (x < sidebarWidth()) return Region::Sidebar;
    if (x < sidebarWidth() + viewWidth()) return Region::View3d;
    return Region::Diagram;
  }

  void setContent(ViewerContent content) {
    c = std::move(content);
    // No storyboard: the product at rest, assembled.
    if (c.storyboard.chains.size() != static_cast<std::size_t>(p.partCount()))
      c.storyboard.chains.assign(static_cast<std::size_t>(p.partCount()), {});
    const Storyboard& sb = c.storyboard;
    weight = storyWeights(sb, g, disassembly);
    for (int i = 0; i < p.partCount(); ++i) {
      osg::MatrixTransform* t = transforms[static_cast<std::size_t>(i)].get();
      t->setStateSet(nullptr);
      auto paint = [&](const std::array<float, 3>& col, float glow) {
        auto m = osg::ref_ptr<osg::Material>(new osg::Material);
        m->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(col[0], col[1], col[2], 1.0f));
        m->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(col[0] * 0.4f, col[1] * 0.4f, col[2] * 0.4f, 1.0f));
        m->setEmission(osg::Material::FRONT_AND_BACK, osg::Vec4(col[0] * glow, col[1] * glow, col[2] * glow, 1.0f));
        t->getOrCreateStateSet()->setAttributeAndModes(m.get(), osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
      };
      if (sb.highlighted.test(i)) paint({1.0f, 0.55f, 0.1f}, 0.35f);  // the released part glows
      std::array<float, 3> colour = p.parts[static_cast<std::size_t>(i)].colour;
      for (const auto& [parts, tint] : c.tints)
        if (parts.test(i)) paint(tint, 0.2f), colour = tint;
      if (c.translucent.test(i)) t->setStateSet(seeThrough(colour, 0.55f).get());
      t->setNodeMask(c.shown.any() && !c.shown.test(i) ? 0u : ~0u);
    }
    ghosted.assign(transforms.size(), 0);
    baseState.assign(transforms.size(), nullptr);
    frameAll();
    now = 0;
    playing = false;
    if (diagramNode && rtt) rtt->removeChild(diagramNode.get());
    diagramNode = nullptr;  // repainted at the next frame, laid out for what is shown:
    diagramFollows = true;  // the window follows it again (at the zoom chosen)
    // The fields say what was asked for.
    const ViewerContent::Asked& a = c.asked;
    if (!a.release.empty()) release = a.release;
    auto put = [](std::array<char, 4096>& field, const std::string& text) {
      if (!text.empty()) std::snprintf(field.data(), field.size(), "%s", text.c_str());
    };
    put(order, a.order);
    put(split, a.split);
    // The error panel offers the plan's subassemblies (and the block broken).
    if (a.block >= 0) askedBlock = a.block;
    const auto blocks = breakableBlocks();
    if (a.block >= 0) {
      breakBlock = static_cast<int>(std::find(blocks.begin(), blocks.end(), static_cast<std::uint32_t>(a.block)) - blocks.begin());
      put(pieces, a.pieces);
      piecesFor = static_cast<std::uint32_t>(a.block);
    }
    breakBlock = std::clamp(breakBlock, 0, std::max(0, static_cast<int>(blocks.size()) - 1));
  }

  // Every corner of every part at sampled moments: the camera keeps them
  // all in view, so nothing leaves the frame.
  void frameAll() {
    reach.clear();
    const Storyboard& sb = c.storyboard;
    const int samples = 120;
    Eigen::AlignedBox3d box;
    for (int k = 0; k <= samples; ++k) {
      const double t = sb.duration * k / samples;
      for (int i = 0; i < p.partCount(); ++i) {
        const Part& part = p.parts[static_cast<std::size_t>(i)];
        if (!part.mesh || (c.shown.any() && !c.shown.test(i))) continue;
        const Eigen::AlignedBox3d b = part.mesh->bounds();
        const Eigen::Isometry3d m = sb.pose(p, i, t);
        for (int corner = 0; corner < 8; ++corner) {
          reach.push_back(m * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
          box.extend(reach.back());
        }
      }
      if (sb.duration <= 0) break;
    }
    if (box.isEmpty()) box.extend(Eigen::Vector3d::Zero()), box.extend(Eigen::Vector3d::Ones());
    centre = box.center();
    radius = std::max(box.diagonal().norm() / 2, 1e-6);
    stepReach.clear();
    finalReach.clear();
    if (!o.followSteps) return;
    auto corners = [&](int i, double t, std::vector<Eigen::Vector3d>& out) {
      const Part& part = p.parts[static_cast<std::size_t>(i)];
      if (!part.mesh || (c.shown.any() && !c.shown.test(i))) return;
      const Eigen::AlignedBox3d b = part.mesh->bounds();
      const Eigen::Isometry3d m = sb.pose(p, i, t);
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
      const PartSet parts = arc ? g.nodeParts(g.arcParent(st.hyperarc)) : p.allParts();
      const double from = st.kind == StoryStep::Join ? 0.45 : 0, to = st.kind == StoryStep::Split ? 0.55 : 1;
      for (int k = 0; k <= 8; ++k) {
        const double share = from + (to - from) * k / 8;
        parts.forEach([&](int i) { corners(i, st.start + (st.end - st.start) * share, pts); });
      }
      if (arc) parts.forEach([&](int i) { corners(i, st.kind == StoryStep::Join ? st.end : st.start, pts); });
      stepReach.push_back(std::move(pts));
    }
    for (int i = 0; i < p.partCount(); ++i) corners(i, sb.duration, finalReach);
  }

  // followSteps: the points to frame at time t: the steps running then (or
  // about to start), else the next step, else the whole at the end.
  const std::vector<Eigen::Vector3d>* framedAt(double t, std::vector<Eigen::Vector3d>& scratch) const {
    const auto& steps = c.storyboard.steps;
    constexpr double lead = 0.35;
    scratch.clear();
    for (std::size_t k = 0; k < steps.size(); ++k)
      if (steps[k].start - lead <= t && t <= steps[k].end)
        scratch.insert(scratch.end(), stepReach[k].begin(), stepReach[k].end());
    if (!scratch.empty()) return &scratch;
    for (std::size_t k = 0; k < steps.size(); ++k)
      if (steps[k].start > t) return &stepReach[k];
    return &finalReach;
  }

  // The screen's right for a view along d, z up; looking straight down (or
  // up), +x.
  static Eigen::Vector3d rightOf(const Eigen::Vector3d& d) {
    return std::abs(d.z()) > 0.999 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d(d.cross(Eigen::Vector3d::UnitZ()).normalized());
  }

  Eigen::Vector3d viewDirection() const {
    return o.viewDirection.squaredNorm() > 0 ? Eigen::Vector3d(o.viewDirection.normalized())
                                             : ProductScene::viewDirection();
  }

  // The blocks an execution error can break: the subassemblies of the
  // storyboard's operations, the product first.
  std::vector<std::uint32_t> breakableBlocks() const {
    std::vector<std::uint32_t> v{0};
    if (askedBlock > 0) v.push_back(static_cast<std::uint32_t>(askedBlock));
    for (const auto& st : c.storyboard.steps) {
      if (st.kind != StoryStep::Join && st.kind != StoryStep::Split) continue;
      for (std::uint32_t n : {g.arcParent(st.hyperarc)})
        if (std::find(v.begin(), v.end(), n) == v.end()) v.push_back(n);
      for (std::uint32_t n : g.arcChildren(st.hyperarc))
        if (g.nodeSize(n) >= 2 && std::find(v.begin(), v.end(), n) == v.end()) v.push_back(n);
    }
    return v;
  }

  // The bottom of the 3D view: caption and timeline, or the arm timelines.
  float chartsHeight() const {
    const float line = ImGui::GetTextLineHeightWithSpacing(), lane = 15 * unit();
    float h = 2 * ImGui::GetStyle().WindowPadding.y + line;  // the legend
    for (const auto& ch : c.schedules) h += line + static_cast<float>(ch.arms) * lane + 6 * unit();
    return h;
  }
  double bottomShare() const {
    if (!o.overlay) return 0.04;
    if (!c.schedules.empty()) return std::min(0.7, static_cast<double>(chartsHeight() + 24 * unit()) / (o.height * s));
    return 0.2;
  }
  double topShare() const {
    if (!o.overlay) return 0.04;
    if (o.sidebar || c.info.empty()) return 0.12;
    return 0.12 + 0.03 + 0.03 * static_cast<double>(c.info.size() + 1);
  }

  void placeCamera() {
    const int V = viewWidth();
    Eigen::Vector3d d = viewDirection();
    double turn = yaw;
    if (o.orbit) turn += 2 * kPi * now / 24.0;
    d = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * d;
    Eigen::Vector3d right = rightOf(d);
    d = Eigen::AngleAxisd(pitch, right) * d;
    const Eigen::Vector3d up = right.cross(d).normalized();
    double lo[2] = {-radius, -radius}, hi[2] = {radius, radius};
    Eigen::Vector3d mid = centre;
    if (!o.orbit) {
      auto extent = [&](const std::vector<Eigen::Vector3d>& pts, double* l, double* h) {
        l[0] = l[1] = 1e300;
        h[0] = h[1] = -1e300;
        for (const auto& q : pts) {
          const double x = (q - centre).dot(right), y = (q - centre).dot(up);
          l[0] = std::min(l[0], x), h[0] = std::max(h[0], x), l[1] = std::min(l[1], y), h[1] = std::max(h[1], y);
        }
        if (pts.empty()) l[0] = l[1] = -1, h[0] = h[1] = 1;
      };
      if (o.followSteps && !stepReach.empty()) {
        // The framing of the last half second, averaged: the camera eases
        // from one step's framing to the next instead of jumping.
        constexpr int kSamples = 8;
        lo[0] = lo[1] = hi[0] = hi[1] = 0;
        std::vector<Eigen::Vector3d> scratch;
        for (int j = 0; j < kSamples; ++j) {
          double l[2], h[2];
          extent(*framedAt(now - 0.07 * j, scratch), l, h);
          for (int a = 0; a < 2; ++a) lo[a] += l[a] / kSamples, hi[a] += h[a] / kSamples;
        }
      } else {
        extent(reach, lo, hi);
      }
      mid = centre + right * (lo[0] + hi[0]) / 2 + up * (lo[1] + hi[1]) / 2;
    }
    const double aspect = static_cast<double>(V) / o.height;
    const double top = topShare(), bottom = bottomShare(), usable = std::max(1 - top - bottom, 0.25);
    double hw = std::max((hi[0] - lo[0]) / 2, 1e-6) / 0.96, hh = std::max((hi[1] - lo[1]) / 2, 1e-6) / usable;
    if (hw / hh < aspect) hw = hh * aspect;
    else hh = hw / aspect;
    // Shift the view so that the drawing sits between the title and the caption.
    const double shift = (bottom - top) * hh;
    hw /= zoom;
    hh /= zoom;
    halfW = hw, halfH = hh;
    const Eigen::Vector3d look = mid - up * shift - right * pan.x() - up * pan.y();
    const Eigen::Vector3d eye = look - d * radius * 4;
    cam3d->setViewport(sidebarWidth() * s, 0, V * s, o.height * s);
    cam3d->setViewMatrixAsLookAt(osg::Vec3d(eye.x(), eye.y(), eye.z()), osg::Vec3d(look.x(), look.y(), look.z()),
                                 osg::Vec3d(up.x(), up.y(), up.z()));
    cam3d->setProjectionMatrixAsOrtho(-hw, hw, -hh, hh, radius * 1.0, radius * 7.0);
    cam3d->setClearColor(osg::Vec4(0.93f, 0.94f, 0.96f, 1.0f));
  }

  // The diagram with the plan and the step at `step` highlighted.
  // The diagram with the plan highlighted, once per content (and zoom).
  void paintDiagram() {
    DiagramOptions d;
    d.width = diagramWidth();
    d.height = o.height;
    d.title = p.name + ": AND/OR graph";
    DiagramHighlight plan{"the plan", {{}}, {}}, running{"now", {{}}, {}};
    for (const StoryStep& st : c.storyboard.steps)
      if (st.kind == StoryStep::Join || st.kind == StoryStep::Split) plan.trees[0].push_back(st.hyperarc);
    plan.marked = c.markedNodes;
    if (!c.markedName.empty()) plan = {c.markedName, {}, c.markedNodes};  // no plan: the stuck nodes
    const bool planned = !plan.trees.empty() && !plan.trees[0].empty();
    if (planned || !plan.marked.empty()) d.highlights.push_back(plan);
    if (planned) d.highlights.push_back(running);  // in the legend; drawn by the overlay
    diagram = painter.paint(d);
    diagramZoomBuilt = dzoom;
    if (diagramNode) rtt->removeChild(diagramNode.get());
    diagramNode = pictureNode(diagram.picture, viewScale() * s);
    rtt->addChild(diagramNode.get());
    diagramStep = -2;
  }

  // The running step's hyperarc over the plan, in the second highlight
  // colour: its lines as stripes inside the plan's, its junction and cards
  // framed (as the diagram draws a second highlight).
  void paintRunning(int step) {
    if (overlayNode) rtt->removeChild(overlayNode.get());
    overlayNode = nullptr;
    rttDirty = true;
    diagramStep = step;
    if (step < 0) return;
    const StoryStep& st = c.storyboard.steps[static_cast<std::size_t>(step)];
    if (st.kind != StoryStep::Join && st.kind != StoryStep::Split) return;
    const auto arc = diagram.arcs.find(st.hyperarc);
    if (arc == diagram.arcs.end()) return;
    const auto& colours = highlightColours();
    const Colour plan{colours[0].r, colours[0].g, colours[0].b}, now{colours[1].r, colours[1].g, colours[1].b};
    Picture over;
    over.width = diagram.picture.width, over.height = diagram.picture.height;
    for (const auto& path : arc->second.paths) over.items.push_back(Picture::Line{path, plan, 5.0});
    for (const auto& path : arc->second.paths) over.items.push_back(Picture::Line{path, now, 2.5});
    const DiagramArc& j = arc->second;
    over.items.push_back(Picture::Rect{j.x, j.y, j.w, j.h, {}, now, 1.6, false});
    std::vector<std::uint32_t> nodes{g.arcParent(st.hyperarc)};
    for (std::uint32_t ch : g.arcChildren(st.hyperarc)) nodes.push_back(ch);
    for (const auto& card : diagram.cards)
      if (!card.summary && std::find(nodes.begin(), nodes.end(), card.node) != nodes.end())
        over.items.push_back(Picture::Rect{card.x + 1.5, card.y + 1.5, card.w - 3, card.h - 3, {}, now, 2.6, false});
    overlayNode = pictureNode(over, viewScale() * s, 1 << 20);  // painted after the diagram
    rtt->addChild(overlayNode.get());
  }

  // Output pixels per picture point when the whole diagram fits.
  double fitScale() const {
    const Picture& pic = diagram.picture;
    if (pic.width <= 0 || pic.height <= 0) return 1;
    return std::min(diagramWidth() / pic.width, o.height / pic.height);
  }

  // Output pixels per picture point at zoom 1: the whole diagram where its
  // text is legible so, otherwise as large as legible text needs (labels of
  // 8.5 points about 9 pixels high at 720 lines), the window following
  // what is shown.
  double baseScale() const {
    return std::max(fitScale(), 1.1 * std::clamp(static_cast<double>(o.height) / 720.0, 0.6, 1.6));
  }
  double viewScale() const { return baseScale() * dzoom; }

  // Where the diagram's window looks when it follows: the running step's
  // hyperarc (its junction, its parent and its children) or, at rest, the
  // marked nodes, or the whole product's card; kept inside the picture.
  void followDiagram(int step) {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    auto add = [&](double x, double y, double w, double h) {
      lo[0] = std::min(lo[0], x), lo[1] = std::min(lo[1], y);
      hi[0] = std::max(hi[0], x + w), hi[1] = std::max(hi[1], y + h);
    };
    auto addNode = [&](std::uint32_t n) {
      for (const auto& card : diagram.cards)
        if (!card.summary && card.node == n) add(card.x, card.y, card.w, card.h);
    };
    const double f = viewScale(), hw = diagramWidth() / (2 * f), hh = o.height / (2 * f);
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
    const auto arc = st ? diagram.arcs.find(st->hyperarc) : diagram.arcs.end();
    if (arc != diagram.arcs.end()) {
      const DiagramArc& j = arc->second;
      add(j.x, j.y, j.w, j.h);
      addNode(g.arcParent(st->hyperarc));
      for (std::uint32_t ch : g.arcChildren(st->hyperarc)) addNode(ch);
      if (hi[0] - lo[0] > 2 * hw || hi[1] - lo[1] > 2 * hh) {  // more than the window holds: the junction
        lo[0] = j.x, lo[1] = j.y;
        hi[0] = j.x + j.w, hi[1] = j.y + j.h;
      }
    } else {
      for (std::uint32_t n : c.markedNodes) addNode(n);
      if (lo[0] > hi[0]) addNode(0);
    }
    if (lo[0] > hi[0]) return;
    const double W = diagram.picture.width, H = diagram.picture.height;
    auto centre = [](double want, double half, double size) {
      return 2 * half >= size ? size / 2 : std::clamp(want, half, size - half);
    };
    dpan.x() = centre((lo[0] + hi[0]) / 2, hw, W) - W / 2;
    dpan.y() = centre((lo[1] + hi[1]) / 2, hh, H) - H / 2;
  }

  // The picture window the diagram camera shows: centre and half extents.
  void diagramWindow(double& cx, double& cy, double& hw, double& hh) const {
    const double f = viewScale();
    cx = diagram.picture.width / 2 + dpan.x();
    cy = diagram.picture.height / 2 + dpan.y();
    hw = diagramWidth() / (2 * f);
    hh = o.height / (2 * f);
  }

  void placeDiagram() {
    if (!o.split) {
      camDiagram->setNodeMask(0);
      return;
    }
    if (!diagramNode || (std::abs(std::log(dzoom / diagramZoomBuilt)) > std::log(1.6) && !held[0] && !held[1] && !held[2]))
      paintDiagram();  // new content, or the text sharp at the new zoom
    const int step = c.storyboard.stepAt(now);
    if (step != diagramStep) paintRunning(step);
    if (diagramFollows) followDiagram(step);
    double cx, cy, hw, hh;
    diagramWindow(cx, cy, hw, hh);
    const std::array<double, 4> window{cx, cy, hw, hh};
    if (window != rttWindow) rttDirty = true;
    rttWindow = window;
    rtt->setProjectionMatrixAsOrtho2D(cx - hw, cx + hw, cy - hh, cy + hh);
    rtt->setNodeMask(rttDirty ? ~0u : 0u);  // drawn into the texture this frame, or kept
    rttDirty = false;
    camDiagram->setViewport((sidebarWidth() + viewWidth()) * s, 0, diagramWidth() * s, o.height * s);
  }

  // The diagram node under an output pixel, or -1.
  long long nodeAt(double x, double y) const {
    double cx, cy, hw, hh;
    diagramWindow(cx, cy, hw, hh);
    const double u = (x - sidebarWidth() - viewWidth()) / diagramWidth(), v = y / o.height;
    const double px = cx - hw + 2 * hw * u, py = cy + hh - 2 * hh * v;
    for (const auto& card : diagram.cards)
      if (!card.summary && px >= card.x && px <= card.x + card.w && py >= card.y && py <= card.y + card.h)
        return card.node;
    return -1;
  }

  // ---- input ------------------------------------------------------------

  void mouse(const ViewerInput& in, bool panelsWantMouse) {
    const double x = in.mouseX, y = in.mouseY;
    for (int b = 0; b < 3; ++b) {
      const bool down = in.buttons[static_cast<std::size_t>(b)], was = held[static_cast<std::size_t>(b)];
      if (down && !was && dragButton < 0) {
        const Region r = regionAt(x, y);
        dragRegion = panelsWantMouse || r == Region::Sidebar ? Region::None : r;
        dragButton = b;
        pressX = lastX = x, pressY = lastY = y;
        dragMoved = false;
      } else if (!down && was && b == dragButton) {
        if (dragRegion == Region::Diagram && !dragMoved && b == 0) {
          placeDiagram();  // the cards as they are drawn now
          const long long n = nodeAt(x, y);
          if (n >= 0) requests.push_back("click " + std::to_string(n));
        }
        dragRegion = Region::None;
        dragButton = -1;
      }
      held[static_cast<std::size_t>(b)] = down;
    }
    if (dragButton >= 0 && dragRegion != Region::None) {
      const double dx = x - lastX, dy = y - lastY;
      if (std::hypot(x - pressX, y - pressY) > 4) dragMoved = true;
      if (dragRegion == Region::View3d) {
        if (dragButton == 0 && !in.shift) {
          yaw -= dx * 0.01;
          pitch = std::clamp(pitch + dy * 0.01, -1.45, 1.45);
        } else {  // right, middle or shift: pan, the product following the mouse
          pan.x() -= dx * 2 * halfW / viewWidth();
          pan.y() += dy * 2 * halfH / o.height;
        }
      } else if (dragRegion == Region::Diagram) {
        const double f = viewScale();
        dpan.x() -= dx / f;
        dpan.y() += dy / f;
        diagramFollows = false;
      }
      lastX = x, lastY = y;
    }
    if (in.wheel != 0 && !panelsWantMouse) {
      const double factor = std::pow(1.2, in.wheel);
      const Region r = regionAt(x, y);
      if (r == Region::View3d) zoom = std::clamp(zoom * factor, 0.2, 40.0);
      if (r == Region::Diagram) {
        // Zoom about the point under the mouse.
        double cx, cy, hw, hh;
        diagramWindow(cx, cy, hw, hh);
        const double u = (x - sidebarWidth() - viewWidth()) / diagramWidth() - 0.5, v = y / o.height - 0.5;
        // Out to a third of the whole diagram, in to 30 times the legible size.
        const double next = std::clamp(dzoom * factor, std::min(0.3, fitScale() / baseScale() / 3), 30.0),
                     ratio = dzoom / next;
        diagramFollows = false;
        dpan.x() += 2 * hw * u * (1 - ratio);
        dpan.y() -= 2 * hh * v * (1 - ratio);
        dzoom = next;
      }
    }
  }

  // The interactive viewer's keys, unless a text field has the keyboard:
  // q or Escape quit (a "quit" request), space plays or pauses, the left and
  // right arrows go to the start of the previous or next step, f frames the
  // product again, r resets the view and the playhead.
  void shortcuts(const ViewerInput& in, bool typing) {
    if (typing) return;
    auto pressed = [&](ViewerKey k) {
      const auto i = static_cast<std::size_t>(k);
      return in.keys[i] && !keysBefore[i];
    };
    const Storyboard& sb = c.storyboard;
    if (pressed(ViewerKey::Escape)) requests.push_back("quit");
    if (pressed(ViewerKey::Left) || pressed(ViewerKey::Right)) {
      const bool next = pressed(ViewerKey::Right);
      double target = next ? sb.duration : 0;
      for (const StoryStep& st : sb.steps) {
        if (next && st.start > now + 1e-6) target = std::min(target, st.start);
        if (!next && st.start < now - 1e-6) target = std::max(target, st.start);
      }
      now = target;
      playing = false;
    }
    for (char ch : in.text) {
      if (ch == 'q') requests.push_back("quit");
      if (ch == ' ') {
        if (!playing && now >= sb.duration) now = 0;
        playing = !playing;
      }
      if (ch == 'f') zoom = 1, pan.setZero(), yaw = pitch = 0;
      if (ch == 'r') resetView(), now = 0, playing = false;
    }
  }

  void update(const ViewerInput& in, double dt) {
    panelLayer->makeCurrent();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(o.width * s), static_cast<float>(o.height * s));
    io.DeltaTime = static_cast<float>(dt > 0 ? dt : 1.0 / o.fps);
    const bool panelsWantMouse = laidOut && io.WantCaptureMouse;
    mouse(in, panelsWantMouse && dragRegion == Region::None);
    const bool onFrame = in.mouseX >= 0 && in.mouseY >= 0 && in.mouseX < o.width && in.mouseY < o.height;
    io.MousePos = onFrame ? ImVec2(static_cast<float>(in.mouseX * s), static_cast<float>(in.mouseY * s)) : ImVec2(-1e6f, -1e6f);
    // The panels see the buttons only for presses that began on them.
    for (int b = 0; b < 3; ++b)
      io.MouseDown[b] = in.buttons[static_cast<std::size_t>(b)] && !(dragButton == b && dragRegion != Region::None);
    io.MouseWheel = panelsWantMouse ? static_cast<float>(in.wheel) : 0.0f;
    for (int k = 0; k < static_cast<int>(ViewerKey::Count); ++k) io.KeysDown[k] = in.keys[static_cast<std::size_t>(k)];
    io.KeyShift = in.shift;
    io.KeyCtrl = in.ctrl;
    if (o.sidebar) shortcuts(in, laidOut && io.WantTextInput);
    keysBefore = in.keys;
    if (!in.text.empty()) io.AddInputCharactersUTF8(in.text.c_str());
    if (playing) {
      now += dt;
      if (now >= c.storyboard.duration) now = c.storyboard.duration, playing = false;
    }
    ImGui::NewFrame();
    if (o.overlay) panels();
    ImGui::Render();
    laidOut = true;
  }

  // ---- panels -----------------------------------------------------------

  void panels() {
    const float H = static_cast<float>(o.height * s), u = unit();
    const float x0 = static_cast<float>(sidebarWidth() * s), x1 = x0 + static_cast<float>(viewWidth() * s);
    const ImGuiWindowFlags fixed =
        ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings;
    // Fixed sizes: an auto-resized window would lag one frame behind its text.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float lines2 = 2 * ImGui::GetTextLineHeightWithSpacing() + 2 * style.WindowPadding.y;
    const float titleW = std::min(std::max(ImGui::CalcTextSize(p.name.c_str()).x, ImGui::CalcTextSize(c.title.c_str()).x) +
                                      2 * style.WindowPadding.x + 2 * u,
                                  x1 - x0 - 32 * u);
    ImGui::SetNextWindowPos(ImVec2(x0 + 16 * u, 14 * u));
    ImGui::SetNextWindowSize(ImVec2(titleW, lines2));
    ImGui::SetNextWindowBgAlpha(1.0f);
    ImGui::Begin("title", nullptr, fixed);
    ImGui::TextUnformatted(p.name.c_str());
    if (!c.title.empty()) ImGui::TextDisabled("%s", c.title.c_str());
    ImGui::End();
    if (!o.sidebar && !c.info.empty()) infoPanel(x0 + 16 * u, 14 * u + lines2 + 8 * u, x1 - x0 - 32 * u);
    if (!c.schedules.empty()) armTimelines(x0, x1, H);
    else captionAndTimeline(x0, x1, H, lines2);
    if (o.sidebar) sidebar();
  }

  void infoPanel(float x, float y, float maxW) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float u = unit();
    float wide = ImGui::CalcTextSize(o.panelTitle.c_str()).x;
    for (const auto& l : c.info) wide = std::max(wide, ImGui::CalcTextSize(l.c_str()).x);
    const float w = std::min(wide + 2 * style.WindowPadding.x + 4 * u, maxW);
    const float h = static_cast<float>(c.info.size() + 1) * ImGui::GetTextLineHeightWithSpacing() +
                    2 * style.WindowPadding.y + style.ItemSpacing.y;
    ImGui::SetNextWindowPos(ImVec2(x, y));
    ImGui::SetNextWindowSize(ImVec2(w, h));
    ImGui::SetNextWindowBgAlpha(1.0f);
    ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextUnformatted(o.panelTitle.c_str());
    ImGui::Separator();
    for (const auto& l : c.info) ImGui::TextUnformatted(l.c_str());
    ImGui::End();
  }

  void captionAndTimeline(float x0, float x1, float H, float lines2) {
    const float u = unit();
    const Storyboard& sb = c.storyboard;
    // The step's weight goes to the second line when the first is too long;
    // a caption still too long wraps, the box growing upwards to hold it.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float boxW = x1 - x0 - 32 * u, textW = boxW - 2 * style.WindowPadding.x;
    std::string first = storyCaption(sb, g, p, weight, now), weightText;
    const std::size_t cut = first.rfind("  (weight ");
    if (cut != std::string::npos && ImGui::CalcTextSize(first.c_str()).x > textW) {
      weightText = first.substr(cut + 3, first.size() - cut - 4) + "   ";
      first.resize(cut);
    }
    const float extra = std::max(0.0f, ImGui::CalcTextSize(first.c_str(), nullptr, false, textW).y -
                                           ImGui::GetTextLineHeight());
    ImGui::SetNextWindowPos(ImVec2(x0 + 16 * u, H - 38 * u - lines2 - extra));
    ImGui::SetNextWindowSize(ImVec2(boxW, lines2 + extra));
    ImGui::SetNextWindowBgAlpha(1.0f);
    ImGui::Begin("caption", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + textW);
    ImGui::TextUnformatted(first.c_str());
    ImGui::PopTextWrapPos();
    ImGui::TextDisabled("%scost so far %lld   t = %.1f s of %.1f s", weightText.c_str(), costSoFar(sb, weight, now), now, sb.duration);
    ImGui::End();
    // Timeline: one bar per step on its time span, the playhead over it. With
    // the sidebar, pressing or dragging on it moves the playhead.
    const float a0 = x0 + 16 * u, a1 = x1 - 16 * u, y0 = H - 30 * u, y1 = H - 14 * u;
    const double T = std::max(sb.duration, 1e-9);
    if (o.sidebar) {
      ImGui::SetNextWindowPos(ImVec2(a0, y0 - 4 * u));
      ImGui::SetNextWindowSize(ImVec2(a1 - a0, y1 - y0 + 8 * u));
      ImGui::SetNextWindowBgAlpha(0.0f);
      ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
      ImGui::Begin("timeline", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                            ImGuiWindowFlags_NoBackground);
      ImGui::InvisibleButton("scrub", ImVec2(a1 - a0, y1 - y0 + 8 * u));
      if (ImGui::IsItemActive()) {
        now = std::clamp((ImGui::GetIO().MousePos.x - a0) / (a1 - a0), 0.0f, 1.0f) * sb.duration;
        playing = false;
      }
      ImGui::End();
      ImGui::PopStyleVar();
    }
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    dl->AddRectFilled(ImVec2(a0, y0), ImVec2(a1, y1), IM_COL32(255, 255, 255, 220), 4 * u);
    int lane = 0;
    for (const auto& st : sb.steps) {
      const float a = a0 + static_cast<float>((a1 - a0) * st.start / T), b = a0 + static_cast<float>((a1 - a0) * st.end / T);
      const bool on = now >= st.start && now < st.end, done = now >= st.end;
      const ImU32 col = on ? IM_COL32(230, 120, 0, 255) : done ? IM_COL32(120, 160, 210, 255) : IM_COL32(190, 195, 205, 255);
      const float ya = y0 + 3 * u + static_cast<float>(lane % 2) * 5 * u;
      dl->AddRectFilled(ImVec2(a, ya), ImVec2(std::max(b, a + 2 * u), ya + 5 * u), col, 2 * u);
      ++lane;
    }
    const float px = a0 + static_cast<float>((a1 - a0) * now / T);
    dl->AddLine(ImVec2(px, y0 - 3 * u), ImVec2(px, y1 + 3 * u), IM_COL32(40, 40, 40, 255), 2 * u);
  }

  // One chart per plan representation: a lane per arm, a box per action
  // (a mate spans the arms it joins), in the order the actions happen.
  void armTimelines(float x0, float x1, float H) {
    const float u = unit(), h = chartsHeight(), w = x1 - x0 - 32 * u;
    ImGui::SetNextWindowPos(ImVec2(x0 + 16 * u, H - 16 * u - h));
    ImGui::SetNextWindowSize(ImVec2(w, h));
    ImGui::SetNextWindowBgAlpha(1.0f);
    ImGui::Begin("arms", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float lane = 15 * u, labelW = ImGui::CalcTextSize("arm 2 ").x;
    const float inner = ImGui::GetContentRegionAvail().x, room = inner - labelW;
    const ImU32 colours[4] = {IM_COL32(120, 150, 190, 255), IM_COL32(150, 90, 170, 255), IM_COL32(60, 150, 100, 255),
                              IM_COL32(230, 120, 0, 255)};
    ImFont* font = ImGui::GetFont();
    const float pad = 4 * u;
    auto textWidth = [&](float size, const std::string& t) { return font->CalcTextSizeA(size, 1e9f, 0.0f, t.c_str()).x; };
    // Each box as wide as its label in small type, the charts on one scale:
    // a long chart takes smaller type (down to 0.55 of the text), and only
    // then are the boxes narrowed and the labels cut.
    auto longest = [&](float size) {
      float most = 0;
      for (const auto& ch : c.schedules) {
        float total = 0;
        for (const auto& act : ch.actions) total += textWidth(size, act.label) + pad;
        most = std::max(most, total);
      }
      return most;
    };
    const float smallest = ImGui::GetFontSize() * 0.55f;
    float size = ImGui::GetFontSize() * 0.8f;
    for (int k = 0; k < 4 && size > smallest && longest(size) > room; ++k)
      size = std::max(smallest, size * room / longest(size) * 0.98f);
    const float fit = std::min(1.0f, room / longest(size));
    for (const auto& ch : c.schedules) {
      ImGui::Text("%s: %s", ch.name.c_str(), ch.summary.c_str());
      const ImVec2 at = ImGui::GetCursorScreenPos();
      for (int a = 0; a < ch.arms; ++a) {
        const float y = at.y + static_cast<float>(a) * lane;
        dl->AddText(ImVec2(at.x, y + (lane - ImGui::GetFontSize()) / 2), IM_COL32(90, 90, 90, 255),
                    ("arm " + std::to_string(a + 1)).c_str());
        dl->AddLine(ImVec2(at.x + labelW, y + lane - 1), ImVec2(at.x + inner, y + lane - 1), IM_COL32(215, 215, 220, 255));
      }
      float x = at.x + labelW;
      for (const auto& act : ch.actions) {
        const float cell = (textWidth(size, act.label) + pad) * fit;
        x += cell;
        if (act.arms.empty()) continue;
        const auto [lo, hi] = std::minmax_element(act.arms.begin(), act.arms.end());
        const float bx = x - cell + 1, bw = cell - 2;
        const float by = at.y + static_cast<float>(*lo) * lane + 1, bh = static_cast<float>(*hi - *lo + 1) * lane - 3;
        dl->AddRectFilled(ImVec2(bx, by), ImVec2(bx + bw, by + bh), colours[act.kind], 3 * u);
        std::string label = act.label;  // cut only when the chart is too long for the smallest type
        while (!label.empty() && textWidth(size, label) > bw - u) label.pop_back();
        if (!label.empty())
          dl->AddText(font, size, ImVec2(bx + (bw - textWidth(size, label)) / 2, by + (bh - size) / 2),
                      IM_COL32(255, 255, 255, 255), label.c_str());
      }
      ImGui::Dummy(ImVec2(inner, static_cast<float>(ch.arms) * lane + 6 * u - style().ItemSpacing.y));
    }
    // Legend.
    const char* names[4] = {"acquire", "buffer", "retrieve", "mate"};
    for (int k = 0; k < 4; ++k) {
      if (k) ImGui::SameLine();
      const ImVec2 q = ImGui::GetCursorScreenPos();
      const float side = ImGui::GetFontSize() * 0.8f;
      dl->AddRectFilled(ImVec2(q.x, q.y + (ImGui::GetFontSize() - side) / 2),
                        ImVec2(q.x + side, q.y + (ImGui::GetFontSize() + side) / 2), colours[k], 2 * u);
      ImGui::Dummy(ImVec2(side + 2 * u, ImGui::GetFontSize()));
      ImGui::SameLine();
      ImGui::TextUnformatted(names[k]);
    }
    ImGui::End();
  }

  static const ImGuiStyle& style() { return ImGui::GetStyle(); }

  // Text broken at spaces into lines of at most `width` pixels in the
  // current font, the lines after the first indented; the last of `most`
  // lines ends with an ellipsis when text is left out.
  static std::string wrapEntry(const std::string& text, float width, int most) {
    const std::string indent = "    ";
    std::vector<std::string> lines{""};
    std::size_t at = 0;
    while (at < text.size()) {
      std::size_t end = text.find(' ', at + 1);
      if (end == std::string::npos) end = text.size();
      const std::string word = text.substr(at, end - at);  // with its leading space
      std::string& cur = lines.back();
      if (!cur.empty() && ImGui::CalcTextSize((cur + word).c_str()).x > width) {
        lines.push_back(indent + word.substr(word.front() == ' ' ? 1 : 0));
      } else {
        cur += word;
      }
      at = end;
    }
    if (static_cast<int>(lines.size()) > most) {
      lines.resize(static_cast<std::size_t>(most));
      std::string& last = lines.back();
      while (!last.empty() && ImGui::CalcTextSize((last + " ...").c_str()).x > width) {
        const std::size_t space = last.find_last_of(' ');
        last.resize(space == std::string::npos ? 0 : space);
      }
      while (!last.empty() && (last.back() == ' ' || last.back() == ',')) last.pop_back();
      last += " ...";
    }
    std::string out;
    for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
    return out;
  }

  void sidebar() {
    const float S = static_cast<float>(sidebarWidth() * s), H = static_cast<float>(o.height * s);
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(S, H));
    ImGui::Begin("asmplan view", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings);
    const float wide = ImGui::GetContentRegionAvail().x;
    if (ImGui::CollapsingHeader("Plans", ImGuiTreeNodeFlags_DefaultOpen)) {
      for (std::size_t k = 0; k < c.plans.size(); ++k) {
        // A line each (the panels below keep their places), cut at a word
        // with an ellipsis; the whole text shows under the mouse.
        const std::string text = wrapEntry(c.plans[k], wide, 1);
        ImGui::PushID(static_cast<int>(k));
        if (ImGui::Selectable(text.c_str(), static_cast<int>(k) == c.selectedPlan))
          requests.push_back("plan " + std::to_string(k + 1));
        if (text != c.plans[k] && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.plans[k].c_str());
        ImGui::PopID();
      }
      if (ImGui::Button(playing ? "Pause" : "Play")) {
        if (!playing && now >= c.storyboard.duration) now = 0;
        playing = !playing;
      }
      ImGui::SameLine();
      float t = static_cast<float>(now);
      ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
      if (ImGui::SliderFloat("##time", &t, 0.0f, static_cast<float>(std::max(c.storyboard.duration, 0.0)), "%.1f s")) {
        now = t;
        playing = false;
      }
    }
    if (ImGui::CollapsingHeader("Repair: release a part", ImGuiTreeNodeFlags_DefaultOpen) && p.partCount() > 0) {
      if (release.empty()) release = p.parts[0].name;
      ImGui::SetNextItemWidth(wide * 0.6f);
      if (ImGui::BeginCombo("##part", release.c_str())) {
        for (const Part& part : p.parts)
          if (ImGui::Selectable(part.name.c_str(), part.name == release)) release = part.name;
        ImGui::EndCombo();
      }
      ImGui::SameLine();
      if (ImGui::Button("Release")) requests.push_back("release " + release);
    }
    if (ImGui::CollapsingHeader("Execution error: break a block", ImGuiTreeNodeFlags_DefaultOpen)) {
      const auto blocks = breakableBlocks();
      breakBlock = std::clamp(breakBlock, 0, static_cast<int>(blocks.size()) - 1);
      const std::uint32_t block = blocks[static_cast<std::size_t>(breakBlock)];
      ImGui::SetNextItemWidth(wide);
      if (ImGui::BeginCombo("##block", g.nodeName(block).c_str())) {
        for (std::size_t k = 0; k < blocks.size(); ++k)
          if (ImGui::Selectable(g.nodeName(blocks[k]).c_str(), static_cast<int>(k) == breakBlock)) breakBlock = static_cast<int>(k);
        ImGui::EndCombo();
      }
      const std::uint32_t chosen = blocks[static_cast<std::size_t>(breakBlock)];
      if (piecesFor != chosen) {  // every part on its own, to start with
        std::string all;
        g.nodeParts(chosen).forEach([&](int i) { all += (all.empty() ? "" : ",") + p.parts[static_cast<std::size_t>(i)].name; });
        std::snprintf(pieces.data(), pieces.size(), "%s", all.c_str());
        piecesFor = chosen;
      }
      ImGui::SetNextItemWidth(wide * 0.7f);
      ImGui::InputText("##pieces", pieces.data(), pieces.size());
      ImGui::SameLine();
      if (ImGui::Button("Break")) requests.push_back("break " + g.nodeName(chosen) + " into " + std::string(pieces.data()));
    }
    if (ImGui::CollapsingHeader("Scheduling: arrival order", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::SetNextItemWidth(wide);
      ImGui::InputText("##order", order.data(), order.size());
      if (ImGui::Button("Schedule")) requests.push_back("schedule " + std::string(order.data()));
      ImGui::SameLine();
      if (ImGui::Button("Random order")) requests.push_back("schedule random " + std::to_string(seed++));
    }
    if (ImGui::CollapsingHeader("Why: is a split feasible?", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::SetNextItemWidth(wide * 0.7f);
      ImGui::InputText("##split", split.data(), split.size());
      ImGui::SameLine();
      if (ImGui::Button("Explain")) requests.push_back("explain " + std::string(split.data()));
    }
    ImGui::Separator();
    if (ImGui::Button("Reset view")) resetView();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted("3D: drag to orbit, right-drag to pan, wheel to zoom. Diagram: drag, wheel, click a node.");
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
    // What the last action found, last: the controls above never move.
    ImGui::Separator();
    ImGui::PushTextWrapPos(0.0f);
    for (const auto& l : c.info) ImGui::TextUnformatted(l.c_str());
    ImGui::PopTextWrapPos();
    ImGui::End();
  }

  // The parts between the camera and a part that the running step moves,
  // drawn translucent while it moves: the stick inside the tube, a screw
  // behind a plate. Judged on boxes in the view plane: a still part whose
  // box covers part of a moving one's and reaches nearer the eye.
  void ghostHiders() {
    const Storyboard& sb = c.storyboard;
    if (baseState.size() != transforms.size()) {
      baseState.assign(transforms.size(), nullptr);
      ghosted.assign(transforms.size(), 0);
    }
    PartSet moving, still;
    for (const StoryStep& st : sb.steps)
      if (st.start <= now && now <= st.end && (st.kind == StoryStep::Join || st.kind == StoryStep::Split)) {
        moving |= st.moving;
        still |= g.nodeParts(g.arcParent(st.hyperarc)).minus(st.moving);
      }
    const Eigen::Vector3d d = viewDirection();
    const Eigen::Vector3d right = rightOf(d);
    const Eigen::Vector3d up = right.cross(d).normalized();
    struct Extent {
      double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    };
    auto extentOf = [&](int i) {
      Extent e;
      const Part& part = p.parts[static_cast<std::size_t>(i)];
      if (!part.mesh) return e;
      const Eigen::AlignedBox3d b = part.mesh->bounds();
      const Eigen::Isometry3d m = sb.pose(p, i, now);
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d q = m * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
        const double v[3] = {q.dot(right), q.dot(up), q.dot(d)};
        for (int a = 0; a < 3; ++a) e.lo[a] = std::min(e.lo[a], v[a]), e.hi[a] = std::max(e.hi[a], v[a]);
      }
      return e;
    };
    std::vector<Extent> movingExtents;
    moving.forEach([&](int i) { movingExtents.push_back(extentOf(i)); });
    for (int i = 0; i < p.partCount(); ++i) {
      bool hides = false;
      if (still.test(i)) {
        const Extent e = extentOf(i);
        for (const Extent& m : movingExtents)
          hides = hides || (e.lo[0] < m.hi[0] && m.lo[0] < e.hi[0] && e.lo[1] < m.hi[1] && m.lo[1] < e.hi[1] &&
                            e.lo[2] < m.lo[2] + 0.5 * (m.hi[2] - m.lo[2]));
      }
      osg::MatrixTransform* t = transforms[static_cast<std::size_t>(i)].get();
      if (hides == static_cast<bool>(ghosted[static_cast<std::size_t>(i)])) continue;
      ghosted[static_cast<std::size_t>(i)] = hides;
      if (!hides) {
        t->setStateSet(baseState[static_cast<std::size_t>(i)].get());
        continue;
      }
      baseState[static_cast<std::size_t>(i)] = t->getStateSet();
      t->setStateSet(seeThrough(p.parts[static_cast<std::size_t>(i)].colour, 0.28f).get());
    }
  }

  // A part's state drawn see-through in a colour: blended, in the
  // transparent bin, not hiding what is behind it.
  static osg::ref_ptr<osg::StateSet> seeThrough(const std::array<float, 3>& col, float alpha) {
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

  void resetView() {
    yaw = pitch = 0;
    zoom = dzoom = 1;
    pan.setZero();
    dpan.setZero();
    diagramFollows = true;
  }

  Image render() {
    panelLayer->makeCurrent();
    if (!laidOut) update(ViewerInput{}, 0);
    const Storyboard& sb = c.storyboard;
    for (int i = 0; i < p.partCount(); ++i)
      transforms[static_cast<std::size_t>(i)]->setMatrix(
          toOsg(sb.pose(p, i, now) * p.parts[static_cast<std::size_t>(i)].pose.inverse()));
    if (o.followSteps) ghostHiders();
    placeCamera();
    placeDiagram();
    panelLayer->fit(o.width * s, o.height * s);
    return renderer.render(root.get());
  }
};

Viewer::Viewer(const Product& p, const AndOrGraph& g, const ViewerOptions& o) : impl_(std::make_unique<Impl>(p, g, o)) {
  impl_->setContent({});
}
Viewer::~Viewer() = default;

void Viewer::setContent(ViewerContent c) { impl_->setContent(std::move(c)); }
const ViewerContent& Viewer::content() const { return impl_->c; }
int Viewer::width() const { return impl_->o.width; }
int Viewer::height() const { return impl_->o.height; }
void Viewer::setTime(double t) { impl_->now = std::clamp(t, 0.0, impl_->c.storyboard.duration); }
double Viewer::time() const { return impl_->now; }
void Viewer::setPlaying(bool on) { impl_->playing = on; }
bool Viewer::playing() const { return impl_->playing; }
void Viewer::resetView() { impl_->resetView(); }
void Viewer::update(const ViewerInput& in, double dt) { impl_->update(in, dt); }
Image Viewer::render() { return impl_->render(); }
std::vector<std::string> Viewer::takeRequests() { return std::exchange(impl_->requests, {}); }

}  // namespace asmplan::render
