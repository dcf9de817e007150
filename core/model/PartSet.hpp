// A set of parts as a fixed-width bitset: part i is bit i.
// Subassemblies live on hot paths (graph generation, cut tests, counting), so
// they are plain words with no allocation. W words hold 64*W parts; the
// graph builder picks the smallest W that fits the product.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace asmplan {

inline constexpr int kMaxParts = 512;

template <int W>
struct BasicPartSet {
  static constexpr int kWords = W;
  std::array<std::uint64_t, W> w{};

  static BasicPartSet single(int i) {
    BasicPartSet s;
    s.set(i);
    return s;
  }
  static BasicPartSet firstN(int n) {
    BasicPartSet s;
    for (int k = 0; k < W; ++k) {
      const int lo = k * 64;
      if (n >= lo + 64) s.w[k] = ~std::uint64_t{0};
      else if (n > lo) s.w[k] = (std::uint64_t{1} << (n - lo)) - 1;
    }
    return s;
  }

  void set(int i) { w[i >> 6] |= std::uint64_t{1} << (i & 63); }
  void reset(int i) { w[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
  bool test(int i) const { return (w[i >> 6] >> (i & 63)) & 1; }

  bool any() const {
    std::uint64_t acc = 0;
    for (int k = 0; k < W; ++k) acc |= w[k];
    return acc != 0;
  }
  bool none() const { return !any(); }
  int count() const {
    int c = 0;
    for (int k = 0; k < W; ++k) c += std::popcount(w[k]);
    return c;
  }
  // Index of the lowest part, or -1 for the empty set.
  int lowest() const {
    for (int k = 0; k < W; ++k)
      if (w[k]) return k * 64 + std::countr_zero(w[k]);
    return -1;
  }
  bool intersects(const BasicPartSet& o) const {
    std::uint64_t acc = 0;
    for (int k = 0; k < W; ++k) acc |= w[k] & o.w[k];
    return acc != 0;
  }
  bool subsetOf(const BasicPartSet& o) const {
    std::uint64_t acc = 0;
    for (int k = 0; k < W; ++k) acc |= w[k] & ~o.w[k];
    return acc == 0;
  }

  BasicPartSet operator|(const BasicPartSet& o) const {
    BasicPartSet r;
    for (int k = 0; k < W; ++k) r.w[k] = w[k] | o.w[k];
    return r;
  }
  BasicPartSet operator&(const BasicPartSet& o) const {
    BasicPartSet r;
    for (int k = 0; k < W; ++k) r.w[k] = w[k] & o.w[k];
    return r;
  }
  BasicPartSet operator^(const BasicPartSet& o) const {
    BasicPartSet r;
    for (int k = 0; k < W; ++k) r.w[k] = w[k] ^ o.w[k];
    return r;
  }
  // Set difference: this \ o.
  BasicPartSet minus(const BasicPartSet& o) const {
    BasicPartSet r;
    for (int k = 0; k < W; ++k) r.w[k] = w[k] & ~o.w[k];
    return r;
  }
  BasicPartSet& operator|=(const BasicPartSet& o) {
    for (int k = 0; k < W; ++k) w[k] |= o.w[k];
    return *this;
  }
  BasicPartSet& operator&=(const BasicPartSet& o) {
    for (int k = 0; k < W; ++k) w[k] &= o.w[k];
    return *this;
  }
  bool operator==(const BasicPartSet& o) const {
    std::uint64_t diff = 0;  // word by word: the defaulted form calls memcmp
    for (int k = 0; k < W; ++k) diff |= w[k] ^ o.w[k];
    return diff == 0;
  }

  // Calls f(i) for every part i in increasing order.
  template <typename F>
  void forEach(F&& f) const {
    for (int k = 0; k < W; ++k) {
      std::uint64_t x = w[k];
      while (x) {
        f(k * 64 + std::countr_zero(x));
        x &= x - 1;
      }
    }
  }
  std::vector<int> indices() const {
    std::vector<int> out;
    forEach([&](int i) { out.push_back(i); });
    return out;
  }

  // Product order for sets of equal size: compares the sorted index lists
  // lexicographically, so {0,1,3} comes before {0,2,3}. The set holding the
  // smallest element that the two do not share comes first.
  bool lexLess(const BasicPartSet& o) const {
    for (int k = 0; k < W; ++k) {
      const std::uint64_t x = w[k] ^ o.w[k];
      if (x) return (w[k] & x & (~x + 1)) != 0;
    }
    return false;
  }

  std::size_t hash() const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int k = 0; k < W; ++k) {
      h ^= w[k] + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h);
  }
};

using PartSet = BasicPartSet<kMaxParts / 64>;

// Converts between widths; the parts beyond the narrower width must be absent.
template <int To, int From>
BasicPartSet<To> widen(const BasicPartSet<From>& s) {
  BasicPartSet<To> r;
  for (int k = 0; k < To && k < From; ++k) r.w[k] = s.w[k];
  return r;
}

struct PartSetHash {
  template <int W>
  std::size_t operator()(const BasicPartSet<W>& s) const {
    return s.hash();
  }
};

}  // namespace asmplan
