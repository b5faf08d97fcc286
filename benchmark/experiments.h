// The measurements behind doc/experiments.md (issue 12), shared by the
// experiments program and test/test_experiments.cpp. Benchmark code, not part
// of the library: it reads the public quadtree and mesh, never edits them.
//
//   two_edge_corners      the input vertices at which two-edge leaves sit
//   section7_bounds       b, f' (Definition 10), theta (Definition 9), the
//                         cone widths of Lemma 5 and the levels Lemmas 4 and 5 allow
//   precision_row         one point of the vertices-against-precision sweep
//   linear_fit            least squares, for the "essentially linear" claim
//
// Every verdict is exact: feature distances are compared as exact squared
// rationals, angles are classified by integer signs on the grid, and the
// floor(log2(.)) of Lemmas 4 and 5 is taken on exact rationals. Doubles give
// the degrees and distances that are printed, and a first filter for the
// nearest pairs (see smallest_feature).
#ifndef NONOBTUSE_BENCHMARK_EXPERIMENTS_H
#define NONOBTUSE_BENCHMARK_EXPERIMENTS_H

#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/input/grid_frame.h>
#include <nonobtuse/internal/mesh/check_mesh.h>
#include <nonobtuse/io/read_domain.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace experiments {

using nonobtuse::Grid_domain;
using nonobtuse::Grid_point;
using nonobtuse::Quadtree_2;
using nonobtuse::Rational;
using nonobtuse::Rational_point;

// ---------------------------------------------------------------- two-edge cases

struct Two_edge_corner {
  Grid_point vertex;       ///< the input vertex (grid units)
  std::size_t leaves = 0;  ///< two-edge leaves at it (one per quadrant it fills)
};

/// The distinct input vertices at which the quadtree has two-edge leaves
/// (paper Definition 1): the statistics count leaves, the paper counts cases.
inline std::vector<Two_edge_corner> two_edge_corners(const Quadtree_2& qt) {
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> at;
  for (std::int32_t n : qt.leaves()) {
    const nonobtuse::Quad_node& q = qt.node(n);
    if (q.kind != nonobtuse::Boundary_kind::two_edge_case) continue;
    const auto s = nonobtuse::internal::shared_vertex(qt.domain(), std::size_t(q.edges[0]), std::size_t(q.edges[1]));
    ++at[{s.v.x, s.v.y}];
  }
  std::vector<Two_edge_corner> out;
  for (const auto& [p, k] : at) out.push_back({Grid_point{p.first, p.second}, k});
  return out;
}

// ---------------------------------------------------------------- exact helpers

using I128 = __int128;

/// floor(log2(r)) for a rational r > 0, exact.
inline long floor_log2(const Rational& r) {
  const long c = nonobtuse::internal::ceil_log2(r);
  return nonobtuse::internal::power_of_two(c) == r ? c : c - 1;
}

/// floor(log2(sqrt(q) / sqrt(2))) for q = a length squared, exact: with
/// k = floor(log2(q / 2)), log2(sqrt(q/2)) lies in [k/2, (k+1)/2), whose floor is floor(k/2).
inline long floor_log2_of_root_over_sqrt2(const Rational& q) {
  const long k = floor_log2(q / 2);
  return k >= 0 ? k / 2 : -((-k + 1) / 2);
}

/// Grid coordinate as a rational in units of the root side.
inline Rational rel(std::int64_t g) { return Rational(g) * nonobtuse::internal::power_of_two(-nonobtuse::grid_bits); }
inline double reld(std::int64_t g) { return std::ldexp(double(g), -nonobtuse::grid_bits); }

/// Squared distance from p to segment ab, exact, in root units.
inline Rational point_segment2(Grid_point p, Grid_point a, Grid_point b) {
  const Rational px = rel(p.x), py = rel(p.y), ax = rel(a.x), ay = rel(a.y), bx = rel(b.x), by = rel(b.y);
  const Rational dx = bx - ax, dy = by - ay;
  const Rational len2 = dx * dx + dy * dy;
  Rational t = ((px - ax) * dx + (py - ay) * dy) / len2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const Rational cx = ax + t * dx - px, cy = ay + t * dy - py;
  return cx * cx + cy * cy;
}

