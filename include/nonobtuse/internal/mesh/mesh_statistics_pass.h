// Quadtree_mesher_2's statistics of the finished mesh: the doubles every
// floating-point writer outputs (round_to_doubles.h), the triangles that
// rounding makes obtuse, and the angle range: classes decided exactly
// (classify_mesh_triangle.h), values from doubles for reporting only.
// The class first, outside the guard: included on its own, this file then
// comes back through Quadtree_mesher_2.h's list of definitions.
#include <nonobtuse/Quadtree_mesher_2.h>
#ifndef NONOBTUSE_INTERNAL_MESH_MESH_STATISTICS_PASS_H
#define NONOBTUSE_INTERNAL_MESH_MESH_STATISTICS_PASS_H

#include <nonobtuse/internal/mesh/classify_mesh_triangle.h>
#include <nonobtuse/internal/mesh/round_to_doubles.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace nonobtuse {

template <class Traits>
void Quadtree_mesher_2<Traits>::compute_statistics() {
  Mesh_statistics& s = stats_;
  s.vertices = mesh_.vertices.size();
  s.triangles = mesh_.triangles.size();
  s.max_depth = qt_->statistics().max_depth;
  s.right_triangles = 0;
  s.min_angle = 180;
  s.max_angle = 0;
  // The doubles every floating-point writer outputs, chosen once (round_to_doubles.h).
  // No array of nearest pairs: they are the writers' doubles except at the
  // few vertices the rounding moved (16 bytes a vertex less at this stage).
  internal::Rounding_options ro;
  ro.keep_nearest = false;
  internal::Double_rounding dr = internal::round_to_doubles(mesh_, ro);
  s.non_double_vertices = dr.non_double_vertices;
  s.obtuse_after_rounding = dr.bad;
  s.obtuse_after_nearest_rounding = dr.bad_nearest;
  mesh_.rounded_vertices = std::move(dr.xy);
  const auto& moved = dr.moved_nearest;
  auto nearest = [&](std::uint32_t v) -> const std::array<double, 2>& {
    const auto it =
        std::lower_bound(moved.begin(), moved.end(), v, [](const auto& m, std::uint32_t u) { return m.first < u; });
    return it != moved.end() && it->first == v ? it->second : mesh_.rounded_vertices[v];
  };
  // Angle classes exactly (classify_mesh_triangle.h: integers for grid
  // triangles, rationals otherwise; the non-grid vertices are as good as
  // never exactly doubles); angle values from the nearest doubles, for
  // reporting only.
  const internal::Vertex_doubles no_doubles;
  for (const auto& f : mesh_.triangles) {
    const internal::Triangle_classes c = internal::classify_mesh_triangle(mesh_.vertices, no_doubles, f);
    int rights = 0;
    c.verdict(&rights);
    s.right_triangles += rights > 0;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& o = nearest(f[i]);
      const auto& a = nearest(f[(i + 1) % 3]);
      const auto& b = nearest(f[(i + 2) % 3]);
      double ux = a[0] - o[0], uy = a[1] - o[1], vx = b[0] - o[0], vy = b[1] - o[1];
      // Scaled by a power of two to unit size: coordinates of 1e300 or
      // 1e-300 would overflow or underflow the products below.
      int e = 0;
      std::frexp(std::max({std::abs(ux), std::abs(uy), std::abs(vx), std::abs(vy)}), &e);
      ux = std::ldexp(ux, -e), uy = std::ldexp(uy, -e), vx = std::ldexp(vx, -e), vy = std::ldexp(vy, -e);
      // Every triangle has positive area (checked exactly); flat in doubles
      // means vertices closer than the doubles near them resolve (precision
      // 61 at 1e300): the differences from the exact coordinates instead.
      if (ux * vy - uy * vx == 0) exact_unit_differences(f[i], f[(i + 1) % 3], f[(i + 2) % 3], ux, uy, vx, vy);
      double ang = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI;
      if (c.angle[i] == 0) ang = 90;
      else if (c.angle[i] < 0 && ang >= 90) ang = std::nextafter(90.0, 0.0);    // acute, decided exactly
      else if (c.angle[i] > 0 && ang <= 90) ang = std::nextafter(90.0, 180.0);  // obtuse, decided exactly
      s.min_angle = std::min(s.min_angle, ang);
      s.max_angle = std::max(s.max_angle, ang);
    }
  }
  if (s.triangles == 0) s.min_angle = 0;
}

/// The differences a - o and b - o of mesh vertices, exactly, divided by
/// the largest of their absolute values, as doubles (for reporting an angle).
template <class Traits>
void Quadtree_mesher_2<Traits>::exact_unit_differences(std::uint32_t o, std::uint32_t a, std::uint32_t b, double& ux,
                                                       double& uy, double& vx, double& vy) const {
  const Rational_point &p = mesh_.vertices[o], &q = mesh_.vertices[a], &r = mesh_.vertices[b];
  Rational d[4] = {q.x - p.x, q.y - p.y, r.x - p.x, r.y - p.y};
  Rational m = 0;
  for (const Rational& x : d) m = std::max(m, Rational(abs(x)));
  if (m == 0) return;
  ux = Rational(d[0] / m).get_d(), uy = Rational(d[1] / m).get_d(), vx = Rational(d[2] / m).get_d(),
  vy = Rational(d[3] / m).get_d();
}

}  // namespace nonobtuse

#endif
