// Encodes frames into a video file with FFmpeg's libraries: MP4 (H.264 by
// libx264, yuv420p; the built-in MPEG-4 encoder when libx264 is missing) or
// an animated GIF with one palette for the whole clip and ordered dithering
// (steady from frame to frame). The encoder's thread count is pinned, so the
// bytes repeat from run to run. Writes exactly the path given: callers write
// to a temporary name and rename.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/gl/Image.hpp"

namespace asmplan::render {

enum class VideoFormat { Mp4, Gif };

// A 256-colour palette fitted to sample frames (median cut).
std::vector<std::array<std::uint8_t, 3>> fitPalette(const std::vector<Image>& samples, int colours = 256);

class VideoWriter {
 public:
  // MP4 needs even sizes. `palette` is used for GIF (fitPalette of sample
  // frames). Throws RenderError.
  VideoWriter(const std::string& path, VideoFormat format, int width, int height, double fps,
              std::vector<std::array<std::uint8_t, 3>> palette = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void add(const Image& frame);
  // Flushes the encoder and writes the trailer.
  void finish();
  std::string codecName() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asmplan::render
