// Large fresh arrays on transparent huge pages (Linux `madvise`; elsewhere,
// or when the kernel declines, a plain resize with the same contents).
//
// Why: a large array is fresh mapped memory, and each of its 4 KB pages
// faults when first written; on the VM the mesher is measured on a fault
// costs about 10 us (the writers' doubles of ne50_afroeurasia, 7 MB, took
// 17 ms of a 140 ms stage, all of it in faults). A 2 MB huge page faults
// once, for a fraction of the 512 faults it replaces. The array is written
// whole right away, so no memory becomes resident that would not anyway.
#ifndef NONOBTUSE_INTERNAL_MESH_HUGE_PAGES_H
#define NONOBTUSE_INTERNAL_MESH_HUGE_PAGES_H

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <cstddef>
#include <cstdint>
#include <vector>

namespace nonobtuse {
namespace internal {

/// v.resize(n, value) for an empty v, its storage advised onto huge pages
/// first when it spans at least one aligned 2 MB page.
template <class T, class A>
void resize_on_huge_pages(std::vector<T, A>& v, std::size_t n, const T& value = T()) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t(1) << 21;
  if (v.capacity() == 0 && n * sizeof(T) >= 2 * huge) {
    v.reserve(n);
    const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(v.data()) + huge - 1) & ~(huge - 1);
    const std::uintptr_t e = reinterpret_cast<std::uintptr_t>(v.data() + n) & ~(huge - 1);
    if (e > b) (void)madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);  // (advice: failure is harmless)
  }
#endif
  v.resize(n, value);
}

}  // namespace internal
}  // namespace nonobtuse

#endif
