// Section 5.2.2: Below Right intersections (paper figure 11, lost; rebuilt
// from the text and checked exhaustively in test/test_cases_BR_AR.cpp).
//
// Canonical position: the chord joins L = (0, y) on the left side and
// B = (x, 0) on the bottom side, with 0 < y <= 1 < x < 2 (entry at m1 counts
// as below). Writing e1 = L and e2 = B as the paper does:
//  * leaf.e1 == L, leaf.e2 == B: the domain is the big side (pentagon
//    e1 e2 c4 c3 c2), cases BR-*. Midpoints that can be present: m1 (only if
//    y < 1), m2, m3. The index k.j of BR-k.j is k = number of midpoints and j
//    = the rank of the midpoint set in lexicographic order of the paper's
//    midpoint numbers: 1.1 = {m1}, 1.2 = {m2}, 1.3 = {m3}, 2.1 = {m1,m2},
//    2.2 = {m1,m3}, 2.3 = {m2,m3}, 3 = {m1,m2,m3}. (Derived from the text:
//    BR-1.1 measures |m1 b|, BR-1.2 uses m2 c3, BR-1.3 uses e2 m3 and e1 c2,
//    BR-2.1 uses m1 m2 and m2 c3, BR-2.3 uses e2 m3 and e1 c2, BR-2.2 "is a
//    trivial modification of BR-1.3".)
//  * leaf.e1 == B, leaf.e2 == L: the domain is the corner triangle L c1 B,
//    cases BR'-0 (no midpoint) and BR'-1 (m4).
//
// Every point is an exact rational; all thresholds are exact polynomial sign
// tests (derivations in doc/cases_BR_AR.md). The exact constructions (tri,
// foot, note1, on_line_at_x) are in constructions.h.
#ifndef NONOBTUSE_INTERNAL_CASES_ADJACENT_BELOW_RIGHT_H
#define NONOBTUSE_INTERNAL_CASES_ADJACENT_BELOW_RIGHT_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/cases/canonical_leaf.h>
#include <nonobtuse/internal/cases/case_registry.h>
#include <nonobtuse/internal/cases/constructions.h>

#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {
// The harness (test/test_cases_BR_AR.cpp) names these shared constructions
// through the family's namespace.
namespace br_ar {
using cases::foot;
using cases::on_line_at_x;
}  // namespace br_ar

// ---------------------------------------------------------------------------
// Big side (domain left of e1 = (0, y) -> e2 = (x, 0)), 0 < y <= 1 < x < 2.

/// Exact BR-0 split. Angle c3 e2 e1 is non-obtuse iff
/// dot(c3 - e2, e1 - e2) = 2y - x(2 - x) >= 0.
inline bool BR_0_angle_c3_e2_e1_not_obtuse(const Rational& y, const Rational& x) { return 2 * y >= x * (2 - x); }

/// BR-0a (paper: "If angle c3 e2 e1 is acute ... e1 must lie outside
/// Disk(e2, c3), and so is in acute position to e2 c3"). Used when the angle
/// is NOT OBTUSE (a right angle at e2 is allowed; with it the text's BR-0b
/// would put b on e1 and emit zero-area triangles). Angle at c3:
/// 2(2 - x) + 2(2 - y) > 0; at e1: 2x - y(2 - y) > 0.
inline Case_triangles triangulate_BR_0a(const Point& e1, const Point& e2) {
  return {tri(e1, e2, c3()), tri(e2, c4(), c3(), true), tri(e1, c3(), c2(), true)};
}

/// BR-0b (paper: "b is located as the intersection of a perpendicular to
/// c3 e2 extended from e2 and a horizontal extended from e1 ... b will be in
/// acute position to c2 c3. Point p is then located as per note 1.")
/// b = (x - 2y / (2 - x), y); b.x > 0 exactly when the angle c3 e2 e1 is
/// obtuse, and y < x(2 - x) / 2 <= 1/2 keeps b below the horizontal bisector.
/// The angle e1 b e2 is always obtuse (dot = -b.x * 2y / (2 - x) < 0), so p is
/// the foot of b on the chord.
inline Case_triangles triangulate_BR_0b(const Point& e1, const Point& e2) {
  const Rational& y = e1.y;
  const Rational& x = e2.x;
  const Point b{x - 2 * y / (2 - x), y};
  Case_triangles t;
  note1(t, e1, e2, b);
  t.push_back(tri(e2, c4(), c3(), true));
  t.push_back(tri(e2, c3(), b, true));  // right at e2 by construction
  t.push_back(tri(b, c3(), c2()));
  t.push_back(tri(e1, b, c2(), true));  // right at e1 (b on e1's horizontal)
  return t;
}

