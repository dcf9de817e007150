// Pictures of subassemblies in their assembled pose, all seen from one view
// direction, as the classic AND/OR figures show them: square images for the
// diagram's cards.
#pragma once

#include <memory>

#include "core/model/PartSet.hpp"
#include "core/model/Product.hpp"
#include "render/gl/Image.hpp"

namespace asmplan::render {

class ThumbnailRenderer {
 public:
  // size: the side of the square image in pixels. Throws RenderError when
  // the machine cannot render offscreen.
  ThumbnailRenderer(const Product& p, int size);
  ~ThumbnailRenderer();

  // The parts of s on `background` (RGB): at one scale for every set, that
  // of the whole product filling the image, or with `fit` each set filling it.
  Image render(const PartSet& s, const std::array<std::uint8_t, 3>& background = {255, 255, 255}, bool fit = false);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asmplan::render