inline double point_segment2_d(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  double t = ((px - ax) * dx + (py - ay) * dy) / len2;
  t = std::clamp(t, 0.0, 1.0);
  const double cx = ax + t * dx - px, cy = ay + t * dy - py;
  return cx * cx + cy * cy;
}

/// The longest binary expansion of a vertex relative to the root square:
/// the digits its coordinates really use. (Grid_domain::vertex_depth is the
/// precision itself for a snapped domain, an upper bound.)
inline int digits_used(const Grid_domain& g) {
  int out = 0;
  for (const auto& r : g.rings)
    for (const Grid_point& p : r.points)
      for (std::int64_t c : {p.x, p.y})
        if (c != 0) out = std::max(out, nonobtuse::grid_bits - __builtin_ctzll(static_cast<unsigned long long>(c)));
  return out;
}

// ---------------------------------------------------------------- section 7

struct Section7_bounds {
  int b = 0;                      ///< longest binary expansion of a vertex (digits_used)
  Rational feature2;              ///< f'^2 (Definition 10), root side = 1
  double feature = 0;             ///< f', for printing
  std::string feature_what;       ///< "vertices" or "edges"
  long f = 0;                     ///< floor(log2(f' / sqrt 2))
  std::size_t acute = 0;          ///< acute interior angles
  std::size_t acute_straddling = 0;
  std::size_t theta_vertices = 0; ///< acute angles straddling neither axis (two-edge candidates)
  double theta_deg = 90;          ///< the smallest of them (90 if none: theta does not exist)
  Rational cone_width;            ///< d' of Lemma 5: the smallest cone width at distance 1, over those vertices
  double cone_width_d = 0;
  long d = 0;                     ///< floor(log2(d' / sqrt 2))
  long lemma4_level = 0;          ///< deepest level Lemma 4 allows: side >= min(2^-b, 2^f)
  long lemma5_level = 0;          ///< Lemma 5 as stated: side >= min(2^(d-b), 2^(d+f)); = lemma4_level without theta
  /// Lemma 5 with d capped at 0: a two-edge case can only weaken Lemma 4's
  /// bound. As stated, a wide cone (d' >= 2 sqrt 2, d > 0) would make the
  /// bound stronger than Lemma 4's, even shallower than b, which the vertex
  /// condition alone reaches: see doc/experiments.md.
  long lemma5_capped_level = 0;
  long allowed_level() const { return lemma5_capped_level; }
};