/// BR-1.1, midpoint m1 (paper: "b is located as the intersection of a
/// perpendicular to e1 e2 extended out from e1 and the horizontal bisector
/// ... By lemma 1, |m1 b| <= 1/(4x) ... <= 1/4"; Lemma 1 in the rectangle
/// between e1's level and y = 1). b = ((1 - y) y / x, 1). Triangle
/// (e2, b, c3): angle at b has dot (x - b.x)(2 - b.x) - 1 >= (3/4)(7/4) - 1 > 0.
inline Case_triangles triangulate_BR_1_1(const Point& e1, const Point& e2) {
  const Rational& y = e1.y;
  const Rational& x = e2.x;
  const Point b{(1 - y) * y / x, Rational(1)};
  return {tri(e1, e2, b, true), tri(e2, c3(), b),         tri(e2, c4(), c3(), true),
          tri(b, c3(), c2()),   tri(m1(), b, c2(), true), tri(e1, b, m1(), true)};
}

/// BR-1.2, midpoint m2 (paper: "e2 is certainly in acute position to m2 c3,
/// and by the constraints ... e1 is in acute position to m2 e2"). The angle at
/// m2 of (e1, e2, m2) has dot 5 - x - 2y > 1, at e1 x - 1 + (1 - y)^2 > 0,
/// at e2 x(x - 1) + 2y > 0.
inline Case_triangles triangulate_BR_1_2(const Point& e1, const Point& e2) {
  return {tri(e1, e2, m2()), tri(e2, c3(), m2()), tri(e2, c4(), c3(), true), tri(e1, m2(), c2(), true)};
}

/// BR-1.3, midpoint m3 (paper: "b is located as the intersection of a
/// vertical extended up from e2, and the horizontal bisector ... b must be in
/// acute position relative to e1 c2 ... and c2 c3. e1 ... is in acute position
/// to e2 b"). b = (x, 1). (e1, e2, b) is right at b when y = 1.
inline Case_triangles triangulate_BR_1_3(const Point& e1, const Point& e2) {
  const Point b{e2.x, Rational(1)};
  return {tri(e1, e2, b),           tri(e2, c4(), m3(), true), tri(e2, m3(), b, true),
          tri(b, m3(), c3(), true), tri(b, c3(), c2()),        tri(e1, b, c2())};
}

/// Exact BR-2.1 split: b = (x, y) is on or outside Disk(c3, c4) iff
/// dot(c4 - b, c3 - b) = (2 - x)^2 - y(2 - y) >= 0.
inline bool BR_2_1_b_outside_disk_c3_c4(const Rational& y, const Rational& x) {
  return (2 - x) * (2 - x) >= y * (2 - y);
}

/// BR-2.1a, midpoints m1, m2 (paper: "b ... the intersection of a vertical
/// extended from e2 and a horizontal extended from e1. If b lies outside
/// Disk(c3, c4) ... b is in acute position relative to c3 c4 ... to m2 c3 ...
/// to m1 m2"). b = (x, y); on the circle the angle at b is right.
inline Case_triangles triangulate_BR_2_1a(const Point& e1, const Point& e2) {
  const Point b{e2.x, e1.y};
  return {tri(e1, e2, b, true), tri(e2, c4(), b, true),      tri(b, c4(), c3()),    tri(b, c3(), m2()),
          tri(b, m2(), m1()),   tri(m1(), m2(), c2(), true), tri(e1, b, m1(), true)};
}

/// Height of b in BR-2.1b: the paper puts b on the circle of Disk(c3, c4)
/// above e2, at h = 1 - sqrt(1 - (2 - x)^2), irrational in general. We take
/// yb = d/2, d = (2 - x)^2, a rational function of x (so the prover follows
/// it symbolically, doc/proofs.md): d/2 <= h because sqrt(1 - d) <= 1 - d/2,
/// i.e. yb(2 - yb) = d - d^2/4 <= d. Then b = (x, yb) is on or outside
/// Disk(c3, c4) (dot(c4 - b, c3 - b) = d^2/4 > 0), and yb < y since BR-2.1b
/// has y(2 - y) > d: 2y - d > y^2 > 0.
inline Rational BR_2_1b_height(const Rational& x) {
  const Rational d = (2 - x) * (2 - x);
  return d / 2;
}

