// Exact triangle predicates: orientation and the right/obtuse decision by
// dot-product signs (no angle is ever computed, no tolerance exists).
#ifndef NONOBTUSE_INTERNAL_GEOMETRY_EXACT_TRIANGLE_H
#define NONOBTUSE_INTERNAL_GEOMETRY_EXACT_TRIANGLE_H

#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/geometry/integer_triangle.h>

#include <array>

namespace nonobtuse {

/// A triangle with exact vertices, counter-clockwise. The point type is a
/// parameter so that the leaf cases can use their own exact number type
/// (cases/case_number.h); the mesh uses Exact_triangle.
template <class Point>
struct Basic_exact_triangle {
  std::array<Point, 3> v;
  /// Set by constructions that make a right angle on purpose (a perpendicular
  /// foot, an axis-parallel corner), so verification can report it; the check
  /// itself never trusts the flag.
  bool right_by_construction = false;
};

/// A mesh triangle with exact vertices, counter-clockwise.
using Exact_triangle = Basic_exact_triangle<Rational_point>;

namespace internal {

inline Rational cross(const Rational_point& o, const Rational_point& a, const Rational_point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

inline Rational dot(const Rational_point& o, const Rational_point& a, const Rational_point& b) {
  return (a.x - o.x) * (b.x - o.x) + (a.y - o.y) * (b.y - o.y);
}

inline int sign(const Rational& r) { return r > 0 ? 1 : (r < 0 ? -1 : 0); }

/// Orientation of (a, b, c): +1 counter-clockwise. In 128-bit integers
/// when the coordinates allow it (integer_triangle.h), rationals otherwise.
inline int orientation(const Rational_point& a, const Rational_point& b, const Rational_point& c) {
  Integer_triangle t;
  if (to_integer_triangle(a, b, c, t)) return classes_of(t).orientation;
  return sign(cross(a, b, c));
}

/// Angle at vertex o of triangle (o, a, b): -1 acute, 0 right, +1 obtuse (sign of -dot).
inline int angle_kind(const Rational_point& o, const Rational_point& a, const Rational_point& b) {
  return -sign(dot(o, a, b));
}

enum class Triangle_verdict { ok, not_ccw, obtuse };

/// Counter-clockwise with positive area and no angle above 90 degrees.
/// (The integer fast path and the rational predicates are found for the
/// triangle's point type, by argument-dependent lookup for the cases' own.)
template <class Point>
Triangle_verdict check_triangle(const Basic_exact_triangle<Point>& t, int* right_angles = nullptr) {
  Integer_triangle it;
  if (to_integer_triangle(t.v[0], t.v[1], t.v[2], it)) {  // exact fast path (integer_triangle.h)
    const Integer_triangle_classes c = classes_of(it);
    if (c.orientation <= 0) return Triangle_verdict::not_ccw;
    int rights = 0;
    for (int k : c.angle) {
      if (k > 0) return Triangle_verdict::obtuse;
      rights += k == 0;
    }
    if (right_angles) *right_angles = rights;
    return Triangle_verdict::ok;
  }
  if (sign(cross(t.v[0], t.v[1], t.v[2])) <= 0) return Triangle_verdict::not_ccw;
  int rights = 0;
  for (int i = 0; i < 3; ++i) {
    const int k = angle_kind(t.v[std::size_t(i)], t.v[std::size_t((i + 1) % 3)], t.v[std::size_t((i + 2) % 3)]);
    if (k > 0) return Triangle_verdict::obtuse;
    rights += k == 0;
  }
  if (right_angles) *right_angles = rights;
  return Triangle_verdict::ok;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
