// Section 5.2.3: Above Right intersections (paper figure 13, lost; rebuilt
// from the text and checked exhaustively in test/test_cases_BR_AR.cpp).
//
// Canonical position: the chord joins L = (0, y) on the left side and
// B = (x, 0) on the bottom side with 1 < y < 2 and 1 < x < 2 (either order of
// x and y). Writing e1 = L and e2 = B as the paper does:
//  * leaf.e1 == L, leaf.e2 == B: the domain is the big side (pentagon
//    e1 e2 c4 c3 c2, it contains the centre a since 1/x + 1/y > 1). Possible
//    midpoints m2, m3: AR-0 = {}, AR-1.1 = {m2}, AR-1.2 = {m3}, AR-2 =
//    {m2, m3}. (The text: AR-1.1 uses m2 c3; AR-1.2 is AR-1.1 reflected in
//    the diagonal y = x, which swaps m2 and m3.)
//  * leaf.e1 == B, leaf.e2 == L: the domain is the corner quadrilateral
//    L c1 B side, possible midpoints m1, m4: AR'-0 = {}, AR'-1.1 = {m1},
//    AR'-1.2 = {m4} (reflection of AR'-1.1), AR'-2 = {m1, m4}. The text does
//    not fix which of m1/m4 is "1.1"; we follow the paper's midpoint order
//    (m1 before m4), as for the big side (m2 before m3).
// The chord never passes through the centre in this family (that needs
// 1/x + 1/y = 1, i.e. y = x/(x - 1) >= 2).
#ifndef NONOBTUSE_INTERNAL_CASES_ADJACENT_ABOVE_RIGHT_H
#define NONOBTUSE_INTERNAL_CASES_ADJACENT_ABOVE_RIGHT_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/cases/adjacent_below_right.h>
#include <nonobtuse/internal/cases/canonical_leaf.h>
#include <nonobtuse/internal/cases/case_registry.h>
#include <nonobtuse/internal/cases/constructions.h>
#include <nonobtuse/internal/cases/square_symmetry.h>

#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {

// ---------------------------------------------------------------------------
// Big side (domain left of e1 = (0, y) -> e2 = (x, 0)), 1 < x, y < 2.

/// AR-0 (paper: "the above right constraints on the input edge mean point c3
/// must be in acute position to e1 e2"). Angle at c3: 2(2 - x) + 2(2 - y) > 0;
/// at e1: 2x - y(2 - y) > 2 - 1; at e2: 2y - x(2 - x) > 2 - 1.
inline Case_triangles triangulate_AR_0(const Point& e1, const Point& e2) {
  return {tri(e1, e2, c3()), tri(e2, c4(), c3(), true), tri(e1, c3(), c2(), true)};
}

/// AR-1.1, midpoint m2 (paper: "e2 must be in acute position relative to
/// m2 c3. Angles e2 e1 m2 and m2 e2 e1 must be acute ... if e1 m2 e2 is not
/// acute, then point b is added according to note 1"). Exact: the angle at m2
/// has dot(e1 - m2, e2 - m2) = 5 - x - 2y, obtuse iff x + 2y > 5; at e1 the dot
/// is x - 1 + (y - 1)^2 > 0, at e2 x(x - 1) + 2y > 0.
inline Case_triangles triangulate_AR_1_1(const Point& e1, const Point& e2) {
  Case_triangles t;
  note1(t, e1, e2, m2());
  t.push_back(tri(e2, c3(), m2()));
  t.push_back(tri(e2, c4(), c3(), true));
  t.push_back(tri(e1, m2(), c2(), true));
  return t;
}

/// AR-1.2, midpoint m3 (paper: "a vertical reflection followed by a
/// counter-clockwise rotation of pi/2 of case AR-1.1"): that composition is
/// the reflection in the diagonal y = x; it maps m3 to m2 and reverses the
/// chord. Note 1 applies when 2x + y > 5.
inline Case_triangles triangulate_AR_1_2(const Point& e1, const Point& e2) {
  const Square_symmetry s = Square_symmetry::diagonal_reflection();
  Case_triangles t = triangulate_AR_1_1(s(e2), s(e1));
  s.apply(t);  // s is its own inverse; apply() reverses the vertex order
  return t;
}