/// Definition 10 by brute force over vertex pairs and non-adjacent edge pairs:
/// a double pass finds the nearest distance m, then every pair within
/// m + 2^-40 (root units; far above the doubles' error for coordinates in
/// [0, 1], and far below any feature of the domains measured) is evaluated
/// exactly. The minimum of the exact values is f'^2.
inline void smallest_feature(const Grid_domain& g, Section7_bounds& out) {
  std::vector<Grid_point> v;
  for (const auto& r : g.rings) v.insert(v.end(), r.points.begin(), r.points.end());
  const std::size_t n = v.size(), m = g.edges.size();
  std::vector<double> vx(n), vy(n);
  for (std::size_t i = 0; i < n; ++i) vx[i] = reld(v[i].x), vy[i] = reld(v[i].y);
  auto edge_d = [&](std::size_t e, std::size_t f) {
    const auto &E = g.edges[e], &F = g.edges[f];
    const double ax = reld(E.source.x), ay = reld(E.source.y), bx = reld(E.target.x), by = reld(E.target.y);
    const double cx = reld(F.source.x), cy = reld(F.source.y), dx = reld(F.target.x), dy = reld(F.target.y);
    return std::min({point_segment2_d(ax, ay, cx, cy, dx, dy), point_segment2_d(bx, by, cx, cy, dx, dy),
                     point_segment2_d(cx, cy, ax, ay, bx, by), point_segment2_d(dx, dy, ax, ay, bx, by)});
  };
  auto adjacent = [&](std::size_t e, std::size_t f) {
    return g.next_edge(e) == f || g.next_edge(f) == e;
  };
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = vx[i] - vx[j], dy = vy[i] - vy[j];
      best = std::min(best, dx * dx + dy * dy);
    }
  for (std::size_t e = 0; e < m; ++e)
    for (std::size_t f = e + 1; f < m; ++f)
      if (!adjacent(e, f)) best = std::min(best, edge_d(e, f));
  const double keep = std::pow(std::sqrt(best) + std::ldexp(1.0, -40), 2);
  bool have = false;
  auto offer = [&](const Rational& q, const char* what) {
    if (!have || q < out.feature2) out.feature2 = q, out.feature_what = what, have = true;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = vx[i] - vx[j], dy = vy[i] - vy[j];
      if (dx * dx + dy * dy > keep) continue;
      const Rational ex = rel(v[i].x) - rel(v[j].x), ey = rel(v[i].y) - rel(v[j].y);
      offer(ex * ex + ey * ey, "two vertices");
    }
  for (std::size_t e = 0; e < m; ++e)
    for (std::size_t f = e + 1; f < m; ++f) {
      if (adjacent(e, f) || edge_d(e, f) > keep) continue;
      const auto &E = g.edges[e], &F = g.edges[f];
      for (const Rational& q :
           {point_segment2(E.source, F.source, F.target), point_segment2(E.target, F.source, F.target),
            point_segment2(F.source, E.source, E.target), point_segment2(F.target, E.source, E.target)})
        offer(q, "two edges");
    }
  out.feature = std::sqrt(out.feature2.get_d());
  out.f = floor_log2_of_root_over_sqrt2(out.feature2);
}

/// Definition 9 and Lemma 5 at every vertex, by integer signs on the grid.
/// The interior angle at v (domain on the left of every edge) sweeps
/// counter-clockwise from the direction to the next vertex, u, to the
/// direction to the previous one, w. It is acute iff cross(u, w) > 0 and
/// dot(u, w) > 0; it straddles an axis iff an axis direction a lies strictly
/// inside: cross(u, a) > 0 and cross(a, w) > 0 (a ray along an edge is on the
/// boundary, not interior).
inline void angles_and_cones(const Grid_domain& g, Section7_bounds& out) {
  bool have_cone = false;
  for (const auto& r : g.rings) {
    const std::size_t n = r.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Grid_point v = r.points[i], next = r.points[(i + 1) % n], prev = r.points[(i + n - 1) % n];
      const I128 ux = next.x - v.x, uy = next.y - v.y, wx = prev.x - v.x, wy = prev.y - v.y;
      const I128 cross = ux * wy - uy * wx, dot = ux * wx + uy * wy;
      if (!(cross > 0 && dot > 0)) continue;
      ++out.acute;
      const I128 axes[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
      bool straddles = false;
      for (const auto& a : axes) straddles = straddles || (ux * a[1] - uy * a[0] > 0 && a[0] * wy - a[1] * wx > 0);
      if (straddles) {
        ++out.acute_straddling;
        continue;
      }
      ++out.theta_vertices;
      const double deg = std::atan2(double(cross), double(dot)) * 180.0 / M_PI;
      out.theta_deg = std::min(out.theta_deg, deg);
      // Lemma 5: widths of the cone at x-distance 1 (both arms cross the
      // vertical line there: |uy/ux - wy/wx|) and at y-distance 1; an arm on
      // an axis never meets the line parallel to it, so that width is absent.
      std::vector<Rational> widths;
      auto ratio = [](std::int64_t a, std::int64_t b) {
        Rational r{mpz_class(static_cast<long>(a)), mpz_class(static_cast<long>(b))};
        r.canonicalize();
        return r;
      };
      const std::int64_t Ux = next.x - v.x, Uy = next.y - v.y, Wx = prev.x - v.x, Wy = prev.y - v.y;
      if (Ux != 0 && Wx != 0) widths.push_back(abs(ratio(Uy, Ux) - ratio(Wy, Wx)));
      if (Uy != 0 && Wy != 0) widths.push_back(abs(ratio(Ux, Uy) - ratio(Wx, Wy)));
      for (const Rational& w : widths) {
        if (!have_cone || w < out.cone_width) out.cone_width = w, have_cone = true;
      }
    }
  }
  if (have_cone) {
    out.cone_width_d = out.cone_width.get_d();
    out.d = floor_log2_of_root_over_sqrt2(out.cone_width * out.cone_width);
  }
}

