// The root square and the map between world coordinates and the integer grid.
//
// Root rule (deterministic, documented in doc/architecture.md): let the
// bounding box of all input vertices have extent E = max(width, height) and
// let j be the smallest integer with 2^j >= E. Take the corner
// (floor(xmin / 2^j) * 2^j, floor(ymin / 2^j) * 2^j). If the square of side
// 2^j at that corner contains the box, it is the root; otherwise the square
// of side 2^(j+1) at the same corner is (it always contains the box). The
// corner is dyadic and the side a power of two, so a dyadic input vertex is
// dyadic relative to the root, and its depth is the number of binary digits
// of (v - corner) / side.
//
// Grid coordinate of a world value v: (v - corner) / side * 2^grid_bits, an
// integer exactly when v sits on a quad corner of depth <= grid_bits.
#ifndef NONOBTUSE_INTERNAL_INPUT_GRID_FRAME_H
#define NONOBTUSE_INTERNAL_INPUT_GRID_FRAME_H

#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/input/rational.h>

#include <gmpxx.h>

#include <cassert>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

namespace nonobtuse {

namespace internal {

/// r * 2^e in place, for any integer e: a shift of the numerator or the
/// denominator (GMP cancels the common twos), no multiplication by 2^e.
inline void scale_by_power_of_two(Rational& r, long e) {
  if (e >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
}

/// 2^e as an exact rational, for any integer e.
inline Rational power_of_two(long e) {
  Rational r(1);
  scale_by_power_of_two(r, e);
  return r;
}

/// floor(r) as an exact rational.
inline Rational floor_rational(const Rational& r) {
  mpz_t q;
  mpz_init(q);
  mpz_fdiv_q(q, mpq_numref(r.get_mpq_t()), mpq_denref(r.get_mpq_t()));
  Rational out;
  mpq_set_z(out.get_mpq_t(), q);
  mpz_clear(q);
  return out;
}

/// Smallest j with 2^j >= r, for r > 0.
inline long ceil_log2(const Rational& r) {
  assert(r > 0);
  // Start from the bit lengths, then correct by at most a couple of steps.
  long j = long(mpz_sizeinbase(mpq_numref(r.get_mpq_t()), 2)) - long(mpz_sizeinbase(mpq_denref(r.get_mpq_t()), 2));
  while (power_of_two(j) < r) ++j;
  while (power_of_two(j - 1) >= r) --j;
  return j;
}

/// If the denominator of r is 2^m, returns m; otherwise (not dyadic) -1.
inline long dyadic_exponent(const Rational& r) {
  const mpz_srcptr den = mpq_denref(r.get_mpq_t());
  const mp_bitcnt_t low = mpz_scan1(den, 0);
  return mpz_sizeinbase(den, 2) == low + 1 ? long(low) : -1;
}

/// Converts an exact integer rational (denominator 1) in [0, 2^grid_bits] to int64.
inline std::int64_t to_int64(const Rational& r) {
  assert(mpz_cmp_ui(mpq_denref(r.get_mpq_t()), 1) == 0);
  const mpz_srcptr n = mpq_numref(r.get_mpq_t());
  assert(mpz_sizeinbase(n, 2) <= 63);
  // mpz_get_si is exact for |n| < 2^63 on LP64 platforms.
  static_assert(sizeof(long) == 8, "nonobtuse needs a 64-bit long");
  return std::int64_t(mpz_get_si(n));
}

}  // namespace internal

/// The root square of the quadtree, and the exact world <-> grid maps.
class Grid_frame {
 public:
  Grid_frame() = default;
  Grid_frame(Rational x0, Rational y0, long side_exponent)
      : x0_(std::move(x0)), y0_(std::move(y0)), side_exponent_(side_exponent) {}

