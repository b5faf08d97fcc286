// A leaf's frame points multiplied by one common denominator: integer points
// on which check_triangle and check_tiling run unchanged (they are templates
// on the point type) with every predicate a 128-bit integer sign.
//
// Why: a boundary leaf's check (cases::check_case) asks, for each triangle
// and boundary step, to_integer_triangle to bring the three points' rational
// coordinates to a common denominator again, and its point table hashes and
// compares rationals. The leaf's points usually share a few denominators (1,
// powers of two, the chord's): bringing them all to their least common
// multiple L once gives integer points, and the check is the same question:
// p -> L p is a positive scaling, which keeps equality, orientation and the
// angle classes. Exactness: L < 2^60 and every scaled coordinate below 2^61
// in magnitude are checked (scale_below_bound) before a point is made, so
// each predicate is integer_triangle.h's, exact in __int128. When they do not
// fit, the caller checks the rational points as before.
#ifndef NONOBTUSE_INTERNAL_GEOMETRY_SCALED_POINT_H
#define NONOBTUSE_INTERNAL_GEOMETRY_SCALED_POINT_H

#include <nonobtuse/internal/geometry/integer_triangle.h>
#include <nonobtuse/internal/geometry/small_point.h>

#include <cstdint>
#include <numeric>
#include <string>

namespace nonobtuse {
namespace internal {

/// One coordinate times the common denominator (a class, so that
/// check_tiling's point table finds tiling_hash for it).
struct Scaled_coordinate {
  std::int64_t v = 0;
  friend bool operator==(Scaled_coordinate a, Scaled_coordinate b) { return a.v == b.v; }
  friend bool operator!=(Scaled_coordinate a, Scaled_coordinate b) { return a.v != b.v; }
};

/// A frame point times the leaf's common denominator; |x|, |y| < 2^61.
struct Scaled_point {
  Scaled_coordinate x, y;
  friend bool operator==(const Scaled_point& a, const Scaled_point& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Scaled_point& a, const Scaled_point& b) { return !(a == b); }
};

inline std::string to_string(const Scaled_point& p) {
  return "(" + std::to_string(p.x.v) + ", " + std::to_string(p.y.v) + ") (scaled)";
}

inline std::uint64_t tiling_hash(Scaled_coordinate c, std::uint64_t h, int) {
  return (h ^ std::uint64_t(c.v)) * 0x9E3779B97F4A7C15ULL;
}

/// Always fits: the coordinates are below 2^61 by construction.
inline bool to_integer_triangle(const Scaled_point& a, const Scaled_point& b, const Scaled_point& c,
                                Integer_triangle& out) {
  out = {{a.x.v, a.y.v, b.x.v, b.y.v, c.x.v, c.y.v}};
  return true;
}

inline int orientation(const Scaled_point& a, const Scaled_point& b, const Scaled_point& c) {
  return orientation_of({{a.x.v, a.y.v, b.x.v, b.y.v, c.x.v, c.y.v}});
}

/// Angle at o of triangle (o, a, b): -1 acute, 0 right, +1 obtuse; exact.
inline int angle_kind(const Scaled_point& o, const Scaled_point& a, const Scaled_point& b) {
  return angle_at_first_of({{o.x.v, o.y.v, a.x.v, a.y.v, b.x.v, b.y.v}});
}

/// check_triangle's general branch, never taken (to_integer_triangle always
/// succeeds), in the same exact signs.
struct Scaled_sign {
  int s;
};
inline Scaled_sign cross(const Scaled_point& o, const Scaled_point& a, const Scaled_point& b) {
  return {orientation(o, a, b)};
}
inline int sign(Scaled_sign v) { return v.s; }

/// The least common multiple of the denominators of the points given to
/// add(), while it stays below 2^60 (so that a frame coordinate in [-2, 2]
/// scales below 2^61); then scale() gives each point.
class Common_denominator {
 public:
  /// False once a coordinate is big or the multiple would reach 2^60.
  bool add(const Small_point& p) { return add(p.x) && add(p.y); }
  bool fits() const { return fits_; }
  /// p times the common denominator; false if a coordinate reaches 2^61.
  bool scale(const Small_point& p, Scaled_point& out) const {
    return scale(p.x, out.x.v) && scale(p.y, out.y.v);
  }

 private:
  bool add(const Small_rational& r) {
    if (!fits_) return false;
    if (!r.is_small()) return fits_ = false;
    const std::uint64_t d = std::uint64_t(r.small_den());
    if (d == 1 || lcm_ % d == 0) return true;
    const unsigned __int128 l = (unsigned __int128)(lcm_ / std::gcd(lcm_, d)) * d;
    if (l >= (unsigned __int128)(std::uint64_t(1) << 60)) return fits_ = false;
    lcm_ = std::uint64_t(l);
    return true;
  }
  bool scale(const Small_rational& r, std::int64_t& out) const {
    // d divides lcm_ (add() saw r), so the factor is an integer below 2^60.
    const std::uint64_t d = std::uint64_t(r.small_den());
    return scale_below_bound(r.small_num(), std::int64_t(d == lcm_ ? 1 : lcm_ / d), out);
  }
  std::uint64_t lcm_ = 1;
  bool fits_ = true;
};

}  // namespace internal
}  // namespace nonobtuse

#endif
