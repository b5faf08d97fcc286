// Exact sign of a * b - c * d for 128-bit integers below 2^126 in magnitude:
// each product is formed in 256 bits (four 64 x 64 -> 128-bit multiplies),
// no rounding and no GMP.
#ifndef NONOBTUSE_INTERNAL_QUADTREE_WIDE_PRODUCT_H
#define NONOBTUSE_INTERNAL_QUADTREE_WIDE_PRODUCT_H

#include <nonobtuse/internal/input/grid.h>

#include <cstdint>

namespace nonobtuse {
namespace internal {

using Uint128 = unsigned __int128;

/// The 256-bit product of two unsigned 128-bit integers, as high and low halves.
struct Uint256 {
  Uint128 hi = 0, lo = 0;
};

inline Uint256 multiply_wide(Uint128 a, Uint128 b) {
  const Uint128 a0 = std::uint64_t(a), a1 = a >> 64, b0 = std::uint64_t(b), b1 = b >> 64;
  const Uint128 p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const Uint128 mid = (p00 >> 64) + std::uint64_t(p01) + std::uint64_t(p10);  // below 3 * 2^64
  return {p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64), (mid << 64) | std::uint64_t(p00)};
}

inline int sign_of(Int128 x) { return (x > 0) - (x < 0); }

/// Sign of a * b - c * d, exactly.
inline int sign_of_product_difference(Int128 a, Int128 b, Int128 c, Int128 d) {
  const int s1 = sign_of(a) * sign_of(b), s2 = sign_of(c) * sign_of(d);
  if (s1 != s2) return s1 > s2 ? 1 : -1;  // the products have different signs (or one is zero)
  if (s1 == 0) return 0;
  auto magnitude = [](Int128 x) { return x < 0 ? Uint128(-x) : Uint128(x); };
  const Uint256 p = multiply_wide(magnitude(a), magnitude(b)), q = multiply_wide(magnitude(c), magnitude(d));
  const int cmp = p.hi != q.hi ? (p.hi > q.hi ? 1 : -1) : p.lo != q.lo ? (p.lo > q.lo ? 1 : -1) : 0;
  return s1 > 0 ? cmp : -cmp;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
