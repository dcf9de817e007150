// docs/errors.md is the catalogue of asmplan's messages for bad input. Each
// entry carries an example (a shell block and the exact standard error it
// gives); these tests run every example, and check that every message the
// sources can raise is in the catalogue.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

struct Entry {
  std::string heading;
  int line = 0;  // of the heading
  std::string script, expected;
  int exitCode = 2;
};

std::filesystem::path cataloguePath() {
  if (const char* p = std::getenv("ASMPLAN_ERRORS_MD"); p && *p) return p;  // to try a draft
  return test::sourceRoot() / "docs/errors.md";
}

// Entries are "### " headings; an entry's example is its ```sh block, the
// ```text block after it is the standard error, and a line "Exit code: N"
// sets the code when it is not 2.
std::vector<Entry> readCatalogue(const std::string& markdown) {
  std::vector<Entry> entries;
  std::istringstream in(markdown);
  std::string line, block, fence;
  int number = 0;
  bool inBlock = false;
  while (std::getline(in, line)) {
    ++number;
    if (inBlock) {
      if (line == "```") {
        inBlock = false;
        if (!entries.empty() && fence == "sh") entries.back().script = block;
        if (!entries.empty() && fence == "text") entries.back().expected = block;
      } else {
        block += line + "\n";
      }
      continue;
    }
    if (line.rfind("```", 0) == 0) {
      inBlock = true;
      fence = line.substr(3);
      block.clear();
    } else if (line.rfind("### ", 0) == 0) {
      entries.push_back({line.substr(4), number, "", "", 2});
    } else if (line.rfind("Exit code: ", 0) == 0 && !entries.empty()) {
      entries.back().exitCode = std::stoi(line.substr(11));
    }
  }
  return entries;
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

TEST(ErrorCatalogue, EveryExampleGivesItsMessage) {
  const auto path = cataloguePath();
  const auto entries = readCatalogue(test::readFile(path));
  ASSERT_FALSE(entries.empty()) << path;
  const std::string bin = std::filesystem::path(ASMPLAN_BINARY).parent_path().string();
  for (const Entry& e : entries) {
    SCOPED_TRACE(path.string() + ":" + std::to_string(e.line) + ": " + e.heading);
    ASSERT_FALSE(e.script.empty()) << "the entry has no ```sh example";
    ASSERT_FALSE(e.expected.empty()) << "the entry has no ```text block with the message";
    // Each example runs in a folder of its own, with asmplan on the PATH and
    // $SIMPLE naming the simple product (copy it before changing it).
    const auto dir = test::tempDir();
    test::writeFile(dir / "example.sh", e.script);
    const std::string cmd = "cd " + shellQuote(dir.string()) + " && env PATH=" + shellQuote(bin) + ":\"$PATH\" SIMPLE=" +
                            shellQuote((test::sourceRoot() / "assets/products/simple").string()) +
                            " bash example.sh > stdout 2> stderr";
    const int status = std::system(cmd.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    EXPECT_EQ(code, e.exitCode);
    EXPECT_EQ(test::readFile(dir / "stderr"), e.expected);
  }
}

// The string literals of a C++ statement, unescaped.
std::vector<std::string> literals(const std::string& statement) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < statement.size(); ++i) {
    if (statement[i] != '"') continue;
    if (i > 0 && statement[i - 1] == '\'') continue;  // the character '"'
    std::string s;
    for (++i; i < statement.size() && statement[i] != '"'; ++i) {
      if (statement[i] == '\\' && i + 1 < statement.size()) {
        const char c = statement[++i];
        s += c == 'n' ? '\n' : c == 't' ? '\t' : c;
        continue;
      }
      s += statement[i];
    }
    out.push_back(s);
  }
  return out;
}

// Where the statement starting at `at` ends: its first ';' outside string
// and character literals.
std::size_t statementEnd(const std::string& src, std::size_t at) {
  char quote = 0;
  for (std::size_t i = at; i < src.size(); ++i) {
    const char c = src[i];
    if (quote) {
      if (c == '\\') ++i;
      else if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == ';') {
      return i;
    }
  }
  return src.size();
}

TEST(ErrorCatalogue, EveryMessageOfTheSourcesIsCatalogued) {
  // Each statement that raises bad input (an InputError(...), a JSON
  // reader's fail(...), a command's message on standard error) has its longest fixed text in the catalogue, so a new
  // message cannot be added without its entry.
  const std::string catalogue = test::readFile(cataloguePath());
  std::vector<std::string> missing;
  int checked = 0;
  for (const char* folder : {"core", "app", "render"}) {
    for (const auto& f : std::filesystem::recursive_directory_iterator(test::sourceRoot() / folder)) {
      if (f.path().extension() != ".cpp") continue;
      const std::string src = test::readFile(f.path());
      // The commands' own messages too: those printed with the program's name.
      for (const std::string marker : {"InputError(", "fail(\"", "std::cerr << \"asmplan: "}) {
        for (std::size_t at = src.find(marker); at != std::string::npos; at = src.find(marker, at + 1)) {
          const std::size_t end = statementEnd(src, at);
          std::string longest;
          for (std::string s : literals(src.substr(at, end - at))) {
            while (!s.empty() && s.back() == '\n') s.pop_back();  // the line's end
            if (s.size() > longest.size()) longest = s;
          }
          // Composed messages keep their wording in the pieces; names of
          // places ("parts") are too short to say anything.
          if (longest.size() < 12) continue;
          ++checked;
          if (catalogue.find(longest) == std::string::npos) {
            const auto lineNo = std::count(src.begin(), src.begin() + static_cast<std::ptrdiff_t>(at), '\n') + 1;
            missing.push_back(f.path().filename().string() + ":" + std::to_string(lineNo) + ": \"" + longest + "\"");
          }
        }
      }
    }
  }
  EXPECT_GE(checked, 50);
  std::string list;
  for (const auto& m : missing) list += "  " + m + "\n";
  EXPECT_TRUE(missing.empty()) << missing.size() << " messages are not in docs/errors.md:\n" << list;
}

}  // namespace
}  // namespace asmplan
