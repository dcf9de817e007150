#include "core/mesh/MeshLoader.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "core/mesh/AssimpReader.hpp"
#include "core/mesh/MeshLimitChecks.hpp"
#include "core/mesh/PlainObj.hpp"
#include "core/mesh/PlyLayout.hpp"
#include "core/support/ByteSize.hpp"
#include "core/support/FileKinds.hpp"
#include "core/support/InputError.hpp"

namespace asmplan {

namespace {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// Before anything is read: the file exists, is a file, opens, and is not
// larger than the limit.
void checkFile(const std::string& path, const MeshLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "the mesh file does not exist");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a folder, not a mesh file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError(path, "", "cannot open the mesh file for reading");
  }
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > limits.maxFileBytes)
    throw InputError(path, "", "the mesh file has " + byteSizeText(static_cast<double>(bytes)) + ", more than the limit of " +
                                   byteSizeText(static_cast<double>(limits.maxFileBytes)) +
                                   ": simplify the mesh (a part rarely needs more than a million triangles)");
}

// An OFF file declares its vertex and face counts in its header, and assimp
// allocates for them before reading a vertex: a face count past the limit,
// or more vertices than the file has room for (each takes at least the six
// characters of "0 0 0\n"), is refused first. A 105-byte file declaring a
// 58-digit vertex count made assimp take 16 GB (found by the fuzzer).
void checkOffHeader(const std::string& path, const MeshLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  std::string head(256, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t at = head.find("OFF");
  if (at == std::string::npos || at > 8) return;
  const char* p = head.c_str() + at + 3;
  const unsigned long long vertices = std::strtoull(p, const_cast<char**>(&p), 10);  // saturates at ULLONG_MAX
  const unsigned long long faces = std::strtoull(p, nullptr, 10);
  checkTriangleCount(path, faces, limits);
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && vertices > bytes / 6)
    throw InputError(path, "", "the OFF header declares " +
                                   (vertices == ULLONG_MAX ? std::string("too many") : std::to_string(vertices)) +
                                   " vertices, more than a file of " + byteSizeText(static_cast<double>(bytes)) +
                                   " can hold");
}

// A PLY file's declared counts, walked through before assimp allocates for
// them (core/mesh/PlyLayout.hpp).
void checkPly(const std::string& path, const MeshLimits& limits) {
  const PlyLayout layout = checkPlyLayout(path);
  if (!layout.isPly) return;
  if (!layout.problem.empty()) throw InputError(path, "", layout.problem);
  checkTriangleCount(path, layout.faces, limits);
}

// Everything checked before assimp opens the file.
void checkBeforeReading(const std::string& path, const MeshLimits& limits) {
  checkFile(path, limits);
  checkOffHeader(path, limits);
  checkPly(path, limits);
}

}  // namespace

TriangleMesh loadMesh(const std::string& path, const MeshLimits& limits) {
  checkBeforeReading(path, limits);
  if (lowerExtension(path) == ".obj")
    if (auto plain = readPlainObj(path, limits)) return std::move(*plain);  // as assimp would read it, faster
  return assimpReader().mesh(path, limits);
}

TriangleMesh loadMeshWithAssimp(const std::string& path, const MeshLimits& limits) {
  checkBeforeReading(path, limits);
  return assimpReader().mesh(path, limits);
}

std::vector<std::pair<std::string, TriangleMesh>> loadMeshParts(const std::string& path, const MeshLimits& limits) {
  checkBeforeReading(path, limits);
  return assimpReader().parts(path, limits);
}

void checkTriangleCount(const std::string& path, unsigned long long faces, const MeshLimits& limits) {
  if (faces > limits.maxTriangles)
    throw InputError(path, "", "the mesh has " + std::to_string(faces) + " triangles, more than the limit of " +
                                   std::to_string(limits.maxTriangles) + ": simplify it");
}

void checkVertexCoordinates(const std::string& path, const std::string& place, unsigned index, double x, double y,
                            double z, const MeshLimits& limits) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    throw InputError(path, place, "vertex " + std::to_string(index) + " has a non-finite coordinate");
  const double m = std::max({std::abs(x), std::abs(y), std::abs(z)});
  if (m > limits.maxCoordinate)
    throw InputError(path, place, "vertex " + std::to_string(index) + " has a coordinate of " + number(m) +
                                      ", beyond " + number(limits.maxCoordinate) +
                                      " (in the product's units): a unit or export error");
}

TriangleMesh weldVertices(const TriangleMesh& in) {
  // Exact positions: CAD exports repeat each shared vertex bit for bit.
  struct Key {
    double x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0;
      for (double d : {k.x, k.y, k.z}) {
        std::uint64_t bits;
        std::memcpy(&bits, &d, sizeof bits);
        h = (h ^ bits) * 0x9E3779B97F4A7C15ull;
      }
      return static_cast<std::size_t>(h ^ (h >> 29));
    }
  };
  TriangleMesh out;
  std::unordered_map<Key, std::uint32_t, KeyHash> index;
  index.reserve(in.vertices.size());
  std::vector<std::uint32_t> remap(in.vertices.size());
  for (std::size_t v = 0; v < in.vertices.size(); ++v) {
    const auto& p = in.vertices[v];
    const Key k{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};  // + 0.0 folds -0 into 0
    auto [it, fresh] = index.emplace(k, static_cast<std::uint32_t>(out.vertices.size()));
    if (fresh) out.vertices.push_back(p);
    remap[v] = it->second;
  }
  out.triangles.reserve(in.triangles.size());
  for (const auto& t : in.triangles) {
    const std::array<std::uint32_t, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    const auto& a = out.vertices[r[0]];
    if ((out.vertices[r[1]] - a).cross(out.vertices[r[2]] - a).squaredNorm() == 0.0) continue;  // no area
    out.triangles.push_back(r);
  }
  return out;
}

}  // namespace asmplan
