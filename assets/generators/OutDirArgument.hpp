// The one argument of the asset generators: the folder to write into.
// `--help` or `-h` prints the usage; any other argument that starts with '-'
// is refused rather than taken for a folder name.
#pragma once

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace asmplan::generators {

// The folder, or the exit code when there is none to write into (0 after
// --help, 2 after a wrong argument, the usage printed in both cases).
inline std::optional<std::filesystem::path> outDirArgument(int argc, char** argv, const char* program, int& exitCode) {
  const std::string usage = std::string("usage: ") + program + " OUTDIR\n";
  const std::string arg = argc == 2 ? argv[1] : "";
  if (arg == "--help" || arg == "-h") {
    std::cout << usage;
    exitCode = 0;
    return std::nullopt;
  }
  if (argc != 2 || arg.empty() || arg[0] == '-') {
    std::cerr << usage;
    exitCode = 2;
    return std::nullopt;
  }
  return std::filesystem::path(arg);
}

}  // namespace asmplan::generators
