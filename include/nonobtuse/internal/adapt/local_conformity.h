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
#include <nonobtuse/internal/mesh/exact_triangle.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {

struct Staged_leaf {
  std::int32_t leaf;
  const std::vector<std::array<std::uint32_t, 3>>* triangles;
};

/// Does the segment from vertex a to vertex b lie on an input edge of leaf q,
/// in its direction? Integer predicates when both are grid points (almost
/// always), exact rationals otherwise.
inline bool on_input_edge(const Quadtree_2& qt, const Mesh_store& store, const Quad_node& q, std::uint32_t a,
                          std::uint32_t b) {
  const bool grid = !store.vertex_is_rational(a) && !store.vertex_is_rational(b);
  for (std::int32_t e : q.edges) {
    const Grid_edge& g = qt.domain().edges[std::size_t(e)];
    if (grid) {
      const Grid_point pa = store.vertex_grid(a), pb = store.vertex_grid(b);
      if (orientation(g.source, g.target, pa) != 0 || orientation(g.source, g.target, pb) != 0) continue;
      const Int128 d = (Int128(pb.x) - pa.x) * (Int128(g.target.x) - g.source.x) +
                       (Int128(pb.y) - pa.y) * (Int128(g.target.y) - g.source.y);
      if (d > 0) return true;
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
/// ends on one side line, within the side)?
inline bool on_cell_border(const Cell& c, const Mesh_store& store, std::uint32_t a, std::uint32_t b) {
  if (!store.vertex_is_rational(a) && !store.vertex_is_rational(b)) {
    const Grid_point p = store.vertex_grid(a), r = store.vertex_grid(b);
    if (!c.contains_closed(p) || !c.contains_closed(r)) return false;
    return (p.x == c.xmin() && r.x == c.xmin()) || (p.x == c.xmax() && r.x == c.xmax()) ||
           (p.y == c.ymin() && r.y == c.ymin()) || (p.y == c.ymax() && r.y == c.ymax());
  }
  const Rational_point pa = store.vertex_point(a), pb = store.vertex_point(b);
  const Rational x0(c.xmin()), x1(c.xmax()), y0(c.ymin()), y1(c.ymax());
  auto within = [&](const Rational_point& p) { return x0 <= p.x && p.x <= x1 && y0 <= p.y && p.y <= y1; };
  if (!within(pa) || !within(pb)) return false;
  return (pa.x == x0 && pb.x == x0) || (pa.x == x1 && pb.x == x1) || (pa.y == y0 && pb.y == y0) ||
         (pa.y == y1 && pb.y == y1);
}

/// "" if the staged leaves conform to each other and their neighbours, else why not.
inline std::string check_local_conformity(
    const Quadtree_2& qt, const Mesh_store& store, const std::vector<Staged_leaf>& staged,
    const std::function<const std::vector<std::uint32_t>&(std::int32_t)>& triangles_of_leaf) {
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
  std::vector<std::int32_t> staged_ids;
  for (const Staged_leaf& s : staged) staged_ids.push_back(s.leaf);
  std::sort(staged_ids.begin(), staged_ids.end());
  auto is_staged = [&](std::int32_t n) { return std::binary_search(staged_ids.begin(), staged_ids.end(), n); };
  // The unchanged neighbours of the staged leaves, each with the staged
  // leaves it touches (sorted by neighbour; a batch can stage many leaves,
  // so each neighbour edge is tested against its own few staged cells only).
  std::vector<std::pair<std::int32_t, std::int32_t>> touching;  // (neighbour, staged leaf)
  std::vector<std::int32_t> neighbours, across;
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
  std::vector<std::uint64_t> edges;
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
  auto has = [&](std::uint32_t a, std::uint32_t b) { return std::binary_search(edges.begin(), edges.end(), key(a, b)); };
  auto fail = [&](std::uint32_t a, std::uint32_t b, std::int32_t leaf, const char* what) {
    return std::string(what) + " " + edge_text(key(a, b)) + " of " + qt.describe_cell(qt.node(leaf).cell) +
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
          faces_change = on_cell_border(qt.node(touching[k].second).cell, store, a, b);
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
