#include "core/support/TemporaryOutput.hpp"

#include <algorithm>
#include <mutex>
#include <vector>

namespace asmplan {

namespace {

std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}

std::vector<std::filesystem::path>& registry() {
  static std::vector<std::filesystem::path> r;
  return r;
}

void forget(const std::filesystem::path& p) {
  auto& r = registry();
  r.erase(std::remove(r.begin(), r.end(), p), r.end());
}

}  // namespace

TemporaryOutput::TemporaryOutput(std::filesystem::path path) : path_(std::move(path)) {
  std::lock_guard lock(registryMutex());
  registry().push_back(path_);
}

TemporaryOutput::~TemporaryOutput() {
  std::lock_guard lock(registryMutex());
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  forget(path_);
}

void TemporaryOutput::commit(const std::function<void()>& moveIntoPlace) {
  std::lock_guard lock(registryMutex());
  moveIntoPlace();
  committed_ = true;
  forget(path_);
}

void removeTemporariesBeforeExit() {
  registryMutex().lock();  // never unlocked: the process exits
  for (const auto& p : registry()) {
    std::error_code ec;
    std::filesystem::remove_all(p, ec);
  }
}

}  // namespace asmplan
