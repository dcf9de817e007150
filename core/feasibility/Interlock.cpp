#include "core/feasibility/Interlock.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include <Eigen/Geometry>

#include "core/mesh/CollisionQueries.hpp"
#include "core/support/FixedText.hpp"
#include "core/support/Remedy.hpp"
#include "core/feasibility/Interference.hpp"
#include "core/mesh/MeshErosion.hpp"
#include "core/mesh/SilhouetteSweep.hpp"
#include "core/support/WorkerThreads.hpp"

namespace asmplan {

std::vector<std::pair<int, int>> inseparablePairs(const Product& p, const DirectionalBlocking& blocking) {
  std::vector<std::pair<int, int>> out;
  const int n = blocking.partCount(), dirs = blocking.directionCount();
  if (dirs == 0) return out;
  for (int a = 0; a < n; ++a) {
    PartSet always = blocking.blockers(0, a);
    for (int d = 1; d < dirs && always.any(); ++d) always &= blocking.blockers(d, a);
    always.forEach([&](int b) {
      if (b <= a) return;
      for (int d = 0; d < dirs; ++d)
        if (!blocking.blockers(d, b).test(a)) return;
      for (const auto& o : p.splitOverrides)
        if (o.feasible && ((o.first.test(a) && o.second.test(b)) || (o.first.test(b) && o.second.test(a)))) return;
      out.push_back({a, b});
    });
  }
  return out;
}

std::vector<std::pair<int, int>> interlockedPairs(const Product& p, const DirectionalBlocking& blocking) {
  std::vector<std::pair<int, int>> out;
  for (auto [i, k] : inseparablePairs(p, blocking))
    if (std::find(blocking.overlaps().begin(), blocking.overlaps().end(), std::pair{i, k}) == blocking.overlaps().end())
      out.push_back({i, k});
  return out;
}

namespace {

// A part as the blocking test sees it: its mesh in place, eroded by half the
// contact tolerance, with its edge table and collision model.
struct Placed {
  TriangleMesh mesh;
  EdgeTable table;
  std::shared_ptr<const CollisionModel> model;
  Eigen::AlignedBox3d box;
};

Placed placed(const Product& p, int i) {
  const Part& part = p.parts[static_cast<std::size_t>(i)];
  Placed s;
  s.mesh = erode(part.mesh->transformed(part.pose), p.contactTolerance / 2);
  s.table = edgeTable(s.mesh);
  s.model = collisionQueries().model(s.mesh.vertices, s.mesh.triangles, BoundingVolume::Obb);
  s.box = s.mesh.bounds();
  return s;
}

// Whether `m`, moved by `from` along v, meets `o` while it goes on to `to`;
// and where (a point of the contact, in place).
bool meets(const Placed& m, const Placed& o, const Eigen::Vector3d& v, double from, double to, Eigen::Vector3d* where) {
  CollisionQuery query;
  query.points = where != nullptr;
  auto shifted = [](const TriangleMesh& mesh, const Eigen::Vector3d& by) {
    TriangleMesh out = mesh;
    for (auto& x : out.vertices) x += by;
    return out;
  };
  auto test = [&](const Placed& sweeping, const Eigen::Vector3d& dir, const Placed& fixed, const Eigen::Vector3d& back) {
    const auto sweep = from > 0 ? silhouetteSweep(shifted(sweeping.mesh, from * dir), sweeping.table, dir, to - from)
                                : silhouetteSweep(sweeping.mesh, sweeping.table, dir, to);
    if (!sweep) return false;
    const Eigen::Isometry3d inPlace = Eigen::Isometry3d::Identity();
    std::vector<CollisionContact> contacts;
    if (!collisionQueries().collide(*sweep, inPlace, *fixed.model, inPlace, query, &contacts)) return false;
    if (where && !contacts.empty()) *where = contacts.front().point + back;
    return true;
  };
  // The other part swept back along -v meets m where m, moved along v, meets it.
  return test(m, v, o, Eigen::Vector3d::Zero()) || test(o, -v, m, from * v);
}

}  // namespace

InterlockMove farthestMove(const Product& p, int a, int b) {
  Placed pa = placed(p, a), pb = placed(p, b);
  InterlockMove best;
  // The smaller part moves: it is the one a fitter takes out.
  const bool aMoves = pa.box.volume() <= pb.box.volume();
  best.moving = aMoves ? a : b;
  best.other = aMoves ? b : a;
  const Placed& m = aMoves ? pa : pb;
  const Placed& o = aMoves ? pb : pa;
  std::vector<Eigen::Vector3d> candidates;
  for (int k = 0; k < 3; ++k) candidates.push_back(Eigen::Vector3d::Unit(k));
  if (const Liaison* l = p.liaisonBetween(a, b); l && jointHasAxis(l->joint.type)) candidates.push_back(l->joint.axis);
  Eigen::AlignedBox3d both = m.box;
  both.extend(o.box);
  const double length = 2.0 * both.diagonal().norm() + 1.0;
  // How far it goes along each sense, by bisection (each step sweeps the
  // part anew): 5 steps for every sense, then the other 9 only for those
  // that may still go farthest.
  struct Sense {
    Eigen::Vector3d v;
    double lo = 0, hi = 0;
    int steps = 0;
  };
  std::vector<Sense> senses;
  for (const auto& axis : candidates)
    for (const Eigen::Vector3d& v : {axis, Eigen::Vector3d(-axis)})
      if (meets(m, o, v, 0, length, nullptr)) senses.push_back({v, 0, length, 0});  // (else not blocked along v after all)
  auto bisect = [&](Sense& s, int until) {
    for (; s.steps < until && s.hi - s.lo > 0.01 * p.contactTolerance; ++s.steps) {
      const double mid = (s.lo + s.hi) / 2;
      (meets(m, o, s.v, 0, mid, nullptr) ? s.hi : s.lo) = mid;
    }
  };
  double coarse = 0;
  for (Sense& s : senses) bisect(s, 5), coarse = std::max(coarse, s.lo);
  best.travel = -1;
  for (Sense& s : senses) {
    if (s.hi <= coarse && s.lo < coarse) continue;  // (another goes farther)
    bisect(s, 14);
    if (s.lo > best.travel) {
      best.travel = s.lo;
      best.direction = s.v;
      meets(m, o, s.v, s.lo, s.hi + p.contactTolerance, &best.where);
    }
  }
  best.travel = std::max(best.travel - p.contactTolerance, 0.0);  // (the meshes as tested lose it between them)
  return best;
}

std::string inseparableAdvice(const Product& p, int a, int b, const DirectionalBlocking& blocking) {
  for (auto [i, j] : blocking.overlaps())
    if ((i == a && j == b) || (i == b && j == a)) return overlapAdvice(p, a, b);
  const InterlockMove mv = farthestMove(p, a, b);
  const std::string& mover = p.parts[static_cast<std::size_t>(mv.moving)].name;
  const std::string& other = p.parts[static_cast<std::size_t>(mv.other)].name;
  std::string s = mover + " and " + other + " interlock: their meshes do not overlap, yet no straight move separates them";
  if (mv.direction.squaredNorm() > 0) {
    s += "; the farthest " + mover + " goes straight is " + fixedText(mv.travel, 1) + " along " + vectorText(mv.direction) +
         ", where it meets " + other + " near " + vectorText(mv.where);
  }
  if (!p.liaisonBetween(a, b))
    return s + "; fix the meshes, or if " + mover + " leaves " + other + " by a way the straight test cannot see, add " +
           wayOutLine(mover, other, mv.direction) + " to the product's \"leaves\" in product.json";
  return s + "; fix the meshes, or if " + mover + " leaves " + other + " by a way the straight test cannot see, add " +
         "\"leaves\": {\"part\": \"" + mover + "\", \"along\": " + vectorText(mv.direction) +
         "} to their liaison in product.json";
}

std::string wayOutLine(const std::string& part, const std::string& from, const Eigen::Vector3d& along) {
  return "{\"part\": \"" + part + "\", \"from\": \"" + from + "\", \"along\": " + vectorText(along) + "}";
}

std::string inseparableReason(const Product& p, const DirectionalBlocking& blocking,
                              const std::vector<std::pair<int, int>>& pairs, unsigned threads) {
  if (pairs.empty()) return "";
  std::string s = pairs.size() == 1 ? "a pair of parts can never be separated:"
                                    : std::to_string(pairs.size()) + " pairs of parts can never be separated:";
  // Each clause sweeps its parts many times: the pairs share the workers.
  std::vector<std::string> advice(std::min<std::size_t>(pairs.size(), 4));
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k; (k = next++) < advice.size();) advice[k] = inseparableAdvice(p, pairs[k].first, pairs[k].second, blocking);
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < std::min<std::size_t>(threads, advice.size()); ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  for (const std::string& a : advice) s += "\n  - " + a;
  if (pairs.size() > 4) s += "\n  - and " + std::to_string(pairs.size() - 4) + " more" + remedyClause(Remedy::ListBlocking, " (", " lists them)");
  return s;
}

}  // namespace asmplan
