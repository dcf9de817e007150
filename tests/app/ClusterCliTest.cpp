// The cluster command (app/ClusterCommand), and every real assembly of
// ../shared/data taken from its meshes to a plan, as a user runs them.
#include <filesystem>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/CliRun.hpp"

namespace asmplan {
namespace {

using test::boxStl;
using test::Outcome;
using test::run;

// Four identical pins standing on a base are proposed as one group; --write
// adds it to product.json and keeps the rest; the group is then put in
// place by one step.
TEST(CliCluster, PinsOnABaseBecomeOneGroup) {
  const auto dir = test::tempDir();
  test::writeFile(dir / "meshes" / "base.stl", boxStl({0, 0, 0}, {20, 20, 2}));
  for (int k = 0; k < 4; ++k)
    test::writeFile(dir / "meshes" / ("pin" + std::to_string(k) + ".stl"), boxStl({2.0 + 4 * k, 2, 2}, {4.0 + 4 * k, 4, 8}));
  ASSERT_EQ(run("import " + (dir / "meshes").string() + " --out " + (dir / "p").string()).code, 0);
  const std::string product = (dir / "p").string();
  const Outcome proposal = run("cluster " + product);
  ASSERT_EQ(proposal.code, 0) << proposal.err;
  EXPECT_NE(proposal.out.find("pin0_x4: 4 parts of the same mesh, each joined to base"), std::string::npos)
      << proposal.out;
  EXPECT_NE(proposal.out.find("--write"), std::string::npos);
  const std::string before = test::readFile(dir / "p" / "product.json");
  EXPECT_EQ(before.find("interchangeable"), std::string::npos);  // only proposed
  const Outcome wrote = run("cluster " + product + " --write --json");
  ASSERT_EQ(wrote.code, 0) << wrote.err;
  EXPECT_EQ(nlohmann::json::parse(wrote.out)["interchangeable"].size(), 1u);
  const auto j = nlohmann::json::parse(test::readFile(dir / "p" / "product.json"));
  ASSERT_EQ(j["interchangeable"].size(), 1u);
  EXPECT_EQ(j["interchangeable"][0]["parts"].size(), 4u);
  EXPECT_TRUE(j["interchangeable"][0]["detected"]["review"].get<bool>());
  EXPECT_EQ(j["liaisons"], nlohmann::json::parse(before)["liaisons"]);
  EXPECT_EQ(j["parts"], nlohmann::json::parse(before)["parts"]);
  const Outcome plan = run("plan " + product + " --json");
  ASSERT_EQ(plan.code, 0) << plan.err;
  const auto pj = nlohmann::json::parse(plan.out);
  ASSERT_EQ(pj["plans"][0]["steps"].size(), 1u);  // four pins, one operation
  EXPECT_EQ(pj["plans"][0]["steps"][0]["children"].size(), 5u);
  const Outcome graph = run("graph " + product + " --json");
  EXPECT_NE(graph.out.find("\"moving_together\": true"), std::string::npos);
}

TEST(CliCluster, BadRequestsExitTwo) {
  const Outcome synthetic = run("cluster --synthetic chain:4");
  EXPECT_EQ(synthetic.code, 2);
  EXPECT_NE(synthetic.err.find("no geometry"), std::string::npos) << synthetic.err;
  EXPECT_EQ(run("cluster " + test::simpleProductDir().string() + " --max-units 2").code, 2);
  // A declaration the loader refuses, named by its place.
  const auto dir = test::tempDir();
  std::filesystem::copy(test::simpleProductDir() / "meshes", dir / "meshes");
  std::string json = test::readFile(test::simpleProductDir() / "product.json");
  json.insert(json.rfind('}'), R"(, "subassemblies": [{"name": "ends", "parts": ["cap", "handle"]}])");
  test::writeFile(dir / "product.json", json);
  const Outcome load = run("plan " + dir.string());
  EXPECT_EQ(load.code, 2);
  EXPECT_NE(load.err.find("subassemblies[0]: \"ends\" is not connected"), std::string::npos) << load.err;
  const Outcome write = run("cluster " + dir.string() + " --write");
  EXPECT_EQ(write.code, 2);
  EXPECT_EQ(test::readFile(dir / "product.json"), json);  // untouched
}

// Every assembly of ../shared/data (aplan/ and more/): it imports, the
// clusters proposed are written, and it plans (and its best tree renders),
// or asmplan says why: the clutch's housing is modelled through its hub and
// first plate (import names both overlaps and the line that accepts them,
// and with those lines the clutch plans), and the centrifugal pump's casing
// is interlocked with its bearing bracket (a collar behind a hole too small
// for it): import, cluster and plan name the pair and the "leaves" line.
TEST(CliRealProducts, EveryAssemblyPlansOrSaysWhy) {
  const auto root = test::sourceRoot() / "../shared/data";
  if (!std::filesystem::exists(root / "aplan")) GTEST_SKIP() << "no " << root;
  const std::map<std::string, std::string> noPlan{
      {"003_multiplate_clutch", "1_001 and 2_001 interpenetrate"},
      {"005_centrifugal_pump", "15_001 and 1_001 interlock"}};
  const auto dir = test::tempDir();
  int products = 0;
  for (const char* set : {"aplan", "more"})
    for (const auto& e : std::filesystem::directory_iterator(root / set)) {
      if (!e.is_directory()) continue;
      const auto source = std::filesystem::exists(e.path() / "manifest.json") ? e.path() : e.path() / "meshes";
      if (!std::filesystem::exists(source)) continue;
      ++products;
      if (!test::runsRealAssembly(source)) continue;
      const std::string name = e.path().filename().string();
      const std::string out = (dir / name).string();
      const Outcome imported = run("import " + source.string() + " --out " + out);
      // import plans what it wrote: 3 when no plan exists flat.
      const auto why = noPlan.find(name);
      ASSERT_EQ(imported.code, why != noPlan.end() ? 3 : 0) << name << ": " << imported.err << imported.out;
      const Outcome clustered = run("cluster " + out + " --write");
      ASSERT_EQ(clustered.code, 0) << name << ": " << clustered.err;
      const Outcome plan = run("plan " + out);
      if (why != noPlan.end()) {
        EXPECT_EQ(plan.code, 3) << name;
        for (const std::string& said : {imported.out, clustered.out, plan.err})
          EXPECT_NE(said.find(why->second), std::string::npos) << name << ": " << said;
        continue;
      }
      ASSERT_EQ(plan.code, 0) << name << ": " << plan.err << clustered.out;
      EXPECT_NE(plan.out.find("best assembly plan: cost"), std::string::npos) << name;
      const Outcome render = run("render " + out + " --tree best --width 800 --height 600 --out " + out + "/best.png");
      EXPECT_EQ(render.code, 0) << name << ": " << render.err;
      EXPECT_TRUE(std::filesystem::exists(out + "/best.png")) << name;
    }
  EXPECT_EQ(products, 12);
}

// The clutch's two modelled overlaps are named with the line of
// product.json that accepts each; written in, the clutch plans.
TEST(CliRealProducts, ClutchPlansOnceItsOverlapsAreAccepted) {
  const auto data = test::sourceRoot() / "../shared/data/aplan/003_multiplate_clutch";
  if (!std::filesystem::exists(data)) GTEST_SKIP() << "no " << data;
  if (!test::runsRealAssembly(data)) GTEST_SKIP() << "26 parts: under the sanitizers only the release suite runs it";
  const std::string out = (test::tempDir() / "clutch").string();
  const Outcome imported = run("import " + data.string() + " --out " + out);
  ASSERT_EQ(imported.code, 3) << imported.err;  // written, but no plan
  EXPECT_NE(imported.out.find("check: no plan"), std::string::npos) << imported.out;
  for (const char* pair : {"1_001 and 2_001 interpenetrate", "1_001 and 4_001 interpenetrate"})
    EXPECT_NE(imported.out.find(pair), std::string::npos) << imported.out;
  EXPECT_NE(imported.out.find("add \"overlap\": \"ignore\" to their liaison"), std::string::npos) << imported.out;
  EXPECT_EQ(run("plan " + out).code, 3);
  // The user's edit: the line, on each of the two liaisons.
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(test::readFile(out + "/product.json"));
  int edited = 0;
  for (auto& l : doc["liaisons"]) {
    const auto a = l["parts"][0].get<std::string>(), b = l["parts"][1].get<std::string>();
    if (a == "1_001" && (b == "2_001" || b == "4_001")) l["overlap"] = "ignore", ++edited;
  }
  ASSERT_EQ(edited, 2);
  test::writeFile(out + "/product.json", doc.dump(1));
  const Outcome plan = run("plan " + out);
  EXPECT_EQ(plan.code, 0) << plan.err;
  EXPECT_NE(plan.out.find("best assembly plan: cost"), std::string::npos);
}

// The centrifugal pump, fixed by doing what asmplan says: three interlocked
// pairs get the "leaves" line of the import's check on their liaisons; the
// plan then names the gland halves that would hang on nothing, with the
// entries of the top-level "leaves"; with them it clusters and plans.
TEST(CliRealProducts, CentrifugalPumpPlansOnceItsWaysOutAreDeclared) {
  const auto data = test::sourceRoot() / "../shared/data/aplan/005_centrifugal_pump";
  if (!std::filesystem::exists(data)) GTEST_SKIP() << "no " << data;
  if (!test::runsRealAssembly(data)) GTEST_SKIP() << "88 parts: under the sanitizers only the release suite runs it";
  const std::string out = (test::tempDir() / "pump").string();
  const Outcome imported = run("import " + data.string() + " --out " + out);
  ASSERT_EQ(imported.code, 3) << imported.err;
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(test::readFile(out + "/product.json"));
  // Each interlock's line: "  - A and B interlock: ... add "leaves": {...} to their liaison".
  int edited = 0;
  std::istringstream lines(imported.out);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t names = line.find("- "), verb = line.find(" interlock: "), json = line.find("\"leaves\": {");
    if (names == std::string::npos || verb == std::string::npos || json == std::string::npos) continue;
    const std::string both = line.substr(names + 2, verb - names - 2);
    const std::size_t sep = both.find(" and ");
    const std::string first = both.substr(0, sep), second = both.substr(sep + 5);
    const std::size_t open = line.find('{', json), close = line.find('}', open);
    for (auto& l : doc["liaisons"]) {
      const auto a = l["parts"][0].get<std::string>(), b = l["parts"][1].get<std::string>();
      if ((a == first && b == second) || (a == second && b == first))
        l["leaves"] = nlohmann::ordered_json::parse(line.substr(open, close - open + 1)), ++edited;
    }
  }
  ASSERT_EQ(edited, 3) << imported.out;
  test::writeFile(out + "/product.json", doc.dump(1));
  const Outcome stuck = run("plan " + out);
  ASSERT_EQ(stuck.code, 2) << stuck.err;
  EXPECT_NE(stuck.err.find("11_001+12_001 would hang on nothing"), std::string::npos) << stuck.err;
  // "... add {"part": ...}, {"part": ...} to the product's "leaves" ...".
  const std::size_t from = stuck.err.find("add {\"part\""), to = stuck.err.find(" to the product's \"leaves\"");
  ASSERT_NE(from, std::string::npos) << stuck.err;
  ASSERT_NE(to, std::string::npos) << stuck.err;
  const std::string ways = stuck.err.substr(from + 4, to - from - 4);
  doc["leaves"] = nlohmann::ordered_json::parse("[" + ways + "]");
  EXPECT_EQ(doc["leaves"].size(), 2u) << ways;
  test::writeFile(out + "/product.json", doc.dump(1));
  EXPECT_EQ(run("plan " + out).err.find("Before clustering"), std::string::npos) << "it comes apart now";
  const Outcome clustered = run("cluster " + out + " --write");
  ASSERT_EQ(clustered.code, 0) << clustered.err;
  const Outcome plan = run("plan " + out);
  EXPECT_EQ(plan.code, 0) << plan.err;
  EXPECT_NE(plan.out.find("best assembly plan: cost"), std::string::npos) << plan.out;
}

}  // namespace
}  // namespace asmplan
