// What the case tests (test_cases_*.cpp, test_leaf_dispatch.cpp) share. The
// cases compute in their own exact number type (internal/cases/case_number.h);
// the tests use it too, inside namespace case_tests, where these names hide
// GMP's Rational that `using namespace nonobtuse` brings in.
#ifndef NONOBTUSE_TEST_SUPPORT_CASE_TESTS_H
#define NONOBTUSE_TEST_SUPPORT_CASE_TESTS_H

#include <nonobtuse/internal/cases/canonical_leaf.h>

namespace case_tests {
using nonobtuse::internal::cases::Boundary_segment;
using nonobtuse::internal::cases::Exact_triangle;
using nonobtuse::internal::cases::Point;
using nonobtuse::internal::cases::Rational;
using nonobtuse::internal::cases::ratio;

/// The point of the 2x2 frame's border at counter-clockwise parameter t in
/// [0, 8): bottom [0, 2), right [2, 4), top [4, 6), left [6, 8).
inline Point border_point(const Rational& t) {
  using nonobtuse::internal::cases::pt;
  if (t < 2) return pt(t, Rational(0));
  if (t < 4) return pt(Rational(2), t - 2);
  if (t < 6) return pt(2 - (t - 4), Rational(2));
  return pt(Rational(0), 2 - (t - 6));
}

}  // namespace case_tests

#endif
