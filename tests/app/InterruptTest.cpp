// An interrupted command (SIGINT, SIGTERM) leaves no partial output and no
// temporary behind, and exits with 128 + the signal (app/StopSignal).
#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;

// Starts asmplan with `args` (standard output and error to /dev/null).
pid_t start(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    std::vector<char*> argv{const_cast<char*>(ASMPLAN_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(ASMPLAN_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

// Waits until a file whose name holds `part` appears in `dir` (true), or the
// process ends first (false).
bool waitForFile(const fs::path& dir, const std::string& part, pid_t pid) {
  for (int k = 0; k < 6000; ++k) {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().find(part) != std::string::npos) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// The exit code, or minus the signal that killed the process.
int exitCode(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? -WTERMSIG(status) : -1000;
}

std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  return out;
}

// complete:13 has 797 161 hyperarcs: its JSON takes a while to write, so the
// signal arrives while the temporary file is being written.
TEST(Interrupt, TerminatingAGraphWhileItWritesLeavesNothing) {
  const auto dir = test::tempDir() / "term";
  fs::create_directories(dir);
  const pid_t pid = start({"graph", "--synthetic", "complete:13", "--json", "--out", (dir / "g.json").string()});
  ASSERT_TRUE(waitForFile(dir, ".g.json.tmp-", pid)) << "the temporary never appeared";
  kill(pid, SIGTERM);
  EXPECT_EQ(exitCode(pid), 128 + SIGTERM);
  EXPECT_TRUE(leftovers(dir).empty()) << leftovers(dir).front();
}

// The animation export stops between two frames and removes its temporary.
TEST(Interrupt, CtrlCDuringAnAnimationLeavesNothing) {
  const auto dir = test::tempDir() / "int";
  fs::create_directories(dir);
  const pid_t pid = start({"animate", test::simpleProductDir().string(), "--out", (dir / "a.mp4").string()});
  ASSERT_TRUE(waitForFile(dir, "a.mp4.tmp-", pid)) << "the temporary never appeared";
  kill(pid, SIGINT);
  EXPECT_EQ(exitCode(pid), 128 + SIGINT);
  EXPECT_TRUE(leftovers(dir).empty()) << leftovers(dir).front();
}

// A report being written: its staging folder goes, and no report appears.
TEST(Interrupt, CtrlCDuringAReportLeavesNothing) {
  const auto dir = test::tempDir() / "report";
  fs::create_directories(dir);
  const pid_t pid = start({"reproduce", "--out", (dir / "paper").string(), "--simple",
                           test::simpleProductDir().string(), "--data", "none"});
  ASSERT_TRUE(waitForFile(dir, "paper.partial-", pid)) << "the staging folder never appeared";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into Table I or the figures
  kill(pid, SIGINT);
  EXPECT_EQ(exitCode(pid), 128 + SIGINT);
  EXPECT_TRUE(leftovers(dir).empty()) << leftovers(dir).front();
}

// Replacing an imported product: interrupted at any moment, the folder holds
// the old product or the new one, never neither, and no staging folder stays.
TEST(Interrupt, AnInterruptedReplaceKeepsAProduct) {
  const auto dir = test::tempDir() / "replace";
  fs::create_directories(dir / "meshes");
  const fs::path meshes = test::simpleProductDir() / "meshes";
  for (const auto& e : fs::directory_iterator(meshes)) fs::copy_file(e.path(), dir / "meshes" / e.path().filename());
  fs::copy_file(test::simpleProductDir() / "manifest.json", dir / "manifest.json");  // the cap in place: it plans
  const std::string out = (dir / "p").string();
  ASSERT_EQ(exitCode(start({"import", dir.string(), "--out", out})), 0);
  for (int delayMs : {1, 5, 20, 60, 150}) {
    const pid_t pid = start({"import", dir.string(), "--out", out, "--replace"});
    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
    kill(pid, SIGINT);
    const int code = exitCode(pid);
    // Done, stopped, or killed before main() started handling signals.
    EXPECT_TRUE(code == 0 || code == 128 + SIGINT || code == -SIGINT) << code;
    EXPECT_TRUE(fs::exists(dir / "p" / "product.json")) << "after " << delayMs << " ms";
    for (const auto& name : leftovers(dir)) EXPECT_TRUE(name == "p" || name == "meshes" || name == "manifest.json") << name;
  }
}

}  // namespace
}  // namespace asmplan
