#include "app/NumberCheck.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace asmplan::app {

std::string numberText(double v) {
  char buf[32];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

namespace {

// The value of the whole text as a finite decimal number.
bool parseNumber(const std::string& text, double& v) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
  if (text.find_first_of("xXpPnN") != std::string::npos) return false;  // hex, inf, nan
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(v);
}

// The help's text for the option: "N (1 to 8, default 2)".
void describe(CLI::Option* o, const std::string& kind, const std::string& range) {
  const std::string def = o->get_default_str();
  o->option_text(kind + " (" + range + (def.empty() ? "" : ", default " + def) + ")");
}

}  // namespace

CLI::Option* checkNumber(CLI::Option* o, double lo, double hi, bool whole, const std::string& kind) {
  const std::string range = std::isinf(hi) ? "at least " + numberText(lo) : numberText(lo) + " to " + numberText(hi);
  o->check(CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        if (!parseNumber(text, v)) return "not a number: " + text;
        if (whole && v != std::floor(v)) return "not a whole number: " + text;
        if (v < lo || v > hi) return std::string("must be ") + (std::isinf(hi) ? "" : "from ") + range + ", got " + text;
        return "";
      },
      ""));
  describe(o, kind, range);
  return o;
}

CLI::Option* checkPositive(CLI::Option* o, const std::string& kind) {
  o->check(CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!parseNumber(text, v)) return "not a number: " + text;
        if (v <= 0) return "must be above 0, got " + text;
        return "";
      },
      ""));
  describe(o, kind, "above 0");
  return o;
}

}  // namespace asmplan::app
