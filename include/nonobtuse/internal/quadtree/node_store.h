// The quadtree's node array: fixed-size chunks, so growing it never moves a
// node (references stay valid across splits) and never copies the array or
// touches fresh pages twice, as a doubling std::vector does (on
// ne50_afroeurasia, 447k nodes, the vector's regrowth and its page faults
// were a third of the build).
//
// The chunks are carved from slabs of whole 2 MiB pages that Linux may back
// with transparent huge pages (madvise): with 4 KiB pages the node array of
// afroeurasia at precision 24 (2.1 M nodes, 100 MB) took 25 k page faults and
// its neighbour walks a TLB miss each, a third of the build's CPU time. A
// slab holds a whole number of chunks, so only the last huge page touched is
// partly unused, and release_unused() gives its unused pages back.
#ifndef NONOBTUSE_INTERNAL_QUADTREE_NODE_STORE_H
#define NONOBTUSE_INTERNAL_QUADTREE_NODE_STORE_H

#include <nonobtuse/internal/huge_pages.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace nonobtuse {
namespace internal {

/// A slab of `bytes` (a multiple of huge_page_bytes), aligned to a huge page
/// and offered to the kernel for transparent huge pages where there are any.

inline void* allocate_slab(std::size_t bytes) {
#if defined(__linux__)
  // Map one huge page more than asked and trim the mapping to an aligned one.
  void* p = mmap(nullptr, bytes + huge_page_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t aligned = (a + huge_page_bytes - 1) & ~std::uintptr_t(huge_page_bytes - 1);
  if (aligned > a) munmap(p, aligned - a);
  if (a + huge_page_bytes > aligned) munmap(reinterpret_cast<void*>(aligned + bytes), a + huge_page_bytes - aligned);
  madvise(reinterpret_cast<void*>(aligned), bytes, MADV_HUGEPAGE);  // advice only: no huge pages is no error
  return reinterpret_cast<void*>(aligned);
#else
  return ::operator new(bytes);
#endif
}

inline void release_slab(void* p, std::size_t bytes) {
#if defined(__linux__)
  munmap(p, bytes);
#else
  (void)bytes;
  ::operator delete(p);
#endif
}

template <class T, int Shift = 12>
class Chunked_array {
 public:
  static constexpr std::size_t chunk = std::size_t(1) << Shift;

  Chunked_array() = default;
  Chunked_array(Chunked_array&& o) noexcept { swap(o); }
  Chunked_array& operator=(Chunked_array&& o) noexcept {
    if (this != &o) {
      clear();
      swap(o);
    }
    return *this;
  }
  Chunked_array(const Chunked_array& o) { *this = o; }
  Chunked_array& operator=(const Chunked_array& o) {
    if (this == &o) return *this;
    clear();
    grow_by(o.size_);
    for (std::size_t i = 0; i < size_; ++i) (*this)[i] = o[i];
    return *this;
  }
  ~Chunked_array() { clear(); }

  T& operator[](std::size_t i) { return chunks_[i >> Shift][i & (chunk - 1)]; }
  const T& operator[](std::size_t i) const { return chunks_[i >> Shift][i & (chunk - 1)]; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return chunks_.size() * chunk; }

  /// Appends n default values.
  void grow_by(std::size_t n) {
    const std::size_t to = size_ + n;
    while (capacity() < to) add_chunk();
    size_ = to;
  }
  /// Drops the elements from n on (reset to default values, so what they own is freed now).
  void shrink_to(std::size_t n) {
    for (std::size_t i = n; i < size_; ++i) (*this)[i] = T();
    size_ = n;
  }
  /// Returns the pages of the last slab that no chunk uses yet (after a
  /// build; a later chunk there is written afresh, so losing them is no harm).
  void release_unused() {
    if (slabs_.empty() || left_in_slab_ == 0) return;
    char* slab = static_cast<char*>(slabs_.back());
    release_unused_pages(slab + (chunks_per_slab - left_in_slab_) * chunk_bytes, slab + slab_bytes);
  }
  void clear() {
    for (T* c : chunks_)
      for (std::size_t i = 0; i < chunk; ++i) c[i].~T();
    chunks_.clear();
    for (void* s : slabs_) release_slab(s, slab_bytes);
    slabs_.clear();
    left_in_slab_ = 0;
    size_ = 0;
  }

 private:
  static constexpr std::size_t chunk_bytes = sizeof(T) * chunk;
  // The fewest chunks that fill whole huge pages (32 for 48-byte nodes: 6 MiB),
  // or, if that is more than 64, as many as fill one slab of whole huge pages.
  static constexpr std::size_t gcd(std::size_t a, std::size_t b) { return b == 0 ? a : gcd(b, a % b); }
  static constexpr std::size_t exact_chunks = huge_page_bytes / gcd(chunk_bytes, huge_page_bytes);
  static constexpr std::size_t chunks_per_slab =
      exact_chunks <= 64 ? exact_chunks : (chunk_bytes >= huge_page_bytes ? 1 : huge_page_bytes / chunk_bytes);
  static constexpr std::size_t slab_bytes =
      (chunks_per_slab * chunk_bytes + huge_page_bytes - 1) / huge_page_bytes * huge_page_bytes;
  static_assert(alignof(T) <= alignof(std::max_align_t), "a slab's chunks are aligned for T");

  void add_chunk() {
    if (left_in_slab_ == 0) {
      slabs_.reserve(slabs_.size() + 1);
      slabs_.push_back(allocate_slab(slab_bytes));
      left_in_slab_ = chunks_per_slab;
    }
    chunks_.reserve(chunks_.size() + 1);
    T* c = reinterpret_cast<T*>(static_cast<char*>(slabs_.back()) + (chunks_per_slab - left_in_slab_) * chunk_bytes);
    std::uninitialized_value_construct_n(c, chunk);
    --left_in_slab_;
    chunks_.push_back(c);
  }
  void swap(Chunked_array& o) noexcept {
    std::swap(chunks_, o.chunks_);
    std::swap(slabs_, o.slabs_);
    std::swap(left_in_slab_, o.left_in_slab_);
    std::swap(size_, o.size_);
  }

  std::vector<T*> chunks_;
  std::vector<void*> slabs_;
  std::size_t left_in_slab_ = 0;
  std::size_t size_ = 0;
};

}  // namespace internal
}  // namespace nonobtuse

#endif
