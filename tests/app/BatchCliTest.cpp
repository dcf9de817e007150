// asmplan batch (app/BatchCommand): a pipeline over many products, its
// records, its resumption, its workers and its errors, as a user runs it.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/CliRun.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::boxStl;
using test::Outcome;
using test::run;

std::map<std::string, json> records(const fs::path& out, std::size_t* lines = nullptr) {
  std::map<std::string, json> r;
  std::istringstream in(test::readFile(out / "results.jsonl"));
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    const json j = json::parse(line);  // every line whole
    r[j["product"].get<std::string>()] = j;
    ++n;
  }
  if (lines) *lines = n;
  return r;
}

// Five products of every kind and ending: the simple product's folder, the
// bolted plates' meshes (with their manifest), two boxes in a folder of
// meshes, a glued chain (no plan) and a product.json that is not JSON.
fs::path fiveProducts(const fs::path& dir) {
  test::writeFile(dir / "boxes" / "base.stl", boxStl({0, 0, 0}, {10, 10, 2}));
  test::writeFile(dir / "boxes" / "lid.stl", boxStl({0, 0, 2}, {10, 10, 4}));
  test::writeChain(dir, test::gluedChainSplits());
  test::writeFile(dir / "broken" / "product.json", "{\"name\": \"broken\",");
  test::writeFile(dir / "list.txt", "# five products\n" + test::simple() + "\n" +
                                        (test::sourceRoot() / "assets/products/bolted").string() +
                                        "\nboxes\nchain\n\nbroken\n");
  return dir / "list.txt";
}

