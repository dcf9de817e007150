#include "core/graph/AndOrGraphBuilder.hpp"

#include <cmath>
#include <sstream>

#include <algorithm>
#include <atomic>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <unordered_set>

#include "core/graph/AndOrGraphAssembler.hpp"
#include "core/support/ByteSize.hpp"
#include "core/model/Connectivity.hpp"
#include "core/model/Hierarchy.hpp"
#include "core/feasibility/Mobility.hpp"
#include "core/support/SplitMix64.hpp"
#include "core/support/ThreadCrew.hpp"
#include "core/graph/SubsetTable.hpp"

namespace asmplan {

namespace {

// Subset states beyond SubsetTable::kUnknown; node ids are >= 0.
constexpr std::int32_t kNotCsp = -2;
constexpr std::int32_t kCspNotNode = -3;

struct LimitHit {
  std::string why;
  BuildStatus status = BuildStatus::LimitReached;
  BuildLimit limit = BuildLimit::None;
};

// What the builder keeps per node and per hyperarc while building and in
// the assembled graph, for the memory budget (the table is counted apart).
template <int W>
constexpr double kNodeBytes = 2.0 * sizeof(BasicPartSet<W>) + 24;
constexpr double kHyperarcBytes = 36;


// A random path down the search tree of the connected sets of s that hold
// its lowest part (each step adds a random non-empty subset of the
// candidates, as enumerateConnected branches), for Knuth's estimator of the
// tree: `weight` is the product of the branchings so far, the number of
// tree nodes the current one stands for.
template <typename Set>
struct RandomPath {
  RandomPath(const Set& within, const std::vector<Set>& adjacency, SplitMix64& rng, std::vector<int>& scratch)
      : s(within), adj(adjacency), random(rng), idx(scratch) {
    const int v0 = s.lowest();
    c = Set::single(v0);
    excluded = c;
    nbrs = (adj[static_cast<std::size_t>(v0)] & s).minus(c);
  }
  // One step down; false at a leaf. `wide` when a step has 60 candidates or
  // more (over 2^60 branches: the tree is beyond any limit).
  bool step(bool& wide) {
    const Set cand = nbrs.minus(excluded);
    if (cand.none()) return false;
    idx.clear();
    cand.forEach([&](int i) { idx.push_back(i); });
    const int m = static_cast<int>(idx.size());
    if (m >= 60) {
      wide = true;
      return false;
    }
    weight *= std::ldexp(1.0, m) - 1;
    branched = branched || m > 1;
    std::uint64_t pick = 0;
    while (pick == 0) pick = random.next() & ((std::uint64_t{1} << m) - 1);
    Set t, tadj;
    for (int b = 0; b < m; ++b)
      if (pick >> b & 1) t.set(idx[static_cast<std::size_t>(b)]), tadj |= adj[static_cast<std::size_t>(idx[static_cast<std::size_t>(b)])];
    excluded |= cand;
    c |= t;
    nbrs = ((nbrs | tadj) & s).minus(c);
    return true;
  }

  const Set& s;
  const std::vector<Set>& adj;
  SplitMix64& random;
  std::vector<int>& idx;
  Set c, excluded, nbrs;
  double weight = 1;
  bool branched = false;  // a step had a choice: the path was random
};

template <int W, bool Direct>
class Builder {
 public:
  using Set = BasicPartSet<W>;

  Builder(const Product& p, const SplitFeasibility& f, const BuildOptions& o)
      : p_(p), feas_(f), costs_(p), opt_(o), n_(p.partCount()), table_(p.partCount()),
        zob_(zobristKeys(p.partCount())), hierarchy_(p) {
    const auto adj = p.adjacency();
    for (const auto& a : adj) adj_.push_back(widen<W>(a));
    if (!hierarchy_.flat())
      for (const auto& l : hierarchy_.levels()) levels_.push_back(unitsOf(l));
    for (const auto& u : p.unstable) unstable_.insert(widen<W>(u));
    for (const auto& l : p.liaisons) allRigid_ = allRigid_ && l.joint.type == JointType::Rigid;
    bySize_.resize(n_ + 1);
    serial_.scratch.resize(n_ + 1);
  }

  SplitEstimate estimate() const {
    const auto [splits, worst] = largestEstimate();
    return {splits, hierarchy_.levels()[worst].name, estimateNodes()};
  }

