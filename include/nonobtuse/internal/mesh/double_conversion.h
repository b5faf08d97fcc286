// Rationals to doubles, with MPFR (round-to-nearest-even; GMP's mpq_get_d
// truncates): the nearest double, the double at or below, and whether the
// rational is exactly a double. One MPFR variable is reused for every call,
// so converting millions of coordinates allocates nothing per call.
#ifndef NONOBTUSE_INTERNAL_MESH_DOUBLE_CONVERSION_H
#define NONOBTUSE_INTERNAL_MESH_DOUBLE_CONVERSION_H

#include <nonobtuse/internal/input/rational.h>

#include <gmpxx.h>
#include <mpfr.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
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

/// Per vertex: the nearest doubles, and whether both coordinates are exactly
/// those doubles (then double predicates decide the vertex's triangles exactly).
struct Vertex_doubles {
  std::vector<std::array<double, 2>> xy;
  std::vector<std::uint8_t> exact;
};

/// `Vertices`: std::vector<Rational_point> or Mesh_vertices.
template <class Vertices>
Vertex_doubles vertex_doubles(const Vertices& vertices) {
  Vertex_doubles d;
  d.xy.resize(vertices.size());
  d.exact.resize(vertices.size());
  Double_converter conv;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Rational_point p = vertices[i];
    const Double_coordinate cx = conv(p.x), cy = conv(p.y);
    d.xy[i] = {cx.nearest, cy.nearest};
    d.exact[i] = cx.exact && cy.exact;
  }
  return d;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
