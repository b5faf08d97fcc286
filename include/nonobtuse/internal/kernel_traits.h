// Compile-time checks and exact conversions between a CGAL kernel's field
// type and nonobtuse::Rational.
#ifndef NONOBTUSE_INTERNAL_KERNEL_TRAITS_H
#define NONOBTUSE_INTERNAL_KERNEL_TRAITS_H

#include <nonobtuse/internal/input/rational.h>

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/NT_converter.h>

#include <type_traits>

namespace nonobtuse {
namespace internal {

/// True when FT is an exact field: the only kind of number type whose
/// constructions (perpendicular feet, bisector crossings) are exact.
template <class FT>
struct Is_exact_field
    : std::integral_constant<bool, CGAL::Algebraic_structure_traits<FT>::Is_exact::value &&
                                       std::is_base_of<CGAL::Field_tag,
                                                       typename CGAL::Algebraic_structure_traits<FT>::Algebraic_category>::value> {};

template <class Kernel>
void assert_exact_kernel() {
  static_assert(Is_exact_field<typename Kernel::FT>::value,
                "nonobtuse needs a kernel with exact constructions (CGAL::Epeck, "
                "CGAL::Simple_cartesian<CGAL::Gmpq>, ...): CGAL::Epick rounds constructed points, so "
                "right angles built by the leaf cases would not stay right");
}

inline Rational to_rational(const Rational& r) { return r; }
inline Rational to_rational(const CGAL::Gmpq& q) { return Rational(q.mpq()); }
inline Rational to_rational(double d) { return Rational(d); }  // exact: a double is dyadic
template <class ET>
Rational to_rational(const CGAL::Lazy_exact_nt<ET>& x) {
  return CGAL::NT_converter<ET, Rational>()(CGAL::exact(x));
}

/// A kernel field number from an exact rational (CGAL::Gmpq has no
/// constructor from mpq_class, every other exact field type used here has).
template <class FT>
FT from_rational(const Rational& r) {
  return FT(r);
}
template <>
inline CGAL::Gmpq from_rational<CGAL::Gmpq>(const Rational& r) {
  return CGAL::Gmpq(r.get_mpq_t());
}

}  // namespace internal
}  // namespace nonobtuse

#endif
