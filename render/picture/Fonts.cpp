#include "render/picture/Fonts.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <mutex>
#include <vector>

#include "render/gl/RenderError.hpp"

namespace asmplan::render {

namespace {

constexpr const char* kFolder = "/usr/share/fonts/truetype/dejavu/";
constexpr const char* kPackage = "fonts-dejavu-core";

unsigned bigEndian(const std::vector<unsigned char>& b, std::size_t at, int bytes) {
  unsigned v = 0;
  for (int k = 0; k < bytes; ++k) v = (v << 8) | b[at + static_cast<std::size_t>(k)];
  return v;
}

// One name record's text: Macintosh names are single bytes, Windows and
// Unicode ones UTF-16 big-endian (these fonts' names are ASCII).
std::string nameText(const std::vector<unsigned char>& b, std::size_t at, std::size_t length, unsigned platform) {
  std::string s;
  if (platform == 1) {
    for (std::size_t k = 0; k < length; ++k) s += static_cast<char>(b[at + k]);
  } else {
    for (std::size_t k = 0; k + 1 < length; k += 2) {
      const unsigned c = bigEndian(b, at + k, 2);
      s += c < 128 ? static_cast<char>(c) : '?';
    }
  }
  return s;
}

struct CheckedFonts {
  std::string regular, bold, description;
};

const CheckedFonts& checkedFonts() {
  static std::once_flag once;
  static CheckedFonts fonts;
  static std::string problem;
  std::call_once(once, [] {
    std::string description;
    for (const char* file : {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf"}) {
      const std::string path = std::string(kFolder) + file;
      const std::string name = trueTypeName(path);
      if (name.empty()) {
        problem = "the font " + path + " is missing or is not a TrueType font (Debian package " + kPackage +
                  "; scripts/install-deps installs it)";
        return;
      }
      description += (description.empty() ? "" : "; ") + name;
      (fonts.regular.empty() ? fonts.regular : fonts.bold) = path;
    }
    fonts.description = description;
  });
  if (!problem.empty()) throw RenderError(problem);
  return fonts;
}

}  // namespace

std::string trueTypeName(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  const std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() < 12 || (bigEndian(b, 0, 4) != 0x00010000u && bigEndian(b, 0, 4) != 0x74727565u)) return "";
  const std::size_t tables = bigEndian(b, 4, 2);
  if (b.size() < 12 + 16 * tables) return "";
  for (std::size_t t = 0; t < tables; ++t) {
    const std::size_t rec = 12 + 16 * t;
    if (bigEndian(b, rec, 4) != 0x6e616d65u) continue;  // 'name'
    const std::size_t at = bigEndian(b, rec + 8, 4), length = bigEndian(b, rec + 12, 4);
    if (at + 6 > b.size() || at + length > b.size()) return "";
    const std::size_t count = bigEndian(b, at + 2, 2), strings = at + bigEndian(b, at + 4, 2);
    std::string full, version;
    for (std::size_t k = 0; k < count && at + 6 + 12 * (k + 1) <= b.size(); ++k) {
      const std::size_t r = at + 6 + 12 * k;
      const unsigned platform = bigEndian(b, r, 2), id = bigEndian(b, r + 6, 2);
      const std::size_t len = bigEndian(b, r + 8, 2), off = strings + bigEndian(b, r + 10, 2);
      if ((id != 4 && id != 5) || off + len > b.size()) continue;
      std::string& into = id == 4 ? full : version;
      if (into.empty()) into = nameText(b, off, len, platform);
    }
    return full.empty() ? "" : version.empty() ? full : full + " " + version;
  }
  return "";
}

const std::string& fontPath(FontFace face) {
  const CheckedFonts& f = checkedFonts();
  return face == FontFace::Bold ? f.bold : f.regular;
}

std::string fontsDescription() { return checkedFonts().description; }

}  // namespace asmplan::render
