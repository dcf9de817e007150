// asmplan reproduce and its committed report, docs/paper: the report is
// regenerated and compared with the committed copy; every command the report
// names gives its item; and every table of the report is checked against an
// independent computation here (plain enumeration, breadth-first schedules)
// and against the figures of docs/concepts.md.
#include <algorithm>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "core/counting/Counts.hpp"
#include "core/counting/FamilySizes.hpp"
#include "core/scheduling/FixedSequence.hpp"
#include "core/graph/JoinIndex.hpp"
#include "core/scheduling/PrecedenceDiagram.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/io/ProductImport.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/counting/StateGraph.hpp"
#include "tests/app/CliRun.hpp"
#include "tests/support/BruteForce.hpp"
#include "tests/support/BruteSchedule.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;

fs::path committed() { return test::sourceRoot() / "docs/paper"; }
bool haveData() { return fs::is_directory(test::sourceRoot() / "../shared/data/aplan"); }

// The report's sections by heading ("## Table IV: ..."), each its lines.
std::map<std::string, std::vector<std::string>> sections(const std::string& md) {
  std::map<std::string, std::vector<std::string>> out;
  std::istringstream in(md);
  std::string current = "(top)";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) current = line;
    out[current].push_back(line);
  }
  return out;
}

const std::vector<std::string>& section(const std::map<std::string, std::vector<std::string>>& s,
                                        const std::string& prefix) {
  for (const auto& [heading, lines] : s)
    if (heading.rfind(prefix, 0) == 0) return lines;
  static const std::vector<std::string> none;
  ADD_FAILURE() << "no section " << prefix;
  return none;
}

// The cells of the table rows of a section (lines "| a | b |", without the
// header and separator lines).
std::vector<std::vector<std::string>> tableRows(const std::vector<std::string>& lines) {
  std::vector<std::vector<std::string>> rows;
  bool header = true;
  for (const auto& line : lines) {
    if (line.rfind("| ", 0) != 0) {
      header = true;
      continue;
    }
    if (line.find("---") != std::string::npos) {
      header = false;
      continue;
    }
    if (header) continue;
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {  // an escaped '|' inside a cell
        cell += line[++i];
      } else if (line[i] == '|') {
        const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
        cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
        cell.clear();
      } else {
        cell += line[i];
      }
    }
    rows.push_back(cells);
  }
  return rows;
}

std::string unbold(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '*'), s.end());
  return s;
}

std::string committedIndex() { return test::readFile(committed() / "index.md"); }

TEST(PaperReport, CommittedCopyIsCurrent) {
  const fs::path out = test::tempDir() / "paper";
  // Under the sanitizers, reproduce with the real assemblies takes eight
  // minutes: CI checks the report without them, the release suite with.
  const bool real = haveData() && !test::sanitized();
  const std::string data = real ? "../shared/data/aplan" : "none";
  const std::string cmd = "cd '" + test::sourceRoot().string() + "' && " + ASMPLAN_BINARY + " reproduce --out '" +
                          out.string() + "' --data " + data + " > '" + out.string() + ".log' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::readFile(out.string() + ".log");
  const std::string stale =
      "docs/paper is stale: regenerate it with `build/bin/asmplan reproduce --out docs/paper` from the repository "
      "root, look at what changed, and commit it";
  std::set<std::string> made, kept;
  for (const auto& e : fs::directory_iterator(out)) made.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(committed())) kept.insert(e.path().filename().string());
  EXPECT_EQ(made, kept) << stale;
  for (const auto& name : made) {
    if (name == "index.md" || !kept.count(name)) continue;
    EXPECT_TRUE(test::readFile(out / name) == test::readFile(committed() / name)) << name << ": " << stale;
  }
  const std::string index = test::readFile(out / "index.md");
  if (real) {
    EXPECT_EQ(index, committedIndex()) << stale;
    return;
  }
  // Without ../shared/data, Table V has the simple product alone: the rest of
  // the report must still be the committed one.
  const auto now = sections(index), then = sections(committedIndex());
  for (const auto& [heading, lines] : then) {
    if (heading.rfind("## Table V", 0) == 0 || heading == "(top)") continue;
    EXPECT_EQ(now.count(heading) ? now.at(heading) : std::vector<std::string>{}, lines) << heading << ": " << stale;
  }
  EXPECT_EQ(tableRows(section(now, "## Table V")).at(0), tableRows(section(then, "## Table V")).at(0)) << stale;
  // ... and says plainly that the real assemblies are left out, and why.
  EXPECT_NE(index.find("the real CAD assemblies that the paper's Table V sets beside it are left out, because no "
                       "folder of assemblies was given (--data none)"),
            std::string::npos);
  EXPECT_NE(test::readFile(out.string() + ".log").find("Table V: the simple product only"), std::string::npos);
}

