// A memo of what is computed for a grid triangle from its shape alone: the
// triangle's grid coordinates relative to its first vertex
// (grid_integer_triangle), which a translation does not change. A quadtree
// mesh repeats a few shapes per level thousands of times (the interior
// leaves' patterns), so the exact classes (and the reported angles) of one
// serve all its translates.
//
// The key is the shape up to a scale by a power of two (the coordinates
// with their common trailing zero bits shifted out): the same pattern one
// level finer or coarser is the same entry. So the memoised function
// must not change under such a scale: the exact classes do not, nor do
// the statistics' reported angles (mesh_statistics.h: exact doubles scaled
// to unit size by a power of two).
//
// Direct-mapped and small (a few thousand entries, each thread its own): a
// collision only evicts. The memo holds values of a function of the key,
// computed exactly on a miss, so whether a triangle hits or misses never
// changes a result, and the result does not depend on the threads.
#ifndef NONOBTUSE_INTERNAL_MESH_GRID_SHAPE_MEMO_H
#define NONOBTUSE_INTERNAL_MESH_GRID_SHAPE_MEMO_H

#include <nonobtuse/internal/geometry/integer_triangle.h>

#include <array>
#include <cstdint>
#include <vector>

namespace nonobtuse {
namespace internal {

template <class Value>
class Grid_shape_memo {
 public:
  /// The value for the shape t (t[0] = t[1] = 0: relative to the first
  /// vertex) or any 2^k t, compute(t) on a miss.
  template <class Compute>
  const Value& get(const Integer_triangle& t, Compute&& compute) {
    const std::uint64_t bits = std::uint64_t(t[2] | t[3] | t[4] | t[5]);
    const int zeros = bits != 0 ? __builtin_ctzll(bits) : 0;  // (arithmetic shifts: exact, the low bits are zero)
    const Key k = {t[2] >> zeros, t[3] >> zeros, t[4] >> zeros, t[5] >> zeros};
    Entry& e = table_[slot(k)];
    // (compared word by word: std::array's != calls memcmp, a libc call per lookup)
    if (!e.used || e.key[0] != k[0] || e.key[1] != k[1] || e.key[2] != k[2] || e.key[3] != k[3]) {
      e.value = compute(t);
      e.key = k;
      e.used = true;
    }
    return e.value;
  }

 private:
  using Key = std::array<std::int64_t, 4>;
  struct Entry {
    Key key{};
    Value value{};
    bool used = false;
  };
  static constexpr std::size_t size = 2048;  // a power of two
  static std::size_t slot(const Key& k) {
    std::uint64_t h = 0;
    // (the shift folds high bits down between rounds: without it a shape
    // and its point reflection -k, both common, shared a slot and evicted
    // each other, a third of the statistics' lookups on ne50_afroeurasia)
    for (std::int64_t x : k) h = (h ^ std::uint64_t(x)) * 0x9e3779b97f4a7c15ull, h ^= h >> 29;
    return std::size_t(h >> 52) & (size - 1);
  }
  std::vector<Entry> table_ = std::vector<Entry>(size);
};

}  // namespace internal
}  // namespace nonobtuse

#endif
