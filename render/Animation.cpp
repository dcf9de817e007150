#include "render/Animation.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <imgui.h>
#include <backends/imgui_impl_opengl2.h>
#include <osg/Drawable>
#include <osg/GLExtensions>
#include <osg/Geode>
#include <osg/LightModel>
#include <osg/Material>
#include <osg/MatrixTransform>

#include "core/PlanCosts.hpp"
#include "render/Diagram.hpp"
#include "render/OffscreenRenderer.hpp"
#include "render/ProductScene.hpp"

namespace asmplan::render {

namespace {

constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr double kPi = 3.14159265358979323846;

osg::Matrixd toOsg(const Eigen::Isometry3d& m) {
  osg::Matrixd r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(j, i) = m.matrix()(i, j);  // OSG is row-vector: transposed
  return r;
}

// Draws the ImGui frame that `build` describes, inside OSG's draw traversal.
class ImGuiDrawable : public osg::Drawable {
 public:
  explicit ImGuiDrawable(std::function<void()> build) : build_(std::move(build)) {
    setUseDisplayList(false);
    setSupportsDisplayList(false);
    setCullingActive(false);
  }
  ImGuiDrawable(const ImGuiDrawable& o, const osg::CopyOp& op) : osg::Drawable(o, op), build_(o.build_) {}
  ImGuiDrawable() = default;
  META_Object(asmplan, ImGuiDrawable)

  void drawImplementation(osg::RenderInfo& info) const override {
    osg::State* state = info.getState();
    state->setActiveTextureUnit(0);  // OSG leaves another unit active; the OpenGL2 backend needs 0
    state->setClientActiveTextureUnit(0);
    state->disableAllVertexArrays();
    state->unbindVertexBufferObject();  // client-side arrays must not read from OSG's buffers
    state->unbindElementBufferObject();
    if (osg::GLExtensions* ext = state->get<osg::GLExtensions>()) {
      if (ext->isGlslSupported) ext->glUseProgram(0);
      if (ext->isVBOSupported) {
        ext->glBindBuffer(GL_ARRAY_BUFFER_ARB, 0);
        ext->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER_ARB, 0);
      }
      if (ext->isVAOSupported) ext->glBindVertexArray(0);
      // OSG's record of the active units can differ from GL's: set them in GL.
      if (ext->glActiveTexture) ext->glActiveTexture(GL_TEXTURE0);
      if (ext->glClientActiveTexture) ext->glClientActiveTexture(GL_TEXTURE0);
    }
    if (!initialised_) {
      ImGui_ImplOpenGL2_Init();
      initialised_ = true;
    }
    ImGui_ImplOpenGL2_NewFrame();
    ImGui::NewFrame();
    build_();
    ImGui::Render();
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
    state->dirtyAllModes();
    state->dirtyAllAttributes();
    state->dirtyAllVertexArrays();
  }
  bool initialised() const { return initialised_; }

 private:
  std::function<void()> build_;
  mutable bool initialised_ = false;
};

}  // namespace

struct AnimationRenderer::Impl {
  const Product& p;
  const AndOrGraph& g;
  const Storyboard& sb;
  AnimationOptions o;     // the 3D view
  AnimationOptions full;  // the whole frame
  ProductScene scene;
  std::map<int, Image> diagrams;  // split layout: per running step (-1: none)
  std::vector<long long> weight;  // per step: its hyperarc's weight (disassembly weights for splits)

  // The 3D view's share of the frame.
  static AnimationOptions view3d(AnimationOptions a) {
    if (a.split) a.width = std::max(64, a.width - diagramWidth(a));
    return a;
  }
  static int diagramWidth(const AnimationOptions& a) { return a.split ? a.width * 9 / 20 : 0; }

