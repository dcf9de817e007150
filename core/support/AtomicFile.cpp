#include "core/support/AtomicFile.hpp"

#include <fstream>
#include <optional>

#include <unistd.h>

#include "core/support/InputError.hpp"
#include "core/support/TemporaryOutput.hpp"

namespace asmplan {

namespace fs = std::filesystem;

namespace {

fs::path folderOf(const fs::path& target) { return target.has_parent_path() ? target.parent_path() : fs::path("."); }

// The nearest part of `dir` that exists: it must be a folder.
void checkFolders(const std::string& path, const fs::path& dir) {
  std::error_code ec;
  for (fs::path d = dir; !d.empty(); d = d.parent_path()) {
    if (fs::exists(d, ec)) {
      if (!fs::is_directory(d, ec)) throw InputError(path, "", d.string() + " is a file, not a folder");
      return;
    }
    if (d == d.parent_path()) return;
  }
}

}  // namespace

void checkOutputFile(const std::string& path) {
  const fs::path target(path);
  checkFolders(path, folderOf(target));
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw InputError(path, "", "is a folder: give a file name");
}

fs::path createOutputFolders(const std::string& path, const fs::path& dir) {
  checkFolders(path, dir);
  std::error_code ec;
  fs::path outermost;
  for (fs::path d = dir; !d.empty() && !fs::exists(d, ec); d = d.parent_path()) {
    outermost = d;
    if (d == d.parent_path()) break;
  }
  if (outermost.empty()) return {};
  if (!fs::create_directories(dir, ec) || ec)
    throw InputError(path, "", "cannot create the folder " + dir.string() + ": " +
                                   (ec ? ec.message() : std::string("it appeared meanwhile")));
  return outermost;
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  checkOutputFile(path);
  const fs::path target(path);
  const fs::path dir = folderOf(target);
  std::error_code ec;
  std::optional<TemporaryOutput> createdFolder;  // removed with what is in it unless the file is written
  if (fs::path created = createOutputFolders(path, dir); !created.empty()) createdFolder.emplace(created);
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
  if (createdFolder) createdFolder->commit([] {});
}

}  // namespace asmplan
