// The exact check of a changed region (adaptivity): the re-triangulated
// leaves, each already checked on its own (non-obtuse, counter-clockwise,
// tiling its in-domain part of the leaf), must also fit their neighbours.
//
// Vertices are shared by exact identity (Mesh_store), so two triangles share
// an edge exactly when their index pairs match. Among the triangles of the
// staged leaves and of their unchanged neighbours:
// - no directed edge occurs twice (an overlap);
// - every edge of a staged triangle has its reverse, or lies on an input edge
//   of its leaf, run in that edge's direction (the domain's boundary);
// - every edge of a neighbour that lies on a staged leaf's border has its
//   reverse, or lies on an input edge (no T-junction on a changed side).
// With the per-leaf tiling this is the whole-mesh check restricted to the
// changed leaves: the leaves tile the domain, each leaf's triangles tile its
// part, and the parts meet edge to edge.
#ifndef NONOBTUSE_INTERNAL_ADAPT_LOCAL_CONFORMITY_H
#define NONOBTUSE_INTERNAL_ADAPT_LOCAL_CONFORMITY_H

#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/adapt/mesh_store.h>
#include <nonobtuse/internal/geometry/exact_triangle.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {

struct Staged_leaf {
  std::int32_t leaf;
  const std::vector<std::array<std::uint32_t, 3>>* triangles;
};

/// Buffers the check reuses from one adaptation to the next (no allocation
/// once they have grown).
struct Conformity_scratch {
  std::vector<std::int32_t> staged_ids, neighbours, across;
  std::vector<std::pair<std::int32_t, std::int32_t>> touching;
  std::vector<std::uint64_t> edges;
};

/// Is coordinate value v (floor f; an integer iff `integer`) in [lo, hi]?
/// Exact: a non-integer v lies strictly between f and f + 1.
inline bool coordinate_within(std::int64_t f, bool integer, std::int64_t lo, std::int64_t hi) {
  return integer ? (lo <= f && f <= hi) : (lo <= f && f < hi);
}

/// Is vertex v in the closed box [x0, x1] x [y0, y1] (grid units)? Exact, from the store's floors.
inline bool vertex_in_box(const Mesh_store& store, std::uint32_t v, std::int64_t x0, std::int64_t x1, std::int64_t y0,
                          std::int64_t y1) {
  const Grid_point f = store.vertex_floor(v);
  return coordinate_within(f.x, store.vertex_x_is_integer(v), x0, x1) &&
         coordinate_within(f.y, store.vertex_y_is_integer(v), y0, y1);
}

/// Does the segment from vertex a to vertex b lie on an input edge of leaf q,
/// in its direction? Both ends must lie in the edge's bounding box (exact,
/// from the floors) and on its line: integer predicates when both are grid
/// points (almost always), the fixed-width forms' wide products otherwise,
/// GMP rationals only beyond them.
inline bool on_input_edge(const Quadtree_2& qt, const Mesh_store& store, const Quad_node& q, std::uint32_t a,
                          std::uint32_t b) {
  const bool grid = !store.vertex_is_rational(a) && !store.vertex_is_rational(b);
  for (std::int32_t e : q.edges) {
    const Grid_edge& g = qt.domain().edges[std::size_t(e)];
    const std::int64_t x0 = std::min(g.source.x, g.target.x), x1 = std::max(g.source.x, g.target.x);
    const std::int64_t y0 = std::min(g.source.y, g.target.y), y1 = std::max(g.source.y, g.target.y);
    if (!vertex_in_box(store, a, x0, x1, y0, y1) || !vertex_in_box(store, b, x0, x1, y0, y1)) continue;
    if (grid) {
      const Grid_point pa = store.vertex_grid(a), pb = store.vertex_grid(b);
      if (orientation(g.source, g.target, pa) != 0 || orientation(g.source, g.target, pb) != 0) continue;
      const Int128 d = (Int128(pb.x) - pa.x) * (Int128(g.target.x) - g.source.x) +
                       (Int128(pb.y) - pa.y) * (Int128(g.target.y) - g.source.y);
      if (d > 0) return true;
      continue;
    }
    if (!store.vertex_is_gmp(a) && !store.vertex_is_gmp(b)) {
      // Fixed-width forms (stored_point.h): exact in 256-bit products, no GMP.
      const Fixed_width_point pa = store.vertex_fixed(a), pb = store.vertex_fixed(b);
      if (!on_line(g.source, g.target, pa) || !on_line(g.source, g.target, pb)) continue;
      // b - a is parallel to the edge and not zero: its direction is the sign
      // of one coordinate the edge changes.
      const int k = g.source.x != g.target.x ? 0 : 1;
      const std::int64_t step = k == 0 ? g.target.x - g.source.x : g.target.y - g.source.y;
      if (compare_coordinate(pb, pa, k) * (step > 0 ? 1 : -1) > 0) return true;
      continue;
    }
    const Rational_point pa = store.vertex_point(a), pb = store.vertex_point(b);
    const Rational_point s{Rational(g.source.x), Rational(g.source.y)}, t{Rational(g.target.x), Rational(g.target.y)};
    if (orientation(s, t, pa) != 0 || orientation(s, t, pb) != 0) continue;
    if ((pb.x - pa.x) * (t.x - s.x) + (pb.y - pa.y) * (t.y - s.y) > 0) return true;
  }
  return false;
}

