// The fixed-width form of a point that is not a grid point: in grid units,
// each coordinate n / d in lowest terms with |n| < 2^126 and 0 < d < 2^64
// (grid points fit it too, with d = 1). The static mesh's vertices
// (Mesh_vertices), the live mesh's store (adapt/stored_point.h) and the
// exact predicates on vertices (mesh_vertex_predicates.h) all keep and read
// this one type, and order its coordinates by this one comparison.
#ifndef NONOBTUSE_INTERNAL_MESH_FIXED_WIDTH_POINT_H
#define NONOBTUSE_INTERNAL_MESH_FIXED_WIDTH_POINT_H

#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/quadtree/wide_product.h>

#include <cstdint>
#include <limits>

namespace nonobtuse {
namespace internal {

struct Fixed_width_point {
  Int128 nx, ny;
  std::uint64_t dx, dy;
  /// Coordinate k (0: x, 1: y) is n(k) / d(k).
  Int128 n(int k) const { return k == 0 ? nx : ny; }
  std::uint64_t d(int k) const { return k == 0 ? dx : dy; }
};

inline bool operator==(const Fixed_width_point& a, const Fixed_width_point& b) {
  return a.nx == b.nx && a.ny == b.ny && a.dx == b.dx && a.dy == b.dy;
}

/// Exact order of n1 / d1 and n2 / d2 (|n| < 2^126, 0 < d < 2^64): -1, 0
/// or +1. Equal denominators, or an int64 over 1 (an int64 times a 64-bit
/// denominator fits 127 bits): plain 128-bit; else 256-bit products.
inline int compare_fractions(Int128 n1, std::uint64_t d1, Int128 n2, std::uint64_t d2) {
  auto int64_over_1 = [](Int128 n, std::uint64_t d) {
    return d == 1 && n >= std::numeric_limits<std::int64_t>::min() && n <= std::numeric_limits<std::int64_t>::max();
  };
  if (d1 == d2) return (n1 > n2) - (n1 < n2);
  if (int64_over_1(n1, d1) || int64_over_1(n2, d2)) {
    const Int128 a = n1 * Int128(d2), b = n2 * Int128(d1);
    return (a > b) - (a < b);
  }
  return sign_of_product_difference(n1, Int128(d2), n2, Int128(d1));
}

/// Exact order of coordinate k (0: x, 1: y) of a and b: -1, 0 or +1.
inline int compare_coordinate(const Fixed_width_point& a, const Fixed_width_point& b, int k) {
  return compare_fractions(a.n(k), a.d(k), b.n(k), b.d(k));
}

}  // namespace internal
}  // namespace nonobtuse

#endif
