// Orientation and angle classes of mesh vertices named by index, decided
// on their stored form (mesh_vertices.h, fixed_width_point.h) in fixed-width exact arithmetic:
// grid points as integers, fixed-width points as n / d per coordinate, in
// grid units. The frame's map to world coordinates is a translation and a
// scaling by a power of two, which change neither an orientation nor an
// angle class, so no world coordinate is formed and no GMP rational is
// built. A GMP point (beyond 126 / 64 bits) has no fixed-width form: then
// these return false and the caller decides in rationals.
//
// Arithmetic: a difference of two coordinates n1/d1 and n2/d2 is
// (n2 d1 - n1 d2) / (d1 d2), or (n2 - n1) / d when the denominators are
// equal (always for grid points, d = 1). A cross or dot product's sign is
// that of a sum of two products with the four positive denominators
// multiplied out: first in 128-bit factors and a 256-bit product
// (wide_product.h) when they fit, else in Wide_integer (below 2^638 always).
#ifndef NONOBTUSE_INTERNAL_MESH_MESH_VERTEX_PREDICATES_H
#define NONOBTUSE_INTERNAL_MESH_MESH_VERTEX_PREDICATES_H

#include <nonobtuse/internal/mesh/mesh_vertices.h>
#include <nonobtuse/internal/mesh/wide_integer.h>
#include <nonobtuse/internal/quadtree/wide_product.h>

#include <array>
#include <cstdint>
#include <optional>

namespace nonobtuse {
namespace internal {

/// Bits of |x| (0 for 0).
inline int magnitude_bits(Int128 x) {
  const unsigned __int128 m = x < 0 ? -static_cast<unsigned __int128>(x) : static_cast<unsigned __int128>(x);
  const std::uint64_t hi = std::uint64_t(m >> 64), lo = std::uint64_t(m);
  return hi != 0 ? 128 - __builtin_clzll(hi) : lo != 0 ? 64 - __builtin_clzll(lo) : 0;
}

/// The 128-bit tier: a vector (x / dx, y / dy), dx, dy > 0, whose parts
/// are below 2^125, so that a cross or dot product's sign is a sign of
/// a b - c d with factors below 2^126 when each factor, a product of two
/// parts, has at most 125 bits (wide_product.h, 256 bits). Most triangles
/// of a mesh are decided here (small denominators, differences of nearby
/// points); the others take the Wide_integer tier.
struct Narrow_vector {
  std::array<Int128, 2> n, d;
};
inline bool narrow_difference(const Fixed_width_point& from, const Fixed_width_point& to, Narrow_vector& out) {
  constexpr int limit = 124;  // |n| below 2^125: a difference of two such fits
  for (int k = 0; k < 2; ++k) {
    const Int128 df = Int128(from.d(k)), dt = Int128(to.d(k)), nf = from.n(k), nt = to.n(k);
    if (df == dt) {
      if (magnitude_bits(nt) > limit || magnitude_bits(nf) > limit) return false;
      out.n[std::size_t(k)] = nt - nf, out.d[std::size_t(k)] = df;
    } else {
      if (magnitude_bits(nt) + magnitude_bits(df) > limit || magnitude_bits(nf) + magnitude_bits(dt) > limit ||
          magnitude_bits(df) + magnitude_bits(dt) > limit)
        return false;
      out.n[std::size_t(k)] = nt * df - nf * dt, out.d[std::size_t(k)] = df * dt;
    }
  }
  return true;
}
/// p q, when it has at most 125 bits.
inline bool narrow_product(Int128 p, Int128 q, Int128& out) {
  if (magnitude_bits(p) + magnitude_bits(q) > 125) return false;
  out = p * q;
  return true;
}
/// Sign of u x v or of u . v, when the factors fit.
inline bool narrow_sign(const Narrow_vector& u, const Narrow_vector& v, bool cross, int& out) {
  // cross: ux vy duy dvx - uy vx dux dvy; dot: ux vx duy dvy + uy vy dux dvx.
  Int128 a, b, c, e;
  if (!narrow_product(u.n[0], u.d[1], a) || !narrow_product(u.n[1], u.d[0], c)) return false;
  if (cross ? !narrow_product(v.n[1], v.d[0], b) || !narrow_product(v.n[0], v.d[1], e)
            : !narrow_product(v.n[0], v.d[1], b) || !narrow_product(v.n[1], v.d[0], e))
    return false;
  out = cross ? sign_of_product_difference(a, b, c, e) : sign_of_product_difference(a, b, -c, e);
  return true;
}

/// The general tier: a vector (x / dx, y / dy) with dx, dy > 0, in Wide_integer.
struct Wide_vector {
  Wide_integer x, y, dx, dy;
};

inline void wide_coordinate_difference(Int128 nf, std::uint64_t df, Int128 nt, std::uint64_t dt, Wide_integer& num,
                                       Wide_integer& den) {
  if (df == dt) {  // |nt - nf| < 2^127
    num = Wide_integer(nt - nf);
    den = Wide_integer::from_unsigned(df);
  } else {
    num = Wide_integer(nt) * Wide_integer::from_unsigned(df) - Wide_integer(nf) * Wide_integer::from_unsigned(dt);
    den = Wide_integer::from_unsigned(static_cast<unsigned __int128>(df) * dt);
  }
}
inline Wide_vector wide_difference(const Fixed_width_point& from, const Fixed_width_point& to) {
  Wide_vector w;
  wide_coordinate_difference(from.nx, from.dx, to.nx, to.dx, w.x, w.dx);
  wide_coordinate_difference(from.ny, from.dy, to.ny, to.dy, w.y, w.dy);
  return w;
}
inline int wide_sign(const Wide_vector& u, const Wide_vector& v, bool cross) {
  if (cross) return sign_of_sum(u.x * v.y * (u.dy * v.dx), -(u.y * v.x * (u.dx * v.dy)));
  return sign_of_sum(u.x * v.x * (u.dy * v.dy), u.y * v.y * (u.dx * v.dx));
}

/// A vertex difference in both tiers: the 128-bit one when it fits, the
/// wide one formed on first use.
class Vertex_difference {
 public:
  Vertex_difference(const Fixed_width_point& from, const Fixed_width_point& to)
      : from_(from), to_(to), narrow_fits_(narrow_difference(from, to, narrow_)) {}
  /// Sign of this x other (cross) or this . other.
  int sign_with(Vertex_difference& other, bool cross) {
    int s = 0;
    if (narrow_fits_ && other.narrow_fits_) {
      // A zero part (an axis-parallel edge: a crossing and a vertex on one
      // grid line, two grid vertices of a quad side) leaves one product of
      // the two, whose sign is that of its numerators (denominators are
      // positive): no multiplication.
      const Narrow_vector &u = narrow_, &v = other.narrow_;
      auto sign = [](Int128 x) { return (x > 0) - (x < 0); };
      if (cross) {  // ux vy - uy vx
        if (u.n[0] == 0 || v.n[1] == 0) return -sign(u.n[1]) * sign(v.n[0]);
        if (u.n[1] == 0 || v.n[0] == 0) return sign(u.n[0]) * sign(v.n[1]);
      } else {  // ux vx + uy vy
        if (u.n[0] == 0 || v.n[0] == 0) return sign(u.n[1]) * sign(v.n[1]);
        if (u.n[1] == 0 || v.n[1] == 0) return sign(u.n[0]) * sign(v.n[0]);
      }
      if (narrow_sign(narrow_, other.narrow_, cross, s)) return s;
    }
    return wide_sign(wide(), other.wide(), cross);
  }

