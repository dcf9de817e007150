#include "core/counting/ModularCounts.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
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
  // Each node's bounds give the primes its own counts need (below).
  std::vector<double> log2fact(static_cast<std::size_t>(std::max(parts, 1)), 0.0);  // log2 (k!)
  for (std::size_t k = 2; k < log2fact.size(); ++k) log2fact[k] = log2fact[k - 1] + std::log2(static_cast<double>(k));
  std::vector<std::uint16_t> needT(n), needS(n);  // primes for T(v) and S(v), before the caps below
  const auto primesFor = [](long double log2Bound) -> std::uint16_t {  // as boundBits, from the bound's logarithm
    if (std::isnan(log2Bound)) return 65535;  // no bound: every prime (capped below)
    const long double bits = log2Bound < 0 ? 1 : std::ceil(log2Bound) + 16;
    return static_cast<std::uint16_t>(std::min<long double>((bits + kPrimeBits - 1) / kPrimeBits, 65535));
  };
  const auto bound = [&]<typename Real>(Real) -> std::pair<long double, long double> {
    std::vector<Real> bt(n), be(n);
    for (std::size_t v = n; v-- > 0;) {
      if (size[v] == 1) {
        bt[v] = be[v] = 1;
      } else {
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
      needT[v] = primesFor(bt[v] > 0 ? std::log2(static_cast<long double>(bt[v])) : -1);
      needS[v] = primesFor(be[v] > 0 ? std::log2(static_cast<long double>(be[v])) + log2fact[size[v] - 1] : -1);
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

  // Residues, eight primes at a time: one cache line per node and group,
  // each group with its own residue arrays (16 words a node), as many at
  // once as 1 GiB allows.
  //
  // A node whose counts are below the product of the primes of the groups
  // before is not summed over its hyperarcs again: its counts are known,
  // kept in mixed radix over those primes (Garner's digits, found as the
  // groups go), and their residues for later primes follow from the digits
  // in a few operations per prime. Most nodes are small: chain:400's
  // sequences need 47 primes, a node of 100 parts 9. A group then waits,
  // node by node, for the group before (the digits come from it), and the
  // groups pass along the workers as a pipeline. Without room for the
  // digits (1 GiB), every node is summed in every group.
  constexpr std::size_t G = 8;
  constexpr std::uint32_t kAhead = 4;
  const std::size_t arcs = g.hyperarcCount();
  std::vector<std::size_t> offT(n + 1, 0), offS(n + 1, 0);  // each node's digits
  for (std::size_t v = 0; v < n; ++v) {
    if (size[v] == 1) needT[v] = needS[v] = 1;
    needT[v] = static_cast<std::uint16_t>(std::min<std::size_t>(needT[v], pt));
    needS[v] = static_cast<std::uint16_t>(std::min<std::size_t>(needS[v], pe));
    offT[v + 1] = offT[v] + needT[v];
    offS[v + 1] = offS[v] + needS[v];
  }
  const bool lift = (offT[n] + offS[n]) * sizeof(u64) <= (std::size_t{1} << 30);
  if (!lift) {  // all summed, no digits
    std::fill(needT.begin(), needT.end(), static_cast<std::uint16_t>(pt));
    std::fill(needS.begin(), needS.end(), static_cast<std::uint16_t>(pe));
  }
  std::vector<u64> digT(lift ? offT[n] : 0), digS(lift ? offS[n] : 0);
  // radix[l * total + j] = (p_0 ... p_{l-1}) mod p_j; radixInv[i] = 1 / radix[i][i] mod p_i.
  std::vector<u64> radix(lift ? total * total : 0), radixInv(lift ? total : 0);
  for (std::size_t j = 0; lift && j < total; ++j) {
    u64 r = 1 % ps[j];
    for (std::size_t l = 0; l < total; ++l) {
      radix[l * total + j] = r;
      r = mulMod(r, ps[l] % ps[j], ps[j]);
    }
    radixInv[j] = powMod(radix[j * total + j], ps[j] - 2, ps[j]);
  }
  // sum over l < count of digits[l] radix[l][j], mod p_j.
  const auto mixed = [&](const u64* digits, std::size_t count, std::size_t j) {
    u128 acc = 0;
    for (std::size_t l = 0; l < count; ++l) {
      acc += static_cast<u128>(digits[l]) * radix[l * total + j];
      if ((l + 1) % kSumsPerReduction == 0) acc %= ps[j];
    }
    return static_cast<u64>(acc % ps[j]);
  };
  // Garner: the digit i of a count whose residue mod p_i is r, digits < i known.
  const auto digit = [&](u64* digits, std::size_t i, u64 r) {
    const u64 p = ps[i];
    digits[i] = mulMod((r + p - mixed(digits, i, i)) % p, radixInv[i], p);
  };

  // The groups of the trees and those of the sequences are two chains
  // (a group needs the digits of the one before it in its chain only),
  // interleaved: the first of each run at once, the later, lighter ones
  // (more of their nodes lifted) as a pipeline.
  struct Group {
    bool trees;
    std::size_t first, count;  // its primes
    std::size_t after;         // the group before it in its chain, or itself
  };
  std::vector<Group> groupList;
  for (std::size_t k = 0; k * G < total; ++k)
    for (const bool ofTrees : {false, true}) {
      const std::size_t primesOf = ofTrees ? pt : pe;
      if (k * G >= primesOf) continue;
      std::size_t after = groupList.size();
      for (std::size_t q = 0; q < groupList.size(); ++q)
        if (groupList[q].trees == ofTrees && groupList[q].first + G == k * G) after = q;
      groupList.push_back({ofTrees, k * G, std::min(G, primesOf - k * G), after});
    }
  std::vector<u64> treeRes(total), seqRes(total);
  const std::size_t groups = groupList.size();
  const std::size_t arrayBytes = n * G * 2 * sizeof(u64);
  // One worker for a small graph: a thread takes longer to start than its
  // share.
  const std::size_t workers =
      arcs < (std::size_t{1} << 16)
          ? 1
          : std::clamp<std::size_t>(
                std::min<std::size_t>(threads, (std::size_t{1} << 30) / std::max<std::size_t>(arrayBytes, 1)), 1,
                std::max<std::size_t>(groups, 1));
  std::atomic<std::size_t> nextGroup{0};
  std::unique_ptr<std::atomic<std::size_t>[]> done(new std::atomic<std::size_t>[std::max<std::size_t>(groups, 1)]);
  for (std::size_t k = 0; k < groups; ++k) done[k] = 0;  // nodes finished, per group
  auto work = [&] {
    std::vector<u64> t(n * G), e(n * G);
    for (std::size_t group; (group = nextGroup++) < groups;) {
      const Group& gr = groupList[group];
      const std::size_t g0 = gr.first;
      const std::size_t gn = gr.count;
      const bool doT = gr.trees, doE = !gr.trees;
      // Per prime of the group: 1/k, k! and 1/k! for k up to the parts.
      const std::size_t rows = static_cast<std::size_t>(parts) + 1;
      std::vector<u64> inv(rows * G, 0), fac(rows * G, 0), invFac(rows * G, 0);
      for (std::size_t j = 0; j < gn; ++j) {
        const u64 p = ps[g0 + j];
        fac[j] = invFac[j] = 1;
        for (std::size_t k = 1; k < rows; ++k) {
          // 1/k = -(p / k) / (p mod k), from the smaller p mod k (k < p).
          inv[k * G + j] = k == 1 ? 1 : mulMod(p - p / k, inv[(p % k) * G + j], p);
          fac[k * G + j] = mulMod(fac[(k - 1) * G + j], static_cast<u64>(k), p);
          invFac[k * G + j] = mulMod(invFac[(k - 1) * G + j], inv[k * G + j], p);
        }
      }
      for (std::size_t v = n; v-- > 0;) {
        if (lift && gr.after != group) {  // this node's digits of the groups before
          const std::size_t ready = n - v;
          for (unsigned spins = 0; done[gr.after].load(std::memory_order_acquire) < ready; ++spins)
            if (spins > 64) std::this_thread::yield();
        }
        u64* tv = &t[v * G];
        u64* ev = &e[v * G];
        const std::size_t f = static_cast<std::size_t>(size[v] - 1);  // S(v) = f! E(v)
        const bool sumT = doT && needT[v] > g0, sumE = doE && needS[v] > g0;
        if (size[v] == 1) {
          for (std::size_t j = 0; j < G; ++j) tv[j] = ev[j] = j < gn ? 1 : 0;
        } else {
          u128 at[G] = {}, ae[G] = {};
          int pending = 0;
          for (std::uint32_t h = sumT || sumE ? g.firstArc(v) : g.lastArc(v); h < g.lastArc(v); ++h) {
            // The children's residues are scattered over the node array: ask
            // for those of a hyperarc a few ahead while this one is summed.
            if (h + kAhead < arcs) {
              const auto ahead = g.arcChildren(h + kAhead);
              if (sumT) __builtin_prefetch(&t[ahead[0] * G]), __builtin_prefetch(&t[ahead[1] * G]);
              if (sumE) __builtin_prefetch(&e[ahead[0] * G]), __builtin_prefetch(&e[ahead[1] * G]);
            }
            const auto k = g.arcChildren(h);
            const u64* ta = &t[k[0] * G];
            const u64* tb = &t[k[1] * G];
            const u64* ea = &e[k[0] * G];
            const u64* eb = &e[k[1] * G];
            if (sumT)
              for (std::size_t j = 0; j < G; ++j) at[j] += static_cast<u128>(ta[j]) * tb[j];
            if (sumE)
              for (std::size_t j = 0; j < G; ++j) ae[j] += static_cast<u128>(ea[j]) * eb[j];
            if (++pending == kSumsPerReduction) {
              for (std::size_t j = 0; j < gn; ++j) {
                if (sumT) at[j] %= ps[g0 + j];
                if (sumE) ae[j] %= ps[g0 + j];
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
            tv[j] = !doT  ? 0
                    : sumT ? static_cast<u64>(at[j] % p)
                           : mixed(&digT[offT[v]], needT[v], g0 + j);
            ev[j] = !doE  ? 0
                    : sumE ? mulMod(static_cast<u64>(ae[j] % p), inv[f * G + j], p)
                           : mulMod(mixed(&digS[offS[v]], needS[v], g0 + j), invFac[f * G + j], p);
          }
        }
        if (lift) {  // the digits of the primes of this group that the node's counts need
          for (std::size_t j = 0; sumT && j < gn && g0 + j < needT[v]; ++j) digit(&digT[offT[v]], g0 + j, tv[j]);
          for (std::size_t j = 0; sumE && j < gn && g0 + j < needS[v]; ++j)
            digit(&digS[offS[v]], g0 + j, mulMod(ev[j], fac[f * G + j], ps[g0 + j]));
          done[group].store(n - v, std::memory_order_release);
        }
      }
      for (std::size_t j = 0; j < gn; ++j) {
        const u64 p = ps[g0 + j];
        if (doT) treeRes[g0 + j] = t[j];
        // S(root) = (N-1)! E(root)
        if (doE) seqRes[g0 + j] = mulMod(e[j], fac[static_cast<std::size_t>(std::max(parts - 1, 0)) * G + j], p);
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
