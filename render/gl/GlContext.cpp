#include "render/gl/GlContext.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>

namespace asmplan::render {

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
};

namespace {

// The settings that change pixels, fixed for every run: one driver
// (llvmpipe), one thread count, and the CPU features llvmpipe may use, so
// that machines with and without AVX draw the same pixels.
void pinDriverSettings() {
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  setenv("LP_NUM_THREADS", "2", 1);
  setenv("LP_NATIVE_VECTOR_WIDTH", "128", 1);
  setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);
}

// GL calls must reach Mesa, not the empty stubs of glvnd's libGL (which
// happens when libGL is linked before libOSMesa).
void checkGlResolvesToMesa() {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&glClear), &info) || !info.dli_fname)
    throw RenderError("cannot tell which library provides glClear");
  const std::string lib = info.dli_fname;
  if (lib.find("OSMesa") == std::string::npos)
    throw RenderError("OpenGL calls resolve to " + lib +
                      ", not to libOSMesa: the renderer was linked with libGL before libOSMesa");
}

}  // namespace

GlContext::GlContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  pinDriverSettings();
  checkGlResolvesToMesa();
  const int attribs[] = {OSMESA_FORMAT,         OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE,        OSMESA_COMPAT_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, 0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw RenderError("OSMesa could not create an OpenGL context (is libosmesa6 installed?)");
  resize(width, height);
  if (!makeCurrent()) throw RenderError("OSMesa could not make its OpenGL context current");
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (!r || !v) throw RenderError("the OpenGL context answers no version: no usable OpenGL");
  renderer_ = std::string(r) + ", OpenGL " + v;
}

GlContext::~GlContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void GlContext::resize(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1.." +
                      std::to_string(kMaxSize));
  width_ = width;
  height_ = height;
  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
}

bool GlContext::makeCurrent() {
  return OSMesaMakeCurrent(impl_->ctx, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_);
}

}  // namespace asmplan::render