/// AR-2, midpoints m2, m3 (paper: "b and p ... the intersection of a line
/// coincident with e1 e2 and a perpendicular to e1 e2 passing through m2 and
/// m3 respectively ... The result is a quadrilateral (b, m2, m3, p)
/// containing two pi/2-angles ... If the quadrilateral is then divided ... so
/// as to split the obtuse angle, two acute triangles must result").
/// Exact facts: along e1 -> e2 the feet have parameters
/// (x - 1 + (y - 1)^2) / (x^2 + y^2) > 0 for b and
/// 1 - ((x - 1)^2 + y - 1) / (x^2 + y^2) < 1 for p, and p - b has parameter
/// (x + y) / (x^2 + y^2) > 0. The quadrilateral's angle at m2 is obtuse iff
/// y > x; then the diagonal m2 p splits it, and the angle at m2 of
/// (p, m3, m2) has dot 2 - h3 (y - x) / sqrt(x^2 + y^2) > 0 (h3 = dist(m3, chord)
/// < sqrt 2, (y - x) / sqrt(x^2 + y^2) < 1 / sqrt 2); symmetrically for y < x.
inline Case_triangles triangulate_AR_2(const Point& e1, const Point& e2) {
  const Point b = foot(m2(), e1, e2);
  const Point p = foot(m3(), e1, e2);
  Case_triangles t{tri(e1, b, m2(), true), tri(e1, m2(), c2(), true)};
  if (e1.y > e2.x) {  // angle at m2 of the quadrilateral is obtuse: split it
    t.push_back(tri(b, p, m2(), true));
    t.push_back(tri(p, m3(), m2()));
  } else {  // angle at m3 obtuse, or a rectangle (y == x)
    t.push_back(tri(b, p, m3(), true));
    t.push_back(tri(b, m3(), m2()));
  }
  t.push_back(tri(p, e2, m3(), true));
  t.push_back(tri(e2, c4(), m3(), true));
  t.push_back(tri(m2(), m3(), c3(), true));
  return t;
}

// ---------------------------------------------------------------------------
// Corner side (domain left of B -> L: L, m1?, c1, m4?, B).

/// AR'-0 (paper: "This case is trivial"): the corner triangle, right at c1.
inline Case_triangles triangulate_AR_prime_0(const Point& L, const Point& B) { return {corner_triangle_c1(L, B)}; }

/// AR'-1.1, midpoint m1 (paper: "Point b is placed according to note 1"):
/// (B, L, m1) is obtuse at m1 (dot(B - m1, L - m1) = -(y - 1) < 0), so b is
/// the foot of m1 on the chord; (B, m1, c1) is right at c1.
inline Case_triangles triangulate_AR_prime_1_1(const Point& L, const Point& B) {
  Case_triangles t;
  note1(t, B, L, m1());
  t.push_back(tri(B, m1(), c1(), true));
  return t;
}

/// AR'-1.2, midpoint m4 (paper: "a symmetric variant of AR'-1.1"): AR'-1.1
/// reflected in the diagonal y = x.
inline Case_triangles triangulate_AR_prime_1_2(const Point& L, const Point& B) {
  const Square_symmetry s = Square_symmetry::diagonal_reflection();
  Case_triangles t = triangulate_AR_prime_1_1(s(B), s(L));
  s.apply(t);
  return t;
}

/// AR'-2, midpoints m1, m4 (paper: "p is located as the intersection of the
/// vertical bisector and e1 e2 ... p must lie vertically between the
/// horizontal bisector and m4 - in other words, in acute position relative
/// to m1 c1. Point b is then positioned as per note 1"). p = (1, y(x - 1)/x)
/// with 0 < p.y < 1 (y < 2, (x - 1)/x < 1/2); (m4, B, p), (c1, m4, p) right at
/// m4; (p, L, m1) is obtuse at m1 (dot (p.y - 1)(y - 1) < 0): b = foot of m1.
inline Case_triangles triangulate_AR_prime_2(const Point& L, const Point& B) {
  const Point p = on_line_at_x(L, B, Rational(1));
  Case_triangles t{tri(m4(), B, p, true), tri(c1(), m4(), p, true), tri(m1(), c1(), p)};
  note1(t, p, L, m1());
  return t;
}

// ---------------------------------------------------------------------------
// Entry point.

