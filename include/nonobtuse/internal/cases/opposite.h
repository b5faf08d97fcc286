// Section 5.3 (Case 1b): one input edge crossing OPPOSING sides of a leaf.
//
// Paper names: BA-0, BA-1.1, BA-1.2, BA-2a, BA-2b (5.3.1, below-above) and
// BB-0, BB-1.1..1.3, BB-2.1..2.3, BB-3, BB'-0, BB'-1 (5.3.2, below-below).
// Everything is exact (GMP rationals); no constant of this file is a decimal.
//
// Contract of triangulate_opposite(): the chord joins (0, yl) on the LEFT side
// and (2, yr) on the RIGHT side, in either direction, the domain on the left of
// e1 -> e2; corners allowed (the dispatcher sends every chord with an endpoint
// at a corner here), but not yl = yr = 0 nor yl = yr = 2 (along a side).
// Midpoint flags are read only where the midpoint lies on the region's border
// (as region_boundary() does); the contract says the others are false.
//
// Normal form. The four symmetries of the square that keep the left and right
// sides (identity, Rx: x -> 2-x, Ry: y -> 2-y, Rpi = Rx Ry) reduce every leaf
// to one of three canonical regions, in all of which L = (0, yl) is the left
// end, R = (2, yr) the right end and yl <= yr (positive or zero slope):
//   1. if the domain lies below the chord, apply Rpi (domain now above);
//   2. if yl > yr, apply Rx (the text's "negative slope ... horizontal
//      reflection"; it also maps above-below to below-above, see below);
//   3. now the domain is above the chord and yl <= yr:
//        yr <= 1          -> BB  (upper side, midpoints m1, m2, m3 possible)
//        yl <  1 < yr     -> BA  (upper side, midpoints m1, m2 possible)
//        1 <= yl, 1 < yr  -> above-above: apply Rpi, giving the LOWER side of
//                            the below-below chord (0, 2-yr) - (2, 2-yl) -> BB'
//                            (midpoint m4 only).
// Midpoint rule: an endpoint exactly at its side's midpoint takes the class
// of the other endpoint (yl < 1 = yr is below-below, yl = 1 < yr is
// above-above); the bisector chord yl = yr = 1 is BB seen from the domain.
// Text vs. frame: the text calls above-below "a rotation of below-above", but
// with the chord entering from the left the pi-rotation maps above-below to
// itself; the map that works is Rx (step 2). Reflections reverse orientation:
// triangles are mapped back and their vertex order reversed.
//
// Midpoint index k.j (figures 14/15 are lost; reconstructed from the text,
// which names the midpoints each case uses): k = number of midpoints, j = the
// j-th k-subset in lexicographic order of the midpoint labels:
//   BA-1.1 {m1}  BA-1.2 {m2}  BA-2 {m1,m2}
//   BB-1.1 {m1}  BB-1.2 {m2}  BB-1.3 {m3}
//   BB-2.1 {m1,m2}  BB-2.2 {m1,m3}  BB-2.3 {m2,m3}  BB-3 {m1,m2,m3}
//   BB'-0 {}  BB'-1 {m4}
// Corner entries (L = c1 or R = c3 in the normal form): the paper's triangle
// that has both L and c1 (or R and c3) as vertices collapses; it is left out
// and the rest of the construction is unchanged (doc/cases_opposite.md).
#ifndef NONOBTUSE_INTERNAL_CASES_OPPOSITE_H
#define NONOBTUSE_INTERNAL_CASES_OPPOSITE_H

#include <nonobtuse/internal/cases/canonical_leaf.h>
#include <nonobtuse/internal/cases/case_registry.h>
#include <nonobtuse/internal/cases/constructions.h>
#include <nonobtuse/internal/cases/square_symmetry.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {

/// A leaf of section 5.3 in normal form: L = (0, yl), R = (2, yr), yl <= yr.
/// `upper`: the domain is above the chord (BA, BB), else below it (BB').
/// m1..m4 are the midpoints on the region's border (the others are false).
struct Opposite_normal_form {
  Rational yl, yr;
  bool upper = true;
  bool m1 = false, m2 = false, m3 = false, m4 = false;
  Point L() const { return pt(Rational(0), yl); }
  Point R() const { return pt(Rational(2), yr); }
};

