// The two modules the asmplan binary loads (app/main.cpp). The planning
// module runs every command that draws nothing and reads meshes only: it
// links the core and the C++ runtime, and opens assimp and FCL in modules of
// their own (below) when a command needs them. The full module runs every
// command: it adds the renderer (OSG on OSMesa, Graphviz, Dear ImGui, libav)
// and Open CASCADE, about 200 shared libraries, which take a quarter of a
// second to load. The commands below live in the full module only (the
// planning module knows their names and descriptions, for --help and for
// "did you mean"); schedule --chart and the import of a STEP or IGES file
// also need it, which the planning module says after parsing
// (Command::needsFullModule), before it runs anything.
//
// This header is read by the loader too: it speaks only the standard library.
#pragma once

#include <string_view>

namespace asmplan::app {

struct FullModuleCommand {
  std::string_view name, description;
};

inline constexpr FullModuleCommand kFullModuleCommands[] = {
    {"render", "draw the AND/OR graph (or one plan) as a diagram: PNG, SVG or DOT"},
    {"animate", "play a plan on the 3D product: MP4, GIF or PNG frames, headless"},
    {"view", "the interactive viewer: a window, or headless from a script of actions"},
    {"reproduce", "regenerate the 1990 paper's tables and figures as a report: DIR/index.md and its images"},
    {"completion", "print a shell completion script: source <(asmplan completion bash)"},
    {"man", "print this manual page in roff: asmplan man | man -l -"},
};

// The full module's command of this name, else nullptr.
constexpr const FullModuleCommand* fullModuleCommand(std::string_view name) {
  for (const auto& c : kFullModuleCommands)
    if (c.name == name) return &c;
  return nullptr;
}

// What a module's entry point returns when the command needs the full module
// (never an exit code: those are 0 to 255). Nothing has run yet.
inline constexpr int kNeedsFullModule = -1;

// The entry point each module exports: int asmplan_main(int argc, char** argv).
inline constexpr const char* kModuleEntry = "asmplan_main";
inline constexpr const char* kPlanningModule = "asmplan-plan.so";
inline constexpr const char* kFullModule = "asmplan-full.so";
// The mesh reader through assimp (core/mesh/AssimpReader.hpp), beside the
// two modules, which load it at the first mesh file they do not read
// themselves (app/AssimpOnDemand.cpp); it exports kAssimpEntry, a function
// returning the reader: const asmplan::MeshFileReader* ().
inline constexpr const char* kAssimpModule = "asmplan-assimp.so";
inline constexpr const char* kAssimpEntry = "asmplan_assimp_reader";
// The collision queries through FCL (core/mesh/CollisionQueries.hpp), loaded
// the same way at the first query (app/FclOnDemand.cpp); kFclEntry returns
// them: const asmplan::CollisionQueries* ().
inline constexpr const char* kFclModule = "asmplan-fcl.so";
inline constexpr const char* kFclEntry = "asmplan_collision_queries";
// Where the modules are, from the folder of the asmplan binary: the build
// tree and an installed prefix alike (bin/asmplan, lib/asmplan/*.so).
inline constexpr const char* kModuleFolder = "../lib/asmplan";

}  // namespace asmplan::app
