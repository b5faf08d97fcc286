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
#include <nonobtuse/internal/mesh/grid_shape_memo.h>
#include <nonobtuse/internal/mesh/round_to_doubles.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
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

/// The exponent std::frexp gives (x = m 2^e, 1/2 <= |m| < 1), read from
/// the bits of a normal double; frexp itself for the others.
inline int frexp_exponent(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  const int field = int((b >> 52) & 0x7ff);
  if (field != 0 && field != 0x7ff) return field - 1022;
  int e = 0;
  std::frexp(x, &e);
  return e;
}

/// What one triangle adds to the statistics.
struct Triangle_report {
  bool right = false;
  double min_angle = 180, max_angle = 0;
};

/// The angles of triangle f (reporting only) from the doubles p of its
/// vertices, on the side of 90 degrees its exact classes c say.
inline Triangle_report report_triangle(const Mesh_vertices& v, const std::array<std::uint32_t, 3>& f,
                                       const Triangle_classes& c,
                                       const std::array<const std::array<double, 2>*, 3>& p) {
  Triangle_report r;
  int rights = 0;
  c.verdict(&rights);
  r.right = rights > 0;
  for (std::size_t i = 0; i < 3; ++i) {
    double ang = 90;
    if (c.angle[i] != 0) {  // (a right angle is 90, decided exactly: no doubles needed)
      const auto& o = *p[i];
      const auto& a = *p[(i + 1) % 3];
      const auto& b = *p[(i + 2) % 3];
      double ux = a[0] - o[0], uy = a[1] - o[1], vx = b[0] - o[0], vy = b[1] - o[1];
      // Scaled by a power of two to unit size: coordinates of 1e300 or
      // 1e-300 would overflow or underflow the products below.
      const int e = frexp_exponent(std::max({std::abs(ux), std::abs(uy), std::abs(vx), std::abs(vy)}));
      const double power = e >= -1021 && e <= 1021 ? double_power_of_two(-e) : 0.0;
      ux = scaled(ux, -e, power), uy = scaled(uy, -e, power), vx = scaled(vx, -e, power), vy = scaled(vy, -e, power);
      // Every triangle has positive area (checked exactly); flat in doubles
      // means vertices closer than the doubles near them resolve (precision
      // 61 at 1e300): the differences from the exact coordinates instead.
      if (ux * vy - uy * vx == 0) exact_unit_differences(v, f[i], f[(i + 1) % 3], f[(i + 2) % 3], ux, uy, vx, vy);
      ang = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI;
      if (c.angle[i] < 0 && ang >= 90) ang = std::nextafter(90.0, 0.0);  // acute, decided exactly
      else if (c.angle[i] > 0 && ang <= 90) ang = std::nextafter(90.0, 180.0);  // obtuse, decided exactly
    }
    r.min_angle = std::min(r.min_angle, ang);
    r.max_angle = std::max(r.max_angle, ang);
  }
  return r;
}

/// Whether the integer x is exactly a double (at most 53 significant bits).
inline bool exactly_double(Int128 x) {
  if (x < (Int128(1) << 53) && x > -(Int128(1) << 53)) return true;  // (most: no bit count)
  unsigned __int128 m = x < 0 ? -static_cast<unsigned __int128>(x) : static_cast<unsigned __int128>(x);
  const std::uint64_t lo = std::uint64_t(m);
  m >>= lo != 0 ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(std::uint64_t(m >> 64));
  return m < (static_cast<unsigned __int128>(1) << 53);
}