// The report says, for each item, the command that gives it: each one with
// an output among the report's files gives that file, byte for byte.
TEST(PaperReport, EveryCommandOfTheReportGivesItsItem) {
  std::istringstream in(committedIndex());
  std::vector<std::string> commands;
  bool inShell = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) {
      inShell = line == "```sh";
      continue;
    }
    if (!inShell) continue;
    if (!commands.empty() && commands.back().size() > 1 && commands.back().back() == '\\') {
      commands.back().pop_back();
      commands.back() += line.substr(line.find_first_not_of(' '));
    } else if (line.rfind("asmplan ", 0) == 0) {
      commands.push_back(line);
    }
  }
  const fs::path dir = test::tempDir();
  int compared = 0, ran = 0;
  for (std::string command : commands) {
    command = command.substr(0, command.find("  #"));
    // Placeholders (N, NAME, DIR) stand for many commands.
    if (command.find(":N") != std::string::npos || command.find("NAME") != std::string::npos ||
        command.find(" DIR") != std::string::npos)
      continue;
    if (command.find("../shared/data") != std::string::npos && !haveData()) continue;
    std::string file;
    for (const std::string flag : {" --out ", " --chart "}) {
      const std::size_t at = command.find(flag);
      if (at == std::string::npos) continue;
      const std::size_t start = at + flag.size(), end = command.find(' ', start);
      file = command.substr(start, end == std::string::npos ? std::string::npos : end - start);
      command.replace(start, file.size(), "'" + (dir / file).string() + "'");
    }
    const std::string full = "cd '" + test::sourceRoot().string() + "' && " + ASMPLAN_BINARY +
                             command.substr(std::string("asmplan").size()) + " > /dev/null 2> '" +
                             (dir / "err").string() + "'";
    EXPECT_EQ(std::system(full.c_str()), 0) << command << "\n" << test::readFile(dir / "err");
    ++ran;
    if (file.empty()) continue;
    ASSERT_TRUE(fs::exists(committed() / file)) << command;
    EXPECT_TRUE(test::readFile(dir / file) == test::readFile(committed() / file)) << command << " does not give " << file;
    ++compared;
  }
  EXPECT_GE(ran, 20);
  EXPECT_GE(compared, 16);  // Fig. 4 twice, 8 trees, 2 disassemblies, the recovery, the chart, 2 animations
}

// The graph's nodes and hyperarcs as plain masks, for tests/support/BruteForce.
test::BruteGraph plainGraph(const AndOrGraph& g) {
  test::BruteGraph brute;
  for (std::size_t v = 0; v < g.nodeCount(); ++v) brute.nodes.insert(test::maskOf(g.nodeParts(v)));
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h) {
    test::BruteArc a{test::maskOf(g.nodeParts(g.arcParent(h))), {}, g.arcWeight(h)};
    for (std::uint32_t c : g.arcChildren(h)) a.children.push_back(test::maskOf(g.nodeParts(c)));
    std::sort(a.children.begin(), a.children.end());
    brute.arcs.push_back(a);
  }
  std::sort(brute.arcs.begin(), brute.arcs.end());
  return brute;
}

