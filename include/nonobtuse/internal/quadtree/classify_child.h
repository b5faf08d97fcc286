// One step of the quadtree build (paper sections 3-5), as free functions on
// nodes: a fresh child's edge lists and class from its parent and its
// already classified siblings, its boundary kind, and why a quad must be
// subdivided. Quadtree_2 owns the nodes and calls these.
#ifndef NONOBTUSE_INTERNAL_QUADTREE_CLASSIFY_CHILD_H
#define NONOBTUSE_INTERNAL_QUADTREE_CLASSIFY_CHILD_H

#include <nonobtuse/internal/input/grid_domain.h>
#include <nonobtuse/internal/quadtree/border_walk.h>
#include <nonobtuse/internal/quadtree/conditions.h>
#include <nonobtuse/internal/quadtree/corner_class.h>
#include <nonobtuse/internal/quadtree/exterior_test.h>
#include <nonobtuse/internal/quadtree/quad_node.h>
#include <nonobtuse/internal/quadtree/segment_box.h>

#include <cstdint>
#include <vector>

namespace nonobtuse {
namespace internal {

/// Paper section 5's split of a boundary quad by its properly intersecting edges.
inline Boundary_kind boundary_kind(const Grid_domain& d, const Quad_node& q) {
  if (q.cls != Quad_class::boundary) return Boundary_kind::none;
  if (q.proper_edges == 1) return Boundary_kind::one_edge;
  if (q.proper_edges == 2)
    return is_two_edge_case(q.cell(), d, std::size_t(q.edges[0]), std::size_t(q.edges[1]))
               ? Boundary_kind::two_edge_case
               : Boundary_kind::separate_edges;
  return Boundary_kind::none;
}

/// Why quad q must be subdivided by the vertex or edge condition (none if it need not).
inline Split_reason split_reason(const Grid_domain& d, const Quad_node& q) {
  Split_reason r;
  if (q.cls == Quad_class::exterior) return r;
  const long v = vertex_condition(q.cell(), d, q.edges);
  if (v >= 0) return {Split_reason::vertex, v};
  if (q.proper_edges >= 3) return {Split_reason::too_many_edges, q.edges[0], q.edges[1], q.edges[2]};
  if (q.proper_edges == 2 && q.kind != Boundary_kind::two_edge_case) {
    const Grid_edge& e = d.edges[std::size_t(q.edges[0])];
    const Grid_edge& f = d.edges[std::size_t(q.edges[1])];
    if (half_planes_meet_in(q.cell(), e, f)) return {Split_reason::edge_pair, q.edges[0], q.edges[1]};
  }
  return r;
}

/// box_contact of each of p's edges with each of its children, from one pass
/// over the edges (child_box_contacts): contacts[4 * k + i] for edge k of
/// p's list and child i.
inline void child_contacts(const Grid_domain& d, const Quad_node& p, std::vector<std::uint8_t>& contacts) {
  contacts.resize(4 * p.edges.size());
  std::uint8_t* out = contacts.data();
  for (std::int32_t e : p.edges) {
    const Grid_edge& g = d.edges[std::size_t(e)];
    child_box_contacts(p.cell(), g.source, g.target, out);
    out += 4;
  }
}

/// Class of the child Q (index i) of the boundary quad `parent` when no edge
/// enters Q, the build's order of rules: an edge touching Q (`touching`, or
/// -1) decides in O(1); else a non-boundary sibling j < i (classified
/// already) across a side (the closed side misses the curve, so the two open
/// squares connect through it); else Q's anchor, a corner of the parent off
/// the curve, read from the tree around it (corner_class_from_tree); else
/// Theorem 1's walk on the parent's border, counted in `walks`.
/// `node(id)` gives a node of the tree; `children_below` bounds the tree
/// read (corner_class_from_tree).
template <class Node_of>
Quad_class untouched_child_class(const Grid_domain& d, const Node_of& node, std::int32_t parent, const Cell& Q,
                                 std::int32_t touching, std::size_t& walks, std::int32_t children_below = INT32_MAX) {
  if (touching >= 0) return touched_quad_class(d, touching, Q);
  const Quad_node& p = node(parent);
  const int i = Q.child_index();
  for (int j : {i ^ 1, i ^ 2})
    if (j < i && node(p.first_child + j).cls != Quad_class::boundary) return node(p.first_child + j).cls;
  const Quad_class known = corner_class_from_tree(node, parent, Q.anchor_corner(), children_below);
  if (known != Quad_class::boundary) return known;
  ++walks;
  return non_boundary_child_class(p.cell(), p.border_class, d, p.edges, Q);
}

/// Fills edges, proper_edges, cls, border_class and kind of the fresh child q
/// of node `parent` from the parent's closed edge list. The parent's children
/// before q in child order are classified already. `contacts` are
/// child_contacts(d, p); proper and touching are scratch buffers (kept by the
/// caller so that no child allocates them). `node(id)` gives a node of the
/// tree; `children_below` bounds the tree read (corner_class_from_tree).
template <class Node_of>
void classify_child(const Grid_domain& d, const Node_of& node, std::int32_t parent, Quad_node& q,
                    const std::vector<std::uint8_t>& contacts, std::vector<std::int32_t>& proper,
                    std::vector<std::int32_t>& touching, std::size_t& walks,
                    std::int32_t children_below = INT32_MAX) {
  const Quad_node& p = node(parent);
  proper.clear();
  touching.clear();
  // contacts holds four entries per parent edge, child by child (an index, not
  // a pointer: with no edges the array is empty and its data() may be null).
  std::size_t contact = q.cell().child_index();
  for (std::int32_t e : p.edges) {
    if (contacts[contact] == 2) proper.push_back(e);
    else if (contacts[contact] == 1) touching.push_back(e);
    contact += 4;
  }
  q.proper_edges = std::int32_t(proper.size());
  q.edges.assign(proper.data(), proper.data() + proper.size(), touching.data(), touching.data() + touching.size());
  if (p.cls != Quad_class::boundary) {
    q.cls = p.cls;
    q.border_class = p.cls;
  } else if (q.proper_edges > 0) {
    q.cls = Quad_class::boundary;
  } else {
    q.cls = untouched_child_class(d, node, parent, q.cell(), touching.empty() ? -1 : touching[0], walks,
                                  children_below);
  }
  if (p.cls == Quad_class::boundary) {
    // The child's border class matters only if no edge meets its border.
    bool border_free = true;
    for (std::int32_t e : q.edges) {
      const Grid_edge& g = d.edges[std::size_t(e)];
      if (!(q.cell().contains_open(g.source) && q.cell().contains_open(g.target))) {
        border_free = false;
        break;
      }
    }
    q.border_class = !border_free ? Quad_class::boundary
                     : q.cls != Quad_class::boundary
                         ? q.cls
                         : border_point_class(p.cell(), p.border_class, d, p.edges, q.cell().anchor_corner());
  }
  q.kind = boundary_kind(d, q);
}

}  // namespace internal
}  // namespace nonobtuse

#endif
