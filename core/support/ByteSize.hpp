// Sizes in messages: "812 bytes", "512.0 MiB", "17.9 GiB".
#pragma once

#include <cstdio>
#include <string>

namespace asmplan {

inline std::string byteSizeText(double bytes) {
  constexpr double kMiB = 1024.0 * 1024, kGiB = kMiB * 1024;
  if (bytes < kMiB) return std::to_string(static_cast<long long>(bytes)) + " bytes";
  char buf[48];
  std::snprintf(buf, sizeof buf, bytes < kGiB ? "%.1f MiB" : "%.1f GiB", bytes / (bytes < kGiB ? kMiB : kGiB));
  return buf;
}

}  // namespace asmplan
