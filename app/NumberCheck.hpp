// Number options checked as a user reads them: "not a number: abc", "not a
// whole number: 2.5", "must be from 1 to 120, got 0", the bounds and the
// value printed as written (CLI11's own Range says "not in range" for text
// and prints 1.000000). The help shows the range and the default:
// "--fps FPS (1 to 120, default 30)".
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace asmplan::app {

// "120", "0.1", "1e+07": the shortest text that reads back as v.
std::string numberText(double v);

// Checks that the value is a number from lo to hi (a whole one if `whole`).
// `kind` names it in the help ("N", "PIXELS"). Call once the default is set.
CLI::Option* checkNumber(CLI::Option* o, double lo, double hi, bool whole, const std::string& kind);
// Checks that the value is a number above zero.
CLI::Option* checkPositive(CLI::Option* o, const std::string& kind);

// A size in bytes as "8G", "512M", "1.5g", "2GiB" or "1048576" (units of
// 1024), from 1M to 1P; the option's text becomes the number of bytes.
CLI::Validator byteSizeOption();

}  // namespace asmplan::app