 private:
  const Wide_vector& wide() {
    if (!wide_) wide_.emplace(wide_difference(from_, to_));
    return *wide_;
  }
  const Fixed_width_point &from_, &to_;
  Narrow_vector narrow_;
  bool narrow_fits_;
  std::optional<Wide_vector> wide_;  // (not built, not even zeroed, while the narrow tier decides)
};

/// Orientation of vertices (a, b, c): +1 counter-clockwise, 0 collinear.
inline bool vertex_orientation(const Mesh_vertices& v, std::size_t a, std::size_t b, std::size_t c, int& out) {
  Fixed_width_point p, q, r;
  if (!v.fixed_point(a, p) || !v.fixed_point(b, q) || !v.fixed_point(c, r)) return false;
  Vertex_difference u(p, q), w(p, r);
  out = u.sign_with(w, true);
  return true;
}

/// Sign of (a - o) . (b - o).
inline bool vertex_dot_sign(const Mesh_vertices& v, std::size_t o, std::size_t a, std::size_t b, int& out) {
  Fixed_width_point p, q, r;
  if (!v.fixed_point(o, p) || !v.fixed_point(a, q) || !v.fixed_point(b, r)) return false;
  Vertex_difference u(p, q), w(p, r);
  out = u.sign_with(w, false);
  return true;
}

/// Orientation of triangle f and the class of its angle at each corner
/// (-1 acute, 0 right, +1 obtuse).
inline bool vertex_triangle_classes(const Mesh_vertices& v, const std::array<std::uint32_t, 3>& f, int& orientation,
                                    std::array<int, 3>& angle) {
  Fixed_width_point a, b, c;
  if (!v.fixed_point(f[0], a) || !v.fixed_point(f[1], b) || !v.fixed_point(f[2], c)) return false;
  Vertex_difference e0(a, b), e1(b, c), e2(c, a);
  orientation = -e0.sign_with(e2, true);  // (b - a) x (c - a) = -(e0 x e2)
  angle[0] = e0.sign_with(e2, false);     // -((b - a) . (c - a))
  angle[1] = e0.sign_with(e1, false);     // -((c - b) . (a - b))
  angle[2] = e1.sign_with(e2, false);     // -((a - c) . (b - c))
  return true;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
