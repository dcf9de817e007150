#include "tests/support/GoldenImage.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "render/picture/Fonts.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan::test {

namespace {

std::filesystem::path fontsRecord() { return sourceRoot() / "tests" / "golden" / "fonts.txt"; }

}  // namespace

std::string recordedFonts() {
  std::ifstream in(fontsRecord());
  std::string line;
  std::getline(in, line);
  return line;
}

std::string fontsNote(const std::string& recorded, const std::string& current) {
  if (recorded == current) return "";
  return "; the goldens were drawn with the fonts \"" + recorded + "\" (tests/golden/fonts.txt), this machine has \"" +
         current + "\": text is placed by the font's metrics, so a different font version moves it";
}

ImageDiff compareImages(const render::Image& a, const render::Image& e, int channel) {
  ImageDiff d;
  if (a.width != e.width || a.height != e.height) {
    d.sameSize = false;
    return d;
  }
  d.picture = render::Image(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto* p = a.at(x, y);
      const auto* q = e.at(x, y);
      bool over = false;
      for (int c = 0; c < 3; ++c) over = over || std::abs(int(p[c]) - int(q[c])) > channel;
      auto* o = d.picture.at(x, y);
      if (over) {
        ++d.differing;
        o[0] = 255, o[1] = 0, o[2] = 0;
      } else {
        for (int c = 0; c < 3; ++c) o[c] = static_cast<std::uint8_t>(191 + q[c] / 4);
      }
      o[3] = 255;
    }
  return d;
}

::testing::AssertionResult matchesGolden(const render::Image& actual, const std::string& name, Tolerance t) {
  const std::filesystem::path golden = sourceRoot() / "tests" / "golden" / (name + ".png");
  const char* update = std::getenv("ASMPLAN_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    render::writePng(actual, golden.string());
    std::ofstream(fontsRecord()) << render::fontsDescription() << "\n";
    return ::testing::AssertionSuccess() << "updated " << golden;
  }
  if (!std::filesystem::exists(golden))
    return ::testing::AssertionFailure() << "no golden " << golden << " (scripts/update-goldens writes it)";
  const render::Image expected = render::readPng(golden.string());
  if (actual.rgba == expected.rgba) return ::testing::AssertionSuccess();
  const ImageDiff d = compareImages(actual, expected, t.channel);
  const std::size_t allowed =
      static_cast<std::size_t>(t.share * static_cast<double>(expected.width) * static_cast<double>(expected.height));
  if (d.sameSize && d.differing <= allowed) return ::testing::AssertionSuccess();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "asmplan-golden-failures";
  std::filesystem::create_directories(dir);
  render::writePng(actual, (dir / (name + ".actual.png")).string());
  render::writePng(expected, (dir / (name + ".expected.png")).string());
  if (d.sameSize) render::writePng(d.picture, (dir / (name + ".diff.png")).string());
  auto f = ::testing::AssertionFailure();
  if (!d.sameSize)
    f << name << ": size " << actual.width << "x" << actual.height << ", golden " << expected.width << "x"
      << expected.height;
  else
    f << name << ": " << d.differing << " pixels differ by more than " << t.channel << " levels (allowed " << allowed
      << ")";
  return f << "; images in " << dir << fontsNote(recordedFonts(), render::fontsDescription());
}

}  // namespace asmplan::test
