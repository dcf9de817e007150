// Writes a Picture as SVG 1.1 (images embedded as PNG data), from the same
// layout that the PNG shows.
#pragma once

#include <string>

#include "render/picture/Picture.hpp"

namespace asmplan::render {

std::string pictureSvg(const Picture& picture, const std::string& title);

}  // namespace asmplan::render
