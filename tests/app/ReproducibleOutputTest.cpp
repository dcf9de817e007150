// The same input gives the same bytes: graph JSON, plans and blocking across
// runs and thread counts (ASMPLAN_THREADS), SVG, DOT and PNG diagrams and
// animation frames across runs and thread counts.
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/app/CliRun.hpp"

namespace asmplan {
namespace {

using test::Outcome;
using test::run;

// Without the cache: each run computes the blocking relation with its threads.
Outcome runWithThreads(const std::string& threads, const std::string& args) {
  return run(args, "ASMPLAN_CACHE=off ASMPLAN_THREADS=" + threads);
}

// A product whose blocking relation has several directions to share out:
// the shear mould when the shared data is there, else the simple product.
std::string product() {
  const auto mold = test::sourceRoot() / "../shared/data/aplan/004_shear_mold";
  if (!std::filesystem::exists(mold / "manifest.json")) return test::simpleProductDir().string();
  const auto dir = test::tempDir() / "mold";
  if (!std::filesystem::exists(dir / "product.json")) {
    const Outcome r = run("import " + mold.string() + " --out " + dir.string());
    EXPECT_EQ(r.code, 0) << r.err;
  }
  return dir.string();
}

TEST(ReproducibleOutput, GraphPlanAndBlockingAreTheSameForAnyThreadCount) {
  const std::string p = product();
  for (const std::string& command : {"graph " + p + " --json", "plan " + p + " --all --json", "blocking " + p + " --json"}) {
    const Outcome one = runWithThreads("1", command);
    ASSERT_EQ(one.code, 0) << command << ": " << one.err;
    for (const char* threads : {"2", "3", "8"}) {
      const Outcome other = runWithThreads(threads, command);
      EXPECT_EQ(other.code, 0) << command;
      EXPECT_TRUE(other.out == one.out) << command << " differs with " << threads << " threads";
    }
    EXPECT_TRUE(run(command).out == one.out) << command << " differs between runs";
  }
}

TEST(ReproducibleOutput, DiagramsAreTheSameAcrossRuns) {
  const auto dir = test::tempDir();
  const std::string p = test::simpleProductDir().string();
  for (const char* format : {"svg", "dot", "png"}) {
    for (int k = 0; k < 2; ++k) {
      const Outcome r = run("render " + p + " --highlight best --format " + format + " --out " +
                            (dir / ("g" + std::to_string(k) + "." + format)).string());
      ASSERT_EQ(r.code, 0) << r.err;
    }
    EXPECT_EQ(test::readFile(dir / (std::string("g0.") + format)), test::readFile(dir / (std::string("g1.") + format)))
        << format;
  }
}

// Pictures too: a diagram drawn with 1 or 3 threads, and the frames of an
// animation rendered twice (and with another thread count), byte for byte.
TEST(ReproducibleOutput, PngDiagramsAndAnimationFramesAreTheSameForAnyThreadCount) {
  const auto dir = test::tempDir();
  const std::string p = test::simpleProductDir().string();
  for (const char* threads : {"1", "3"}) {
    const Outcome r = runWithThreads(threads, "render " + p + " --highlight best --out " +
                                                  (dir / (std::string("t") + threads + ".png")).string());
    ASSERT_EQ(r.code, 0) << r.err;
  }
  EXPECT_TRUE(test::readFile(dir / "t1.png") == test::readFile(dir / "t3.png"));
  const char* runs[][2] = {{"1", "a"}, {"1", "b"}, {"3", "c"}};
  for (const auto& [threads, name] : runs) {
    const Outcome r = runWithThreads(threads, "animate " + p + " --out " + (dir / name).string() +
                                                  "/ --width 160 --height 120 --fps 2");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  int frames = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir / "a")) {
    const auto name = f.path().filename();
    EXPECT_TRUE(test::readFile(f.path()) == test::readFile(dir / "b" / name)) << name << " differs between runs";
    EXPECT_TRUE(test::readFile(f.path()) == test::readFile(dir / "c" / name)) << name << " differs with 3 threads";
    ++frames;
  }
  EXPECT_GE(frames, 10);
}

TEST(ReproducibleOutput, ABadThreadCountIsRefused) {
  for (const char* bad : {"0", "abc", "1000", "-3"}) {
    const Outcome r = runWithThreads(bad, "graph " + test::simpleProductDir().string());
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.err.find("ASMPLAN_THREADS is \"" + std::string(bad) + "\", not a number from 1 to 256"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

}  // namespace
}  // namespace asmplan
