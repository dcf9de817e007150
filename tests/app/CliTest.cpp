// The asmplan binary as a user runs it: outputs, exit codes, messages.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "tests/app/CliRun.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

using test::boxStl;
using test::Outcome;
using test::run;

using test::simple;

// A copy of the simple product in a fresh folder, with these splits forbidden.
std::string simpleForbidding(const std::vector<std::string>& splits) {
  const auto d = test::tempDir();
  std::filesystem::copy(test::simpleProductDir() / "meshes", d / "meshes");
  std::string json = test::readFile(test::simpleProductDir() / "product.json");
  std::string list;
  for (const auto& sp : splits)
    list += (list.empty() ? "" : ", ") + std::string(R"({"split": ")") + sp + R"(", "feasible": false, "reason": "test"})";
  json.insert(json.rfind('}'), ", \"splits\": [" + list + "]");
  test::writeFile(d / "product.json", json);
  return d.string();
}

TEST(Cli, GraphSummaryOfTheSimpleProduct) {
  const Outcome r = run("graph " + simple());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("AND/OR graph: 12 nodes, 15 hyperarcs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("trees (assembly plans): 8"), std::string::npos);
  EXPECT_NE(r.out.find("sequences: 10"), std::string::npos);
  EXPECT_NE(r.out.find("states: 11"), std::string::npos);
}

TEST(Cli, GraphJsonIsDeterministicAndWrittenToOut) {
  const auto dir = test::tempDir();
  const Outcome a = run("graph " + simple() + " --json --out " + (dir / "g.json").string());
  const Outcome b = run("graph " + simple() + "/product.json --json");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(test::readFile(dir / "g.json"), a.out);
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["counts"]["trees"], "8");
  // Only the file itself is left in the folder: no temporaries.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
}

TEST(Cli, CountJsonPrintsTheCountsObjectAlone) {
  const Outcome r = run("count --synthetic complete:9 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["nodes"], 511);
  EXPECT_EQ(j["states"], "21147");
  EXPECT_EQ(j.size(), 5u);
}

TEST(Cli, StatesFlagIncludesTheStateGraph) {
  const Outcome r = run("graph " + simple() + " --json --states");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["state_graph"]["configurations"].size(), 11u);
  const Outcome big = run("graph --synthetic complete:9 --states --max-states 100");
  EXPECT_EQ(big.code, 2);
  EXPECT_NE(big.err.find("21147 configurations, more than --max-states 100"), std::string::npos) << big.err;
}

TEST(Cli, StateGraphPictureFormatIsCheckedBeforeTheGraphIsBuilt) {
  // The graph would be refused by --max-nodes; the format is wrong first.
  const Outcome r = run("render --synthetic complete:9 --max-nodes 10 --states --out states.svg");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "asmplan: --out: states.svg: the graph of assembly states is drawn as PNG only\n");
  EXPECT_FALSE(std::filesystem::exists("states.svg"));
}

TEST(Cli, ExplainNamesTheBlockingParts) {
  const Outcome r = run("explain " + simple() + " --split 'stick|cap+receptacle+handle'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("stick along +z: blocked: stick by cap"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stick along -z: blocked: stick by handle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdict: infeasible"), std::string::npos);
  const Outcome f = run("explain " + simple() + " --split 'cap|stick+receptacle+handle' --json");
  ASSERT_EQ(f.code, 0) << f.err;
  const auto j = nlohmann::json::parse(f.out);
  EXPECT_TRUE(j["feasible"]);
  bool upFree = false;
  for (const auto& d : j["directions"]) upFree = upFree || (d["name"] == "+z" && d["free"]);
  EXPECT_TRUE(upFree);
}

