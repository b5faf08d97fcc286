// From raw rings to the validated, oriented grid domain:
//   root square -> grid coordinates (dyadic check or snapping) -> exact
//   validation (sweep) -> roles from nesting -> orientation (outer CCW, holes CW).
#ifndef NONOBTUSE_INTERNAL_INPUT_PREPARE_DOMAIN_H
#define NONOBTUSE_INTERNAL_INPUT_PREPARE_DOMAIN_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/input/grid_domain.h>
#include <nonobtuse/internal/input/grid_frame.h>
#include <nonobtuse/internal/input/raw_domain.h>
#include <nonobtuse/internal/input/validate_rings.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nonobtuse {

/// Default quadtree depth limit: deep enough for double-precision input
/// snapped to 2^-40 plus acute-angle refinement, far below the grid's 62 bits.
constexpr int default_max_depth = 48;

struct Domain_options {
  /// Snap every vertex to the 2^-precision grid of the root square (see Grid_frame::snap_relative).
  std::optional<int> precision;
  /// Depth limit of the quadtree (<= max_supported_depth = 61); vertices needing more are an error.
  int max_depth = default_max_depth;
};

/// What snapping did. `max_displacement` is the largest coordinate change
/// max(|dx|, |dy|) in world units, exact.
struct Snap_report {
  bool snapped = false;
  int precision = 0;
  Rational max_displacement = 0;
  std::string worst_vertex;
  std::size_t moved_vertices = 0;
};

struct Prepared_domain {
  Grid_frame frame;
  Grid_domain grid;
  Snap_report snap;
  /// polygons[p] = {outer ring index, hole ring indices...} into grid.rings.
  std::vector<std::vector<std::size_t>> polygons;
};

namespace internal {

/// Even-odd test of a rational point (grid units) against a grid ring; -1 if on the ring.
/// `skip_by_y` false tests every edge in rationals (the reference the filter is tested against).
inline int rational_point_in_ring(const Rational& px, const Rational& py, const std::vector<Grid_point>& ring,
                                  bool skip_by_y = true) {
  // An edge whose y range misses py can neither hold the point nor cross its
  // ray. With the integers floor(py) and ceil(py), "py < m" is floor(py) < m
  // and "py > m" is ceil(py) > m for every integer m, so most edges are
  // skipped in int64 without a rational; the rest take the exact test below.
  // (If floor or ceil does not fit int64, no edge is skipped.)
  Mpz fy, cy;
  mpz_fdiv_q(fy.v, mpq_numref(py.get_mpq_t()), mpq_denref(py.get_mpq_t()));
  mpz_cdiv_q(cy.v, mpq_numref(py.get_mpq_t()), mpq_denref(py.get_mpq_t()));
  const bool filter = skip_by_y && mpz_fits_slong_p(fy.v) && mpz_fits_slong_p(cy.v);
  const std::int64_t floor_py = filter ? mpz_get_si(fy.v) : 0, ceil_py = filter ? mpz_get_si(cy.v) : 0;
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Grid_point a = ring[i], b = ring[(i + 1) % n];
    if (filter && (floor_py < std::min(a.y, b.y) || ceil_py > std::max(a.y, b.y))) continue;
    const Rational ax(a.x), ay(a.y), bx(b.x), by(b.y);
    const Rational cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    if (cross == 0 && std::min(ax, bx) <= px && px <= std::max(ax, bx) && std::min(ay, by) <= py &&
        py <= std::max(ay, by))
      return -1;
    // Half-open rule on y so vertices are counted once.
    if ((ay > py) != (by > py)) {
      // x of the crossing compared with px, without division: sign flips with (by - ay).
      const bool right = (by > ay) ? cross > 0 : cross < 0;
      if (right) inside = !inside;
    }
  }
  return inside ? 1 : 0;
}

/// A point in the file's coordinates, exactly: "(4, 4)", "(0.1, 1e999)", "(1/3 (about 0.33333333333333333), 2)".
inline std::string describe_world(const Rational_point& p) { return to_user_string(p); }

