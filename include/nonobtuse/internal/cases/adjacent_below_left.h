// Section 5.2.1: Below Left intersections (paper figures 7-9, lost; rebuilt
// from the text and its lemmas, checked exhaustively in test/test_cases_BL.cpp;
// derivations and the case table in doc/cases_BL.md).
//
// Canonical position: the chord joins L = (0, yl) on the left side and
// B = (xb, 0) on the bottom side, 0 < yl <= xb <= 1 (the router applied the
// paper's reflection so that |c1 e1| <= |c1 e2|). The paper writes e1 = L,
// e2 = B and b = (xb, yl) (the right-angle corner of the triangle e1 e2 b, on
// the domain side).
//  * leaf.e1 == L, leaf.e2 == B: the domain is the big side, cases BL-k.j.
//    k = number of midpoints present, j = rank of the midpoint set in the
//    lexicographic order of the paper's midpoint numbers:
//      1.1 {m1}  1.2 {m2}  1.3 {m3}  1.4 {m4}
//      2.1 {m1,m2}  2.2 {m1,m3}  2.3 {m1,m4}  2.4 {m2,m3}  2.5 {m2,m4}  2.6 {m3,m4}
//      3.1 {m1,m2,m3}  3.2 {m1,m2,m4}  3.3 {m1,m3,m4}  3.4 {m2,m3,m4}   4 all.
//    (From the text: BL-1.1 puts p between m1 and the centre, BL-1.2b uses m2,
//    BL-1.3b uses m3, BL-1.4b uses m4; BL-2.1b uses m2 and needs m1, BL-2.2 "is
//    very similar to BL-1.1", BL-2.5b "modifies BL-1.4b", BL-2.6 uses e2 m4,
//    p m3 and c2 m3; BL-3.1 uses c2 m2 and p m3, BL-3.4 uses m3 c4 and m2 p.)
//    m1 can be present only if yl < 1, m4 only if xb < 1.
//  * leaf.e1 == B, leaf.e2 == L: the domain is the corner triangle L c1 B,
//    case BL'-0 (the paper's "BL-0'").
//
// The split used by most cases is Corollary 1 in the 2x2 frame (rectangle
// [0,1]^2, a = centre): the angle a e2 e1 is obtuse iff yl < xb (1 - xb).
// All points are exact rationals, all tests exact sign tests.
#ifndef NONOBTUSE_INTERNAL_CASES_ADJACENT_BELOW_LEFT_H
#define NONOBTUSE_INTERNAL_CASES_ADJACENT_BELOW_LEFT_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/cases/canonical_leaf.h>
#include <nonobtuse/internal/cases/case_registry.h>
#include <nonobtuse/internal/cases/constructions.h>

#include <array>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {

/// A below-left leaf, big side, in the paper's notation.
struct BL_frame {
  Rational xb, yl;                  ///< B = (xb, 0), L = (0, yl)
  Point L, B, b;                    ///< e1, e2 and b = (xb, yl)
  std::array<bool, 4> mid{{false, false, false, false}};  ///< m1..m4 present
  bool obtuse = false;  ///< Corollary 1: angle a e2 e1 obtuse (set by triangulate_BL for the selectors)
};

