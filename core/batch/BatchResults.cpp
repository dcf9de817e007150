#include "core/batch/BatchResults.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>

#include "core/support/InputError.hpp"

namespace asmplan {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::vector<ordered_json> readBatchResults(const fs::path& file) {
  std::vector<ordered_json> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    ordered_json j = ordered_json::parse(line, nullptr, false);
    if (j.is_object() && j.contains("product") && j["product"].is_string()) out.push_back(std::move(j));
  }
  return out;
}

std::vector<ordered_json> latestBatchResults(const std::vector<ordered_json>& records) {
  std::map<std::string, std::size_t> at;
  std::vector<ordered_json> out;
  for (const auto& r : records) {
    const std::string name = r["product"].get<std::string>();
    if (const auto it = at.find(name); it != at.end()) {
      out[it->second] = r;
    } else {
      at.emplace(name, out.size());
      out.push_back(r);
    }
  }
  return out;
}

namespace {

// An open descriptor of the file, locked; closed (and unlocked) on scope exit.
class LockedFile {
 public:
  explicit LockedFile(const fs::path& file) : file_(file) {
    fd_ = ::open(file.c_str(), O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) fail("cannot be opened");
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) fail("cannot be locked");
  }
  ~LockedFile() { ::close(fd_); }
  LockedFile(const LockedFile&) = delete;
  LockedFile& operator=(const LockedFile&) = delete;

  int fd() const { return fd_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_.string(), "", what + ": " + std::strerror(errno));
  }

 private:
  fs::path file_;
  int fd_ = -1;
};

void writeAll(const LockedFile& f, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(f.fd(), bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) f.fail("cannot be written");
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

void appendBatchResult(const fs::path& file, const ordered_json& record) {
  LockedFile f(file);
  std::string line = record.dump() + "\n";
  const off_t size = ::lseek(f.fd(), 0, SEEK_END);
  if (size > 0) {
    char last = '\n';
    if (::pread(f.fd(), &last, 1, size - 1) == 1 && last != '\n') line.insert(line.begin(), '\n');
  }
  writeAll(f, line);
  if (::fsync(f.fd()) != 0) f.fail("cannot be written");
}

void withBatchResultsLocked(const fs::path& file, const std::function<void()>& f) {
  LockedFile locked(file);
  f();
}

}  // namespace asmplan
