#include "core/AtomicFile.hpp"

#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include "core/InputError.hpp"
#include "core/TemporaryOutput.hpp"

namespace asmplan {

namespace fs = std::filesystem;

void checkOutputFile(const std::string& path) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(path, "", "the folder " + dir.string() + " does not exist");
  if (fs::is_directory(target, ec)) throw InputError(path, "", "is a folder: give a file name");
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  checkOutputFile(path);
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  TemporaryOutput tmp(dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid())));
  {
    std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "", "cannot create a file in " + dir.string());
    write(out);
    out.flush();
    if (!out) throw InputError(path, "", "writing failed (disk full?)");
  }
  tmp.commit([&] {
    fs::rename(tmp.path(), target, ec);
    if (ec) throw InputError(path, "", "cannot rename the temporary file into place: " + ec.message());
  });
}

}  // namespace asmplan
