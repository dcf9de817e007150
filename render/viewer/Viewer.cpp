#include "render/viewer/Viewer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <imgui.h>
#include <osg/Group>

#include "render/gl/OffscreenRenderer.hpp"
#include "render/picture/Style.hpp"
#include "render/viewer/DiagramView.hpp"
#include "render/viewer/PanelLayer.hpp"
#include "render/viewer/ProductView.hpp"
#include "render/viewer/ViewerLayout.hpp"
#include "render/viewer/ViewerPanels.hpp"

namespace asmplan::render {

namespace {

ViewerLayout layoutOf(const ViewerOptions& o) {
  ViewerLayout l;
  l.width = o.width;
  l.height = o.height;
  l.s = std::clamp(o.antialias, 1, 4);
  l.sidebar = o.sidebar;
  l.split = o.split;
  return l;
}

}  // namespace

// The viewer's jobs, each in a part of its own: the 3D view (ProductView),
// the diagram (DiagramView), the panels (ViewerPanels) and their GL layer
// (PanelLayer). Here: the content and the playhead they share, and the
// input, turned into drags, zooms, keys for them and requests.
struct Viewer::Impl {
  using Region = ViewerLayout::Region;

  const Product& p;
  const AndOrGraph& g;
  ViewerOptions o;
  ViewerLayout layout;
  ViewerContent c;
  Playhead play;

  OffscreenRenderer renderer;
  ProductView view3d;
  DiagramView diagram;
  ViewerPanels panels;
  osg::ref_ptr<osg::Group> root;
  std::unique_ptr<PanelLayer> panelLayer;  // after the renderer: destroyed before it
  bool laidOut = false;

  // Mouse and keys between frames.
  std::array<bool, 3> held{};
  std::array<bool, static_cast<std::size_t>(ViewerKey::Count)> keysBefore{};
  Region dragRegion = Region::None;
  int dragButton = -1;
  double pressX = 0, pressY = 0, lastX = 0, lastY = 0;
  bool dragMoved = false;
  std::vector<std::string> requests;

  Impl(const Product& prod, const AndOrGraph& graph, const ViewerOptions& opts)
      : p(prod), g(graph), o(opts), layout(layoutOf(opts)), renderer(opts.width, opts.height, layout.s),
        view3d(prod, graph, o, layout), diagram(prod, graph, layout), panels(prod, graph, o, layout) {
    root = new osg::Group;
    if (diagram.textureCamera()) root->addChild(diagram.textureCamera());
    root->addChild(view3d.camera());
    root->addChild(diagram.camera());
    panelLayer = std::make_unique<PanelLayer>(renderer, o.height, layout.s);
    root->addChild(panelLayer->camera());
    const auto& bg = style::kFrameBackground;
    renderer.camera()->setClearColor(osg::Vec4(bg[0], bg[1], bg[2], 1.0f));
  }

  void setContent(ViewerContent content) {
    c = std::move(content);
    // No storyboard: the product at rest, assembled.
    if (c.storyboard.chains.size() != static_cast<std::size_t>(p.partCount()))
      c.storyboard.chains.assign(static_cast<std::size_t>(p.partCount()), {});
    view3d.show(c);
    play = {};
    diagram.show();  // repainted at the next frame, laid out for what is shown
    panels.show(c);
  }

  bool buttonsHeld() const { return held[0] || held[1] || held[2]; }

  // ---- input ------------------------------------------------------------

  void mouse(const ViewerInput& in, bool panelsWantMouse) {
    const double x = in.mouseX, y = in.mouseY;
    for (int b = 0; b < 3; ++b) {
      const bool down = in.buttons[static_cast<std::size_t>(b)], was = held[static_cast<std::size_t>(b)];
      if (down && !was && dragButton < 0) {
        const Region r = layout.regionAt(x, y);
        dragRegion = panelsWantMouse || r == Region::Sidebar ? Region::None : r;
        dragButton = b;
        pressX = lastX = x, pressY = lastY = y;
        dragMoved = false;
      } else if (!down && was && b == dragButton) {
        if (dragRegion == Region::Diagram && !dragMoved && b == 0) {
          diagram.draw(c, play.now, buttonsHeld());  // the cards as they are drawn now
          const long long n = diagram.nodeAt(x, y);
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
        if (dragButton == 0 && !in.shift) view3d.turn(dx, dy);
        else view3d.pan(dx, dy);  // right, middle or shift: pan, the product following the mouse
      } else if (dragRegion == Region::Diagram) {
        diagram.drag(dx, dy);
      }
      lastX = x, lastY = y;
    }
    if (in.wheel != 0 && !panelsWantMouse) {
      const double factor = std::pow(1.2, in.wheel);
      const Region r = layout.regionAt(x, y);
      if (r == Region::View3d) view3d.zoomBy(factor);
      if (r == Region::Diagram) diagram.zoomAt(x, y, factor);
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
        if (next && st.start > play.now + 1e-6) target = std::min(target, st.start);
        if (!next && st.start < play.now - 1e-6) target = std::max(target, st.start);
      }
      play = {target, false};
    }
    for (char ch : in.text) {
      if (ch == 'q') requests.push_back("quit");
      if (ch == ' ') {
        if (!play.playing && play.now >= sb.duration) play.now = 0;
        play.playing = !play.playing;
      }
      if (ch == 'f') view3d.reset();
      if (ch == 'r') resetView(), play = {};
    }
  }

  void update(const ViewerInput& in, double dt) {
    const int s = layout.s;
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
    if (play.playing) {
      play.now += dt;
      if (play.now >= c.storyboard.duration) play = {c.storyboard.duration, false};
    }
    ImGui::NewFrame();
    if (o.overlay && panels.lay(c, play, requests)) resetView();
    ImGui::Render();
    laidOut = true;
  }

  void resetView() {
    view3d.reset();
    diagram.reset();
  }

  Image render(Image reuse) {
    panelLayer->makeCurrent();
    if (!laidOut) update(ViewerInput{}, 0);
    view3d.draw(c.storyboard, play.now, panels.topShare(c), panels.bottomShare(c));
    diagram.draw(c, play.now, buttonsHeld());
    panelLayer->fit(o.width * layout.s, o.height * layout.s);
    return renderer.render(root.get(), std::move(reuse));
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
void Viewer::setTime(double t) { impl_->play.now = std::clamp(t, 0.0, impl_->c.storyboard.duration); }
double Viewer::time() const { return impl_->play.now; }
void Viewer::setPlaying(bool on) { impl_->play.playing = on; }
bool Viewer::playing() const { return impl_->play.playing; }
void Viewer::resetView() { impl_->resetView(); }
void Viewer::update(const ViewerInput& in, double dt) { impl_->update(in, dt); }
Image Viewer::render(Image reuse) { return impl_->render(std::move(reuse)); }
std::vector<std::string> Viewer::takeRequests() { return std::exchange(impl_->requests, {}); }

}  // namespace asmplan::render