  BuildResult run() {
    BuildResult r;
    const Set all = root();
    if (!connected(all)) {
      r.status = BuildStatus::NotAssemblable;
      r.message = "the liaison graph is not connected";
      return r;
    }
    if (unstable_.count(all)) {
      r.status = BuildStatus::NotAssemblable;
      r.message = "the whole product is declared unstable";
      return r;
    }
    if (opt_.stability && !opt_.stability->stable(all)) {
      r.status = BuildStatus::NotAssemblable;
      r.message = "the whole product does not stand under gravity: " + opt_.stability->explain(p_, widen<8>(all)) +
                  " (product.json \"stability\")";
      return r;
    }
    const auto [splits, worst] = largestEstimate();
    if (splits > opt_.maxRootSplits) {
      r.status = BuildStatus::LimitReached;
      std::ostringstream m;
      m.precision(2);
      const std::string& name = hierarchy_.levels()[worst].name;
      m << (name.empty() ? "the whole product" : "the subassembly \"" + name + "\"") << " has about " << splits
        << (levels_.empty() ? " candidate splits along its liaisons" : " candidate splits of its units")
        << " (estimated), more than the limit of " << opt_.maxRootSplits;
      r.message = m.str();
      r.limit = BuildLimit::Splits;
      r.splitsEstimated = splits;
      return r;
    }
    // The nodes, bounded by the connected subassemblies: refused when that
    // bound is clearly beyond the limits (twice: it is an estimate, and
    // geometry removes some); otherwise the build stops if it gets there.
    const double nodes = estimateNodes();
    const double bytes = nodes * kNodeBytes<W>;
    if (nodes > 2.0 * static_cast<double>(opt_.maxNodes) || (opt_.maxBytes > 0 && bytes > 2.0 * opt_.maxBytes)) {
      r.status = BuildStatus::LimitReached;
      std::ostringstream m;
      m.precision(3);
      m << "the graph may have up to about " << nodes << " nodes (its connected subassemblies, estimated before "
        << "geometry rules any out), " << byteSizeText(bytes) << " for the nodes alone: far more than ";
      r.limit = nodes > 2.0 * static_cast<double>(opt_.maxNodes) ? BuildLimit::Nodes : BuildLimit::Memory;
      if (r.limit == BuildLimit::Nodes) m << "the limit of " << opt_.maxNodes << (opt_.maxNodes == 1 ? " node" : " nodes");
      else m << "the memory budget of " << byteSizeText(opt_.maxBytes);
      r.message = m.str();
      r.nodesEstimated = nodes;
      return r;
    }
    // Without geometry (a synthetic family) every binary split into two
    // connected sides is a hyperarc; their number, estimated (within a few
    // tens of percent), refuses a build clearly beyond the limits (1.5 times).
    if (!p_.hasGeometry && p_.splitOverrides.empty() && levels_.empty() && opt_.maxArity == 2 &&
        hyperarcBound() > 1.5 * std::min(static_cast<double>(opt_.maxHyperarcs),
                                         opt_.maxBytes > 0 ? opt_.maxBytes / kHyperarcBytes : 1e300)) {
      const double arcs = estimateHyperarcs();
      const double arcBytes = arcs * kHyperarcBytes;
      if (arcs > 1.5 * static_cast<double>(opt_.maxHyperarcs) || (opt_.maxBytes > 0 && bytes + arcBytes > 1.5 * opt_.maxBytes)) {
        r.status = BuildStatus::LimitReached;
        std::ostringstream m;
        m.precision(3);
        m << "the graph would have about " << arcs << " hyperarcs (every split into two connected sides, estimated), "
          << byteSizeText(arcBytes) << " for them: far more than ";
        r.limit = arcs > 1.5 * static_cast<double>(opt_.maxHyperarcs) ? BuildLimit::Hyperarcs : BuildLimit::Memory;
        if (r.limit == BuildLimit::Hyperarcs) m << "the limit of " << opt_.maxHyperarcs << " hyperarcs";
        else m << "the memory budget of " << byteSizeText(opt_.maxBytes);
        r.message = m.str();
        r.hyperarcsEstimated = arcs;
        return r;
      }
    }
    if (opt_.started) opt_.started({splits, hierarchy_.levels()[worst].name, nodes});
    if (!opt_.expandRootUnits && !levels_.empty())
      for (const auto& u : hierarchy_.levels()[static_cast<std::size_t>(hierarchy_.levelOf(widen<kMaxParts / 64>(all)))].units)
        if (u.level >= 0) opaque_.insert(widen<W>(u.parts));
    const std::size_t rootSlot = table_.slot(all, zobrist(all));
    table_.state(rootSlot) = kCspNotNode;
    // Several threads expand a level's nodes when nothing but the builder
    // itself decides their splits in order.
    const bool parallel = opt_.threads > 1 && levels_.empty() && opt_.maxArity == 2 && feas_.concurrent();
    try {
      makeNode(all, rootSlot);
      for (int size = n_; size >= 1; --size) {
        auto& bucket = bySize_[size];
        std::sort(bucket.begin(), bucket.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return masks_[a].lexLess(masks_[b]); });
        if (parallel && size > 1 && bucket.size() > 1 && masks_.size() >= opt_.threadsFromNodes) expandInRounds(bucket);
        else
          for (std::uint32_t tmp : bucket) expandAlone(tmp);
      }
    } catch (const LimitHit& e) {
      r.status = e.status;
      r.message = e.why;
      r.limit = e.limit;
      r.nodesFound = masks_.size();
      r.nodesExpanded = order_.size();
      r.hyperarcsMade = weight_.size();
      return r;
    }
    arcBegin_.push_back(static_cast<std::uint32_t>(weight_.size()));
    assemble(r.graph);
    return r;
  }

 private:
  std::uint64_t zobrist(const Set& s) const {
    std::uint64_t z = 0;
    s.forEach([&](int i) { z ^= zob_[i]; });
    return z;
  }

  bool connected(const Set& s) const { return connectedSet(adj_, s); }

  // The csp state of s, computing it on first sight. `knownConnected` skips
  // the connectivity test for sets built connected.
  std::int32_t cspState(const Set& s, std::uint64_t z, bool knownConnected, std::size_t& slotOut) {
    slotOut = table_.slot(s, z);
    std::int32_t& st = table_.state(slotOut);
    if (st == kUnknown) st = csp(s, knownConnected) ? kCspNotNode : kNotCsp;
    return st;
  }
  static constexpr std::int32_t kUnknown = SubsetTable<W, Direct>::kUnknown;
  // Whether s is a candidate subassembly: connected, not declared unstable,
  // stable under gravity.
  bool csp(const Set& s, bool knownConnected) const {
    return (knownConnected || connected(s)) && !unstable_.count(s) && (!opt_.stability || opt_.stability->stable(s));
  }

  std::uint32_t makeNode(const Set& s, std::size_t slot) {
    std::int32_t& st = table_.state(slot);
    if (st >= 0) return static_cast<std::uint32_t>(st);
    if (masks_.size() >= opt_.maxNodes)
      throw LimitHit{"the graph has more than " + std::to_string(opt_.maxNodes) + " nodes", BuildStatus::LimitReached,
                     BuildLimit::Nodes};
    checkMemory();
    const auto id = static_cast<std::uint32_t>(masks_.size());
    st = static_cast<std::int32_t>(id);
    masks_.push_back(s);
    dof_.push_back(static_cast<std::int16_t>(allRigid_ || s.count() == 1 ? 0 : internalDof(p_, widen<8>(s))));
    finalOf_.push_back(0);
    bySize_[s.count()].push_back(id);
    return id;
  }

  void addArc(std::initializer_list<std::uint32_t> children, int moving, int direction, int op) {
    checkArcLimit();
    int w = op >= 0 ? costs_.complexity(op) : 0;
    for (std::uint32_t c : children) w += dof_[c];
    appendArc(std::span<const std::uint32_t>(children.begin(), children.size()), w, direction, op, moving);
  }

  // Children are temporary ids until assemble(). Child offsets are only kept
  // once a hyperarc with more than two children appears.
  void appendArc(std::span<const std::uint32_t> children, int weight, int direction, int op, int moving) {
    if (children.size() != 2 && childBegin_.empty()) {
      childBegin_.resize(weight_.size() + 1);
      for (std::size_t h = 0; h <= weight_.size(); ++h) childBegin_[h] = static_cast<std::uint32_t>(2 * h);
    }
    for (std::uint32_t c : children) children_.push_back(c);
    if (!childBegin_.empty()) childBegin_.push_back(static_cast<std::uint32_t>(children_.size()));
    weight_.push_back(weight);
    direction_.push_back(direction < 0 ? kNoDirection : static_cast<std::uint16_t>(direction));
    operation_.push_back(static_cast<std::uint8_t>(op < 0 ? 0 : op));
    moving_.push_back(static_cast<std::uint8_t>(moving));
  }

  void checkArcLimit() const {
    if (weight_.size() >= opt_.maxHyperarcs)
      throw LimitHit{"the graph has more than " + std::to_string(opt_.maxHyperarcs) + " hyperarcs",
                     BuildStatus::LimitReached, BuildLimit::Hyperarcs};
    if ((weight_.size() & 1023) == 0) checkMemory();
  }

  void checkDeadline() const {
    if (!opt_.deadline.expired()) return;
    std::ostringstream m;
    m << "the time limit of " << opt_.deadline.seconds() << " s ran out";
    throw LimitHit{m.str(), BuildStatus::TimeLimit};
  }

  double bytesInUse() const {
    return static_cast<double>(masks_.size()) * kNodeBytes<W> + static_cast<double>(weight_.size()) * kHyperarcBytes +
           static_cast<double>(table_.bytes());
  }
  void checkMemory() const {
    if (opt_.maxBytes > 0 && bytesInUse() > opt_.maxBytes)
      throw LimitHit{"the graph outgrew the memory budget of " + byteSizeText(opt_.maxBytes), BuildStatus::LimitReached,
                     BuildLimit::Memory};
  }

