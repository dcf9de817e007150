// The command line's conventions, as a user who knows other tools expects
// them: --version, -o, --out -, "did you mean", ids as printed, number
// errors in the user's words, help with the command's own options first,
// a mesh given as a product, JSON syntax hints, missing output folders,
// the parts list, the bash completion and the man page.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/support/ClosestName.hpp"
#include "tests/app/CliRun.hpp"

namespace asmplan {
namespace {

using test::Outcome;
using test::run;

std::string quotedSimple() { return "'" + test::simpleProductDir().string() + "'"; }
// The build folder: the binary is its bin/asmplan.
std::filesystem::path buildDir() { return std::filesystem::path(ASMPLAN_BINARY).parent_path().parent_path(); }

TEST(CliConventions, VersionFlags) {
  for (const char* flag : {"--version", "-V"}) {
    const Outcome v = run(flag);
    EXPECT_EQ(v.code, 0) << flag;
    // "asmplan X.Y.Z" (no std::regex: GCC 12 warns inside it under the sanitizers).
    const std::string number = v.out.rfind("asmplan ", 0) == 0 && v.out.size() > 9 && v.out.back() == '\n'
                                   ? v.out.substr(8, v.out.size() - 9)
                                   : "";
    EXPECT_EQ(std::count(number.begin(), number.end(), '.'), 2) << v.out;
    EXPECT_EQ(number.find_first_not_of("0123456789."), std::string::npos) << v.out;
    EXPECT_FALSE(number.empty()) << v.out;
  }
}

TEST(CliConventions, ShortOutAndStandardOutput) {
  const auto dir = test::tempDir();
  const Outcome o = run("render " + quotedSimple() + " --tree best -o '" + (dir / "t.svg").string() + "'");
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "t.svg"));
  // PNG (the default without an extension), SVG and DOT to standard output:
  // the bytes alone, nothing else on it.
  const Outcome png = run("render " + quotedSimple() + " --tree best --out -");
  EXPECT_EQ(png.code, 0) << png.err;
  EXPECT_EQ(png.out.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const Outcome svg = run("render " + quotedSimple() + " --tree best --format svg -o -");
  EXPECT_EQ(svg.out.rfind("<?xml", 0), 0u) << svg.out.substr(0, 80);
  const Outcome dot = run("render " + quotedSimple() + " --format dot -o -");
  EXPECT_NE(dot.out.find("digraph"), std::string::npos) << dot.out.substr(0, 80);
  const Outcome json = run("graph " + quotedSimple() + " --out -");
  EXPECT_EQ(json.code, 0) << json.err;
  EXPECT_EQ(nlohmann::json::parse(json.out)["counts"]["nodes"], 12) << json.out.substr(0, 200);
  EXPECT_FALSE(std::filesystem::exists("-"));
}

TEST(CliConventions, MissingOutputFoldersAreCreatedAndRemovedOnFailure) {
  const auto dir = test::tempDir();
  const Outcome made = run("render " + quotedSimple() + " --tree best --out '" + (dir / "a/b/tree.png").string() + "'");
  EXPECT_EQ(made.code, 0) << made.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "a/b/tree.png"));
  const Outcome graph = run("graph " + quotedSimple() + " --out '" + (dir / "c/graph.json").string() + "'");
  EXPECT_EQ(graph.code, 0) << graph.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "c/graph.json"));
  // A file where a folder should be: refused before anything is computed.
  test::writeFile(dir / "file", "x");
  const Outcome blocked = run("graph " + quotedSimple() + " --out '" + (dir / "file/sub/graph.json").string() + "'");
  EXPECT_EQ(blocked.code, 2);
  EXPECT_NE(blocked.err.find("file is a file, not a folder"), std::string::npos) << blocked.err;
  // A run that fails while it writes leaves no folder it created: a file
  // size limit of 1 KiB stops the write.
  const std::string limited = "bash -c \"trap '' XFSZ; ulimit -f 1; " + std::string(ASMPLAN_BINARY) + " graph " +
                              quotedSimple() + " --out '" + (dir / "new/deeper/graph.json").string() + "'\" 2> '" +
                              (dir / "err").string() + "'";
  EXPECT_NE(std::system(limited.c_str()), 0);
  EXPECT_NE(test::readFile(dir / "err").find("writing failed (disk full?)"), std::string::npos)
      << test::readFile(dir / "err");
  EXPECT_FALSE(std::filesystem::exists(dir / "new"));
}