namespace bl {

/// A triangle, kept only if its three vertices are distinct (constructions
/// whose Steiner point collapses onto another vertex at a limit position, e.g.
/// p = a in BL-1.1 when the angle a e2 e1 is right or acute). Collinear
/// distinct vertices are kept, so the checker sees them.
inline void add(std::vector<Exact_triangle>& out, const Point& a, const Point& b, const Point& c,
                bool right = false) {
  if (a == b || b == c || c == a) return;
  out.push_back(tri(a, b, c, right));
}

/// The two triangles at the right-angle corner b = (xb, yl): (e1, e2, b),
/// right at b, and (e2, next, b), right at e2 (next = m4 or c4 lies on the
/// bottom side right of e2, b vertically above e2). Exact: b is a copy of the
/// chord's coordinates.
inline void add_b_corner(std::vector<Exact_triangle>& out, const BL_frame& f, const Point& next) {
  add(out, f.L, f.B, f.b, true);
  add(out, f.B, next, f.b, true);
}

/// The opening of BL-1.4b, BL-2.3c* and BL-2.6c around p = (1, z) of
/// p_perpendicular_c2b_at_b: the b corner with m4, then (b, m4, p) and
/// (m4, c4, p), right at m4 (p on the vertical bisector through m4). Exact: no
/// new point.
inline void add_b_m4_p(std::vector<Exact_triangle>& out, const BL_frame& f, const Point& p) {
  add_b_corner(out, f, m4());
  add(out, f.b, m4(), p);
  add(out, m4(), c4(), p, true);
}

/// (e1, p, c2) split at m1 into (m1, p, c2) and (e1, p, m1), both right at m1
/// (p on the horizontal bisector y = 1, which meets the left side at m1). Exact:
/// no new point.
inline void add_m1_split(std::vector<Exact_triangle>& out, const BL_frame& f, const Point& p) {
  add(out, m1(), p, c2(), true);
  add(out, f.L, p, m1(), true);
}

/// The chain of BL-2.6b and BL-3.3 around p from e2 to c2 over m4, m3 (p on the
/// horizontal bisector between e2 and the centre): (e2, m4, p), (p, m4, m3),
/// (m4, c4, m3) right at c4, (p, m3, c3) right at m3, (p, c3, c2). Exact: no
/// new point.
inline void add_m4_m3_chain(std::vector<Exact_triangle>& out, const BL_frame& f, const Point& p) {
  add(out, f.B, m4(), p);
  add(out, p, m4(), m3());
  add(out, m4(), c4(), m3(), true);
  add(out, p, m3(), c3(), true);
  add(out, p, c3(), c2());
}

/// The region's border from L counter-clockwise back to L: L, B, [m4], c4,
/// [m3], c3, [m2], c2, [m1].
inline std::vector<Point> border_cycle(const BL_frame& f) {
  std::vector<Point> v{f.L, f.B};
  if (f.mid[3]) v.push_back(m4());
  v.push_back(c4());
  if (f.mid[2]) v.push_back(m3());
  v.push_back(c3());
  if (f.mid[1]) v.push_back(m2());
  v.push_back(c2());
  if (f.mid[0]) v.push_back(m1());
  return v;
}

/// Fan from an interior point s over the whole border (chord included).
inline std::vector<Exact_triangle> fan(const BL_frame& f, const Point& s) {
  std::vector<Exact_triangle> out;
  const std::vector<Point> v = border_cycle(f);
  for (std::size_t i = 0; i < v.size(); ++i) add(out, v[i], v[(i + 1) % v.size()], s);
  return out;
}

/// Corollary 1 (2x2 frame, w = z = 1): angle a e2 e1 obtuse <=> yl < xb (1 - xb).
inline bool angle_a_e2_e1_obtuse(const BL_frame& f) {
  const Rational bound = f.xb * (1 - f.xb);
  return f.yl < bound;
}

/// The point of the horizontal bisector closest to the centre, between m1 and
/// the centre, with angle e1 e2 p <= pi/2 (BL-1.1): x = min(1, xb + yl/xb);
/// for x < 1 it lies on the perpendicular to the chord at e2 (the paper's p of
/// BL-2.6b), and x < 1 exactly when the angle a e2 e1 is obtuse.
inline Point p_perpendicular_chord_at_e2(const BL_frame& f) {
  Rational x = f.xb + f.yl / f.xb;
  if (x > 1) x = 1;
  return pt(x, Rational(1));
}

/// BL-1.4b / BL-2.5b / BL-2.6c: the perpendicular to c2 b at b meets the
/// vertical bisector at (1, z), z = yl + xb (1 - xb) / (2 - yl).
inline Point p_perpendicular_c2b_at_b(const BL_frame& f) {
  const Rational z = f.yl + f.xb * (1 - f.xb) / (2 - f.yl);
  return pt(Rational(1), z);
}

}  // namespace bl

// ---------------------------------------------------------------- no midpoint

/// BL-0: b = (xb, yl); (e1, e2, b), (e1, b, c2), (e2, c4, b) are right by
/// construction; b lies in the lower-left quarter, hence (Definition 8) in
/// acute position to c2 c3 and c3 c4.
inline Case_triangles triangulate_BL_0(const BL_frame& f) {
  std::vector<Exact_triangle> t;
  bl::add_b_corner(t, f, c4());
  bl::add(t, f.b, c4(), c3());
  bl::add(t, f.b, c3(), c2());
  bl::add(t, f.L, f.b, c2(), true);
  return t;
}

/// BL-k.ja (k.j in 1.2, 1.3, 1.4, 2.1, 2.5, 2.6): "similar to BL-1.2a", the fan
/// from the centre a. Rests on Corollary 1: the angle a e2 e1 is not obtuse iff
/// yl >= xb (1 - xb); a is in acute position to every quad-side piece (all
/// right angles at midpoints) and the angles at e1 and at a are acute because
/// yl <= xb and e1, e2 lie in the lower-left quadrant.
inline Case_triangles triangulate_BL_fan_a(const BL_frame& f) { return bl::fan(f, center()); }

// ---------------------------------------------------------------- one midpoint

/// BL-1.1 {m1}: p on the horizontal bisector closest to the centre with angle
/// e1 e2 p <= pi/2 (right when p != a). p is right of e2 and left of the
/// centre, so it is in acute position to e2 c4, c3 c4 and c2 c3; the angles at
/// m1 are right. (Uses |c1 e1| <= |c1 e2| for the angle at e1.)
inline Case_triangles triangulate_BL_1_1(const BL_frame& f) {
  const Point p = bl::p_perpendicular_chord_at_e2(f);
  return bl::fan(f, p);
}

/// BL-1.2b {m2}: angle a e2 e1 obtuse, angle m2 e2 e1 acute (2 yl > xb (1 - xb))
/// and xb >= 1/2 ("e2 at least 1/4 of the way along the bottom side"). Then
/// by Corollary 1 xb (1-xb)/2 < yl < xb (1-xb), so the angle at e1 of
/// (e1, e2, m2), xb - 2 yl + yl^2 > xb (2 xb - 1) >= 0, is acute; m2 is in
/// acute position to e2 c4; (e1, m2, c2) and (m2, c4, c3) are right.
inline Case_triangles triangulate_BL_1_2b(const BL_frame& f) {
  std::vector<Exact_triangle> t;
  bl::add(t, f.L, f.B, m2());
  bl::add(t, f.B, c4(), m2());
  bl::add(t, m2(), c4(), c3(), true);
  bl::add(t, f.L, m2(), c2(), true);
  return t;
}