  // One node of the current level, alone: its hyperarcs appended at once.
  void expandAlone(std::uint32_t tmp) {
    finalOf_[tmp] = static_cast<std::uint32_t>(order_.size());
    order_.push_back(tmp);
    arcBegin_.push_back(static_cast<std::uint32_t>(weight_.size()));
    const Set s = masks_[tmp];  // a copy: makeNode grows masks_
    if (s.count() > 1 && !opaque_.count(s)) {
      if (!levels_.empty()) {
        expandLevel(s);
      } else {
        Immediate now(*this);
        expand(now, s);
        if (opt_.maxArity > 2) expandMulti(s);
      }
    }
    if (opt_.progress && (order_.size() & 1023) == 0) opt_.progress(order_.size(), masks_.size(), weight_.size());
    checkDeadline();
  }

  // What a thread expanding nodes keeps: a level per recursion depth of
  // enumerateConnected, a batch of candidates, the candidates tried.
  struct Scratch {
    std::vector<int> idx;
    std::vector<Set> adj, set;
    std::vector<std::uint64_t> z;
  };
  struct Worker {
    std::vector<Scratch> scratch;
    std::vector<std::pair<Set, std::uint64_t>> batch, ready;  // candidates and their keys
    std::uint64_t candidates = 0;
  };

  // How a node's expansion reaches the table and the graph. Immediate: its
  // lookups insert, its hyperarcs are appended (one thread). Recorded (one
  // of a round's threads): its lookups only read the table, and what the
  // immediate way would have changed is kept, in the same order, for the
  // round's commit.
  class Immediate {
   public:
    using Ref = std::size_t;  // the table slot
    explicit Immediate(Builder& b) : b_(b) {}
    Worker& worker() { return b_.serial_; }
    std::int32_t state(const Set& s, std::uint64_t z, bool knownConnected, Ref& slot) {
      return b_.cspState(s, z, knownConnected, slot);
    }
    void arc(const Set& c, Ref slotC, const Set& r, Ref slotR, int moving, int direction, int op) {
      const std::uint32_t ic = b_.makeNode(c, slotC);
      const std::uint32_t ir = b_.makeNode(r, slotR);
      b_.addArc({ic, ir}, moving, direction, op);
    }

   private:
    Builder& b_;
  };

  // A round's record of the table's changes, in order: a set's csp state
  // first computed (Memo), a csp set made a node (Make, whose node id the
  // commit fills in).
  enum class EventKind : std::uint8_t { Memo, Make };
  struct Event {
    Set set;
    std::uint64_t z;
    std::int32_t state;  // Memo: the computed state
    std::uint32_t node;  // Make: the node, once committed
    EventKind kind;
  };
  // A hyperarc found in a round: its children are node ids, or (flag) the
  // index of their Make event in the same arena.
  struct PendingArc {
    std::uint32_t child[2];
    std::uint16_t direction;
    std::int16_t op;
    std::uint8_t flags;
  };
  static constexpr std::uint8_t kMovingFlag = 1, kEventFlag[2] = {2, 4};
  // One thread's share of a round.
  struct Arena {
    Worker worker;
    std::vector<PendingArc> arcs;
    std::vector<Event> events;
    std::size_t makes = 0, memos = 0;
  };
  // Where a node's record lies: its arena and ranges there.
  struct NodeSpan {
    unsigned arena = 0;
    std::size_t arcBegin = 0, arcEnd = 0, eventBegin = 0, eventEnd = 0;
  };

  class Recorded {
   public:
    struct Ref {
      std::int32_t state;  // at the lookup
      std::uint64_t z;
    };
    Recorded(const Builder& b, Arena& a) : b_(b), a_(a) {}
    Worker& worker() { return a_.worker; }
    std::int32_t state(const Set& s, std::uint64_t z, bool knownConnected, Ref& ref) {
      std::int32_t st = b_.table_.find(s, z);
      if (st == kUnknown) {
        st = b_.csp(s, knownConnected) ? kCspNotNode : kNotCsp;
        a_.events.push_back({s, z, st, 0, EventKind::Memo});
        ++a_.memos;
      }
      ref = {st, z};
      return st;
    }
    void arc(const Set& c, const Ref& refC, const Set& r, const Ref& refR, int moving, int direction, int op) {
      PendingArc p;
      p.flags = static_cast<std::uint8_t>(moving);
      p.child[0] = child(c, refC, 0, p.flags);
      p.child[1] = child(r, refR, 1, p.flags);
      p.direction = static_cast<std::uint16_t>(direction < 0 ? kNoDirection : direction);
      p.op = static_cast<std::int16_t>(op);
      a_.arcs.push_back(p);
    }

   private:
    // The child's node id, or the index of the Make event that the commit
    // turns into one (flagged).
    std::uint32_t child(const Set& s, const Ref& ref, int k, std::uint8_t& flags) {
      if (ref.state >= 0) return static_cast<std::uint32_t>(ref.state);
      flags = static_cast<std::uint8_t>(flags | kEventFlag[k]);
      a_.events.push_back({s, ref.z, 0, 0, EventKind::Make});
      ++a_.makes;
      return static_cast<std::uint32_t>(a_.events.size() - 1);
    }
    const Builder& b_;
    Arena& a_;
  };

  // What a round holds before it is committed, its hyperarcs and events
  // (4 MiB: the copy to their places then reads from the cache; 64 MiB made
  // complete:16 slower on two threads than on one).
  static constexpr std::size_t kRoundBytes = std::size_t{4} << 20;

  // The nodes of one level (more than one), expanded by the crew in rounds.
  // In a round the threads take nodes in turn and record each one's
  // expansion; the commit then replays the records in node order (so the
  // table, the node ids and the hyperarcs are those of one thread) and the
  // threads copy the hyperarcs to their places. A round that a limit would
  // stop, or that threw, is done again on one thread, which stops where one
  // thread stops.
  void expandInRounds(const std::vector<std::uint32_t>& bucket) {
    if (!crew_) crew_ = std::make_unique<ThreadCrew>(opt_.threads);
    if (arenas_.empty()) {
      arenas_.resize(crew_->members());
      for (auto& a : arenas_) a.worker.scratch.resize(static_cast<std::size_t>(n_) + 1);
    }
    for (std::size_t next = 0; next < bucket.size();) {
      for (auto& a : arenas_) a.arcs.clear(), a.events.clear(), a.makes = a.memos = 0;
      spans_.assign(bucket.size() - next, NodeSpan{});
      std::atomic<std::size_t> take{next}, held{0};
      std::atomic<bool> full{false};
      bool threw = false;
      try {
        crew_->run([&](unsigned m) {
          Arena& arena = arenas_[m];
          Recorded record(*this, arena);
          try {
            while (!full.load(std::memory_order_relaxed)) {
              const std::size_t i = take.fetch_add(1);
              if (i >= bucket.size()) break;
              NodeSpan& span = spans_[i - next];
              span.arena = m;
              span.arcBegin = arena.arcs.size();
              span.eventBegin = arena.events.size();
              expand(record, masks_[bucket[i]]);
              span.arcEnd = arena.arcs.size();
              span.eventEnd = arena.events.size();
              const std::size_t bytes = (span.arcEnd - span.arcBegin) * sizeof(PendingArc) +
                                        (span.eventEnd - span.eventBegin) * sizeof(Event);
              if (held.fetch_add(bytes) + bytes >= kRoundBytes) full = true;
            }
          } catch (...) {
            full = true;
            throw;
          }
        });
      } catch (const LimitHit&) {
        threw = true;
      }
      const std::size_t done = threw ? bucket.size() : std::min(take.load(), bucket.size());
      if (threw || !roundFits(done - next)) {
        for (std::size_t i = next; i < done; ++i) expandAlone(bucket[i]);
      } else {
        commitRound(bucket, next, done);
      }
      next = done;
    }
  }

