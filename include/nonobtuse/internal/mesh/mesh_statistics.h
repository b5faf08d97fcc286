// The mesh part of Mesh_statistics (Exact_mesh_2.h), and the doubles every
// floating-point writer outputs: counts, right triangles and the angle
// range, after round_to_doubles has chosen the doubles.
//
// Exact where it is a decision: the class of every angle (acute, right,
// obtuse) comes from classify_mesh_triangle on the vertices' stored forms
// (integers for grid triangles, fixed-width arithmetic for the others,
// rationals only for GMP points). The angle values are reporting only: from
// the nearest doubles of the vertices, clamped to the side of 90 degrees the
// exact class says.
#ifndef NONOBTUSE_INTERNAL_MESH_MESH_STATISTICS_H
#define NONOBTUSE_INTERNAL_MESH_MESH_STATISTICS_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/mesh/classify_mesh_triangle.h>
#include <nonobtuse/internal/mesh/round_to_doubles.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace mesh_statistics_detail {

/// The differences a - o and b - o of mesh vertices, exactly, divided by
/// the largest of their absolute values, as doubles (for reporting an angle
/// whose doubles are too close to resolve it).
inline void exact_unit_differences(const Mesh_vertices& v, std::uint32_t o, std::uint32_t a, std::uint32_t b,
                                   double& ux, double& uy, double& vx, double& vy) {
  const Rational_point p = v[o], q = v[a], r = v[b];
  Rational d[4] = {q.x - p.x, q.y - p.y, r.x - p.x, r.y - p.y};
  Rational m = 0;
  for (const Rational& x : d) m = std::max(m, Rational(abs(x)));
  if (m == 0) return;
  ux = Rational(d[0] / m).get_d(), uy = Rational(d[1] / m).get_d(), vx = Rational(d[2] / m).get_d(),
  vy = Rational(d[3] / m).get_d();
}

/// x 2^k, correctly rounded: a product by the power of two when that is a
/// normal double (the same correctly rounded value, without a libm call).
inline double scaled(double x, int k, double power) { return power != 0 ? x * power : std::ldexp(x, k); }

}  // namespace mesh_statistics_detail

/// Fills vertices, triangles, right_triangles, min_angle, max_angle,
/// non_double_vertices and the two rounding counts of `s`, and
/// mesh.rounded_vertices (the writers' doubles). On `threads` threads, in
/// chunks of triangles with their own counts and angle range, combined in
/// chunk order: a count is a sum and the range a minimum and a maximum of
/// the same doubles, so every number is the one a single thread gives.
inline void compute_mesh_statistics(Exact_mesh_2& mesh, Mesh_statistics& s, unsigned threads = 1) {
  using namespace mesh_statistics_detail;
  s.vertices = mesh.vertices.size();
  s.triangles = mesh.triangles.size();
  s.right_triangles = 0;
  s.min_angle = 180;
  s.max_angle = 0;
  // The doubles every floating-point writer outputs, chosen once (round_to_doubles.h).
  // No array of nearest pairs: they are the writers' doubles except at the
  // few vertices the rounding moved (16 bytes a vertex less at this stage).
  Rounding_options ro;
  ro.keep_nearest = false;
  ro.threads = threads;
  Double_rounding dr = round_to_doubles(mesh, ro);
  s.non_double_vertices = dr.non_double_vertices;
  s.obtuse_after_rounding = dr.bad;
  s.obtuse_after_nearest_rounding = dr.bad_nearest;
  mesh.rounded_vertices = std::move(dr.xy);
  const auto& moved = dr.moved_nearest;
  std::vector<bool> is_moved(mesh.vertices.size(), false);  // 1 bit a vertex: most need no search
  for (const auto& m : moved) is_moved[m.first] = true;
  auto nearest = [&](std::uint32_t v) -> const std::array<double, 2>& {
    if (!is_moved[v]) return mesh.rounded_vertices[v];
    const auto it = std::lower_bound(moved.begin(), moved.end(), v,
                                     [](const auto& m, std::uint32_t u) { return m.first < u; });
    return it != moved.end() && it->first == v ? it->second : mesh.rounded_vertices[v];
  };
  // Angle classes exactly (classify_mesh_triangle.h, on the stored forms);
  // angle values from the nearest doubles, for reporting only.
  const Vertex_doubles no_doubles;
  struct Chunk_result {
    std::size_t right_triangles = 0;
    double min_angle = 180, max_angle = 0;
  };
  const std::size_t nt = mesh.triangles.size();
  std::vector<Chunk_result> results((nt + round_to_doubles_detail::chunk_items - 1) / round_to_doubles_detail::chunk_items);
  round_to_doubles_detail::for_chunks(nt, threads, [&](std::size_t begin, std::size_t end, std::size_t task) {
    Chunk_result& r = results[task];
    for (std::size_t t = begin; t < end; ++t) {
      const auto& f = mesh.triangles[t];
      const Triangle_classes c = classify_mesh_triangle(mesh.vertices, no_doubles, f);
      int rights = 0;
      c.verdict(&rights);
      r.right_triangles += rights > 0;
      const std::array<const std::array<double, 2>*, 3> p = {&nearest(f[0]), &nearest(f[1]), &nearest(f[2])};
      for (std::size_t i = 0; i < 3; ++i) {
        const auto& o = *p[i];
        const auto& a = *p[(i + 1) % 3];
        const auto& b = *p[(i + 2) % 3];
        double ux = a[0] - o[0], uy = a[1] - o[1], vx = b[0] - o[0], vy = b[1] - o[1];
        // Scaled by a power of two to unit size: coordinates of 1e300 or
        // 1e-300 would overflow or underflow the products below.
        int e = 0;
        std::frexp(std::max({std::abs(ux), std::abs(uy), std::abs(vx), std::abs(vy)}), &e);
        const double power = e >= -1021 && e <= 1021 ? std::ldexp(1.0, -e) : 0.0;
        ux = scaled(ux, -e, power), uy = scaled(uy, -e, power), vx = scaled(vx, -e, power), vy = scaled(vy, -e, power);
        // Every triangle has positive area (checked exactly); flat in doubles
        // means vertices closer than the doubles near them resolve (precision
        // 61 at 1e300): the differences from the exact coordinates instead.
        if (ux * vy - uy * vx == 0)
          exact_unit_differences(mesh.vertices, f[i], f[(i + 1) % 3], f[(i + 2) % 3], ux, uy, vx, vy);
        double ang = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI;
        if (c.angle[i] == 0) ang = 90;
        else if (c.angle[i] < 0 && ang >= 90) ang = std::nextafter(90.0, 0.0);  // acute, decided exactly
        else if (c.angle[i] > 0 && ang <= 90) ang = std::nextafter(90.0, 180.0);  // obtuse, decided exactly
        r.min_angle = std::min(r.min_angle, ang);
        r.max_angle = std::max(r.max_angle, ang);
      }
    }
  });
  for (const Chunk_result& r : results) {
    s.right_triangles += r.right_triangles;
    s.min_angle = std::min(s.min_angle, r.min_angle);
    s.max_angle = std::max(s.max_angle, r.max_angle);
  }
  if (s.triangles == 0) s.min_angle = 0;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