/// BL-1.2c {m2}: otherwise add b; b is in acute position to m2 c4 (it lies in
/// the lower-left quadrant below the curve y = x (1 - x) of Corollary 1, under
/// the tangent to Disk(m2, c4) at m4) and to c2 m2.
inline Case_triangles triangulate_BL_1_2c(const BL_frame& f) {
  std::vector<Exact_triangle> t;
  bl::add_b_corner(t, f, c4());
  bl::add(t, f.b, c4(), m2());
  bl::add(t, m2(), c4(), c3(), true);
  bl::add(t, f.b, m2(), c2());
  bl::add(t, f.L, f.b, c2(), true);
  return t;
}

/// BL-1.3b {m3}: angle a e2 e1 obtuse. p on the horizontal bisector right of
/// the centre, outside Disk(b, c2) (Lemma 2: its circle meets the bisector at
/// x <= (1 + sqrt 5)/2 < 7/4) and inside the right angle at b: the dyadic
/// p = (7/4, 1). b is below the diagonals (Corollary 1), so it lies between
/// the perpendiculars to p c4 and outside Disk(p, c4).
inline Case_triangles triangulate_BL_1_3b(const BL_frame& f) {
  const Point p = pt(ratio(7, 4), Rational(1));
  std::vector<Exact_triangle> t;
  bl::add_b_corner(t, f, c4());
  bl::add(t, f.b, c4(), p);
  bl::add(t, p, c4(), m3(), true);
  bl::add(t, p, m3(), c3(), true);
  bl::add(t, p, c3(), c2());
  bl::add(t, f.b, p, c2());
  bl::add(t, f.L, f.b, c2(), true);
  return t;
}

/// BL-1.4b {m4} (and BL-2.5b with m2): angle a e2 e1 obtuse. p = the
/// perpendicular to c2 b at b on the vertical bisector, p = (1, z) with
/// z = yl + xb (1 - xb)/(2 - yl) < 1 (Corollary 1: yl < 1/4), so p is in acute
/// position to c3 c4 and c2 c3; b lies below p and above the bottom side, and
/// angle m4 b p < pi/2 since angle m4 b c2 < pi and angle p b c2 = pi/2.
inline Case_triangles triangulate_BL_1_4b_like(const BL_frame& f) {
  const Point p = bl::p_perpendicular_c2b_at_b(f);
  std::vector<Exact_triangle> t;
  bl::add_b_m4_p(t, f, p);
  bl::add(t, p, c4(), c3());
  if (f.mid[1]) {  // BL-2.5b: p is on the vertical bisector, right angles at m2
    bl::add(t, p, c3(), m2(), true);
    bl::add(t, p, m2(), c2(), true);
  } else {
    bl::add(t, p, c3(), c2());
  }
  bl::add(t, f.b, p, c2(), true);
  bl::add(t, f.L, f.b, c2(), true);
  return t;
}

inline Case_triangles triangulate_BL_1_4b(const BL_frame& f) { return triangulate_BL_1_4b_like(f); }

// ---------------------------------------------------------------- two midpoints

/// BL-2.1b {m1, m2}: angle a e2 e1 obtuse. p = vertical from e2 on the
/// horizontal bisector, left of the centre. All triangles right except
/// (b, a, c4) and (p, m2, c2): b is constrained by Corollary 1, hence outside
/// Disk(a, c4) ((1-xb)(2-xb) >= yl (1-yl)) and between its perpendiculars.
inline Case_triangles triangulate_BL_2_1b(const BL_frame& f) {
  const Point p = pt(f.xb, Rational(1));
  std::vector<Exact_triangle> t;
  bl::add_b_corner(t, f, c4());
  bl::add(t, f.b, c4(), center());
  bl::add(t, center(), c4(), c3(), true);
  bl::add(t, center(), c3(), m2(), true);
  bl::add(t, p, center(), m2(), true);
  bl::add(t, p, m2(), c2());
  bl::add(t, f.b, center(), p, true);
  bl::add(t, f.L, f.b, p, true);
  bl::add(t, f.L, p, m1(), true);
  bl::add(t, m1(), p, c2(), true);
  return t;
}

/// BL-2.2 {m1, m3}: "very similar to BL-1.1": the same p, with right angles at m3.
inline Case_triangles triangulate_BL_2_2(const BL_frame& f) {
  const Point p = bl::p_perpendicular_chord_at_e2(f);
  return bl::fan(f, p);
}

/// BL-2.3 {m1, m4} ("trivially follows"; figure lost). Rebuilt, four routes
/// (a, b*, c*, d*; d* alone covers every obtuse position, b* and c* are kept
/// where they hold):
///
/// BL-2.3a: angle a e2 e1 not obtuse (Corollary 1): the fan from a, as BL-1.2a.
///
/// BL-2.3b* (angle a e2 e1 obtuse): b = (xb, yl) with right triangles
/// (e1, e2, b), (e1, b, m1), (e2, m4, b), and the centre a with right angles at
/// m1, m4 and a; the only doubtful triangles are (m1, b, a) (always acute: angle
/// at b (1-yl)^2 - xb(1-xb) > 0) and (b, m4, a), non-obtuse iff b is outside
/// Disk(m4, a): (1 - xb)^2 >= yl (1 - yl).
inline bool BL_2_3_b_outside_disk_m4_a(const BL_frame& f) { return dot(f.b, m4(), center()) >= 0; }