TEST(Cli, BadInputExitsTwoWithOneMessage) {
  const Outcome missing = run("graph /nonexistent/product");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/product: no such file or folder"), std::string::npos) << missing.err;
  const Outcome split = run("explain " + simple() + " --split 'stik|cap'");
  EXPECT_EQ(split.code, 2);
  EXPECT_NE(split.err.find("unknown part \"stik\""), std::string::npos) << split.err;
  const Outcome family = run("count --synthetic ring:4");
  EXPECT_EQ(family.code, 2);
  const Outcome option = run("graph " + simple() + " --max-arity 1");
  EXPECT_EQ(option.code, 2);
  const Outcome none = run("graph");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("PRODUCT"), std::string::npos) << none.err;
  // A folder that cannot be made (/proc takes no new folders).
  const Outcome dir = run("graph " + simple() + " --json --out /proc/nonexistent/g.json");
  EXPECT_EQ(dir.code, 2);
  EXPECT_TRUE(dir.out.empty());
  EXPECT_NE(dir.err.find("cannot create the folder /proc/nonexistent"), std::string::npos) << dir.err;
}

TEST(Cli, DisconnectedProductHasNoPlan) {
  const auto d = test::tempDir();
  std::filesystem::copy(test::simpleProductDir() / "meshes", d / "meshes");
  test::writeFile(d / "product.json", R"({"name": "apart", "parts": [
      {"name": "cap", "mesh": "meshes/cap.obj"}, {"name": "stick", "mesh": "meshes/stick.obj"},
      {"name": "receptacle", "mesh": "meshes/receptacle.obj"}, {"name": "handle", "mesh": "meshes/handle.obj"}],
    "liaisons": [{"parts": ["cap", "stick"], "joint": {"type": "rigid"}, "operation": "place"},
                 {"parts": ["receptacle", "handle"], "joint": {"type": "rigid"}, "operation": "screw"}]})");
  const Outcome r = run("graph " + d.string());
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("no assembly plan exists for apart: the liaison graph is not connected: it has 2 components "
                       "(cap+stick, receptacle+handle)"),
            std::string::npos)
      << r.err;
}

TEST(Cli, TrappedPartMeansNoPlan) {
  // Forbid every split that separates the stick from the parts it touches:
  // every subassembly with the stick becomes a dead end.
  const std::string d = simpleForbidding({"stick|receptacle", "stick|cap+receptacle", "stick|receptacle+handle",
                                          "stick+handle|receptacle", "cap+stick|receptacle", "cap|stick",
                                          "stick|handle"});
  const Outcome r = run("count " + d);
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("no assembly plan exists for simple: every split of the whole product leads to a "
                       "subassembly that cannot be taken apart"),
            std::string::npos)
      << r.err;
}

