#include "render/diagram/ChartTicks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace asmplan::render {

std::pair<double, int> roundStep(double raw) {
  const double power = std::floor(std::log10(raw));
  const double unit = std::pow(10.0, power), m = raw / unit;
  const double mantissa = m <= 1 ? 1 : m <= 2 ? 2 : m <= 2.5 ? 2.5 : m <= 5 ? 5 : 10;
  const int decimals = std::max(0, static_cast<int>(-power) + (mantissa == 2.5 ? 1 : 0) - (mantissa == 10 ? 1 : 0));
  return {mantissa * unit, decimals};
}

std::string fixedText(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  return s == "-0" ? "0" : s;
}

std::vector<double> decades(double lo, double hi) {
  const int from = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  int to = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  if (to <= from) to = from + 1;
  std::vector<double> out;
  for (int e = from; e <= to; ++e) out.push_back(std::pow(10.0, e));
  return out;
}

std::string decadeText(double v) {
  const int e = static_cast<int>(std::lround(std::log10(v)));
  if (e < 0) return fixedText(v, -e);
  if (e < 3) return fixedText(v, 0);
  if (e < 6) return fixedText(v / 1e3, 0) + "k";
  if (e < 9) return fixedText(v / 1e6, 0) + "M";
  return "1e" + std::to_string(e);
}

}  // namespace asmplan::render
