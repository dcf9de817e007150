// A PLY file's layout checked before the mesh reader sees it. PLY declares
// its element counts in the header and each list's length in the data, and
// assimp allocates for what is declared before reading it: a 200-byte file
// claiming 400 million vertices, or one face listing two billion indices,
// made it take gigabytes (found by the fuzzer). This walks the file as its
// header describes it, without storing anything, and reports a count the
// file cannot hold.
#pragma once

#include <cstdint>
#include <string>

namespace asmplan {

struct PlyLayout {
  bool isPly = false;            // a .ply file, or one starting with "ply"
  std::uint64_t faces = 0;       // the face element's declared count
  std::string problem;           // a count the file cannot hold; "" when none
};

// Reads the file at `path`. Anything this walk does not understand (an
// unknown format or type, a header without end_header) is left for the mesh
// reader to report: only counts past the file's end are problems.
PlyLayout checkPlyLayout(const std::string& path);

}  // namespace asmplan
