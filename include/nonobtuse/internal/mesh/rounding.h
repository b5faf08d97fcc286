// What floating-point readers of the mesh see: coordinates rounded to the
// nearest double (MPFR, round-to-nearest-even; GMP's mpq_get_d truncates and
// would understate the damage), and whether triangles stay non-obtuse then.
// What the floating-point writers output is not this plain rounding but the
// optimised one of round_to_doubles.h (doubles_of), included here.
#ifndef NONOBTUSE_INTERNAL_MESH_ROUNDING_H
#define NONOBTUSE_INTERNAL_MESH_ROUNDING_H

#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/geometry/exact_triangle.h>
#include <nonobtuse/internal/mesh/round_to_doubles.h>

#include <gmpxx.h>
#include <mpfr.h>

namespace nonobtuse {
namespace internal {

inline double nearest_double(const Rational& r) {
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, r.get_mpq_t(), MPFR_RNDN);
  const double d = mpfr_get_d(f, MPFR_RNDN);
  mpfr_clear(f);
  return d;
}

inline bool is_double(const Rational& r) { return Rational(nearest_double(r)) == r; }

inline Rational_point rounded(const Rational_point& p) {
  return {Rational(nearest_double(p.x)), Rational(nearest_double(p.y))};
}

/// Is the triangle still counter-clockwise and non-obtuse with its vertices
/// rounded to doubles? (Decided exactly on the rounded, dyadic, values.)
inline bool survives_rounding(const Exact_triangle& t) {
  Exact_triangle r{{rounded(t.v[0]), rounded(t.v[1]), rounded(t.v[2])}};
  return check_triangle(r) == Triangle_verdict::ok;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
