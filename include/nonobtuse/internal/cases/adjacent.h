// Section 5.2 router: an input edge crossing adjacent sides, brought to the
// canonical position "enters on the left side, exits on the bottom side"
// (shared corner c1) by the dispatcher. Here:
//  * the paper's reflection (vertical reflection then a quarter turn: the
//    diagonal y = x) makes |c1 e1| <= |c1 e2|, i.e. yl <= xb;
//  * then below-left (BL: xb <= 1), below-right (BR: yl <= 1 < xb) or
//    above-right (AR: 1 < yl, 1 < xb). Entry or exit exactly at a midpoint
//    counts as "below"/"left" (documented in doc/cases.md); above-left is the
//    reflection of below-right and never reaches the families.
#ifndef NONOBTUSE_INTERNAL_CASES_ADJACENT_H
#define NONOBTUSE_INTERNAL_CASES_ADJACENT_H

#include <nonobtuse/internal/cases/adjacent_above_right.h>
#include <nonobtuse/internal/cases/adjacent_below_left.h>
#include <nonobtuse/internal/cases/adjacent_below_right.h>
#include <nonobtuse/internal/cases/canonical_leaf.h>
#include <nonobtuse/internal/cases/square_symmetry.h>

namespace nonobtuse {
namespace internal {
namespace cases {

/// Which adjacent family a canonical chord (left side <-> bottom side) belongs to.
enum class Adjacent_family { below_left, below_right, above_right };

inline Adjacent_family adjacent_family(const Rational& yl, const Rational& xb) {
  if (xb <= 1) return Adjacent_family::below_left;
  if (yl <= 1) return Adjacent_family::below_right;
  return Adjacent_family::above_right;
}

/// Chord endpoints on the open left side (x = 0) and the open bottom side
/// (y = 0), either direction; the triangles then moved by `back` (the
/// caller's way back to its own frame), in one pass with the reflection
/// taken here: the same exact points and vertex order as a pass for each.
inline Case_result triangulate_adjacent(const One_edge_leaf& leaf, const Square_symmetry& back) {
  const Point& L = leaf.e1.x == 0 ? leaf.e1 : leaf.e2;
  const Point& B = leaf.e1.x == 0 ? leaf.e2 : leaf.e1;
  if (L.y > B.x) {
    const Square_symmetry s = Square_symmetry::diagonal_reflection();
    return triangulate_adjacent(s(leaf), back.after(s.inverse()));
  }
  Case_result r;
  switch (adjacent_family(L.y, B.x)) {
    case Adjacent_family::below_left: r = triangulate_BL(leaf); break;
    case Adjacent_family::below_right: r = triangulate_BR(leaf); break;
    default: r = triangulate_AR(leaf);
  }
  back.apply(r);
  return r;
}
inline Case_result triangulate_adjacent(const One_edge_leaf& leaf) {
  return triangulate_adjacent(leaf, Square_symmetry::identity());
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