  const Image& diagram(int step) {
    auto it = diagrams.find(step);
    if (it != diagrams.end()) return it->second;
    DiagramOptions d;
    d.width = diagramWidth(full);
    d.height = full.height;
    d.title = p.name + ": AND/OR graph";
    DiagramHighlight plan{"the plan", {{}}, {}}, now{"now", {{}}, {}};
    for (std::size_t k = 0; k < sb.steps.size(); ++k) {
      const StoryStep& st = sb.steps[k];
      if (st.kind != StoryStep::Join && st.kind != StoryStep::Split) continue;
      plan.trees[0].push_back(st.hyperarc);
      if (static_cast<int>(k) == step) now.trees[0].push_back(st.hyperarc);
    }
    plan.marked = full.markedNodes;
    d.highlights.push_back(plan);
    if (!now.trees[0].empty()) d.highlights.push_back(now);
    return diagrams.emplace(step, renderDiagramImage(p, g, d)).first->second;
  }
  OffscreenRenderer renderer;
  osg::ref_ptr<osg::Group> root;
  std::vector<osg::ref_ptr<osg::MatrixTransform>> transforms;
  ImGuiContext* imgui = nullptr;
  osg::ref_ptr<ImGuiDrawable> overlay;
  double now = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 1;
  int s = 1;  // supersampling

