#include "core/feasibility/BlockingCache.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "core/support/AtomicFile.hpp"
#include "core/support/Digest.hpp"

namespace asmplan {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'A', 'S', 'M', 'P', 'B', 'L', 'K', '1'};
constexpr std::size_t kKeyChars = 32;
constexpr int kPartSetWords = kMaxParts / 64;

void addVector(Digest& d, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) d.value(v[k]);
}

// Everything DirectionalBlocking::compute reads, in a fixed order.
std::string inputsKey(const Product& p, const DirectionSet& directions, const std::string& program) {
  Digest d;
  d.text("asmplan blocking relation");
  d.text(program);
  d.value(kShallowShare);
  d.value(p.contactTolerance);
  d.value(p.partCount());
  for (const auto& part : p.parts) {
    const Eigen::Matrix4d pose = part.pose.matrix();
    d.add(pose.data(), sizeof(double) * 16);
    const bool hasMesh = part.mesh != nullptr;
    d.value(hasMesh);
    if (!hasMesh) continue;
    d.add(part.mesh->vertices.data(), part.mesh->vertices.size() * sizeof(Eigen::Vector3d));
    d.add(part.mesh->triangles.data(), part.mesh->triangles.size() * sizeof(part.mesh->triangles[0]));
  }
  // The liaison of each pair, as liaisonBetween finds it: the first one.
  std::set<std::pair<int, int>> seen;
  for (const auto& l : p.liaisons) {
    if (!seen.insert(std::minmax(l.a, l.b)).second) continue;
    d.value(std::min(l.a, l.b));
    d.value(std::max(l.a, l.b));
    d.value(l.overlapIgnored);
    d.value(l.hasFit);
    if (l.hasFit) {
      d.value(l.fit.inside);
      addVector(d, l.fit.point);
      addVector(d, l.fit.axis);
    }
  }
  d.text("ways out");
  for (const auto& w : p.declaredWaysOut()) {
    d.value(w.part);
    d.value(w.from);
    addVector(d, w.along);
  }
  d.text("directions");
  for (std::size_t k = 0; k < directions.vectors.size(); ++k) {
    addVector(d, directions.vectors[k]);
    d.value(directions.opposite[k]);
  }
  return d.hex();
}

// The file: the magic, the key, then the relation's fields, then a digest of
// everything before it.
class Writer {
 public:
  template <typename T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof v);
  }
  void putRaw(const void* data, std::size_t n) {
    const auto* p = static_cast<const char*>(data);
    bytes_.insert(bytes_.end(), p, p + n);
  }
  std::string finish() {
    Digest d;
    d.add(bytes_.data(), bytes_.size());
    const std::string sum = d.hex();
    bytes_.insert(bytes_.end(), sum.begin(), sum.end());
    return std::string(bytes_.begin(), bytes_.end());
  }

 private:
  std::vector<char> bytes_;
};

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  template <typename T>
  bool get(T& v) {
    return getRaw(&v, sizeof v);
  }
  bool getRaw(void* out, std::size_t n) {
    if (n > bytes_.size() - at_) return false;
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
    return true;
  }
  // A count of items of `itemBytes` each that the rest of the file can hold.
  bool getCount(std::int32_t& n, std::size_t itemBytes) {
    return get(n) && n >= 0 && static_cast<std::size_t>(n) <= (bytes_.size() - at_) / itemBytes;
  }
  std::size_t at() const { return at_; }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

bool validPart(std::int32_t i, int parts) { return i >= 0 && i < parts; }

}  // namespace

BlockingCache::BlockingCache(fs::path folder, std::string program)
    : folder_(std::move(folder)), program_(std::move(program)) {}

fs::path BlockingCache::fileFor(const Product& p, const DirectionSet& directions) const {
  return folder_ / (inputsKey(p, directions, program_) + ".blocking");
}

std::optional<DirectionalBlocking> BlockingCache::find(const Product& p, const DirectionSet& directions) const {
  return read(fileFor(p, directions), p.partCount(), directions.size());
}

void BlockingCache::keep(const Product& p, const DirectionSet& directions, const DirectionalBlocking& b) const {
  write(fileFor(p, directions), b);
}

DirectionalBlocking BlockingCache::blocking(const Product& p, const DirectionSet& directions, unsigned threads) const {
  const fs::path file = fileFor(p, directions);  // the digest once: it reads every mesh
  if (auto b = read(file, p.partCount(), directions.size())) return std::move(*b);
  DirectionalBlocking b = DirectionalBlocking::compute(p, directions, threads);
  write(file, b);
  return b;
}

