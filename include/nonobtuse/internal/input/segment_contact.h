// How two closed segments of the integer grid meet, decided exactly.
//
// Ring validation needs more than "do they intersect": a shared endpoint of
// two consecutive edges is legal, everything else is an error whose message
// must say what happened (crossing, touching, overlapping) and where. All
// decisions are orientation signs in __int128 (grid.h); only the crossing
// point of a proper crossing, which is generally not a grid point, is built,
// and only for the message, in exact rationals.
#ifndef NONOBTUSE_INTERNAL_INPUT_SEGMENT_CONTACT_H
#define NONOBTUSE_INTERNAL_INPUT_SEGMENT_CONTACT_H

#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/input/rational.h>

#include <CGAL/Fraction_traits.h>

#include <string>

namespace nonobtuse::internal {

enum class Contact_kind {
  none,             ///< disjoint
  shared_endpoint,  ///< they meet only at an endpoint of both
  touch,            ///< an endpoint of one lies in the relative interior of the other (not collinear)
  cross,            ///< proper crossing at a point interior to both
  overlap           ///< collinear, sharing a stretch of positive length
};

/// Endpoints are numbered 0, 1 (first segment a-b) and 2, 3 (second segment c-d).
struct Segment_contact {
  Contact_kind kind = Contact_kind::none;
  int touching_endpoint = -1;              ///< touch: the endpoint lying inside the other segment
  int overlap_from = -1, overlap_to = -1;  ///< overlap: the endpoints bounding the shared stretch
};

/// Exact contact of the closed segments [a, b] and [c, d]; both must have positive length.
inline Segment_contact segment_contact(Grid_point a, Grid_point b, Grid_point c, Grid_point d) {
  Segment_contact res;
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  if (o1 == 0 && o2 == 0) {
    // Collinear: the lexicographic order is the order along the common line.
    const Grid_point p[4] = {a, b, c, d};
    const int lo1 = b < a ? 1 : 0, hi1 = 1 - lo1;
    const int lo2 = d < c ? 3 : 2, hi2 = 5 - lo2;
    const int from = p[lo1] < p[lo2] ? lo2 : lo1;
    const int to = p[hi1] < p[hi2] ? hi1 : hi2;
    if (p[to] < p[from]) return res;
    if (p[from] == p[to]) {
      res.kind = Contact_kind::shared_endpoint;
      return res;
    }
    res.kind = Contact_kind::overlap;
    res.overlap_from = from;
    res.overlap_to = to;
    return res;
  }
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 > 0 || o3 * o4 > 0) return res;
  // The lines are distinct, so the segments meet in exactly one point.
  if (a == c || a == d || b == c || b == d) {
    res.kind = Contact_kind::shared_endpoint;
  } else if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) {
    res.kind = Contact_kind::touch;
    res.touching_endpoint = o1 == 0 ? 2 : o2 == 0 ? 3 : o3 == 0 ? 0 : 1;
  } else {
    res.kind = Contact_kind::cross;
  }
  return res;
}

// Built from 30-bit digits: every exact number type converts from int. Not an overload of
// to_rational (kernel_traits.h): an int64 argument would be ambiguous with its double one.
inline Rational rational_from_int128(Int128 v) {
  const bool negative = v < 0;
  const unsigned __int128 u = negative ? -static_cast<unsigned __int128>(v) : static_cast<unsigned __int128>(v);
  const Rational base(1 << 30);
  Rational r(0);
  for (int shift = 120; shift >= 0; shift -= 30) r = r * base + Rational(int((u >> shift) & ((1u << 30) - 1)));
  return negative ? -r : r;
}

/// The intersection point of the lines through a-b and c-d (they must not be parallel).
inline Rational_point line_intersection(Grid_point a, Grid_point b, Grid_point c, Grid_point d) {
  const Int128 ux = Int128(b.x) - a.x, uy = Int128(b.y) - a.y;
  const Int128 vx = Int128(d.x) - c.x, vy = Int128(d.y) - c.y;
  const Int128 wx = Int128(c.x) - a.x, wy = Int128(c.y) - a.y;
  // a + t (b - a) with t = cross(c - a, d - c) / cross(b - a, d - c); each cross is below 2^125.
  const Rational t = rational_from_int128(wx * vy - wy * vx) / rational_from_int128(ux * vy - uy * vx);
  return {rational_from_int128(a.x) + rational_from_int128(ux) * t,
          rational_from_int128(a.y) + rational_from_int128(uy) * t};
}

inline bool is_integral_rational(const Rational& r) {
  using FT = CGAL::Fraction_traits<Rational>;
  FT::Numerator_type num;
  FT::Denominator_type den;
  FT::Decompose()(r, num, den);
  return den == FT::Denominator_type(1);
}

/// "grid point (3, 4)" or "(7/2, 1/3) in exact rational grid coordinates (about (3.5, 0.33333333333333331))".
inline std::string grid_place(const Rational_point& p) {
  if (is_integral_rational(p.x) && is_integral_rational(p.y)) return "grid point " + to_string(p);
  return to_string(p) + " in exact rational grid coordinates (about " + to_decimal_string(p) + ")";
}

inline std::string grid_place(Grid_point p) {
  return "grid point (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
}

}  // namespace nonobtuse::internal

#endif
