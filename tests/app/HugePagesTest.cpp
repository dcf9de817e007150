// When the loader runs itself again on huge pages (app/HugePages.hpp), and
// that the command it runs then gives the same output and exit code.
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "app/HugePages.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

using app::hugePageTunables;

TEST(HugePages, TunableAddedOnlyWhereTheKernelLeavesItToTheProgram) {
  EXPECT_EQ(hugePageTunables(nullptr, "always [madvise] never\n"), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(hugePageTunables("", "always [madvise] never\n"), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(hugePageTunables("glibc.malloc.arena_max=2", "always [madvise] never\n"),
            "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1");
  // Already used for everything, or not at all, or no such file.
  EXPECT_EQ(hugePageTunables(nullptr, "[always] madvise never\n"), std::nullopt);
  EXPECT_EQ(hugePageTunables(nullptr, "always madvise [never]\n"), std::nullopt);
  EXPECT_EQ(hugePageTunables(nullptr, ""), std::nullopt);
  // The user's own setting stands, =0 included; and the second start does
  // not start a third.
  EXPECT_EQ(hugePageTunables("glibc.malloc.hugetlb=0", "always [madvise] never\n"), std::nullopt);
  EXPECT_EQ(hugePageTunables("glibc.malloc.hugetlb=1", "always [madvise] never\n"), std::nullopt);
}

TEST(HugePages, CommandsGiveTheSameOutputAndExitCodeWithTheTunableOrWithout) {
  const auto dir = test::tempDir();
  const std::string count = std::string(ASMPLAN_BINARY) + " count " + test::simple() + " --json";
  ASSERT_EQ(test::shell(count + " > '" + (dir / "on").string() + "'"), 0);
  ASSERT_EQ(test::shell("GLIBC_TUNABLES=glibc.malloc.hugetlb=0 " + count + " > '" + (dir / "off").string() + "'"), 0);
  EXPECT_EQ(test::readFile(dir / "on"), test::readFile(dir / "off"));
  EXPECT_EQ(test::readFile(dir / "on"), "{\"nodes\":12,\"hyperarcs\":15,\"trees\":\"8\",\"sequences\":\"10\",\"states\":\"11\"}\n");
  EXPECT_EQ(test::shell(std::string(ASMPLAN_BINARY) + " count '" + (dir / "none").string() + "' 2> /dev/null"), 2);
}

// How many times the program started, as glibc's loader reports it; with
// GLIBC_TUNABLES unset, or set to `tunables`.
int starts(const std::string& command, const std::string& tunables = "") {
  const auto dir = test::tempDir();
  test::shell("unset GLIBC_TUNABLES; " + (tunables.empty() ? "" : "GLIBC_TUNABLES=" + tunables + " ") +
              "LD_DEBUG=files " + command + " > /dev/null 2> '" + (dir / "log").string() + "'");
  const std::string log = test::readFile(dir / "log");
  int n = 0;
  for (std::size_t at = 0; (at = log.find("transferring control:", at)) != std::string::npos; ++at) ++n;
  return n;
}

TEST(HugePages, ACommandStartsTwiceWhereItHelpsAndOptionsOnce) {
  std::ifstream in(app::kTransparentHugePages);
  const std::string mode{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
#if defined(ASMPLAN_SANITIZED)
  const int expected = 1;  // a sanitizer build never starts again
#else
  const int expected = hugePageTunables(nullptr, mode) ? 2 : 1;
#endif
  const std::string count = std::string(ASMPLAN_BINARY) + " count " + test::simple() + " --json";
  EXPECT_EQ(starts(count), expected) << "kernel: " << mode;
  EXPECT_EQ(starts(count, "glibc.malloc.hugetlb=0"), 1);
  EXPECT_EQ(starts(std::string(ASMPLAN_BINARY) + " --help"), 1);
}

}  // namespace
}  // namespace asmplan