/// Every case of section 5.2.3 (case_registry.h): key = the midpoint set,
/// other_side for the corner side; no parameter split.
inline const std::array<Case_entry<Adjacent_chord, One_edge_leaf>, 8>& AR_cases() {
  static const std::array<Case_entry<Adjacent_chord, One_edge_leaf>, 8> table{{
      {"AR-0", "Def. 8: c3 in acute position to e1 e2", "", 0, nullptr,
       [](const Adjacent_chord& f) { return triangulate_AR_0(f.L, f.B); },
       [] { return adjacent_example(3, 2, 5, 4, {{false, false, false, false}}); },
       text_is_library()},
      {"AR-1.1", "Def. 8, Note 1 (at m2 if x + 2y > 5)", "", key_m2, nullptr,
       [](const Adjacent_chord& f) { return triangulate_AR_1_1(f.L, f.B); },
       [] { return adjacent_example(15, 8, 7, 4, {{false, true, false, false}}); },
       text_variant("text AR-1.1 ", text_splits_where_not_acute)},
      {"AR-1.2", "AR-1.1 reflected in y = x (Note 1 if 2x + y > 5)", "", key_m3, nullptr,
       [](const Adjacent_chord& f) { return triangulate_AR_1_2(f.L, f.B); },
       [] { return adjacent_example(3, 2, 15, 8, {{false, false, true, false}}); },
       text_variant("text AR-1.2 ", "the text's AR-1.1 reflected in y = x: Note 1 where the angle e1 m3 e2 is \"not acute\" (2x + y >= 5), the library only where it is obtuse")},
      {"AR-2", "Note 1 (feet of m2, m3); the diagonal splits the obtuse angle", "", key_m2 | key_m3, nullptr,
       [](const Adjacent_chord& f) { return triangulate_AR_2(f.L, f.B); },
       [] { return adjacent_example(7, 4, 5, 4, {{false, true, true, false}}); },
       text_is_library("its \"two acute triangles\" are one right and one acute triangle; at y = x the quadrilateral is a rectangle, with no obtuse angle to split: the text names no diagonal there, the library takes b m3 (either diagonal gives two right triangles)")},
      {"AR'-0", "right angle at c1", "", other_side, nullptr,
       [](const Adjacent_chord& f) { return triangulate_AR_prime_0(f.L, f.B); },
       [] { return adjacent_example(3, 2, 3, 2, {{false, false, false, false}}, true); },
       text_is_library("\"trivial\": the corner triangle, the only triangulation")},
      {"AR'-1.1", "Note 1", "", other_side | key_m1, nullptr,
       [](const Adjacent_chord& f) { return triangulate_AR_prime_1_1(f.L, f.B); },
       [] { return adjacent_example(3, 2, 5, 4, {{true, false, false, false}}, true); },
       text_is_library()},
      {"AR'-1.2", "AR'-1.1 reflected in y = x", "", other_side | key_m4, nullptr,
       [](const Adjacent_chord& f) { return triangulate_AR_prime_1_2(f.L, f.B); },
       [] { return adjacent_example(3, 2, 5, 4, {{false, false, false, true}}, true); },
       text_is_library()},
      {"AR'-2", "Def. 8 (0 < p.y < 1), Note 1", "", other_side | key_m1 | key_m4, nullptr,
       [](const Adjacent_chord& f) { return triangulate_AR_prime_2(f.L, f.B); },
       [] { return adjacent_example(3, 2, 5, 4, {{true, false, false, true}}, true); },
       text_is_library()},
  }};
  return table;
}

/// Section 5.2.3 entry: a canonical above-right leaf, either chord direction.
/// Throws nonobtuse::Error("internal: ...") outside the contract
/// 1 < y < 2, 1 < x < 2 or with a midpoint flag outside the region.
inline Case_result triangulate_AR(const One_edge_leaf& leaf) {
  const bool big = leaf.e1.x == 0 && leaf.e2.y == 0;
  const bool corner = leaf.e1.y == 0 && leaf.e2.x == 0;
  const Point& L = big ? leaf.e1 : leaf.e2;
  const Point& B = big ? leaf.e2 : leaf.e1;
  const auto& m = leaf.midpoint;
  if ((!big && !corner) || !(1 < L.y && L.y < 2 && 1 < B.x && B.x < 2))
    throw Error("internal: not an above-right chord " + to_string(leaf.e1) + " -> " + to_string(leaf.e2));
  if (corner && (m[1] || m[2])) throw Error("internal: AR' leaf with a midpoint outside its region");
  if (big && (m[0] || m[3])) throw Error("internal: AR leaf with a midpoint outside its region");
  return triangulate_by_table(AR_cases(), midpoint_key(m) | (corner ? unsigned(other_side) : 0u), Adjacent_chord{L, B},
                              "above-right");
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
