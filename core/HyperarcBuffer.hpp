// Hyperarcs as the graph builder produces them: appended to fixed-size
// chunks, so that millions of hyperarcs are never copied by vector growth,
// then moved once into the graph's exact-size arrays.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace asmplan {

struct HyperarcRecord {
  // Binary: the two children. Wider: [offset into the extra children, arity].
  std::uint32_t child[2];
  std::int32_t weight;
  std::uint16_t direction;
  std::uint8_t operation;
  std::uint8_t moving;  // kWide marks a hyperarc with more than two children
  static constexpr std::uint8_t kWide = 0x80;
};
static_assert(sizeof(HyperarcRecord) == 16);

class HyperarcBuffer {
 public:
  std::size_t size() const { return size_; }
  bool allBinary() const { return extra_.empty(); }

  void add(std::span<const std::uint32_t> children, int weight, std::uint16_t direction, std::uint8_t operation,
           std::uint8_t moving);
  HyperarcRecord& operator[](std::size_t h) { return chunks_[h >> kShift][h & kMask]; }
  std::span<std::uint32_t> children(std::size_t h);

 private:
  static constexpr int kShift = 20;  // 16 MiB chunks
  static constexpr std::size_t kMask = (std::size_t{1} << kShift) - 1;
  std::vector<std::unique_ptr<HyperarcRecord[]>> chunks_;
  std::vector<std::uint32_t> extra_;  // children of wide hyperarcs
  std::size_t size_ = 0;
};

// Reserves exactly n elements, asking the kernel for huge pages first: the
// big graph arrays are otherwise filled one 4 KiB page fault at a time.
void reserveLarge(void* data, std::size_t bytes);

template <typename T>
void resizeLarge(std::vector<T>& v, std::size_t n) {
  v.clear();
  v.shrink_to_fit();
  v.reserve(n);
  reserveLarge(v.data(), n * sizeof(T));
  v.resize(n);
}

}  // namespace asmplan
