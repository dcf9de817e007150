// Runs the asmplan binary as a user does, for the CLI tests: exit code,
// standard output and standard error; and small meshes written as STL.
#pragma once

#include <array>
#include <cstdlib>
#include <string>

#include <sys/wait.h>

#include "tests/support/TestProducts.hpp"

namespace asmplan::test {

struct Outcome {
  int code = -1;
  std::string out, err;
};

// `env`: variable assignments for the command ("ASMPLAN_THREADS=2").
inline Outcome run(const std::string& args, const std::string& env = "") {
  const auto dir = tempDir();
  const std::string cmd = (env.empty() ? "" : "env " + env + " ") + std::string(ASMPLAN_BINARY) + " " + args + " > " +
                          (dir / "out").string() + " 2> " + (dir / "err").string();
  const int status = std::system(cmd.c_str());
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(dir / "out");
  r.err = readFile(dir / "err");
  return r;
}

// A box as an ASCII STL, outward normals.
inline std::string boxStl(const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  std::string out = "solid box\n";
  auto v = [&](int x, int y, int z) {
    return std::array<double, 3>{x ? hi[0] : lo[0], y ? hi[1] : lo[1], z ? hi[2] : lo[2]};
  };
  auto tri = [&](std::array<double, 3> a, std::array<double, 3> b, std::array<double, 3> c) {
    out += "facet normal 0 0 0\nouter loop\n";
    for (const auto& p : {a, b, c})
      out += "vertex " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
    out += "endloop\nendfacet\n";
  };
  // Each face as two triangles, counter-clockwise seen from outside.
  const int faces[6][4][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                              {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
                              {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
  for (const auto& f : faces) {
    tri(v(f[0][0], f[0][1], f[0][2]), v(f[1][0], f[1][1], f[1][2]), v(f[2][0], f[2][1], f[2][2]));
    tri(v(f[0][0], f[0][1], f[0][2]), v(f[2][0], f[2][1], f[2][2]), v(f[3][0], f[3][1], f[3][2]));
  }
  return out + "endsolid box\n";
}


}  // namespace asmplan::test
