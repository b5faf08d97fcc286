// Exact rationals for input coordinates and for the few constructions the
// quadtree needs (edge/side crossings). CGAL::Exact_rational is the exact
// field type behind CGAL::Epeck (Gmpq with GMP), so conversions to the kernel
// are exact and cheap.
#ifndef NONOBTUSE_INTERNAL_INPUT_RATIONAL_H
#define NONOBTUSE_INTERNAL_INPUT_RATIONAL_H

// CGAL 5.5 makes CGAL::Exact_rational GMP's mpq_class only when CGAL_USE_GMPXX
// is defined (CMake's CGAL::CGAL target defines it when gmpxx is found),
// else Boost.Multiprecision's gmp_rational. nonobtuse works on the mpq_t
// underneath (mpq_class API), so a program built without CMake gets the macro
// here, provided no CGAL header came first; link it with -lgmpxx -lmpfr -lgmp.
#ifndef CGAL_USE_GMPXX
#define CGAL_USE_GMPXX 1
#endif

#include <CGAL/Exact_rational.h>
#include <CGAL/number_utils.h>

#include <nonobtuse/internal/input/number_text.h>

#include <gmpxx.h>

#include <sstream>
#include <string>
#include <type_traits>

namespace nonobtuse {

using Rational = CGAL::Exact_rational;

static_assert(std::is_same<Rational, mpq_class>::value,
              "nonobtuse needs CGAL::Exact_rational to be GMP's mpq_class: define CGAL_USE_GMPXX=1 before any CGAL "
              "header (compile with -DCGAL_USE_GMPXX=1, or include the nonobtuse headers first) and link with "
              "-lgmpxx -lmpfr -lgmp; CMake's nonobtuse::nonobtuse target does both");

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
  friend bool operator==(const Rational_point& a, const Rational_point& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Rational_point& a, const Rational_point& b) { return !(a == b); }
};

/// "p/q" or "p", as GMP prints it.
inline std::string to_string(const Rational& r) {
  std::ostringstream os;
  os << r;
  return os.str();
}

inline std::string to_string(const Rational_point& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }

/// Short human-readable decimal approximation (17 significant digits, correctly
/// rounded from the exact value, never inf), for messages only.
inline std::string to_decimal_string(const Rational& r) { return internal::approximate_text(r.get_mpq_t()); }

inline std::string to_decimal_string(const Rational_point& p) {
  return "(" + to_decimal_string(p.x) + ", " + to_decimal_string(p.y) + ")";
}

/// The exact value in the user's terms: "4", "0.1", "1e999", or "1/3 (about 0.33333333333333333)".
inline std::string to_user_string(const Rational& r) { return internal::exact_text(r.get_mpq_t()); }

inline std::string to_user_string(const Rational_point& p) {
  return "(" + to_user_string(p.x) + ", " + to_user_string(p.y) + ")";
}

}  // namespace nonobtuse

#endif
