// Writes an animation to disk: an MP4, an animated GIF, or a folder of PNG
// frames. Everything goes to a temporary name beside the target and is
// renamed at the end, so an interrupted export leaves nothing half-written.
#pragma once

#include <functional>
#include <string>

#include "render/video/Animation.hpp"

namespace asmplan::render {

enum class AnimationOutput { Mp4, Gif, Frames };

struct ExportResult {
  int frames = 0;
  std::string codec;  // "libx264", "gif" or "png"
};

// progress(done, total) after each frame. Throws RenderError; an existing
// non-empty folder is never replaced.
ExportResult exportAnimation(AnimationRenderer& animation, const std::string& out, AnimationOutput kind,
                             const std::function<void(int, int)>& progress = {});

}  // namespace asmplan::render
