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
#include <unordered_map>
#include <vector>

namespace nonobtuse {
namespace internal {

struct Staged_leaf {
  std::int32_t leaf;
  const std::vector<std::array<std::uint32_t, 3>>* triangles;
};

/// Does the segment a -> b (grid units) lie on an input edge of leaf q, in its direction?
inline bool on_input_edge(const Quadtree_2& qt, const Quad_node& q, const Rational_point& a, const Rational_point& b) {
  for (std::int32_t e : q.edges) {
    const Grid_edge& g = qt.domain().edges[std::size_t(e)];
    const Rational_point s{Rational(g.source.x), Rational(g.source.y)}, t{Rational(g.target.x), Rational(g.target.y)};
    if (orientation(s, t, a) != 0 || orientation(s, t, b) != 0) continue;
    const Rational d = (b.x - a.x) * (t.x - s.x) + (b.y - a.y) * (t.y - s.y);
    if (d > 0) return true;
  }
  return false;
}

/// Is the segment a -> b on the border of cell c (both ends on one side line, within the side)?
inline bool on_cell_border(const Cell& c, const Rational_point& a, const Rational_point& b) {
  const Rational x0(c.xmin()), x1(c.xmax()), y0(c.ymin()), y1(c.ymax());
  auto within = [&](const Rational_point& p) { return x0 <= p.x && p.x <= x1 && y0 <= p.y && p.y <= y1; };
  if (!within(a) || !within(b)) return false;
  return (a.x == x0 && b.x == x0) || (a.x == x1 && b.x == x1) || (a.y == y0 && b.y == y0) || (a.y == y1 && b.y == y1);
}

/// "" if the staged leaves conform to each other and their neighbours, else why not.
inline std::string check_local_conformity(
    const Quadtree_2& qt, const Mesh_store& store, const std::vector<Staged_leaf>& staged,
    const std::function<const std::vector<std::uint32_t>&(std::int32_t)>& triangles_of_leaf) {
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
  std::unordered_map<std::uint64_t, std::int32_t> edges;  // directed edge -> leaf
  std::vector<std::int32_t> staged_ids;
  for (const Staged_leaf& s : staged) staged_ids.push_back(s.leaf);
  std::sort(staged_ids.begin(), staged_ids.end());
  auto is_staged = [&](std::int32_t n) { return std::binary_search(staged_ids.begin(), staged_ids.end(), n); };
  auto add = [&](const std::array<std::uint32_t, 3>& f, std::int32_t leaf) -> std::string {
    for (std::size_t i = 0; i < 3; ++i)
      if (!edges.emplace(key(f[i], f[(i + 1) % 3]), leaf).second)
        return "two triangles on the same side of edge " + to_string(store.vertex_point(f[i])) + " - " +
               to_string(store.vertex_point(f[(i + 1) % 3])) + " (grid) near " + qt.describe_cell(qt.node(leaf).cell);
    return "";
  };
  // The unchanged neighbours of the staged leaves.
  std::vector<std::int32_t> neighbours, across;
  for (std::int32_t n : staged_ids)
    for (int s = 0; s < 4; ++s) {
      qt.leaves_across(n, s, across);
      for (std::int32_t m : across)
        if (!is_staged(m) && qt.node(m).in_domain()) neighbours.push_back(m);
    }
  std::sort(neighbours.begin(), neighbours.end());
  neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
  for (const Staged_leaf& s : staged)
    for (const auto& f : *s.triangles) {
      const std::string why = add(f, s.leaf);
      if (!why.empty()) return why;
    }
  for (std::int32_t m : neighbours)
    for (std::uint32_t t : triangles_of_leaf(m)) {
      const std::string why = add(store.triangle(t), m);
      if (!why.empty()) return why;
    }
  auto fail = [&](std::uint32_t a, std::uint32_t b, std::int32_t leaf, const char* what) {
    return std::string(what) + " " + to_string(store.vertex_point(a)) + " - " + to_string(store.vertex_point(b)) +
           " (grid) of " + qt.describe_cell(qt.node(leaf).cell) + " has no neighbour triangle";
  };
  for (const Staged_leaf& s : staged)
    for (const auto& f : *s.triangles)
      for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t a = f[i], b = f[(i + 1) % 3];
        if (edges.count(key(b, a))) continue;
        if (!on_input_edge(qt, qt.node(s.leaf), store.vertex_point(a), store.vertex_point(b)))
          return fail(a, b, s.leaf, "edge");
      }
  for (std::int32_t m : neighbours)
    for (std::uint32_t t : triangles_of_leaf(m)) {
      const auto& f = store.triangle(t);
      for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t a = f[i], b = f[(i + 1) % 3];
        if (edges.count(key(b, a))) continue;
        const Rational_point pa = store.vertex_point(a), pb = store.vertex_point(b);
        bool faces_change = false;
        for (std::int32_t n : staged_ids) faces_change |= on_cell_border(qt.node(n).cell, pa, pb);
        if (faces_change && !on_input_edge(qt, qt.node(m), pa, pb)) return fail(a, b, m, "neighbour edge");
      }
    }
  return "";
}

}  // namespace internal
}  // namespace nonobtuse

#endif
