#include "core/AtomicFile.hpp"

#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include "core/InputError.hpp"

namespace asmplan {

namespace fs = std::filesystem;

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(path, "", "the folder " + dir.string() + " does not exist");
  const fs::path tmp = dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw InputError(path, "", "cannot create a file in " + dir.string());
      write(out);
      out.flush();
      if (!out) throw InputError(path, "", "writing failed (disk full?)");
    }
    fs::rename(tmp, target, ec);
    if (ec) throw InputError(path, "", "cannot rename the temporary file into place: " + ec.message());
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace asmplan
