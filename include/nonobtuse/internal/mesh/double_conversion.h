// Rationals to doubles, with MPFR (round-to-nearest-even; GMP's mpq_get_d
// truncates): the nearest double, the double at or below, and whether the
// rational is exactly a double. One MPFR variable is reused for every call,
// so converting millions of coordinates allocates nothing per call. Mesh
// vertices in their fixed-width form (mesh_vertices.h) are rounded in
// integers instead (fraction_to_double), to the same doubles: no rational
// is built for them.
#ifndef NONOBTUSE_INTERNAL_MESH_DOUBLE_CONVERSION_H
#define NONOBTUSE_INTERNAL_MESH_DOUBLE_CONVERSION_H

#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/mesh/mesh_vertices.h>

#include <gmpxx.h>
#include <mpfr.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace nonobtuse {
namespace internal {

/// One coordinate: nearest double, the double at or below (`down`), exactness.
struct Double_coordinate {
  double nearest, down;
  bool exact;
};

class Double_converter {
 public:
  Double_converter() { mpfr_init2(f_, 53); }
  ~Double_converter() { mpfr_clear(f_); }
  Double_converter(const Double_converter&) = delete;
  Double_converter& operator=(const Double_converter&) = delete;

  Double_coordinate operator()(const Rational& r) {
    Double_coordinate c;
    if (dyadic_fast_path(r, c)) return c;
    c.exact = mpfr_set_q(f_, r.get_mpq_t(), MPFR_RNDN) == 0;
    c.nearest = mpfr_get_d(f_, MPFR_RNDN);
    if (c.exact) {
      c.down = c.nearest;
    } else {
      mpfr_set_q(f_, r.get_mpq_t(), MPFR_RNDD);
      c.down = mpfr_get_d(f_, MPFR_RNDD);
    }
    return c;
  }