inline Case_triangles triangulate_BL_2_3b(const BL_frame& f) {
  std::vector<Exact_triangle> t;
  bl::add_b_corner(t, f, m4());
  bl::add(t, f.b, m4(), center());
  bl::add(t, m4(), c4(), center(), true);
  bl::add(t, center(), c4(), c3(), true);
  bl::add(t, center(), c3(), c2(), true);
  bl::add(t, m1(), center(), c2(), true);
  bl::add(t, m1(), f.b, center());
  bl::add(t, f.L, f.b, m1(), true);
  return t;
}

/// BL-2.3c* (new, angle a e2 e1 obtuse, b inside Disk(m4, a)): p = (1, z) of BL-1.4b (right angle c2 b p) and q = (xb/(2-yl), 1),
/// where b c2 crosses the horizontal bisector, so the angle p b q is right;
/// right angles at m1 (q on the bisector), m4 and b; (e1, b, q) is acute since
/// q.x <= xb; the angle at p of (b, p, q) is (1-xb)((1-q.x) - xb(1-z)/(2-yl))
/// >= 0 because xb (2 - z) <= 2 - yl. The doubtful triangle is (q, p, c3),
/// non-obtuse at q iff (1 - q.x)(2 - q.x) >= 1 - z (exact test below).
inline bool BL_2_3c_q_p_c3_not_obtuse(const BL_frame& f) {
  const Point p = bl::p_perpendicular_c2b_at_b(f);
  const Point q = pt(f.xb / (2 - f.yl), Rational(1));
  return check_triangle(Exact_triangle{{{q, p, c3()}}, false}) == Triangle_verdict::ok;
}

inline Case_triangles triangulate_BL_2_3c(const BL_frame& f) {
  const Point p = bl::p_perpendicular_c2b_at_b(f);
  const Point q = pt(f.xb / (2 - f.yl), Rational(1));
  std::vector<Exact_triangle> t;
  bl::add_b_m4_p(t, f, p);
  bl::add(t, p, c4(), c3());
  bl::add(t, q, p, c3());
  bl::add(t, f.b, p, q, true);
  bl::add(t, f.L, f.b, q);
  bl::add(t, f.L, q, m1(), true);
  bl::add(t, m1(), q, c2(), true);
  bl::add(t, q, c3(), c2());
  return t;
}

/// BL-2.3d* (new, angle a e2 e1 obtuse; valid on the WHOLE obtuse region, used
/// where BL-2.3b* and BL-2.3c* both fail: xb >~ 0.84, e.g. (7/8, 1/32)). The fan
/// from the centre a is kept except over the chord, and the quadrilateral
/// e1 e2 a m1 is fanned from one point P on the horizontal line of e1:
///   eps = 1 - xb, Y = yl (1 - yl), s = Y / eps, P = (xb - s, yl),
///   Q = the foot of P on the chord.
/// Triangles: (e2, m4, a), (m4, c4, a) right at m4; (a, c4, c3), (a, c3, c2)
/// right at a; (m1, a, c2) right at m1; (e2, a, P); (P, a, m1); (e1, P, m1)
/// right at e1; (e1, Q, P), (Q, e2, P) right at Q. Proof (0 < yl < xb eps):
///  * P.x = xb - Y/eps > 0 since Y < yl < xb eps, and P.x < xb < 1.
///  * (e2, a, P) is acute: the dot products are yl^2 at e2 (since s eps = Y),
///    s^2 at P (since s^2 + s eps - Y = s^2) and eps (eps + s) + 1 - yl at a.
///  * (P, a, m1) is acute: at P (1 - yl)^2 - P.x (1 - P.x) >= 9/16 - 1/4 > 0
///    (yl < 1/4), at a 1 - P.x > 0, at m1 P.x > 0.
///  * Q lies strictly inside the chord: (P - e1).(e2 - e1) = P.x xb > 0 and
///    (P - e2).(e1 - e2) = s xb + yl^2 > 0; P is strictly above it
///    (cross = yl P.x > 0) and strictly inside the convex quadrilateral
///    e1 e2 a m1 (left of e2 -> a: eps yl + s > 0), so the fan from P over
///    e1, Q, e2, a, m1 tiles it.
inline Point BL_2_3d_P(const BL_frame& f) {
  const Rational eps = 1 - f.xb;
  const Rational s = f.yl * (1 - f.yl) / eps;
  return pt(Rational(f.xb - s), f.yl);
}

/// The foot of p on the line through u and v (foot() of constructions.h; the
/// harness names it BL_foot).
inline Point BL_foot(const Point& p, const Point& u, const Point& v) { return foot(p, u, v); }

