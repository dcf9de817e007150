// The named scenes, as Skia's GMs: every picture that the goldens, the
// report and the README hold, each drawn by one asmplan command line. The
// golden tests run each scene's command and compare what it writes with its
// golden (tests/render/SceneGoldenTest.cpp); scripts/update-goldens redraws
// them through the same tests; the report prints its figures' command lines
// through the builders below. So a command line is written in one place.
#pragma once

#include <string>
#include <vector>

#include "app/DiagramRequest.hpp"

namespace asmplan::app {

struct Scene {
  std::string name;
  std::vector<std::string> words;  // after "asmplan", up to the output
  std::string output;              // the output's argument, in the folder it runs in
  struct Golden {
    std::string file;    // a file it writes, from the folder it runs in
    std::string golden;  // its golden, from the repository's root
  };
  std::vector<Golden> goldens;
  std::string outFlag = "--out";  // the option the output follows

  // The command line after "asmplan", with `out` as its output, each word
  // quoted where a shell needs it.
  std::string arguments(const std::string& out) const;
  std::string arguments() const { return arguments(output); }
  // "asmplan " + arguments(out).
  std::string commandLine(const std::string& out) const { return "asmplan " + arguments(out); }
  // The same, broken into shell lines before the word `breakBefore` (each
  // line but the last ending in a backslash, the next indented by four).
  std::vector<std::string> commandLines(const std::string& out, const std::string& breakBefore) const;
};

// The simple product's fixed sequence and precedence diagram that the
// report's Table IV and its chart compare with the AND/OR graph.
inline constexpr const char* kSimpleFixedSequence = "cap|receptacle; cap+receptacle|stick; cap+receptacle+stick|handle";
inline constexpr const char* kSimplePrecedence =
    "cap-receptacle < receptacle-handle; stick-receptacle < receptacle-handle";

// A word as a shell reads it back: as it is when it holds only letters,
// digits and "_./+-", else in quotes.
std::string shellWord(const std::string& word);

// asmplan render PRODUCT [--highlight H]... [--tree T] [--title TITLE]
Scene renderScene(const std::string& name, const std::vector<std::string>& product, const DiagramRequest& r,
                   const std::string& title = "");
// asmplan animate PRODUCT --plan PLAN [--broken BLOCK] OPTIONS...
Scene animateScene(const std::string& name, const std::vector<std::string>& product, const std::string& plan,
                     const std::string& broken, const std::vector<std::string>& options);

// asmplan schedule PRODUCT --fixed SEQUENCE --precedence DIAGRAM --chart FILE.png
Scene scheduleChartScene(const std::string& name, const std::vector<std::string>& product,
                         const std::string& fixed, const std::string& precedence);

// The scenes the golden tests draw, in the order they run.
const std::vector<Scene>& goldenScenes();

}  // namespace asmplan::app