  Impl(const Product& prod, const AndOrGraph& graph, const Storyboard& story, const AnimationOptions& opts)
      : p(prod), g(graph), sb(story), o(view3d(opts)), full(opts), scene(prod),
        renderer(o.width, o.height, std::clamp(opts.antialias, 1, 4)), s(std::clamp(opts.antialias, 1, 4)) {
    const ArcCosts dis = hyperarcCosts(g, p, CostKind::Disassembly);
    for (const auto& st : sb.steps)
      weight.push_back(st.kind == StoryStep::Join ? g.arcWeight(st.hyperarc)
                       : st.kind == StoryStep::Split ? static_cast<long long>(dis[st.hyperarc])
                                                     : 0);
    root = new osg::Group;
    auto world = osg::ref_ptr<osg::Group>(new osg::Group);
    auto model = osg::ref_ptr<osg::LightModel>(new osg::LightModel);
    model->setAmbientIntensity(osg::Vec4(0.35f, 0.35f, 0.38f, 1.0f));
    model->setTwoSided(true);
    world->getOrCreateStateSet()->setAttributeAndModes(model.get());
    for (int i = 0; i < p.partCount(); ++i) {
      auto t = osg::ref_ptr<osg::MatrixTransform>(new osg::MatrixTransform);
      t->addChild(scene.part(i));
      auto paint = [&](const std::array<float, 3>& c, float glow) {
        auto m = osg::ref_ptr<osg::Material>(new osg::Material);
        m->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(c[0], c[1], c[2], 1.0f));
        m->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(c[0] * 0.4f, c[1] * 0.4f, c[2] * 0.4f, 1.0f));
        m->setEmission(osg::Material::FRONT_AND_BACK, osg::Vec4(c[0] * glow, c[1] * glow, c[2] * glow, 1.0f));
        t->getOrCreateStateSet()->setAttributeAndModes(m.get(), osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
      };
      if (sb.highlighted.test(i)) paint({1.0f, 0.55f, 0.1f}, 0.35f);  // the released part glows
      for (const auto& [parts, colour] : o.tints)
        if (parts.test(i)) paint(colour, 0.2f);
      if (o.shown.any() && !o.shown.test(i)) t->setNodeMask(0);
      transforms.push_back(t);
      world->addChild(t.get());
    }
    root->addChild(world.get());
    frameAll();
    if (o.overlay) addOverlay();
  }

  ~Impl() {
    if (imgui) {
      ImGui::SetCurrentContext(imgui);
      if (overlay && overlay->initialised() && renderer.makeCurrent()) ImGui_ImplOpenGL2_Shutdown();
      ImGui::DestroyContext(imgui);
    }
  }

  // Every corner of every part at sampled moments: the camera keeps them
  // all in view, so nothing leaves the frame.
  std::vector<Eigen::Vector3d> reach;

  void frameAll() {
    const int samples = 120;
    Eigen::AlignedBox3d box;
    for (int k = 0; k <= samples; ++k) {
      const double t = sb.duration * k / samples;
      for (int i = 0; i < p.partCount(); ++i) {
        const Part& part = p.parts[static_cast<std::size_t>(i)];
        if (!part.mesh || (o.shown.any() && !o.shown.test(i))) continue;
        const Eigen::AlignedBox3d b = part.mesh->bounds();
        const Eigen::Isometry3d m = sb.pose(p, i, t);
        for (int c = 0; c < 8; ++c) {
          reach.push_back(m * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
          box.extend(reach.back());
        }
      }
    }
    if (box.isEmpty()) box.extend(Eigen::Vector3d::Zero()), box.extend(Eigen::Vector3d::Ones());
    centre = box.center();
    radius = std::max(box.diagonal().norm() / 2, 1e-6);
  }

  // Orthographic, fitted to what moves; with an orbit, to the sphere around it.
  void placeCamera(double t) {
    Eigen::Vector3d d = ProductScene::viewDirection();
    if (o.orbit) d = Eigen::AngleAxisd(2 * kPi * t / 24.0, Eigen::Vector3d::UnitZ()) * d;
    const Eigen::Vector3d right = d.cross(Eigen::Vector3d::UnitZ()).normalized(), up = right.cross(d).normalized();
    double lo[2] = {-radius, -radius}, hi[2] = {radius, radius};
    Eigen::Vector3d mid = centre;
    if (!o.orbit) {
      lo[0] = lo[1] = 1e300;
      hi[0] = hi[1] = -1e300;
      for (const auto& q : reach) {
        const double x = (q - centre).dot(right), y = (q - centre).dot(up);
        lo[0] = std::min(lo[0], x), hi[0] = std::max(hi[0], x), lo[1] = std::min(lo[1], y), hi[1] = std::max(hi[1], y);
      }
      if (reach.empty()) lo[0] = lo[1] = -1, hi[0] = hi[1] = 1;
      mid = centre + right * (lo[0] + hi[0]) / 2 + up * (lo[1] + hi[1]) / 2;
    }
    const double aspect = static_cast<double>(o.width) / o.height;
    // The caption and the timeline take the bottom of the frame, the title its top.
    // (A text line takes about 3% of the height, with the panel's padding.)
    const double top =
        o.overlay ? 0.12 + (o.panel.empty() ? 0.0 : 0.03 + 0.03 * static_cast<double>(o.panel.size() + 1)) : 0.04;
    const double bottom = o.overlay ? 0.2 : 0.04, usable = std::max(1 - top - bottom, 0.25);
    double halfW = std::max((hi[0] - lo[0]) / 2, 1e-6) / 0.96, halfH = std::max((hi[1] - lo[1]) / 2, 1e-6) / usable;
    if (halfW / halfH < aspect) halfW = halfH * aspect;
    else halfH = halfW / aspect;
    // Shift the view so that the drawing sits between the title and the caption.
    const double shift = (bottom - top) * halfH;
    const Eigen::Vector3d look = mid - up * shift;
    const Eigen::Vector3d eye = look - d * radius * 4;
    osg::Camera* cam = renderer.camera();
    cam->setViewMatrixAsLookAt(osg::Vec3d(eye.x(), eye.y(), eye.z()), osg::Vec3d(look.x(), look.y(), look.z()),
                               osg::Vec3d(up.x(), up.y(), up.z()));
    cam->setProjectionMatrixAsOrtho(-halfW, halfW, -halfH, halfH, radius * 1.0, radius * 7.0);
    cam->setClearColor(osg::Vec4(0.93f, 0.94f, 0.96f, 1.0f));
  }

  std::string caption(double t) const {
    const int k = sb.stepAt(t);
    if (k < 0) return t < (sb.steps.empty() ? 0 : sb.steps.front().start) ? "ready" : "done";
    const StoryStep& st = sb.steps[static_cast<std::size_t>(k)];
    int index = 0, total = 0;
    for (std::size_t j = 0; j < sb.steps.size(); ++j) {
      if (sb.steps[j].kind == StoryStep::FallApart) continue;
      ++total;
      if (static_cast<int>(j) <= k) ++index;
    }
    if (st.kind == StoryStep::FallApart) return "execution error: the product falls apart";
    if (st.kind == StoryStep::Lift) return "step " + std::to_string(index) + " of " + std::to_string(total) + ": take out " + p.partSetName(st.moving);
    const std::string op = g.operationNames[static_cast<std::size_t>(g.arcOperation(st.hyperarc))];
    const PartSet fixed = g.nodeParts(g.arcParent(st.hyperarc)).minus(st.moving);
    const std::string verb = st.kind == StoryStep::Join
                                 ? op + " " + p.partSetName(st.moving) + " into " + p.partSetName(fixed)
                                 : "undo " + op + ": take " + p.partSetName(st.moving) + " off " + p.partSetName(fixed);
    return "step " + std::to_string(index) + " of " + std::to_string(total) + ": " + verb + "  (weight " +
           std::to_string(weight[static_cast<std::size_t>(k)]) + ")";
  }

  long long costSoFar(double t) const {
    long long c = 0;
    for (std::size_t k = 0; k < sb.steps.size(); ++k)
      if (sb.steps[k].start <= t) c += weight[k];
    return c;
  }

  void addOverlay() {
    IMGUI_CHECKVERSION();
    imgui = ImGui::CreateContext();
    ImGui::SetCurrentContext(imgui);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    // The text follows the frame height: 17 px at 720 lines.
    const float px = std::clamp(static_cast<float>(o.height) / 42.0f, 11.0f, 30.0f);
    io.Fonts->AddFontFromFileTTF(kFont, px * static_cast<float>(s));
    io.DisplaySize = ImVec2(static_cast<float>(o.width * s), static_cast<float>(o.height * s));
    io.DeltaTime = static_cast<float>(1.0 / o.fps);
    io.MousePos = ImVec2(-1e6f, -1e6f);
    ImGui::StyleColorsLight();
    ImGui::GetStyle().WindowRounding = 6.0f;
    ImGui::GetStyle().ScaleAllSizes(static_cast<float>(s) * px / 17.0f);
    auto hud = osg::ref_ptr<osg::Camera>(new osg::Camera);
    hud->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    hud->setRenderOrder(osg::Camera::POST_RENDER);
    hud->setClearMask(0);
    hud->setAllowEventFocus(false);
    hud->setProjectionMatrixAsOrtho2D(0, o.width * s, 0, o.height * s);
    hud->setViewMatrix(osg::Matrixd::identity());
    auto geode = osg::ref_ptr<osg::Geode>(new osg::Geode);
    overlay = new ImGuiDrawable([this] { panels(); });
    overlay->setInitialBound(osg::BoundingBox(0, 0, -1, static_cast<float>(o.width * s), static_cast<float>(o.height * s), 1));
    geode->addDrawable(overlay.get());
    geode->getOrCreateStateSet()->setRenderBinDetails(1000, "RenderBin");
    hud->addChild(geode.get());
    root->addChild(hud.get());
  }

  void panels() {
    const float W = static_cast<float>(o.width * s), H = static_cast<float>(o.height * s),
                u = static_cast<float>(s) * std::clamp(static_cast<float>(o.height) / 720.0f, 0.6f, 1.6f);
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings;
    // Fixed sizes: an auto-resized window would lag one frame behind its text.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float lines2 = 2 * ImGui::GetTextLineHeightWithSpacing() + 2 * style.WindowPadding.y;
    const float titleW = std::max(ImGui::CalcTextSize(p.name.c_str()).x, ImGui::CalcTextSize(o.title.c_str()).x) +
                         2 * style.WindowPadding.x + 2 * u;
    ImGui::SetNextWindowPos(ImVec2(16 * u, 14 * u));
    ImGui::SetNextWindowSize(ImVec2(titleW, lines2));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("title", nullptr, flags);
    ImGui::TextUnformatted(p.name.c_str());
    if (!o.title.empty()) ImGui::TextDisabled("%s", o.title.c_str());
    ImGui::End();
    // Caption above the timeline.
    ImGui::SetNextWindowPos(ImVec2(16 * u, H - 38 * u - lines2));
    ImGui::SetNextWindowSize(ImVec2(W - 32 * u, lines2));
    ImGui::SetNextWindowBgAlpha(0.9f);
    ImGui::Begin("caption", nullptr, flags);
    ImGui::TextUnformatted(caption(now).c_str());
    ImGui::TextDisabled("cost so far %lld   t = %.1f s of %.1f s", costSoFar(now), now, sb.duration);
    ImGui::End();
    if (!o.panel.empty()) {  // the viewer's panel, under the title
      float wide = ImGui::CalcTextSize(o.panelTitle.c_str()).x;
      for (const auto& l : o.panel) wide = std::max(wide, ImGui::CalcTextSize(l.c_str()).x);
      const float w = std::min(wide + 2 * style.WindowPadding.x + 4 * u, W - 32 * u);
      const float h = static_cast<float>(o.panel.size() + 1) * ImGui::GetTextLineHeightWithSpacing() +
                      2 * style.WindowPadding.y + style.ItemSpacing.y;
      ImGui::SetNextWindowPos(ImVec2(16 * u, 14 * u + lines2 + 8 * u));
      ImGui::SetNextWindowSize(ImVec2(w, h));
      ImGui::SetNextWindowBgAlpha(0.9f);
      ImGui::Begin("panel", nullptr, flags);
      ImGui::TextUnformatted(o.panelTitle.c_str());
      ImGui::Separator();
      for (const auto& l : o.panel) ImGui::TextUnformatted(l.c_str());
      ImGui::End();
    }
    // Timeline: one bar per step on its time span, the playhead over it.
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const float x0 = 16 * u, x1 = W - 16 * u, y0 = H - 30 * u, y1 = H - 14 * u;
    dl->AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y1), IM_COL32(255, 255, 255, 220), 4 * u);
    const double T = std::max(sb.duration, 1e-9);
    int lane = 0;
    for (const auto& st : sb.steps) {
      const float a = x0 + static_cast<float>((x1 - x0) * st.start / T), b = x0 + static_cast<float>((x1 - x0) * st.end / T);
      const bool on = now >= st.start && now < st.end, done = now >= st.end;
      const ImU32 c = on ? IM_COL32(230, 120, 0, 255) : done ? IM_COL32(120, 160, 210, 255) : IM_COL32(190, 195, 205, 255);
      const float ya = y0 + 3 * u + static_cast<float>(lane % 2) * 5 * u;
      dl->AddRectFilled(ImVec2(a, ya), ImVec2(std::max(b, a + 2 * u), ya + 5 * u), c, 2 * u);
      ++lane;
    }
    const float px = x0 + static_cast<float>((x1 - x0) * now / T);
    dl->AddLine(ImVec2(px, y0 - 3 * u), ImVec2(px, y1 + 3 * u), IM_COL32(40, 40, 40, 255), 2 * u);
  }

  Image draw(double t) {
    now = t;
    for (int i = 0; i < p.partCount(); ++i)
      transforms[static_cast<std::size_t>(i)]->setMatrix(
          toOsg(sb.pose(p, i, t) * p.parts[static_cast<std::size_t>(i)].pose.inverse()));
    placeCamera(t);
    if (imgui) ImGui::SetCurrentContext(imgui);
    Image view = renderer.render(root.get());
    if (!full.split) return view;
    // The diagram to the right of the 3D view.
    const Image& d = diagram(sb.stepAt(t));
    Image out(full.width, full.height);
    std::fill(out.rgba.begin(), out.rgba.end(), 255);
    for (int y = 0; y < full.height; ++y) {
      if (y < view.height) std::copy(view.at(0, y), view.at(0, y) + 4 * view.width, out.at(0, y));
      if (y < d.height)
        std::copy(d.at(0, y), d.at(0, y) + 4 * std::min(d.width, full.width - view.width), out.at(view.width, y));
    }
    return out;
  }
};

AnimationRenderer::AnimationRenderer(const Product& p, const AndOrGraph& g, const Storyboard& sb,
                                     const AnimationOptions& o)
    : impl_(std::make_unique<Impl>(p, g, sb, o)) {}
AnimationRenderer::~AnimationRenderer() = default;

int AnimationRenderer::frameCount() const {
  return std::max(1, static_cast<int>(std::floor(impl_->sb.duration * impl_->o.fps)) + 1);
}
double AnimationRenderer::timeOf(int frame) const { return frame / impl_->o.fps; }
Image AnimationRenderer::frame(double t) { return impl_->draw(t); }

}  // namespace asmplan::render
