// Exact invariant checks of a built quadtree against brute-force oracles that
// do not use the tree (paper sections 3 and 4). Each check reports the first
// failing leaf in `why` so a failing test says where.
#ifndef NONOBTUSE_TEST_SUPPORT_QUADTREE_CHECKS_H
#define NONOBTUSE_TEST_SUPPORT_QUADTREE_CHECKS_H

#include "support/edge_index.h"

#include <nonobtuse/Quadtree_2.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace nonobtuse {
namespace test {

struct Quadtree_check_result {
  bool ok = true;
  std::string why;
  std::size_t leaves = 0, checked_vertices = 0, checked_edges = 0;
  void fail(const std::string& w) {
    if (ok) why = w;
    ok = false;
  }
};

/// Independent test that the open domain half-planes of e and f meet inside
/// the open cell: the centroid of every candidate vertex of the closed
/// intersection polygon must be strictly inside all three sets.
inline bool half_planes_meet_oracle(const Cell& c, const Grid_edge& e, const Grid_edge& f) {
  std::vector<Rational_point> cand;
  auto side = [](const Grid_edge& g, const Rational_point& p) -> Rational {
    return Rational(g.target.x - g.source.x) * (p.y - Rational(g.source.y)) -
           Rational(g.target.y - g.source.y) * (p.x - Rational(g.source.x));
  };
  for (int k = 0; k < 4; ++k) cand.push_back(internal::to_rational_point(c.corner(k)));
  auto line_hits = [&](const Grid_edge& g) {
    for (int k = 0; k < 4; ++k) {
      const Grid_point a = c.corner(k), b = c.corner(k + 1);
      const Rational fa = side(g, internal::to_rational_point(a)), fb = side(g, internal::to_rational_point(b));
      if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
        const Rational t = fa / (fa - fb);
        cand.push_back({Rational(a.x) + t * Rational(b.x - a.x), Rational(a.y) + t * Rational(b.y - a.y)});
      }
    }
  };
  line_hits(e);
  line_hits(f);
  // Intersection of the two lines.
  const Rational a1 = Rational(e.target.y - e.source.y), b1 = Rational(e.source.x - e.target.x);
  const Rational c1 = a1 * Rational(e.source.x) + b1 * Rational(e.source.y);
  const Rational a2 = Rational(f.target.y - f.source.y), b2 = Rational(f.source.x - f.target.x);
  const Rational c2 = a2 * Rational(f.source.x) + b2 * Rational(f.source.y);
  const Rational det = a1 * b2 - a2 * b1;
  if (det != 0) cand.push_back({(c1 * b2 - c2 * b1) / det, (a1 * c2 - a2 * c1) / det});
  std::vector<Rational_point> kept;
  for (const auto& p : cand)
    if (side(e, p) >= 0 && side(f, p) >= 0 && p.x >= Rational(c.xmin()) && p.x <= Rational(c.xmax()) &&
        p.y >= Rational(c.ymin()) && p.y <= Rational(c.ymax()))
      kept.push_back(p);
  if (kept.empty()) return false;
  Rational sx = 0, sy = 0;
  for (const auto& p : kept) {
    sx += p.x;
    sy += p.y;
  }
  const Rational_point g{sx / Rational(long(kept.size())), sy / Rational(long(kept.size()))};
  return side(e, g) > 0 && side(f, g) > 0 && g.x > Rational(c.xmin()) && g.x < Rational(c.xmax()) &&
         g.y > Rational(c.ymin()) && g.y < Rational(c.ymax());
}

/// Independent "edge meets the open cell": the clipped piece's midpoint lies in the open cell.
inline bool meets_open_oracle(const Cell& c, const Grid_edge& g) {
  Rational t0, t1;
  if (!internal::clip_parameters(c, g.source, g.target, t0, t1)) return false;
  const Rational_point m = internal::point_at(g.source, g.target, (t0 + t1) / 2);
  return m.x > Rational(c.xmin()) && m.x < Rational(c.xmax()) && m.y > Rational(c.ymin()) && m.y < Rational(c.ymax());
}