// The exact constructions (tri, foot, note1, named) are in constructions.h;
// the harness (test/test_cases_opposite.cpp) names foot through this namespace.
namespace opposite_detail {
using cases::foot;
}  // namespace opposite_detail

// ---------------------------------------------------------------------------
// 5.3.1 below-above, normal form: domain above L -> R, yl < 1 < yr
// (L = c1 when yl = 0, R = c3 when yr = 2).

/// BA-0 (5.3.1): "e2 must be located above the midpoint on the right, and so
/// e2 must be in acute position relative to c2e1": (L, R, c2) + (R, c3, c2).
/// Rests on Definition 8: R is between the perpendiculars to the vertical
/// segment L c2 (yl <= yr <= 2) and outside its disk (centre x = 0, radius <= 1).
inline Case_triangles triangulate_BA_0(const Opposite_normal_form& f) {
  std::vector<Exact_triangle> t{tri(f.L(), f.R(), c2())};
  if (f.yr < 2) t.push_back(tri(f.R(), c3(), c2(), true));  // vanishes when R = c3
  return t;
}

/// BA-1.1 (5.3.1, midpoint m1): "e2 must be in acute position to c2m1. Point b
/// is then located in accordance with note 1 ... angle e1 m1 e2 must be
/// obtuse, since e2 is above m1" ((yl-1)(yr-1) < 0). Note 1 on (L, R, m1).
inline Case_triangles triangulate_BA_1_1(const Opposite_normal_form& f) {
  std::vector<Exact_triangle> t;
  note1(t, f.L(), f.R(), m1());  // always split: the angle at m1 is obtuse
  t.push_back(tri(m1(), f.R(), c2()));
  if (f.yr < 2) t.push_back(tri(f.R(), c3(), c2(), true));
  return t;
}

/// BA-1.2 (5.3.1, midpoint m2): "both angle e2 e1 m2 and angle m2 e2 e1 [are]
/// acute. The remaining angle, e1 m2 e2, may or may not be acute, but if it is
/// not, point b is placed according to note 1." Obtuse iff (2-yl)(2-yr) < 1.
inline Case_triangles triangulate_BA_1_2(const Opposite_normal_form& f) {
  std::vector<Exact_triangle> t;
  note1(t, f.L(), f.R(), m2());
  if (f.yr < 2) t.push_back(tri(f.R(), c3(), m2(), true));
  t.push_back(tri(m2(), c2(), f.L(), true));
  return t;
}

/// BA-2a (5.3.1, midpoints m1, m2, centre a strictly inside the domain):
/// "Point e2 is in acute position to a m2, and point b is located to split the
/// obtuse angle e1 a e2, as described in note 1" (a-e1 . a-e2 = -1 +
/// (yl-1)(yr-1) < -1). Rectangle corners c2, a, m1 give right triangles.
inline Case_triangles triangulate_BA_2a(const Opposite_normal_form& f) {
  const Point a = center();
  std::vector<Exact_triangle> t{tri(c2(), m1(), m2(), true), tri(m1(), a, m2(), true), tri(m1(), f.L(), a, true)};
  note1(t, f.L(), f.R(), a);  // always split
  t.push_back(tri(a, f.R(), m2()));
  // R = c3 cannot occur here: a strictly above L c3 would need yl + 2 < 2.
  t.push_back(tri(f.R(), c3(), m2(), true));
  return t;
}

/// BA-2b (5.3.1, midpoints m1, m2, centre a not strictly inside the domain, a
/// on the chord included): p = chord meets the horizontal bisector, p.x <= 1;
/// "p is in acute position to c2 m2 ... angle m2 e2 e1 cannot be obtuse ...
/// angle e2 p m2 is certainly not [obtuse] ... if angle p m2 e2 is obtuse, point
/// b is situated as in note 1." (The text's "angle m2 p m1 is certainly obtuse"
/// is only "not acute": it is right when p = a; the conclusion still holds.)
inline Case_triangles triangulate_BA_2b(const Opposite_normal_form& f) {
  // p on L R at y = 1: x = 2 (1 - yl) / (yr - yl), in (0, 1].
  const Point p = pt(Rational(2 * (1 - f.yl) / (f.yr - f.yl)), Rational(1));
  std::vector<Exact_triangle> t{tri(f.L(), p, m1(), true), tri(m1(), p, c2()), tri(c2(), p, m2())};
  note1(t, p, f.R(), m2());  // split iff p.x + 1 < yr
  if (f.yr < 2) t.push_back(tri(f.R(), c3(), m2(), true));
  return t;
}

