// The record file of a batch (core/batch/BatchResults) and its summary
// (core/batch/BatchSummary).
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "core/batch/BatchResults.hpp"
#include "core/batch/BatchSummary.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using test::readFile;
using test::tempDir;

ordered_json record(const std::string& product, const std::string& status) {
  ordered_json r;
  r["product"] = product;
  r["status"] = status;
  return r;
}

TEST(BatchResults, AppendedRecordsReadBackInOrderAndTheLatestOfEachWins) {
  const fs::path f = tempDir() / "results.jsonl";
  EXPECT_TRUE(readBatchResults(f).empty());
  appendBatchResult(f, record("a", "failed"));
  appendBatchResult(f, record("b", "ok"));
  appendBatchResult(f, record("a", "ok"));
  const auto all = readBatchResults(f);
  ASSERT_EQ(all.size(), 3u);
  const auto latest = latestBatchResults(all);
  ASSERT_EQ(latest.size(), 2u);
  EXPECT_EQ(latest[0]["product"], "a");
  EXPECT_EQ(latest[0]["status"], "ok");
  EXPECT_EQ(latest[1]["product"], "b");
  const std::string text = readFile(f);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
}

TEST(BatchResults, ATornLastLineIsSkippedAndTheNextRecordStartsOnItsOwnLine) {
  const fs::path f = tempDir() / "results.jsonl";
  appendBatchResult(f, record("a", "ok"));
  std::ofstream(f, std::ios::app) << R"({"product": "b", "sta)";  // a write cut off
  EXPECT_EQ(readBatchResults(f).size(), 1u);
  appendBatchResult(f, record("c", "ok"));
  const auto all = readBatchResults(f);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1]["product"], "c");
}

TEST(BatchResults, WorkersAppendingAtOnceLoseNoLine) {
  const fs::path f = tempDir() / "results.jsonl";
  constexpr int kWorkers = 4, kEach = 50;
  std::vector<pid_t> pids;
  for (int w = 0; w < kWorkers; ++w) {
    const pid_t pid = fork();
    if (pid == 0) {
      for (int i = 0; i < kEach; ++i) {
        ordered_json r = record("w" + std::to_string(w) + "-" + std::to_string(i), "ok");
        r["reason"] = std::string(3000, 'x');  // longer than one pipe buffer's atomic write
        appendBatchResult(f, r);
      }
      _exit(0);
    }
    pids.push_back(pid);
  }
  for (pid_t p : pids) {
    int status = 0;
    waitpid(p, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_EQ(readBatchResults(f).size(), static_cast<std::size_t>(kWorkers * kEach));
}

TEST(BatchSummary, TallyAndTableShowTheLatestOfEachProduct) {
  ordered_json a = record("pen", "ok");
  a["parts"] = 6;
  a["counts"] = {{"nodes", 18}, {"hyperarcs", 21}};
  a["best_cost"] = 26;
  a["total_seconds"] = 0.25;
  a["peak_memory"] = 20 * 1048576.0;
  ordered_json b = record("clutch", "no-plan");
  b["parts"] = 26;
  b["stage"] = "graph";
  b["reason"] = "no assembly plan exists | really\nsecond line";
  b["total_seconds"] = 6.5;
  ordered_json c = record("bad", "failed");
  const BatchTally t = batchTally({a, b, c});
  EXPECT_EQ(t.products, 3u);
  EXPECT_EQ(t.ok, 1u);
  EXPECT_EQ(t.noPlan, 1u);
  EXPECT_EQ(t.failed, 1u);
  EXPECT_DOUBLE_EQ(t.seconds, 6.75);
  EXPECT_EQ(tallyText(t), "3 products: 1 ok, 1 no plan, 1 failed");
  const std::string md = batchSummaryMarkdown({a, b, c}, "the title");
  EXPECT_NE(md.find("# the title\n"), std::string::npos);
  EXPECT_NE(md.find("| pen | 6 | ok | 18 | 21 | 26 | 0.25 | 20.0 MiB |  |"), std::string::npos) << md;
  // A reason keeps its first line, with the cell separator escaped.
  EXPECT_NE(md.find("| graph: no assembly plan exists \\| really |"), std::string::npos) << md;
  EXPECT_EQ(md.find("second line"), std::string::npos);
}

}  // namespace
}  // namespace asmplan