 private:
  /// n / 2^k with |n| < 2^53 and a normal result: n converts exactly and
  /// the scaling by 2^-k is exact, so the double is the rational itself (the
  /// grid points of a mesh are of this kind). Anything else goes to MPFR.
  static bool dyadic_fast_path(const Rational& r, Double_coordinate& c) {
    const mpq_srcptr q = r.get_mpq_t();
    const mpz_srcptr num = mpq_numref(q), den = mpq_denref(q);
    if (std::abs(num->_mp_size) > 1 || den->_mp_size != 1) return false;
    const mp_limb_t d = den->_mp_d[0];
    if ((d & (d - 1)) != 0) return false;  // not a power of two
    const mp_limb_t m = num->_mp_size == 0 ? 0 : num->_mp_d[0];
    if (m >= (mp_limb_t(1) << 53)) return false;
    const int k = __builtin_ctzll(std::uint64_t(d));
    const double v = std::ldexp(num->_mp_size < 0 ? -double(m) : double(m), -k);
    if (m != 0 && !(std::abs(v) >= std::numeric_limits<double>::min())) return false;  // subnormal: not sure exact
    c.nearest = c.down = v;
    c.exact = true;
    return true;
  }
  mpfr_t f_;
};

/// 2^k for -1022 <= k <= 1023 (a normal double), from its bits: std::ldexp(1.0, k).
inline double double_power_of_two(int k) {
  const std::uint64_t b = std::uint64_t(k + 1023) << 52;
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

/// The Double_coordinate of (-1)^negative * m / d * 2^e (d > 0), correctly
/// rounded in integers: the quotient to at least 54 bits by 128 / 64-bit
/// division, the rest of it as a sticky remainder, round-to-nearest-even
/// as MPFR does. False when a result would not be a normal double (then
/// MPFR decides, as it does for GMP values).
inline bool fraction_to_double(bool negative, unsigned __int128 m, std::uint64_t d, long e, Double_coordinate& c) {
  using U128 = unsigned __int128;
  if (m == 0) {
    c.nearest = c.down = 0.0;
    c.exact = true;
    return true;
  }
  U128 q = d == 1 ? m : m / d, r = d == 1 ? 0 : m % d;
  long shift = 0;  // value = (q + r / d) * 2^(e - shift)
  while (q < (U128(1) << 54) && r != 0) {  // 64 more quotient bits; r < d < 2^64, so r * 2^64 fits
    const U128 t = r << 64;
    q = (q << 64) | U128(t / d);
    r = t % d;
    shift += 64;
  }
  auto bit_length = [](U128 x) {
    const std::uint64_t hi = std::uint64_t(x >> 64);
    return hi != 0 ? 128 - __builtin_clzll(hi) : 64 - __builtin_clzll(std::uint64_t(x));
  };
  const int length = bit_length(q);
  const int drop = length > 53 ? length - 53 : 0;
  const std::uint64_t floor_mantissa = std::uint64_t(q >> drop);  // |value| = (floor_mantissa + fraction) * 2^E
  const U128 rest = drop == 0 ? 0 : q & ((U128(1) << drop) - 1);
  const U128 half = drop == 0 ? 0 : U128(1) << (drop - 1);
  c.exact = rest == 0 && r == 0;
  const bool up = !c.exact && (rest > half || (rest == half && (r != 0 || (floor_mantissa & 1))));
  const long exponent = e - shift + drop;
  // Normal doubles only: floor_mantissa * 2^E at least 2^-1022, and its
  // successor (floor_mantissa + 1) * 2^E at most 2^1023.
  const long top = exponent + bit_length(floor_mantissa) - 1;
  if (top < -1022 || top + 1 > 1023) return false;
  auto make = [&](std::uint64_t mantissa) {  // mantissa * 2^exponent, exact (at most 2^53)
    // A product by a normal power of two is exact here (the result is a
    // normal double, checked above), and needs no libm call.
    const double v = exponent >= -1022 && exponent <= 1023 ? double(mantissa) * double_power_of_two(int(exponent))
                                                            : std::ldexp(double(mantissa), int(exponent));
    return negative ? -v : v;
  };
  c.nearest = make(floor_mantissa + (up ? 1 : 0));
  c.down = c.exact ? c.nearest : negative ? make(floor_mantissa + 1) : make(floor_mantissa);
  return true;
}

/// Per vertex: the nearest doubles, and whether both coordinates are exactly
/// those doubles (then double predicates decide the vertex's triangles exactly).
struct Vertex_doubles {
  std::vector<std::array<double, 2>> xy;
  std::vector<std::uint8_t> exact;
};

/// Coordinate k of vertex i in world units as s / d * 2^unit_exponent(),
/// when it has a fixed-width form, the frame's origin is integral in grid
/// units and o d + n fits: world = (o + n / d) 2^e = (o d + n) / d 2^e.
/// (The 128-bit origin: a root square far from the world origin, as
/// earcut_eberly6's at x = 128, side 32, has none in an int64.)
inline bool exact_world_fraction(const Mesh_vertices& v, std::size_t i, int k, Int128& s, std::uint64_t& d) {
  Int128 n, o, od;
  return v.integral_origin(k, o) && v.fixed_coordinate(i, k, n, d) &&
         (d == 1 ? (od = o, true) : !__builtin_mul_overflow(o, Int128(d), &od)) && !__builtin_add_overflow(od, n, &s);
}

/// The coordinates of grid vertex i when they are exactly normal doubles
/// (or zero): (o + g) 2^e with o + g of at most 53 significant bits, as
/// most vertices of a quadtree mesh are. Then each is the integer o + g
/// times a power of two, exact, without fraction_to_double's division and
/// rounding (which give the same doubles for them); false for the others.
inline bool exact_grid_vertex_coordinates(const Mesh_vertices& v, std::size_t i, std::array<Double_coordinate, 2>& c) {
  if (!v.is_grid(i)) return false;
  const Grid_point g = v.grid_point(i);
  const long e = v.unit_exponent();
  for (int k = 0; k < 2; ++k) {
    Int128 o, s;
    if (!v.integral_origin(k, o) || __builtin_add_overflow(o, Int128(k == 0 ? g.x : g.y), &s)) return false;
    Double_coordinate& x = c[std::size_t(k)];
    x.exact = true;
    if (s == 0) {
      x.nearest = x.down = 0.0;
      continue;
    }
    unsigned __int128 m = s < 0 ? -static_cast<unsigned __int128>(s) : static_cast<unsigned __int128>(s);
    const std::uint64_t lo = std::uint64_t(m);
    const int zeros = lo != 0 ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(std::uint64_t(m >> 64));
    m >>= zeros;
    if (m >= (static_cast<unsigned __int128>(1) << 53)) return false;
    const long low = e + zeros, top = low + 63 - __builtin_clzll(std::uint64_t(m));  // |value| = m 2^low < 2^(top + 1)
    // A normal product of a normal power of two: exact. (Below 2^1023, as
    // fraction_to_double asks: the same vertices answered here or there.)
    if (low < -1022 || top > 1022) return false;
    const double magnitude = double(std::uint64_t(m)) * double_power_of_two(int(low));
    x.nearest = x.down = s < 0 ? -magnitude : magnitude;
  }
  return true;
}

/// The two coordinates of vertex i: from its stored form in integers
/// (exact_grid_vertex_coordinates, else fraction_to_double) when it has a
/// fixed-width form and the frame's origin is integral in grid units, else
/// by MPFR on the rational.
inline std::array<Double_coordinate, 2> vertex_double_coordinates(const Mesh_vertices& v, std::size_t i,
                                                                   Double_converter& conv) {
  std::array<Double_coordinate, 2> c;
  if (exact_grid_vertex_coordinates(v, i, c)) return c;
  bool done = true;
  for (int k = 0; k < 2 && done; ++k) {
    Int128 s;
    std::uint64_t d;
    done = exact_world_fraction(v, i, k, s, d) &&
           fraction_to_double(s < 0, s < 0 ? -static_cast<unsigned __int128>(s) : static_cast<unsigned __int128>(s), d,
                              v.unit_exponent(), c[std::size_t(k)]);
  }
  if (!done) {
    const Rational_point p = v[i];
    c = {conv(p.x), conv(p.y)};
  }
  return c;
}

inline std::array<Double_coordinate, 2> vertex_double_coordinates(const std::vector<Rational_point>& v, std::size_t i,
                                                                   Double_converter& conv) {
  return {conv(v[i].x), conv(v[i].y)};
}

/// `Vertices`: std::vector<Rational_point> or Mesh_vertices.
template <class Vertices>
Vertex_doubles vertex_doubles(const Vertices& vertices) {
  Vertex_doubles d;
  d.xy.resize(vertices.size());
  d.exact.resize(vertices.size());
  Double_converter conv;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::array<Double_coordinate, 2> c = vertex_double_coordinates(vertices, i, conv);
    d.xy[i] = {c[0].nearest, c[1].nearest};
    d.exact[i] = c[0].exact && c[1].exact;
  }
  return d;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
