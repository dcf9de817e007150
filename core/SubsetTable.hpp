// A map from subassemblies to a small state, for memoisation during graph
// generation. Direct-indexed by the mask for small products, otherwise an
// open-addressing hash keyed by a Zobrist hash that callers keep up to date
// incrementally (the hash of a set is the XOR of its parts' keys).
#pragma once

#include <cstdint>
#include <vector>

#include "core/PartSet.hpp"

namespace asmplan {

template <int W, bool Direct>
class SubsetTable {
 public:
  static constexpr std::int32_t kUnknown = -1;

  explicit SubsetTable(int parts) {
    if constexpr (Direct) state_.assign(std::size_t{1} << parts, kUnknown);
    else rehash(1 << 12);
  }

  // The slot of s (created as kUnknown when absent); z is s's Zobrist hash.
  // Slot numbers stay valid while the table grows.
  std::size_t slot(const BasicPartSet<W>& s, std::uint64_t z) {
    if constexpr (Direct) {
      (void)z;
      return static_cast<std::size_t>(s.w[0]);
    } else {
      std::size_t mask = index_.size() - 1;
      for (std::size_t h = mix(z) & mask;; h = (h + 1) & mask) {
        const std::uint32_t e = index_[h];
        if (e == kEmpty) {
          const auto id = static_cast<std::uint32_t>(keys_.size());
          keys_.push_back(s);
          hashes_.push_back(z);
          state_.push_back(kUnknown);
          index_[h] = id;
          if (keys_.size() * 2 > index_.size()) rehash(index_.size() * 2);
          return id;
        }
        if (hashes_[e] == z && keys_[e] == s) return e;
      }
    }
  }
  std::int32_t& state(std::size_t slot) { return state_[slot]; }
  std::size_t size() const { return state_.size(); }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  static std::size_t mix(std::uint64_t z) {
    z ^= z >> 33;
    z *= 0xff51afd7ed558ccdull;
    z ^= z >> 33;
    return static_cast<std::size_t>(z);
  }
  void rehash(std::size_t capacity) {
    index_.assign(capacity, kEmpty);
    const std::size_t mask = capacity - 1;
    for (std::uint32_t e = 0; e < keys_.size(); ++e) {
      std::size_t h = mix(hashes_[e]) & mask;
      while (index_[h] != kEmpty) h = (h + 1) & mask;
      index_[h] = e;
    }
  }

  std::vector<std::int32_t> state_;
  std::vector<BasicPartSet<W>> keys_;
  std::vector<std::uint64_t> hashes_;
  std::vector<std::uint32_t> index_;
};

// Deterministic 64-bit keys for Zobrist hashing (splitmix64).
inline std::vector<std::uint64_t> zobristKeys(int parts) {
  std::vector<std::uint64_t> keys(parts);
  std::uint64_t x = 0x243F6A8885A308D3ull;
  for (auto& k : keys) {
    x += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    k = z ^ (z >> 31);
  }
  return keys;
}

}  // namespace asmplan
