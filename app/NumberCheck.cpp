#include "app/NumberCheck.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <string>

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

namespace {

// "8G", "512M", "1.5g", "2GiB", "1048576": bytes (units of 1024), or -1.
double parseByteSize(const std::string& text) {
  const std::size_t digits = text.find_first_not_of("0123456789.");
  if (digits == 0 || text.empty()) return -1;
  char* end = nullptr;
  const std::string number = text.substr(0, digits);
  const double v = std::strtod(number.c_str(), &end);
  if (end != number.c_str() + number.size()) return -1;
  std::string unit = digits == std::string::npos ? "" : text.substr(digits);
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (unit.size() > 1 && unit.back() == 'b') unit.pop_back();  // "kb", "gib"
  if (unit.size() > 1 && unit.back() == 'i') unit.pop_back();  // "ki", "gi"
  if (unit.empty() || unit == "b") return v;
  const std::string prefixes = "kmgtp";
  const std::size_t power = unit.size() == 1 ? prefixes.find(unit[0]) : std::string::npos;
  return power == std::string::npos ? -1 : v * std::pow(1024.0, static_cast<double>(power + 1));
}

}  // namespace

CLI::Validator byteSizeOption() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const double bytes = parseByteSize(text);
        if (bytes < 0) return "not a size: " + text + " (write 8G, 512M, or a number of bytes)";
        if (bytes < 1048576.0 || bytes > 1125899906842624.0) return "must be from 1M to 1P, got " + text;
        text = std::to_string(static_cast<std::uint64_t>(bytes));
        return "";
      },
      "");
}

}  // namespace asmplan::app
