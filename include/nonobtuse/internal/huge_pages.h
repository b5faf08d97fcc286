// Transparent huge pages for large fresh arrays, and giving unused pages
// back: the memory advice the quadtree's node slabs (quadtree/node_store.h),
// the merged mesh's arrays (mesh/assemble_mesh.h) and the writers' doubles
// (mesh/round_to_doubles.h) share. Linux `madvise`; elsewhere, or when the
// kernel declines, nothing happens and the contents are the same.
//
// Why: a large array is fresh mapped memory, and each of its 4 KB pages
// faults when first written; on the VM the mesher is measured on a fault
// costs about 10 us (the writers' doubles of ne50_afroeurasia, 7 MB, took
// 17 ms of a 140 ms stage, all of it in faults). A 2 MB huge page faults
// once, for a fraction of the 512 faults it replaces.
#ifndef NONOBTUSE_INTERNAL_HUGE_PAGES_H
#define NONOBTUSE_INTERNAL_HUGE_PAGES_H

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <cstddef>
#include <cstdint>
#include <vector>

namespace nonobtuse {
namespace internal {

constexpr std::size_t huge_page_bytes = std::size_t(1) << 21;

/// Offers the whole huge pages inside [p, p + bytes) to transparent huge
/// pages (advice: failure is harmless).
inline void advise_huge_pages(const void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t b = (a + huge_page_bytes - 1) & ~std::uintptr_t(huge_page_bytes - 1);
  const std::uintptr_t e = (a + bytes) & ~std::uintptr_t(huge_page_bytes - 1);
  if (b < e) (void)madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// Gives the whole 4 KiB pages of [begin, end) back (their contents are
/// lost): e.g. the part of a slab or a reserve that holds nothing yet, so
/// that a partly used huge page costs only the 4 KiB pages in use.
inline void release_unused_pages(void* begin, void* end) {
#if defined(__linux__)
  constexpr std::uintptr_t page = 4096;
  const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(begin) + page - 1) & ~(page - 1);
  const std::uintptr_t e = reinterpret_cast<std::uintptr_t>(end);
  if (b < e) madvise(reinterpret_cast<void*>(b), e - b, MADV_DONTNEED);
#else
  (void)begin;
  (void)end;
#endif
}

/// Gives back the pages of a vector's capacity past its size: the rest of
/// the last huge page written (whole 4 KiB pages only: the block's last page
/// may be shared with the heap).
template <class T>
void release_unused_capacity(T* data, std::size_t size, std::size_t capacity) {
  const std::uintptr_t end = reinterpret_cast<std::uintptr_t>(data + capacity) & ~std::uintptr_t(4095);
  release_unused_pages(data + size, reinterpret_cast<void*>(end));
}

/// v.resize(n, value) for an empty v, its storage offered to huge pages
/// first when it spans at least two of them. The array is written whole
/// right away, so no memory becomes resident that would not anyway.
template <class T, class A>
void resize_on_huge_pages(std::vector<T, A>& v, std::size_t n, const T& value = T()) {
  if (v.capacity() == 0 && n * sizeof(T) >= 2 * huge_page_bytes) {
    v.reserve(n);
    advise_huge_pages(v.data(), n * sizeof(T));
  }
  v.resize(n, value);
}

}  // namespace internal
}  // namespace nonobtuse

#endif
