// Where a command's output goes: a file, written under a temporary name and
// renamed once complete (core/support/AtomicFile), or standard output for `--out -`,
// written whole once complete, for the next program in a pipe.
#pragma once

#include <string>

namespace asmplan::app {

inline bool isStandardOutput(const std::string& out) { return out == "-"; }

// Checks a file target before a long computation (nothing for "-").
void checkOutputTarget(const std::string& out);

// Writes the bytes to the file, or to standard output for "-"; then says
// "wrote FILE" + `note` on standard output, or the note alone on standard
// error when the output went there.
void writeOutput(const std::string& out, const std::string& bytes, const std::string& note = "");

}  // namespace asmplan::app
