// What a file is, by its extension (any case): a mesh asmplan imports
// (through assimp) or a CAD file (STEP or IGES, through Open CASCADE). The
// loader uses it to tell a user who gives a mesh as a product to import it.
#pragma once

#include <filesystem>
#include <string>

namespace asmplan {

// .stl .obj .ply .gltf .glb .off .3mf .dae .fbx
bool isMeshFileName(const std::filesystem::path& path);
// .step .stp .iges .igs
bool isCadFileName(const std::filesystem::path& path);
// A file's extension in lower case, with its dot: ".obj" ("" when none).
std::string lowerExtension(const std::filesystem::path& path);
// How many mesh formats, for messages.
int meshFormatCount();

}  // namespace asmplan