TEST(CliConventions, DidYouMean) {
  const Outcome command = run("grpah " + quotedSimple());
  EXPECT_EQ(command.code, 2);
  EXPECT_NE(command.err.find("unknown command \"grpah\": did you mean \"graph\"?"), std::string::npos) << command.err;
  const Outcome option = run("render " + quotedSimple() + " --hilight best --out x.png");
  EXPECT_EQ(option.code, 2);
  EXPECT_EQ(option.err, "asmplan: render has no option --hilight: did you mean --highlight? (see asmplan render --help)\n");
  const Outcome far = run("plan " + quotedSimple() + " --fast");
  EXPECT_EQ(far.err, "asmplan: plan has no option --fast (see asmplan plan --help)\n");
  const Outcome part = run("explain " + quotedSimple() + " --split 'stik|cap'");
  EXPECT_EQ(part.code, 2);
  EXPECT_NE(part.err.find("unknown part \"stik\" in \"stik\" (did you mean \"stick\"?)"), std::string::npos) << part.err;
  const Outcome unknown = run("plan " + quotedSimple() + " --release lid");
  EXPECT_NE(unknown.err.find("(the parts: cap, stick, receptacle, handle)"), std::string::npos) << unknown.err;
}

TEST(CliConventions, ClosestNameIsNearAndNeverFar) {
  const std::vector<std::string> parts{"cap", "stick", "receptacle", "handle"};
  EXPECT_EQ(closestName("stik", parts), "stick");
  EXPECT_EQ(closestName("receptical", parts), "receptacle");
  EXPECT_EQ(closestName("Handle", parts), "handle");
  EXPECT_EQ(closestName("sitck", parts), "stick");  // two letters swapped: one edit
  EXPECT_EQ(closestName("lid", parts), "");
  EXPECT_EQ(closestName("recep", parts), "receptacle");  // a prefix
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
  EXPECT_EQ(editDistance("", "abc"), 3);
}

TEST(CliConventions, PartsListsNamesAsOtherCommandsTakeThem) {
  const Outcome text = run("parts " + quotedSimple());
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("simple: 4 parts"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  stick  meshes/stick.obj"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("liaisons: receptacle (cylindrical, insert), cap (spherical, place)"), std::string::npos)
      << text.out;
  const Outcome json = run("parts " + quotedSimple() + " --json");
  const auto j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j["parts"].size(), 4u);
  EXPECT_EQ(j["parts"][2]["name"], "receptacle");
  EXPECT_EQ(j["parts"][2]["liaisons"].size(), 3u);
}

TEST(CliConventions, HyperarcIdsAsPrinted) {
  // The ids as plan prints them (h...) and bare give the same tree.
  const Outcome plan = run("plan " + quotedSimple() + " --json");
  ASSERT_EQ(plan.code, 0) << plan.err;
  std::string ids, bare;
  const nlohmann::json j = nlohmann::json::parse(plan.out);
  for (const auto& h : j["plans"][0]["hyperarcs"]) {
    ids += (ids.empty() ? "h" : ",h") + std::to_string(h.get<int>());
    bare += (bare.empty() ? "" : ",") + std::to_string(h.get<int>());
  }
  const auto dir = test::tempDir();
  const Outcome withH = run("render " + quotedSimple() + " --tree tree:" + ids + " --format dot -o -");
  const Outcome without = run("render " + quotedSimple() + " --tree tree:" + bare + " --format dot -o -");
  EXPECT_EQ(withH.code, 0) << withH.err;
  EXPECT_EQ(withH.out, without.out);
  const Outcome bad = run("render " + quotedSimple() + " --tree tree:h0,hx --format dot -o -");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("hyperarc ids are h7 or 7, separated by ',', got \"hx\""), std::string::npos) << bad.err;
}

TEST(CliConventions, OneBestPlanInEveryCommand) {
  // The bolted plates tie (36 optimal trees): plan, plan --all, plan --k and
  // render --tree best all take the same tree as plan 1.
  const auto dir = test::tempDir();
  const std::string bolted = "'" + (dir / "bolted").string() + "'";
  const Outcome imported = run("import '" + (test::sourceRoot() / "assets/products/bolted").string() + "' --out " + bolted);
  ASSERT_EQ(imported.code, 0) << imported.err;
  auto firstTree = [&](const std::string& args) {
    const Outcome o = run("plan " + bolted + " --json " + args);
    EXPECT_EQ(o.code, 0) << o.err;
    return nlohmann::json::parse(o.out)["plans"][0]["hyperarcs"].get<std::vector<int>>();
  };
  const std::vector<int> best = firstTree("");
  EXPECT_EQ(firstTree("--all"), best);
  EXPECT_EQ(firstTree("--k 3"), best);
  const Outcome all = run("plan " + bolted + " --all --json");
  EXPECT_GT(std::stoi(nlohmann::json::parse(all.out)["optimal_trees"].get<std::string>()), 1) << "ties";
  std::string ids;
  for (int h : best) ids += (ids.empty() ? "tree:h" : ",h") + std::to_string(h);
  const Outcome drawnBest = run("render " + bolted + " --tree best --no-thumbnails --format dot -o -");
  const Outcome drawnTree = run("render " + bolted + " --tree " + ids + " --no-thumbnails --format dot -o -");
  EXPECT_EQ(drawnBest.code, 0) << drawnBest.err;
  // The same cards and arcs; only the title names the selection.
  auto body = [](const std::string& dot) {
    std::string out;
    std::istringstream in(dot);
    for (std::string line; std::getline(in, line);)
      if (line.find("label=") == std::string::npos || line.find("->") != std::string::npos) out += line + "\n";
    return out;
  };
  EXPECT_EQ(body(drawnBest.out), body(drawnTree.out));
}

