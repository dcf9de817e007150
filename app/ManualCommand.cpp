// asmplan man: the manual page asmplan(1), in roff, generated from the
// parser (app/CommandLineModel) so that it lists exactly the commands and
// options the binary has. Read it with asmplan man | man -l -.
#include <iostream>

#include "app/Command.hpp"
#include "app/CommandLineModel.hpp"
#include "app/ExitCodes.hpp"

namespace asmplan::app {

namespace {

// Text made safe for roff: backslashes and hyphens escaped, no line that
// starts with a control character.
std::string roff(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
  }
  if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out = "\\&" + out;
  return out;
}

void writeManual(std::ostream& os, const std::vector<CommandModel>& commands, const std::string& version) {
  os << ".TH ASMPLAN 1 \"\" \"" << roff(version) << "\" \"User Commands\"\n"
     << ".SH NAME\nasmplan \\- assembly planning with AND/OR graphs\n"
     << ".SH SYNOPSIS\n.B asmplan\n.I COMMAND\n[\\fIPRODUCT\\fR] [\\fIOPTIONS\\fR]\n.br\n"
     << ".B asmplan \\-\\-version\n"
     << ".SH DESCRIPTION\n"
     << "asmplan builds the AND/OR graph of every assembly plan of a product (its parts as meshes in the "
        "assembled pose, and the liaisons between them) from the geometry, counts it exactly, finds the best "
        "plan, the cheapest repair disassembly and the recovery after an error, schedules a two-arm "
        "workstation, and draws the graph and animates the plans headless.\n"
     << ".PP\nA \\fIPRODUCT\\fR is a folder holding a product.json, or that file; "
        "\\fB\\-\\-synthetic\\fR \\fIFAMILY:N\\fR gives a synthetic one instead. "
        "Every command that writes a file creates the missing folders of its path, and writes under a temporary "
        "name renamed once complete. The terms and the cost model are defined in docs/concepts.md of the "
        "source, the formats in docs/product-format.md and docs/graph-json.md, every error message in "
        "docs/errors.md.\n"
     << ".SH COMMANDS\n";
  for (const auto& c : commands) {
    os << ".SS \"" << roff(c.name) << (c.positional.empty() ? "" : " " + roff(c.positional)) << "\"\n"
       << roff(c.help) << ".\n";
    if (!c.positional.empty()) os << ".TP\n.I " << roff(c.positional) << "\n" << roff(c.positionalHelp) << "\n";
    for (const auto& o : c.options) {
      os << ".TP\n.B ";
      for (std::size_t k = 0; k < o.names.size(); ++k) os << (k ? ", " : "") << roff(o.names[k]);
      if (!o.value.empty()) os << " \\fI" << roff(o.value) << "\\fR";
      os << "\n" << roff(o.help);
      if (!o.choices.empty()) {
        os << " (one of:";
        for (const auto& w : o.choices) os << " " << roff(w);
        os << ")";
      }
      os << "\n";
    }
  }
  os << ".SH EXIT STATUS\n"
     << ".TP\n.B 0\ndone\n"
     << ".TP\n.B 1\nan internal error (a bug: please report it with the input), or memory ran out\n"
     << ".TP\n.B 2\nbad input (a file, an option or the environment), or a limit reached; one line on standard "
        "error names the file, the place and the problem\n"
     << ".TP\n.B 3\nthe input is fine, but no plan exists; the message says why\n"
     << ".TP\n.B 130, 143\nstopped by Ctrl\\-C or SIGTERM; nothing half\\-written is left\n"
     << ".SH ENVIRONMENT\n.TP\n.B ASMPLAN_THREADS\nthe number of worker threads (default: one per processor)\n"
     << ".TP\n.B ASMPLAN_CACHE\nthe folder of the blocking relations already computed, or \\fBoff\\fR "
        "(default: $XDG_CACHE_HOME/asmplan, else ~/.cache/asmplan)\n"
     << ".SH EXAMPLES\n.nf\n"
     << "asmplan graph assets/products/simple\n"
     << "asmplan plan assets/products/simple \\-\\-all\n"
     << "asmplan render assets/products/simple \\-\\-highlight best \\-o out/simple\\-graph.png\n"
     << "asmplan animate assets/products/simple \\-\\-plan best \\-o out/simple\\-best.mp4\n"
     << ".fi\n";
}

}  // namespace

Command addManualCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("man", "print this manual page in roff: asmplan man | man -l -");
  return {sub, [&app]() -> int {
            writeManual(std::cout, commandLineModel(app), "asmplan " ASMPLAN_VERSION);
            return kOk;
          }};
}

}  // namespace asmplan::app
