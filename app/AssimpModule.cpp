// The assimp module (app/CommandModules.hpp): the core's mesh reader through
// assimp, for the two command modules, which link the core without it.
#include "core/mesh/AssimpReader.hpp"

extern "C" __attribute__((visibility("default"))) const asmplan::MeshFileReader* asmplan_assimp_reader() {
  return &asmplan::assimpReader();
}
