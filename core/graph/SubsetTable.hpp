// A map from subassemblies to a small state, for memoisation during graph
// generation. Direct-indexed by the mask for small products, otherwise an
// open-addressing hash keyed by a Zobrist hash that callers keep up to date
// incrementally (the hash of a set is the XOR of its parts' keys).
#pragma once

#include <cstdint>
#include <vector>

#include "core/model/PartSet.hpp"

namespace asmplan {

template <int W, bool Direct>
class SubsetTable {
 public:
  static constexpr std::int32_t kUnknown = -1;

  explicit SubsetTable(int parts) {
    if constexpr (Direct) state_.assign(std::size_t{1} << parts, kUnknown);
    else index_.assign(std::size_t{1} << 12, Probe{});
  }

  // The slot of s (created as kUnknown when absent); z is s's Zobrist hash.
  // Slot numbers stay valid while the table grows.
  std::size_t slot(const BasicPartSet<W>& s, std::uint64_t z) {
    if constexpr (Direct) {
      (void)z;
      return static_cast<std::size_t>(s.w[0]);
    } else {
      const std::size_t mask = index_.size() - 1;
      for (std::size_t h = mix(z) & mask;; h = (h + 1) & mask) {
        Probe& p = index_[h];
        if (p.entry == kEmpty) {
          const auto id = static_cast<std::uint32_t>(entries_.size());
          entries_.push_back({s, kUnknown});
          p = {z, id};
          if (entries_.size() * 2 > index_.size()) rehash(index_.size() * 2);
          return id;
        }
        if (p.hash == z && same(entries_[p.entry].key, s)) return p.entry;
      }
    }
  }
  // The memory it holds.
  std::size_t bytes() const {
    return state_.capacity() * sizeof(std::int32_t) + entries_.capacity() * sizeof(Entry) +
           index_.capacity() * sizeof(Probe);
  }
  std::int32_t& state(std::size_t slot) {
    if constexpr (Direct) return state_[slot];
    else return entries_[slot].state;
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  struct Probe {
    std::uint64_t hash = 0;
    std::uint32_t entry = kEmpty;
  };
  struct Entry {
    BasicPartSet<W> key;
    std::int32_t state;
  };
  // Word by word: the defaulted comparison calls memcmp, which is slower for 1-8 words.
  static bool same(const BasicPartSet<W>& a, const BasicPartSet<W>& b) {
    std::uint64_t diff = 0;
    for (int k = 0; k < W; ++k) diff |= a.w[k] ^ b.w[k];
    return diff == 0;
  }
  static std::size_t mix(std::uint64_t z) {
    z ^= z >> 33;
    z *= 0xff51afd7ed558ccdull;
    z ^= z >> 33;
    return static_cast<std::size_t>(z);
  }
  void rehash(std::size_t capacity) {
    std::vector<Probe> old = std::move(index_);
    index_.assign(capacity, Probe{});
    const std::size_t mask = capacity - 1;
    for (const Probe& p : old) {
      if (p.entry == kEmpty) continue;
      std::size_t h = mix(p.hash) & mask;
      while (index_[h].entry != kEmpty) h = (h + 1) & mask;
      index_[h] = p;
    }
  }

  std::vector<std::int32_t> state_;  // direct
  std::vector<Entry> entries_;       // hashed
  std::vector<Probe> index_;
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