TEST(CliConventions, PlanJsonCarriesEachStepsMotion) {
  const Outcome o = run("plan " + quotedSimple() + " --json");
  const nlohmann::json step = nlohmann::json::parse(o.out)["plans"][0]["steps"][0];
  EXPECT_EQ(step["moving"], nlohmann::json::array({"handle"}));
  EXPECT_EQ(step["travel"], nlohmann::json::array({0.0, 0.0, 1.0}));
  EXPECT_TRUE(step.contains("screw"));
  EXPECT_EQ(step["poses"][0]["after"]["translation"], nlohmann::json::array({0.0, 0.0, 0.0}));
  EXPECT_LT(step["poses"][0]["before"]["translation"][2].get<double>(), -10);
  const Outcome release = run("plan " + quotedSimple() + " --release stick --json");
  bool aside = false;
  const nlohmann::json released = nlohmann::json::parse(release.out);
  for (const auto& s : released["plans"][0]["steps"]) aside = aside || s.contains("aside");
  EXPECT_TRUE(aside) << release.out.substr(0, 400);
}

TEST(CliConventions, NumberErrorsInTheUsersWords) {
  const std::string a = "animate " + quotedSimple() + " --out x.mp4 ";
  EXPECT_EQ(run(a + "--width abc").err, "asmplan: --width: not a number: abc (see asmplan animate --help)\n");
  EXPECT_EQ(run(a + "--width 2.5").err, "asmplan: --width: not a whole number: 2.5 (see asmplan animate --help)\n");
  EXPECT_EQ(run(a + "--fps 0").err, "asmplan: --fps: must be from 1 to 120, got 0 (see asmplan animate --help)\n");
  EXPECT_EQ(run(a + "--duration-scale 20").err,
            "asmplan: --duration-scale: must be from 0.1 to 10, got 20 (see asmplan animate --help)\n");
  EXPECT_EQ(run("plan " + quotedSimple() + " --max-memory lots").err,
            "asmplan: --max-memory: not a size: lots (write 8G, 512M, or a number of bytes) (see asmplan plan --help)\n");
  EXPECT_EQ(run("plan " + quotedSimple() + " --max-splits 0").err,
            "asmplan: --max-splits: must be at least 1, got 0 (see asmplan plan --help)\n");
  EXPECT_EQ(run("plan " + quotedSimple() + " --max-memory 1.5G").code, 0);
}

TEST(CliConventions, HelpShowsTheCommandsOwnOptionsFirstAndTheLimitsInOneGroup) {
  const Outcome help = run("plan --help");
  EXPECT_EQ(help.code, 0);
  const std::size_t own = help.out.find("--release"), limits = help.out.find("Limits of the graph build:");
  ASSERT_NE(own, std::string::npos) << help.out;
  ASSERT_NE(limits, std::string::npos) << help.out;
  EXPECT_LT(own, limits);
  EXPECT_GT(help.out.find("--max-nodes"), limits);
  EXPECT_EQ(help.out.find("kb(=1024b)"), std::string::npos) << "CLI11's size syntax is not shown";
  EXPECT_EQ(help.out.find("--fps"), std::string::npos) << "animate's option, not plan's";
}

TEST(CliConventions, AMeshOrCadFileGivenAsAProductSaysToImportIt) {
  const Outcome mesh = run("graph '" + (test::simpleProductDir() / "meshes/cap.obj").string() + "'");
  EXPECT_EQ(mesh.code, 2);
  EXPECT_NE(mesh.err.find("cap.obj: is a mesh file, not a product: asmplan import "), std::string::npos) << mesh.err;
  const Outcome cad = run("plan '" + (test::sourceRoot() / "assets/products/step/bracket.step").string() + "'");
  EXPECT_NE(cad.err.find("is a CAD file, not a product"), std::string::npos) << cad.err;
  const auto dir = test::tempDir();
  std::filesystem::copy(test::simpleProductDir() / "meshes", dir / "meshes");
  const Outcome folder = run("graph '" + (dir / "meshes").string() + "'");
  EXPECT_NE(folder.err.find("the folder has no product.json: it holds meshes, of which asmplan import"),
            std::string::npos)
      << folder.err;
}

