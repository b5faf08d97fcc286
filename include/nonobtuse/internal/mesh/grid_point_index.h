// Grid point -> index: open addressing with linear probing and backward-shift
// deletion, in one flat array of 24-byte slots, at most three quarters full. The mesh stage (leaf_chunk.h)
// numbers each chunk's grid vertices with it; the live mesh (adapt/
// mesh_store.h) keys its grid vertices with it.
//
// Why not std::unordered_map: a node-based map allocates a node of about 40
// bytes plus a bucket per entry, and an adaptation that adds and removes a
// few dozen vertices allocates and frees one node for each; on a mesh of a
// million triangles those allocations, scattered over a large heap, cost more
// than the rest of the bookkeeping. Here an insertion or an erasure touches a
// few consecutive slots and never allocates, except when the table doubles.
// Keys are compared exactly (two int64).
#ifndef NONOBTUSE_INTERNAL_MESH_GRID_POINT_INDEX_H
#define NONOBTUSE_INTERNAL_MESH_GRID_POINT_INDEX_H

#include <nonobtuse/internal/input/grid.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {

class Grid_point_index {
 public:
  static constexpr std::uint32_t none = 0xffffffffu;

  explicit Grid_point_index(std::size_t expected = 0) {
    std::size_t c = 64;
    while (3 * c < 4 * expected) c *= 2;
    rehash(c);
  }

  std::size_t size() const { return size_; }
  std::size_t bytes() const { return slots_.capacity() * sizeof(Slot); }

  /// The id stored for p, or none.
  std::uint32_t find(Grid_point p) const {
    for (std::size_t i = home(p);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.id == none) return none;
      if (s.key == p) return s.id;
    }
  }

  /// The id stored for p; if p is new, stores `id` for it. Returns the
  /// stored id and whether p was new.
  std::pair<std::uint32_t, bool> insert(Grid_point p, std::uint32_t id) {
    if (4 * (size_ + 1) > 3 * slots_.size()) rehash(2 * slots_.size());  // load at most 3/4: short probe runs
    for (std::size_t i = home(p);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.id == none) {
        s = {p, id};
        ++size_;
        return {id, true};
      }
      if (s.key == p) return {s.id, false};
    }
  }

  /// Sets the id of a point that is present, or stores it.
  void assign(Grid_point p, std::uint32_t id) {
    if (4 * (size_ + 1) > 3 * slots_.size()) rehash(2 * slots_.size());
    for (std::size_t i = home(p);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.id == none) {
        s = {p, id};
        ++size_;
        return;
      }
      if (s.key == p) {
        s.id = id;
        return;
      }
    }
  }

  /// Removes p if present. Backward shift: the slots after it that probed
  /// past it move back, so no tombstones are left and lookups stay short.
  void erase(Grid_point p) {
    std::size_t i = home(p);
    for (;; i = (i + 1) & mask_) {
      if (slots_[i].id == none) return;
      if (slots_[i].key == p) break;
    }
    --size_;
    for (std::size_t j = (i + 1) & mask_;; j = (j + 1) & mask_) {
      if (slots_[j].id == none) break;
      const std::size_t h = home(slots_[j].key);
      // Slot j may move to the hole at i if its home is not in (i, j] (cyclically).
      const bool stays = i <= j ? (i < h && h <= j) : (i < h || h <= j);
      if (stays) continue;
      slots_[i] = slots_[j];
      i = j;
    }
    slots_[i].id = none;
  }

 private:
  struct Slot {
    Grid_point key;
    std::uint32_t id = none;
  };

  // splitmix64 of both coordinates: grid coordinates of coarse leaves have
  // many trailing zero bits, so every bit is mixed before the mask.
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::size_t home(Grid_point p) const {
    return std::size_t(mix(std::uint64_t(p.x) ^ mix(std::uint64_t(p.y) + 0x9E3779B97F4A7C15ULL))) & mask_;
  }

  void rehash(std::size_t capacity) {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    size_ = 0;
    for (const Slot& s : old)
      if (s.id != none) insert(s.key, s.id);
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0;
};

}  // namespace internal
}  // namespace nonobtuse

#endif
