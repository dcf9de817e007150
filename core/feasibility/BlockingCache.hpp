// A folder of blocking relations already computed, one file each, named by
// a digest of everything DirectionalBlocking::compute reads (the parts'
// meshes and poses, the contact tolerance, the liaisons' fits, overlaps and
// declared ways out, the candidate directions) and of the program that
// computed it (`program`: the caller names its build, so that a changed
// program never reads an older one's relation). The geometry is most of the
// time of a command on a product: a product asked about again (count, then
// plan, then explain) skips it.
//
// A cache never changes an answer and never fails a command: a file that
// cannot be read, is truncated or does not check out is computed anew and
// replaced; a folder that cannot be written is not written. Files are
// written under a temporary name and renamed, so processes share a folder
// safely. The folder keeps the kMaxFiles most recently used relations.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/feasibility/DirectionalBlocking.hpp"

namespace asmplan {

class BlockingCache {
 public:
  static constexpr int kMaxFiles = 256;

  BlockingCache(std::filesystem::path folder, std::string program);

  const std::filesystem::path& folder() const { return folder_; }

  // The relation for p and its candidate directions, from the folder when it
  // holds it, else computed (with `threads`) and kept.
  DirectionalBlocking blocking(const Product& p, const DirectionSet& directions, unsigned threads) const;

  // The parts of blocking(), for tests: the file a relation is kept in, the
  // relation read from it (none when absent or not valid), and keeping one.
  std::filesystem::path fileFor(const Product& p, const DirectionSet& directions) const;
  std::optional<DirectionalBlocking> find(const Product& p, const DirectionSet& directions) const;
  void keep(const Product& p, const DirectionSet& directions, const DirectionalBlocking& b) const;

 private:
  std::optional<DirectionalBlocking> read(const std::filesystem::path& file, int partCount, int directionCount) const;
  void write(const std::filesystem::path& file, const DirectionalBlocking& b) const;

  std::filesystem::path folder_;
  std::string program_;
};

}  // namespace asmplan