inline Prepared_domain prepare_domain(const Raw_domain& raw, const Domain_options& opt) {
  const std::string where = raw.source.empty() ? std::string() : raw.source + ": ";
  if (raw.rings.empty()) throw Domain_error(where + "the domain has no rings");
  if (opt.max_depth < 1 || opt.max_depth > max_supported_depth)
    throw Domain_error("max depth " + std::to_string(opt.max_depth) + " is outside 1.." +
                       std::to_string(max_supported_depth));
  if (opt.precision && (*opt.precision < 1 || *opt.precision > opt.max_depth))
    throw Domain_error("precision " + std::to_string(*opt.precision) + " is outside 1..max depth (" +
                       std::to_string(opt.max_depth) + "): --precision B needs --max-depth B or more (at most " +
                       std::to_string(max_supported_depth) + ")");
  for (std::size_t r = 0; r < raw.rings.size(); ++r)
    if (raw.rings[r].points.size() < 3)
      throw Domain_error(where + "ring " + std::to_string(r) + " has " + std::to_string(raw.rings[r].points.size()) +
                         " vertices; a ring needs at least 3");

  // The root rule reads only the bounding box: hand it the two corners, not a copy of every point.
  const Rational *xmin = &raw.rings[0].points[0].x, *xmax = xmin, *ymin = &raw.rings[0].points[0].y, *ymax = ymin;
  for (const auto& r : raw.rings)
    for (const Rational_point& p : r.points) {
      if (p.x < *xmin) xmin = &p.x;
      if (p.x > *xmax) xmax = &p.x;
      if (p.y < *ymin) ymin = &p.y;
      if (p.y > *ymax) ymax = &p.y;
    }

  Prepared_domain out;
  out.frame = Grid_frame::containing({{*xmin, *ymin}, {*xmax, *ymax}});
  const Grid_frame& f = out.frame;

  auto label = [&](std::size_t r, std::size_t i) {
    const auto& ring = raw.rings[r];
    std::string l =
        i < ring.labels.size() ? ring.labels[i] : "ring " + std::to_string(r) + " vertex " + std::to_string(i);
    return l + " at " + describe_world(ring.points[i]);
  };

  // Grid coordinates: exact dyadic check, or snapping.
  std::vector<std::vector<Grid_point>> rings(raw.rings.size());
  int vertex_depth = 0;
  Snap_report& snap = out.snap;
  if (opt.precision) {
    snap.snapped = true;
    snap.precision = *opt.precision;
  }
  for (std::size_t r = 0; r < raw.rings.size(); ++r) {
    for (std::size_t i = 0; i < raw.rings[r].points.size(); ++i) {
      const Rational_point& p = raw.rings[r].points[i];
      const Rational rx = f.relative_x(p.x), ry = f.relative_y(p.y);
      Grid_point g;
      if (opt.precision) {
        g = {Grid_frame::snap_relative(rx, *opt.precision), Grid_frame::snap_relative(ry, *opt.precision)};
        const Rational_point w = f.world(g);
        Rational d = w.x - p.x;
        if (d < 0) d = -d;
        Rational dy = w.y - p.y;
        if (dy < 0) dy = -dy;
        if (dy > d) d = dy;
        if (d > 0) ++snap.moved_vertices;
        if (snap.worst_vertex.empty() || d > snap.max_displacement) {
          snap.worst_vertex = label(r, i);
          snap.max_displacement = d;
        }
        vertex_depth = *opt.precision;
      } else {
        const long dx = Grid_frame::depth_of(rx), dy = Grid_frame::depth_of(ry);
        if (dx < 0 || dy < 0)
          throw Domain_error(where + label(r, i) + " is not dyadic relative to the root square (corner " +
                             describe_world({f.x0(), f.y0()}) + ", side 2^" + std::to_string(f.side_exponent()) +
                             "): no quad corner can hold it; rerun with a precision (--precision b) to snap "
                             "every vertex to the 2^-b grid");
        const long need = std::max(dx, dy);
        if (need > opt.max_depth)
          throw Depth_limit_error(where + label(r, i) + " needs quadtree depth " + std::to_string(need) +
                                  " to sit on a quad corner, above the depth limit " + std::to_string(opt.max_depth) +
                                  "; raise --max-depth (at most " + std::to_string(max_supported_depth) +
                                  ") or snap with --precision");
        vertex_depth = std::max(vertex_depth, int(need));
        g = {Grid_frame::grid_of_relative(rx), Grid_frame::grid_of_relative(ry)};
      }
      rings[r].push_back(g);
    }
  }

  const std::string snap_note =
      opt.precision ? "after snapping to the 2^-" + std::to_string(*opt.precision) + " grid of the root square, " : "";
  // Places the validator finds (crossings may be rational) are grid units; say them in the file's coordinates.
  auto place = [&](const Rational_point& grid_units) {
    return describe_world({f.world_x(grid_units.x), f.world_y(grid_units.y)});
  };
  Ring_nesting nesting;
  try {
    // Unsnapped, a label's coordinates are where the vertex is; snapped, the validator says where it went.
    nesting = validate_rings(rings, label, place, !opt.precision);
  } catch (const Domain_error& e) { throw Domain_error(where + snap_note + e.what()); }

  // Roles: declared roles must agree with the nesting; hole points must mark holes.
  const std::size_t n_rings = rings.size();
  // A declared hole must lie inside an odd number of rings; if it names its
  // polygon, directly inside that polygon's outer ring.
  std::vector<int> outer_of_polygon;
  for (std::size_t r = 0; r < n_rings; ++r)
    if (raw.rings[r].role == Raw_ring::Role::outer && raw.rings[r].polygon >= 0) {
      const std::size_t p = std::size_t(raw.rings[r].polygon);
      if (outer_of_polygon.size() <= p) outer_of_polygon.resize(p + 1, -1);
      outer_of_polygon[p] = int(r);
    }
  for (std::size_t r = 0; r < n_rings; ++r) {
    const Raw_ring& ring = raw.rings[r];
    const bool hole_by_nesting = nesting.depth[r] % 2 == 1;
    if (ring.role == Raw_ring::Role::hole) {
      int own = -1;
      if (ring.polygon >= 0 && std::size_t(ring.polygon) < outer_of_polygon.size())
        own = outer_of_polygon[std::size_t(ring.polygon)];
      if (!hole_by_nesting || (own >= 0 && nesting.parent[r] != own))
        throw Domain_error(where + "hole ring " + std::to_string(r) + " (first vertex " + label(r, 0) +
                           ") is not inside its outer ring" + (own >= 0 ? " " + std::to_string(own) : std::string()));
    }
    if (ring.role == Raw_ring::Role::outer && hole_by_nesting)
      throw Domain_error(where + "outer ring " + std::to_string(r) + " (first vertex " + label(r, 0) +
                         ") lies inside ring " + std::to_string(nesting.parent[r]) +
                         " without being in a hole: polygons must be disjoint");
  }
  const bool roles_by_nesting = std::all_of(raw.rings.begin(), raw.rings.end(),
                                            [](const Raw_ring& r) { return r.role == Raw_ring::Role::unknown; });
  if (roles_by_nesting && raw.hole_points_mark_holes) {
    // Triangle semantics: each nested ring is a hole only if a hole point marks it.
    std::vector<int> marked(n_rings, 0);
    for (const auto& hp : raw.hole_points) {
      const Rational gx = f.relative_x(hp.x) * internal::power_of_two(grid_bits);
      const Rational gy = f.relative_y(hp.y) * internal::power_of_two(grid_bits);
      int innermost = -1;
      for (std::size_t r = 0; r < n_rings; ++r) {
        const int in = rational_point_in_ring(gx, gy, rings[r]);
        if (in < 0)
          throw Domain_error(where + "hole point " + describe_world(hp) + " lies on ring " + std::to_string(r));
        if (in > 0 && (innermost < 0 || nesting.depth[r] > nesting.depth[std::size_t(innermost)])) innermost = int(r);
      }
      if (innermost < 0 || nesting.depth[std::size_t(innermost)] % 2 == 0)
        throw Domain_error(where + "hole point " + describe_world(hp) +
                           (innermost < 0 ? " lies outside every ring"
                                          : " lies inside the domain (innermost ring " + std::to_string(innermost) +
                                                " is an outer boundary)"));
      marked[std::size_t(innermost)] = 1;
    }
    for (std::size_t r = 0; r < n_rings; ++r)
      if (nesting.depth[r] % 2 == 1 && !marked[r])
        throw Domain_error(where + "ring " + std::to_string(r) + " (first vertex " + label(r, 0) +
                           ") lies inside ring " + std::to_string(nesting.parent[r]) +
                           " but no hole point marks it as a hole: internal interfaces (general PSLGs) are not "
                           "polygonal domains");
  }

  // Orientation and output.
  Grid_domain& g = out.grid;
  g.vertex_depth = vertex_depth;
  std::vector<int> polygon_of(n_rings, -1);
  for (std::size_t r = 0; r < n_rings; ++r)
    if (nesting.depth[r] % 2 == 0) {
      polygon_of[r] = int(out.polygons.size());
      out.polygons.push_back({r});
    }
  for (std::size_t r = 0; r < n_rings; ++r)
    if (nesting.depth[r] % 2 == 1) {
      polygon_of[r] = polygon_of[std::size_t(nesting.parent[r])];
      out.polygons[std::size_t(polygon_of[r])].push_back(r);
    }
  for (std::size_t r = 0; r < n_rings; ++r) {
    Grid_ring ring;
    ring.is_hole = nesting.depth[r] % 2 == 1;
    ring.polygon = polygon_of[r];
    ring.points = rings[r];
    for (std::size_t i = 0; i < rings[r].size(); ++i) ring.labels.push_back(label(r, i));
    // Orientation at the lexicographically smallest vertex is never collinear on a valid ring.
    const std::size_t n = ring.points.size();
    const std::size_t m = std::size_t(std::min_element(ring.points.begin(), ring.points.end()) - ring.points.begin());
    const int o = orientation(ring.points[(m + n - 1) % n], ring.points[m], ring.points[(m + 1) % n]);
    const bool ccw = o > 0;
    if (ccw == ring.is_hole) {  // outer must be CCW, holes CW
      std::reverse(ring.points.begin() + 1, ring.points.end());
      std::reverse(ring.labels.begin() + 1, ring.labels.end());
    }
    ring.first_edge = g.edges.size();
    for (std::size_t i = 0; i < n; ++i)
      g.edges.push_back({ring.points[i], ring.points[(i + 1) % n], std::int32_t(r), std::int32_t(i)});
    g.rings.push_back(std::move(ring));
  }
  return out;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