// The simple product as the tests see it.
struct Simple {
  ProductAnalysis analysis{loadProduct(test::simpleProductDir().string())};
  AndOrGraph g = analysis.buildGraph().graph;
  const Product& p() const { return analysis.product(); }
};

TEST(PaperReport, TablesOneToThreeMatchIndependentCounts) {
  const auto s = sections(committedIndex());
  // Table I: every row against the family sizes computed again, and the closed forms.
  const auto one = tableRows(section(s, "## Table I"));
  ASSERT_EQ(one.size(), 15u);
  const auto rows = familySizeTable(15);
  for (std::size_t n = 0; n < one.size(); ++n) {
    const auto& r = rows[n];
    const std::vector<std::string> expected{std::to_string(n + 1),        r.strongStatesClosed.str(),
                                            r.strongStatesClosed.str(),   r.strongNodesClosed.str(),
                                            r.strongNodesClosed.str(),    r.weakStatesClosed.str(),
                                            r.weakStatesClosed.str(),     r.weakNodesClosed.str(),
                                            r.weakNodesClosed.str()};
    EXPECT_EQ(one[n], expected);
  }
  EXPECT_EQ(one[8][1], "21147");
  EXPECT_EQ(one[14][1], "1382958545");

  // The simple product's counts: those of the concepts §7, and a brute force.
  Simple simple;
  const AndOrGraph& g = simple.g;
  const test::BruteGraph brute = plainGraph(g);
  EXPECT_EQ(test::bruteTrees(brute, 15), 8);
  EXPECT_EQ(test::bruteSequences(brute, 15), 10);
  EXPECT_EQ(test::bruteStates(brute, 4), 11);
  const auto product = section(s, "## The simple product");
  const std::string text = std::accumulate(product.begin(), product.end(), std::string());
  EXPECT_NE(text.find("**12 nodes** and **15 hyperarcs**, **8 trees** and **10 sequences**"), std::string::npos);
  EXPECT_NE(text.find("**11 states**"), std::string::npos);

  // Table II: each hyperarc's weight, from the liaisons and the DOF written again.
  const auto two = tableRows(section(s, "## Table II"));
  ASSERT_EQ(two.size(), g.hyperarcCount());
  for (std::size_t h = 0; h < two.size(); ++h) {
    EXPECT_EQ(two[h][0], "h" + std::to_string(h));
    int complexity = std::stoi(two[h][3]), dof = 0;
    std::istringstream terms(two[h][4]);
    for (std::string t; terms >> t;)
      if (t != "+") dof += std::stoi(t);
    EXPECT_EQ(complexity + dof, std::stoi(two[h][5])) << two[h][1];
    EXPECT_EQ(std::stoi(two[h][5]), g.arcWeight(h));
  }
  // The weights of concepts §7 by split: 2 (the stick into a tube), 1 (into the
  // cap or handle), 4, 6, 7, 5 and 7 (the root into halves).
  std::map<std::string, int> weight;
  for (const auto& r : two) weight[r[1]] = std::stoi(r[5]);
  EXPECT_EQ(weight["stick+receptacle → stick | receptacle"], 2);
  EXPECT_EQ(weight["cap+stick → cap | stick"], 1);
  EXPECT_EQ(weight["cap+receptacle → cap | receptacle"], 4);
  EXPECT_EQ(weight["cap+stick+receptacle → stick+receptacle | cap"], 6);
  EXPECT_EQ(weight["cap+stick+receptacle → cap+stick | receptacle"], 7);
  EXPECT_EQ(weight["cap+stick+receptacle+handle → cap+stick+receptacle | handle"], 5);
  EXPECT_EQ(weight["cap+stick+receptacle+handle → cap+stick | receptacle+handle"], 7);

  // Table III: the costs of every tree, against the trees listed by brute force.
  std::function<std::vector<std::pair<int, long long>>(test::Mask)> costs = [&](test::Mask m) {
    // (cost, sequences' count is not needed) per tree below m
    std::vector<std::pair<int, long long>> out;
    if ((m & (m - 1)) == 0) return std::vector<std::pair<int, long long>>{{0, 1}};
    for (const auto& a : brute.arcs) {
      if (a.parent != m) continue;
      for (const auto& [c0, n0] : costs(a.children[0]))
        for (const auto& [c1, n1] : costs(a.children[1])) out.push_back({a.weight + c0 + c1, n0 * n1});
    }
    return out;
  };
  std::multiset<int> bruteCosts;
  for (const auto& [c, n] : costs(15)) bruteCosts.insert(c);
  std::multiset<int> reported;
  const auto three = tableRows(section(s, "## Table III"));
  for (const auto& r : three) reported.insert(std::stoi(r[3]));
  EXPECT_EQ(reported, bruteCosts);
  EXPECT_EQ(*bruteCosts.begin(), 11);
  EXPECT_EQ(bruteCosts.count(11), 2u);
  long long sequences = 0;
  for (const auto& r : three) sequences += std::stoll(r[4]);
  EXPECT_EQ(sequences, 10);
  // Fig. 2 lists the ten sequences; Fig. 13 the release at cost 7; Fig. 14 the recovery at 11.
  EXPECT_EQ(tableRows(section(s, "## Fig. 2")).size(), 10u);
  const auto release = section(s, "## Fig. 13");
  EXPECT_EQ(std::count_if(release.begin(), release.end(),
                          [](const std::string& l) { return l.rfind("### Disassembly", 0) == 0 && l.find("cost 7") != std::string::npos; }),
            2);
  const auto recovery = section(s, "## Fig. 14");
  EXPECT_TRUE(std::any_of(recovery.begin(), recovery.end(),
                          [](const std::string& l) { return l.find("cost **11**") != std::string::npos; }));
}

