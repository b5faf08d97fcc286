// The symbolic world's replacement for internal/input/rational.h: the same
// names (Rational, ratio, Rational_point, to_string) in namespace
// nonobtuse::sym, with Rational = proof::Sym. The case headers are compiled a
// second time in that namespace (cmake/symbolic_cases.cmake copies them with
// only the namespace, include guards and include paths renamed), so the
// prover runs the very source text the mesher runs.
#ifndef NONOBTUSE_INTERNAL_PROOF_SYM_RATIONAL_H
#define NONOBTUSE_INTERNAL_PROOF_SYM_RATIONAL_H

#include <nonobtuse/internal/proof/symbolic.h>

#include <sstream>
#include <string>

namespace nonobtuse {
namespace sym {

using Rational = internal::proof::Sym;

inline Rational ratio(long n, long d) { return Rational(internal::proof::q_ratio(n, d)); }

struct Rational_point {
  Rational x, y;
  friend bool operator==(const Rational_point& a, const Rational_point& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Rational_point& a, const Rational_point& b) { return !(a == b); }
};

inline std::string to_string(const Rational& r) {
  std::ostringstream os;
  os << r;
  return os.str();
}

inline std::string to_string(const Rational_point& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }

}  // namespace sym
}  // namespace nonobtuse

#endif
