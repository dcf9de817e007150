// An offscreen OpenGL context with its own colour buffer in main memory
// (OSMesa, Mesa's llvmpipe), compatibility profile, as OSG needs. Internal
// to render/. Kept behind this one class so that another offscreen platform
// (EGL surfaceless) can replace OSMesa, which newer Mesa releases dropped.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/gl/RenderError.hpp"

namespace asmplan::render {

class GlContext {
 public:
  // Pins the driver settings that change pixels (see docs/rendering.md)
  // before the first context is made. Throws RenderError.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Resizes the colour buffer (contents undefined).
  void resize(int width, int height);
  bool makeCurrent();
  int width() const { return width_; }
  int height() const { return height_; }
  // The colour buffer, RGBA, bottom row first (GL's order).
  const std::uint8_t* pixels() const { return buffer_.data(); }
  std::string renderer() const { return renderer_; }

  static constexpr int kMaxSize = 16384;  // Mesa's largest viewport

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::string renderer_;
};

}  // namespace asmplan::render