TEST(Cli, HelpExitsZero) {
  const Outcome r = run("graph --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--max-arity"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace asmplan

namespace asmplan {
namespace {

using test::boxStl;
using test::Outcome;
using test::run;

TEST(CliPlan, BestPlanJsonFollowsTheContract) {
  const Outcome r = run("plan " + simple() + " --all --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["cost"], 11);
  ASSERT_EQ(j["plans"].size(), 2u);
  for (const auto& p : j["plans"]) {
    EXPECT_EQ(p["cost"], 11);
    EXPECT_EQ(p["hyperarcs"].size(), 3u);
    ASSERT_EQ(p["steps"].size(), 3u);
    const auto& first = p["steps"][0];
    EXPECT_EQ(first["level"], 0);
    EXPECT_EQ(first["operation"], "screw");
    EXPECT_EQ(first["weight"], 4);
    EXPECT_EQ(first["children"].size(), 2u);
    EXPECT_EQ(first["parent"].size(), 2u);
  }
  EXPECT_EQ(j["optimal_trees"], "2");
  EXPECT_EQ(j["search"]["method"], "ao*");
}

TEST(CliPlan, PlainOutputShowsTreeAndSteps) {
  const Outcome r = run("plan " + simple());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("best assembly plan: cost 11"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1. level 0: join"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3. level 2: join"), std::string::npos) << r.out;
}

TEST(CliPlan, ReleaseAndRecovery) {
  const Outcome rel = run("plan " + simple() + " --release stick --json");
  ASSERT_EQ(rel.code, 0) << rel.err;
  const auto j = nlohmann::json::parse(rel.out);
  EXPECT_EQ(j["cost"], 7);
  // Splits from the root down.
  EXPECT_EQ(j["plans"][0]["steps"][0]["parent"].size(), 4u);
  const Outcome rec = run("plan " + simple() + " --from 'cap+stick,receptacle,handle' --json");
  ASSERT_EQ(rec.code, 0) << rec.err;
  EXPECT_EQ(nlohmann::json::parse(rec.out)["cost"], 11);
  const Outcome k = run("plan " + simple() + " --k 3 --json");
  ASSERT_EQ(k.code, 0) << k.err;
  const auto kj = nlohmann::json::parse(k.out);
  ASSERT_EQ(kj["plans"].size(), 3u);
  EXPECT_EQ(kj["plans"][2]["cost"], 12);
  const Outcome seq = run("plan " + simple() + " --sequences --json");
  ASSERT_EQ(seq.code, 0) << seq.err;
  EXPECT_EQ(nlohmann::json::parse(seq.out)["plans"][0]["sequences"].size(), 1u);
}

TEST(CliPlan, BadConfigurationsAndPartsExitTwo) {
  const Outcome notNode = run("plan " + simple() + " --from 'cap+handle,stick,receptacle'");
  EXPECT_EQ(notNode.code, 2);
  EXPECT_NE(notNode.err.find("not a node of the AND/OR graph"), std::string::npos) << notNode.err;
  EXPECT_NE(notNode.err.find("cap+handle"), std::string::npos) << notNode.err;
  const Outcome missing = run("plan " + simple() + " --from 'cap,stick,receptacle'");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("leaves out handle"), std::string::npos) << missing.err;
  const Outcome part = run("plan " + simple() + " --release knob");
  EXPECT_EQ(part.code, 2);
  EXPECT_NE(part.err.find("unknown part \"knob\""), std::string::npos) << part.err;
  const Outcome both = run("plan " + simple() + " --release cap --from cap,stick,receptacle,handle");
  EXPECT_EQ(both.code, 2);
}

TEST(CliPlan, NoPlanExitsThreeWithAReason) {
  const std::string d = simpleForbidding({"cap|stick+receptacle+handle", "handle|cap+stick+receptacle",
                                          "cap+stick|receptacle+handle", "cap+receptacle|stick+handle"});
  const Outcome r = run("plan " + d + " --json");
  EXPECT_EQ(r.code, 3) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "no-plan");
  EXPECT_FALSE(j["reason"].get<std::string>().empty());
  // Without --json, the reason once, on standard error.
  const Outcome text = run("plan " + d);
  EXPECT_EQ(text.code, 3);
  EXPECT_EQ(text.out, "");
  EXPECT_EQ(text.err.find("no best assembly plan"), text.err.rfind("no best assembly plan")) << text.err;
  EXPECT_NE(text.err.find("no best assembly plan"), std::string::npos) << text.err;
}


TEST(CliSchedule, JsonFollowsTheContract) {
  const Outcome r = run("schedule " + simple() + " --json --online");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["arms"], 2);
  ASSERT_EQ(j["orders"].size(), 24u);
  double sum[3] = {0, 0, 0};
  const char* names[3] = {"fixed", "precedence", "andor"};
  for (const auto& o : j["orders"]) {
    EXPECT_EQ(o["order"].size(), 4u);
    for (int k = 0; k < 3; ++k) {
      const int v = o[names[k]].get<int>();
      EXPECT_GE(v, 7);  // 4 acquires and 3 mates at least
      EXPECT_EQ(v % 2, 1);  // buffers and retrieves come in pairs
      EXPECT_GE(o["online"][names[k]].get<int>(), v);
      sum[k] += v;
    }
    EXPECT_LE(o["andor"].get<int>(), o["fixed"].get<int>());
  }
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(j["average"][names[k]].get<double>(), sum[k] / 24);
  EXPECT_TRUE(j["average"]["online"].contains("andor"));
  EXPECT_EQ(j["orders"][0]["order"], nlohmann::json::parse(R"(["cap", "stick", "receptacle", "handle"])"));
}

TEST(CliSchedule, GivenSequenceDiagramAndOrder) {
  const Outcome r = run("schedule " + simple() +
                        " --fixed 'cap|receptacle; cap+receptacle|stick; cap+receptacle+stick|handle'"
                        " --precedence 'cap-receptacle; receptacle-handle; stick-receptacle'"
                        " --orders 'handle,stick,receptacle,cap' --json --actions");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["orders"].size(), 1u);
  const auto& o = j["orders"][0];
  EXPECT_EQ(o["fixed"], 11);
  EXPECT_EQ(o["precedence"], 9);
  EXPECT_EQ(o["andor"], 7);
  EXPECT_EQ(o["actions"]["andor"].size(), 7u);
  EXPECT_EQ(o["actions"]["fixed"].size(), 11u);
  EXPECT_EQ(o["actions"]["andor"][2], "mate stick|handle");
  const Outcome plain = run("schedule " + simple() + " --orders 'handle,stick,receptacle,cap' --actions");
  EXPECT_EQ(plain.code, 0);
  EXPECT_NE(plain.out.find("andor: acquire handle; acquire stick; mate stick|handle;"), std::string::npos)
      << plain.out;
}

