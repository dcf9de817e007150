// The command line's cache of blocking relations (app/CommandCache.hpp):
// where it is, that a second command reads what the first kept, and that
// ASMPLAN_CACHE=off keeps nothing.
#include <filesystem>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "tests/app/CliRun.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;
using test::Outcome;
using test::run;

std::vector<fs::path> relations(const fs::path& folder) {
  std::vector<fs::path> files;
  if (!fs::exists(folder)) return files;
  for (const auto& e : fs::directory_iterator(folder)) files.push_back(e.path());
  return files;
}

ino_t inode(const fs::path& file) {
  struct stat st {};
  EXPECT_EQ(::stat(file.c_str(), &st), 0) << file;
  return st.st_ino;
}

TEST(CliCache, ASecondCommandOnTheProductReadsTheRelationTheFirstKept) {
  const fs::path folder = test::tempDir() / "cache";
  const std::string env = "ASMPLAN_CACHE=" + folder.string();
  const Outcome first = run("count " + test::simple() + " --json", env);
  ASSERT_EQ(first.code, 0) << first.err;
  const auto files = relations(folder);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].extension(), ".blocking");
  const ino_t kept = inode(files[0]);
  const auto old = fs::file_time_type::clock::now() - std::chrono::hours(1);
  fs::last_write_time(files[0], old);

  // Read, not computed and written again: the same file, marked as used.
  const Outcome again = run("count " + test::simple() + " --json", env);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(again.out, first.out);
  ASSERT_EQ(relations(folder), files);
  EXPECT_EQ(inode(files[0]), kept);
  EXPECT_GT(fs::last_write_time(files[0]), old);

  // The other commands of the module share it; the answers are those computed without it.
  for (const std::string& command : {"plan " + test::simple() + " --json", "graph " + test::simple() + " --json"}) {
    const Outcome cached = run(command, env), computed = run(command, "ASMPLAN_CACHE=off");
    ASSERT_EQ(cached.code, 0) << cached.err;
    EXPECT_EQ(cached.out, computed.out) << command;
  }
  EXPECT_EQ(relations(folder), files);
}

TEST(CliCache, TheUsersCacheFolderUnlessTurnedOff) {
  const fs::path home = test::tempDir() / "home", xdg = test::tempDir() / "xdg";
  const std::string count = "count " + test::simple() + " --json";
  Outcome r = run(count, "-u ASMPLAN_CACHE -u XDG_CACHE_HOME HOME=" + home.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(relations(home / ".cache/asmplan").size(), 1u);
  r = run(count, "-u ASMPLAN_CACHE XDG_CACHE_HOME=" + xdg.string() + " HOME=" + home.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(relations(xdg / "asmplan").size(), 1u);
  // Set but empty is unset: nothing is written into the current folder.
  const fs::path here = test::tempDir() / "here", elsewhere = test::tempDir() / "elsewhere";
  fs::create_directories(here);
  r = run(count, "-u XDG_CACHE_HOME ASMPLAN_CACHE= HOME=" + elsewhere.string() + " sh -c 'cd " + here.string() +
                     " && exec \"$0\" \"$@\"'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(relations(here).empty());
  EXPECT_EQ(relations(elsewhere / ".cache/asmplan").size(), 1u);

  const fs::path none = test::tempDir() / "none";
  r = run(count, "ASMPLAN_CACHE=off XDG_CACHE_HOME=" + (none / "xdg").string() + " HOME=" + (none / "home").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(none));
}

TEST(CliCache, AFolderThatCannotBeWrittenChangesNothing) {
  const fs::path file = test::tempDir() / "a-file";
  test::writeFile(file, "not a folder\n");
  const Outcome r = run("count " + test::simple() + " --json", "ASMPLAN_CACHE=" + (file / "cache").string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, run("count " + test::simple() + " --json", "ASMPLAN_CACHE=off").out);
  EXPECT_EQ(test::readFile(file), "not a folder\n");
}

}  // namespace
}  // namespace asmplan