  // Whether committing the round's first `nodes` nodes keeps within the
  // limits, counting every Make as a new node and the table as grown by
  // every Memo (bounds: when they hold, one thread would not stop either).
  bool roundFits(std::size_t nodes) const {
    std::size_t arcs = 0, makes = 0, memos = 0;
    for (std::size_t k = 0; k < nodes; ++k) arcs += spans_[k].arcEnd - spans_[k].arcBegin;
    for (const auto& a : arenas_) makes += a.makes, memos += a.memos;
    if (weight_.size() + arcs > opt_.maxHyperarcs || masks_.size() + makes > opt_.maxNodes) return false;
    if (opt_.maxBytes <= 0) return true;
    const double bytes = static_cast<double>(masks_.size() + makes) * kNodeBytes<W> +
                         static_cast<double>(weight_.size() + arcs) * kHyperarcBytes +
                         static_cast<double>(table_.bytesAfter(memos));
    return bytes <= opt_.maxBytes;
  }

  // The round's nodes [first, last) of the level, in order: their events
  // replayed, then their hyperarcs written by the crew.
  void commitRound(const std::vector<std::uint32_t>& bucket, std::size_t first, std::size_t last) {
    std::size_t arcs = weight_.size();
    const std::size_t orderBase = order_.size();
    for (std::size_t i = first; i < last; ++i) {
      const NodeSpan& span = spans_[i - first];
      Arena& a = arenas_[span.arena];
      finalOf_[bucket[i]] = static_cast<std::uint32_t>(order_.size());
      order_.push_back(bucket[i]);
      arcBegin_.push_back(static_cast<std::uint32_t>(arcs));
      for (std::size_t k = span.eventBegin; k < span.eventEnd; ++k) {
        Event& e = a.events[k];
        const std::size_t slot = table_.slot(e.set, e.z);
        if (e.kind == EventKind::Make) e.node = makeNode(e.set, slot);
        else if (std::int32_t& st = table_.state(slot); st == kUnknown) st = e.state;
      }
      arcs += span.arcEnd - span.arcBegin;
      if (opt_.progress && (order_.size() & 1023) == 0) opt_.progress(order_.size(), masks_.size(), arcs);
    }
    weight_.resizeForOverwrite(arcs);
    direction_.resizeForOverwrite(arcs);
    operation_.resizeForOverwrite(arcs);
    moving_.resizeForOverwrite(arcs);
    children_.resizeForOverwrite(2 * arcs);
    // Each member writes one stretch of the arrays (an equal share of the
    // hyperarcs, whole nodes): neighbours in memory are written by one thread.
    const std::size_t begin = arcBegin_[orderBase], members = crew_->members();
    const auto from = [&](std::size_t m) {
      const std::size_t at = begin + (arcs - begin) * m / members;
      return first + static_cast<std::size_t>(std::lower_bound(arcBegin_.begin() + static_cast<std::ptrdiff_t>(orderBase),
                                                               arcBegin_.end(), at) -
                                              (arcBegin_.begin() + static_cast<std::ptrdiff_t>(orderBase)));
    };
    crew_->run([&](unsigned m) {
      for (std::size_t i = from(m), end = from(m + 1); i < end; ++i) {
        const NodeSpan& span = spans_[i - first];
        const Arena& a = arenas_[span.arena];
        std::size_t h = arcBegin_[orderBase + (i - first)];
        for (std::size_t k = span.arcBegin; k < span.arcEnd; ++k, ++h) {
          const PendingArc& p = a.arcs[k];
          int w = p.op >= 0 ? costs_.complexity(p.op) : 0;
          for (int j = 0; j < 2; ++j) {
            const std::uint32_t c = p.flags & kEventFlag[j] ? a.events[p.child[j]].node : p.child[j];
            children_[2 * h + static_cast<std::size_t>(j)] = c;
            w += dof_[c];
          }
          weight_[h] = w;
          direction_[h] = p.direction;
          operation_[h] = static_cast<std::uint8_t>(p.op < 0 ? 0 : p.op);
          moving_[h] = static_cast<std::uint8_t>(p.flags & kMovingFlag);
        }
      }
    });
    checkDeadline();
  }

  // Binary splits of s: every connected C holding s's lowest part whose
  // complement is connected too (each unordered split once).
  template <typename Access>
  void expand(Access& a, const Set s) {  // by value: makeNode grows masks_
    const std::uint64_t zs = zobrist(s);
    if (const DirectionalBlocking* b = feas_.geometry(); b && s.count() >= opt_.closureSplitsFrom) {
      closedSplits(a, s, zs, *b);
      return;
    }
    const int v0 = s.lowest();
    Set c0 = Set::single(v0);
    Set n0 = (adj_[v0] & s).minus(c0);
    // The candidates are tried in the order they come, two batches behind:
    // a batch's index probes are prefetched while it fills, its entries
    // while the next one fills, and it is tried after that.
    auto& batch = a.worker().batch;   // filling
    auto& ready = a.worker().ready;   // its entries on their way
    batch.clear();
    ready.clear();
    auto advance = [&] {
      for (const auto& [c, zc] : batch) table_.prefetchEntry(zc), table_.prefetchEntry(zs ^ zc);
      for (const auto& [c, zc] : ready) trySplit(a, s, zs, c, zc, true);
      ready.swap(batch);
      batch.clear();
    };
    enumerateConnected(a.worker().scratch, s, c0, zob_[v0], n0, c0, 0, adj_, zob_, [&](const Set& c, std::uint64_t zc) {
      table_.prefetchProbe(zc);
      table_.prefetchProbe(zs ^ zc);
      batch.emplace_back(c, zc);
      if (batch.size() == kBatch) advance();
    });
    advance();
    advance();
  }
  static constexpr std::size_t kBatch = 16;

