#include "core/counting/ModularCounts.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>
#include <tuple>
#include <type_traits>
#include <utility>

namespace asmplan {

namespace {

using u64 = std::uint64_t;
using u128 = unsigned __int128;

u64 mulMod(u64 a, u64 b, u64 p) { return static_cast<u64>(static_cast<u128>(a) * b % p); }

u64 powMod(u64 a, u64 e, u64 p) {
  u64 r = 1;
  for (a %= p; e; e >>= 1, a = mulMod(a, a, p))
    if (e & 1) r = mulMod(r, a, p);
  return r;
}

// Deterministic Miller-Rabin for 64-bit numbers.
bool isPrime(u64 n) {
  if (n < 2) return false;
  for (u64 q : {2ull, 3ull, 5ull, 7ull, 11ull, 13ull, 17ull, 19ull, 23ull, 29ull, 31ull, 37ull})
    if (n % q == 0) return n == q;
  u64 d = n - 1;
  int s = 0;
  while (!(d & 1)) d >>= 1, ++s;
  for (u64 a : {2ull, 3ull, 5ull, 7ull, 11ull, 13ull, 17ull, 19ull, 23ull, 29ull, 31ull, 37ull}) {
    u64 x = powMod(a, d, n);
    if (x == 1 || x == n - 1) continue;
    bool composite = true;
    for (int r = 1; r < s && composite; ++r) {
      x = mulMod(x, x, n);
      composite = x != n - 1;
    }
    if (composite) return false;
  }
  return true;
}

// The primes are below 2^62: a residue product is below 2^124, and fifteen
// of them can be summed in 128 bits before one reduction.
constexpr int kPrimeBits = 62;
constexpr int kSumsPerReduction = 15;

// The largest primes below 2^kPrimeBits, as many as asked; found once,
// shared by every thread.
std::vector<u64> primes(std::size_t count) {
  static std::mutex mutex;
  static std::vector<u64> found;
  std::lock_guard<std::mutex> lock(mutex);
  for (u64 c = found.empty() ? (u64{1} << kPrimeBits) - 1 : found.back() - 2; found.size() < count; c -= 2)
    if (isPrime(c)) found.push_back(c);
  return {found.begin(), found.begin() + static_cast<std::ptrdiff_t>(count)};
}

// Bits of an upper bound on x (x >= 0, finite), with a margin far beyond the
// long double rounding error of the bounding pass.
std::size_t boundBits(long double x) {
  if (x < 1) return 1;
  return static_cast<std::size_t>(std::ceil(std::log2(x))) + 16;
}

BigInt crt(const std::vector<u64>& residues, const std::vector<u64>& ps) {
  // Garner: x = r0 + p0 (t1 + p1 (t2 + ...)), built up one prime at a time.
  BigInt x = residues[0], m = ps[0];
  for (std::size_t i = 1; i < residues.size(); ++i) {
    const u64 p = ps[i];
    const u64 xm = static_cast<u64>(x % p);
    const u64 mm = static_cast<u64>(m % p);
    const u64 diff = (residues[i] + p - xm) % p;
    const u64 t = mulMod(diff, powMod(mm, p - 2, p), p);
    x += m * t;
    m *= p;
  }
  return x;
}

}  // namespace

std::optional<TreeSequenceCounts> countTreesAndSequencesModular(const AndOrGraph& g, bool trees, bool sequences,
                                                                unsigned threads) {
  const std::size_t n = g.nodeCount();
  if (n == 0) return TreeSequenceCounts{0, 0};
  if (g.maxArity() > 2) return std::nullopt;
  std::vector<int> size(n);
  for (std::size_t v = 0; v < n; ++v) size[v] = g.nodeSize(v);
  const int parts = g.partCount();

  // Bounding pass. Sequences in the scaled form E(v) = S(v) / (|v|-1)!, for
  // which E(v) = (sum over hyperarcs of E(c1) E(c2)) / (|v|-1). In double
  // when the bounds stay finite there (twice as fast as long double over
  // millions of hyperarcs), else in long double. Scaled values can be small
  // (1/(|v|-1)! for one sequence): in double each is kept above 1e-150, so
  // that every product of two stays a normal number, or the pass is redone.
  const auto bound = [&]<typename Real>(Real) -> std::pair<long double, long double> {
    std::vector<Real> bt(n), be(n);
    for (std::size_t v = n; v-- > 0;) {
      if (size[v] == 1) {
        bt[v] = be[v] = 1;
        continue;
      }
      Real t = 0, e = 0;
      for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h) {
        const auto k = g.arcChildren(h);
        t += bt[k[0]] * bt[k[1]];
        e += be[k[0]] * be[k[1]];
      }
      bt[v] = t;
      be[v] = e / static_cast<Real>(size[v] - 1);
      if (std::is_same_v<Real, double> && be[v] != 0 && be[v] < 1e-150) return {HUGE_VALL, HUGE_VALL};
    }
    return {bt[0], be[0]};
  };
  auto [treeBound, scaledBound] = bound(0.0);
  if (!std::isfinite(treeBound) || !std::isfinite(scaledBound)) std::tie(treeBound, scaledBound) = bound(0.0L);
  long double fact = 1;
  for (int i = 2; i < parts; ++i) fact *= i;
  const long double seqBound = scaledBound * fact;
  if (!std::isfinite(treeBound) || !std::isfinite(seqBound)) return std::nullopt;
  const std::size_t pt = trees ? (boundBits(treeBound) + kPrimeBits - 1) / kPrimeBits : 0;
  const std::size_t pe = sequences ? (boundBits(seqBound) + kPrimeBits - 1) / kPrimeBits : 0;
  const std::size_t total = std::max(pt, pe);
  const std::vector<u64> ps = primes(total);