TEST(CliConventions, AFolderNamedMeshesGivesTheProductTheNameAboveIt) {
  const auto dir = test::tempDir();
  std::filesystem::create_directories(dir / "lamp");
  std::filesystem::copy(test::simpleProductDir() / "meshes", dir / "lamp" / "meshes");
  const Outcome o = run("import '" + (dir / "lamp" / "meshes").string() + "' --out '" + (dir / "out").string() + "'");
  // Imported, whether or not the guessed liaisons plan (exit 3 says they do not).
  ASSERT_TRUE(o.code == 0 || o.code == 3) << o.err;
  EXPECT_EQ(nlohmann::json::parse(test::readFile(dir / "out" / "product.json"))["name"], "lamp");
}

TEST(CliConventions, JsonSyntaxErrorsNameTheLikelyCause) {
  const auto dir = test::tempDir();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"{\"name\": \"x\", \"parts\": [{\"name\": \"a\"},\n]}", "line 1, column 38: malformed JSON: a comma before ']'"},
      {"{\"name\": \"x\",}", "line 1, column 13: malformed JSON: a comma before '}'"},
      {"{name: \"x\"}", "line 1, column 2: malformed JSON: keys are written in double quotes"},
      {"{\"name\": lamp}", "line 1, column 10: malformed JSON: text is written in double quotes"},
      {"{\"name\": \"lamp\n\"}", "malformed JSON: a string is not closed on its line"},
  };
  for (const auto& [text, expected] : cases) {
    test::writeFile(dir / "product.json", text);
    const Outcome o = run("graph '" + dir.string() + "'");
    EXPECT_EQ(o.code, 2) << text;
    EXPECT_NE(o.err.find(expected), std::string::npos) << text << "\n" << o.err;
  }
}

TEST(CliConventions, SyntheticSizesBeyondMemoryAreRefusedUpFront) {
  for (const char* family : {"complete:20", "complete:25"}) {
    const Outcome o = run(std::string("count --synthetic ") + family);
    EXPECT_EQ(o.code, 2) << family;
    EXPECT_NE(o.err.find("hyperarcs (every split into two connected sides, estimated)"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("GiB for them"), std::string::npos) << o.err;
  }
}

TEST(CliConventions, BashCompletionIsGeneratedFromTheParser) {
  const auto dir = test::tempDir();
  const Outcome script = run("completion bash");
  ASSERT_EQ(script.code, 0) << script.err;
  test::writeFile(dir / "asmplan.bash", script.out);
  // Completes as bash would: COMP_WORDS and COMP_CWORD set, then the function.
  auto complete = [&](const std::string& words) {
    const std::string cmd = "cd '" + dir.string() + "' && bash -c 'source asmplan.bash; COMP_WORDS=(" + words +
                            "); COMP_CWORD=$((${#COMP_WORDS[@]}-1)); _asmplan; echo \"${COMPREPLY[*]}\"' > out.txt";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return test::readFile(dir / "out.txt");
  };
  EXPECT_EQ(complete("asmplan gr"), "graph\n");
  EXPECT_NE(complete("asmplan render x --hi").find("--highlight"), std::string::npos);
  EXPECT_EQ(complete("asmplan animate x --layout \"\""), "3d split\n");
  EXPECT_NE(complete("asmplan plan x --"), "\n");
  EXPECT_EQ(test::readFile(buildDir() / "share/bash-completion/completions/asmplan"), script.out)
      << "the build writes the same script";
}

TEST(CliConventions, ManualPageListsEveryCommandAndOption) {
  const Outcome man = run("man");
  ASSERT_EQ(man.code, 0) << man.err;
  EXPECT_EQ(man.out.rfind(".TH ASMPLAN 1", 0), 0u);
  for (const char* text : {".SS \"graph PRODUCT\"", ".SS \"render PRODUCT\"", ".SS \"parts PRODUCT\"",
                           "\\-\\-highlight", "\\-\\-max\\-memory", ".SH EXIT STATUS"})
    EXPECT_NE(man.out.find(text), std::string::npos) << text;
  EXPECT_EQ(test::readFile(buildDir() / "share/man/man1/asmplan.1"), man.out);
}

}  // namespace
}  // namespace asmplan