std::optional<DirectionalBlocking> BlockingCache::read(const fs::path& file, int partCount, int directionCount) const {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  // At most: the header, the rows, every pair in each list, the sweeps and the digest.
  const auto m = static_cast<std::uintmax_t>(partCount);
  const std::uintmax_t most = sizeof kMagic + 2 * kKeyChars + 12 +
                              m * static_cast<std::uintmax_t>(directionCount) * 8 * kPartSetWords + 16 +
                              m * m * (8 + 16 + 20 + 8) + 8;
  if (ec || size > most || size < sizeof kMagic + 2 * kKeyChars) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) return std::nullopt;
  if (bytes.size() != size) return std::nullopt;
  // The digest at the end covers the rest.
  const std::string_view body(bytes.data(), bytes.size() - kKeyChars);
  Digest sum;
  sum.add(body.data(), body.size());
  if (sum.hex() != std::string_view(bytes).substr(body.size())) return std::nullopt;

  Reader r(body);
  char magic[sizeof kMagic];
  std::string key(kKeyChars, '\0');
  if (!r.getRaw(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0) return std::nullopt;
  if (!r.getRaw(key.data(), kKeyChars) || key != file.stem().string()) return std::nullopt;
  std::int32_t parts = 0, dirs = 0, words = 0;
  if (!r.get(parts) || !r.get(dirs) || !r.get(words)) return std::nullopt;
  if (parts != partCount || dirs != directionCount || words != kPartSetWords) return std::nullopt;
  DirectionalBlocking b;
  b.parts_ = parts;
  b.dirs_ = dirs;
  b.blockers_.resize(static_cast<std::size_t>(parts) * static_cast<std::size_t>(dirs));
  for (auto& s : b.blockers_)
    if (!r.getRaw(s.w.data(), sizeof s.w)) return std::nullopt;
  std::int32_t n = 0;
  auto pairs = [&](std::vector<std::pair<int, int>>& out) {
    if (!r.getCount(n, 8)) return false;
    for (std::int32_t k = 0; k < n; ++k) {
      std::int32_t a = 0, c = 0;
      if (!r.get(a) || !r.get(c) || !validPart(a, parts) || !validPart(c, parts)) return false;
      out.push_back({a, c});
    }
    return true;
  };
  if (!pairs(b.overlaps_)) return std::nullopt;
  if (!r.getCount(n, 16)) return std::nullopt;
  for (std::int32_t k = 0; k < n; ++k) {
    std::int32_t a = 0, c = 0;
    double depth = 0;
    if (!r.get(a) || !r.get(c) || !r.get(depth) || !validPart(a, parts) || !validPart(c, parts)) return std::nullopt;
    b.shallow_.push_back({a, c, depth});
  }
  if (!r.getCount(n, 20)) return std::nullopt;
  for (std::int32_t k = 0; k < n; ++k) {
    std::int32_t a = 0, c = 0, inner = 0;
    double depth = 0;
    if (!r.get(a) || !r.get(c) || !r.get(inner) || !r.get(depth) || !validPart(a, parts) || !validPart(c, parts) ||
        (inner != a && inner != c))
      return std::nullopt;
    b.fits_.push_back({a, c, inner, depth});
  }
  if (!pairs(b.ignored_)) return std::nullopt;
  if (!r.get(b.sweeps_) || r.at() != body.size()) return std::nullopt;
  // Used: the folder keeps the most recently used relations.
  fs::last_write_time(file, fs::file_time_type::clock::now(), ec);
  return b;
}

void BlockingCache::write(const fs::path& file, const DirectionalBlocking& b) const {
  Writer w;
  w.putRaw(kMagic, sizeof kMagic);
  w.putRaw(file.stem().string().data(), kKeyChars);
  w.put(static_cast<std::int32_t>(b.parts_));
  w.put(static_cast<std::int32_t>(b.dirs_));
  w.put(static_cast<std::int32_t>(kPartSetWords));
  for (const auto& s : b.blockers_) w.putRaw(s.w.data(), sizeof s.w);
  auto pairs = [&](const std::vector<std::pair<int, int>>& list) {
    w.put(static_cast<std::int32_t>(list.size()));
    for (auto [a, c] : list) w.put(static_cast<std::int32_t>(a)), w.put(static_cast<std::int32_t>(c));
  };
  pairs(b.overlaps_);
  w.put(static_cast<std::int32_t>(b.shallow_.size()));
  for (const auto& s : b.shallow_) w.put(static_cast<std::int32_t>(s.a)), w.put(static_cast<std::int32_t>(s.b)), w.put(s.depth);
  w.put(static_cast<std::int32_t>(b.fits_.size()));
  for (const auto& f : b.fits_)
    w.put(static_cast<std::int32_t>(f.a)), w.put(static_cast<std::int32_t>(f.b)), w.put(static_cast<std::int32_t>(f.inner)),
        w.put(f.depth);
  pairs(b.ignored_);
  w.put(b.sweeps_);
  const std::string bytes = w.finish();
  try {
    writeFileAtomically(file.string(), [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
  } catch (const std::exception&) {
    return;  // a folder that cannot be written holds nothing: the relation was computed all the same
  }
  // The least recently used files go once there are too many.
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".blocking") files.push_back({it->last_write_time(ec), it->path()});
  if (files.size() <= static_cast<std::size_t>(kMaxFiles)) return;
  std::sort(files.begin(), files.end());
  for (std::size_t k = 0; k + kMaxFiles < files.size(); ++k) fs::remove(files[k].second, ec);
}

}  // namespace asmplan