TEST(PaperReport, TableFourMatchesBreadthFirstSchedules) {
  Simple simple;
  const AndOrGraph& g = simple.g;
  const Product& p = simple.p();
  const JoinIndex joins(g);
  const test::BruteRule rules[3] = {
      test::bruteFixed(g, parseFixedSequence(p, joins, "cap|receptacle; cap+receptacle|stick; cap+receptacle+stick|handle", "test")),
      test::brutePrecedence(p, parsePrecedenceDiagram(p, "cap-receptacle < receptacle-handle; stick-receptacle < receptacle-handle", "test")),
      test::BruteRule{}};
  const auto four = tableRows(section(sections(committedIndex()), "## Table IV"));
  ASSERT_EQ(four.size(), 25u);  // 24 orders and the averages
  std::set<std::string> orders;
  double sum[3] = {0, 0, 0};
  for (std::size_t o = 0; o < 24; ++o) {
    std::vector<int> order;
    std::istringstream names(four[o][0]);
    for (std::string name; std::getline(names, name, ',');) order.push_back(p.partIndex(name.substr(name.find_first_not_of(' '))));
    orders.insert(four[o][0]);
    for (int r = 0; r < 3; ++r) {
      const auto least = test::bruteLeast(g, rules[r], 2, order);
      ASSERT_TRUE(least) << four[o][0];
      EXPECT_EQ(std::to_string(*least), four[o][r + 1]) << four[o][0] << " representation " << r;
      sum[r] += *least;
    }
  }
  EXPECT_EQ(orders.size(), 24u);
  for (int r = 0; r < 3; ++r) {
    char avg[32];
    std::snprintf(avg, sizeof avg, "%.3f", sum[r] / 24);
    EXPECT_EQ(unbold(four[24][r + 1]), avg);
  }
  EXPECT_EQ(unbold(four[24][3]), "8.000");
}

