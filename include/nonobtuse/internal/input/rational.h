// Exact rationals for input coordinates and for the few constructions the
// quadtree needs (edge/side crossings). CGAL::Exact_rational is the exact
// field type behind CGAL::Epeck (Gmpq with GMP), so conversions to the kernel
// are exact and cheap.
#ifndef NONOBTUSE_INTERNAL_INPUT_RATIONAL_H
#define NONOBTUSE_INTERNAL_INPUT_RATIONAL_H

#include <CGAL/Exact_rational.h>
#include <CGAL/number_utils.h>

#include <sstream>
#include <string>

namespace nonobtuse {

using Rational = CGAL::Exact_rational;

/// n / d, canonicalised. (mpq_class(n, d) is NOT canonicalised, and GMP
/// compares non-canonical values wrongly: never build a fraction any other way.)
inline Rational ratio(long n, long d) {
  Rational r(n);
  r /= Rational(d);
  return r;
}

/// An exact point read from text or converted from a kernel point.
struct Rational_point {
  Rational x, y;
  friend bool operator==(const Rational_point& a, const Rational_point& b) {
    return a.x == b.x && a.y == b.y;
  }
  friend bool operator!=(const Rational_point& a, const Rational_point& b) { return !(a == b); }
};

/// "p/q" or "p", as GMP prints it.
inline std::string to_string(const Rational& r) {
  std::ostringstream os;
  os << r;
  return os.str();
}

inline std::string to_string(const Rational_point& p) {
  return "(" + to_string(p.x) + ", " + to_string(p.y) + ")";
}

/// Short human-readable decimal approximation, for messages only.
inline std::string to_decimal_string(const Rational& r) {
  std::ostringstream os;
  os.precision(17);
  os << CGAL::to_double(r);
  return os.str();
}

inline std::string to_decimal_string(const Rational_point& p) {
  return "(" + to_decimal_string(p.x) + ", " + to_decimal_string(p.y) + ")";
}

}  // namespace nonobtuse

#endif
