// A point of Small_rational coordinates (the leaf cases' point type, see
// cases/case_number.h) and the exact predicates the case checks use on it:
// the same functions as for Rational_point (exact_triangle.h), with the
// same 128-bit fast path, read straight from the small numerators and
// denominators instead of from GMP limbs.
#ifndef NONOBTUSE_INTERNAL_GEOMETRY_SMALL_POINT_H
#define NONOBTUSE_INTERNAL_GEOMETRY_SMALL_POINT_H

#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/input/small_rational.h>
#include <nonobtuse/internal/geometry/integer_triangle.h>

#include <array>
#include <cstdint>
#include <numeric>
#include <string>

namespace nonobtuse {
namespace internal {

struct Small_point {
  Small_rational x, y;
  Small_point() = default;
  Small_point(Small_rational px, Small_rational py) : x(std::move(px)), y(std::move(py)) {}
  Small_point(const Rational_point& p) : x(p.x), y(p.y) {}  // NOLINT: implicit, exact
  friend bool operator==(const Small_point& a, const Small_point& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Small_point& a, const Small_point& b) { return !(a == b); }
};

inline Rational_point to_rational_point(const Small_point& p) { return {p.x.to_mpq(), p.y.to_mpq()}; }
inline const Rational_point& to_rational_point(const Rational_point& p) { return p; }

inline std::string to_string(const Small_point& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }

inline Small_rational cross(const Small_point& o, const Small_point& a, const Small_point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

inline Small_rational dot(const Small_point& o, const Small_point& a, const Small_point& b) {
  return (a.x - o.x) * (b.x - o.x) + (a.y - o.y) * (b.y - o.y);
}

/// out = n * f (0 < f < 2^61) if its magnitude is below integer_triangle_bound.
/// A product that overflows int64 is beyond the bound anyway.
inline bool scale_below_bound(std::int64_t n, std::int64_t f, std::int64_t& out) {
  std::int64_t v = 0;
  if (__builtin_mul_overflow(n, f, &v)) return false;
  if (v >= integer_triangle_bound || v <= -integer_triangle_bound) return false;
  out = v;
  return true;
}

/// The six coordinates as integers over their least common denominator, as
/// to_integer_triangle does for Rational_point (integer_triangle.h); false
/// when one is big or the common scale does not fit 61 bits. Frame
/// coordinates are mostly dyadic: when every denominator is a power of two,
/// the least common one is the largest and each scale is a shift (no
/// division).
inline bool to_integer_triangle(const Small_point& a, const Small_point& b, const Small_point& c,
                                Integer_triangle& out) {
  const std::array<const Small_rational*, 6> r{{&a.x, &a.y, &b.x, &b.y, &c.x, &c.y}};
  std::uint64_t all = 0, odd_part = 0;  // OR of the denominators; OR of d & (d - 1)
  for (const Small_rational* v : r) {
    if (!v->is_small()) return false;
    const std::uint64_t d = std::uint64_t(v->small_den());
    all |= d;
    odd_part |= d & (d - 1);
  }
  if (odd_part == 0) {  // powers of two: the largest, 2^e, is the common denominator
    const int e = 63 - __builtin_clzll(all);
    if (e >= 61) return false;
    for (std::size_t i = 0; i < 6; ++i) {
      const int shift = e - __builtin_ctzll(std::uint64_t(r[i]->small_den()));  // below 61
      if (!scale_below_bound(r[i]->small_num(), std::int64_t(1) << shift, out[i])) return false;
    }
    return true;
  }
  // Most triangles have one denominator besides 1 (a chord's, or a
  // construction's): that one is the lcm, found without a gcd or a division.
  std::uint64_t lcm = 1;
  for (const Small_rational* v : r) {
    const std::uint64_t d = std::uint64_t(v->small_den());
    if (d == 1 || d == lcm) continue;
    if (lcm % d != 0) {
      const unsigned __int128 l = (unsigned __int128)(lcm / std::gcd(lcm, d)) * d;
      if (l >= (unsigned __int128)integer_triangle_bound) return false;
      lcm = std::uint64_t(l);
    }
  }
  for (std::size_t i = 0; i < 6; ++i) {
    const std::uint64_t d = std::uint64_t(r[i]->small_den());
    const std::uint64_t f = d == 1 ? lcm : (d == lcm ? 1 : lcm / d);  // below 2^61
    if (!scale_below_bound(r[i]->small_num(), std::int64_t(f), out[i])) return false;
  }
  return true;
}

/// Orientation of (a, b, c): +1 counter-clockwise; exact.
inline int orientation(const Small_point& a, const Small_point& b, const Small_point& c) {
  Integer_triangle t;
  if (to_integer_triangle(a, b, c, t)) return orientation_of(t);
  return cross(a, b, c).sign();
}

/// Angle at o of triangle (o, a, b): -1 acute, 0 right, +1 obtuse; exact.
inline int angle_kind(const Small_point& o, const Small_point& a, const Small_point& b) {
  Integer_triangle t;
  if (to_integer_triangle(o, a, b, t)) return angle_at_first_of(t);
  return -dot(o, a, b).sign();
}

/// Hash for check_tiling's point table (found by argument-dependent lookup):
/// the representation is canonical, so equal values hash alike.
inline std::uint64_t tiling_hash(const Small_rational& r, std::uint64_t h, int) {
  if (!r.is_small()) {
    const mpq_srcptr q = r.big().get_mpq_t();
    for (const mpz_srcptr z : {mpq_numref(q), mpq_denref(q)}) {
      h = (h ^ std::uint64_t(std::int64_t(z->_mp_size))) * 0x100000001B3ULL;
      for (int i = 0, n = z->_mp_size < 0 ? -z->_mp_size : z->_mp_size; i < n; ++i)
        h = (h ^ std::uint64_t(z->_mp_d[i])) * 0x9E3779B97F4A7C15ULL;
    }
    return h;
  }
  h = (h ^ std::uint64_t(r.small_num())) * 0x9E3779B97F4A7C15ULL;
  return (h ^ std::uint64_t(r.small_den())) * 0x9E3779B97F4A7C15ULL;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