  // The binary splits of s that geometry allows, found per direction d as
  // the connected sets M that can leave the rest along d: M holds every part
  // of s that blocks a part of M along d. A search over include/exclude
  // decisions from M's lowest part, each decision propagated (including a
  // part includes its blockers, excluding one excludes the parts it blocks)
  // and pruned when M can no longer be connected. Each split is then tried
  // as the connected-set enumeration tries it, in a fixed order.
  template <typename Access>
  void closedSplits(Access& a, const Set& s, std::uint64_t zs, const DirectionalBlocking& b) {
    const int v0 = s.lowest();
    std::unordered_set<Set, PartSetHash> seen;
    std::vector<Set> sides;  // the side holding v0
    auto keep = [&](const Set& m) {
      const Set side = m.test(v0) ? m : s.minus(m);
      if (seen.insert(side).second) sides.push_back(side);
    };
    std::vector<Set> blockedBy(static_cast<std::size_t>(n_)), blocks(static_cast<std::size_t>(n_));
    for (int d = 0; d < b.directionCount(); ++d) {
      s.forEach([&](int i) { blockedBy[i] = widen<W>(b.blockers(d, i)) & s, blocks[i] = Set{}; });
      s.forEach([&](int i) { blockedBy[i].forEach([&](int j) { blocks[j].set(i); }); });
      s.forEach([&](int v) {
        Set inc = Set::single(v), exc = s & Set::firstN(v);  // M's lowest part is v
        if (!close(inc, exc, blockedBy, blocks, inc, exc)) return;
        searchClosed(a.worker(), s, v, inc, exc, blockedBy, blocks, keep);
      });
    }
    for (const auto& o : feas_.overrides())  // splits an override allows whatever the geometry
      if (o.feasible && (widen<W>(o.first) | widen<W>(o.second)) == s) keep(widen<W>(o.first));
    // In the order enumerateConnected emits them, so that the graph is the
    // same, byte for byte, whichever way its splits were found.
    std::vector<std::pair<std::vector<std::uint64_t>, std::size_t>> keyed;
    for (std::size_t k = 0; k < sides.size(); ++k) keyed.push_back({emissionKey(s, sides[k]), k});
    std::sort(keyed.begin(), keyed.end());
    for (const auto& [key, k] : keyed) trySplit(a, s, zs, sides[k], zobrist(sides[k]), true);
  }

  // Where enumerateConnected(s from its lowest part) emits the connected
  // set c: at each step it adds a subset t of the new neighbours, counted
  // in binary over them in ascending part order, and emits before it
  // descends; so sets compare as their sequences of t, a prefix first.
  std::vector<std::uint64_t> emissionKey(const Set& s, const Set& c) const {
    std::vector<std::uint64_t> key;
    const int v0 = s.lowest();
    Set grown = Set::single(v0), excluded = grown, nbrs = (adj_[v0] & s).minus(grown);
    while (!(grown == c)) {
      const Set cand = nbrs.minus(excluded);
      const Set t = cand & c;
      std::uint64_t bits = 0;
      int b = 0;
      cand.forEach([&](int i) {
        if (t.test(i)) bits |= std::uint64_t{1} << b;
        ++b;
      });
      key.push_back(bits);
      Set tadj;
      t.forEach([&](int i) { tadj |= adj_[i]; });
      grown |= t;
      excluded |= cand;
      nbrs = ((nbrs | tadj) & s).minus(grown);
    }
    return key;
  }

  // inc plus the parts that block it, exc plus the parts it blocks, until
  // neither grows; false when they meet.
  bool close(const Set& addInc, const Set& addExc, const std::vector<Set>& blockedBy, const std::vector<Set>& blocks,
             Set& inc, Set& exc) const {
    Set newInc = addInc, newExc = addExc;
    while (newInc.any() || newExc.any()) {
      Set growInc, growExc;
      newInc.forEach([&](int i) { growInc |= blockedBy[i]; });
      newExc.forEach([&](int i) { growExc |= blocks[i]; });
      newInc = growInc.minus(inc);
      newExc = growExc.minus(exc);
      inc |= newInc;
      exc |= newExc;
      if (inc.intersects(exc)) return false;
    }
    return true;
  }

  template <typename Keep>
  void searchClosed(Worker& w, const Set& s, int v, const Set& inc, const Set& exc, const std::vector<Set>& blockedBy,
                    const std::vector<Set>& blocks, Keep& keep) const {
    if ((++w.candidates & 4095) == 0) checkDeadline();
    const Set open = s.minus(exc);
    if (!inc.subsetOf(reachable(adj_, open, v))) return;  // M could no longer be connected
    Set near;
    inc.forEach([&](int i) { near |= adj_[i]; });
    const Set frontier = (near & s).minus(inc).minus(exc);
    if (frontier.none()) {
      if (!(inc == s) && connected(inc) && connected(s.minus(inc))) keep(inc);
      return;
    }
    const int f = frontier.lowest();
    Set inc1 = inc, exc1 = exc;
    inc1.set(f);
    if (close(Set::single(f), Set{}, blockedBy, blocks, inc1, exc1))
      searchClosed(w, s, v, inc1, exc1, blockedBy, blocks, keep);
    Set inc2 = inc, exc2 = exc;
    exc2.set(f);
    if (close(Set{}, Set::single(f), blockedBy, blocks, inc2, exc2))
      searchClosed(w, s, v, inc2, exc2, blockedBy, blocks, keep);
  }

  // The binary split of s (key zs) into c (key zc) and the rest, when both
  // sides are csp and one can leave the other.
  template <typename Access>
  void trySplit(Access& a, const Set& s, std::uint64_t zs, const Set& c, std::uint64_t zc, bool cKnownConnected) {
    if ((++a.worker().candidates & 4095) == 0) checkDeadline();  // one node can have millions of candidates
    const Set r = s.minus(c);
    typename Access::Ref refR, refC;
    if (a.state(r, zs ^ zc, false, refR) == kNotCsp) return;
    if (a.state(c, zc, cKnownConnected, refC) == kNotCsp) return;
    // The smaller side moves; with equal sides, the one without s's lowest part.
    const bool cMoves = c.count() < r.count();
    const int dir = cMoves ? feas_.check(c, r) : feas_.check(r, c);
    if (dir == kInfeasible) return;
    const Set kids[2] = {c, r};
    a.arc(c, refC, r, refR, cMoves ? 0 : 1, dir, costs_.operation<W>(kids));
  }

  // A level of the hierarchy as the builder plans over it: each unit's parts,
  // key and neighbouring units.
  struct Level {
    std::vector<Set> mask, adj;  // adj: over unit indices
    std::vector<std::uint64_t> zob;
    std::vector<int> group;  // index into the product's interchangeable groups, or -1
    bool hasGroups = false;
  };

  Level unitsOf(const HierarchyLevel& h) const {
    Level l;
    std::vector<Set> touches;
    for (const auto& u : h.units) {
      const Set m = widen<W>(u.parts);
      Set t;
      std::uint64_t z = 0;
      m.forEach([&](int i) { t |= adj_[i], z ^= zob_[i]; });
      l.mask.push_back(m);
      l.zob.push_back(z);
      l.group.push_back(u.group);
      l.hasGroups = l.hasGroups || u.group >= 0;
      touches.push_back(t);
    }
    l.adj.resize(l.mask.size());
    for (std::size_t a = 0; a < l.mask.size(); ++a)
      for (std::size_t b = 0; b < l.mask.size(); ++b)
        if (a != b && touches[a].intersects(l.mask[b])) l.adj[a].set(static_cast<int>(b));
    return l;
  }

