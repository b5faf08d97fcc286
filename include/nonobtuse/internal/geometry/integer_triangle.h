// Exact triangle classes in 128-bit integers, the fast path of every
// orientation and right/obtuse test on a triangle.
//
// Orientation and the angle classes are signs of cross and dot products of
// coordinate differences; both signs are unchanged when all six coordinates
// are multiplied by the same positive number. So a triangle whose
// coordinates, brought to one common denominator (rationals) or one common
// binary exponent (doubles), are integers of at most 61 bits is decided
// exactly in __int128: differences below 2^62, products below 2^124, a sum
// of two below 2^125. When the coordinates do not fit (large numerators,
// denominators without a small common multiple, doubles whose exponents are
// far apart), the caller falls back to its general exact arithmetic. Nothing
// is ever rounded: the fast path either applies exactly or not at all.
//
// Why it matters: most mesh triangles have a right angle, where a floating
// point filter always fails (the dot product is exactly zero) and CGAL's
// Epick falls back to GMP rationals; and the leaf cases check every triangle
// in GMP rationals whose values are small.
#ifndef NONOBTUSE_INTERNAL_GEOMETRY_INTEGER_TRIANGLE_H
#define NONOBTUSE_INTERNAL_GEOMETRY_INTEGER_TRIANGLE_H

#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/input/rational.h>

#include <gmpxx.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>

namespace nonobtuse {
namespace internal {

/// Six integer coordinates x0, y0, x1, y1, x2, y2, each of magnitude below 2^61.
using Integer_triangle = std::array<std::int64_t, 6>;

constexpr std::int64_t integer_triangle_bound = std::int64_t(1) << 61;

/// Orientation (+1 counter-clockwise) and the class of the angle at each
/// corner (-1 acute, 0 right, +1 obtuse), exact.
struct Integer_triangle_classes {
  int orientation = 0;
  std::array<int, 3> angle{};
};

// Each coordinate is below 2^61 in magnitude, so a difference of two is below
// 2^62 and fits int64: each product below is one 64 x 64 -> 128-bit multiply
// (not a 128 x 128 one), and a sum of two products is below 2^125.
inline int integer_triangle_sign(Int128 v) { return (v > 0) - (v < 0); }
inline Int128 integer_triangle_product(std::int64_t a, std::int64_t b) { return Int128(a) * Int128(b); }

inline Integer_triangle_classes classes_of(const Integer_triangle& t) {
  const auto mul = integer_triangle_product;
  const auto sgn = integer_triangle_sign;
  Integer_triangle_classes c;
  const std::int64_t ux = t[2] - t[0], uy = t[3] - t[1];  // p1 - p0
  const std::int64_t vx = t[4] - t[0], vy = t[5] - t[1];  // p2 - p0
  const std::int64_t wx = t[4] - t[2], wy = t[5] - t[3];  // p2 - p1
  c.orientation = sgn(mul(ux, vy) - mul(uy, vx));
  c.angle[0] = -sgn(mul(ux, vx) + mul(uy, vy));  // at p0: (p1 - p0) . (p2 - p0)
  c.angle[1] = sgn(mul(ux, wx) + mul(uy, wy));   // at p1: (p2 - p1) . (p0 - p1), negated twice
  c.angle[2] = -sgn(mul(vx, wx) + mul(vy, wy));  // at p2: (p0 - p2) . (p1 - p2)
  return c;
}

/// classes_of(t).orientation alone (one cross product).
inline int orientation_of(const Integer_triangle& t) {
  return integer_triangle_sign(integer_triangle_product(t[2] - t[0], t[5] - t[1]) -
                               integer_triangle_product(t[3] - t[1], t[4] - t[0]));
}

/// classes_of(t).angle[0] alone (one dot product).
inline int angle_at_first_of(const Integer_triangle& t) {
  return -integer_triangle_sign(integer_triangle_product(t[2] - t[0], t[4] - t[0]) +
                                integer_triangle_product(t[3] - t[1], t[5] - t[1]));
}

/// Rationals to integers over their least common denominator; false when a
/// numerator, the denominator or a scaled value does not fit.
inline bool to_integer_triangle(const std::array<const Rational*, 6>& r, Integer_triangle& out) {
  std::array<std::uint64_t, 6> den{};
  std::array<std::int64_t, 6> num{};
  std::uint64_t lcm = 1;
  for (std::size_t i = 0; i < 6; ++i) {
    const mpq_srcptr q = r[i]->get_mpq_t();
    if (!mpz_fits_slong_p(mpq_numref(q)) || !mpz_fits_ulong_p(mpq_denref(q))) return false;
    num[i] = mpz_get_si(mpq_numref(q));
    den[i] = mpz_get_ui(mpq_denref(q));
    if (den[i] != 1 && lcm % den[i] != 0) {
      const unsigned __int128 l = (unsigned __int128)(lcm / std::gcd(lcm, den[i])) * den[i];
      if (l >= (unsigned __int128)integer_triangle_bound) return false;
      lcm = std::uint64_t(l);
    }
  }
  for (std::size_t i = 0; i < 6; ++i) {
    const Int128 v = Int128(num[i]) * Int128(lcm / den[i]);
    if (v >= integer_triangle_bound || v <= -integer_triangle_bound) return false;
    out[i] = std::int64_t(v);
  }
  return true;
}

inline bool to_integer_triangle(const Rational_point& a, const Rational_point& b, const Rational_point& c,
                                Integer_triangle& out) {
  return to_integer_triangle({&a.x, &a.y, &b.x, &b.y, &c.x, &c.y}, out);
}

/// A finite, non-zero double as m 2^e with m odd, read from its bits (no
/// libm call): the significand with the implicit bit, or the subnormal
/// fraction, its trailing zeros moved into the exponent.
inline void odd_significand_and_exponent(double d, std::int64_t& m, int& e) {
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  const int field = int((b >> 52) & 0x7ff);
  std::int64_t mi = std::int64_t(b & ((std::uint64_t(1) << 52) - 1)) | (field != 0 ? std::int64_t(1) << 52 : 0);
  int ei = field != 0 ? field - 1075 : -1074;
  if (b >> 63) mi = -mi;
  const int tz = __builtin_ctzll(std::uint64_t(mi < 0 ? -mi : mi));
  m = mi >> tz;  // exact: the low tz bits are zero (an arithmetic shift keeps the sign)
  e = ei + tz;
}

/// Doubles (each exactly m * 2^e) to integers over 2^(smallest e); false
/// when the exponents are too far apart for 61 bits, or a value is not finite.
inline bool to_integer_triangle(const std::array<double, 6>& d, Integer_triangle& out) {
  std::array<std::int64_t, 6> m{};
  std::array<int, 6> e{};
  int emin = 1 << 20;
  for (std::size_t i = 0; i < 6; ++i) {
    if (d[i] == 0) continue;
    if (!std::isfinite(d[i])) return false;
    odd_significand_and_exponent(d[i], m[i], e[i]);
    if (e[i] < emin) emin = e[i];
  }
  for (std::size_t i = 0; i < 6; ++i) {
    if (m[i] == 0) {
      out[i] = 0;
      continue;
    }
    const int shift = e[i] - emin;
    const std::uint64_t mag = std::uint64_t(m[i] < 0 ? -m[i] : m[i]);
    const int bits = 64 - __builtin_clzll(mag);
    if (bits + shift > 60) return false;  // |value| < 2^60 < 2^61
    out[i] = m[i] * (std::int64_t(1) << shift);
  }
  return true;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