/// Is the segment between vertices a and b on the border of cell c (both
/// ends on one side line, within the side)? Exact, from the floors.
inline bool on_cell_border(const Cell& c, const Mesh_store& store, std::uint32_t a, std::uint32_t b) {
  const std::int64_t x0 = c.xmin(), x1 = c.xmax(), y0 = c.ymin(), y1 = c.ymax();
  if (!vertex_in_box(store, a, x0, x1, y0, y1) || !vertex_in_box(store, b, x0, x1, y0, y1)) return false;
  const Grid_point fa = store.vertex_floor(a), fb = store.vertex_floor(b);
  const bool xs = store.vertex_x_is_integer(a) && store.vertex_x_is_integer(b) && fa.x == fb.x;
  const bool ys = store.vertex_y_is_integer(a) && store.vertex_y_is_integer(b) && fa.y == fb.y;
  return (xs && (fa.x == x0 || fa.x == x1)) || (ys && (fa.y == y0 || fa.y == y1));
}

/// "" if the staged leaves conform to each other and their neighbours, else
/// why not. `triangles_of_leaf(n)` gives the current triangle ids of leaf n.
template <class Triangles_of_leaf>
std::string check_local_conformity(const Quadtree_2& qt, const Mesh_store& store,
                                   const std::vector<Staged_leaf>& staged, const Triangles_of_leaf& triangles_of_leaf,
                                   Conformity_scratch& w) {
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
  std::vector<std::int32_t>& staged_ids = w.staged_ids;
  staged_ids.clear();
  for (const Staged_leaf& s : staged) staged_ids.push_back(s.leaf);
  std::sort(staged_ids.begin(), staged_ids.end());
  auto is_staged = [&](std::int32_t n) { return std::binary_search(staged_ids.begin(), staged_ids.end(), n); };
  // The unchanged neighbours of the staged leaves, each with the staged
  // leaves it touches (sorted by neighbour; a batch can stage many leaves,
  // so each neighbour edge is tested against its own few staged cells only).
  auto& touching = w.touching;  // (neighbour, staged leaf)
  auto& neighbours = w.neighbours;
  auto& across = w.across;
  touching.clear();
  neighbours.clear();
  for (std::int32_t n : staged_ids)
    for (int s = 0; s < 4; ++s) {
      qt.leaves_across(n, s, across);
      for (std::int32_t m : across)
        if (!is_staged(m) && qt.node(m).in_domain()) touching.push_back({m, n});
    }
  std::sort(touching.begin(), touching.end());
  touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
  for (const auto& p : touching)
    if (neighbours.empty() || neighbours.back() != p.first) neighbours.push_back(p.first);
  // Every directed edge once, sorted: a repeated key is an overlap.
  auto& edges = w.edges;
  edges.clear();
  for (const Staged_leaf& s : staged)
    for (const auto& f : *s.triangles)
      for (std::size_t i = 0; i < 3; ++i) edges.push_back(key(f[i], f[(i + 1) % 3]));
  for (std::int32_t m : neighbours)
    for (std::uint32_t t : triangles_of_leaf(m)) {
      const auto& f = store.triangle(t);
      for (std::size_t i = 0; i < 3; ++i) edges.push_back(key(f[i], f[(i + 1) % 3]));
    }
  std::sort(edges.begin(), edges.end());
  auto edge_text = [&](std::uint64_t k) {
    return to_string(store.vertex_point(std::uint32_t(k >> 32))) + " - " +
           to_string(store.vertex_point(std::uint32_t(k & 0xffffffffu))) + " (grid)";
  };
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i] == edges[i - 1]) return "two triangles on the same side of edge " + edge_text(edges[i]);
  auto has = [&](std::uint32_t a, std::uint32_t b) {
    return std::binary_search(edges.begin(), edges.end(), key(a, b));
  };
  auto fail = [&](std::uint32_t a, std::uint32_t b, std::int32_t leaf, const char* what) {
    return std::string(what) + " " + edge_text(key(a, b)) + " of " + qt.describe_cell(qt.node(leaf).cell()) +
           " has no neighbour triangle";
  };
  for (const Staged_leaf& s : staged)
    for (const auto& f : *s.triangles)
      for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t a = f[i], b = f[(i + 1) % 3];
        if (has(b, a)) continue;
        if (!on_input_edge(qt, store, qt.node(s.leaf), a, b)) return fail(a, b, s.leaf, "edge");
      }
  for (std::size_t first = 0; first < touching.size();) {
    const std::int32_t m = touching[first].first;
    std::size_t last = first;
    while (last < touching.size() && touching[last].first == m) ++last;
    for (std::uint32_t t : triangles_of_leaf(m)) {
      const auto& f = store.triangle(t);
      for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t a = f[i], b = f[(i + 1) % 3];
        if (has(b, a)) continue;
        bool faces_change = false;
        for (std::size_t k = first; k < last && !faces_change; ++k)
          faces_change = on_cell_border(qt.node(touching[k].second).cell(), store, a, b);
        if (faces_change && !on_input_edge(qt, store, qt.node(m), a, b)) return fail(a, b, m, "neighbour edge");
      }
    }
    first = last;
  }
  return "";
}

}  // namespace internal
}  // namespace nonobtuse

#endif
