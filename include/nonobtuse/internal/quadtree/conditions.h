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
#include <nonobtuse/internal/quadtree/wide_product.h>

#include <cstddef>
#include <vector>

namespace nonobtuse {
namespace internal {

/// An input vertex (source of edge `edge`) inside the closed quad but not at a corner, or -1.
template <class Edges>
long vertex_condition(const Cell& c, const Grid_domain& d, const Edges& closed_edges) {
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
/// A = open square and open half-plane of e is convex; it meets the open
/// half-plane of f iff some vertex of A's closure lies strictly on f's side
/// (an affine function's maximum over a polygon is at a vertex, and f's side
/// is open). The vertices of A's closure are the square's corners on e's
/// closed side and the crossings of e's line with the sides; f's sign at a
/// crossing is that of (E_k F_j - E_j F_k) / (E_k - E_j), with E, F the
/// side values (below 2^125) at the side's ends: an exact 256-bit product.
inline bool half_planes_meet_in(const Cell& c, const Grid_edge& e, const Grid_edge& f) {
  auto side = [](const Grid_edge& g, Grid_point p) {
    return (Int128(g.target.x) - g.source.x) * (Int128(p.y) - g.source.y) -
           (Int128(g.target.y) - g.source.y) * (Int128(p.x) - g.source.x);
  };
  Int128 E[4], F[4];
  bool open = false;
  for (int k = 0; k < 4; ++k) {
    const Grid_point p = c.corner(k);
    E[k] = side(e, p);
    F[k] = side(f, p);
    open |= E[k] > 0;
  }
  if (!open) return false;  // the open square misses e's open half-plane
  for (int k = 0; k < 4; ++k)
    if (E[k] >= 0 && F[k] > 0) return true;
  for (int k = 0; k < 4; ++k) {
    const int j = (k + 1) & 3;
    if (!((E[k] > 0 && E[j] < 0) || (E[k] < 0 && E[j] > 0))) continue;
    if (sign_of_product_difference(E[k], F[j], E[j], F[k]) * sign_of(E[k] - E[j]) > 0) return true;
  }
  return false;
}

/// Why a quad must be subdivided (for the depth-limit message and statistics).
struct Split_reason {
  enum Kind { none, vertex, edge_pair, too_many_edges } kind = none;
  long a = -1, b = -1, c = -1;  ///< vertex: edge whose source is the vertex; edges otherwise
};

}  // namespace internal
}  // namespace nonobtuse

#endif
