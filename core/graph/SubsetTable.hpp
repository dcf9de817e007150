// A map from subassemblies to a small state, for memoisation during graph
// generation. Direct-indexed by the mask for small products, otherwise an
// open-addressing hash keyed by a Zobrist hash that callers keep up to date
// incrementally (the hash of a set is the XOR of its parts' keys).
#pragma once

#include <algorithm>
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
      const std::size_t h0 = mix(z);
      const auto tag = static_cast<std::uint32_t>(h0 >> 32);
      for (std::size_t h = h0 & mask;; h = (h + 1) & mask) {
        Probe& p = index_[h];
        if (p.entry == kEmpty) {
          const auto id = static_cast<std::uint32_t>(keys_.size());
          keys_.push_back(s);
          states_.push_back(kUnknown);
          hashes_.push_back(z);
          p = {tag, id};
          if (keys_.size() * 2 > index_.size()) rehash(index_.size() * 2);
          return id;
        }
        if (p.tag == tag && same(keys_[p.entry], s)) return p.entry;
      }
    }
  }
  // The state of s without adding it: kUnknown when it is absent. A const
  // lookup, so several threads may call it while none calls slot().
  std::int32_t find(const BasicPartSet<W>& s, std::uint64_t z) const {
    if constexpr (Direct) {
      (void)z;
      return state_[static_cast<std::size_t>(s.w[0])];
    } else {
      const std::size_t mask = index_.size() - 1;
      const std::size_t h0 = mix(z);
      const auto tag = static_cast<std::uint32_t>(h0 >> 32);
      for (std::size_t h = h0 & mask;; h = (h + 1) & mask) {
        const Probe& p = index_[h];
        if (p.entry == kEmpty) return kUnknown;
        if (p.tag == tag && same(keys_[p.entry], s)) return states_[p.entry];
      }
    }
  }
  // A bound on bytes() once `more` keys are added (the vectors' growth
  // included), for a caller that checks a memory budget ahead.
  std::size_t bytesAfter(std::size_t more) const {
    if constexpr (Direct) {
      (void)more;
      return bytes();
    } else {
      const std::size_t keys = keys_.size() + more;
      auto grown = [&](std::size_t capacity) {  // doubled as push_back does
        while (capacity < keys) capacity = std::max<std::size_t>(2 * capacity, 1);
        return capacity;
      };
      std::size_t index = index_.size();
      while (keys * 2 > index) index *= 2;
      return grown(states_.capacity()) * sizeof(std::int32_t) + grown(hashes_.capacity()) * sizeof(std::uint64_t) +
             grown(keys_.capacity()) * sizeof(BasicPartSet<W>) + index * sizeof(Probe);
    }
  }
  // Hints for a slot() call to come, in two stages a few calls apart: the
  // index probe for z, then (once it has arrived) the key and state it
  // names. A large graph's table is far bigger than the cache, and a lookup
  // otherwise waits for both in turn.
  void prefetchProbe(std::uint64_t z) const {
    if constexpr (Direct) (void)z;
    else __builtin_prefetch(&index_[mix(z) & (index_.size() - 1)]);
  }
  void prefetchEntry(std::uint64_t z) const {
    if constexpr (Direct) {
      (void)z;
    } else {
      const Probe& p = index_[mix(z) & (index_.size() - 1)];
      if (p.entry == kEmpty) return;
      // A key of several words may straddle two cache lines: both.
      const char* key = reinterpret_cast<const char*>(&keys_[p.entry]);
      __builtin_prefetch(key);
      if constexpr (sizeof(BasicPartSet<W>) > 8) __builtin_prefetch(key + sizeof(BasicPartSet<W>) - 1);
      __builtin_prefetch(&states_[p.entry]);
    }
  }
  // The memory it holds.
  std::size_t bytes() const {
    return (state_.capacity() + states_.capacity()) * sizeof(std::int32_t) + hashes_.capacity() * sizeof(std::uint64_t) +
           keys_.capacity() * sizeof(BasicPartSet<W>) + index_.capacity() * sizeof(Probe);
  }
  std::int32_t& state(std::size_t slot) {
    if constexpr (Direct) return state_[slot];
    else return states_[slot];
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  // Eight bytes, so that the index of a large graph stays in cache: the
  // upper half of the mixed hash as a tag (the lower half picked the slot),
  // and the entry, whose key is compared only when the tags agree.
  struct Probe {
    std::uint32_t tag = 0;
    std::uint32_t entry = kEmpty;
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
    index_.assign(capacity, Probe{});
    const std::size_t mask = capacity - 1;
    for (std::size_t id = 0; id < keys_.size(); ++id) {
      const std::size_t h0 = mix(hashes_[id]);
      std::size_t h = h0 & mask;
      while (index_[h].entry != kEmpty) h = (h + 1) & mask;
      index_[h] = {static_cast<std::uint32_t>(h0 >> 32), static_cast<std::uint32_t>(id)};
    }
  }

  std::vector<std::int32_t> state_;  // direct
  // hashed: by entry
  std::vector<BasicPartSet<W>> keys_;
  std::vector<std::int32_t> states_;
  std::vector<std::uint64_t> hashes_;  // the callers' Zobrist hashes, to rehash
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
