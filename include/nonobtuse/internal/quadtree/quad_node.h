// One node of the quadtree: a cell, its links, its class, and the input edges
// that meet its closed square (those entering the open square come first).
#ifndef NONOBTUSE_INTERNAL_QUADTREE_QUAD_NODE_H
#define NONOBTUSE_INTERNAL_QUADTREE_QUAD_NODE_H

#include <nonobtuse/internal/quadtree/cell.h>

#include <cstdint>
#include <vector>

namespace nonobtuse {

/// Paper section 5's first split: exterior, interior, or boundary (an edge meets the open quad).
enum class Quad_class : std::uint8_t { interior, exterior, boundary };

/// Paper section 5's split of boundary quads.
enum class Boundary_kind : std::uint8_t {
  none,            ///< interior or exterior quad
  one_edge,        ///< case 1: one edge properly intersects
  separate_edges,  ///< case 2a: two edges whose domain sides do not meet inside
  two_edge_case    ///< case 2b: two edges from a corner with an acute domain angle (Definition 1)
};

inline const char* to_string(Quad_class c) {
  switch (c) {
    case Quad_class::interior: return "interior";
    case Quad_class::exterior: return "exterior";
    default: return "boundary";
  }
}

inline const char* to_string(Boundary_kind k) {
  switch (k) {
    case Boundary_kind::one_edge: return "one-edge";
    case Boundary_kind::separate_edges: return "separate-edges";
    case Boundary_kind::two_edge_case: return "two-edge";
    default: return "none";
  }
}

/// Why an internal node was split (section 6 needs it to undo splits): the
/// vertex or edge condition, the balance condition, or a refinement asked for
/// after the base level.
enum class Split_origin : std::uint8_t { none, condition, balance, refinement };

struct Quad_node {
  Cell cell;
  std::int32_t parent = -1;
  std::int32_t first_child = -1;  ///< children are first_child + child index (0..3); -1 for a leaf
  Quad_class cls = Quad_class::boundary;
  Boundary_kind kind = Boundary_kind::none;
  /// Class of every point of the border when no edge meets the border; boundary otherwise.
  Quad_class border_class = Quad_class::boundary;
  /// Input edges meeting the closed square; the first `proper_edges` of them meet the open square.
  std::vector<std::int32_t> edges;
  std::int32_t proper_edges = 0;
  Split_origin split_origin = Split_origin::none;
  /// Created after the base level (section 6): its sibling group may be
  /// merged away again. The base tree's nodes never are.
  bool adapted = false;
  /// A slot on the free list (its sibling group was merged away); not in the tree.
  bool freed = false;

  bool is_leaf() const { return first_child < 0; }
  bool in_domain() const { return cls != Quad_class::exterior; }
};

}  // namespace nonobtuse

#endif