inline Quadtree_check_result check_quadtree(const Quadtree_2& qt, bool check_edge_lists = true) {
  Quadtree_check_result r;
  const Grid_domain& d = qt.domain();
  const Edge_index index(d);
  const std::vector<std::int32_t> leaves = qt.leaves();
  r.leaves = leaves.size();
  auto where = [&](std::int32_t n) { return qt.describe_cell(qt.node(n).cell()) + " (" + to_string(qt.node(n).cls) + ")"; };

  // Leaves tile the root: areas add up (the tree structure makes them disjoint).
  {
    unsigned __int128 area = 0;
    const int L = qt.statistics().max_depth;
    for (std::int32_t n : leaves) area += (unsigned __int128)1 << (2 * (L - qt.node(n).cell().level));
    if (area != (unsigned __int128)1 << (2 * L)) r.fail("leaf areas do not add up to the root square");
    for (std::size_t i = 1; i < qt.number_of_nodes(); ++i) {
      const Quad_node& q = qt.node(std::int32_t(i));
      if (q.freed) continue;  // a slot on the free list after a merge (section 6.2)
      const Quad_node& p = qt.node(q.parent);
      if (!(p.cell().child(q.cell().child_index()) == q.cell()) || p.first_child + q.cell().child_index() != std::int32_t(i))
        r.fail("node " + std::to_string(i) + " is not its parent's child");
    }
  }

  for (std::int32_t n : leaves) {
    const Quad_node& q = qt.node(n);
    const Cell& c = q.cell();
    // Edge lists: exactly the edges meeting the closed cell, proper ones first.
    const std::vector<std::int32_t> truth = index.edges_meeting_closed(c);
    if (check_edge_lists) {
      std::vector<std::int32_t> mine(q.edges.begin(), q.edges.end());
      std::sort(mine.begin(), mine.end());
      if (q.cls != Quad_class::exterior && mine != truth) r.fail("edge list of " + where(n) + " is wrong");
    }
    int proper = 0;
    std::vector<std::int32_t> proper_edges;
    for (std::int32_t e : truth)
      if (meets_open_oracle(c, d.edges[std::size_t(e)])) {
        ++proper;
        proper_edges.push_back(e);
      }
    // Class against the exact point-in-polygon oracle.
    if (proper > 0) {
      if (q.cls != Quad_class::boundary) r.fail(where(n) + " is crossed by an edge but not boundary");
    } else {
      const int in = index.classify(c.center());
      if (in < 0) r.fail(where(n) + ": centre on the boundary but no edge enters the quad");
      const Quad_class want = in > 0 ? Quad_class::interior : Quad_class::exterior;
      if (q.cls != want) r.fail(where(n) + " should be " + to_string(want));
    }
    if (q.cls == Quad_class::exterior) continue;
    // Edge condition (paper section 3 with the 3.2 simplification).
    if (proper > 2) r.fail(where(n) + " is properly crossed by " + std::to_string(proper) + " edges");
    if (proper == 2) {
      const std::size_t e = std::size_t(proper_edges[0]), f = std::size_t(proper_edges[1]);
      const bool two_edge = internal::is_two_edge_case(c, d, e, f);
      if (!two_edge && half_planes_meet_oracle(c, d.edges[e], d.edges[f]))
        r.fail(where(n) + " violates the edge condition");
      if ((q.kind == Boundary_kind::two_edge_case) != two_edge) r.fail(where(n) + " has the wrong two-edge flag");
    }
    if ((proper == 1) != (q.kind == Boundary_kind::one_edge)) r.fail(where(n) + " has the wrong kind");
    // Balance condition: no side neighbour two or more levels deeper, unless two-edge.
    if (q.kind != Boundary_kind::two_edge_case && c.level + 3 <= grid_bits) {
      const std::int64_t h = c.size();
      for (int s = 0; s < 4; ++s) {
        for (int k = 0; k < 4; ++k) {
          const std::int64_t along = h / 8 + k * (h / 4);
          Grid_point p;
          switch (s) {
            case bottom: p = {c.xmin() + along, c.ymin() - 1}; break;
            case right: p = {c.xmax() + 1, c.ymin() + along}; break;
            case top: p = {c.xmin() + along, c.ymax() + 1}; break;
            default: p = {c.xmin() - 1, c.ymin() + along}; break;
          }
          if (p.x < 0 || p.y < 0 || p.x > grid_size || p.y > grid_size) continue;
          const std::int32_t m = qt.locate(p);
          if (qt.node(m).cell().level > c.level + 1) r.fail(where(n) + " is unbalanced against " + where(m));
        }
        // Balanced leaves get at most the midpoint on a side.
        const std::vector<Grid_point> sp = qt.side_points(n, s);
        const Grid_point a = c.corner(s), b = c.corner(s + 1);
        if (sp.size() > 1 || (sp.size() == 1 && !(sp[0] == Grid_point{(a.x + b.x) / 2, (a.y + b.y) / 2})))
          r.fail(where(n) + " has side points other than the midpoint on side " + std::to_string(s));
      }
    }
  }

  // Vertex condition: every vertex is a corner of every in-domain leaf whose closed cell holds it.
  for (const Grid_ring& ring : d.rings)
    for (const Grid_point v : ring.points) {
      ++r.checked_vertices;
      for (int dx : {-1, 1})
        for (int dy : {-1, 1}) {
          const Grid_point p{v.x + dx, v.y + dy};
          if (p.x < 0 || p.y < 0 || p.x > grid_size || p.y > grid_size) continue;
          const std::int32_t m = qt.locate(p);
          if (qt.node(m).in_domain() && !qt.node(m).cell().is_corner(v))
            r.fail("input vertex " + ring.labels[std::size_t(&v - ring.points.data())] + " is not a corner of " + where(m));
        }
    }

  // Coverage: the clipped pieces of each edge (where it crosses a leaf, or
  // runs along the side of the leaf on its left) tile it exactly once.
  std::vector<std::vector<std::pair<Rational, Rational>>> pieces(d.edges.size());
  for (std::int32_t n : leaves) {
    const Quad_node& q = qt.node(n);
    for (std::size_t k = 0; k < q.edges.size(); ++k) {
      const std::int32_t e = q.edges[k];
      const Grid_edge& g = d.edges[std::size_t(e)];
      Rational t0, t1;
      if (!internal::clip_parameters(q.cell(), g.source, g.target, t0, t1) || t0 == t1) continue;
      const bool crossing = std::int32_t(k) < q.proper_edges;
      const bool along_left = !crossing && orientation(g.source, g.target, q.cell().center()) > 0;
      if (crossing || along_left) pieces[std::size_t(e)].push_back({t0, t1});
    }
  }
  for (std::size_t e = 0; e < d.edges.size(); ++e) {
    ++r.checked_edges;
    auto& ps = pieces[e];
    std::sort(ps.begin(), ps.end());
    Rational at = 0;
    bool good = !ps.empty();
    for (const auto& p : ps) {
      if (p.first != at) good = false;
      at = p.second;
    }
    if (at != 1) good = false;
    if (!good) r.fail("the clipped pieces of edge from " + d.source_label(e) + " do not cover it exactly once");
  }
  return r;
}

}  // namespace test
}  // namespace nonobtuse

#endif
