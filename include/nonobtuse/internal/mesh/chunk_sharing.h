// Which chunks of the mesher's leaf loop can emit the same vertex, decided
// from the point and the chunks' first leaves alone (leaf_chunk.h,
// assemble_mesh.h).
//
// The leaves are listed depth-first with the children in the order SW, SE,
// NW, NE: the Z-order of the grid's unit cells, which is monotone in each
// coordinate. A leaf whose closed cell holds point p holds one of the (at
// most four) unit cells around p, so in leaf order it lies between the leaf
// holding the unit cell just below and left of p (its SW cell) and the leaf
// holding the one just above and right of it (its NE cell). Hence a vertex
// a chunk emits can have been emitted by an earlier chunk only if its SW
// cell lies before the chunk's first leaf, and can be met by a later chunk
// only if its NE cell lies at or after the next chunk's first leaf; the
// others (most vertices: every one inside the chunk's region) are new to the
// mesh and need no index at all. And once the chunk holding the NE cell is
// merged, no chunk after it meets p again, so the shared-vertex index can
// drop p then: it holds the border between the merged leaves and the rest,
// not the mesh.
#ifndef NONOBTUSE_INTERNAL_MESH_CHUNK_SHARING_H
#define NONOBTUSE_INTERNAL_MESH_CHUNK_SHARING_H

#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/mesh/fixed_width_point.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {

/// What Chunk_sharing::of says of a vertex (bits).
enum Vertex_sharing : std::uint8_t {
  private_to_chunk = 0,
  shared_before = 1,  ///< an earlier chunk may have emitted it: look it up
  shared_after = 2    ///< a later chunk may emit it: keep it in the index
};

/// The unit cells just below-left and just above-right of a point, by their
/// lower-left corners; a coordinate outside [0, 2^62) means outside the root.
struct Unit_cells_around {
  Grid_point sw, ne;
};

inline Unit_cells_around unit_cells_around(Grid_point p) { return {{p.x - 1, p.y - 1}, {p.x, p.y}}; }

/// The same for a point in the fixed-width form (d > 0, lowest terms): a
/// fractional coordinate has one unit interval on both sides, floor(n / d).
inline Unit_cells_around unit_cells_around(const Fixed_width_point& f) {
  auto cells = [](Int128 n, std::uint64_t d, std::int64_t& lo, std::int64_t& hi) {
    const Int128 limit = Int128(1) << grid_bits;
    if (d == 1) {
      // Clamped: a coordinate beyond the root says "outside" all the same.
      const Int128 c = n < -1 ? Int128(-1) : n > limit ? limit : n;
      lo = std::int64_t(c - 1), hi = std::int64_t(c);
      return;
    }
    Int128 q = n / Int128(d);
    if (n % Int128(d) != 0 && n < 0) --q;  // floor
    q = q < -1 ? Int128(-1) : q > limit ? limit : q;
    lo = hi = std::int64_t(q);
  };
  Unit_cells_around u;
  cells(f.nx, f.dx, u.sw.x, u.ne.x);
  cells(f.ny, f.dy, u.sw.y, u.ne.y);
  return u;
}

/// The chunks' first leaves, and a vertex's sharing with other chunks.
class Chunk_sharing {
 public:
  static constexpr std::uint32_t never = 0xffffffffu;

  /// first_cells[i]: the lower-left corner of chunk i's first leaf; the
  /// chunks cover the root in this order.
  explicit Chunk_sharing(std::vector<Grid_point> first_cells) : starts_(std::move(first_cells)) {}

  /// The sharing bits of a vertex chunk `chunk` emits, and in `last` (when
  /// shared_after) the last chunk that can emit it, or never.
  std::uint8_t of(const Unit_cells_around& u, std::size_t chunk, std::uint32_t& last) const {
    std::uint8_t s = private_to_chunk;
    if (!inside(u.sw) || z_before(u.sw, starts_[chunk])) s |= shared_before;
    if (!inside(u.ne)) {
      s |= shared_after;
      last = never;
    } else if (chunk + 1 < starts_.size() && !z_before(u.ne, starts_[chunk + 1])) {
      s |= shared_after;
      last = std::uint32_t(chunk_of(u.ne));
    }
    return s;
  }

  /// Z-order of the unit cells at a and b (lower-left corners in [0, 2^62)):
  /// the coordinate whose bits differ highest decides, y before x at the
  /// same bit (the children's order SW, SE, NW, NE).
  static bool z_before(Grid_point a, Grid_point b) {
    const std::uint64_t dx = std::uint64_t(a.x ^ b.x), dy = std::uint64_t(a.y ^ b.y);
    const bool x_decides = dy < dx && dy < (dx ^ dy);  // dy's highest bit below dx's
    return x_decides ? a.x < b.x : a.y < b.y;
  }

 private:
  static bool inside(Grid_point c) {
    const std::int64_t limit = std::int64_t(1) << grid_bits;
    return c.x >= 0 && c.y >= 0 && c.x < limit && c.y < limit;
  }
  /// The chunk whose leaves hold the unit cell c (inside the root).
  std::size_t chunk_of(Grid_point c) const {
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), c,
                                     [](Grid_point a, Grid_point b) { return z_before(a, b); });
    return std::size_t(it - starts_.begin()) - 1;
  }
  std::vector<Grid_point> starts_;
};

}  // namespace internal
}  // namespace nonobtuse

#endif
