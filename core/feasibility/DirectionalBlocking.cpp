#include "core/feasibility/DirectionalBlocking.hpp"

#include <atomic>
#include <mutex>
#include <thread>

#include "core/mesh/FrameTree.hpp"
#include "core/mesh/SilhouetteSweep.hpp"
#include "core/feasibility/Interference.hpp"
#include "core/mesh/MeshErosion.hpp"
#include "core/support/WorkerThreads.hpp"

#include <map>
#include <memory>
#include <stdexcept>

namespace asmplan {

namespace {

const Eigen::Matrix3d kWorld = Eigen::Matrix3d::Identity();

// A mesh's triangles boxed in the world's axes.
FrameTree worldTree(const TriangleMesh& m) { return FrameTree(m.vertices, m.triangles, kWorld); }

// Conservative cull: j can only block i along d if their shadows on the plane
// normal to d overlap and some of j lies ahead of i.
bool mayBlock(const Eigen::AlignedBox3d& bi, const Eigen::AlignedBox3d& bj, const Eigen::Vector3d& d) {
  Eigen::Vector3d u = d.unitOrthogonal();
  Eigen::Vector3d w = d.cross(u);
  auto range = [](const Eigen::AlignedBox3d& b, const Eigen::Vector3d& axis) {
    double lo = 1e300, hi = -1e300;
    for (int c = 0; c < 8; ++c) {
      const double x = b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)).dot(axis);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    return std::pair{lo, hi};
  };
  for (const auto& axis : {u, w}) {
    auto [a0, a1] = range(bi, axis);
    auto [b0, b1] = range(bj, axis);
    if (a1 < b0 || b1 < a0) return false;
  }
  auto [i0, i1] = range(bi, d);
  auto [j0, j1] = range(bj, d);
  (void)i1;
  (void)j0;
  return j1 > i0;
}

// The parts' meshes in the global frame, eroded by half the contact
// tolerance, with their boxes and trees.
struct Scene {
  std::vector<TriangleMesh> meshes;
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<FrameTree> trees;  // in the world's axes
  Eigen::AlignedBox3d all;
};

Scene erodedScene(const Product& p) {
  Scene s;
  for (const auto& part : p.parts) {
    if (!part.mesh) throw std::logic_error("DirectionalBlocking: part " + part.name + " has no mesh");
    s.meshes.push_back(erode(part.mesh->transformed(part.pose), p.contactTolerance / 2));
    s.boxes.push_back(s.meshes.back().bounds());
    s.all.extend(s.boxes.back());
    s.trees.push_back(worldTree(s.meshes.back()));
  }
  return s;
}

// A pair's meshes as the sweeps test them when they interpenetrate.
struct Shrunk {
  TriangleMesh mesh;
  EdgeTable table;
  FrameTree tree;  // in the world's axes
};
struct PairMeshes {
  std::shared_ptr<const Shrunk> a, b;
};

// Interpenetrating pairs. A shallow one (modelled interference: a mesh a
// little too big) is tested as a zero-clearance fit: both meshes shrunk
// until they no longer meet, at most kShallowShare of the smaller part's
// least extent. A deeper one blocks in every direction, unless its liaison
// declares it a fit (a thread, a press fit: tested with the inner part
// drawn in towards the axis) or a modelling error to ignore.
void scanOverlaps(const Product& p, const Scene& scene, DirectionalBlocking::Overlaps& out,
                  std::map<std::pair<int, int>, PairMeshes>* pairs) {
  const int n = p.partCount();
  std::map<std::pair<int, double>, std::shared_ptr<Shrunk>> shrunkCache;  // (part, depth)
  auto shrunk = [&](int i, double depth) {
    auto& slot = shrunkCache[{i, depth}];
    if (!slot) {
      auto s = std::make_shared<Shrunk>();
      s->mesh = erode(p.parts[i].mesh->transformed(p.parts[i].pose), depth / 2);
      s->tree = worldTree(s->mesh);
      slot = s;
    }
    return std::shared_ptr<const Shrunk>(slot);
  };
  auto own = [](TriangleMesh m) {
    auto s = std::make_shared<Shrunk>();
    s->mesh = std::move(m);
    s->tree = worldTree(s->mesh);
    return std::shared_ptr<Shrunk>(s);
  };
  std::vector<std::shared_ptr<Shrunk>> drawn;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (!scene.boxes[i].intersects(scene.boxes[j]) || !scene.trees[i].meets(scene.trees[j])) continue;
      const double least = std::min(scene.boxes[i].sizes().minCoeff(), scene.boxes[j].sizes().minCoeff());
      bool separated = false;
      for (double depth = 4 * p.contactTolerance; !separated && depth <= kShallowShare * least; depth *= 2) {
        const PairMeshes pm{shrunk(i, depth), shrunk(j, depth)};
        if (pm.a->tree.meets(pm.b->tree)) continue;
        out.shallow.push_back({i, j, depth});
        if (pairs) pairs->emplace(std::pair{i, j}, pm);
        separated = true;
      }
      if (separated) continue;
      const Liaison* l = p.liaisonBetween(i, j);
      if (l && l->overlapIgnored) {
        out.ignored.push_back({i, j});
        continue;
      }
      if (l && l->hasFit) {
        int inner = l->fit.inside;
        if (inner < 0)
          inner = analyseInterference(scene.meshes[i], scene.meshes[j], 4 * p.contactTolerance).inner == 0 ? i : j;
        const int outer = inner == i ? j : i;
        TriangleMesh m;
        const double depth = fitSeparation(scene.meshes[inner], scene.meshes[outer], l->fit.point, l->fit.axis,
                                           4 * p.contactTolerance, 0, &m);
        if (depth > 0) {
          out.fits.push_back({i, j, inner, depth});
          if (pairs) {
            drawn.push_back(own(std::move(m)));
            auto fixed = own(scene.meshes[outer]);
            drawn.push_back(fixed);
            pairs->emplace(std::pair{i, j}, inner == i ? PairMeshes{drawn[drawn.size() - 2], fixed}
                                                       : PairMeshes{fixed, drawn[drawn.size() - 2]});
          }
          continue;
        }
      }
      out.deep.push_back({i, j});
    }
  }
  if (!pairs) return;
  for (auto& [key, s] : shrunkCache)  // the edge tables of the shrunk meshes in use
    if (s.use_count() > 1) s->table = edgeTable(s->mesh);
  for (auto& s : drawn) s->table = edgeTable(s->mesh);
}

}  // namespace

