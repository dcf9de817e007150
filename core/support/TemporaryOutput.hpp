// An output being written under a temporary name (a file or a folder beside
// its target), registered so that an interrupted run can remove it before
// it exits (app/StopSignal), and removed when it goes out of scope unless it
// was committed. Thread-safe.
#pragma once

#include <filesystem>
#include <functional>

namespace asmplan {

class TemporaryOutput {
 public:
  explicit TemporaryOutput(std::filesystem::path path);
  ~TemporaryOutput();
  TemporaryOutput(const TemporaryOutput&) = delete;
  TemporaryOutput& operator=(const TemporaryOutput&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Runs `moveIntoPlace` (the renames that publish the output) so that no
  // interruption cuts it in two; the temporary is then kept, not removed.
  void commit(const std::function<void()>& moveIntoPlace);

 private:
  std::filesystem::path path_;
  bool committed_ = false;
};

// Removes every registered temporary and holds the registry, so that no
// commit starts: the caller exits next (from the thread that handles Ctrl-C).
void removeTemporariesBeforeExit();

}  // namespace asmplan
