// Helpers of the libFuzzer targets: the input as text, and as a file of a
// given name in this process's own scratch folder (the loaders read files).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace asmplan::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline std::filesystem::path writeScratch(const std::string& name, const std::string& bytes) {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("asmplan-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

}  // namespace asmplan::fuzz