inline Case_triangles triangulate_BL_2_3d(const BL_frame& f) {
  const Point a = center();
  const Point P = BL_2_3d_P(f);
  const Point Q = BL_foot(P, f.L, f.B);
  std::vector<Exact_triangle> t;
  bl::add(t, f.B, m4(), a, true);
  bl::add(t, m4(), c4(), a, true);
  bl::add(t, a, c4(), c3(), true);
  bl::add(t, a, c3(), c2(), true);
  bl::add(t, m1(), a, c2(), true);
  bl::add(t, f.B, a, P);
  bl::add(t, P, a, m1());
  bl::add(t, f.L, P, m1(), true);
  bl::add(t, f.L, Q, P, true);
  bl::add(t, Q, f.B, P, true);
  return t;
}

/// BL-2.4 {m2, m3}: b lies in the lower-left quadrant, hence in acute position
/// to m3 c4, m2 m3 and c2 m2 (the text's "m3 m4 ... c2 m3" names edges of a
/// configuration with m4, which cannot be this one: see doc/cases_BL.md).
inline Case_triangles triangulate_BL_2_4(const BL_frame& f) {
  std::vector<Exact_triangle> t;
  bl::add_b_corner(t, f, c4());
  bl::add(t, f.b, c4(), m3());
  bl::add(t, f.b, m3(), m2());
  bl::add(t, m2(), m3(), c3(), true);
  bl::add(t, f.b, m2(), c2());
  bl::add(t, f.L, f.b, c2(), true);
  return t;
}

inline Case_triangles triangulate_BL_2_5b(const BL_frame& f) { return triangulate_BL_1_4b_like(f); }

/// BL-2.6b {m3, m4}: angle e1 e2 a obtuse, e1 high (see BL-2.6c). p = the
/// perpendicular to e1 e2 at e2 on the horizontal bisector, p.x = xb + yl/xb < 1
/// (Corollary 1). (e1, p, c2) is non-obtuse iff p is outside Disk(c2, e1), i.e.
/// p.x^2 >= 1 - yl; since p.x >= 2 sqrt(yl) this holds for every yl >= 1/5
/// (the text's "v outside Disk(c2, e1)"). p is between e2 and the centre:
/// acute position to c2 c3 and e2 m4; m4 is in acute position to p m3.
inline Case_triangles triangulate_BL_2_6b(const BL_frame& f) {
  const Point p = bl::p_perpendicular_chord_at_e2(f);
  std::vector<Exact_triangle> t;
  bl::add(t, f.L, f.B, p, true);
  bl::add_m4_m3_chain(t, f, p);
  bl::add(t, f.L, p, c2());
  return t;
}

/// BL-2.6c {m3, m4}: p = (1, z) as in BL-1.4b; b is in acute position to p m4,
/// p to m3 c4, and (p, m3, c2) is non-obtuse iff p is outside Disk(c2, m3), i.e.
/// z <= (3 - sqrt 5)/2 ~ 0.382 (exact test: z^2 - 3z + 1 >= 0). Since z <=
/// yl + 1/(4(2 - yl)) this holds for every yl <= 0.2399 (doc/cases_BL.md).
inline Case_triangles triangulate_BL_2_6c(const BL_frame& f) {
  const Point p = bl::p_perpendicular_c2b_at_b(f);
  std::vector<Exact_triangle> t;
  bl::add_b_m4_p(t, f, p);
  bl::add(t, p, c4(), m3());
  bl::add(t, p, m3(), c2());
  bl::add(t, m3(), c3(), c2(), true);
  bl::add(t, f.b, p, c2(), true);
  bl::add(t, f.L, f.b, c2(), true);
  return t;
}

/// The BL-2.6c test: p = (1, z) outside Disk(c2, m3) (angle m3 p c2 <= pi/2).
inline bool BL_2_6c_p_outside_disk_c2_m3(const BL_frame& f) {
  const Point p = bl::p_perpendicular_c2b_at_b(f);
  return dot(p, m3(), c2()) >= 0;
}

// ---------------------------------------------------------------- three or four midpoints

/// BL-3.1 {m1, m2, m3}: p = vertical from e2 on the horizontal bisector, left
/// of the centre: acute position to c2 m2; m2 is in acute position to p m3; b
/// (left of the centre) to m3 c4; all the rest right.
inline Case_triangles triangulate_BL_3_1(const BL_frame& f) {
  const Point p = pt(f.xb, Rational(1));
  std::vector<Exact_triangle> t;
  bl::add_b_corner(t, f, c4());
  bl::add(t, f.b, c4(), m3());
  bl::add(t, f.b, m3(), p, true);
  bl::add(t, p, m3(), m2());
  bl::add(t, m2(), m3(), c3(), true);
  bl::add(t, p, m2(), c2());
  bl::add_m1_split(t, f, p);
  bl::add(t, f.L, f.b, p, true);
  return t;
}

/// BL-3.2 {m1, m2, m4} ("trivial"; figure lost, construction rebuilt): p as in
/// BL-1.1 (right angle e1 e2 p, p left of the centre on the horizontal
/// bisector); (p, a, m2) and (p, m4, a) are right at a, p is in acute position
/// to e2 m4 and c2 m2. Degenerates to the fan from a (p = a) when the angle
/// a e2 e1 is not obtuse (Corollary 1).
inline Case_triangles triangulate_BL_3_2(const BL_frame& f) {
  const Point p = bl::p_perpendicular_chord_at_e2(f);
  std::vector<Exact_triangle> t;
  bl::add(t, f.L, f.B, p, p.x < 1);
  bl::add(t, f.B, m4(), p);
  bl::add(t, p, m4(), center(), true);
  bl::add(t, m4(), c4(), center(), true);
  bl::add(t, center(), c4(), c3(), true);
  bl::add(t, center(), c3(), m2(), true);
  bl::add(t, p, center(), m2(), true);
  bl::add(t, p, m2(), c2());
  bl::add_m1_split(t, f, p);
  return t;
}

