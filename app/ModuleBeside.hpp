// A module beside the one this code runs in (app/CommandModules.hpp): the
// command modules open the assimp and FCL modules through it, at the first
// query that needs them.
#pragma once

namespace asmplan::app {

// The entry point `entry` of `module`, opened from this module's folder;
// `purpose` ends the message of the std::runtime_error thrown when it cannot
// be opened ("to read meshes through assimp").
void* moduleEntry(const char* module, const char* entry, const char* purpose);

}  // namespace asmplan::app