TEST(PaperReport, TableFiveOfTheSimpleProductMatchesItsListedPlans) {
  Simple simple;
  const AndOrGraph& g = simple.g;
  const auto five = tableRows(section(sections(committedIndex()), "## Table V"));
  ASSERT_FALSE(five.empty());
  // simple: 12 nodes, 15 hyperarcs, 30 arcs; 8 diagrams of 3 operations and
  // 2 arcs; 10 sequences of 3 operations and 2 arcs. Listed from the graph:
  std::size_t arcs = 0;
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h) arcs += g.arcChildren(h).size();
  const BigInt trees = countTrees(g), seqs = countSequences(g);
  const std::vector<std::string> expected{std::to_string(g.nodeCount()), std::to_string(g.hyperarcCount()),
                                          std::to_string(arcs), trees.str(), BigInt(trees * 3).str(),
                                          BigInt(trees * 2).str(), seqs.str(), BigInt(seqs * 3).str(),
                                          BigInt(seqs * 2).str()};
  EXPECT_EQ(std::vector<std::string>(five[0].begin() + 3, five[0].end()), expected);
  EXPECT_EQ(expected, (std::vector<std::string>{"12", "15", "30", "8", "24", "16", "10", "30", "20"}));
  if (!haveData()) return;
  // The real assemblies: the pens are planned flat; each row's precedence
  // and sequence figures follow from its trees and sequences when every
  // hyperarc is binary (N - 1 operations per plan).
  std::set<std::string> names;
  for (const auto& r : five) names.insert(r[0]);
  EXPECT_TRUE(names.count("001_bourjault_pen_simple"));
  EXPECT_TRUE(names.count("004_shear_mold"));
  // The pens are small enough to count their plans one by one.
  for (const auto& r : five) {
    if (r[0] != "001_bourjault_pen_simple") continue;
    ProductAnalysis pen(importProduct((test::sourceRoot() / "../shared/data/aplan" / r[0]).string(), {}).product);
    const AndOrGraph pg = pen.buildGraph().graph;
    const test::Mask root = (test::Mask{1} << pg.partCount()) - 1;
    const test::BruteGraph plain = plainGraph(pg);
    EXPECT_EQ(r[3], std::to_string(plain.nodes.size()));
    EXPECT_EQ(r[4], std::to_string(plain.arcs.size()));
    EXPECT_EQ(r[6], test::bruteTrees(plain, root).str());
    EXPECT_EQ(r[9], test::bruteSequences(plain, root).str());
  }
  for (const auto& r : five) {
    if (r[2].find("flat") == std::string::npos && r[2] != "as written") continue;
    const BigInt ops = std::stoi(r[1]) - 1;
    EXPECT_EQ(BigInt(r[7]), BigInt(r[6]) * ops) << r[0];
    EXPECT_EQ(BigInt(r[8]), BigInt(r[6]) * (ops - 1)) << r[0];
    EXPECT_EQ(BigInt(r[10]), BigInt(r[9]) * ops) << r[0];
    EXPECT_EQ(BigInt(r[11]), BigInt(r[9]) * (ops - 1)) << r[0];
  }
}

TEST(PaperReport, BadOutputFoldersAreRefusedAndKept) {
  const fs::path dir = test::tempDir();
  test::writeFile(dir / "notes" / "todo.txt", "keep me");
  const auto r = test::run("reproduce --out '" + (dir / "notes").string() + "' --data none");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a report of asmplan reproduce"), std::string::npos) << r.err;
  EXPECT_EQ(test::readFile(dir / "notes" / "todo.txt"), "keep me");
  const auto d = test::run("reproduce --out '" + (dir / "p").string() + "' --data '" + (dir / "missing").string() + "'");
  EXPECT_EQ(d.code, 2);
  EXPECT_NE(d.err.find("--data: is not a folder of assemblies"), std::string::npos) << d.err;
  EXPECT_FALSE(fs::exists(dir / "p"));
}

}  // namespace
}  // namespace asmplan
