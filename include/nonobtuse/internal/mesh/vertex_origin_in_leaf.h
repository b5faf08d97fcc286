// Where a vertex emitted by a leaf came from (Vertex_origin), decided from
// the leaf alone: an input vertex, a corner of the leaf, a point on its side
// (a side point a deeper neighbour put there, or an input edge crossing the
// side), or a Steiner point inside it. One rule for the mesher's leaf loop
// (Quadtree_mesher_2) and the live mesh (Adaptive_quadtree_mesh_2), before
// the priorities that merge what two leaves say of a shared vertex.
#ifndef NONOBTUSE_INTERNAL_MESH_VERTEX_ORIGIN_IN_LEAF_H
#define NONOBTUSE_INTERNAL_MESH_VERTEX_ORIGIN_IN_LEAF_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/geometry/small_point.h>
#include <nonobtuse/internal/quadtree/wide_product.h>

#include <unordered_set>

namespace nonobtuse {
namespace internal {

using Grid_point_set = std::unordered_set<Grid_point, Grid_point_hash>;

inline Vertex_origin::Kind origin_in_leaf(const Quadtree_2& qt, const Grid_point_set& input_vertices,
                                          const Quad_node& q, Grid_point p) {
  if (input_vertices.count(p)) return Vertex_origin::input_vertex;
  const Cell& c = q.cell();
  if (c.is_corner(p)) return Vertex_origin::quad_corner;
  if (p.x != c.xmin() && p.x != c.xmax() && p.y != c.ymin() && p.y != c.ymax()) return Vertex_origin::steiner;
  for (std::int32_t k = 0; k < q.proper_edges; ++k) {
    const Grid_edge& e = qt.domain().edges[std::size_t(q.edges[std::size_t(k)])];
    if (orientation(e.source, e.target, p) == 0) return Vertex_origin::edge_crossing;
  }
  return Vertex_origin::side_point;
}

inline Vertex_origin::Kind origin_in_leaf(const Quadtree_2& qt, const Grid_point_set& input_vertices,
                                          const Quad_node& q, const Rational_point& g) {
  if (g.x.get_den() == 1 && g.y.get_den() == 1)
    return origin_in_leaf(qt, input_vertices, q, Grid_point{g.x.get_num().get_si(), g.y.get_num().get_si()});
  const Cell& c = q.cell();
  // Cell bounds are below 2^62: they fit a long, and mpq_cmp_si builds no temporary.
  auto is = [](const Rational& r, std::int64_t v) { return mpq_cmp_si(r.get_mpq_t(), long(v), 1) == 0; };
  const bool on_border = is(g.x, c.xmin()) || is(g.x, c.xmax()) || is(g.y, c.ymin()) || is(g.y, c.ymax());
  if (!on_border) return Vertex_origin::steiner;
  for (std::int32_t k = 0; k < q.proper_edges; ++k) {
    const Grid_edge& e = qt.domain().edges[std::size_t(q.edges[std::size_t(k)])];
    const Rational cr = Rational(e.target.x - e.source.x) * (g.y - Rational(e.source.y)) -
                        Rational(e.target.y - e.source.y) * (g.x - Rational(e.source.x));
    if (cr == 0) return Vertex_origin::edge_crossing;
  }
  return Vertex_origin::side_point;
}

/// A point that is not a grid point, in the mesh's fixed-width form (grid
/// units, each coordinate n / d in lowest terms, |n| < 2^126, d < 2^64): the
/// rule above in 128-bit integers and 256-bit products, no GMP. On the
/// border one coordinate is a cell bound (an integer, d = 1), and the cross
/// product with an edge, times the other coordinate's d, is a difference of
/// two products of 128-bit integers.
inline Vertex_origin::Kind origin_in_leaf(const Quadtree_2& qt, const Grid_point_set&, const Quad_node& q,
                                          const Mesh_vertices::Fixed_width_point& f) {
  const Cell c = q.cell();
  auto is = [](Int128 n, std::uint64_t d, std::int64_t v) { return d == 1 && n == v; };
  const bool on_x = is(f.nx, f.dx, c.xmin()) || is(f.nx, f.dx, c.xmax());
  if (!on_x && !is(f.ny, f.dy, c.ymin()) && !is(f.ny, f.dy, c.ymax())) return Vertex_origin::steiner;
  for (std::int32_t k = 0; k < q.proper_edges; ++k) {
    const Grid_edge& e = qt.domain().edges[std::size_t(q.edges[std::size_t(k)])];
    const Int128 ex = Int128(e.target.x) - e.source.x, ey = Int128(e.target.y) - e.source.y;
    // ex (y - sy) - ey (x - sx) = 0, the fractional coordinate's d multiplied out.
    const int s = on_x ? internal::sign_of_product_difference(ex, f.ny - Int128(e.source.y) * Int128(f.dy), ey,
                                                              (f.nx - e.source.x) * Int128(f.dy))
                       : internal::sign_of_product_difference(ex, (f.ny - e.source.y) * Int128(f.dx), ey,
                                                              f.nx - Int128(e.source.x) * Int128(f.dx));
    if (s == 0) return Vertex_origin::edge_crossing;
  }
  return Vertex_origin::side_point;
}

/// A point in the leaf cases' number type: grid points without GMP.
inline Vertex_origin::Kind origin_in_leaf(const Quadtree_2& qt, const Grid_point_set& input_vertices,
                                          const Quad_node& q, const Small_point& g) {
  if (g.x.is_small() && g.y.is_small() && g.x.small_den() == 1 && g.y.small_den() == 1)
    return origin_in_leaf(qt, input_vertices, q, Grid_point{g.x.small_num(), g.y.small_num()});
  return origin_in_leaf(qt, input_vertices, q, to_rational_point(g));
}

}  // namespace internal
}  // namespace nonobtuse

#endif
