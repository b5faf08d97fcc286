// Exterior filtering (paper section 4, Theorem 1), local to the parent quad.
//
// A child Q of a boundary quad P that no edge enters is wholly inside or
// wholly outside. Theorem 1 decides which from the border of P alone: walking
// the border of P from the anchor of Q (the corner of P inside Q), the last
// crossing met clockwise (Max over the order of Definition 6) tells the answer.
// The last crossing clockwise is the first one counter-clockwise, which is how
// we walk. Generalised (doc/exterior.md):
//
//  * several rings, outer CCW and holes CW: the domain is always on the LEFT
//    of a directed edge, whichever ring it belongs to, and the walk stops at
//    the first contact, so the other rings never matter;
//  * contacts through a corner or along a side: "entry" and "exit" become the
//    side of the curve from which the walk arrives at the contact point b,
//    decided by the domain sector at b (edge interior: left of the edge;
//    vertex: the counter-clockwise sector from the outgoing to the reversed
//    incoming edge);
//  * the anchor itself on the curve (a vertex at P's corner, an edge through
//    it): the sector at the anchor in the direction of Q's centre decides;
//  * no contact on P's border at all (the root; a quad strictly containing a
//    whole hole): every point of the border has one class, carried down from
//    the parent as `border_class` (the root's border is exterior).
#ifndef NONOBTUSE_INTERNAL_QUADTREE_EXTERIOR_TEST_H
#define NONOBTUSE_INTERNAL_QUADTREE_EXTERIOR_TEST_H

#include <nonobtuse/internal/input/grid_domain.h>
#include <nonobtuse/internal/quadtree/cell.h>
#include <nonobtuse/internal/quadtree/quad_node.h>
#include <nonobtuse/internal/quadtree/segment_box.h>

#include <cassert>
#include <optional>
#include <vector>

namespace nonobtuse {

namespace internal {

inline int cross_sign(Grid_point a, Grid_point b) {
  const Int128 d = Int128(a.x) * b.y - Int128(a.y) * b.x;
  return (d > 0) - (d < 0);
}

/// Is direction d (from vertex v) strictly inside the domain sector at v?
/// The sector runs counter-clockwise from the outgoing edge to the reversed
/// incoming edge; d is never along either edge here.
inline bool direction_in_vertex_sector(const Grid_domain& g, std::size_t in, std::size_t out, Grid_point d) {
  const Grid_point v = g.edges[out].source;
  const Grid_point A{g.edges[out].target.x - v.x, g.edges[out].target.y - v.y};
  const Grid_point B{g.edges[in].source.x - v.x, g.edges[in].source.y - v.y};
  const int ab = cross_sign(A, B);
  if (ab > 0) return cross_sign(A, d) > 0 && cross_sign(d, B) > 0;  // convex sector
  if (ab < 0) return cross_sign(A, d) > 0 || cross_sign(d, B) > 0;  // reflex sector
  return cross_sign(A, d) > 0;                                      // straight angle
}

/// Domain side of direction d at a point b of the curve: b is either a vertex
/// (an endpoint of some listed edge) or in the interior of one listed edge.
inline bool direction_in_domain_at(const Grid_domain& g, const std::vector<std::int32_t>& edges,
                                   const Grid_rational_point& b, Grid_point d) {
  for (std::int32_t e : edges) {
    const Grid_edge& ge = g.edges[std::size_t(e)];
    if (Rational(ge.source.x) == b.x && Rational(ge.source.y) == b.y)
      return direction_in_vertex_sector(g, g.previous_edge(std::size_t(e)), std::size_t(e), d);
    if (Rational(ge.target.x) == b.x && Rational(ge.target.y) == b.y)
      return direction_in_vertex_sector(g, std::size_t(e), g.next_edge(std::size_t(e)), d);
  }
  for (std::int32_t e : edges) {
    const Grid_edge& ge = g.edges[std::size_t(e)];
    const Rational ax(ge.source.x), ay(ge.source.y);
    const Rational dx(ge.target.x - ge.source.x), dy(ge.target.y - ge.source.y);
    if (dx * (b.y - ay) - dy * (b.x - ax) != 0) continue;  // b not on this edge's line
    const Rational lx(std::min(ge.source.x, ge.target.x)), hx(std::max(ge.source.x, ge.target.x));
    const Rational ly(std::min(ge.source.y, ge.target.y)), hy(std::max(ge.source.y, ge.target.y));
    if (b.x < lx || b.x > hx || b.y < ly || b.y > hy) continue;
    return cross_sign({ge.target.x - ge.source.x, ge.target.y - ge.source.y}, d) > 0;
  }
  assert(false && "contact point on no listed edge");
  return false;
}

/// Class of a border point a of P (a corner of P, not on the curve): walk the
/// border counter-clockwise from a to the first contact and look back.
/// Rational reference of border_point_class (border_walk.h), kept for the tests.
inline Quad_class border_point_class_rational(const Cell& P, Quad_class P_border_class, const Grid_domain& g,
                                              const std::vector<std::int32_t>& P_edges, int corner) {
  std::vector<Border_contact> contacts;
  for (std::int32_t e : P_edges) {
    const Grid_edge& ge = g.edges[std::size_t(e)];
    border_contacts(P, ge.source, ge.target, contacts);
  }
  if (contacts.empty()) return P_border_class;
  const Rational L(P.size()), perimeter = 4 * L, start = Rational(corner) * L;
  const Border_contact* first = nullptr;
  Rational best;
  for (const auto& c : contacts) {
    Rational delta = c.param - start;
    if (delta < 0) delta += perimeter;
    assert(delta > 0 && "the anchor is on the curve");
    if (first == nullptr || delta < best) {
      first = &c;
      best = delta;
    }
  }
  // Side along which the walk arrives at the contact: the contact's side, or the
  // previous side if the contact is exactly at a corner.
  const Rational& t = first->param;
  int side = 0;
  while (side < 3 && t >= Rational(side + 1) * L) ++side;
  if (t == Rational(side) * L) side = (side + 3) & 3;
  const Grid_point fwd = side_direction(side);
  const Grid_point back{-fwd.x, -fwd.y};
  return direction_in_domain_at(g, P_edges, first->point, back) ? Quad_class::interior : Quad_class::exterior;
}

/// Class of a child Q of P that no edge enters (Theorem 1, generalised).
/// Rational reference of non_boundary_child_class (border_walk.h), kept for the tests.
inline Quad_class non_boundary_child_class_rational(const Cell& P, Quad_class P_border_class, const Grid_domain& g,
                                                    const std::vector<std::int32_t>& P_edges, const Cell& Q) {
  const int anchor = Q.anchor_corner();
  const Grid_point a = P.corner(anchor);
  bool anchor_on_curve = false;
  for (std::int32_t e : P_edges) {
    const Grid_edge& ge = g.edges[std::size_t(e)];
    if (on_segment(ge.source, ge.target, a)) {
      anchor_on_curve = true;
      break;
    }
  }
  if (anchor_on_curve) {
    // Into Q along its diagonal, towards the corner opposite the anchor.
    const Grid_point o = Q.corner((anchor + 2) & 3);
    const Grid_point d{o.x > a.x ? 1 : -1, o.y > a.y ? 1 : -1};
    return direction_in_domain_at(g, P_edges, to_rational_point(a), d) ? Quad_class::interior : Quad_class::exterior;
  }
  return border_point_class_rational(P, P_border_class, g, P_edges, anchor);
}

}  // namespace internal
}  // namespace nonobtuse

#endif