/// Whether the doubles of grid vertex i are its exact world coordinates
/// (o + g) 2^e: o + g exactly a double, 2^e far from the ends of the double
/// range. Then, for a triangle of such vertices whose coordinate
/// differences are exactly doubles too, each double difference is the exact
/// difference (correct rounding of an exact result), and the angle values,
/// computed after scaling to unit size, are a function of its grid shape,
/// the same for the shape scaled by a power of two (the differences scale
/// exactly, and the scaling to unit size undoes it): grid_shape_memo.h's key.
inline bool exact_double_grid_vertex(const Mesh_vertices& v, std::size_t i) {
  Int128 ox, oy, x, y;
  if (!v.is_grid(i) || !v.integral_origin(0, ox) || !v.integral_origin(1, oy)) return false;
  const long e = v.unit_exponent();
  if (e < -900 || e > 900) return false;
  const Grid_point g = v.grid_point(i);
  return !__builtin_add_overflow(ox, Int128(g.x), &x) && !__builtin_add_overflow(oy, Int128(g.y), &y) &&
         exactly_double(x) && exactly_double(y);
}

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
  // Per vertex, once (not once per triangle): bit 0, moved by the rounding
  // (most need no search for their nearest pair); bit 1, exact_double_grid_vertex.
  std::vector<std::uint8_t> flags(mesh.vertices.size(), 0);
  round_to_doubles_detail::for_chunks(flags.size(), threads, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t i = begin; i < end; ++i) flags[i] = exact_double_grid_vertex(mesh.vertices, i) ? 2 : 0;
  });
  for (const auto& m : moved) flags[m.first] |= 1;
  auto nearest = [&](std::uint32_t v) -> const std::array<double, 2>& {
    if (!(flags[v] & 1)) return mesh.rounded_vertices[v];
    const auto it = std::lower_bound(moved.begin(), moved.end(), v,
                                     [](const auto& m, std::uint32_t u) { return m.first < u; });
    return it != moved.end() && it->first == v ? it->second : mesh.rounded_vertices[v];
  };
  // Angle classes exactly (classify_mesh_triangle.h, on the stored forms);
  // angle values from the nearest doubles, for reporting only.
  const Vertex_doubles no_doubles;
  // Grid triangles whose doubles and edge differences are exact
  // (exact_double_grid_vertex): their report is a function of the shape,
  // kept in a memo by shape (grid_shape_memo.h).
  auto shape_decides = [&](const std::array<std::uint32_t, 3>& f, Integer_triangle& t) {
    for (std::uint32_t v : f)
      if (flags[v] != 2) return false;
    if (!grid_integer_triangle(mesh.vertices, f, t)) return false;
    return exactly_double(t[2]) && exactly_double(t[3]) && exactly_double(t[4]) && exactly_double(t[5]) &&
           exactly_double(Int128(t[4]) - t[2]) && exactly_double(Int128(t[5]) - t[3]);
  };
  struct Chunk_result {
    std::size_t right_triangles = 0;
    double min_angle = 180, max_angle = 0;
  };
  const std::size_t nt = mesh.triangles.size();
  // Four tasks a thread (at least chunk_items triangles each): each task's
  // memo starts empty, and on ne50_afroeurasia 49 tasks of 2^14 triangles
  // computed 51k reports for about 3.5k shapes; the results are the same
  // for any chunking (see above).
  const std::size_t tasks = 4 * std::size_t(std::max(1u, threads));
  const std::size_t chunk = std::max(round_to_doubles_detail::chunk_items, (nt + tasks - 1) / tasks);
  std::vector<Chunk_result> results((nt + chunk - 1) / chunk);
  round_to_doubles_detail::for_chunks(nt, threads, [&](std::size_t begin, std::size_t end, std::size_t task) {
    Chunk_result r;  // (stored once at the end: the tasks' slots share cache lines)
    Grid_shape_memo<Triangle_report> memo;  // (each task its own)
    for (std::size_t t = begin; t < end; ++t) {
      const auto& f = mesh.triangles[t];
      const std::array<const std::array<double, 2>*, 3> p = {&nearest(f[0]), &nearest(f[1]), &nearest(f[2])};
      auto report = [&] { return report_triangle(mesh.vertices, f, classify_mesh_triangle(mesh.vertices, no_doubles, f), p); };
      Integer_triangle shape;
      const Triangle_report& q = shape_decides(f, shape) ? memo.get(shape, [&](const Integer_triangle&) { return report(); })
                                                         : report();
      r.right_triangles += q.right;
      r.min_angle = std::min(r.min_angle, q.min_angle);
      r.max_angle = std::max(r.max_angle, q.max_angle);
    }
    results[task] = r;
  }, chunk);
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
