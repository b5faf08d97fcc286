// The form in which the live mesh keeps a vertex (adaptivity): the forms of
// the static mesh's Mesh_vertices, read straight from the leaf cases'
// fixed-width output (Small_point, in grid units), with no GMP on the way.
//
// - A grid point (both coordinates integers): two int64, as nearly every
//   vertex is.
// - Otherwise, when both coordinates fit, the fixed-width form
//   (Fixed_width_point, mesh/fixed_width_point.h: n / d in lowest terms, |n| < 2^126,
//   0 < d < 2^64). In grid units a chord point's numerator is its frame
//   numerator shifted by the cell's level plus the cell corner times the
//   denominator: mostly beyond the 64 bits of a small Small_rational (so the
//   case output holds it in GMP), within these 126.
// - Otherwise GMP (never on the shared domains).
// Each point has exactly one form, so two vertices are the same point iff
// their forms are equal: the store keys and compares forms, and the
// predicates below decide the conformity check's questions on them exactly
// (products in 256 bits, wide_product.h).
#ifndef NONOBTUSE_INTERNAL_ADAPT_STORED_POINT_H
#define NONOBTUSE_INTERNAL_ADAPT_STORED_POINT_H

#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/mesh/mesh_vertices.h>
#include <nonobtuse/internal/geometry/small_point.h>
#include <nonobtuse/internal/mesh/vertex_origin_in_leaf.h>
#include <nonobtuse/internal/quadtree/wide_product.h>

#include <cstdint>
#include <type_traits>

namespace nonobtuse {
namespace internal {

/// A point of the live mesh in grid units, in the store's form (see the top of this file).
struct Stored_point {
  enum Kind : std::uint8_t { grid, fixed, gmp };
  Kind kind = grid;
  Grid_point g;  ///< grid: the point; otherwise the floors of its coordinates
  bool x_integer = true, y_integer = true;
  Fixed_width_point f{};  ///< kind fixed
  /// Kind gmp: the point as the cases gave it (one of the two).
  const Small_point* small_source = nullptr;
  const Rational_point* rational_source = nullptr;
  Rational_point rational() const { return small_source ? to_rational_point(*small_source) : *rational_source; }
};

/// floor(n / d) for d > 0 (the coordinates lie in [0, 2^62]: fits int64).
inline std::int64_t floor_of(Int128 n, std::uint64_t d) {
  const Int128 q = n / Int128(d);
  return std::int64_t(q * Int128(d) > n ? q - 1 : q);
}

/// One grid-unit coordinate in the fixed-width form, if it fits.
inline bool fixed_width(const Small_rational& r, Int128& n, std::uint64_t& d) {
  if (!r.is_small()) return Mesh_vertices::to_fixed_width(r.big(), n, d);
  n = r.small_num(), d = std::uint64_t(r.small_den());  // canonical already
  return true;
}
inline bool fixed_width(const Rational& r, Int128& n, std::uint64_t& d) { return Mesh_vertices::to_fixed_width(r, n, d); }
inline bool is_integer(const Small_rational& r) { return r.is_small() && r.small_den() == 1; }  // big: never (grid coordinates fit 64 bits)
inline bool is_integer(const Rational& r) { return mpz_cmp_ui(mpq_denref(r.get_mpq_t()), 1) == 0; }

/// The store's form of a point the leaf cases gave (grid units; Small_point,
/// or Rational_point under NONOBTUSE_CASES_USE_MPQ). `p` must outlive the
/// result when it is in the GMP form.
template <class P>
Stored_point stored_point(const P& p) {
  Stored_point s;
  s.x_integer = is_integer(p.x);
  s.y_integer = is_integer(p.y);
  if (s.x_integer && s.y_integer) {  // grid coordinates fit int64, so both fit the fixed width with d = 1
    fixed_width(p.x, s.f.nx, s.f.dx);
    fixed_width(p.y, s.f.ny, s.f.dy);
    s.g = {std::int64_t(s.f.nx), std::int64_t(s.f.ny)};
    return s;
  }
  if (fixed_width(p.x, s.f.nx, s.f.dx) && fixed_width(p.y, s.f.ny, s.f.dy)) {
    s.kind = Stored_point::fixed;
    s.g = {floor_of(s.f.nx, s.f.dx), floor_of(s.f.ny, s.f.dy)};
    return s;
  }
  s.kind = Stored_point::gmp;
  if constexpr (std::is_same<P, Small_point>::value) s.small_source = &p;
  else s.rational_source = &p;
  const Rational_point r = s.rational();
  auto floor_of_rational = [](const Rational& v) {
    mpz_class q;
    mpz_fdiv_q(q.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
    return std::int64_t(q.get_si());
  };
  s.g = {floor_of_rational(r.x), floor_of_rational(r.y)};
  return s;
}

/// A grid point in the fixed-width form (denominators 1).
inline Fixed_width_point fixed_width_point(Grid_point g) { return {g.x, g.y, 1, 1}; }

/// Is p on the line through the grid points s and t? Exact: the cross
/// product times dx dy, ex dx (ny - sy dy) - ey dy (nx - sx dx), with every
/// factor below 2^126 (coordinates in [0, 2^62], denominators below 2^64).
inline bool on_line(Grid_point s, Grid_point t, const Fixed_width_point& p) {
  const Int128 ex = t.x - s.x, ey = t.y - s.y;
  return sign_of_product_difference(ex * Int128(p.dx), p.ny - Int128(s.y) * Int128(p.dy), ey * Int128(p.dy),
                                    p.nx - Int128(s.x) * Int128(p.dx)) == 0;
}

/// The point as exact rationals (grid units).
inline Rational_point rational_point(const Fixed_width_point& p) {
  return {Mesh_vertices::from_fixed_width(p.nx, p.dx), Mesh_vertices::from_fixed_width(p.ny, p.dy)};
}

/// Vertex_origin of a point leaf q emitted (vertex_origin_in_leaf.h's rule), from the store's form.
inline Vertex_origin::Kind origin_in_leaf(const Quadtree_2& qt, const Grid_point_set& input_vertices,
                                          const Quad_node& q, const Stored_point& p) {
  if (p.kind == Stored_point::grid) return origin_in_leaf(qt, input_vertices, q, p.g);
  if (p.kind == Stored_point::gmp) return origin_in_leaf(qt, input_vertices, q, p.rational());
  const Cell& c = q.cell();
  const bool on_border = (p.x_integer && (p.g.x == c.xmin() || p.g.x == c.xmax())) ||
                         (p.y_integer && (p.g.y == c.ymin() || p.g.y == c.ymax()));
  if (!on_border) return Vertex_origin::steiner;
  for (std::int32_t k = 0; k < q.proper_edges; ++k) {
    const Grid_edge& e = qt.domain().edges[std::size_t(q.edges[std::size_t(k)])];
    if (on_line(e.source, e.target, p.f)) return Vertex_origin::edge_crossing;
  }
  return Vertex_origin::side_point;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
