#include "tests/support/TestProducts.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "core/ProductLoader.hpp"

namespace asmplan::test {

TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  // Faces as quads (outward, counter-clockwise seen from outside).
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  return m;
}

TriangleMesh lathe(const std::vector<std::pair<double, double>>& profile, int segments) {
  TriangleMesh m;
  const double pi = std::acos(-1.0);
  std::vector<std::uint32_t> first(profile.size());
  for (std::size_t i = 0; i < profile.size(); ++i) {
    first[i] = static_cast<std::uint32_t>(m.vertices.size());
    const auto [r, z] = profile[i];
    if (r == 0.0) {
      m.vertices.emplace_back(0, 0, z);
    } else {
      for (int k = 0; k < segments; ++k) {
        const double a = 2 * pi * k / segments;
        m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
      }
    }
  }
  auto at = [&](std::size_t i, int k) {
    return profile[i].first == 0.0 ? first[i] : first[i] + static_cast<std::uint32_t>(k % segments);
  };
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const std::size_t j = (i + 1) % profile.size();
    if (profile[i].first == 0.0 && profile[j].first == 0.0) continue;
    for (int k = 0; k < segments; ++k) {
      const auto p0 = at(i, k), p1 = at(i, k + 1), q0 = at(j, k), q1 = at(j, k + 1);
      if (q0 != q1) m.triangles.push_back({p0, q1, q0});
      if (p0 != p1) m.triangles.push_back({p0, p1, q1});
    }
  }
  return m;
}

Product meshProduct(const std::vector<std::pair<std::string, TriangleMesh>>& parts, double tolerance) {
  Product p;
  p.name = "test";
  p.sourceFile = "test";
  p.operations = defaultOperations();
  p.contactTolerance = tolerance;
  for (const auto& [name, mesh] : parts) {
    Part part;
    part.name = name;
    part.mesh = std::make_shared<const TriangleMesh>(mesh);
    p.parts.push_back(std::move(part));
  }
  return p;
}

void addLiaison(Product& p, const std::string& a, const std::string& b, Joint joint, const std::string& operation) {
  Liaison l;
  l.a = p.partIndex(a);
  l.b = p.partIndex(b);
  l.joint = joint;
  for (std::size_t k = 0; k < p.operations.size(); ++k)
    if (p.operations[k].name == operation) l.operation = static_cast<int>(k);
  p.liaisons.push_back(l);
}

std::filesystem::path sourceRoot() { return ASMPLAN_SOURCE_DIR; }
std::filesystem::path simpleProductDir() { return sourceRoot() / "assets/products/simple"; }

namespace {
struct TempRoot {
  std::filesystem::path path;
  TempRoot() {
    path = std::filesystem::temp_directory_path() / ("asmplan-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~TempRoot() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
}  // namespace

std::filesystem::path tempDir() {
  static TempRoot root;
  static int counter = 0;
  auto d = root.path / std::to_string(++counter);
  std::filesystem::create_directories(d);
  return d;
}

void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace asmplan::test