inline Section7_bounds section7_bounds(const Grid_domain& g) {
  Section7_bounds out;
  out.b = digits_used(g);
  smallest_feature(g, out);
  angles_and_cones(g, out);
  out.lemma4_level = std::max<long>(out.b, -out.f);
  out.lemma5_level = out.theta_vertices ? std::max<long>(out.b - out.d, -(out.d + out.f)) : out.lemma4_level;
  const long dc = std::min<long>(out.d, 0);
  out.lemma5_capped_level = out.theta_vertices ? std::max<long>(out.b - dc, -(dc + out.f)) : out.lemma4_level;
  return out;
}

// ---------------------------------------------------------------- precision sweep

struct Precision_row {
  int b = 0;
  bool valid = false;
  std::string why;  ///< when not valid: the domain error (snapping merged or crossed something)
  std::size_t vertices = 0, triangles = 0, leaves = 0, two_edge_leaves = 0;
  int max_depth = 0;
  int vertex_depth = 0;  ///< digits the snapped vertices really use (<= b)
  bool checked = false;  ///< check_mesh passed
  double ms = 0;
};

/// Snap to b binary digits of the root square, mesh (verified), check exactly.
inline Precision_row precision_row(const nonobtuse::Raw_domain& raw, int b) {
  Precision_row row;
  row.b = b;
  nonobtuse::Domain_options o;
  o.precision = b;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const nonobtuse::Polygonal_domain_2<> domain(raw, o);
    const nonobtuse::Quadtree_mesher_2 mesher(domain);
    row.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    row.valid = true;
    row.vertices = mesher.mesh().number_of_vertices();
    row.triangles = mesher.mesh().number_of_triangles();
    row.leaves = mesher.quadtree().statistics().leaves;
    row.two_edge_leaves = mesher.quadtree().statistics().two_edge;
    row.max_depth = mesher.quadtree().statistics().max_depth;
    row.vertex_depth = digits_used(domain.grid());
    row.checked = nonobtuse::check_mesh(mesher.mesh(), mesher.rings()).ok;
  } catch (const nonobtuse::Error& e) {
    row.why = e.what();
  }
  return row;
}

// ---------------------------------------------------------------- fits

struct Linear_fit {
  double slope = 0, intercept = 0, r2 = 0;
  double max_residual_share = 0;  ///< largest |residual| / largest y
  std::size_t n = 0;
};

/// Least squares y = intercept + slope * x (reporting only).
inline Linear_fit linear_fit(const std::vector<double>& x, const std::vector<double>& y) {
  Linear_fit f;
  f.n = x.size();
  if (f.n < 2) return f;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < f.n; ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double nn = double(f.n);
  f.slope = (nn * sxy - sx * sy) / (nn * sxx - sx * sx);
  f.intercept = (sy - f.slope * sx) / nn;
  const double mean = sy / nn;
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    const double p = f.intercept + f.slope * x[i];
    ss_res += (y[i] - p) * (y[i] - p);
    ss_tot += (y[i] - mean) * (y[i] - mean);
    f.max_residual_share = std::max(f.max_residual_share, std::abs(y[i] - p));
  }
  const double top = *std::max_element(y.begin(), y.end());
  if (top > 0) f.max_residual_share /= top;
  f.r2 = ss_tot > 0 ? 1 - ss_res / ss_tot : 1;
  return f;
}

}  // namespace experiments

#endif
