// Section 5.1: interior quads. Beyond the corners only the side midpoints a
// balanced neighbour put there can be vertices; up to the square's symmetries
// there are six configurations (0, 1, 2 adjacent, 2 opposite, 3, 4 midpoints).
//
// Without midpoints: two right isosceles triangles across the diagonal c1c3.
// With midpoints: a fan from the centre a. A triangle (a, corner, midpoint)
// has its right angle at the midpoint (a lies on the perpendicular to the
// side there); a triangle (a, c_i, c_i+1) across a side without midpoint has
// its right angle at a and 45 degrees at the corners. Every point is a
// corner, midpoint or centre: dyadic, so interior quads stay on the integer
// grid and never need a rational construction.
#ifndef NONOBTUSE_INTERNAL_CASES_INTERIOR_H
#define NONOBTUSE_INTERNAL_CASES_INTERIOR_H

#include <nonobtuse/internal/cases/canonical_leaf.h>
#include <nonobtuse/internal/cases/case_registry.h>

#include <array>
#include <string>

namespace nonobtuse {
namespace internal {
namespace cases {

/// Border points counter-clockwise from c1: c1, m4, c4, m3, c3, m2, c2, m1 (present ones).
inline std::vector<Point> interior_border(const std::array<bool, 4>& m) {
  std::vector<Point> b{c1()};
  if (m[3]) b.push_back(m4());
  b.push_back(c4());
  if (m[2]) b.push_back(m3());
  b.push_back(c3());
  if (m[1]) b.push_back(m2());
  b.push_back(c2());
  if (m[0]) b.push_back(m1());
  return b;
}

/// Section 5.1, figure 4: the construction of the six interior configurations.
inline Case_triangles interior_triangles(const std::array<bool, 4>& midpoints) {
  Case_triangles t;
  if (!midpoints[0] && !midpoints[1] && !midpoints[2] && !midpoints[3]) {
    t.push_back({{c1(), c4(), c3()}, true});
    t.push_back({{c1(), c3(), c2()}, true});
    return t;
  }
  const std::vector<Point> b = interior_border(midpoints);
  for (std::size_t i = 0; i < b.size(); ++i) t.push_back({{center(), b[i], b[(i + 1) % b.size()]}, true});
  return t;
}

/// The number of midpoints present.
inline int midpoint_count(const std::array<bool, 4>& m) { return int(m[0]) + int(m[1]) + int(m[2]) + int(m[3]); }

/// Every case of section 5.1 (case_registry.h): the midpoint set up to the
/// square's symmetries, one construction (the fan) for all but interior-0.
inline const std::array<Case_entry<std::array<bool, 4>, std::array<bool, 4>>, 6>& interior_cases() {
  using M = std::array<bool, 4>;
  constexpr Text_reading figure_4_lost =
      no_text_construction("figure 4 is lost; the text says only that the triangles are trivially not obtuse");
  static const std::array<Case_entry<M, M>, 6> table{{
      {"interior-0", "right angles at c2, c4", "no midpoint", any_key,
       [](const M& m) { return midpoint_count(m) == 0; }, interior_triangles,
       [] { return M{{false, false, false, false}}; },
       figure_4_lost},
      {"interior-1", "Def. 8 (a on the perpendicular at the midpoint)", "one midpoint", any_key,
       [](const M& m) { return midpoint_count(m) == 1; }, interior_triangles,
       [] { return M{{true, false, false, false}}; },
       figure_4_lost},
      {"interior-2a", "Def. 8 (a on the perpendicular at each midpoint)", "two adjacent midpoints", any_key,
       [](const M& m) { return midpoint_count(m) == 2 && m[0] != m[2]; }, interior_triangles,
       [] { return M{{true, true, false, false}}; },
       figure_4_lost},
      {"interior-2o", "Def. 8 (a on the perpendicular at each midpoint)", "two opposite midpoints", any_key,
       [](const M& m) { return midpoint_count(m) == 2; }, interior_triangles,
       [] { return M{{true, false, true, false}}; },
       figure_4_lost},
      {"interior-3", "Def. 8 (a on the perpendicular at each midpoint)", "three midpoints", any_key,
       [](const M& m) { return midpoint_count(m) == 3; }, interior_triangles,
       [] { return M{{true, true, true, false}}; },
       figure_4_lost},
      {"interior-4", "Def. 8 (a on the perpendicular at each midpoint)", "four midpoints", any_key, nullptr,
       interior_triangles, [] { return M{{true, true, true, true}}; },
       figure_4_lost},
  }};
  return table;
}

/// Section 5.1: the interior case of the midpoint set (paper order m1..m4).
inline Case_result triangulate_interior(const std::array<bool, 4>& midpoints) {
  return triangulate_by_table(interior_cases(), any_key, midpoints, "interior");
}

/// Case name by the midpoint set (paper order m1..m4), counted up to symmetry.
inline std::string interior_case_name(const std::array<bool, 4>& m) {
  return select_case(interior_cases(), any_key, m, "interior").name;
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
