// Exact constructions shared by the leaf-case headers (adjacent_below_left.h,
// adjacent_below_right.h, adjacent_above_right.h, opposite.h, two_edge.h).
//
// Every function here uses only the field operations of Rational (+, -, *, /)
// and exact sign tests, so each point it returns is the exact rational point
// the case proofs speak of; no square root, no tolerance, no rounding.
#ifndef NONOBTUSE_INTERNAL_CASES_CONSTRUCTIONS_H
#define NONOBTUSE_INTERNAL_CASES_CONSTRUCTIONS_H

#include <nonobtuse/internal/cases/canonical_leaf.h>

#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {

/// The triangle (a, b, c) as given (the caller lists it counter-clockwise);
/// `right` only reports a right angle made on purpose. Exact: it copies the
/// three points, no arithmetic.
inline Exact_triangle tri(const Point& a, const Point& b, const Point& c, bool right = false) {
  return Exact_triangle{{{a, b, c}}, right};
}

/// Foot of the perpendicular from p on the line ab: a + t (b - a),
/// t = dot(p - a, b - a) / |b - a|^2 (a != b). Exact: t is a quotient of
/// rationals, so the foot is rational.
inline Point foot(const Point& p, const Point& a, const Point& b) {
  const Rational dx = b.x - a.x, dy = b.y - a.y;
  const Rational t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
  return pt(Rational(a.x + t * dx), Rational(a.y + t * dy));
}

/// The point of the line ab with abscissa x (ab not vertical). Exact: the
/// line's parameter (x - a.x) / (b.x - a.x) is rational.
inline Point on_line_at_x(const Point& a, const Point& b, const Rational& x) {
  const Rational t = (x - a.x) / (b.x - a.x);
  return pt(x, Rational(a.y + t * (b.y - a.y)));
}

/// Note 1: the triangle (a, b, o) with a, b on the chord (o on its left). If
/// the angle at o is obtuse, split it by the perpendicular from o, whose foot
/// lies strictly inside ab because the angles at a and b are then acute, into
/// (a, f, o) and (f, b, o), both right at f; otherwise emit (a, b, o) with the
/// flag `right_at_a_or_b`. Returns true if it split. Exact: the decision is the
/// sign of dot(a - o, b - o), the foot is foot() above.
inline bool note1(std::vector<Exact_triangle>& out, const Point& a, const Point& b, const Point& o,
                  bool right_at_a_or_b = false) {
  if (angle_kind(o, a, b) <= 0) {
    out.push_back(tri(a, b, o, right_at_a_or_b));
    return false;
  }
  const Point f = foot(o, a, b);
  out.push_back(tri(a, f, o, true));
  out.push_back(tri(f, b, o, true));
  return true;
}

/// The corner triangle of a chord L = (0, y) -> B = (x, 0) seen from c1
/// (BL'-0, BR'-0, AR'-0): (B, L, c1), right at c1 because L and B lie on the
/// two sides through c1. Exact: it copies the points, no arithmetic.
inline Exact_triangle corner_triangle_c1(const Point& L, const Point& B) { return tri(B, L, c1(), true); }

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
