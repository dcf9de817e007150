#include "app/ViewerScript.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/support/InputError.hpp"
#include "core/model/PartSetSyntax.hpp"

namespace asmplan::app {

namespace {

bool wholeNumber(const std::string& s) {
  return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
}

bool number(const std::string& s) {
  if (s.empty() || s.size() > 20) return false;
  std::size_t used = 0;
  try {
    (void)std::stod(s, &used);
  } catch (...) {
    return false;
  }
  return used == s.size();
}

}  // namespace

std::vector<ScriptAction> parseViewerScript(const std::string& text, const std::string& file) {
  std::vector<ScriptAction> out;
  std::istringstream in(text);
  std::string raw;
  int lineNo = 0;
  while (std::getline(in, raw)) {
    ++lineNo;
    const std::string line = trimmed(raw.substr(0, raw.find('#')));
    if (line.empty()) continue;
    const std::string place = "line " + std::to_string(lineNo);
    const std::size_t space = line.find_first_of(" \t");
    const std::string verb = line.substr(0, space);
    const std::string rest = space == std::string::npos ? "" : trimmed(line.substr(space + 1));
    ScriptAction a;
    a.line = lineNo;
    auto words = [&] {
      std::vector<std::string> w;
      std::istringstream ws(rest);
      for (std::string x; ws >> x;) w.push_back(x);
      return w;
    };
    auto need = [&](bool ok, const std::string& usage) {
      if (!ok) throw InputError(file, place, "\"" + line + "\": expected " + usage);
    };
    if (verb == "size") {
      a.kind = ScriptAction::Size;
      a.args = words();
      need(a.args.size() == 2 && wholeNumber(a.args[0]) && wholeNumber(a.args[1]), "size WIDTH HEIGHT");
      const int w = std::stoi(a.args[0]), h = std::stoi(a.args[1]);
      need(w >= 64 && h >= 64 && w <= 4096 && h <= 4096, "a size from 64 to 4096 pixels");
    } else if (verb == "plan") {
      a.kind = ScriptAction::Plan;
      a.args = words();
      need(a.args.size() == 1 && wholeNumber(a.args[0]) && std::stoi(a.args[0]) >= 1, "plan N (1: the best)");
    } else if (verb == "release") {
      a.kind = ScriptAction::Release;
      a.args = words();
      need(a.args.size() == 1, "release PART[+PART...]");
    } else if (verb == "break") {
      a.kind = ScriptAction::Break;
      const std::size_t into = rest.find(" into ");
      need(into != std::string::npos, "break BLOCK into CONFIG");
      a.args = {trimmed(rest.substr(0, into)), trimmed(rest.substr(into + 6))};
      need(!a.args[0].empty() && !a.args[1].empty(), "break BLOCK into CONFIG");
    } else if (verb == "play") {
      a.kind = ScriptAction::Play;
      a.args = words();
      need(a.args.size() == 1 && number(a.args[0]) && std::stod(a.args[0]) >= 0, "play SECONDS");
    } else if (verb == "click") {
      a.kind = ScriptAction::Click;
      a.args = words();
      std::string id = a.args.size() == 1 ? a.args[0] : "";
      if (!id.empty() && id[0] == 'n') id = id.substr(1);
      need(a.args.size() == 1 && wholeNumber(id), "click NODE (n3 or 3)");
      a.args = {id};
    } else if (verb == "explain") {
      a.kind = ScriptAction::Explain;
      a.args = {rest};
      need(rest.find('|') != std::string::npos, "explain A|B");
    } else if (verb == "schedule") {
      a.kind = ScriptAction::Schedule;
      a.args = words();
      const bool random = a.args.size() == 2 && a.args[0] == "random" && wholeNumber(a.args[1]);
      need(random || (a.args.size() == 1 && a.args[0].find(',') != std::string::npos),
           "schedule PART,PART,... or schedule random SEED");
    } else if (verb == "mouse") {
      a.kind = ScriptAction::Mouse;
      a.args = words();
      const std::size_t n = a.args.size();
      auto coords = [&](std::size_t from, std::size_t count) {
        for (std::size_t k = from; k < from + count; ++k)
          if (k >= n || !wholeNumber(a.args[k]) || std::stoi(a.args[k]) > 4096) return false;
        return true;
      };
      const bool click = n == 3 && a.args[0] == "click" && coords(1, 2);
      const bool drag = (n == 5 || n == 6) && a.args[0] == "drag" && coords(1, 4) &&
                        (n == 5 || a.args[5] == "left" || a.args[5] == "right" || a.args[5] == "middle");
      const bool wheel = n == 4 && a.args[0] == "wheel" && coords(1, 2) && number(a.args[3]) &&
                         std::abs(std::stod(a.args[3])) <= 50;
      need(click || drag || wheel, "mouse click X Y, mouse drag X0 Y0 X1 Y1 [left|right|middle] or mouse wheel X Y N");
      if (a.args[0] == "drag" && n == 5) a.args.push_back("left");
    } else if (verb == "type") {
      a.kind = ScriptAction::Type;
      a.args = {rest};
      need(!rest.empty() && rest.size() <= 1000, "type TEXT");
    } else if (verb == "key") {
      a.kind = ScriptAction::Key;
      a.args = words();
      static const std::vector<std::string> names{"Backspace", "Delete", "Enter", "Left", "Right",
                                                  "Home", "End", "Tab", "Escape"};
      const bool known = !a.args.empty() && std::find(names.begin(), names.end(), a.args[0]) != names.end();
      need(known && (a.args.size() == 1 || (a.args.size() == 2 && wholeNumber(a.args[1]) && std::stoi(a.args[1]) >= 1 &&
                                            std::stoi(a.args[1]) <= 200)),
           "key Backspace|Delete|Enter|Left|Right|Home|End|Tab|Escape [TIMES]");
      if (a.args.size() == 1) a.args.push_back("1");
    } else if (verb == "screenshot") {
      a.kind = ScriptAction::Screenshot;
      a.args = words();
      need(a.args.size() == 1 && a.args[0].find_first_of("/\\.") == std::string::npos, "screenshot NAME (no '/' or '.')");
    } else {
      throw InputError(file, place,
                       "unknown action \"" + verb + "\" (size, plan, release, break, play, click, explain, schedule, mouse, type, key, screenshot)");
    }
    out.push_back(a);
  }
  return out;
}

}  // namespace asmplan::app
