// What the case tests (test_cases_*.cpp, test_leaf_dispatch.cpp) share. The
// cases compute in their own exact number type (internal/cases/case_number.h);
// the tests use it too, inside namespace case_tests, where these names hide
// GMP's Rational that `using namespace nonobtuse` brings in.
#ifndef NONOBTUSE_TEST_SUPPORT_CASE_TESTS_H
#define NONOBTUSE_TEST_SUPPORT_CASE_TESTS_H

#include <nonobtuse/internal/cases/canonical_leaf.h>
#include <nonobtuse/internal/cases/leaf_dispatch.h>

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

/// The one-edge leaf of chord e1 -> e2 with the midpoints of `mask` (bit i:
/// m(i+1)) required where they lie on its region's border, as the
/// dispatcher restricts them.
inline nonobtuse::internal::cases::One_edge_leaf one_edge_leaf(const Point& e1, const Point& e2, int mask) {
  nonobtuse::internal::cases::One_edge_leaf leaf;
  leaf.e1 = e1;
  leaf.e2 = e2;
  for (int i = 0; i < 4; ++i) leaf.midpoint[std::size_t(i)] = (mask >> i) & 1;
  nonobtuse::internal::cases::restrict_midpoints(leaf);
  return leaf;
}

/// Every triangle a case flags right_by_construction really has a right angle.
inline bool right_flags_true(const nonobtuse::internal::cases::Case_result& r) {
  using nonobtuse::internal::Triangle_verdict;
  for (const auto& t : r.triangles) {
    if (!t.right_by_construction) continue;
    int rights = 0;
    if (nonobtuse::internal::check_triangle(t, &rights) != Triangle_verdict::ok || rights == 0) return false;
  }
  return true;
}

}  // namespace case_tests

#endif