/// BR-2.1b, midpoints m1, m2, b inside Disk(c3, c4) (paper: "Let b lie on the
/// intersection of a vertical up from e2 and the perimeter of Disk(c3, c4),
/// and position p as the intersection of a perpendicular to b e1 extended
/// from e1 and the horizontal bisector ... by lemma 1 w is maximized by
/// placing e1 precisely midway ... once we locate point q as per note 1 the
/// remaining triangles are all right-angled"). Rational b (see
/// BR_2_1b_height); p = (w, 1), w = (1 - y)(y - yb) / x <= (1 - yb)^2 / (4x)
/// < 1/4 by Lemma 1. The angle at p of (b, m2, p) has dot
/// (x - w)(1 - w) - (1 - yb) >= (x - 1/4)(3/4) - 1 + (2 - x)^2 / 2 >= 1/32
/// (minimum at x = 5/4), so it is acute: this replaces the paper's
/// "perpendicular to m2 p meets y = 0 at r" argument.
inline Case_triangles triangulate_BR_2_1b(const Point& e1, const Point& e2) {
  const Rational& y = e1.y;
  const Rational& x = e2.x;
  const Point b{x, BR_2_1b_height(x)};
  const Point p{(1 - y) * (y - b.y) / x, Rational(1)};
  Case_triangles t;
  note1(t, e1, e2, b);  // angle e1 b e2 obtuse: b is below e1's level
  t.push_back(tri(e2, c4(), b, true));
  t.push_back(tri(b, c4(), c3()));
  t.push_back(tri(b, c3(), m2()));
  t.push_back(tri(b, m2(), p));
  t.push_back(tri(e1, b, p, true));
  t.push_back(tri(e1, p, m1(), true));
  t.push_back(tri(m1(), p, c2(), true));
  t.push_back(tri(p, m2(), c2()));
  return t;
}

/// BR-2.2, midpoints m1, m3 (paper: "a trivial modification of BR-1.3"):
/// BR-1.3 with (e1, b, c2) split at m1 into two triangles right at m1.
inline Case_triangles triangulate_BR_2_2(const Point& e1, const Point& e2) {
  const Point b{e2.x, Rational(1)};
  return {tri(e1, e2, b),     tri(e2, c4(), m3(), true), tri(e2, m3(), b, true),  tri(b, m3(), c3(), true),
          tri(b, c3(), c2()), tri(e1, b, m1(), true),    tri(m1(), b, c2(), true)};
}

/// Fan from the centre a over e2 m3 c3 m2 c2 (BR-2.3 and BR-3), with the
/// chord triangle (e1, e2, a) split by note 1 when the angle e1 a e2 is
/// obtuse: dot(e1 - a, e2 - a) = 2 - x - y < 0.
inline void BR_centre_fan(std::vector<Exact_triangle>& out, const Point& e1, const Point& e2) {
  note1(out, e1, e2, center());
  out.push_back(tri(e2, m3(), center()));
  out.push_back(tri(e2, c4(), m3(), true));
  out.push_back(tri(center(), m3(), c3(), true));
  out.push_back(tri(center(), c3(), m2(), true));
  out.push_back(tri(center(), m2(), c2(), true));
}

/// BR-2.3, midpoints m2, m3 (paper: "a, being the center of the quad, is
/// trivially in acute position to e2 m3 and e1 c2. Angle a e2 e1 cannot be
/// obtuse ... e2 e1 a cannot be obtuse ... e1 a e2 may or may not be
/// obtuse - if it is, then a point b is introduced as per note 1").
inline Case_triangles triangulate_BR_2_3(const Point& e1, const Point& e2) {
  Case_triangles t;
  BR_centre_fan(t, e1, e2);
  t.push_back(tri(e1, center(), c2()));
  return t;
}

/// BR-3, midpoints m1, m2, m3 (paper: "virtually identical to BR-2.3"):
/// the triangle (e1, a, c2) split at m1 into two triangles right at m1.
inline Case_triangles triangulate_BR_3(const Point& e1, const Point& e2) {
  Case_triangles t;
  BR_centre_fan(t, e1, e2);
  t.push_back(tri(e1, center(), m1(), true));
  t.push_back(tri(m1(), center(), c2(), true));
  return t;
}

