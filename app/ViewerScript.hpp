// The script language of the headless viewer (`asmplan view --script`): one
// semantic action per line, '#' starts a comment. See docs/viewer.md.
//
//   size W H                 the screenshot size (default 1280 720)
//   plan N                   select the N-th cheapest assembly plan (1: the best)
//   release PART[+PART]      the cheapest disassembly that frees the parts
//   break BLOCK into CONFIG  an execution error: BLOCK falls into CONFIG's blocks
//   play T                   put the playhead at T seconds (clamped to the plan)
//   click N                  show node N's subassembly alone ("n3" or "3")
//   explain A|B              why the split is (in)feasible: blockers in red
//   schedule ORDER           the workstation's least actions for this arrival
//                            order ("a,b,c,d", or "random SEED"), per plan representation
//   mouse click X Y          the mouse, in pixels from the top left: a left click,
//   mouse drag X0 Y0 X1 Y1 [left|right|middle]   a drag (left: orbit or pan),
//   mouse wheel X Y N        N wheel notches (up positive: zoom in)
//   type TEXT                type the rest of the line into the focused text field
//   key NAME [N]             press a key N times (Backspace, Delete, Enter, Left,
//                            Right, Home, End, Tab, Escape)
//   screenshot NAME          write NAME.png into the output folder
#pragma once

#include <string>
#include <vector>

namespace asmplan::app {

struct ScriptAction {
  enum Kind { Size, Plan, Release, Break, Play, Click, Explain, Schedule, Mouse, Type, Key, Screenshot };
  Kind kind = Plan;
  std::vector<std::string> args;
  int line = 0;
};

// Parses the text; throws InputError(file, "line N", reason) for an unknown
// action or a malformed argument (parts are checked when the script runs).
std::vector<ScriptAction> parseViewerScript(const std::string& text, const std::string& file);

}  // namespace asmplan::app
