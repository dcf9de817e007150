// A 128-bit digest of a sequence of values, for naming what was computed
// from them (the blocking relation's cache). Not cryptographic: it tells
// apart the inputs a user's own runs produce, not inputs made to collide.
// Two independent 64-bit lanes, each word mixed in by multiply and shift,
// and a final avalanche of both; the same on every platform (words are read
// little-endian, as every machine asmplan builds on stores them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace asmplan {

class Digest {
 public:
  // The bytes of one call, then their count: two calls never read as one.
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t k = 0;
    for (; k + 8 <= bytes; k += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + k, 8);
      word(w);
    }
    if (k < bytes) {
      std::uint64_t w = 0;
      std::memcpy(&w, p + k, bytes - k);
      word(w);
    }
    word(bytes);
  }
  template <typename T>
    requires std::is_trivially_copyable_v<T>
  void value(const T& v) {
    add(&v, sizeof v);
  }
  void text(const std::string& s) { add(s.data(), s.size()); }

  // 32 lower-case hexadecimal digits.
  std::string hex() const {
    std::uint64_t x = finish(a_ ^ rotl(b_, 17)), y = finish(b_ + x);
    static const char* digits = "0123456789abcdef";
    std::string out(32, '0');
    for (int i = 0; i < 16; ++i) {
      out[static_cast<std::size_t>(15 - i)] = digits[x & 15], x >>= 4;
      out[static_cast<std::size_t>(31 - i)] = digits[y & 15], y >>= 4;
    }
    return out;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int r) { return x << r | x >> (64 - r); }
  static std::uint64_t finish(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  void word(std::uint64_t w) {
    a_ = (a_ ^ w) * 0x9E3779B97F4A7C15ull;
    a_ ^= a_ >> 32;
    b_ = rotl(b_ + w, 29) * 0xC2B2AE3D27D4EB4Full;
    b_ ^= b_ >> 29;
  }

  std::uint64_t a_ = 0x243F6A8885A308D3ull, b_ = 0x13198A2E03707344ull;
};

}  // namespace asmplan