TEST(CliSchedule, RepresentationThatCannotFinishIsNullWithAReason) {
  const Outcome r = run("schedule " + simple() + " --precedence cap-receptacle --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& o : j["orders"]) {
    EXPECT_TRUE(o["precedence"].is_null());
    EXPECT_NE(o["reasons"]["precedence"].get<std::string>().find("stop at cap+receptacle, stick, handle"),
              std::string::npos);
    EXPECT_TRUE(o["andor"].is_number());
  }
  EXPECT_TRUE(j["average"]["precedence"].is_null());
  // A ternary mate with two manipulators.
  const Outcome t = run("schedule --synthetic complete:3 --max-arity 3 --fixed 'p1|p2|p3' --json");
  ASSERT_EQ(t.code, 0) << t.err;
  const auto k = nlohmann::json::parse(t.out);
  EXPECT_TRUE(k["orders"][0]["fixed"].is_null());
  EXPECT_NE(k["orders"][0]["reasons"]["fixed"].get<std::string>().find("2 manipulators"), std::string::npos);
  const Outcome three = run("schedule --synthetic complete:3 --max-arity 3 --fixed 'p1|p2|p3' --arms 3 --json");
  EXPECT_EQ(nlohmann::json::parse(three.out)["orders"][0]["fixed"], 4);  // three acquires, one mate
}

TEST(CliSchedule, BadInputExitsTwoNamingTheProblem) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--fixed 'cap|stick; cap+stick|handle'", "--fixed: mate 2 \"cap+stick|handle\": not a hyperarc"},
      {"--fixed 'cap|receptacle'", "must assemble the whole product"},
      {"--precedence 'cap-bolt'", "unknown liaison \"cap-bolt\""},
      {"--precedence 'cap-receptacle < stick-receptacle < cap-receptacle'", "cycle"},
      {"--orders 'cap,stick'", "--orders: order 1 \"cap,stick\": the order leaves out receptacle+handle"},
      {"--orders sample:0:3", "K must be 1 to"},
      {"--arms 1", "--arms"},
      {"--arms 9", "--arms"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome r = run("schedule " + simple() + " " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
  const Outcome big = run("schedule --synthetic chain:10 --orders all");
  EXPECT_EQ(big.code, 2);
  EXPECT_NE(big.err.find("use sample:K:SEED"), std::string::npos) << big.err;
  const Outcome many = run("schedule --synthetic complete:9 --orders sample:3:1 --max-states 1000");
  EXPECT_EQ(many.code, 2);
  EXPECT_NE(many.err.find("raise --max-states"), std::string::npos) << many.err;
}

TEST(CliSchedule, SampledOrdersAreReproducible) {
  const Outcome a = run("schedule --synthetic chain:12 --orders sample:20:4 --json");
  const Outcome b = run("schedule --synthetic chain:12 --orders sample:20:4 --json");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(nlohmann::json::parse(a.out)["orders"].size(), 20u);
  const Outcome plain = run("schedule --synthetic chain:12");
  EXPECT_EQ(plain.code, 0) << plain.err;
  EXPECT_NE(plain.out.find("1000 arrival orders (sample:1000:1)"), std::string::npos) << plain.out;
}
// A mesh exported inside out is turned the right way out with a warning,
// and the product plans exactly as with the mesh the right way round.
TEST(Cli, InsideOutMeshIsTurnedWithAWarning) {
  const auto dir = test::tempDir();
  std::filesystem::copy(test::simpleProductDir(), dir / "pen", std::filesystem::copy_options::recursive);
  std::istringstream in(test::readFile(dir / "pen/meshes/cap.obj"));
  std::string flipped;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("f ", 0) == 0) {
      std::istringstream f(line.substr(2));
      std::string a, b, c;
      f >> a >> b >> c;
      line = "f " + a + " " + c + " " + b;
    }
    flipped += line + "\n";
  }
  test::writeFile(dir / "pen/meshes/cap.obj", flipped);
  const Outcome turned = run("plan " + (dir / "pen").string() + " --json");
  const Outcome plain = run("plan " + test::simpleProductDir().string() + " --json");
  ASSERT_EQ(turned.code, 0) << turned.err;
  EXPECT_EQ(turned.err, "asmplan: warning: " + (dir / "pen/product.json").string() +
                            ": parts[0].mesh: mesh \"meshes/cap.obj\": it was inside out (its triangles faced "
                            "inward): turned the right way out\n");
  EXPECT_EQ(turned.out, plain.out);
  EXPECT_EQ(plain.err, "");
}

