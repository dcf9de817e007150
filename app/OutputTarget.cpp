#include "app/OutputTarget.hpp"

#include <iostream>

#include "core/support/AtomicFile.hpp"
#include "core/support/InputError.hpp"

namespace asmplan::app {

void checkOutputTarget(const std::string& out) {
  if (!isStandardOutput(out)) checkOutputFile(out);
}

void writeOutput(const std::string& out, const std::string& bytes, const std::string& note) {
  if (isStandardOutput(out)) {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::cout.flush();
    if (!std::cout) throw InputError("--out", "-", "writing to standard output failed");
    if (!note.empty()) std::cerr << "asmplan:" << note << "\n";
    return;
  }
  writeFileAtomically(out, [&](std::ostream& os) { os.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
  std::cout << "wrote " << out << note << "\n";
}

}  // namespace asmplan::app