/// BL-3.3 {m1, m3, m4} ("trivial"; rebuilt): p as in BL-1.1; m4 is in acute
/// position to p m3 (as in BL-2.6b), p to e2 m4 and c2 c3, right angles at m1,
/// m3 and c4.
inline Case_triangles triangulate_BL_3_3(const BL_frame& f) {
  const Point p = bl::p_perpendicular_chord_at_e2(f);
  std::vector<Exact_triangle> t;
  bl::add(t, f.L, f.B, p, p.x < 1);
  bl::add_m4_m3_chain(t, f, p);
  bl::add_m1_split(t, f, p);
  return t;
}

/// BL-3.4 {m2, m3, m4}: p = horizontal from e1 on the vertical bisector,
/// (1, yl): acute position to m3 c4; m3 is in acute position to m2 p; b (lower
/// left quadrant) to c2 m2; the rest right.
inline Case_triangles triangulate_BL_3_4(const BL_frame& f) {
  const Point p = pt(Rational(1), f.yl);
  std::vector<Exact_triangle> t;
  bl::add_b_corner(t, f, m4());
  bl::add(t, f.b, m4(), p, true);
  bl::add(t, m4(), c4(), p, true);
  bl::add(t, p, c4(), m3());
  bl::add(t, p, m3(), m2());
  bl::add(t, m2(), m3(), c3(), true);
  bl::add(t, f.b, p, m2(), true);
  bl::add(t, f.b, m2(), c2());
  bl::add(t, f.L, f.b, c2(), true);
  return t;
}

/// BL-4 (all midpoints; "trivial", rebuilt): the grid through b = (xb, yl),
/// r = (1, yl), p = (xb, 1) and a. All triangles right except (r, c4, m3) and
/// (p, m2, c2), whose obtuse-candidate angles are 1 - yl (1 - yl) > 0 and
/// 1 - xb (1 - xb) > 0.
inline Case_triangles triangulate_BL_4(const BL_frame& f) {
  const Point r = pt(Rational(1), f.yl);
  const Point p = pt(f.xb, Rational(1));
  const Point a = center();
  std::vector<Exact_triangle> t;
  bl::add_b_corner(t, f, m4());
  bl::add(t, f.b, m4(), r, true);
  bl::add(t, m4(), c4(), r, true);
  bl::add(t, r, c4(), m3());
  bl::add(t, r, m3(), a, true);
  bl::add(t, f.b, r, a, true);
  bl::add(t, f.b, a, p, true);
  bl::add(t, a, m3(), c3(), true);
  bl::add(t, a, c3(), m2(), true);
  bl::add(t, p, a, m2(), true);
  bl::add(t, p, m2(), c2());
  bl::add_m1_split(t, f, p);
  bl::add(t, f.L, f.b, p, true);
  return t;
}

// ---------------------------------------------------------------- the other side

/// BL'-0 (the paper's "BL-0'"): the corner triangle e2 e1 c1, right at c1.
inline Case_triangles triangulate_BL_prime_0(const Point& L, const Point& B) { return {corner_triangle_c1(L, B)}; }

// ---------------------------------------------------------------- the registry

