// Writes a file under a temporary name in the same folder, then renames it,
// so that readers never see a half-written file and a failure leaves none.
// Missing folders of an output path are created, as `mkdir -p` would, when
// the output is written (the rule of every command), and removed again when
// the write fails or is interrupted.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace asmplan {

// Throws InputError(path, "", reason) when the file cannot be written; the
// temporary is removed. Exceptions from `write` remove it too, then propagate.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// The checks writeFileAtomically makes before writing (no file stands where
// a folder of the path should be, the path is not a folder), for commands
// that compute long before they write: they fail at once instead.
void checkOutputFile(const std::string& path);

// Creates the folders of `dir` that do not exist yet (`path` names the
// output in messages). Returns the outermost folder it created, empty when
// none was missing, for the caller to remove should the output fail.
std::filesystem::path createOutputFolders(const std::string& path, const std::filesystem::path& dir);

}  // namespace asmplan