// ---------------------------------------------------------------------------
// 5.3.2 below-below, normal form: domain above L -> R, 0 <= yl <= yr <= 1
// (not yl = yr = 0). m1 only if yl < 1, m3 only if yr < 1.

/// BB-0 (5.3.2): "since the slope of e1e2 is positive, e2 must be in acute
/// position to c2e1" (Definition 8: yl <= yr keeps R between the
/// perpendiculars to L c2). (L, R, c2) + (R, c3, c2).
inline Case_triangles triangulate_BB_0(const Opposite_normal_form& f) {
  return {tri(f.L(), f.R(), c2()), tri(f.R(), c3(), c2(), true)};
}

/// BB-1.1 (5.3.2, m1): "Since point e2 is bound to be below m1, m1 must be in
/// acute position to c3e2, and for the same reason e2 is in acute position to
/// m1e1." (L, R, m1) + (m1, R, c3) + (m1, c3, c2).
inline Case_triangles triangulate_BB_1_1(const Opposite_normal_form& f) {
  return {tri(f.L(), f.R(), m1()), tri(m1(), f.R(), c3()), tri(m1(), c3(), c2(), true)};
}

/// BB-1.2 (5.3.2, m2): "e1 and e2 are below the horizontal bisector. Hence,
/// m2 is in acute position to e1e2" (m2-L . m2-R = (2-yl)(2-yr) - 1 >= 0).
inline Case_triangles triangulate_BB_1_2(const Opposite_normal_form& f) {
  return {tri(f.L(), f.R(), m2()), tri(f.R(), c3(), m2(), true), tri(m2(), c2(), f.L(), true)};
}

/// The centre fan shared by BB-1.3 and BB-2.3: (c2, L, a), note 1 on (L, R, a)
/// ("angle e1 a e2 is certain to be at least pi/2": -1 + (1-yl)(1-yr) < 0),
/// (R, m3, a), (m3, c3, a).
inline void bb_centre_fan(std::vector<Exact_triangle>& t, const Opposite_normal_form& f) {
  const Point a = center();
  t.push_back(tri(c2(), f.L(), a));
  note1(t, f.L(), f.R(), a);
  t.push_back(tri(f.R(), m3(), a, true));
  t.push_back(tri(m3(), c3(), a, true));
}

/// BB-1.3 (5.3.2, m3): "Point a, being the center, must be in acute position
/// relative to c2e1 ... angle e1 a e2 is certain to be at least pi/2 ... By
/// note 1, point b can be placed to split the obtuse angle." Plus (a, c3, c2).
inline Case_triangles triangulate_BB_1_3(const Opposite_normal_form& f) {
  std::vector<Exact_triangle> t;
  bb_centre_fan(t, f);
  t.push_back(tri(center(), c3(), c2(), true));
  return t;
}

/// BB-2.1 (5.3.2, m1, m2): "e2 must lie below the center, angle m1 m2 e2
/// cannot be larger than pi/2 ... putting e2 in acute position to m1m2. As with
/// BB-1.1, e2 is also in acute position relative to e1m1."
inline Case_triangles triangulate_BB_2_1(const Opposite_normal_form& f) {
  return {tri(f.L(), f.R(), m1()), tri(m1(), f.R(), m2()), tri(m2(), f.R(), c3(), true), tri(m2(), c2(), m1(), true)};
}

/// BB-2.2 (5.3.2, m1, m3): "as with BB-1.1, point e2 is in acute position to
/// e1m1." (L, R, m1), then the right triangle (m1, R, m3) (right at m3) and the
/// upper half split along m1 c3.
inline Case_triangles triangulate_BB_2_2(const Opposite_normal_form& f) {
  return {tri(f.L(), f.R(), m1()), tri(m1(), f.R(), m3(), true), tri(m1(), m3(), c3(), true),
          tri(m1(), c3(), c2(), true)};
}

