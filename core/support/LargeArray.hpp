// A growable array of trivially copyable elements for the graph's big
// arrays (tens of millions of hyperarcs). It lives in its own memory mapping
// and grows with mremap, which moves page tables instead of copying data: no
// copy on growth, and no second buffer at the peak.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <new>
#include <type_traits>

#include <sys/mman.h>

namespace asmplan {

template <typename T>
class LargeArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  LargeArray() = default;
  ~LargeArray() { release(); }
  LargeArray(const LargeArray& o) {
    reserve(o.size_);
    if (o.size_) std::memcpy(data_, o.data_, o.size_ * sizeof(T));
    size_ = o.size_;
  }
  LargeArray& operator=(const LargeArray& o) {
    if (this != &o) {
      LargeArray copy(o);
      swap(copy);
    }
    return *this;
  }
  LargeArray(LargeArray&& o) noexcept { swap(o); }
  LargeArray& operator=(LargeArray&& o) noexcept {
    swap(o);
    return *this;
  }
  void swap(LargeArray& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    std::swap(bytes_, o.bytes_);
  }

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  std::size_t capacityBytes() const { return bytes_; }

  void push_back(const T& v) {
    if ((size_ + 1) * sizeof(T) > bytes_) reserve(size_ < 1024 ? 1024 : 2 * size_);
    data_[size_++] = v;
  }
  // New elements are zero (fresh pages are).
  void resize(std::size_t n) {
    reserve(n);
    if (n > size_) std::memset(static_cast<void*>(data_ + size_), 0, (n - size_) * sizeof(T));
    size_ = n;
  }
  // Size n, the new elements to be written by the caller (for writers that
  // fill disjoint ranges at once: the pages are first touched by them).
  // It grows as push_back does, by doubling: a remap (page tables moved,
  // every thread's TLB flushed) is rare.
  void resizeForOverwrite(std::size_t n) {
    if (n * sizeof(T) > bytes_) reserve(std::max(n, 2 * size_));
    size_ = n;
  }
  void clear() { size_ = 0; }
  void reserve(std::size_t n) {
    const std::size_t want = roundUp(n * sizeof(T));
    if (want > bytes_) remap(want);
  }
  void shrinkToFit() {
    const std::size_t want = roundUp(size_ * sizeof(T));
    if (want == 0) release();
    else if (want < bytes_) remap(want);
  }

 private:
  static std::size_t roundUp(std::size_t bytes) {
    constexpr std::size_t page = 4096;
    return (bytes + page - 1) / page * page;
  }
  void remap(std::size_t bytes) {
    void* p = bytes_ ? ::mremap(data_, bytes_, bytes, MREMAP_MAYMOVE)
                     : ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    if (bytes >= (std::size_t{4} << 20)) ::madvise(p, bytes, MADV_HUGEPAGE);
#endif
    data_ = static_cast<T*>(p);
    bytes_ = bytes;
  }
  void release() {
    if (bytes_) ::munmap(data_, bytes_);
    data_ = nullptr;
    size_ = bytes_ = 0;
  }

  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t bytes_ = 0;
};

}  // namespace asmplan
