// Theorem 1's border walk (exterior_test.h) in integers: the same answers as
// the rational reference, with no GMP.
//
// A contact of an input edge with side k of the parent P (the side from
// corner k to corner k + 1, walked counter-clockwise) is stored as its
// distance from corner k along the side, q + r / den with integers
// 0 <= r < den <= 2^62. A crossing of an edge with a side line has
// coordinate N / D with |N| < 2^126 and 0 < D <= 2^62 (grid coordinates are
// in [0, 2^62]), so the distance's numerator fits 128 bits; two fractional
// parts compare by r1 * den2 against r2 * den1 < 2^124. Contacts order by
// (side - start corner) mod 4 first, then by distance: the rational border
// parameter's order, shifted to start at the anchor.
#ifndef NONOBTUSE_INTERNAL_QUADTREE_BORDER_WALK_H
#define NONOBTUSE_INTERNAL_QUADTREE_BORDER_WALK_H

#include <nonobtuse/internal/quadtree/exterior_test.h>

#include <cassert>
#include <cstdint>

namespace nonobtuse {
namespace internal {

/// A point of P's border met by an input edge.
struct Border_stop {
  int side = 0;        ///< side of P, after moving a stop at the side's end to the next side's start
  std::int64_t q = 0;  ///< whole part of the distance from corner `side`
  std::int64_t r = 0, den = 1;
  std::int32_t edge = -1;
  enum At : std::uint8_t { interior, source, target } at = interior;  ///< where on the edge
};

/// Distance of grid point p from corner k of c along side k (p on that side's line).
inline std::int64_t side_distance(const Cell& c, int k, Grid_point p) {
  switch (k & 3) {
    case bottom:
      return p.x - c.xmin();
    case right:
      return p.y - c.ymin();
    case top:
      return c.xmax() - p.x;
    default:
      return c.ymax() - p.y;
  }
}

/// Is stop a before stop b on the counter-clockwise walk from corner `start`?
inline bool walks_before(const Border_stop& a, const Border_stop& b, int start) {
  const int sa = (a.side - start) & 3, sb = (b.side - start) & 3;
  if (sa != sb) return sa < sb;
  if (a.q != b.q) return a.q < b.q;
  return Int128(a.r) * b.den < Int128(b.r) * a.den;
}

/// Calls visit(stop) for every contact of edge e with side k of c: the
/// crossing of the side, or both ends of a stretch along it (the same points
/// as border_contacts). A contact at the side's end is reported as the start
/// of side k + 1. `corners` are c's corners 0, 1, 2, 3, 0.
template <class Visit>
void border_stops_on_side(const Cell& c, const Grid_point (&corners)[5], const Grid_domain& g, std::int32_t e, int k,
                          Visit&& visit) {
  const Grid_point a = g.edges[std::size_t(e)].source, b = g.edges[std::size_t(e)].target;
  const std::int64_t L = c.size();
  auto grid_stop = [&](std::int64_t d, Grid_point p) {
    Border_stop s;
    s.side = d == L ? ((k + 1) & 3) : k;
    s.q = d == L ? 0 : d;
    s.edge = e;
    s.at = p == a ? Border_stop::source : p == b ? Border_stop::target : Border_stop::interior;
    visit(s);
  };
  const Grid_point c0 = corners[k], c1 = corners[k + 1];
  // The edge's bounding box must meet the side (a cheap test before the orientations).
  if (std::max(c0.x, c1.x) < std::min(a.x, b.x) || std::min(c0.x, c1.x) > std::max(a.x, b.x) ||
      std::max(c0.y, c1.y) < std::min(a.y, b.y) || std::min(c0.y, c1.y) > std::max(a.y, b.y))
    return;
  const int oa = orientation(c0, c1, a), ob = orientation(c0, c1, b);
  if (oa == 0 && ob == 0) {
    const std::int64_t da = side_distance(c, k, a), db = side_distance(c, k, b);
    const std::int64_t lo = std::max<std::int64_t>(std::min(da, db), 0), hi = std::min(std::max(da, db), L);
    if (lo > hi) return;
    auto point = [&](std::int64_t d) {  // the grid point of the side line at distance d
      switch (k) {
        case bottom:
          return Grid_point{c.xmin() + d, c.ymin()};
        case right:
          return Grid_point{c.xmax(), c.ymin() + d};
        case top:
          return Grid_point{c.xmax() - d, c.ymax()};
        default:
          return Grid_point{c.xmin(), c.ymax() - d};
      }
    };
    grid_stop(lo, point(lo));
    grid_stop(hi, point(hi));
    return;
  }
  if (oa != 0 && oa == ob) return;
  if (oa == 0 || ob == 0) {
    const Grid_point p = oa == 0 ? a : b;
    const std::int64_t d = side_distance(c, k, p);
    if (d < 0 || d > L) return;
    grid_stop(d, p);
    return;
  }
  // A proper crossing of the side line at coordinate N / D along the side's axis.
  const bool horizontal = (k == bottom || k == top);
  const std::int64_t line = horizontal ? c0.y : c0.x;
  const std::int64_t au = horizontal ? a.x : a.y, av = horizontal ? a.y : a.x;
  const std::int64_t bu = horizontal ? b.x : b.y, bv = horizontal ? b.y : b.x;
  Int128 D = Int128(bv) - av;
  Int128 N = Int128(au) * D + (Int128(line) - av) * (Int128(bu) - au);
  if (D < 0) D = -D, N = -N;
  const std::int64_t lo = horizontal ? c.xmin() : c.ymin(), hi = lo + L;
  const Int128 num = (k == bottom || k == right) ? N - Int128(lo) * D : Int128(hi) * D - N;
  if (num < 0 || num > Int128(L) * D) return;
  Border_stop s;
  s.q = std::int64_t(num / D);
  s.r = std::int64_t(num % D);
  s.den = std::int64_t(D);
  s.side = k;
  if (s.q == L) s.side = (k + 1) & 3, s.q = 0;  // r == 0 here
  s.edge = e;
  visit(s);
}

/// c's corners 0, 1, 2, 3 and 0 again (side k runs from corners[k] to corners[k + 1]).
inline void border_corners(const Cell& c, Grid_point (&corners)[5]) {
  for (int k = 0; k < 5; ++k) corners[k] = c.corner(k);
}

/// Is direction d strictly on the domain side at the point of edge e that stop s names?
inline bool stop_direction_in_domain(const Grid_domain& g, const Border_stop& s, Grid_point d) {
  const std::size_t e = std::size_t(s.edge);
  if (s.at == Border_stop::source) return direction_in_vertex_sector(g, g.previous_edge(e), e, d);
  if (s.at == Border_stop::target) return direction_in_vertex_sector(g, e, g.next_edge(e), d);
  const Grid_edge& ge = g.edges[e];
  return cross_sign({ge.target.x - ge.source.x, ge.target.y - ge.source.y}, d) > 0;
}

/// Class of corner `corner` of P (not on the curve): walk the border
/// counter-clockwise from it to the first contact and look back. Integer
/// version of border_point_class_rational.
template <class Edges>
Quad_class border_point_class(const Cell& P, Quad_class P_border_class, const Grid_domain& g, const Edges& P_edges,
                              int corner) {
  Border_stop best;
  bool found = false;
  // An edge with both ends in the open square (the open square is convex)
  // misses the border: no stops, so no side tests. On coastlines most of a
  // deep parent's edges are such short ones.
  const std::int64_t xmin = P.xmin(), xmax = P.xmax(), ymin = P.ymin(), ymax = P.ymax();
  auto inside = [&](Grid_point p) { return xmin < p.x && p.x < xmax && ymin < p.y && p.y < ymax; };
  Grid_point corners[5];
  border_corners(P, corners);
  // Side by side in walk order: the sides from `corner` on. Side k's stops lie
  // on it or at the start of the next side, so once the sides up to the j-th
  // are done every stop up to the j-th side's end is known: a stop found on
  // them is the first one, and the later sides (usually three of four, each
  // with every edge of P) need no tests. Stops at one point can only be the
  // two edges at a vertex (the curve is simple), which name the same sector.
  for (int j = 0; j < 4 && !(found && ((best.side - corner) & 3) <= j); ++j) {
    const int k = (corner + j) & 3;
    for (std::int32_t e : P_edges) {
      const Grid_edge& ge = g.edges[std::size_t(e)];
      if (inside(ge.source) && inside(ge.target)) continue;
      border_stops_on_side(P, corners, g, e, k, [&](const Border_stop& s) {
        assert(!(s.side == corner && s.q == 0 && s.r == 0) && "the anchor is on the curve");
        // Prefer a vertex among stops at the same point: the vertex's sector decides there.
        if (!found || walks_before(s, best, corner) ||
            (best.at == Border_stop::interior && s.at != Border_stop::interior && !walks_before(best, s, corner))) {
          best = s;
          found = true;
        }
      });
    }
  }
  if (!found) return P_border_class;
  // The walk arrives along the stop's side, or along the previous side at a corner.
  const int side = (best.q == 0 && best.r == 0) ? ((best.side + 3) & 3) : best.side;
  const Grid_point fwd = side_direction(side);
  return stop_direction_in_domain(g, best, {-fwd.x, -fwd.y}) ? Quad_class::interior : Quad_class::exterior;
}

/// Is direction d from grid point b (on the curve) strictly on the domain side?
template <class Edges>
bool grid_direction_in_domain_at(const Grid_domain& g, const Edges& edges, Grid_point b, Grid_point d) {
  for (std::int32_t e : edges) {
    const Grid_edge& ge = g.edges[std::size_t(e)];
    if (ge.source == b) return direction_in_vertex_sector(g, g.previous_edge(std::size_t(e)), std::size_t(e), d);
    if (ge.target == b) return direction_in_vertex_sector(g, std::size_t(e), g.next_edge(std::size_t(e)), d);
  }
  for (std::int32_t e : edges) {
    const Grid_edge& ge = g.edges[std::size_t(e)];
    if (on_segment(ge.source, ge.target, b))
      return cross_sign({ge.target.x - ge.source.x, ge.target.y - ge.source.y}, d) > 0;
  }
  assert(false && "contact point on no listed edge");
  return false;
}

/// Class of a quad Q that edge e touches (meets the closed square) but no
/// edge enters, in O(1), without the walk. The open square is connected and
/// misses the curve, so one point decides, and the open segment from a point
/// b of e in the closed square to Q's centre c lies in the open square. If b
/// is a vertex (an end of e in the closed square), the direction c - b is
/// strictly inside or outside its domain sector (it is along no edge: that
/// edge would enter Q). Otherwise e meets the closed square only in interior
/// points of e, so e's line cannot enter the open square (the chord would
/// carry e's points into it) and c is strictly on the domain side of e or not.
inline Quad_class touched_quad_class(const Grid_domain& g, std::int32_t e, const Cell& Q) {
  const Grid_edge& ge = g.edges[std::size_t(e)];
  const Grid_point c = Q.center();
  if (Q.contains_closed(ge.source))
    return direction_in_vertex_sector(g, g.previous_edge(std::size_t(e)), std::size_t(e),
                                      {c.x - ge.source.x, c.y - ge.source.y})
               ? Quad_class::interior
               : Quad_class::exterior;
  if (Q.contains_closed(ge.target))
    return direction_in_vertex_sector(g, std::size_t(e), g.next_edge(std::size_t(e)),
                                      {c.x - ge.target.x, c.y - ge.target.y})
               ? Quad_class::interior
               : Quad_class::exterior;
  return orientation(ge.source, ge.target, c) > 0 ? Quad_class::interior : Quad_class::exterior;
}

/// Class of a child Q of P that no edge enters (Theorem 1, generalised).
/// Integer version of non_boundary_child_class_rational.
template <class Edges>
Quad_class non_boundary_child_class(const Cell& P, Quad_class P_border_class, const Grid_domain& g,
                                    const Edges& P_edges, const Cell& Q) {
  const int anchor = Q.anchor_corner();
  const Grid_point a = P.corner(anchor);
  for (std::int32_t e : P_edges) {
    const Grid_edge& ge = g.edges[std::size_t(e)];
    // The bounding box first: most edges are far from the anchor.
    if (a.x < std::min(ge.source.x, ge.target.x) || a.x > std::max(ge.source.x, ge.target.x) ||
        a.y < std::min(ge.source.y, ge.target.y) || a.y > std::max(ge.source.y, ge.target.y))
      continue;
    if (on_segment(ge.source, ge.target, a)) {
      // The anchor is on the curve: into Q along its diagonal, towards the corner opposite the anchor.
      const Grid_point o = Q.corner((anchor + 2) & 3);
      const Grid_point d{o.x > a.x ? 1 : -1, o.y > a.y ? 1 : -1};
      return grid_direction_in_domain_at(g, P_edges, a, d) ? Quad_class::interior : Quad_class::exterior;
    }
  }
  return border_point_class(P, P_border_class, g, P_edges, anchor);
}

}  // namespace internal
}  // namespace nonobtuse

#endif