/// BB-2.3 (5.3.2, m2, m3): "a trivial modification of BB-1.3": the centre fan,
/// then (a, c3, m2) and (a, m2, c2), both right at m2.
inline Case_triangles triangulate_BB_2_3(const Opposite_normal_form& f) {
  std::vector<Exact_triangle> t;
  bb_centre_fan(t, f);
  t.push_back(tri(center(), c3(), m2(), true));
  t.push_back(tri(center(), m2(), c2(), true));
  return t;
}

/// BB-3 (5.3.2, m1, m2, m3): "a trivial modification of BB-2.2": (L, R, m1),
/// (m1, R, m3), and the upper half fanned from m2 (three right triangles).
inline Case_triangles triangulate_BB_3(const Opposite_normal_form& f) {
  return {tri(f.L(), f.R(), m1()), tri(m1(), f.R(), m3(), true), tri(m1(), m3(), m2(), true),
          tri(m3(), c3(), m2(), true), tri(m2(), c2(), m1(), true)};
}

// ---------------------------------------------------------------------------
// 5.3.2 the other side, normal form: domain BELOW R -> L, 0 <= yl <= yr <= 1,
// yl < 1 (L = c1 when yl = 0). Only m4 can be on its border.

/// BB'-0 (5.3.2): "The slope of e1e2 is positive, and so e1 must be in acute
/// position to e2c4." (L, c1, c4) + (L, c4, R).
inline Case_triangles triangulate_BBp_0(const Opposite_normal_form& f) {
  std::vector<Exact_triangle> t;
  if (f.yl > 0) t.push_back(tri(f.L(), c1(), c4(), true));  // vanishes when L = c1
  t.push_back(tri(f.L(), c4(), f.R(), f.yl == 0));
  return t;
}

/// BB'-1 (5.3.2, m4): "Since e1 and e2 are both bound to be below the
/// horizontal bisector, angle e2 m4 e1 is necessarily obtuse (-1 + yl yr < 0).
/// Thus, both angle m4 e1 e2 and angle e1 e2 m4 must be acute, and point b can
/// be located as per note 1."
inline Case_triangles triangulate_BBp_1(const Opposite_normal_form& f) {
  std::vector<Exact_triangle> t;
  if (f.yl > 0) t.push_back(tri(f.L(), c1(), m4(), true));
  t.push_back(tri(m4(), c4(), f.R(), true));
  note1(t, f.R(), f.L(), m4());  // always split
  return t;
}

// ---------------------------------------------------------------------------
// Routing.

/// The normal form of a section-5.3 leaf and the symmetry that produces it:
/// a product of the flips x -> 2 - x and y -> 2 - y, so an involution.
/// Throws std::invalid_argument outside the contract.
inline std::pair<Opposite_normal_form, Square_symmetry> opposite_normal_form(const One_edge_leaf& leaf) {
  const bool left_to_right = leaf.e1.x == 0 && leaf.e2.x == 2;
  if (!(left_to_right || (leaf.e1.x == 2 && leaf.e2.x == 0)))
    throw std::invalid_argument("triangulate_opposite: chord must join the left and right sides");
  const Point& l = left_to_right ? leaf.e1 : leaf.e2;
  const Point& r = left_to_right ? leaf.e2 : leaf.e1;
  if (l.y < 0 || l.y > 2 || r.y < 0 || r.y > 2 || (l.y == r.y && (l.y == 0 || l.y == 2)))
    throw std::invalid_argument("triangulate_opposite: chord " + to_string(leaf.e1) + " -> " + to_string(leaf.e2) +
                                " is outside the contract");
  Square_symmetry s;
  Rational yl = l.y, yr = r.y;
  // 1. domain below (right-to-left chord): rotate by pi.
  if (!left_to_right) {
    s = Square_symmetry::rotation(2);
    std::swap(yl, yr);
    yl = 2 - yl;
    yr = 2 - yr;
  }
  // 2. negative slope: reflect x -> 2 - x.
  if (yl > yr) {
    s = Square_symmetry::horizontal_flip().after(s);
    std::swap(yl, yr);
  }
  Opposite_normal_form f;
  // 3. above-above: rotate by pi onto the lower side of a below-below chord.
  if (yl >= 1 && yr > 1) {
    s = Square_symmetry::rotation(2).after(s);
    f.upper = false;
    f.yl = 2 - yr;
    f.yr = 2 - yl;
  } else {
    f.yl = yl;
    f.yr = yr;
  }
  // Midpoints of the normal form: m_i there is s(m_i) of the leaf.
  auto flag = [&](const Point& m) {
    const Point q = s(m);
    for (int i = 0; i < 4; ++i)
      if (midpoint(i) == q) return bool(leaf.midpoint[std::size_t(i)]);
    return false;
  };
  if (f.upper) {
    f.m1 = f.yl < 1 && flag(m1());
    f.m2 = flag(m2());
    f.m3 = f.yr < 1 && flag(m3());
  } else {
    f.m4 = flag(m4());
  }
  return {f, s};
}

