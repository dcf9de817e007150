// Writes a generated mesh as a small, byte-stable OBJ file (six decimals,
// no negative zeros), through a temporary name: the committed example
// meshes are generators' output, and tests compare the bytes.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/mesh/Mesh.hpp"

namespace asmplan::generators {

inline bool writeObj(const std::filesystem::path& file, const std::string& header, const std::string& name,
                     const TriangleMesh& m) {
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << "# " << header << "\n";
    out << "o " << name << "\n";
    char line[128];
    for (const auto& v : m.vertices) {
      auto clean = [](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; };
      std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", clean(v.x()), clean(v.y()), clean(v.z()));
      out << line;
    }
    for (const auto& t : m.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << "\n";
    if (!out) return false;
  }
  std::filesystem::rename(tmp, file);
  return true;
}

}  // namespace asmplan::generators
