// The exact number type of the leaf cases, chosen here and nowhere else.
//
// The case headers compute in the paper's [0,2]^2 frame with `Rational` and
// `Point`. In this namespace those names are Small_rational and Small_point
// (input/small_rational.h, geometry/small_point.h): exact rationals kept in two
// machine words while they fit, in GMP when they do not, so the values and
// every decision are those of mpq_class, without its two heap blocks per
// temporary. Defining NONOBTUSE_CASES_USE_MPQ for the WHOLE program (every
// translation unit: the case functions are inline and would otherwise differ
// between units) makes them GMP's mpq_class again: the reference the fast
// type is compared with (the meshes are byte-identical). The prover's
// symbolic copy of the case headers (cmake/symbolic_cases.cmake) gets its own
// version of this header.
#ifndef NONOBTUSE_INTERNAL_CASES_CASE_NUMBER_H
#define NONOBTUSE_INTERNAL_CASES_CASE_NUMBER_H

#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/input/small_rational.h>
#include <nonobtuse/internal/geometry/check_tiling.h>
#include <nonobtuse/internal/geometry/exact_triangle.h>
#include <nonobtuse/internal/geometry/small_point.h>

namespace nonobtuse {
namespace internal {
namespace cases {

#ifdef NONOBTUSE_CASES_USE_MPQ
using Rational = nonobtuse::Rational;
using Point = Rational_point;
using nonobtuse::ratio;
#else
using Rational = Small_rational;
using Point = Small_point;

/// n / d, canonicalised (nonobtuse::ratio in the cases' number type).
inline Rational ratio(long n, long d) { return Small_rational::fraction(n, d); }
#endif
using Exact_triangle = Basic_exact_triangle<Point>;
using Boundary_segment = Basic_boundary_segment<Point>;

/// A Small_rational as the cases' number type (exact).
#ifdef NONOBTUSE_CASES_USE_MPQ
inline Rational from_small(const Small_rational& v) { return v.to_mpq(); }
#else
inline Rational from_small(Small_rational v) { return v; }
#endif

/// The nearest double, for pictures only (never for a decision).
inline double to_double(const Rational& r) {
#ifdef NONOBTUSE_CASES_USE_MPQ
  return CGAL::to_double(r);
#else
  return CGAL::to_double(r.to_mpq());
#endif
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