/// An atlas example: the chord (0, yl/8) -> (2, yr/8) with the domain above
/// it, or reversed (`other`: the domain below), midpoint flags m1..m4.
inline One_edge_leaf opposite_example(long yl, long yr, std::array<bool, 4> m, bool other = false) {
  const Point L = pt(Rational(0), ratio(yl, 8)), R = pt(Rational(2), ratio(yr, 8));
  return other ? One_edge_leaf{R, L, m} : One_edge_leaf{L, R, m};
}

/// Every case of section 5.3 (case_registry.h), on the normal form: key =
/// the midpoint set of the upper side, other_side | m4 for the lower side
/// (BB'). The BB entries come first: BA is the rest of its key (yr > 1).
inline const std::array<Case_entry<Opposite_normal_form, One_edge_leaf>, 15>& opposite_cases() {
  static const std::array<Case_entry<Opposite_normal_form, One_edge_leaf>, 15> table{{
      {"BB-0", "positive slope: R between the perpendiculars to L c2", "yr <= 1", 0,
       [](const Opposite_normal_form& f) { return f.yr <= 1; },
       triangulate_BB_0,
       [] { return opposite_example(2, 6, {{false, false, false, false}}); },
       text_is_library("with the positive slope the text assumes (unreflected (0, 1/2) -> (2, 1/4) is obtuse at e1, test)")},
      {"BB-1.1", "m1 acute to c3 R; R acute to m1 L", "yr <= 1", key_m1,
       [](const Opposite_normal_form& f) { return f.yr <= 1; },
       triangulate_BB_1_1,
       [] { return opposite_example(2, 6, {{true, false, false, false}}); },
       text_is_library()},
      {"BB-1.2", "m2 acute to L R: (2 - yl)(2 - yr) >= 1", "yr <= 1", key_m2,
       [](const Opposite_normal_form& f) { return f.yr <= 1; },
       triangulate_BB_1_2,
       [] { return opposite_example(2, 6, {{false, true, false, false}}); },
       text_is_library()},
      {"BB-1.3", "a acute to c2 L; Note 1 at a", "yr <= 1", key_m3,
       [](const Opposite_normal_form& f) { return f.yr <= 1; },
       triangulate_BB_1_3,
       [] { return opposite_example(2, 6, {{false, false, true, false}}); },
       text_is_library()},
      {"BB-2.1", "R acute to m1 m2: angle at m2 = 1 - yr >= 0", "yr <= 1", key_m1 | key_m2,
       [](const Opposite_normal_form& f) { return f.yr <= 1; },
       triangulate_BB_2_1,
       [] { return opposite_example(2, 6, {{true, true, false, false}}); },
       text_is_library()},
      {"BB-2.2", "R acute to L m1; right angles at m3, c2", "yr <= 1", key_m1 | key_m3,
       [](const Opposite_normal_form& f) { return f.yr <= 1; },
       triangulate_BB_2_2,
       [] { return opposite_example(2, 6, {{true, false, true, false}}); },
       text_is_library()},
      {"BB-2.3", "as BB-1.3", "yr <= 1", key_m2 | key_m3,
       [](const Opposite_normal_form& f) { return f.yr <= 1; },
       triangulate_BB_2_3,
       [] { return opposite_example(2, 6, {{false, true, true, false}}); },
       text_is_library()},
      {"BB-3", "as BB-2.2", "yr <= 1", key_m1 | key_m2 | key_m3,
       [](const Opposite_normal_form& f) { return f.yr <= 1; },
       triangulate_BB_3,
       [] { return opposite_example(2, 6, {{true, true, true, false}}); },
       text_is_library()},
      {"BA-0", "Def. 8: R between the perpendiculars to L c2, outside Disk(L, c2)", "yl < 1 < yr", 0,
       nullptr,
       triangulate_BA_0,
       [] { return opposite_example(3, 13, {{false, false, false, false}}); },
       text_is_library()},
      {"BA-1.1", "angle e1 m1 e2 obtuse: (yl - 1)(yr - 1) < 0; Note 1", "yl < 1 < yr", key_m1,
       nullptr,
       triangulate_BA_1_1,
       [] { return opposite_example(3, 13, {{true, false, false, false}}); },
       text_is_library()},
      {"BA-1.2", "angles at e1, e2 acute; Note 1 at m2 iff (2 - yl)(2 - yr) < 1", "yl < 1 < yr", key_m2,
       nullptr,
       triangulate_BA_1_2,
       [] { return opposite_example(1, 14, {{false, true, false, false}}); },
       text_variant("text BA-1.2 ", text_splits_where_not_acute)},
      {"BA-2a", "R acute to a m2; Note 1 at a", "yl < 1 < yr, a strictly above the chord (yl + yr < 2)", key_m1 | key_m2,
       [](const Opposite_normal_form& f) { return orientation(f.L(), f.R(), center()) > 0; },
       triangulate_BA_2a,
       [] { return opposite_example(2, 11, {{true, true, false, false}}); },
       text_variant("text BA-2 ", "the text uses BA-2a if \"the domain contains the center\"; the library only if a is strictly above the chord")},
      {"BA-2b", "p acute to c2 m2; Note 1 at p iff p.x + 1 < yr", "otherwise (yl + yr >= 2)", key_m1 | key_m2,
       nullptr,
       triangulate_BA_2b,
       [] { return opposite_example(6, 14, {{true, true, false, false}}); },
       text_variant("text BA-2 ", "\"angle m2 p m1 is certainly obtuse\" is only \"not acute\" (right at p = a); the conclusion holds")},
      {"BB'-0", "positive slope: L acute to R c4", "", other_side,
       nullptr,
       triangulate_BBp_0,
       [] { return opposite_example(2, 6, {{false, false, false, false}}, true); },
       text_is_library()},
      {"BB'-1", "angle e2 m4 e1: -1 + yl yr < 0; Note 1", "", other_side | key_m4,
       nullptr,
       triangulate_BBp_1,
       [] { return opposite_example(2, 6, {{false, false, false, true}}, true); },
       text_is_library()},
  }};
  return table;
}