  // Splits of s over the units of its level (a declared subassembly is one
  // unit of the level above it, a group of interchangeable parts one unit
  // that is put in place by its own hyperarc).
  void expandLevel(const Set s) {  // by value: makeNode grows masks_
    const Level& l = levels_[static_cast<std::size_t>(hierarchy_.levelOf(widen<kMaxParts / 64>(s)))];
    Set su;
    for (std::size_t u = 0; u < l.mask.size(); ++u)
      if (l.mask[u].intersects(s)) su.set(static_cast<int>(u));
    if (su.count() < 2) return;
    const std::uint64_t zs = zobrist(s);
    auto groupAlone = [&](const Set& units) { return units.count() == 1 && l.group[units.lowest()] >= 0; };
    const int u0 = su.lowest();
    const Set c0 = Set::single(u0);
    const Set n0 = (l.adj[u0] & su).minus(c0);
    Immediate now(*this);
    enumerateConnected(serial_.scratch, su, c0, l.zob[u0], n0, c0, 0, l.adj, l.zob, [&](const Set& cu, std::uint64_t zc) {
      if (groupAlone(cu) || groupAlone(su.minus(cu))) return;
      Set c;
      cu.forEach([&](int u) { c |= l.mask[u]; });
      trySplit(now, s, zs, c, zc, !l.hasGroups);  // whole units are connected, groups need not be
    });
    // Each group put in place at once: its parts leave the rest together
    // along one direction; the rest is one subassembly, or several that the
    // group joins (the races of a bearing and its rollers).
    su.forEach([&](int u) {
      if (l.group[u] < 0) return;
      const Set g = l.mask[u];
      const Set r = s.minus(g);
      const int dir = feas_.check(g, r);
      if (dir == kInfeasible) return;
      std::vector<Set> kids;
      std::vector<std::uint32_t> ids;
      for (Set left = r; left.any();) {
        const Set comp = reachable(adj_, left, left.lowest());
        left = left.minus(comp);
        std::size_t slot;
        if (cspState(comp, zobrist(comp), true, slot) == kNotCsp) return;
        for (std::size_t v = 0; v < l.mask.size(); ++v)  // another group is never cut
          if (l.group[v] >= 0 && l.mask[v].intersects(comp) && !((l.mask[v] & comp) == l.mask[v]) && comp.count() > 1)
            return;
        kids.push_back(comp);
      }
      for (const Set& k : kids) {
        std::size_t slot;
        cspState(k, zobrist(k), true, slot);
        ids.push_back(makeNode(k, slot));
      }
      const int moving = static_cast<int>(ids.size());  // the group's first part
      g.forEach([&](int i) {
        const Set one = Set::single(i);
        std::size_t slot;
        cspState(one, zob_[i], true, slot);
        kids.push_back(one);
        ids.push_back(makeNode(one, slot));
      });
      checkArcLimit();
      const int op = costs_.operation<W>(std::span<const Set>(kids));
      int w = op >= 0 ? costs_.complexity(op) : 0;
      for (auto id : ids) w += dof_[id];
      appendArc(ids, w, dir, op, moving | AndOrGraph::kMovesTogether);
    });
  }

  // The largest level's estimated splits, and that level.
  std::pair<double, std::size_t> largestEstimate() const {
    std::size_t worst = 0;
    double splits = levels_.empty() ? estimateSplits(root(), adj_) : 0;
    for (std::size_t l = 0; l < levels_.size(); ++l)
      if (!inRoot(l)) continue;
      else if (const double e = estimateSplits(Set::firstN(static_cast<int>(levels_[l].mask.size())), levels_[l].adj);
               e > splits)
        splits = e, worst = l;
    return {splits, worst};
  }

  // The subassembly the graph is built from, and whether level l lies in it.
  Set root() const { return opt_.root.any() ? widen<W>(opt_.root) : Set::firstN(n_); }
  bool inRoot(std::size_t l) const { return hierarchy_.levels()[l].parts.subsetOf(widen<kMaxParts / 64>(root())); }

  // The connected subassemblies of every level (the nodes, before geometry
  // and stability remove some): single parts, and at each level the
  // connected sets of two or more of its units.
  double estimateNodes() const {
    if (levels_.empty()) {
      double total = 0;
      for (double c : connectedFromEach()) total += c;
      return total;
    }
    double total = root().count();
    for (std::size_t l = 0; l < levels_.size(); ++l) {
      if (!inRoot(l)) continue;
      const int m = static_cast<int>(levels_[l].mask.size());
      total += estimateConnectedSets(Set::firstN(m), levels_[l].adj) - m;
    }
    return total;
  }
  // Connected sets of the graph `adj` within `within`: those whose lowest
  // vertex is v, summed over v.
  double estimateConnectedSets(const Set& within, const std::vector<Set>& adj) const {
    double total = 0;
    within.forEach([&](int v) { total += estimateSplits(within.minus(Set::firstN(v)), adj, 200); });
    return total;
  }

  // The hyperarcs if every split were feasible: over the connected sets S,
  // the connected C holding S's lowest part (C != S). Knuth's estimator over
  // the same search tree as estimateSplits, each set on a random path
  // weighted by its splits (estimated in turn). An upper bound, close for
  // dense liaison graphs, where the rest of a split is connected too.
  // A quick upper bound of those hyperarcs: the connected sets S whose
  // lowest part is v, times the connected sets holding v among the parts from
  // v on (each of S's splits is one of them), summed over v. Within the
  // limits, the estimate below is not needed.
  double hyperarcBound() const {
    double total = 0;
    for (double c : connectedFromEach()) total += c * c;
    return total;
  }
  // For each part v of the root, in order: the connected sets of the root's
  // parts from v on whose lowest part is v, estimated (the terms of
  // estimateConnectedSets of the root, which both estimates above use).
  const std::vector<double>& connectedFromEach() const {
    if (!connectedFrom_) {
      std::vector<double> c;
      const Set all = root();
      all.forEach([&](int v) { c.push_back(estimateSplits(all.minus(Set::firstN(v)), adj_, 200)); });
      connectedFrom_ = std::move(c);
    }
    return *connectedFrom_;
  }
  // 0 when it would take too long (long random paths: sparse graphs, whose
  // bound above is small anyway).
  double estimateHyperarcs() const {
    double total = 0, work = 0;
    const Set all = root();
    std::vector<int> idx;
    all.forEach([&](int v) {
      if (total < 0) return;  // given up
      const Set s = all.minus(Set::firstN(v));
      SplitMix64 random{0x2545f4914f6cdd1dull + static_cast<std::uint64_t>(v)};
      constexpr int kProbes = 60;
      double sum = 0;
      bool wide = false;
      for (int k = 0; k < kProbes && !wide; ++k) {
        RandomPath<Set> path(s, adj_, random, idx);
        while (path.step(wide)) {
          work += 40.0 * path.c.count() * n_;
          if (work > 3e8) {
            total = -1;
            return;
          }
          sum += path.weight * estimateSplits(path.c, adj_, 40, true);
        }
      }
      total += wide ? 1e300 : sum / kProbes;
    });
    return std::clamp(total, 0.0, 1e300);
  }

