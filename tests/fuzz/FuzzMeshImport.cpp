// libFuzzer target: mesh files through assimp with our limits (lowered so
// that an input cannot grow past what a fuzzing run can hold). The first
// byte chooses the format by the file's extension.
#include "core/support/InputError.hpp"
#include "core/mesh/MeshLoader.hpp"
#include "tests/fuzz/FuzzInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace asmplan;
  if (size == 0) return 0;
  static const char* const kinds[] = {"stl", "obj", "ply", "off", "gltf"};
  const auto path = fuzz::writeScratch(std::string("mesh.") + kinds[data[0] % 5], fuzz::text(data + 1, size - 1));
  MeshLimits limits;
  limits.maxFileBytes = 1 << 20;
  limits.maxTriangles = 100000;
  try {
    (void)loadMesh(path.string(), limits);
  } catch (const InputError&) {
  }
  return 0;
}