  /// The deterministic root rule of the header comment. `points` must span a box of positive extent.
  static Grid_frame containing(const std::vector<Rational_point>& points) {
    assert(!points.empty());
    Rational xmin = points[0].x, xmax = xmin, ymin = points[0].y, ymax = ymin;
    for (const auto& p : points) {
      if (p.x < xmin) xmin = p.x;
      if (p.x > xmax) xmax = p.x;
      if (p.y < ymin) ymin = p.y;
      if (p.y > ymax) ymax = p.y;
    }
    Rational extent = (xmax - xmin > ymax - ymin) ? xmax - xmin : ymax - ymin;
    if (extent == 0) extent = 1;  // degenerate input; validation reports it
    const long j = internal::ceil_log2(extent);
    const Rational s = internal::power_of_two(j);
    const Rational cx = internal::floor_rational(xmin / s) * s;
    const Rational cy = internal::floor_rational(ymin / s) * s;
    const bool fits = cx + s >= xmax && cy + s >= ymax;
    return Grid_frame(cx, cy, fits ? j : j + 1);
  }

  const Rational& x0() const { return x0_; }
  const Rational& y0() const { return y0_; }
  /// side = 2^side_exponent().
  long side_exponent() const { return side_exponent_; }
  Rational side() const { return internal::power_of_two(side_exponent_); }

  /// Position of v relative to the root, in units of the side: (v - x0) / side.
  Rational relative_x(const Rational& v) const { return relative_coordinate(v, x0_); }
  Rational relative_y(const Rational& v) const { return relative_coordinate(v, y0_); }

  /// Depth at which v lies on a quad corner (0 = root corner), or -1 if v is
  /// not dyadic relative to the root.
  static long depth_of(const Rational& relative) { return internal::dyadic_exponent(relative); }

  /// Exact grid coordinate of a relative value whose depth is <= grid_bits.
  static std::int64_t grid_of_relative(const Rational& relative) {
    return internal::to_int64(relative * internal::power_of_two(grid_bits));
  }

  /// Round a relative value to the 2^-bits grid: floor(relative * 2^bits + 1/2)
  /// (ties go up, i.e. towards +infinity), returned in grid units.
  static std::int64_t snap_relative(const Rational& relative, int bits) {
    // floor(p/q + 1/2) = floor((2p + q) / 2q) with p/q = relative * 2^bits, in integers.
    Rational twice = relative;
    internal::scale_by_power_of_two(twice, bits + 1);
    internal::Mpz n, d;
    mpz_add(n.v, mpq_numref(twice.get_mpq_t()), mpq_denref(twice.get_mpq_t()));
    mpz_mul_2exp(d.v, mpq_denref(twice.get_mpq_t()), 1);
    mpz_fdiv_q(n.v, n.v, d.v);
    mpz_mul_2exp(n.v, n.v, static_cast<mp_bitcnt_t>(grid_bits - bits));
    assert(mpz_sgn(n.v) >= 0 && mpz_sizeinbase(n.v, 2) <= 63);
    return std::int64_t(mpz_get_si(n.v));
  }

  /// World coordinates of a grid point, exact.
  Rational world_x(std::int64_t gx) const { return world_coordinate(gx, x0_); }
  Rational world_y(std::int64_t gy) const { return world_coordinate(gy, y0_); }
  Rational_point world(Grid_point g) const { return {world_x(g.x), world_y(g.y)}; }
  /// World coordinates of a rational grid-unit value.
  Rational world_x(const Rational& gx) const { return x0_ + gx * internal::power_of_two(side_exponent_ - grid_bits); }
  Rational world_y(const Rational& gy) const { return y0_ + gy * internal::power_of_two(side_exponent_ - grid_bits); }

 private:
  Rational relative_coordinate(const Rational& v, const Rational& corner) const {
    Rational r = v - corner;
    internal::scale_by_power_of_two(r, -side_exponent_);
    return r;
  }
  Rational world_coordinate(std::int64_t g, const Rational& corner) const {
    static_assert(sizeof(long) == 8, "nonobtuse needs a 64-bit long");
    Rational w(static_cast<long>(g));
    internal::scale_by_power_of_two(w, side_exponent_ - grid_bits);
    w += corner;
    return w;
  }

  Rational x0_ = 0, y0_ = 0;
  long side_exponent_ = 0;
};

}  // namespace nonobtuse

#endif