  // How many sets enumerateConnected would emit for s, by Knuth's estimator
  // of a search tree's size: random paths from the root, each node's
  // branching multiplied along the way (unbiased; a fixed seed, so the same
  // answer every run). Milliseconds, where the enumeration takes hours.
  // With `binary`, only the sets C != s whose rest s \ C is connected too are
  // counted: s's binary splits.
  double estimateSplits(const Set& s, const std::vector<Set>& adj, int probes = 2000, bool binary = false) const {
    SplitMix64 random{0x9e3779b97f4a7c15ull};
    double total = 0;
    std::vector<int> idx;
    bool wide = false;
    for (int k = 0; k < probes; ++k) {
      RandomPath<Set> path(s, adj, random, idx);
      double size = binary ? 0 : 1;
      while (path.step(wide)) {
        if (!binary) size += path.weight;
        else if (!(path.c == s) && connectedSet(adj, s.minus(path.c))) size += path.weight;
      }
      if (wide) return 1e300;
      total += size;
      // Without a choice on the way (a chain, say), every probe walks this
      // same path: its size is exact, and the mean of the probes.
      if (!path.branched) return size;
    }
    return total / probes;
  }

  // Every connected C with c0 <= C <= s, grown from c (connected, holding
  // c0) by adding neighbours outside `excluded` (DPccp's csg enumeration:
  // each connected set once). Emits every C but s itself.
  template <typename Emit>
  void enumerateConnected(std::vector<Scratch>& scratch, const Set& s, Set c, std::uint64_t zc, Set nbrs,
                          Set excluded, int depth, const std::vector<Set>& adj,
                          const std::vector<std::uint64_t>& zob, Emit&& emit) const {
    // While there is one candidate, it is added in place (the recursion
    // would emit the same sets in the same order): along a chain of parts,
    // a loop instead of a call per part.
    Set cand;
    for (;;) {
      if (!(c == s)) emit(c, zc);
      cand = nbrs.minus(excluded);
      if (cand.none()) return;
      const int i = cand.lowest();
      if (!cand.minus(Set::single(i)).none()) break;
      excluded |= cand;
      c.set(i);
      zc ^= zob[i];
      nbrs = ((nbrs | adj[i]) & s).minus(c);
    }
    const Set excluded2 = excluded | cand;
    auto& idx = scratch[depth].idx;
    idx.clear();
    cand.forEach([&](int i) { idx.push_back(i); });
    const int k = static_cast<int>(idx.size());
    if (k > 40)
      throw LimitHit{"a subassembly has " + std::to_string(k) +
                     " parts next to one connected subset: more than 2^40 splits to enumerate"};
    auto& adjOf = scratch[depth].adj;
    auto& zOf = scratch[depth].z;
    auto& setOf = scratch[depth].set;
    const std::size_t count = std::size_t{1} << k;
    const bool table = k <= 16;
    if (table) {
      adjOf.resize(count);
      zOf.resize(count);
      setOf.resize(count);
      adjOf[0] = Set{};
      zOf[0] = 0;
      setOf[0] = Set{};
    }
    for (std::size_t t = 1; t < count; ++t) {
      Set tset, tadj;
      std::uint64_t tz = 0;
      if (table) {
        const int b = std::countr_zero(t);
        const std::size_t rest = t & (t - 1);
        tset = setOf[rest];
        tset.set(idx[b]);
        tadj = adjOf[rest] | adj[idx[b]];
        tz = zOf[rest] ^ zob[idx[b]];
        setOf[t] = tset;
        adjOf[t] = tadj;
        zOf[t] = tz;
      } else {
        for (int b = 0; b < k; ++b)
          if (t >> b & 1) {
            tset.set(idx[b]);
            tadj |= adj[idx[b]];
            tz ^= zob[idx[b]];
          }
      }
      const Set c2 = c | tset;
      const Set n2 = ((nbrs | tadj) & s).minus(c2);
      enumerateConnected(scratch, s, c2, zc ^ tz, n2, excluded2, depth + 1, adj, zob, emit);
    }
  }

  // k-connectors (3 <= k <= maxArity): partitions of s into csp blocks of
  // which all but at most one (the base the others are brought to) can leave
  // the rest along some direction.
  void expandMulti(const Set& s) {
    std::vector<Set> blocks;
    partition(s, s, blocks);
  }

  void partition(const Set& s, const Set& rest, std::vector<Set>& blocks) {
    const int v = rest.lowest();
    const Set others = rest.minus(Set::single(v));
    std::vector<int> free;
    others.forEach([&](int i) { free.push_back(i); });
    if (free.size() > 24) throw LimitHit{"k-connectors are only generated for subassemblies of at most 25 parts"};
    for (std::size_t t = 0; t < (std::size_t{1} << free.size()); ++t) {
      Set b = Set::single(v);
      for (std::size_t k = 0; k < free.size(); ++k)
        if (t >> k & 1) b.set(free[k]);
      std::size_t slot;
      if (cspState(b, zobrist(b), false, slot) == kNotCsp) continue;
      blocks.push_back(b);
      if (b == rest) {
        if (blocks.size() >= 3) tryMulti(s, blocks);
      } else if (static_cast<int>(blocks.size()) < opt_.maxArity) {
        partition(s, rest.minus(b), blocks);
      }
      blocks.pop_back();
    }
  }

  void tryMulti(const Set& s, const std::vector<Set>& blocks) {
    int stuck = 0, moving = -1, movingDir = kFeasibleNoDirection;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const int d = feas_.check(blocks[k], s.minus(blocks[k]));
      if (d == kInfeasible) {
        if (++stuck > 1) return;
        continue;
      }
      // The arc records the smallest block that leaves, and its direction.
      if (moving < 0 || blocks[k].count() < blocks[moving].count()) {
        moving = static_cast<int>(k);
        movingDir = d;
      }
    }
    std::vector<std::uint32_t> ids;
    for (const auto& b : blocks) {
      std::size_t slot;
      cspState(b, zobrist(b), true, slot);
      ids.push_back(makeNode(b, slot));
    }
    checkArcLimit();
    int w = 0;
    for (auto id : ids) w += dof_[id];
    const int op = costs_.operation<W>(std::span<const Set>(blocks));
    if (op >= 0) w += costs_.complexity(op);
    appendArc(ids, w, movingDir, op, moving);
  }

