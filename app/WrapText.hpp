// Words into lines of a given width, for the panels and captions that
// show a long message (why a product has no plan) on a picture.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace asmplan::app {

// Lines of at most `width` characters; a longer word stands alone.
std::vector<std::string> wrapText(const std::string& text, std::size_t width);

}  // namespace asmplan::app