  // Residues, eight primes at a time: one cache line per node and group.
  // The groups are independent: they share the workers, each with its own
  // residue arrays (16 words a node), as many at once as 1 GiB allows.
  constexpr std::size_t G = 8;
  constexpr std::uint32_t kAhead = 4;
  const std::size_t arcs = g.hyperarcCount();
  std::vector<u64> treeRes(total), seqRes(total);
  const std::size_t groups = (total + G - 1) / G;
  const std::size_t arrayBytes = n * G * 2 * sizeof(u64);
  const std::size_t workers =
      std::clamp<std::size_t>(std::min<std::size_t>(threads, (std::size_t{1} << 30) / std::max<std::size_t>(arrayBytes, 1)),
                              1, groups);
  std::atomic<std::size_t> nextGroup{0};
  auto work = [&] {
    std::vector<u64> t(n * G), e(n * G);
    for (std::size_t group; (group = nextGroup++) < groups;) {
      const std::size_t g0 = group * G;
      const std::size_t gn = std::min(G, total - g0);
      const bool doT = g0 < pt, doE = g0 < pe;
      std::vector<u64> inv((static_cast<std::size_t>(parts) + 1) * G, 0);
      for (int k = 1; k <= parts; ++k)
        for (std::size_t j = 0; j < gn; ++j) inv[k * G + j] = powMod(static_cast<u64>(k), ps[g0 + j] - 2, ps[g0 + j]);
      for (std::size_t v = n; v-- > 0;) {
        u64* tv = &t[v * G];
        u64* ev = &e[v * G];
        if (size[v] == 1) {
          for (std::size_t j = 0; j < G; ++j) tv[j] = ev[j] = 1;
          continue;
        }
        u128 at[G] = {}, ae[G] = {};
        int pending = 0;
        for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h) {
          // The children's residues are scattered over the node array: ask
          // for those of a hyperarc a few ahead while this one is summed.
          if (h + kAhead < arcs) {
            const auto ahead = g.arcChildren(h + kAhead);
            if (doT) __builtin_prefetch(&t[ahead[0] * G]), __builtin_prefetch(&t[ahead[1] * G]);
            if (doE) __builtin_prefetch(&e[ahead[0] * G]), __builtin_prefetch(&e[ahead[1] * G]);
          }
          const auto k = g.arcChildren(h);
          const u64* ta = &t[k[0] * G];
          const u64* tb = &t[k[1] * G];
          const u64* ea = &e[k[0] * G];
          const u64* eb = &e[k[1] * G];
          if (doT)
            for (std::size_t j = 0; j < G; ++j) at[j] += static_cast<u128>(ta[j]) * tb[j];
          if (doE)
            for (std::size_t j = 0; j < G; ++j) ae[j] += static_cast<u128>(ea[j]) * eb[j];
          if (++pending == kSumsPerReduction) {
            for (std::size_t j = 0; j < gn; ++j) {
              if (doT) at[j] %= ps[g0 + j];
              if (doE) ae[j] %= ps[g0 + j];
            }
            pending = 0;
          }
        }
        for (std::size_t j = 0; j < G; ++j) {
          if (j >= gn) {
            tv[j] = ev[j] = 0;
            continue;
          }
          const u64 p = ps[g0 + j];
          tv[j] = doT ? static_cast<u64>(at[j] % p) : 0;
          ev[j] = doE ? mulMod(static_cast<u64>(ae[j] % p), inv[(size[v] - 1) * G + j], p) : 0;
        }
      }
      for (std::size_t j = 0; j < gn; ++j) {
        const u64 p = ps[g0 + j];
        treeRes[g0 + j] = t[j];
        u64 f = 1;  // S(root) = (N-1)! E(root)
        for (int i = 2; i < parts; ++i) f = mulMod(f, static_cast<u64>(i), p);
        seqRes[g0 + j] = mulMod(e[j], f, p);
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < workers; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  treeRes.resize(pt);
  seqRes.resize(pe);
  std::vector<u64> ptPrimes(ps.begin(), ps.begin() + static_cast<std::ptrdiff_t>(pt));
  std::vector<u64> pePrimes(ps.begin(), ps.begin() + static_cast<std::ptrdiff_t>(pe));
  return TreeSequenceCounts{pt ? crt(treeRes, ptPrimes) : BigInt(0), pe ? crt(seqRes, pePrimes) : BigInt(0)};
}

}  // namespace asmplan
