// Writes a file under a temporary name in the same folder, then renames it,
// so that readers never see a half-written file and a failure leaves none.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace asmplan {

// Throws InputError(path, "", reason) when the file cannot be written; the
// temporary is removed. Exceptions from `write` remove it too, then propagate.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// The checks writeFileAtomically makes before writing (its folder exists,
// the path is not a folder), for commands that compute long before they
// write: they fail at once instead.
void checkOutputFile(const std::string& path);

}  // namespace asmplan
