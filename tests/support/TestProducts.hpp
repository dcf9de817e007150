// Shapes and small products built in memory, for the core tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/mesh/Mesh.hpp"
#include "core/model/Product.hpp"

namespace asmplan::test {

// An axis-aligned box [lo, hi], outward normals.
TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
// A closed solid of revolution about z from a counter-clockwise (r, z) profile.
TriangleMesh lathe(const std::vector<std::pair<double, double>>& profile, int segments = 32);

// A product of the given meshes (identity poses), no liaisons yet.
Product meshProduct(const std::vector<std::pair<std::string, TriangleMesh>>& parts, double tolerance = 0.1);
void addLiaison(Product& p, const std::string& a, const std::string& b, Joint joint = {},
                const std::string& operation = "place");

// The repository root, for assets and the shared data.
std::filesystem::path sourceRoot();
std::filesystem::path simpleProductDir();

// The real assemblies of ../shared/data that a test runs: all of them, but
// under the sanitizers (CI's suite, five times slower) only those of at most
// 20 parts; the release suite (cd build && ctest) runs every one. `source`
// is an assembly's manifest folder or mesh folder.
bool sanitized();
bool runsRealAssembly(const std::filesystem::path& source);

// A product folder `dir`/chain: three caps a, b, c stacked along z, liaised
// a-b and b-c, with the split overrides `splits` (a JSON array, "" for
// none): "[{\"split\": \"a|b\", \"feasible\": false, ...}]". Glued both
// ways (gluedChainSplits), it has no plan. Returns the folder.
std::filesystem::path writeChain(const std::filesystem::path& dir, const std::string& splits);
inline const char* gluedChainSplits() {
  return R"([{"split": "a|b", "feasible": false, "reason": "glued"},
             {"split": "b|c", "feasible": false, "reason": "glued"}])";
}

// The simple product's folder, as a command-line argument (unquoted).
inline std::string simple() { return simpleProductDir().string(); }
// Runs a shell command; its exit code, or -1 when it did not exit.
int shell(const std::string& cmd);

// A fresh temporary folder, removed at the end of the test process.
std::filesystem::path tempDir();
void writeFile(const std::filesystem::path& path, const std::string& text);
std::string readFile(const std::filesystem::path& path);

}  // namespace asmplan::test
