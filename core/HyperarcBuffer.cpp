#include "core/HyperarcBuffer.hpp"

#include <sys/mman.h>
#include <unistd.h>

namespace asmplan {

void HyperarcBuffer::add(std::span<const std::uint32_t> children, int weight, std::uint16_t direction,
                         std::uint8_t operation, std::uint8_t moving) {
  if ((size_ & kMask) == 0) {
    chunks_.emplace_back(new HyperarcRecord[kMask + 1]);  // not value-initialised: pages stay untouched
    reserveLarge(chunks_.back().get(), sizeof(HyperarcRecord) * (kMask + 1));
  }
  HyperarcRecord& r = (*this)[size_++];
  if (children.size() == 2) {
    r.child[0] = children[0];
    r.child[1] = children[1];
    r.moving = moving;
  } else {
    r.child[0] = static_cast<std::uint32_t>(extra_.size());
    r.child[1] = static_cast<std::uint32_t>(children.size());
    extra_.insert(extra_.end(), children.begin(), children.end());
    r.moving = moving | HyperarcRecord::kWide;
  }
  r.weight = weight;
  r.direction = direction;
  r.operation = operation;
}

std::span<std::uint32_t> HyperarcBuffer::children(std::size_t h) {
  HyperarcRecord& r = (*this)[h];
  if (r.moving & HyperarcRecord::kWide) return {extra_.data() + r.child[0], r.child[1]};
  return {r.child, 2};
}

void reserveLarge(void* data, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  const auto page = static_cast<std::uintptr_t>(2u << 20);
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) & ~(page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(page - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace asmplan
