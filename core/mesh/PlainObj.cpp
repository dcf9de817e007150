#include "core/mesh/PlainObj.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string_view>
#include <unordered_map>
#include <vector>

// assimp's number parser, from its header alone. Its one call into the
// library, a warning on integer overflow, goes to assimp's default logger,
// which asmplan never creates (it is then a null logger): compiled out
// here, so that reading a plain file needs nothing of libassimp, and the
// command line's modules load assimp only for the files that need it
// (core/mesh/AssimpReader.hpp). Logger.hpp's include guard keeps this
// definition when fast_atof.h includes it again.
#include <assimp/Logger.hpp>
#undef ASSIMP_LOG_WARN
#define ASSIMP_LOG_WARN(...) static_cast<void>(0)
#include <assimp/fast_atof.h>
#undef ASSIMP_LOG_WARN

namespace asmplan {

namespace {

// What assimp's number parser throws, here: its own exception's constructor
// is not exported by the shared library.
struct NotANumber {
  template <typename... Parts>
  explicit NotANumber(Parts&&...) {}
};

bool isBlank(char c) { return c == ' ' || c == '\t'; }

// The words of a line after its keyword, split at blanks as assimp splits
// them: the first three, and whether there were exactly three (a plain
// line never has more). No allocation: a file has millions of lines.
struct ThreeWords {
  std::array<std::string_view, 3> word;
  bool exactlyThree = false;
};
ThreeWords threeWords(std::string_view line) {
  ThreeWords out;
  std::size_t at = 0, count = 0;
  while (true) {
    while (at < line.size() && isBlank(line[at])) ++at;
    if (at == line.size()) break;
    const std::size_t end = std::min(line.size(), line.find_first_of(" \t", at));
    if (count < 3) out.word[count] = line.substr(at, end - at);
    ++count;
    at = end;
  }
  out.exactlyThree = count == 3;
  return out;
}

// A coordinate as assimp's OBJ reader parses it, when the whole word is a
// plain decimal number (digits, one point, an exponent).
std::optional<float> coordinate(std::string_view word) {
  if (word.empty() || word.size() > 64) return std::nullopt;
  for (char c : word)
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')) return std::nullopt;
  char buffer[65];
  std::memcpy(buffer, word.data(), word.size());
  buffer[word.size()] = '\0';
  float value = 0;
  try {
    const char* end = Assimp::fast_atoreal_move<float, NotANumber>(buffer, value, false);
    if (end != buffer + word.size()) return std::nullopt;
  } catch (const NotANumber&) {
    return std::nullopt;
  }
  return value;
}

// A vertex number of a face: 1 to `count` (the vertices so far).
std::optional<std::uint32_t> vertexNumber(std::string_view word, std::size_t count) {
  if (word.empty() || word.size() > 9) return std::nullopt;
  std::uint32_t n = 0;
  for (char c : word) {
    if (c < '0' || c > '9') return std::nullopt;
    n = n * 10 + static_cast<std::uint32_t>(c - '0');
  }
  if (n == 0 || n > count) return std::nullopt;
  return n - 1;
}

// Whether two of the (distinct) vertices lie within a few float steps of
// each other: assimp joins such vertices, the exact weld does not. A grid
// of cells as large as the tolerance; neighbours are looked for in the
// cells around each vertex.
bool hasNearTwins(const std::vector<Eigen::Vector3d>& vertices) {
  double largest = 0;
  for (const auto& v : vertices) largest = std::max(largest, v.cwiseAbs().maxCoeff());
  const auto big = static_cast<float>(largest);
  const double step = static_cast<double>(std::nextafter(big, INFINITY) - big);
  const double tolerance = 64 * std::max(step, 1e-30);
  auto cellOf = [&](const Eigen::Vector3d& v) {
    return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(v.x() / tolerance)),
                                       static_cast<std::int64_t>(std::floor(v.y() / tolerance)),
                                       static_cast<std::int64_t>(std::floor(v.z() / tolerance))};
  };
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full ^
           static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull;
  };
  std::unordered_multimap<std::uint64_t, std::size_t> cells;
  cells.reserve(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto c = cellOf(vertices[i]);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto [from, to] = cells.equal_range(key(c[0] + dx, c[1] + dy, c[2] + dz));
          for (auto it = from; it != to; ++it)
            if ((vertices[it->second] - vertices[i]).cwiseAbs().maxCoeff() <= tolerance) return true;
        }
    cells.emplace(key(c[0], c[1], c[2]), i);
  }
  return false;
}

}  // namespace

std::optional<TriangleMesh> readPlainObj(const std::string& path, const MeshLimits& limits) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  std::string text(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) return std::nullopt;
  if (text.find_first_of(std::string_view("\\\0", 2)) != std::string::npos) return std::nullopt;  // continued lines, NULs

  std::vector<std::array<float, 3>> positions;
  TriangleMesh raw;  // each face's vertices in order, as assimp's OBJ reader makes them
  bool object = false;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + at, end - at);
    at = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == '#') continue;
    if (line.size() < 2 || !isBlank(line[1])) return std::nullopt;
    const ThreeWords w = threeWords(line.substr(2));
    switch (line[0]) {
      case 'o':  // one object, named before its faces
        if (object || !raw.triangles.empty()) return std::nullopt;
        object = true;
        break;
      case 'v': {
        if (!w.exactlyThree) return std::nullopt;
        std::array<float, 3> p{};
        for (std::size_t k = 0; k < 3; ++k) {
          const auto c = coordinate(w.word[k]);
          if (!c || !std::isfinite(*c) || std::abs(*c) > limits.maxCoordinate) return std::nullopt;
          p[k] = *c;
        }
        positions.push_back(p);
        break;
      }
      case 'f': {
        if (!w.exactlyThree) return std::nullopt;
        std::array<std::uint32_t, 3> t{};
        for (std::size_t k = 0; k < 3; ++k) {
          const auto n = vertexNumber(w.word[k], positions.size());
          if (!n) return std::nullopt;
          const auto& p = positions[*n];
          t[k] = static_cast<std::uint32_t>(raw.vertices.size());
          raw.vertices.emplace_back(p[0], p[1], p[2]);
        }
        raw.triangles.push_back(t);
        if (raw.triangles.size() > limits.maxTriangles) return std::nullopt;
        break;
      }
      default:
        return std::nullopt;
    }
  }
  TriangleMesh mesh = weldVertices(raw);
  if (mesh.triangles.empty() || hasNearTwins(mesh.vertices)) return std::nullopt;
  return mesh;
}

}  // namespace asmplan