  // Moves the arrays into the graph in final node order, children sorted by id.
  void assemble(AndOrGraph& g) {
    AndOrGraphAssembler a(g);
    a.words() = W;
    auto& masks = a.masks();
    masks.resize(order_.size() * W);
    auto& dof = a.dof();
    dof.resize(order_.size());
    for (std::size_t f = 0; f < order_.size(); ++f) {
      for (int k = 0; k < W; ++k) masks[f * W + k] = masks_[order_[f]].w[k];
      dof[f] = dof_[order_[f]];
    }
    // Children to final ids, ascending; the moving index follows its child.
    const std::size_t arcs = weight_.size();
    const bool binary = childBegin_.empty();
    auto renumber = [&](std::size_t from, std::size_t to) {
      if (binary) {  // two children: one comparison
        for (std::size_t h = from; h < to; ++h) {
          std::uint32_t* b = children_.data() + 2 * h;
          // Read ahead: a virtual machine's hardware prefetcher may not,
          // and this pass then waited on memory at every line (0.13 against
          // 0.075 s of processor time for chain:400's 10.7 million).
          __builtin_prefetch(b + 256, 1);
          const std::uint32_t first = finalOf_[b[0]], second = finalOf_[b[1]];
          const bool swap = second < first;
          b[0] = swap ? second : first;
          b[1] = swap ? first : second;
          moving_[h] = static_cast<std::uint8_t>(moving_[h] ^ static_cast<std::uint8_t>(swap));
        }
        return;
      }
      for (std::size_t h = from; h < to; ++h) {
        std::uint32_t* b = children_.data() + (binary ? 2 * h : childBegin_[h]);
        std::uint32_t* e = children_.data() + (binary ? 2 * h + 2 : childBegin_[h + 1]);
        const int flag = moving_[h] & AndOrGraph::kMovesTogether;
        const std::uint32_t movingFinal = finalOf_[b[moving_[h] & ~AndOrGraph::kMovesTogether]];
        for (std::uint32_t* c = b; c != e; ++c) *c = finalOf_[*c];
        std::sort(b, e);
        moving_[h] = static_cast<std::uint8_t>((std::find(b, e, movingFinal) - b) | flag);
      }
    };
    if (!crew_) {
      renumber(0, arcs);
    } else {  // the crew of the levels, each member a stretch of the hyperarcs
      const std::size_t members = crew_->members();
      crew_->run([&](unsigned m) { renumber(arcs * m / members, arcs * (m + 1) / members); });
    }
    childBegin_.shrinkToFit();
    children_.shrinkToFit();
    weight_.shrinkToFit();
    direction_.shrinkToFit();
    operation_.shrinkToFit();
    moving_.shrinkToFit();
    a.arcBegin() = std::move(arcBegin_);
    a.childBegin() = std::move(childBegin_);
    a.children() = std::move(children_);
    a.weight() = std::move(weight_);
    a.direction() = std::move(direction_);
    a.operation() = std::move(operation_);
    a.moving() = std::move(moving_);
  }

  const Product& p_;
  const SplitFeasibility& feas_;
  CostModel costs_;
  BuildOptions opt_;
  int n_;
  SubsetTable<W, Direct> table_;
  std::vector<std::uint64_t> zob_;
  std::vector<Set> adj_;
  mutable std::optional<std::vector<double>> connectedFrom_;  // connectedFromEach(), once
  std::unordered_set<Set, PartSetHash> unstable_;
  std::unordered_set<Set, PartSetHash> opaque_;  // nodes not split (BuildOptions::expandRootUnits)
  bool allRigid_ = true;
  Hierarchy hierarchy_;
  std::vector<Level> levels_;  // empty for a flat product

  std::vector<Set> masks_;  // by temporary id
  std::vector<std::int16_t> dof_;
  std::vector<std::uint32_t> finalOf_;
  std::vector<std::vector<std::uint32_t>> bySize_;
  std::vector<std::uint32_t> order_;  // final id -> temporary id

  std::vector<std::uint32_t> arcBegin_;
  LargeArray<std::uint32_t> childBegin_;
  LargeArray<std::uint32_t> children_;
  LargeArray<std::int32_t> weight_;
  LargeArray<std::uint16_t> direction_;
  LargeArray<std::uint8_t> operation_;
  LargeArray<std::uint8_t> moving_;
  Worker serial_;  // the calling thread's, for nodes expanded alone
  std::unique_ptr<ThreadCrew> crew_;  // once a level is expanded by several threads
  std::vector<Arena> arenas_;         // one per member of the crew
  std::vector<NodeSpan> spans_;       // the current round's nodes
};

template <int W, bool Direct>
BuildResult run(const Product& p, const SplitFeasibility& f, const BuildOptions& o) {
  Builder<W, Direct> b(p, f, o);
  return b.run();
}

template <int W, bool Direct>
SplitEstimate estimateWith(const Product& p) {
  const SplitFeasibility everySplit(p, DirectionSet{}, nullptr);
  return Builder<W, Direct>(p, everySplit, BuildOptions{}).estimate();
}

}  // namespace

SplitEstimate estimateCandidateSplits(const Product& p) {
  const int n = p.partCount();
  if (n < 1) return {};
  return n <= 64 ? estimateWith<1, false>(p) : n <= 128 ? estimateWith<2, false>(p)
                                               : n <= 256 ? estimateWith<4, false>(p)
                                                          : estimateWith<8, false>(p);
}

namespace {

// The descriptive data a graph copies from its product.
void describe(AndOrGraph& g, const Product& p, const DirectionSet& directions) {
  g.productName = p.name;
  for (const auto& part : p.parts) g.partNames.push_back(part.name);
  for (const auto& op : p.operations) g.operationNames.push_back(op.name);
  g.directions = directions.vectors;
  g.directionNames = directions.names;
}

}  // namespace

BuildResult buildAndOrGraph(const Product& p, const SplitFeasibility& feasibility, const DirectionSet& directions,
                            const BuildOptions& options) {
  if (options.maxArity < 2) throw std::invalid_argument("buildAndOrGraph: maxArity must be at least 2");
  if (options.maxArity > 2 && (!p.subassemblies.empty() || !p.interchangeable.empty()))
    throw std::invalid_argument(
        "k-connectors (a maximum arity above 2) are not generated for a product with declared subassemblies or "
        "interchangeable parts");
  if (p.partCount() < 1) throw std::invalid_argument("buildAndOrGraph: the product has no parts");
  if (p.operations.size() > 255) throw std::invalid_argument("buildAndOrGraph: more than 255 operation types");
  if (directions.size() >= kNoDirection) throw std::invalid_argument("buildAndOrGraph: too many directions");
  const int n = p.partCount();
  BuildResult r = n <= 22    ? run<1, true>(p, feasibility, options)
                  : n <= 64  ? run<1, false>(p, feasibility, options)
                  : n <= 128 ? run<2, false>(p, feasibility, options)
                  : n <= 256 ? run<4, false>(p, feasibility, options)
                             : run<8, false>(p, feasibility, options);
  describe(r.graph, p, directions);
  return r;
}

AndOrGraph wholeProductGraph(const Product& p, const DirectionSet& directions) {
  if (p.partCount() < 1) throw std::invalid_argument("wholeProductGraph: the product has no parts");
  AndOrGraph g;
  AndOrGraphAssembler a(g);
  const int n = p.partCount();
  const int words = n <= 64 ? 1 : n <= 128 ? 2 : n <= 256 ? 4 : 8;  // as the builder stores them
  a.words() = words;
  const PartSet all = p.allParts();
  for (int k = 0; k < words; ++k) a.masks().push_back(all.w[static_cast<std::size_t>(k)]);
  a.dof().push_back(static_cast<std::int16_t>(internalDof(p, all)));
  a.arcBegin() = {0, 0};
  describe(g, p, directions);
  return g;
}

}  // namespace asmplan
