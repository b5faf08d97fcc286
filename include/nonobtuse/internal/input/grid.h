// The dyadic integer grid every stage after input works on.
//
// The root square of the quadtree is mapped onto [0, 2^grid_bits]^2. Every
// input vertex (after the dyadic check or snapping) and every quad corner down
// to depth grid_bits is an integer point of that grid, so the quadtree needs
// no kernel at all for its cells, and orientation tests of grid points are
// exact in 128-bit integers: coordinates are in [0, 2^62], differences at most
// 2^62 in magnitude, determinants below 2^126.
#ifndef NONOBTUSE_INTERNAL_INPUT_GRID_H
#define NONOBTUSE_INTERNAL_INPUT_GRID_H

#include <cstdint>
#include <functional>

namespace nonobtuse {

/// Number of bits of the integer grid; also the hard upper bound of the quadtree depth.
constexpr int grid_bits = 62;
constexpr std::int64_t grid_size = std::int64_t(1) << grid_bits;
/// Deepest supported quadtree level: one below the grid, so every quad has
/// its centre and side midpoints on the grid.
constexpr int max_supported_depth = grid_bits - 1;

using Int128 = __int128;

struct Grid_point {
  std::int64_t x = 0, y = 0;
  friend bool operator==(Grid_point a, Grid_point b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(Grid_point a, Grid_point b) { return !(a == b); }
  /// Lexicographic (x, then y): the sweep order.
  friend bool operator<(Grid_point a, Grid_point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }
};

/// Sign of the cross product (b - a) x (c - a): +1 left turn (counter-clockwise), 0 collinear, -1 right turn.
inline int orientation(Grid_point a, Grid_point b, Grid_point c) {
  const Int128 abx = Int128(b.x) - a.x, aby = Int128(b.y) - a.y;
  const Int128 acx = Int128(c.x) - a.x, acy = Int128(c.y) - a.y;
  const Int128 d = abx * acy - aby * acx;
  return (d > 0) - (d < 0);
}

/// Sign of the dot product (b - a) . (c - a).
inline int dot_sign(Grid_point a, Grid_point b, Grid_point c) {
  const Int128 d = (Int128(b.x) - a.x) * (Int128(c.x) - a.x) + (Int128(b.y) - a.y) * (Int128(c.y) - a.y);
  return (d > 0) - (d < 0);
}

/// True if c lies on the closed segment [a, b].
inline bool on_segment(Grid_point a, Grid_point b, Grid_point c) {
  if (orientation(a, b, c) != 0) return false;
  return ((a.x <= c.x && c.x <= b.x) || (b.x <= c.x && c.x <= a.x)) &&
         ((a.y <= c.y && c.y <= b.y) || (b.y <= c.y && c.y <= a.y));
}

struct Grid_point_hash {
  std::size_t operator()(Grid_point p) const noexcept {
    std::uint64_t h = std::uint64_t(p.x) * 0x9E3779B97F4A7C15ULL;
    h ^= std::uint64_t(p.y) + 0x632BE59BD9B4E019ULL + (h << 6) + (h >> 2);
    return std::size_t(h);
  }
};

}  // namespace nonobtuse

#endif