// The PNG's width and height, from its header.
std::pair<int, int> pngSize(const fs::path& file) {
  const std::string s = test::readFile(file);
  if (s.size() < 24 || s.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be = [&](std::size_t at) {
    return (static_cast<unsigned char>(s[at]) << 24) | (static_cast<unsigned char>(s[at + 1]) << 16) |
           (static_cast<unsigned char>(s[at + 2]) << 8) | static_cast<unsigned char>(s[at + 3]);
  };
  return {be(16), be(20)};
}

TEST(CliBatch, RecordsEveryProductAsTheCommandsThemselvesAnswer) {
  const fs::path dir = test::tempDir();
  const fs::path list = fiveProducts(dir);
  const std::string simpleBefore = test::readFile(test::simpleProductDir() / "product.json");
  const fs::path out = dir / "runs";
  const Outcome o = run("batch " + list.string() + " --out " + out.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("[5/5] "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("5 products: 3 ok, 1 no plan, 1 failed"), std::string::npos) << o.out;
  const auto r = records(out);
  ASSERT_EQ(r.size(), 5u);

  // The simple product: its counts and best plan are the CLI's own, its
  // folder is only read.
  const json& s = r.at("simple");
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["kind"], "product");
  EXPECT_EQ(s["parts"], 4);
  EXPECT_EQ(s["liaisons"], 5);
  EXPECT_EQ(s["clustered"], false);
  EXPECT_EQ(s["best_cost"], 11);
  EXPECT_EQ(s["counts"], json::parse(run("count " + test::simple() + " --json").out));
  EXPECT_EQ(test::readFile(out / "plans" / "simple.json"), run("plan " + test::simple() + " --json").out);
  EXPECT_EQ(test::readFile(test::simpleProductDir() / "product.json"), simpleBefore);
  EXPECT_FALSE(s.contains("reason"));
  for (const char* stage : {"cluster", "graph", "plan"}) EXPECT_GT(s["seconds"][stage].get<double>(), 0) << stage;
  EXPECT_FALSE(s["seconds"].contains("import"));
  EXPECT_GT(s["peak_memory"].get<double>(), 1e6);
  EXPECT_EQ(s["outputs"]["plan"], "plans/simple.json");

  // Meshes are imported into the batch's folder, as asmplan import writes them.
  for (const char* name : {"bolted", "boxes"}) {
    const json& m = r.at(name);
    EXPECT_EQ(m["status"], "ok") << m.dump();
    EXPECT_EQ(m["kind"], "meshes");
    EXPECT_EQ(m["outputs"]["product"], std::string("products/") + name);
    EXPECT_TRUE(fs::exists(out / "products" / name / "product.json"));
    EXPECT_GT(m["seconds"]["import"].get<double>(), 0);
  }
  EXPECT_EQ(r.at("boxes")["parts"], 2);
  EXPECT_EQ(r.at("boxes")["best_cost"],
            json::parse(run("plan " + (out / "products" / "boxes").string() + " --json").out)["cost"]);

  // No plan, and a bad product: the stage and the CLI's own message.
  const json& c = r.at("chain");
  EXPECT_EQ(c["status"], "no-plan");
  EXPECT_EQ(c["stage"], "graph");
  const Outcome chain = run("count " + (dir / "chain").string());
  EXPECT_EQ(chain.code, 3);
  EXPECT_EQ("asmplan: " + c["reason"].get<std::string>() + "\n", chain.err);
  const json& b = r.at("broken");
  EXPECT_EQ(b["status"], "failed");
  EXPECT_EQ(b["stage"], "cluster");
  EXPECT_TRUE(b["parts"].is_null());
  const Outcome broken = run("cluster " + (dir / "broken").string());
  EXPECT_EQ(broken.code, 2);
  EXPECT_EQ("asmplan: " + b["reason"].get<std::string>() + "\n", broken.err);
  EXPECT_NE(test::readFile(out / "logs" / "broken.log").find("$ asmplan cluster"), std::string::npos);

  // The summary: a table of the five and the plot of two panels.
  const std::string md = test::readFile(out / "summary.md");
  EXPECT_NE(md.find("5 products: 3 ok, 1 no plan, 1 failed"), std::string::npos) << md;
  EXPECT_NE(md.find("| simple | 4 | ok | 12 | 15 | 11 |"), std::string::npos) << md;
  EXPECT_EQ(pngSize(out / "summary.png"), std::make_pair(1200, 560));
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().filename().string().rfind(".batch-", 0), 0u) << "a scratch folder was left: " << e.path();

  // A second run has nothing to do; --retry runs the failed one again.
  const Outcome again = run("batch " + list.string() + " --out " + out.string() + " --no-summary");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("5 of 5 products are done"), std::string::npos) << again.out;
  std::size_t lines = 0;
  records(out, &lines);
  EXPECT_EQ(lines, 5u);
  test::writeFile(dir / "broken" / "product.json", test::readFile(test::simpleProductDir() / "product.json"));
  fs::copy(test::simpleProductDir() / "meshes", dir / "broken" / "meshes", fs::copy_options::recursive);
  const Outcome retry = run("batch " + list.string() + " --out " + out.string() + " --retry --no-summary");
  ASSERT_EQ(retry.code, 0) << retry.err;
  EXPECT_NE(retry.out.find("[1/1] broken: ok"), std::string::npos) << retry.out;
  EXPECT_EQ(records(out, &lines).at("broken")["status"], "ok");
  EXPECT_EQ(lines, 6u);
}

TEST(CliBatch, StagesAreTheUsersChoice) {
  const fs::path dir = test::tempDir();
  const Outcome o = run("batch " + test::simple() + " --out " + (dir / "r").string() + " --stages graph --no-summary");
  ASSERT_EQ(o.code, 0) << o.err;
  const json s = records(dir / "r").at("simple");
  EXPECT_EQ(s["counts"]["nodes"], 12);
  EXPECT_FALSE(s.contains("best_cost"));
  EXPECT_FALSE(s.contains("clustered"));
  EXPECT_FALSE(fs::exists(dir / "r" / "plans"));
  // Meshes need the import stage: said before anything runs.
  const Outcome meshes = run("batch " + (test::sourceRoot() / "assets/products/bolted").string() + " --out " +
                             (dir / "m").string() + " --stages graph,plan");
  EXPECT_EQ(meshes.code, 2);
  EXPECT_NE(meshes.err.find("bolted: is meshes, and the pipeline has no import stage"), std::string::npos) << meshes.err;
  EXPECT_FALSE(fs::exists(dir / "m"));
}