/// Every case of section 5.2.1 (case_registry.h): key = the midpoint set, or
/// other_side for the corner side; f.obtuse is Corollary 1's split, the
/// angle a e2 e1 obtuse (yl < xb (1 - xb)).
inline const std::array<Case_entry<BL_frame, One_edge_leaf>, 28>& BL_cases() {
  constexpr Text_reading trivially_follows = no_text_construction("the text: \"this triangulation trivially follows\"");
  constexpr Text_reading trivial_rebuilt =
      no_text_construction("the text: \"these results are trivial\" (figure 9 lost); rebuilt");
  static const std::array<Case_entry<BL_frame, One_edge_leaf>, 28> table{{
      {"BL-0", "Def. 8: b in the lower-left quarter", "", 0,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_0(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{false, false, false, false}}); },
       text_is_library()},
      {"BL-1.1", "Cor. 1", "", key_m1,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_1_1(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{true, false, false, false}}); },
       text_is_library()},
      {"BL-1.2a", "Cor. 1", "angle a e2 e1 not obtuse: yl >= xb(1 - xb)", key_m2,
       [](const BL_frame& f) { return !f.obtuse; },
       [](const BL_frame& f) { return triangulate_BL_fan_a(f); },
       [] { return adjacent_example(3, 8, 1, 2, {{false, true, false, false}}); },
       text_is_library("the text says \"not obtuse\" here, as the library")},
      {"BL-1.2b", "Cor. 1: angle at e1 = xb - 2yl + yl^2 > xb(2xb - 1) >= 0", "obtuse, 2yl > xb(1 - xb), xb >= 1/2", key_m2,
       [](const BL_frame& f) { return f.obtuse && 2 * f.yl > f.xb * (1 - f.xb) && f.xb >= ratio(1, 2); },
       [](const BL_frame& f) { return triangulate_BL_1_2b(f); },
       [] { return adjacent_example(3, 16, 1, 2, {{false, true, false, false}}); },
       text_variant("text BL-1.2 ", "\"at least 1/4 of the way\" read as xb >= 1/2, which is needed: (1/4, 3/16 - 1/1024) is obtuse at e1 (test); the text assigns no case where the angle m2 e2 e1 is right (xb >= 1/2): the variant gives it to BL-1.2b, the library to BL-1.2c")},
      {"BL-1.2c", "b outside Disk(m2, c4): (1 - xb)(2 - xb) + yl^2 - 2yl > 0", "otherwise", key_m2,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_1_2c(f); },
       [] { return adjacent_example(1, 16, 1, 2, {{false, true, false, false}}); },
       text_variant("text BL-1.2 ")},
      {"BL-1.3a", "Cor. 1", "not obtuse", key_m3,
       [](const BL_frame& f) { return !f.obtuse; },
       [](const BL_frame& f) { return triangulate_BL_fan_a(f); },
       [] { return adjacent_example(3, 8, 1, 2, {{false, false, true, false}}); },
       text_variant("text BL-1.3 ", "the text uses BL-1.3a where the angle a e2 e1 is \"acute\", BL-1.3b where it is \"obtuse\": the right angle is in neither; the variant gives it to BL-1.3b, the library to BL-1.3a")},
      {"BL-1.3b", "Lemma 2: (1 + sqrt 5)/2 < 7/4", "obtuse", key_m3,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_1_3b(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{false, false, true, false}}); },
       text_variant("text BL-1.3 ")},
      {"BL-1.4a", "Cor. 1", "not obtuse", key_m4,
       [](const BL_frame& f) { return !f.obtuse; },
       [](const BL_frame& f) { return triangulate_BL_fan_a(f); },
       [] { return adjacent_example(3, 8, 1, 2, {{false, false, false, true}}); },
       text_variant("text BL-1.4 ", "the text uses BL-1.4a where the angle a e2 e1 is \"acute\", BL-1.4b where it is \"obtuse\": the right angle is in neither; the variant gives it to BL-1.4b, the library to BL-1.4a")},
      {"BL-1.4b", "Cor. 1 (z < 1)", "obtuse", key_m4,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_1_4b(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{false, false, false, true}}); },
       text_variant("text BL-1.4 ")},
      {"BL-2.1a", "Cor. 1", "not obtuse", key_m1 | key_m2,
       [](const BL_frame& f) { return !f.obtuse; },
       [](const BL_frame& f) { return triangulate_BL_fan_a(f); },
       [] { return adjacent_example(3, 8, 1, 2, {{true, true, false, false}}); },
       text_variant("text BL-2.1 ", "the text says \"acute\": a right angle a e2 e1 goes to BL-2.1b")},
      {"BL-2.1b", "Cor. 1: b outside Disk(a, c4) iff (1 - xb)(2 - xb) >= yl(1 - yl)", "obtuse", key_m1 | key_m2,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_2_1b(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{true, true, false, false}}); },
       text_variant("text BL-2.1 ", "minor: (p, m2, c2) is not right either, but it is acute")},
      {"BL-2.2", "Cor. 1", "", key_m1 | key_m3,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_2_2(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{true, false, true, false}}); },
       text_is_library("\"very similar to BL-1.1\"")},
      {"BL-2.3a", "Cor. 1", "not obtuse", key_m1 | key_m4,
       [](const BL_frame& f) { return !f.obtuse; },
       [](const BL_frame& f) { return triangulate_BL_fan_a(f); },
       [] { return adjacent_example(3, 8, 1, 2, {{true, false, false, true}}); },
       trivially_follows},
      {"BL-2.3b*", "Def. 8 (b outside Disk(m4, a))", "obtuse, b outside Disk(m4, a): (1 - xb)^2 >= yl(1 - yl)", key_m1 | key_m4,
       [](const BL_frame& f) { return BL_2_3_b_outside_disk_m4_a(f); },
       [](const BL_frame& f) { return triangulate_BL_2_3b(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{true, false, false, true}}); },
       trivially_follows},
      {"BL-2.3c*", "right angles at b, m1, m4; the exact test", "obtuse, (q, p, c3) not obtuse (exact test)", key_m1 | key_m4,
       [](const BL_frame& f) { return BL_2_3c_q_p_c3_not_obtuse(f); },
       [](const BL_frame& f) { return triangulate_BL_2_3c(f); },
       [] { return adjacent_example(7, 32, 5, 8, {{true, false, false, true}}); },
       trivially_follows},
      {"BL-2.3d*", "acute fan from P = (xb - s, yl), s = yl(1 - yl)/(1 - xb) (doc/cases_BL.md)", "otherwise (valid on the whole obtuse region)", key_m1 | key_m4,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_2_3d(f); },
       [] { return adjacent_example(1, 32, 7, 8, {{true, false, false, true}}); },
       trivially_follows},
      {"BL-2.4", "b in the lower-left quadrant", "", key_m2 | key_m3,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_2_4(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{false, true, true, false}}); },
       text_is_library("its edge list names m4, a typo: read as m3 c4, m2 m3, c2 m2 (with m4 the claim is false: b = (1/2, 1/8) is obtuse at m4, test)")},
      {"BL-2.5a", "Cor. 1", "not obtuse", key_m2 | key_m4,
       [](const BL_frame& f) { return !f.obtuse; },
       [](const BL_frame& f) { return triangulate_BL_fan_a(f); },
       [] { return adjacent_example(3, 8, 1, 2, {{false, true, false, true}}); },
       text_variant("text BL-2.5 ", "the text says \"acute\": a right angle a e2 e1 goes to BL-2.5b")},
      {"BL-2.5b", "Cor. 1", "obtuse", key_m2 | key_m4,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_2_5b(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{false, true, false, true}}); },
       text_variant("text BL-2.5 ")},
      {"BL-2.6a", "Cor. 1", "not obtuse", key_m3 | key_m4,
       [](const BL_frame& f) { return !f.obtuse; },
       [](const BL_frame& f) { return triangulate_BL_fan_a(f); },
       [] { return adjacent_example(3, 8, 1, 2, {{false, false, true, true}}); },
       text_variant("text BL-2.6 ", "the text says \"acute\" and splits at 0.2343, its v_max, radius and range use 0.2434")},
      {"BL-2.6c", "Def. 8 (p outside Disk(c2, m3))", "obtuse, p = (1, z) outside Disk(c2, m3): z^2 - 3z + 1 >= 0", key_m3 | key_m4,
       [](const BL_frame& f) { return BL_2_6c_p_outside_disk_c2_m3(f); },
       [](const BL_frame& f) { return triangulate_BL_2_6c(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{false, false, true, true}}); },
       text_variant("text BL-2.6 ", "the library splits by BL-2.6c's own exact test (holds for yl <= y* = 0.23993...)")},
      {"BL-2.6b", "p outside Disk(c2, e1) iff px^2 >= 1 - yl", "otherwise", key_m3 | key_m4,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_2_6b(f); },
       [] { return adjacent_example(31, 128, 1, 2, {{false, false, true, true}}); },
       text_variant("text BL-2.6 ", "BL-2.6b alone fails below yl = 1/5: (2/5, 4/25) (test, failure atlas)")},
      {"BL-3.1", "b, p = (xb, 1) right angles", "", key_m1 | key_m2 | key_m3,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_3_1(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{true, true, true, false}}); },
       text_is_library()},
      {"BL-3.2", "Cor. 1", "", key_m1 | key_m2 | key_m4,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_3_2(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{true, true, false, true}}); },
       trivial_rebuilt},
      {"BL-3.3", "Cor. 1", "", key_m1 | key_m3 | key_m4,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_3_3(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{true, false, true, true}}); },
       trivial_rebuilt},
      {"BL-3.4", "b, p = (1, yl) right angles", "", key_m2 | key_m3 | key_m4,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_3_4(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{false, true, true, true}}); },
       text_is_library()},
      {"BL-4", "grid b, (1, yl), (xb, 1), a: right angles", "", key_m1 | key_m2 | key_m3 | key_m4,
       nullptr,
       [](const BL_frame& f) { return triangulate_BL_4(f); },
       [] { return adjacent_example(1, 8, 1, 2, {{true, true, true, true}}); },
       trivial_rebuilt},
      {"BL'-0", "right angle at c1", "", other_side, nullptr,
       [](const BL_frame& f) { return triangulate_BL_prime_0(f.L, f.B); },
       [] { return adjacent_example(1, 8, 1, 2, {{false, false, false, false}}, true); },
       text_is_library("the corner triangle the text describes")},
  }};
  return table;
}

