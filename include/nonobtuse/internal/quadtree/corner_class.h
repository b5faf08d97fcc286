// The class of a quad's corner read from the tree around it, instead of
// Theorem 1's border walk (border_walk.h).
//
// A point a off the curve that lies in the closed square of a quad S no edge
// enters has S's class: a small disk around a misses the curve and meets the
// open square. A corner of node n is a corner of n's ancestors while it is
// their anchor; above that it is a side midpoint or the centre of an
// ancestor, shared with one or three of that ancestor's children, and with
// their children at it, down the tree. If one of those quads is interior or
// exterior it gives the corner's class; if all of them are boundary quads the
// tree does not tell (the caller walks). The answer is a fact of the domain,
// so the tree built is the same whichever way a class is found.
#ifndef NONOBTUSE_INTERNAL_QUADTREE_CORNER_CLASS_H
#define NONOBTUSE_INTERNAL_QUADTREE_CORNER_CLASS_H

#include <nonobtuse/internal/quadtree/cell.h>
#include <nonobtuse/internal/quadtree/quad_node.h>

#include <cstdint>

namespace nonobtuse {
namespace internal {

/// Child index (bit 0 right, bit 1 upper) of the child of a quad at its corner k.
inline int child_at_corner(int k) {
  static constexpr int child_of_corner[4] = {0, 1, 3, 2};
  return child_of_corner[k & 3];
}

/// Class of corner k of node n, which must be off the curve, from the quads
/// of the tree around it that no edge enters; Quad_class::boundary if every
/// quad there is a boundary quad. `node(id)` gives a node of the tree.
/// Only the children of nodes whose first_child is below `children_below`
/// are looked at (the others count as leaves): the level-parallel build
/// (build.h) reads a tree whose newest level other threads are writing, and
/// asks again with the bound a sequential build had.
template <class Node_of>
Quad_class corner_class_from_tree(const Node_of& node, std::int32_t n, int k,
                                  std::int32_t children_below = INT32_MAX) {
  // Corner offsets in units of a child's side, from its lower-left corner.
  static constexpr int cx[4] = {0, 1, 1, 0}, cy[4] = {0, 0, 1, 1};
  for (;;) {
    const Quad_node& q = node(n);
    if (q.cls != Quad_class::boundary) return q.cls;
    // The root's border, off the curve, is exterior (build() sets it so).
    if (q.parent < 0) return q.border_class;
    const int i = q.cell().child_index();
    // The corner in the parent's 3 x 3 lattice of its children's corners.
    const int X = (i & 1) + cx[k & 3], Y = (i >> 1) + cy[k & 3];
    if ((X & 1) == 0 && (Y & 1) == 0) {  // a corner of the parent too
      k = X == 0 ? (Y == 0 ? lower_left : upper_left) : (Y == 0 ? lower_right : upper_right);
      n = q.parent;
      continue;
    }
    const Quad_node& p = node(q.parent);
    for (int j = 0; j < 4; ++j) {
      const int jx = j & 1, jy = j >> 1;
      if (j == i || X < jx || X > jx + 1 || Y < jy || Y > jy + 1) continue;
      // The point is corner kj of sibling j; follow its children at that corner down.
      const int kj = X == jx ? (Y == jy ? lower_left : upper_left) : (Y == jy ? lower_right : upper_right);
      for (std::int32_t m = p.first_child + j;;) {
        const Quad_node& s = node(m);
        if (s.cls != Quad_class::boundary) return s.cls;
        if (s.is_leaf() || s.first_child >= children_below) break;
        m = s.first_child + child_at_corner(kj);
      }
    }
    return Quad_class::boundary;
  }
}

}  // namespace internal
}  // namespace nonobtuse

#endif
