#include "render/viewer/PanelLayer.hpp"

#include <algorithm>

#include <imgui.h>
#include <backends/imgui_impl_opengl2.h>
#include <osg/Drawable>
#include <osg/GLExtensions>
#include <osg/Geode>

#include "render/gl/RenderError.hpp"
#include "render/picture/Fonts.hpp"
#include "render/viewer/Viewer.hpp"

namespace asmplan::render {

namespace {

// Draws the ImGui frame last laid out in `context`, inside OSG's draw
// traversal (so that it lands in the read-back).
class ImGuiDrawable : public osg::Drawable {
 public:
  explicit ImGuiDrawable(ImGuiContext* context) : context_(context) {
    setUseDisplayList(false);
    setSupportsDisplayList(false);
    setCullingActive(false);
  }
  ImGuiDrawable(const ImGuiDrawable& o, const osg::CopyOp& op) : osg::Drawable(o, op), context_(o.context_) {}
  ImGuiDrawable() = default;
  META_Object(asmplan, ImGuiDrawable)

  void drawImplementation(osg::RenderInfo& info) const override {
    ImGui::SetCurrentContext(context_);
    ImDrawData* data = ImGui::GetDrawData();
    if (!data) return;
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
    ImGui_ImplOpenGL2_RenderDrawData(data);
    state->dirtyAllModes();
    state->dirtyAllAttributes();
    state->dirtyAllVertexArrays();
  }

 private:
  ImGuiContext* context_ = nullptr;
};

ImGuiKey_ imguiKey(ViewerKey k) {
  switch (k) {
    case ViewerKey::Tab: return ImGuiKey_Tab;
    case ViewerKey::Left: return ImGuiKey_LeftArrow;
    case ViewerKey::Right: return ImGuiKey_RightArrow;
    case ViewerKey::Up: return ImGuiKey_UpArrow;
    case ViewerKey::Down: return ImGuiKey_DownArrow;
    case ViewerKey::Home: return ImGuiKey_Home;
    case ViewerKey::End: return ImGuiKey_End;
    case ViewerKey::Delete: return ImGuiKey_Delete;
    case ViewerKey::Backspace: return ImGuiKey_Backspace;
    case ViewerKey::Enter: return ImGuiKey_Enter;
    case ViewerKey::Escape: return ImGuiKey_Escape;
    case ViewerKey::Count: break;
  }
  return ImGuiKey_Escape;
}

}  // namespace

PanelLayer::PanelLayer(OffscreenRenderer& renderer, int height, int supersampling) : renderer_(renderer) {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.ConfigInputTextCursorBlink = false;  // frames depend on the input alone
  for (int k = 0; k < static_cast<int>(ViewerKey::Count); ++k) io.KeyMap[imguiKey(static_cast<ViewerKey>(k))] = k;
  // The text follows the frame height: 17 px at 720 lines.
  const float px = std::clamp(static_cast<float>(height) / 42.0f, 11.0f, 30.0f);
  const auto s = static_cast<float>(supersampling);
  io.Fonts->AddFontFromFileTTF(fontPath(FontFace::Regular).c_str(), px * s);
  io.MousePos = ImVec2(-1e6f, -1e6f);
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 6.0f;
  style.FrameRounding = 3.0f;
  style.ScaleAllSizes(s * px / 17.0f);
  camera_ = new osg::Camera;
  camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera_->setRenderOrder(osg::Camera::POST_RENDER, 2);
  camera_->setClearMask(0);
  camera_->setAllowEventFocus(false);
  camera_->setViewMatrix(osg::Matrixd::identity());
  auto geode = osg::ref_ptr<osg::Geode>(new osg::Geode);
  auto drawable = osg::ref_ptr<ImGuiDrawable>(new ImGuiDrawable(context_));
  drawable->setInitialBound(osg::BoundingBox(0, 0, -1, 1e5f, 1e5f, 1));
  geode->addDrawable(drawable.get());
  geode->getOrCreateStateSet()->setRenderBinDetails(1000, "RenderBin");
  camera_->addChild(geode.get());
  // The font texture now, so that the first frame's text has it.
  if (!renderer_.makeCurrent()) {
    ImGui::DestroyContext(context_);
    throw RenderError("cannot make the GL context current for the panels");
  }
  ImGui_ImplOpenGL2_Init();
  ImGui_ImplOpenGL2_CreateDeviceObjects();
}

PanelLayer::~PanelLayer() {
  ImGui::SetCurrentContext(context_);
  if (renderer_.makeCurrent()) ImGui_ImplOpenGL2_Shutdown();
  ImGui::DestroyContext(context_);
}

void PanelLayer::makeCurrent() const { ImGui::SetCurrentContext(context_); }

void PanelLayer::fit(int width, int height) {
  camera_->setProjectionMatrixAsOrtho2D(0, width, 0, height);
  camera_->setViewport(0, 0, width, height);
}

}  // namespace asmplan::render
