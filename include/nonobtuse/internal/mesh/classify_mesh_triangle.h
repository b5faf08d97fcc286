// The exact classes of a mesh triangle given by vertex indices: orientation
// and the class of each angle, without copying a rational. When all three
// vertices are exactly doubles (Vertex_doubles), CGAL::Epick's
// orientation_2 and angle_2 decide them: on double input these predicates
// are exact (interval filter, exact fallback). Otherwise the rational dot and
// cross products decide. Either way no tolerance exists; the double path is
// only faster (most vertices of a dyadic mesh are doubles). Empty
// Vertex_doubles: no double path (grid vertices need none). A Mesh_vertices
// without doubles is decided on its stored forms: grid triangles in int64
// differences, triangles with fixed-width vertices in wide integers
// (mesh_vertex_predicates.h), rationals only for GMP vertices.
#ifndef NONOBTUSE_INTERNAL_MESH_CLASSIFY_MESH_TRIANGLE_H
#define NONOBTUSE_INTERNAL_MESH_CLASSIFY_MESH_TRIANGLE_H

#include <nonobtuse/internal/geometry/exact_triangle.h>
#include <nonobtuse/internal/geometry/integer_triangle.h>
#include <nonobtuse/internal/mesh/double_conversion.h>
#include <nonobtuse/internal/mesh/grid_shape_memo.h>
#include <nonobtuse/internal/mesh/mesh_vertex_predicates.h>
#include <nonobtuse/internal/mesh/mesh_vertices.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cstdint>
#include <vector>

namespace nonobtuse {
namespace internal {

struct Triangle_classes {
  int orientation = 0;         ///< +1 counter-clockwise, 0 flat, -1 clockwise
  std::array<int, 3> angle{};  ///< at corner i: -1 acute, 0 right, +1 obtuse (angle_kind)
  Triangle_verdict verdict(int* right_angles = nullptr) const {
    if (orientation <= 0) return Triangle_verdict::not_ccw;
    int rights = 0;
    for (int k : angle) {
      if (k > 0) return Triangle_verdict::obtuse;
      rights += k == 0;
    }
    if (right_angles) *right_angles = rights;
    return Triangle_verdict::ok;
  }
};

/// Three grid vertices of a Mesh_vertices, as grid coordinates relative to
/// the first: world = origin + g * 2^e is a translation and a positive
/// scaling, which change neither the orientation nor an angle class. False
/// when a vertex is not a grid point or a difference reaches 2^61.
inline bool grid_integer_triangle(const Mesh_vertices& v, const std::array<std::uint32_t, 3>& f, Integer_triangle& t) {
  if (!v.is_grid(f[0]) || !v.is_grid(f[1]) || !v.is_grid(f[2])) return false;
  const Grid_point o = v.grid_point(f[0]);
  t[0] = t[1] = 0;
  for (std::size_t k = 1; k < 3; ++k) {
    const Grid_point g = v.grid_point(f[k]);
    const Int128 dx = Int128(g.x) - o.x, dy = Int128(g.y) - o.y;
    if (dx >= integer_triangle_bound || -dx >= integer_triangle_bound || dy >= integer_triangle_bound ||
        -dy >= integer_triangle_bound)
      return false;
    t[2 * k] = std::int64_t(dx), t[2 * k + 1] = std::int64_t(dy);
  }
  return true;
}
/// Plain vectors of rationals have no grid points.
inline bool grid_integer_triangle(const std::vector<Rational_point>&, const std::array<std::uint32_t, 3>&,
                                  Integer_triangle&) {
  return false;
}

/// The classes from the stored forms of a Mesh_vertices
/// (mesh_vertex_predicates.h); false when a vertex is a GMP point.
inline bool fixed_width_classes(const Mesh_vertices& v, const std::array<std::uint32_t, 3>& f, Triangle_classes& c) {
  return vertex_triangle_classes(v, f, c.orientation, c.angle);
}
/// Plain vectors of rationals have no fixed-width form.
inline bool fixed_width_classes(const std::vector<Rational_point>&, const std::array<std::uint32_t, 3>&,
                                Triangle_classes&) {
  return false;
}

/// Classes of grid triangles by shape (grid_shape_memo.h).
using Grid_classes_memo = Grid_shape_memo<Integer_triangle_classes>;

/// `Vertices`: std::vector<Rational_point> or Mesh_vertices (operator[]
/// gives the exact point). `memo`, if given: grid triangles' classes by
/// shape (one memo per thread).
template <class Vertices>
Triangle_classes classify_mesh_triangle(const Vertices& v, const Vertex_doubles& d,
                                        const std::array<std::uint32_t, 3>& f, Grid_classes_memo* memo = nullptr) {
  Triangle_classes c;
  // First in 128-bit integers (integer_triangle.h): exact, and it decides the
  // right angles that make Epick's filter fail and fall back to rationals.
  // Grid vertices need no conversion at all.
  Integer_triangle it;
  auto from_integers = [&] {
    const Integer_triangle_classes k = classes_of(it);
    c.orientation = k.orientation;
    c.angle = k.angle;
    return c;
  };
  if (grid_integer_triangle(v, f, it)) {
    if (!memo) return from_integers();
    const Integer_triangle_classes& k = memo->get(it, [](const Integer_triangle& t) { return classes_of(t); });
    c.orientation = k.orientation;
    c.angle = k.angle;
    return c;
  }
  if (!d.exact.empty() && d.exact[f[0]] && d.exact[f[1]] && d.exact[f[2]]) {
    if (to_integer_triangle({d.xy[f[0]][0], d.xy[f[0]][1], d.xy[f[1]][0], d.xy[f[1]][1], d.xy[f[2]][0],
                             d.xy[f[2]][1]},
                            it))
      return from_integers();
    using P = CGAL::Epick::Point_2;
    const std::array<P, 3> p{P(d.xy[f[0]][0], d.xy[f[0]][1]), P(d.xy[f[1]][0], d.xy[f[1]][1]),
                             P(d.xy[f[2]][0], d.xy[f[2]][1])};
    c.orientation = int(CGAL::orientation(p[0], p[1], p[2]));
    // CGAL::angle(a, o, b) is the angle at o: ACUTE = 1, RIGHT = 0, OBTUSE = -1.
    for (std::size_t i = 0; i < 3; ++i) c.angle[i] = -int(CGAL::angle(p[(i + 1) % 3], p[i], p[(i + 2) % 3]));
    return c;
  }
  // The stored forms in fixed width (no rational is built), else rationals.
  if (fixed_width_classes(v, f, c)) return c;
  const Rational_point a = v[f[0]], b = v[f[1]], e = v[f[2]];
  if (to_integer_triangle(a, b, e, it)) return from_integers();
  c.orientation = orientation(a, b, e);
  c.angle = {angle_kind(a, b, e), angle_kind(b, e, a), angle_kind(e, a, b)};
  return c;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
