// The command line as data, read from the CLI11 parser: each command, its
// options, which take a value and which values they allow. The bash
// completion and the man page are generated from it, so they cannot go
// stale as options change.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace asmplan::app {

struct OptionModel {
  std::vector<std::string> names;  // "-o", "--out"
  std::string value;               // "FILE", "N (1 to 8, default 2)"; empty for a flag
  std::vector<std::string> choices;  // the allowed words, when the option lists them
  std::string help, group;
};

struct CommandModel {
  std::string name, help;
  std::string positional;  // "PRODUCT", or empty
  std::string positionalHelp;
  std::vector<OptionModel> options;  // --help included
};

std::vector<CommandModel> commandLineModel(CLI::App& cli);

}  // namespace asmplan::app