TEST(CliBatch, ATimeoutStopsOnlyThatProduct) {
  const fs::path dir = test::tempDir();
  test::writeFile(dir / "list.txt", (test::sourceRoot() / "assets/products/bolted").string() + "\n" + test::simple() + "\n");
  // No import finishes in 5 ms: the process alone takes longer to start.
  const Outcome o = run("batch " + (dir / "list.txt").string() + " --out " + (dir / "r").string() +
                        " --timeout 0.005 --no-summary");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto r = records(dir / "r");
  EXPECT_EQ(r.at("bolted")["status"], "timeout");
  EXPECT_EQ(r.at("bolted")["stage"], "import");
  EXPECT_NE(r.at("bolted")["reason"].get<std::string>().find("--timeout of 0.005 s"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "r" / "products" / "bolted"));
  EXPECT_EQ(r.at("simple")["status"], "timeout");  // its first stage too: the limit is the product's
}

TEST(CliBatch, SharesAndListsSplitTheWorkBetweenWorkers) {
  const fs::path dir = test::tempDir();
  const fs::path list = fiveProducts(dir);
  const Outcome listed = run("batch " + list.string() + " --list");
  ASSERT_EQ(listed.code, 0) << listed.err;
  EXPECT_EQ(listed.out, test::simple() + "\n" + (test::sourceRoot() / "assets/products/bolted").string() + "\n" +
                            (dir / "boxes").string() + "\n" + (dir / "chain").string() + "\n" +
                            (dir / "broken").string() + "\n");
  const Outcome one = run("batch " + list.string() + " --list --share 2/2");
  EXPECT_EQ(one.out, (test::sourceRoot() / "assets/products/bolted").string() + "\n" + (dir / "chain").string() + "\n");

  // Two workers, each its share, into one folder; then the summary of all.
  const fs::path out = dir / "runs";
  const std::string cmd = std::string(ASMPLAN_BINARY) + " batch " + list.string() + " --out " + out.string() +
                          " --no-summary --share ";
  ASSERT_EQ(test::shell("(" + cmd + "1/2 & " + cmd + "2/2 & wait) > /dev/null 2>&1"), 0);
  std::size_t lines = 0;
  const auto r = records(out, &lines);
  EXPECT_EQ(lines, 5u);
  EXPECT_EQ(r.at("simple")["best_cost"], 11);
  EXPECT_EQ(r.at("chain")["status"], "no-plan");
  const Outcome summary = run("batch " + list.string() + " --out " + out.string() + " --summary-only");
  ASSERT_EQ(summary.code, 0) << summary.err;
  EXPECT_NE(summary.out.find("5 of 5 products are done"), std::string::npos);
  EXPECT_NE(test::readFile(out / "summary.md").find("5 products: 3 ok, 1 no plan, 1 failed"), std::string::npos);
}

// The GNU parallel line of docs/batch.md: one product a job, two at a time.
TEST(CliBatch, GnuParallelRunsOneProductAJob) {
  if (test::shell("command -v parallel > /dev/null") != 0) GTEST_SKIP() << "GNU parallel is not installed";
  const fs::path dir = test::tempDir();
  const fs::path list = fiveProducts(dir);
  const std::string bin = ASMPLAN_BINARY, out = (dir / "runs").string();
  ASSERT_EQ(test::shell(bin + " batch " + list.string() + " --list | ASMPLAN_THREADS=1 parallel -j2 " + bin +
                        " batch {} --out " + out + " --no-summary > /dev/null 2>&1"),
            0);
  std::size_t lines = 0;
  const auto r = records(out, &lines);
  EXPECT_EQ(lines, 5u);
  EXPECT_EQ(r.at("simple")["best_cost"], 11);
  EXPECT_EQ(r.at("bolted")["status"], "ok");
  EXPECT_EQ(r.at("broken")["status"], "failed");
}

TEST(CliBatch, SummaryOnlyRunsNothing) {
  const fs::path dir = test::tempDir();
  const fs::path list = fiveProducts(dir);
  const std::string out = (dir / "runs").string();
  ASSERT_EQ(run("batch " + test::simple() + " --out " + out + " --no-summary").code, 0);
  const Outcome o = run("batch " + list.string() + " --out " + out + " --summary-only");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("4 of 5 products have no record yet (--summary-only runs none)"), std::string::npos) << o.out;
  std::size_t lines = 0;
  records(dir / "runs", &lines);
  EXPECT_EQ(lines, 1u);
  EXPECT_NE(test::readFile(dir / "runs" / "summary.md").find("1 product: 1 ok"), std::string::npos);
}

