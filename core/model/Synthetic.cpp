#include "core/model/Synthetic.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "core/support/InputError.hpp"
#include "core/support/SplitMix64.hpp"

namespace asmplan {

namespace {

std::vector<std::string> splitColons(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = s.find(':', start);
    out.push_back(s.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

// What is wrong with the spec; syntheticProduct names its source.
struct BadSpec {
  std::string why;
};

[[noreturn]] void bad(const std::string& why) { throw BadSpec{why}; }

long long parseInt(const std::string& text, const char* what, long long lo, long long hi) {
  long long v = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size())
    bad(std::string(what) + " must be an integer, got \"" + text + "\"");
  if (v < lo || v > hi)
    bad(std::string(what) + " must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + text);
  return v;
}

Product familyProduct(const std::string& spec) {
  const auto f = splitColons(spec);
  const std::string& family = f[0];
  Product p;
  p.name = spec;
  p.sourceFile = "synthetic:" + spec;
  p.hasGeometry = false;
  p.operations = {{"join", 1, 1}};

  std::vector<std::pair<int, int>> edges;
  int n = 0;
  if (family == "complete" || family == "chain" || family == "star") {
    if (f.size() != 2) bad("expected " + family + ":N");
    n = static_cast<int>(parseInt(f[1], "N", 1, kMaxParts));
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        if (family == "complete" || (family == "chain" && j == i + 1) || (family == "star" && i == 0))
          edges.push_back({i, j});
      }
  } else if (family == "random") {
    if (f.size() != 4) bad("expected random:N:DEGREE:SEED");
    n = static_cast<int>(parseInt(f[1], "N", 1, kMaxParts));
    double degree = 0;
    auto r = std::from_chars(f[2].data(), f[2].data() + f[2].size(), degree);
    if (r.ec != std::errc() || r.ptr != f[2].data() + f[2].size() || !std::isfinite(degree))
      bad("DEGREE must be a number, got \"" + f[2] + "\"");
    const long long seed = parseInt(f[3], "SEED", 0, std::numeric_limits<long long>::max());
    const long long maxEdges = static_cast<long long>(n) * (n - 1) / 2;
    const long long want = std::llround(n * degree / 2.0);
    if (want < n - 1 || want > maxEdges) {
      char low[32];
      std::snprintf(low, sizeof low, "%g", n > 1 ? 2.0 * (n - 1) / n : 0.0);
      bad("the average degree of a connected graph on " + std::to_string(n) + " parts lies in [" + low + ", " +
                    std::to_string(n - 1) + "]");
    }
    SplitMix64 rng{static_cast<std::uint64_t>(seed)};
    std::set<std::pair<int, int>> used;
    for (int i = 1; i < n; ++i) {  // a random spanning tree keeps it connected
      const int j = static_cast<int>(rng.below(static_cast<std::uint64_t>(i)));
      used.insert({j, i});
    }
    while (static_cast<long long>(used.size()) < want) {
      int a = static_cast<int>(rng.below(n)), b = static_cast<int>(rng.below(n));
      if (a == b) continue;
      used.insert(std::minmax(a, b));
    }
    edges.assign(used.begin(), used.end());
  } else {
    bad("unknown family \"" + family + "\" (expected complete:N, chain:N, star:N or random:N:DEGREE:SEED)");
  }

  for (int i = 0; i < n; ++i) {
    Part part;
    part.name = "p" + std::to_string(i + 1);
    p.parts.push_back(std::move(part));
  }
  for (auto [a, b] : edges) {
    Liaison l;
    l.a = a;
    l.b = b;
    l.operation = 0;
    p.liaisons.push_back(l);
  }
  return p;
}

}  // namespace

Product syntheticProduct(const std::string& spec, const std::string& source) {
  try {
    return familyProduct(spec);
  } catch (const BadSpec& e) {
    throw InputError(source, "\"" + spec + "\"", e.why);
  }
}

}  // namespace asmplan
