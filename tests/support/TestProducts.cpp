#include "tests/support/TestProducts.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include "assets/generators/Lathe.hpp"
#include "core/io/ProductLoader.hpp"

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
  return generators::lathe(profile, segments);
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

bool sanitized() {
#ifdef ASMPLAN_SANITIZED
  return true;
#else
  return false;
#endif
}

bool runsRealAssembly(const std::filesystem::path& source) {
  if (!sanitized()) return true;
  int parts = 0;
  if (std::filesystem::exists(source / "manifest.json")) {
    const std::string text = readFile(source / "manifest.json");
    for (std::size_t at = text.find("\"mesh\""); at != std::string::npos; at = text.find("\"mesh\"", at + 1)) ++parts;
  } else {
    for (const auto& e : std::filesystem::directory_iterator(source)) parts += e.is_regular_file() ? 1 : 0;
  }
  return parts <= 20;
}

std::filesystem::path writeChain(const std::filesystem::path& dir, const std::string& splits) {
  const auto chain = dir / "chain";
  std::filesystem::create_directories(chain);
  std::filesystem::copy(simpleProductDir() / "meshes", chain / "meshes",
                        std::filesystem::copy_options::overwrite_existing | std::filesystem::copy_options::recursive);
  writeFile(chain / "product.json", R"({"name": "chain",
    "parts": [{"name": "a", "mesh": "meshes/cap.obj"},
              {"name": "b", "mesh": "meshes/cap.obj", "pose": {"translation": [0, 0, 30]}},
              {"name": "c", "mesh": "meshes/cap.obj", "pose": {"translation": [0, 0, 60]}}],
    "liaisons": [{"parts": ["a", "b"], "joint": {"type": "rigid"}, "operation": "screw"},
                 {"parts": ["b", "c"], "joint": {"type": "rigid"}, "operation": "screw"}])" +
                                          (splits.empty() ? std::string() : ",\n    \"splits\": " + splits) + "}");
  return chain;
}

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

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace asmplan::test
