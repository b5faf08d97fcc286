// The subdivision conditions of paper section 3, decided exactly on the grid.
//
//  Vertex condition: an input vertex in the closed quad is not one of its corners.
//  Edge condition:   two edges properly intersect the quad, their domain
//                    half-planes meet inside it, and they are not a two-edge
//                    case; section 3.2's simplification: three or more edges
//                    properly intersecting always subdivide.
//  Balance condition lives in the tree (it needs neighbours).
//
// Every set is open: a quad is the open square, a domain half-plane the open
// side to the LEFT of its directed edge. A reflex vertex at a corner whose two
// edges enter the quad has half-planes meeting only at that corner, so the
// quad is not subdivided (with closed sets it would be, forever).
#ifndef NONOBTUSE_INTERNAL_QUADTREE_CONDITIONS_H
#define NONOBTUSE_INTERNAL_QUADTREE_CONDITIONS_H

#include <nonobtuse/internal/input/grid_domain.h>
#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/quadtree/cell.h>

#include <cstddef>
#include <vector>

namespace nonobtuse {
namespace internal {

/// An input vertex (source of edge `edge`) inside the closed quad but not at a corner, or -1.
inline long vertex_condition(const Cell& c, const Grid_domain& d, const std::vector<std::int32_t>& closed_edges) {
  for (std::int32_t e : closed_edges) {
    const Grid_edge& g = d.edges[std::size_t(e)];
    for (Grid_point v : {g.source, g.target})
      if (c.contains_closed(v) && !c.is_corner(v)) return v == g.source ? long(e) : long(d.next_edge(std::size_t(e)));
  }
  return -1;
}

/// Shared vertex of two edges of the same ring, oriented: `in` arrives at it, `out` leaves it.
struct Shared_vertex {
  bool exists = false;
  std::size_t in = 0, out = 0;
  Grid_point v;
};

inline Shared_vertex shared_vertex(const Grid_domain& d, std::size_t e, std::size_t f) {
  Shared_vertex s;
  if (d.next_edge(e) == f) s = {true, e, f, d.edges[e].target};
  else if (d.next_edge(f) == e) s = {true, f, e, d.edges[f].target};
  return s;
}

/// Is the domain angle at the shared vertex acute (strictly below 90 degrees)?
/// The domain sector runs counter-clockwise from the outgoing to the reversed incoming edge.
inline bool acute_domain_angle(const Grid_domain& d, const Shared_vertex& s) {
  const Grid_point u = d.edges[s.in].source, w = d.edges[s.out].target;
  return orientation(s.v, w, u) > 0 && dot_sign(s.v, w, u) > 0;
}

/// Paper Definition 1: two edges meeting at a corner of the quad with an acute domain angle.
inline bool is_two_edge_case(const Cell& c, const Grid_domain& d, std::size_t e, std::size_t f) {
  const Shared_vertex s = shared_vertex(d, e, f);
  return s.exists && c.is_corner(s.v) && acute_domain_angle(d, s);
}

/// Do the open domain half-planes of edges e and f meet inside the open square?
/// Clips the closed square by both closed half-planes (exact rationals) and asks
/// for positive area: open convex sets meet iff their closures overlap in area.
inline bool half_planes_meet_in(const Cell& c, const Grid_edge& e, const Grid_edge& f) {
  std::vector<Rational_point> poly;
  for (int k = 0; k < 4; ++k) {
    const Grid_point p = c.corner(k);
    poly.push_back({Rational(p.x), Rational(p.y)});
  }
  for (const Grid_edge* g : {&e, &f}) {
    const Rational ax(g->source.x), ay(g->source.y);
    const Rational dx(g->target.x - g->source.x), dy(g->target.y - g->source.y);
    auto side = [&](const Rational_point& p) -> Rational { return dx * (p.y - ay) - dy * (p.x - ax); };
    std::vector<Rational_point> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Rational_point& P = poly[i];
      const Rational_point& Q = poly[(i + 1) % poly.size()];
      const Rational fp = side(P), fq = side(Q);
      if (fp >= 0) out.push_back(P);
      if ((fp > 0 && fq < 0) || (fp < 0 && fq > 0)) {
        const Rational t = fp / (fp - fq);
        out.push_back({P.x + t * (Q.x - P.x), P.y + t * (Q.y - P.y)});
      }
    }
    poly.swap(out);
    if (poly.size() < 3) return false;
  }
  Rational area2 = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Rational_point& P = poly[i];
    const Rational_point& Q = poly[(i + 1) % poly.size()];
    area2 += P.x * Q.y - P.y * Q.x;
  }
  return area2 > 0;
}

/// Why a quad must be subdivided (for the depth-limit message and statistics).
struct Split_reason {
  enum Kind { none, vertex, edge_pair, too_many_edges } kind = none;
  long a = -1, b = -1, c = -1;  ///< vertex: edge whose source is the vertex; edges otherwise
};

}  // namespace internal
}  // namespace nonobtuse

#endif
