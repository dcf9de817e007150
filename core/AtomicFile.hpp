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

}  // namespace asmplan