// ---------------------------------------------------------------- entry point

/// Section 5.2.1 entry point. Contract: the chord joins L = (0, yl) and
/// B = (xb, 0) with 0 < yl <= xb <= 1, in either direction (see the header
/// comment); midpoint flags only for midpoints inside the region.
inline Case_result triangulate_BL(const One_edge_leaf& leaf) {
  const bool big = leaf.e1.x == 0 && leaf.e2.y == 0;
  const bool corner = leaf.e1.y == 0 && leaf.e2.x == 0;
  const Point& L = big ? leaf.e1 : leaf.e2;
  const Point& B = big ? leaf.e2 : leaf.e1;
  if (!(big || corner) || !(L.y > 0 && L.y <= B.x && B.x <= 1))
    throw Error("internal: not a below-left chord " + to_string(leaf.e1) + " -> " + to_string(leaf.e2));
  const auto& m = leaf.midpoint;
  if (corner && (m[0] || m[1] || m[2] || m[3])) throw Error("internal: BL' leaf with a midpoint outside its region");
  if (big && ((m[0] && L.y == 1) || (m[3] && B.x == 1)))
    throw Error("internal: BL leaf with a midpoint at a chord endpoint");
  BL_frame f{B.x, L.y, L, B, pt(B.x, L.y), m};
  if (big) f.obtuse = bl::angle_a_e2_e1_obtuse(f);  // the corner side has no split
  return triangulate_by_table(BL_cases(), big ? midpoint_key(m) : unsigned(other_side), f, "below-left");
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
