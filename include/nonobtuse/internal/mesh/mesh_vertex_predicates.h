// Orientation and angle classes of mesh vertices named by index, decided
// on their stored form (mesh_vertices.h) in fixed-width exact arithmetic:
// grid points as integers, fixed-width points as n / d per coordinate, in
// grid units. The frame's map to world coordinates is a translation and a
// scaling by a power of two, which change neither an orientation nor an
// angle class, so no world coordinate is formed and no GMP rational is
// built. A GMP point (beyond 126 / 64 bits) has no fixed-width form: then
// these return false and the caller decides in rationals.
//
// Arithmetic (wide_integer.h): a difference of two coordinates n1/d1 and
// n2/d2 is (n2 d1 - n1 d2) / (d1 d2), or (n2 - n1) / d when the
// denominators are equal (always for grid points, d = 1). A cross or dot
// product's sign is that of a sum of two products with the four positive
// denominators multiplied out: below 2^638, exact in Wide_integer.
#ifndef NONOBTUSE_INTERNAL_MESH_MESH_VERTEX_PREDICATES_H
#define NONOBTUSE_INTERNAL_MESH_MESH_VERTEX_PREDICATES_H

#include <nonobtuse/internal/mesh/mesh_vertices.h>
#include <nonobtuse/internal/mesh/wide_integer.h>

#include <array>
#include <cstdint>

namespace nonobtuse {
namespace internal {

/// A vector (x / dx, y / dy) with dx, dy > 0, in grid units.
struct Wide_vector {
  Wide_integer x, y, dx, dy;
};

/// Coordinate k of vertex `to` minus that of vertex `from`, as num / den.
inline bool coordinate_difference(const Mesh_vertices& v, std::size_t from, std::size_t to, int k, Wide_integer& num,
                                  Wide_integer& den) {
  Int128 nf, nt;
  std::uint64_t df, dt;
  if (!v.fixed_coordinate(from, k, nf, df) || !v.fixed_coordinate(to, k, nt, dt)) return false;
  if (df == dt) {  // |nt - nf| < 2^127
    num = Wide_integer(nt - nf);
    den = Wide_integer::from_unsigned(df);
  } else {
    num = Wide_integer(nt) * Wide_integer::from_unsigned(df) - Wide_integer(nf) * Wide_integer::from_unsigned(dt);
    den = Wide_integer::from_unsigned(static_cast<unsigned __int128>(df) * dt);
  }
  return true;
}

/// Vertex `to` minus vertex `from`.
inline bool vertex_difference(const Mesh_vertices& v, std::size_t from, std::size_t to, Wide_vector& out) {
  return coordinate_difference(v, from, to, 0, out.x, out.dx) && coordinate_difference(v, from, to, 1, out.y, out.dy);
}

/// Sign of u x v (the z component of the cross product).
inline int sign_of_cross(const Wide_vector& u, const Wide_vector& v) {
  return sign_of_sum(u.x * v.y * (u.dy * v.dx), -(u.y * v.x * (u.dx * v.dy)));
}
/// Sign of u . v.
inline int sign_of_dot(const Wide_vector& u, const Wide_vector& v) {
  return sign_of_sum(u.x * v.x * (u.dy * v.dy), u.y * v.y * (u.dx * v.dx));
}

/// Orientation of vertices (a, b, c): +1 counter-clockwise, 0 collinear.
inline bool vertex_orientation(const Mesh_vertices& v, std::size_t a, std::size_t b, std::size_t c, int& out) {
  Wide_vector u, w;
  if (!vertex_difference(v, a, b, u) || !vertex_difference(v, a, c, w)) return false;
  out = sign_of_cross(u, w);
  return true;
}

/// Sign of (a - o) . (b - o).
inline bool vertex_dot_sign(const Mesh_vertices& v, std::size_t o, std::size_t a, std::size_t b, int& out) {
  Wide_vector u, w;
  if (!vertex_difference(v, o, a, u) || !vertex_difference(v, o, b, w)) return false;
  out = sign_of_dot(u, w);
  return true;
}

/// Orientation of triangle f and the class of its angle at each corner
/// (-1 acute, 0 right, +1 obtuse).
inline bool vertex_triangle_classes(const Mesh_vertices& v, const std::array<std::uint32_t, 3>& f, int& orientation,
                                    std::array<int, 3>& angle) {
  Wide_vector e0, e1, e2;  // b - a, c - b, a - c
  if (!vertex_difference(v, f[0], f[1], e0) || !vertex_difference(v, f[1], f[2], e1) ||
      !vertex_difference(v, f[2], f[0], e2))
    return false;
  orientation = -sign_of_cross(e0, e2);  // (b - a) x (c - a) = -(e0 x e2)
  angle[0] = sign_of_dot(e0, e2);        // -((b - a) . (c - a))
  angle[1] = sign_of_dot(e0, e1);        // -((c - b) . (a - b))
  angle[2] = sign_of_dot(e1, e2);        // -((a - c) . (b - c))
  return true;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