// ---------------------------------------------------------------------------
// Corner side (domain left of B -> L: the triangle L c1 B).

/// BR'-0 (paper: "This case is trivial"): the corner triangle, right at c1.
inline Case_triangles triangulate_BR_prime_0(const Point& L, const Point& B) { return {corner_triangle_c1(L, B)}; }

/// BR'-1, midpoint m4 (paper: "This case is trivial"). The edge L m4 would
/// leave (L, m4, B) obtuse at m4, so m4 needs a point on the chord: q, where
/// the vertical bisector meets the chord, q = (1, y (x - 1) / x). (m4, B, q)
/// and (c1, m4, q) are right at m4; (c1, q, L) has at q the dot
/// 1 - q.y (y - q.y) >= 1 - y^2 / 4 > 0 (q.y (y - q.y) <= y^2 / 4: Lemma 1's
/// parabola), at L the dot y / x > 0, at c1 an angle inside the quadrant.
inline Case_triangles triangulate_BR_prime_1(const Point& L, const Point& B) {
  const Point q = on_line_at_x(L, B, Rational(1));
  return {tri(m4(), B, q, true), tri(c1(), m4(), q, true), tri(c1(), q, L)};
}

// ---------------------------------------------------------------------------
// Entry point.

/// Every case of section 5.2.2 (case_registry.h): key = the midpoint set,
/// other_side for the corner side.
inline const std::array<Case_entry<Adjacent_chord, One_edge_leaf>, 12>& BR_cases() {
  static const std::array<Case_entry<Adjacent_chord, One_edge_leaf>, 12> table{{
      {"BR-0a", "Def. 8: e1 outside Disk(e2, c3)", "angle c3 e2 e1 not obtuse: 2y >= x(2 - x)", 0,
       [](const Adjacent_chord& f) { return BR_0_angle_c3_e2_e1_not_obtuse(f.L.y, f.B.x); },
       [](const Adjacent_chord& f) { return triangulate_BR_0a(f.L, f.B); },
       [] { return adjacent_example(3, 4, 3, 2, {{false, false, false, false}}); },
       text_variant("text BR-0 ", "the text uses BR-0a only where the angle c3 e2 e1 is \"acute\"")},
      {"BR-0b", "Def. 8 (b below the horizontal bisector), Note 1", "otherwise", 0,
       nullptr,
       [](const Adjacent_chord& f) { return triangulate_BR_0b(f.L, f.B); },
       [] { return adjacent_example(1, 4, 3, 2, {{false, false, false, false}}); },
       text_variant("text BR-0 ")},
      {"BR-1.1", "Lemma 1: b.x <= 1/(4x) < 1/4", "", key_m1,
       nullptr,
       [](const Adjacent_chord& f) { return triangulate_BR_1_1(f.L, f.B); },
       [] { return adjacent_example(1, 2, 3, 2, {{true, false, false, false}}); },
       text_is_library()},
      {"BR-1.2", "Def. 8; the angle at m2 has dot 5 - x - 2y > 1", "", key_m2,
       nullptr,
       [](const Adjacent_chord& f) { return triangulate_BR_1_2(f.L, f.B); },
       [] { return adjacent_example(1, 2, 3, 2, {{false, true, false, false}}); },
       text_is_library()},
      {"BR-1.3", "Def. 8 (b on the horizontal bisector, right of the centre)", "", key_m3,
       nullptr,
       [](const Adjacent_chord& f) { return triangulate_BR_1_3(f.L, f.B); },
       [] { return adjacent_example(1, 2, 3, 2, {{false, false, true, false}}); },
       text_is_library()},
      {"BR-2.1a", "Def. 8: b on or outside Disk(c3, c4)", "b = (x, y) on or outside Disk(c3, c4)", key_m1 | key_m2,
       [](const Adjacent_chord& f) { return BR_2_1_b_outside_disk_c3_c4(f.L.y, f.B.x); },
       [](const Adjacent_chord& f) { return triangulate_BR_2_1a(f.L, f.B); },
       [] { return adjacent_example(1, 4, 5, 4, {{true, true, false, false}}); },
       text_is_library("the text assigns no case to b on the circle (\"outside\" / \"within\"); the library takes BR-2.1a there (right angle at b). The text's own BR-2.1b there degenerates to it: its b (on the circle above e2) is (x, y), its p = m1 (w = 0)")},
      {"BR-2.1b", "Lemma 1, Def. 8, Note 1 (proved on a polar chart)", "otherwise", key_m1 | key_m2,
       nullptr,
       [](const Adjacent_chord& f) { return triangulate_BR_2_1b(f.L, f.B); },
       [] { return adjacent_example(3, 4, 3, 2, {{true, true, false, false}}); },
       text_irrational("the text puts b on the circle (irrational), checked exactly in Q(sqrt k) for 8 rational x (test); the library takes the rational b = (x, (2 - x)^2/2) below it, same triangles, proved on a polar chart. The text's distance sqrt(7)/2 is wrong (sqrt(3/4 + 3 sqrt(3)/7) ~ 1.2216), its conclusion (> 1) holds. The variant gives e1 on the circle, which the text assigns to no case, to BR-2.1b", "text BR-2.1 ")},
      {"BR-2.2", "as BR-1.3", "", key_m1 | key_m3,
       nullptr,
       [](const Adjacent_chord& f) { return triangulate_BR_2_2(f.L, f.B); },
       [] { return adjacent_example(1, 2, 3, 2, {{true, false, true, false}}); },
       text_is_library()},
      {"BR-2.3", "Def. 8, Note 1 (at a if x + y > 2)", "", key_m2 | key_m3,
       nullptr,
       [](const Adjacent_chord& f) { return triangulate_BR_2_3(f.L, f.B); },
       [] { return adjacent_example(3, 4, 7, 4, {{false, true, true, false}}); },
       text_is_library("its reason for the angle e2 e1 a (\"both at least pi/2\") is wrong, both are at most pi/2; the angle is acute anyway (dot x - y(1 - y) > 0)")},
      {"BR-3", "as BR-2.3", "", key_m1 | key_m2 | key_m3,
       nullptr,
       [](const Adjacent_chord& f) { return triangulate_BR_3(f.L, f.B); },
       [] { return adjacent_example(3, 4, 7, 4, {{true, true, true, false}}); },
       text_is_library()},
      {"BR'-0", "right angle at c1", "", other_side,
       nullptr,
       [](const Adjacent_chord& f) { return triangulate_BR_prime_0(f.L, f.B); },
       [] { return adjacent_example(1, 2, 3, 2, {{false, false, false, false}}, true); },
       text_is_library("\"trivial\": the corner triangle, the only triangulation")},
      {"BR'-1", "Lemma 1's parabola: q.y (y - q.y) <= y^2/4", "", other_side | key_m4,
       nullptr,
       [](const Adjacent_chord& f) { return triangulate_BR_prime_1(f.L, f.B); },
       [] { return adjacent_example(1, 2, 3, 2, {{false, false, false, true}}, true); },
       no_text_construction("\"trivial\"; any triangulation needs a chord point (the edge L m4 leaves (L, m4, B) obtuse at m4)")},
  }};
  return table;
}