// --time-limit: the orders scheduled in time are the result, said to be
// partial; the averages are over those orders. Without a limit, all.
// Every committed CAD example imports into a product that plans, the
// gearbox with its two subassemblies from the file's tree kept.
TEST(Cli, CadExamplesImportIntoProductsThatPlan) {
  const auto dir = test::tempDir();
  for (const char* file : {"simple.step", "bracket.step", "nested.step", "simple.igs"}) {
    const std::string out = (dir / file).string();
    const Outcome r = run("import " + (test::sourceRoot() / "assets/products/step" / file).string() + " --out " + out);
    EXPECT_EQ(r.code, 0) << file << ": " << r.err;
    EXPECT_NE(r.out.find("check: it plans"), std::string::npos) << file << ": " << r.out;
  }
  const auto gearbox = nlohmann::json::parse(test::readFile(dir / "nested.step" / "product.json"));
  ASSERT_TRUE(gearbox.contains("subassemblies"));
  EXPECT_EQ(gearbox["subassemblies"].size(), 2u) << gearbox["subassemblies"].dump();
}

// A build whose bound is large says so before it starts, with how to bound
// it; a small one says nothing.
TEST(Cli, LargeBuildSaysSoUpFront) {
  const Outcome r = run("count --synthetic random:30:2:1 --time-limit 0.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("random:30:2:1: a large build ahead: up to about 2e+06 subassemblies"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--time-limit SECONDS bounds it"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the time limit of 0.5 s ran out"), std::string::npos) << r.err;
  EXPECT_EQ(run("count --synthetic chain:60").err, "");
}

// A product too large to build flat that a greedy disassembly cannot take
// apart is refused with the parts to look at before clustering.
TEST(Cli, RefusedProductNamesWhereItIsStuck) {
  const auto dir = test::tempDir();
  test::writeChain(dir, test::gluedChainSplits());
  const Outcome r = run("plan " + (dir / "chain").string() + " --max-splits 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("(--max-splits). Before clustering, look at b+c: every order of taking off what can leave"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("declares that split infeasible (glued)"), std::string::npos) << r.err;
  const Outcome simple = run("plan " + test::simpleProductDir().string() + " --max-splits 1");
  EXPECT_EQ(simple.code, 2);
  EXPECT_EQ(simple.err.find("Before clustering"), std::string::npos) << "it comes apart: " << simple.err;
  EXPECT_NE(simple.err.find("Plan it in subassemblies"), std::string::npos) << simple.err;
}

TEST(CliSchedule, TimeLimitGivesThePartialResultAsSuch) {
  const Outcome r = run("schedule --synthetic complete:9 --orders sample:5000:1 --time-limit 1 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("partial")) << r.out.substr(0, 400);
  const auto done = j["partial"]["orders_done"].get<std::size_t>();
  EXPECT_GE(done, 1u);
  EXPECT_LT(done, 5000u);
  EXPECT_EQ(j["partial"]["orders_requested"], 5000);
  EXPECT_EQ(j["orders"].size(), done);
  double sum = 0;
  for (const auto& o : j["orders"]) sum += o["andor"].get<double>();
  EXPECT_NEAR(j["average"]["andor"].get<double>(), sum / static_cast<double>(done), 1e-9);
  const Outcome text = run("schedule --synthetic complete:9 --orders sample:5000:1 --time-limit 1");
  EXPECT_NE(text.out.find("partial result: the time limit of 1 s ran out after "), std::string::npos) << text.out;
  const Outcome whole = run("schedule --synthetic chain:5 --time-limit 60 --json");
  ASSERT_EQ(whole.code, 0) << whole.err;
  EXPECT_FALSE(nlohmann::json::parse(whole.out).contains("partial"));
}

// The blocking relation as the planner computes it: the JSON contract, the
// same answer for a direction asked alone as among all the candidates, and
// what the simple product's geometry says (the cap on top at +z, the handle
// at the bottom, the stick inside the receptacle, seated in both).
TEST(CliBlocking, RelationOfTheSimpleProduct) {
  const Outcome all = run("blocking " + simple() + " --json");
  ASSERT_EQ(all.code, 0) << all.err;
  const auto j = nlohmann::json::parse(all.out);
  ASSERT_EQ(j["directions"].size(), 6u);  // the six axis directions (the joints' axes are among them)
  for (const auto& d : j["directions"]) {
    ASSERT_EQ(d["blocked_by"].size(), 4u);
    ASSERT_EQ(d["vector"].size(), 3u);
  }
  auto blockedBy = [](const nlohmann::json& doc, const std::string& dir, const std::string& part) {
    for (const auto& d : doc["directions"])
      if (d["name"] == dir) return d["blocked_by"][part].get<std::vector<std::string>>();
    return std::vector<std::string>{"no such direction"};
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(blockedBy(j, "+z", "cap"), V{});                // nothing above the cap
  EXPECT_EQ(blockedBy(j, "+z", "stick"), V{"cap"});         // its top end sits in the cap's socket
  EXPECT_EQ(blockedBy(j, "-z", "handle"), V{});             // nothing below the handle
  EXPECT_EQ(blockedBy(j, "-z", "stick"), V{"handle"});
  EXPECT_EQ(blockedBy(j, "+z", "handle"), (V{"cap", "stick", "receptacle"}));
  EXPECT_EQ(blockedBy(j, "+x", "stick"), (V{"cap", "receptacle", "handle"}));  // trapped sideways
  // Asked alone, a direction gives the same relation.
  const Outcome one = run("blocking " + simple() + " --directions \"-z,+x\" --json");
  ASSERT_EQ(one.code, 0) << one.err;
  const auto k = nlohmann::json::parse(one.out);
  ASSERT_EQ(k["directions"].size(), 2u);
  EXPECT_EQ(k["directions"][0]["name"], "-z");
  for (const std::string part : {"cap", "stick", "receptacle", "handle"}) {
    EXPECT_EQ(blockedBy(k, "-z", part), blockedBy(j, "-z", part)) << part;
    EXPECT_EQ(blockedBy(k, "+x", part), blockedBy(j, "+x", part)) << part;
  }
  const Outcome text = run("blocking " + simple() + " --directions +z");
  EXPECT_NE(text.out.find("  handle: blocked by cap, stick, receptacle"), std::string::npos) << text.out;
}

TEST(CliBlocking, BadDirectionsAndNoGeometryExitTwo) {
  for (const std::string dirs : {"+w", "(1,0)", "(0,0,0)", "(1,a,0)", "+x,,+y"}) {
    const Outcome r = run("blocking " + simple() + " --directions \"" + dirs + "\"");
    EXPECT_EQ(r.code, 2) << dirs;
    EXPECT_NE(r.err.find("--directions"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  const Outcome r = run("blocking --synthetic chain:4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no geometry"), std::string::npos) << r.err;
}

// Two boxes as the groups of one OBJ file.
std::string twoBoxObj() {
  std::string out;
  int base = 0;
  for (const auto& [name, x0] : std::vector<std::pair<std::string, double>>{{"left", 0}, {"right", 10}}) {
    out += "o " + name + "\n";
    for (int k = 0; k < 8; ++k)
      out += "v " + std::to_string(x0 + (k & 1 ? 10 : 0)) + " " + std::to_string(k & 2 ? 10 : 0) + " " +
             std::to_string(k & 4 ? 10 : 0) + "\n";
    // Faces as quads, counter-clockwise from outside (vertex k: x bit 1, y bit 2, z bit 4).
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      out += "f";
      for (int v : q) out += " " + std::to_string(base + v + 1);
      out += "\n";
    }
    base += 8;
  }
  return out;
}

TEST(CliImport, OneFileWithAPartPerGroup) {
  const auto dir = test::tempDir();
  test::writeFile(dir / "boxes.obj", twoBoxObj());
  const Outcome r = run("import " + (dir / "boxes.obj").string() + " --out " + (dir / "p").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::readFile(dir / "p" / "product.json"));
  ASSERT_EQ(j["parts"].size(), 2u);
  EXPECT_EQ(j["parts"][0]["name"], "left");
  EXPECT_EQ(j["parts"][1]["mesh"], "meshes/right.stl");
  ASSERT_EQ(j["liaisons"].size(), 1u);
  EXPECT_EQ(j["liaisons"][0]["joint"]["type"], "planar");
  EXPECT_EQ(run("plan " + (dir / "p").string()).code, 0);  // the written STL files load back and plan
}

// Import from a folder of meshes: two boxes side by side touch on a plane
// across x (a planar liaison, placed), a third box far away makes a second
// component; the product reads back and plans; errors change nothing.
TEST(CliImport, BoxesSideBySide) {
  const auto dir = test::tempDir();
  test::writeFile(dir / "meshes" / "left.stl", boxStl({0, 0, 0}, {10, 10, 10}));
  test::writeFile(dir / "meshes" / "right.stl", boxStl({10, 0, 0}, {20, 10, 10}));
  const Outcome r = run("import " + (dir / "meshes").string() + " --out " + (dir / "p").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 parts, 1 liaisons"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(test::readFile(dir / "p" / "product.json"));
  ASSERT_EQ(j["liaisons"].size(), 1u);
  EXPECT_EQ(j["liaisons"][0]["joint"]["type"], "planar");
  EXPECT_EQ(std::abs(j["liaisons"][0]["joint"]["normal"][0].get<double>()), 1.0);
  EXPECT_EQ(j["liaisons"][0]["operation"], "place");
  EXPECT_TRUE(j["liaisons"][0]["detected"]["review"].get<bool>());
  EXPECT_TRUE(std::filesystem::exists(dir / "p" / "meshes" / "left.stl"));
  const Outcome plan = run("plan " + (dir / "p").string() + " --json");
  EXPECT_EQ(plan.code, 0) << plan.err;
  // Into an existing folder: refused, the folder untouched; --replace only for a product.
  const Outcome again = run("import " + (dir / "meshes").string() + " --out " + (dir / "p").string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("already exists"), std::string::npos) << again.err;
  EXPECT_EQ(run("import " + (dir / "meshes").string() + " --out " + (dir / "p").string() + " --replace").code, 0);
  const Outcome notProduct = run("import " + (dir / "meshes").string() + " --out " + (dir / "meshes").string() + " --replace");
  EXPECT_EQ(notProduct.code, 2);
  EXPECT_TRUE(std::filesystem::exists(dir / "meshes" / "right.stl"));
  // A box far away: two components, reported.
  test::writeFile(dir / "meshes" / "far.stl", boxStl({100, 0, 0}, {110, 10, 10}));
  const Outcome split = run("import " + (dir / "meshes").string() + " --out " + (dir / "q").string());
  EXPECT_EQ(split.code, 3) << split.err;  // written, but no plan can join them
  EXPECT_NE(split.out.find("not connected: 2 components"), std::string::npos) << split.out;
  EXPECT_NE(split.out.find("far and right, 80 mm apart"), std::string::npos) << split.out;
  EXPECT_NE(split.out.find("--tolerance 80.8"), std::string::npos) << split.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "q" / "product.json"));
  // Bad sources: exit 2, nothing written, no temporary folder left.
  EXPECT_EQ(run("import " + (dir / "none").string() + " --out " + (dir / "r").string()).code, 2);
  test::writeFile(dir / "bad" / "x.stl", "solid nothing\nendsolid nothing\n");
  const Outcome bad = run("import " + (dir / "bad").string() + " --out " + (dir / "r").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("x.stl"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "r"));
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
}

// The shared objects a command loads (the dynamic loader's own report):
// the planning module reads plain OBJ meshes without assimp, and opens the
// assimp module (app/AssimpOnDemand.cpp) at the first mesh it cannot read
// itself, whose errors then read as any mesh error.
std::string loadedObjects(const std::string& args) {
  const auto dir = test::tempDir();
  const Outcome r = run(args, "LD_DEBUG=files LD_DEBUG_OUTPUT=" + (dir / "ld").string());
  EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
  std::string all;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().rfind("ld.", 0) == 0) all += test::readFile(e.path());
  return all;
}

TEST(CliModules, AssimpIsLoadedOnlyForTheMeshesThatNeedIt) {
  const std::string plain = loadedObjects("count " + test::simple() + " --json");
  EXPECT_NE(plain.find("asmplan-plan.so"), std::string::npos);
  EXPECT_EQ(plain.find("libassimp"), std::string::npos) << "the simple product's meshes are plain OBJ files";
  EXPECT_EQ(plain.find("asmplan-assimp.so"), std::string::npos);
  EXPECT_EQ(plain.find("libOSMesa"), std::string::npos);
  EXPECT_EQ(loadedObjects("--help").find("libassimp"), std::string::npos);
  const auto dir = test::tempDir();
  test::writeFile(dir / "meshes" / "left.stl", boxStl({0, 0, 0}, {10, 10, 10}));
  test::writeFile(dir / "meshes" / "right.stl", boxStl({10, 0, 0}, {20, 10, 10}));
  ASSERT_EQ(run("import " + (dir / "meshes").string() + " --out " + (dir / "p").string()).code, 0);
  const std::string stl = loadedObjects("count " + (dir / "p").string() + " --json");
  EXPECT_NE(stl.find("asmplan-assimp.so"), std::string::npos);
  EXPECT_NE(stl.find("libassimp"), std::string::npos);
  // An STL file assimp cannot read: its message, exit code 2.
  test::writeFile(dir / "p" / "meshes" / "left.stl", "solid x\nendsolid x\n");
  const Outcome bad = run("count " + (dir / "p").string());
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("mesh \"meshes/left.stl\": cannot read the mesh"), std::string::npos) << bad.err;
}

// The blocking relation runs without FCL (core/mesh/FrameTree): count and
// blocking never load it; import asks FCL for the contacts, through the FCL
// module (app/FclOnDemand.cpp).
TEST(CliModules, FclIsLoadedOnlyForTheQueriesThatNeedIt) {
  for (const std::string& args : {"count " + test::simple() + " --json", "blocking " + test::simple(), std::string("--help")}) {
    const std::string objects = loadedObjects(args);
    EXPECT_EQ(objects.find("libfcl"), std::string::npos) << args;
    EXPECT_EQ(objects.find("asmplan-fcl.so"), std::string::npos) << args;
  }
  const auto dir = test::tempDir();
  test::writeFile(dir / "meshes" / "left.stl", boxStl({0, 0, 0}, {10, 10, 10}));
  test::writeFile(dir / "meshes" / "right.stl", boxStl({10, 0, 0}, {20, 10, 10}));
  const std::string import = loadedObjects("import " + (dir / "meshes").string() + " --out " + (dir / "p").string());
  EXPECT_NE(import.find("asmplan-fcl.so"), std::string::npos);
  EXPECT_NE(import.find("libfcl"), std::string::npos);
}

}  // namespace
}  // namespace asmplan