/// The normal form's key.
inline unsigned opposite_key(const Opposite_normal_form& f) {
  if (!f.upper) return other_side | (f.m4 ? key_m4 : 0u);
  return (f.m1 ? key_m1 : 0u) | (f.m2 ? key_m2 : 0u) | (f.m3 ? key_m3 : 0u);
}

/// Triangulates a normal form (triangles in the normal-form frame).
inline Case_result triangulate_opposite_normal_form(const Opposite_normal_form& f) {
  return triangulate_by_table(opposite_cases(), opposite_key(f), f, "opposite-sides");
}

/// Section 5.3 entry: a one-edge leaf whose chord joins the left and right
/// sides (see the contract at the top of this file), its triangles then
/// moved by `back` (the caller's way back to its own frame): one pass over
/// the triangles for both symmetries, the same exact points and vertex
/// order as two passes.
inline Case_result triangulate_opposite(const One_edge_leaf& leaf, const Square_symmetry& back) {
  const auto [f, s] = opposite_normal_form(leaf);
  Case_result r = triangulate_opposite_normal_form(f);
  back.after(s.inverse()).apply(r);
  return r;
}
inline Case_result triangulate_opposite(const One_edge_leaf& leaf) {
  return triangulate_opposite(leaf, Square_symmetry::identity());
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
