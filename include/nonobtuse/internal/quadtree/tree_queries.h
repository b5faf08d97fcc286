// Quadtree_2's queries on the built tree: the leaves, point location by
// descent, side neighbours by walking up then down (no global search), the
// points a leaf's neighbours put on its sides, the local point-in-domain
// test and a leaf's clipped edges. Integer arithmetic on the grid; read only.
// The class first, outside the guard: included on its own, this file then
// comes back through Quadtree_2.h's list of definitions, in its order.
#include <nonobtuse/Quadtree_2.h>
#ifndef NONOBTUSE_INTERNAL_QUADTREE_TREE_QUERIES_H
#define NONOBTUSE_INTERNAL_QUADTREE_TREE_QUERIES_H

#include <nonobtuse/internal/quadtree/segment_box.h>

#include <array>
#include <string>
#include <vector>

namespace nonobtuse {

inline std::vector<std::int32_t> Quadtree_2::leaves() const {
  std::vector<std::int32_t> out, stack{root()};
  while (!stack.empty()) {
    const std::int32_t n = stack.back();
    stack.pop_back();
    if (node(n).is_leaf()) out.push_back(n);
    else
      for (int i = 3; i >= 0; --i) stack.push_back(node(n).first_child + i);
  }
  return out;
}

inline std::int32_t Quadtree_2::locate(Grid_point p) const {
  std::int32_t n = root();
  while (!node(n).is_leaf()) {
    const Grid_point c = node(n).cell().center();
    n = node(n).first_child + (p.x >= c.x ? 1 : 0) + (p.y >= c.y ? 2 : 0);
  }
  return n;
}

inline std::int32_t Quadtree_2::neighbour(std::int32_t n, int s) const {
  const Cell c = node(n).cell();
  const Cell target = c.across(s);
  if (!target.inside_root()) return -1;
  // The nearest common ancestor is as many levels up as the coordinates'
  // differing bits reach (its cell is the first that holds both), and the
  // level on the way down is counted: the walk reads only the nodes' links,
  // not their cells (most of the balance's cache misses).
  std::int32_t a = n;
  int level = c.level;
  for (std::uint64_t diff = std::uint64_t(c.ix ^ target.ix) | std::uint64_t(c.iy ^ target.iy); diff != 0; diff >>= 1) {
    a = node(a).parent;
    --level;
  }
  return descend_toward(a, level, target);
}

/// The deepest node of level at most target.level on the way down from node
/// a (of level `level`, containing target's cell) to target.
inline std::int32_t Quadtree_2::descend_toward(std::int32_t a, int level, const Cell& target) const {
  for (; level < target.level && !node(a).is_leaf(); ++level) {
    const int d = target.level - level - 1;
    const int i = int((target.ix >> d) & 1) | (int((target.iy >> d) & 1) << 1);
    a = node(a).first_child + i;
  }
  return a;
}

inline void Quadtree_2::leaves_across(std::int32_t n, int s, std::vector<std::int32_t>& out) const {
  out.clear();
  const std::int32_t m = neighbour(n, s);
  if (m < 0) return;
  // Descend to the leaves of m that touch the shared side (side s + 2 of m).
  // Each step pops one node and pushes at most two, so the stack never
  // holds more than one node per level plus one: a fixed array, no allocation.
  std::array<std::int32_t, 2 * max_supported_depth + 4> stack;
  std::size_t top = 0;
  stack[top++] = m;
  const int opposite = (s + 2) & 3;
  while (top > 0) {
    const std::int32_t a = stack[--top];
    if (node(a).is_leaf()) {
      out.push_back(a);
      continue;
    }
    // Children of a on its side `opposite`, pushed so that they pop in n's counter-clockwise order.
    static constexpr int on_side[4][2] = {{0, 1}, {1, 3}, {2, 3}, {0, 2}};  // a's bottom, right, top, left
    const int c0 = on_side[opposite][0], c1 = on_side[opposite][1];
    // n walks side s counter-clockwise; along the shared line that is the reverse of a's walk.
    const bool increasing = (s == bottom || s == right);
    const int first = increasing ? c0 : c1, second = increasing ? c1 : c0;
    stack[top++] = node(a).first_child + second;
    stack[top++] = node(a).first_child + first;
  }
}

inline std::vector<Grid_point> Quadtree_2::side_points(std::int32_t n, int s) const {
  std::vector<Grid_point> out;
  std::vector<std::int32_t> across;
  append_side_points(n, s, out, across);
  return out;
}

inline void Quadtree_2::append_side_points(std::int32_t n, int s, std::vector<Grid_point>& out,
                                           std::vector<std::int32_t>& across) const {
  leaves_across(n, s, across);
  const Cell& c = node(n).cell();
  // Deeper leaves tile the side; their breakpoints are the candidate points.
  for (std::size_t i = 0; i + 1 < across.size(); ++i) {
    const Quad_node& m = node(across[i]);
    if (!m.in_domain() && !node(across[i + 1]).in_domain()) continue;
    const Cell& mc = m.cell();
    Grid_point p;
    switch (s) {
      case bottom:
        p = {mc.xmax(), c.ymin()};
        break;
      case right:
        p = {c.xmax(), mc.ymax()};
        break;
      case top:
        p = {mc.xmin(), c.ymax()};
        break;
      default:
        p = {c.xmin(), mc.ymin()};
        break;
    }
    if (point_in_closed_domain(n, p)) out.push_back(p);
  }
}

inline bool Quadtree_2::point_in_closed_domain(std::int32_t n, Grid_point p) const {
  const Quad_node& q = node(n);
  if (q.cls == Quad_class::interior) return true;
  if (q.cls == Quad_class::exterior) return false;
  auto left = [&](std::int32_t e) {
    const Grid_edge& g = domain_->edges[std::size_t(e)];
    return orientation(g.source, g.target, p) >= 0;
  };
  switch (q.kind) {
    case Boundary_kind::one_edge:
      return left(q.edges[0]);
    case Boundary_kind::separate_edges:
      return left(q.edges[0]) || left(q.edges[1]);
    default:
      return left(q.edges[0]) && left(q.edges[1]);
  }
}

inline std::vector<Clipped_edge> Quadtree_2::clipped_edges(std::int32_t n) const {
  std::vector<Clipped_edge> out;
  const Quad_node& q = node(n);
  for (std::int32_t k = 0; k < q.proper_edges; ++k) {
    const Grid_edge& g = domain_->edges[std::size_t(q.edges[std::size_t(k)])];
    Rational t0, t1;
    internal::clip_parameters(q.cell(), g.source, g.target, t0, t1);
    out.push_back({q.edges[std::size_t(k)], internal::point_at(g.source, g.target, t0),
                   internal::point_at(g.source, g.target, t1)});
  }
  return out;
}

inline std::size_t Quadtree_2::memory_bytes() const {
  std::size_t b = nodes_.capacity() * sizeof(Quad_node);
  for (std::size_t i = 0; i < nodes_.size(); ++i) b += nodes_[i].edges.heap_bytes();
  return b;
}

inline std::string Quadtree_2::describe_cell(const Cell& c) const {
  return "quad [" + to_decimal_string(frame_.world_x(c.xmin())) + ", " + to_decimal_string(frame_.world_x(c.xmax())) +
         "] x [" + to_decimal_string(frame_.world_y(c.ymin())) + ", " + to_decimal_string(frame_.world_y(c.ymax())) +
         "] (level " + std::to_string(c.level) + ")";
}

inline std::string Quadtree_2::describe_edge(long e) const {
  return "edge from " + domain_->source_label(std::size_t(e)) + " to " + domain_->target_label(std::size_t(e));
}

}  // namespace nonobtuse

#endif
