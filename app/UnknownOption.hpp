// The message for words a command does not take: an option it does not have,
// with the nearest one it has ("render has no option --hilight (did you mean
// --highlight?; ...)"), or a word beyond its one product.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace asmplan::app {

std::string unexpectedArguments(const CLI::App& cli, const CLI::ExtrasError& e);

}  // namespace asmplan::app