DirectionalBlocking::Overlaps DirectionalBlocking::findOverlaps(const Product& p) {
  Overlaps out;
  scanOverlaps(p, erodedScene(p), out, nullptr);
  return out;
}

DirectionalBlocking DirectionalBlocking::compute(const Product& p, const DirectionSet& directions, unsigned threadCount) {
  DirectionalBlocking b;
  b.parts_ = p.partCount();
  b.dirs_ = directions.size();
  b.blockers_.assign(static_cast<std::size_t>(b.parts_) * b.dirs_, PartSet{});

  const Scene scene = erodedScene(p);
  const int n = b.parts_;
  Overlaps lists;
  std::map<std::pair<int, int>, PairMeshes> shallow;
  scanOverlaps(p, scene, lists, &shallow);
  b.overlaps_ = lists.deep;
  b.shallow_ = lists.shallow;
  b.fits_ = lists.fits;
  b.ignored_ = lists.ignored;
  auto overlapping = [&](int i, int j) {
    for (auto [a, c] : b.overlaps_)
      if ((a == i && c == j) || (a == j && c == i)) return true;
    return false;
  };
  auto ignored = [&](int i, int j) {
    for (auto [a, c] : b.ignored_)
      if ((a == i && c == j) || (a == j && c == i)) return true;
    return false;
  };
  const auto& meshes = scene.meshes;
  const auto& boxes = scene.boxes;
  const double length = 2.0 * scene.all.diagonal().norm() + 1.0;  // past everything

  std::vector<EdgeTable> tables;
  for (const auto& m : meshes) tables.push_back(edgeTable(m));

  // Each direction with its opposite is one pair: i moving along d against
  // j is the same relative motion as j moving along -d against i. A pair's
  // two passes (i along d, and i along -d) are two work items on the cores,
  // which share the pair's trees, all boxed in one frame along d: each is
  // built once, by the first item to need it (many pairs of parts are
  // culled by their boxes, so trees are built lazily), and dropped when both
  // items are done. Each item keeps the blockers it finds to itself; they
  // are merged at the end. Along a coordinate axis, the parts' trees are the
  // scene's, in the world's axes.
  struct Pair {
    int d = 0, od = -1;
    Eigen::Matrix3d frame;
    bool axes = false;  // the frame's boxes are the world's
    std::vector<FrameTree> trees;  // [which * n + part]; which 0: the sweep along d, 1: along od, 2: the part
    std::unique_ptr<std::once_flag[]> built;
    std::mutex shrunkMutex;
    std::map<std::pair<const Shrunk*, const Eigen::Vector3d*>, FrameTree> shrunkSweeps;
    std::map<const Shrunk*, FrameTree> shrunkTrees;  // off the axes: a shrunk mesh in the pair's frame
    std::atomic<int> passesLeft{0};
  };
  std::vector<std::unique_ptr<Pair>> pairs;
  struct Item {
    Pair* pair;
    int pass;
  };
  std::vector<Item> items;
  for (int d = 0; d < b.dirs_; ++d) {
    const int od = directions.opposite[d];
    if (od >= 0 && od < d) continue;
    auto pair = std::make_unique<Pair>();
    pair->d = d;
    pair->od = od;
    pair->frame = frameAlong(directions.vectors[d]);
    pair->axes = isAxisFrame(pair->frame);
    pair->trees.resize(static_cast<std::size_t>(3 * n));
    pair->built = std::make_unique<std::once_flag[]>(static_cast<std::size_t>(3 * n));
    const int passes = od >= 0 && od != d ? 2 : 1;
    pair->passesLeft = passes;
    for (int pass = 0; pass < passes; ++pass) items.push_back({pair.get(), pass});
    pairs.push_back(std::move(pair));
  }
  std::atomic<std::size_t> next{0};
  std::atomic<long long> swept{0};
  std::vector<std::vector<std::pair<std::size_t, int>>> found(items.size());  // per item: (row, blocking part)
  auto work = [&] {
    for (std::size_t t; (t = next++) < items.size();) {
      Pair& pr = *items[t].pair;
      const int pass = items[t].pass;
      const int d = pr.d, od = pr.od;
      auto sweep = [&](int part, int which) -> const FrameTree& {
        const std::size_t k = static_cast<std::size_t>(which) * n + part;
        std::call_once(pr.built[k], [&] {
          pr.trees[k] = FrameTree(
              silhouetteSweepTriangles(meshes[part], tables[part], directions.vectors[which ? od : d], length), pr.frame);
        });
        return pr.trees[k];
      };
      auto placed = [&](int part) -> const FrameTree& {
        if (pr.axes) return scene.trees[part];
        const std::size_t k = static_cast<std::size_t>(2) * n + part;
        std::call_once(pr.built[k], [&] { pr.trees[k] = FrameTree(meshes[part].vertices, meshes[part].triangles, pr.frame); });
        return pr.trees[k];
      };
      const int dd = pass ? od : d;
      const Eigen::Vector3d& dv = directions.vectors[dd];
      for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
          if (ignored(i, j)) continue;
          bool blocked = overlapping(i, j);
          if (auto it = shallow.find({i, j}); it != shallow.end()) {
            const PairMeshes& pm = it->second;
            const Eigen::Vector3d& back = directions.vectors[pass ? d : (od >= 0 ? od : d)];
            // Rare (pairs of parts in shallow overlap): built under a lock;
            // std::map keeps its entries in place.
            auto sweepShrunk = [&](const std::shared_ptr<const Shrunk>& m, const Eigen::Vector3d& v) -> const FrameTree& {
              std::lock_guard<std::mutex> lock(pr.shrunkMutex);
              auto [it, fresh] = pr.shrunkSweeps.try_emplace({m.get(), &v});
              if (fresh) it->second = FrameTree(silhouetteSweepTriangles(m->mesh, m->table, v, length), pr.frame);
              return it->second;
            };
            auto shrunkPlaced = [&](const std::shared_ptr<const Shrunk>& m) -> const FrameTree& {
              if (pr.axes) return m->tree;
              std::lock_guard<std::mutex> lock(pr.shrunkMutex);
              auto [it, fresh] = pr.shrunkTrees.try_emplace(m.get());
              if (fresh) it->second = FrameTree(m->mesh.vertices, m->mesh.triangles, pr.frame);
              return it->second;
            };
            blocked = sweepShrunk(pm.a, dv).meets(shrunkPlaced(pm.b)) ||
                      (od >= 0 && sweepShrunk(pm.b, back).meets(shrunkPlaced(pm.a)));
            ++swept;
          } else if (!blocked && mayBlock(boxes[i], boxes[j], dv)) {
            ++swept;
            blocked = sweep(i, pass).meets(placed(j)) || sweep(j, 1 - pass).meets(placed(i));
          }
          if (blocked) {
            found[t].push_back({static_cast<std::size_t>(dd) * n + i, j});
            if (od >= 0) found[t].push_back({static_cast<std::size_t>(pass ? d : od) * n + j, i});
          }
        }
      }
      if (--pr.passesLeft == 0) {  // the pair's last item: its trees go
        pr.trees.clear();
        pr.shrunkSweeps.clear();
        pr.shrunkTrees.clear();
      }
    }
  };
  const unsigned threads = std::max(1u, std::min(threadCount, static_cast<unsigned>(items.size())));
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  for (const auto& list : found)
    for (const auto& [row, part] : list) b.blockers_[row].set(part);
  b.sweeps_ = swept;
  // A declared path: the part leaves its partner along it, and the partner
  // leaves the part the opposite way, whatever the straight sweeps found.
  for (const auto& w : p.declaredWaysOut()) {
    const int mover = w.part, other = w.from;
    const int d = directions.find(w.along);
    if (d < 0) throw std::logic_error("DirectionalBlocking: a declared \"leaves\" is not a candidate direction");
    b.blockers_[static_cast<std::size_t>(d) * n + mover].reset(other);
    if (const int od = directions.opposite[d]; od >= 0) b.blockers_[static_cast<std::size_t>(od) * n + other].reset(mover);
  }
  return b;
}

}  // namespace asmplan
