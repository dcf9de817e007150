// Golden-image comparison (the Skia Gold idea): an exact hash first, then a
// count of the pixels that differ by more than a per-channel threshold in
// R, G or B. On failure the actual, expected and diff images are written
// beside each other for a look. With ASMPLAN_UPDATE_GOLDENS=1 in the
// environment (scripts/update-goldens) the golden is replaced instead.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "render/gl/Image.hpp"

namespace asmplan::test {

struct Tolerance {
  int channel = 2;         // levels a channel may differ by
  double share = 0.0001;   // the share of pixels allowed to differ by more
};

// Compares with tests/golden/<name>.png. A failure names a change of fonts
// since the goldens were drawn (tests/golden/fonts.txt, written with them).
::testing::AssertionResult matchesGolden(const render::Image& actual, const std::string& name, Tolerance t = {});

// The comparison alone: pixels over the threshold, and a diff picture
// (differing pixels red on a faded copy of the expected image).
struct ImageDiff {
  bool sameSize = true;
  std::size_t differing = 0;
  render::Image picture;
};
// The fonts the goldens were drawn with, and what a failure adds when this
// machine's differ ("" when they are the same).
std::string recordedFonts();
std::string fontsNote(const std::string& recorded, const std::string& current);

ImageDiff compareImages(const render::Image& actual, const render::Image& expected, int channel);

}  // namespace asmplan::test