/// Section 5.2.2 entry: a canonical below-right leaf, either chord direction.
/// Throws nonobtuse::Error("internal: ...") outside the contract
/// 0 < y <= 1 < x < 2 or with a midpoint flag outside the region.
inline Case_result triangulate_BR(const One_edge_leaf& leaf) {
  const bool big = leaf.e1.x == 0 && leaf.e2.y == 0;
  const bool corner = leaf.e1.y == 0 && leaf.e2.x == 0;
  const Point& L = big ? leaf.e1 : leaf.e2;
  const Point& B = big ? leaf.e2 : leaf.e1;
  const auto& m = leaf.midpoint;
  if ((!big && !corner) || !(0 < L.y && L.y <= 1 && 1 < B.x && B.x < 2))
    throw Error("internal: not a below-right chord " + to_string(leaf.e1) + " -> " + to_string(leaf.e2));
  if (corner && (m[0] || m[1] || m[2])) throw Error("internal: BR' leaf with a midpoint outside its region");
  if (big && (m[3] || (m[0] && L.y == 1))) throw Error("internal: BR leaf with a midpoint outside its region");
  return triangulate_by_table(BR_cases(), midpoint_key(m) | (corner ? unsigned(other_side) : 0u), Adjacent_chord{L, B},
                              "below-right");
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
