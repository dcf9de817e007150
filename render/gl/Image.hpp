// A plain RGBA image (8 bits a channel, top row first), the currency of the
// renderer's public interface, and PNG reading and writing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace asmplan::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, top row first

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0) {}
  std::uint8_t* at(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* at(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

// Writes a PNG under a temporary name, then renames it. Throws
// InputError(path, "", reason) when it cannot.
void writePng(const Image& image, const std::string& path);

// The PNG encoding in memory.
std::string encodePng(const Image& image);

// Reads a PNG as RGBA. Throws InputError(path, "", reason).
Image readPng(const std::string& path);

// Each output pixel the mean of a factor x factor block (for supersampling).
Image downsample(const Image& image, int factor);
// The same from a GL framebuffer read as it is (RGBA rows bottom up), in
// one pass: rows turned top down, each factor x factor block averaged,
// alpha set opaque. What every offscreen frame goes through. The result
// takes the buffer of `reuse` (an earlier frame no longer needed): a video
// of many frames then writes into the same memory instead of fresh pages.
Image downsampleGlRows(const std::uint8_t* rgba, int width, int height, int factor, Image reuse = {});

}  // namespace asmplan::render
