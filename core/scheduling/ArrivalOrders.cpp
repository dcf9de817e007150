#include "core/scheduling/ArrivalOrders.hpp"

#include <algorithm>
#include <charconv>
#include <numeric>
#include <set>

#include "core/support/InputError.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/support/SplitMix64.hpp"

namespace asmplan {

namespace {

// n! when it is at most `cap`, else cap + 1.
std::uint64_t factorialCapped(int n, std::uint64_t cap) {
  std::uint64_t f = 1;
  for (int i = 2; i <= n; ++i) {
    if (f > cap / static_cast<std::uint64_t>(i)) return cap + 1;
    f *= static_cast<std::uint64_t>(i);
  }
  return f;
}

std::uint64_t parseCount(const std::string& text, const std::string& source, const std::string& place,
                         const std::string& what) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(source, place, what + " must be a whole number, got \"" + text + "\"");
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc())
    throw InputError(source, place, what + " must be at most 18446744073709551615, got " + text);
  return v;
}

}  // namespace

std::vector<ArrivalOrder> allOrders(int n) {
  std::vector<ArrivalOrder> out;
  ArrivalOrder o(static_cast<std::size_t>(n));
  std::iota(o.begin(), o.end(), 0);
  do out.push_back(o);
  while (std::next_permutation(o.begin(), o.end()));
  return out;
}

std::vector<ArrivalOrder> sampledOrders(int n, std::uint64_t k, std::uint64_t seed) {
  const std::uint64_t total = factorialCapped(n, k);
  if (total <= k) return allOrders(n);
  SplitMix64 rng{seed};
  std::set<ArrivalOrder> drawn;
  while (drawn.size() < k) {
    ArrivalOrder o(static_cast<std::size_t>(n));
    std::iota(o.begin(), o.end(), 0);
    for (int i = n - 1; i > 0; --i) std::swap(o[i], o[rng.below(static_cast<std::uint64_t>(i) + 1)]);
    drawn.insert(std::move(o));
  }
  return {drawn.begin(), drawn.end()};
}

std::vector<ArrivalOrder> arrivalOrders(const Product& p, const std::string& text, const std::string& source) {
  const int n = p.partCount();
  const std::string place = "\"" + text + "\"";
  if (text == "all") {
    if (n > kMaxPartsForAllOrders)
      throw InputError(source, place,
                       "every order of " + std::to_string(n) + " parts is too many (at most " +
                           std::to_string(kMaxPartsForAllOrders) + " parts); use sample:K:SEED");
    return allOrders(n);
  }
  if (text.rfind("sample:", 0) == 0) {
    const auto fields = splitTrimmed(text.substr(7), ':');
    if (fields.size() != 2) throw InputError(source, place, "write a sample as sample:K:SEED");
    const std::uint64_t k = parseCount(fields[0], source, place, "K");
    const std::uint64_t seed = parseCount(fields[1], source, place, "SEED");
    constexpr std::uint64_t kMaxSample = 1000000;
    if (k < 1 || k > kMaxSample)
      throw InputError(source, place, "K must be 1 to " + std::to_string(kMaxSample) + ", got " + fields[0]);
    return sampledOrders(n, k, seed);
  }
  std::vector<ArrivalOrder> out;
  std::vector<std::string> orders = splitTrimmed(text, ';');
  if (orders.size() > 1 && orders.back().empty()) orders.pop_back();
  for (std::size_t k = 0; k < orders.size(); ++k) {
    const std::string where = "order " + std::to_string(k + 1) + " \"" + orders[k] + "\"";
    ArrivalOrder o;
    PartSet seen;
    for (const auto& name : splitTrimmed(orders[k], ',')) {
      const int i = p.partIndex(name);
      if (name.empty()) throw InputError(source, where, "empty part name (write all, sample:K:SEED, or part names separated by ',')");
      if (i < 0) throw InputError(source, where, "unknown part \"" + name + "\"" + p.partNameHint(name));
      if (seen.test(i)) throw InputError(source, where, "part \"" + name + "\" arrives twice");
      seen.set(i);
      o.push_back(i);
    }
    const PartSet missing = p.allParts().minus(seen);
    if (missing.any()) throw InputError(source, where, "the order leaves out " + p.partSetName(missing));
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace asmplan
