// The documentation's examples are run, so that they cannot go stale.
#include <algorithm>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "core/io/ProductLoader.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

// The first ```json block of a Markdown file.
std::string firstJsonBlock(const std::string& markdown) {
  const auto start = markdown.find("```json\n");
  if (start == std::string::npos) return "";
  const auto end = markdown.find("```", start + 8);
  return markdown.substr(start + 8, end - start - 8);
}

TEST(Docs, ProductFormatExampleLoads) {
  const std::string doc = test::readFile(test::sourceRoot() / "docs/product-format.md");
  const std::string json = firstJsonBlock(doc);
  ASSERT_FALSE(json.empty());
  const auto d = test::tempDir();
  std::filesystem::copy(test::simpleProductDir() / "meshes", d / "meshes");
  test::writeFile(d / "product.json", json);
  const Product p = loadProduct(d.string());
  EXPECT_EQ(p.partCount(), 4);
  EXPECT_EQ(p.liaisons.size(), 5u);
  EXPECT_EQ(p.splitOverrides.size(), 2u);
  EXPECT_EQ(p.unstable.size(), 1u);
  EXPECT_TRUE(p.hasDisassemblyWeights);
}

TEST(Docs, ReadmeCommandsRun) {
  // Every line of the README's shell blocks that runs build/bin/asmplan. A
  // block that reads ../shared/data (the real assemblies beside the
  // repository) runs only where that folder exists, and not under the
  // sanitizers (it animates a 53-part pump: the release suite runs it).
  std::istringstream readme(test::readFile(test::sourceRoot() / "README.md"));
  const bool haveData = std::filesystem::exists(test::sourceRoot() / "../shared/data");
  std::vector<std::vector<std::string>> blocks;
  bool inShell = false;
  for (std::string line; std::getline(readme, line);) {
    if (line.rfind("```", 0) == 0) {
      inShell = line == "```sh";
      if (inShell) blocks.emplace_back();
      continue;
    }
    if (inShell) blocks.back().push_back(line);
  }
  // They run in a temporary folder that sees the repository's files through
  // links, so that what they write (out/..., made by the commands as they
  // write) stays out of the checkout. No command writes through a link: the
  // README's --write and --replace go to out/.
  const auto work = test::tempDir();
  for (const auto& e : std::filesystem::directory_iterator(test::sourceRoot())) {
    const std::string name = e.path().filename().string();
    if (name == "out" || name.rfind("build", 0) == 0 || name == ".git") continue;
    std::filesystem::create_symlink(e.path(), work / name);
  }
  int ran = 0;
  for (const auto& block : blocks) {
    const bool needsData = std::any_of(block.begin(), block.end(),
                                       [](const std::string& l) { return l.find("../shared/data") != std::string::npos; });
    if (needsData && (!haveData || test::sanitized())) continue;
    for (const std::string& line : block) {
      // Commands run as they are, or on a virtual X server (xvfb-run).
      const std::string xvfb = "xvfb-run -a ";
      const std::size_t at = line.rfind(xvfb, 0) == 0 ? xvfb.size() : 0;
      if (line.compare(at, 18, "build/bin/asmplan ") != 0) continue;
      std::string command = line.substr(0, line.find("  #"));  // drop the comment
      // PaperReport.CommittedCopyIsCurrent runs `reproduce` and compares what
      // it writes with docs/paper: the longest command is not run twice.
      if (command.find("build/bin/asmplan reproduce ") != std::string::npos) continue;
      command.replace(at, std::string("build/bin/asmplan").size(), ASMPLAN_BINARY);
      const std::string full = "cd '" + work.string() + "' && " + command + " > /dev/null 2> '" + (work / "stderr").string() + "'";
      const int status = std::system(full.c_str());
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
          << line << "\nexit status " << status << ", standard error:\n" << test::readFile(work / "stderr");
      ++ran;
    }
  }
  EXPECT_GE(ran, 5);
  EXPECT_TRUE(std::filesystem::is_directory(work / "out")) << "the commands create out/ as they write into it";
}

}  // namespace
}  // namespace asmplan