TEST(CliBatch, CtrlCKeepsWhatFinishedAndTheSameCommandGoesOn) {
  const fs::path dir = test::tempDir();
  const fs::path list = fiveProducts(dir);
  const fs::path out = dir / "runs";
  const pid_t pid = fork();
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execl(ASMPLAN_BINARY, ASMPLAN_BINARY, "batch", list.c_str(), "--out", out.c_str(), "--no-summary", nullptr);
    _exit(127);
  }
  // Stop it once the first product is recorded (or late, if it was quick).
  for (int k = 0; k < 2000 && !fs::exists(out / "results.jsonl"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  std::size_t lines = 0;
  const auto before = records(out, &lines);  // whole lines only
  if (lines < 5) {
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  }
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
  const Outcome rest = run("batch " + list.string() + " --out " + out.string() + " --no-summary");
  ASSERT_EQ(rest.code, 0) << rest.err;
  const auto after = records(out, &lines);
  EXPECT_EQ(lines, 5u);  // each product once
  EXPECT_EQ(after.size(), 5u);
}

TEST(CliBatch, BadInputIsRefusedBeforeAnythingRuns) {
  const fs::path dir = test::tempDir();
  fiveProducts(dir);
  test::writeFile(dir / "file", "x");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases{
      {(dir / "nowhere").string() + " --out " + (dir / "r").string(), (dir / "nowhere").string() + ": does not exist"},
      {test::simple() + " --out " + (dir / "r").string() + " --share 3/2",
       "--share: 3/2: give K/N, the K-th of N shares of the list, with 1 <= K <= N"},
      {test::simple() + " --out " + (dir / "file").string(), "file: is a file: --out is the folder of results"},
      {test::simple(), "--out: give the folder of results: --out DIR"},
      {test::simple() + " --out " + (dir / "r").string() + " --stages graph,draw", "--stages"},
  };
  for (const auto& c : cases) {
    const Outcome o = run("batch " + c.args);
    EXPECT_EQ(o.code, 2) << c.args;
    EXPECT_NE(o.err.find(c.message), std::string::npos) << c.args << "\n" << o.err;
    EXPECT_FALSE(fs::exists(dir / "r")) << c.args;
  }
  test::writeFile(dir / "list.txt", "boxes\n\nnot-here\n");
  const Outcome line = run("batch " + (dir / "list.txt").string() + " --out " + (dir / "r").string());
  EXPECT_EQ(line.code, 2);
  EXPECT_NE(line.err.find("list.txt: line 3: " + (dir / "not-here").string() + " does not exist"), std::string::npos)
      << line.err;
}

// Real assemblies of ../shared/data from their meshes: the batch's import
// and plan are asmplan import's and plan's, byte for byte.
TEST(CliBatch, RealAssembliesGiveTheCommandsOwnResults) {
  const fs::path data = test::sourceRoot().parent_path() / "shared" / "data";
  if (!fs::exists(data)) GTEST_SKIP() << "../shared/data is absent";
  const std::vector<std::string> names{"aplan/001_bourjault_pen_simple", "aplan/004_shear_mold", "more/ikea_table_liden",
                                       "more/osu_cube"};
  const fs::path dir = test::tempDir();
  std::string list;
  for (const auto& n : names) list += (data / n).string() + "\n";
  test::writeFile(dir / "list.txt", list);
  const Outcome o = run("batch " + (dir / "list.txt").string() + " --out " + (dir / "r").string() + " --no-summary");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto r = records(dir / "r");
  ASSERT_EQ(r.size(), names.size());
  for (const auto& n : names) {
    const std::string name = fs::path(n).filename().string();
    const json& rec = r.at(name);
    EXPECT_EQ(rec["status"], "ok") << rec.dump();
    const auto entry = data / n;
    const fs::path source = fs::exists(entry / "manifest.json") ? entry / "manifest.json" : entry / "meshes";
    const fs::path mine = dir / "cli" / name;
    ASSERT_EQ(run("import " + source.string() + " --out " + mine.string() + " --no-check").code, 0);
    EXPECT_TRUE(test::readFile(dir / "r" / "products" / name / "product.json") == test::readFile(mine / "product.json"))
        << name;
    EXPECT_TRUE(test::readFile(dir / "r" / "plans" / (name + ".json")) == run("plan " + mine.string() + " --json").out)
        << name;
  }
}

}  // namespace
}  // namespace asmplan
