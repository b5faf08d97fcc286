// Section 5.5 (case 2b): two-edge leaves (Definition 1), in the canonical
// position of canonical_leaf.h: the two input edges meet at c2 = (0,2), the
// domain is the wedge c2, e1, (side points), e2 counter-clockwise, e1 = (x1,0)
// on the bottom side. 5.5.1: e2 = (x2,0) on the bottom side too (e2 = c4
// included); 5.5.2: e2 = (2,y2) on the right side, 0 < y2 < 2. The balance
// condition does not apply, so the quad sides carry any number of fixed
// points; the two edges c2e1 and c2e2 are free (any number of points).
//
// What the harness (test/test_cases_two_edge.cpp) found, derived in
// doc/cases_two_edge.md:
//  * The text's 5.5.1 construction (parallels to c2e2 through the bottom
//    points up to c2e1, perpendiculars to c2e2 from there) leaves, next to
//    the bottom side, right trapezoids A'_k V_k V_k+1 D'_k (A'_k, D'_k on the
//    perpendicular from e1 to c2e2). Only the diagonal A'_k V_k+1 can work,
//    and it works iff Corollary 1 holds in the band: h^2 >= c (b - c)
//    (equivalently: V_k+1 is not right of the foot of A'_k on the bottom
//    side). It fails already for ONE side point right of the foot of that
//    perpendicular, e.g. e1 = (1/4,0), e2 = (15/8,0), point (3/2,0).
//  * Replacement 5.5.1*: also drop the perpendicular to c2e2 from every
//    bottom point. In the frame of c2e2 all these lines form a staircase
//    grid: rectangles (two right triangles each) and right triangles whose
//    hypotenuse lies on c2e1 or on the bottom side. Every triangle is right
//    by construction, for every input; 2 (n+1)^2 triangles for n points.
//  * 5.5.2's lower part (horizontals from the right-side points to c2e1,
//    verticals from e1, from those intersections and from the bottom points)
//    is an axis-parallel grid and always works; its upper triangle (c2,
//    b, e2) "like 5.5.1" inherits the 5.5.1 failure and gets 5.5.1* there.
// The entry point uses the text's construction whenever its exact test holds
// (names "5.5.1", "5.5.2") and the replacement otherwise ("5.5.1*", "5.5.2*").
// 5.5.1* fills with the merged construction of two_edge_merged.h by default
// (Apex_fill; the graded fill of two_edge_graded.h below three points, far
// smaller above; the grid stays as the reference and as 5.5.2*'s default).
// The fill is a field of the frame the table's constructions read, so the
// dispatcher and a test asking for the grid take the same path.
#ifndef NONOBTUSE_INTERNAL_CASES_TWO_EDGE_H
#define NONOBTUSE_INTERNAL_CASES_TWO_EDGE_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/cases/canonical_leaf.h>
#include <nonobtuse/internal/cases/case_registry.h>

#include <string>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {

/// A triangle (apex, e1, e2), counter-clockwise, with its angle at e1 not
/// acute (so the angles at apex and e2 are acute) and fixed points `base`
/// strictly inside the side e1e2, ordered from e1. The sides apex-e1 and
/// apex-e2 are free. 5.5.1 is one; 5.5.2's upper part is another.
struct Apex_triangle {
  Point apex, e1, e2;
  std::vector<Point> base;
};

namespace two_edge_detail {

/// The frame of c2e2 ("apex-e2"): s(P) = dot(P - apex, d), t(P) = cross(P - apex, d),
/// d = e2 - apex, a similarity (scale |d|, mirrored) with rational inverse
/// P = apex + (s d + t n) / |d|^2, n = (d.y, -d.x). t is |d| times the distance
/// to the line apex-e2, s is |d| times the coordinate along it.
struct Apex_frame {
  Point a;
  Rational dx, dy, dd;
  Apex_frame(const Point& apex, const Point& e2) : a(apex), dx(e2.x - apex.x), dy(e2.y - apex.y) {
    dd = dx * dx + dy * dy;
  }
  Rational s(const Point& p) const { return (p.x - a.x) * dx + (p.y - a.y) * dy; }
  Rational t(const Point& p) const { return (p.x - a.x) * dy - (p.y - a.y) * dx; }
  /// Offset of column s (a line perpendicular to apex-e2).
  Point column(const Rational& s) const {
    const Rational k = s / dd;
    return {k * dx, k * dy};
  }
  /// Offset of level t (a line parallel to apex-e2).
  Point level(const Rational& t) const {
    const Rational k = t / dd;
    return {k * dy, -(k * dx)};
  }
};

/// The data both 5.5.1 constructions share. Base vertices V_0 = e2,
/// V_1 .. V_n = base points from e2 back to e1, V_n+1 = e1; level tau_j = t(V_j)
/// (increasing, tau_0 = 0), rho_j = s(V_j). Columns q = -1 .. 2n+1 in s order:
/// sigma_0 = 0 (apex), sigma_1 .. sigma_n+1 (sigma_j = tau_j s(e1)/t(e1): where
/// the parallel to apex-e2 at level tau_j meets apex-e1; sigma_n+1 = s(e1) is
/// the perpendicular from e1), then rho_n .. rho_0 = |d|^2 (e2).
struct Apex_grid {
  Apex_frame f;
  std::size_t n;
  std::vector<Point> V;
  std::vector<Rational> tau, rho;
  std::vector<Point> col_offset, lev_offset;  // col_offset[q + 1], lev_offset[j]
  Rational se1;

  explicit Apex_grid(const Apex_triangle& T) : f(T.apex, T.e2), n(T.base.size()) {
    V.reserve(n + 2);
    V.push_back(T.e2);
    for (std::size_t i = n; i-- > 0;) V.push_back(T.base[i]);
    V.push_back(T.e1);
    for (const Point& v : V) {
      tau.push_back(f.t(v));
      rho.push_back(f.s(v));
    }
    se1 = rho[n + 1];
    const Rational k = se1 / tau[n + 1];
    col_offset.push_back(f.column(Rational(0)));
    for (std::size_t j = 1; j <= n + 1; ++j) col_offset.push_back(f.column(tau[j] * k));
    for (std::size_t j = n + 1; j-- > 0;) col_offset.push_back(f.column(rho[j]));
    for (const Rational& t : tau) lev_offset.push_back(f.level(t));
  }
  /// Grid vertex of column q (-1 .. 2n+1) at level j.
  Point at(long q, std::size_t j) const {
    const Point& c = col_offset[std::size_t(q + 1)];
    const Point& l = lev_offset[j];
    return {f.a.x + c.x + l.x, f.a.y + c.y + l.y};
  }
};

/// Adds a triangle given counter-clockwise in the (s, t) frame; the frame is
/// mirrored, so it is reversed to be counter-clockwise in the plane.
inline void emit_st(std::vector<Exact_triangle>& out, const Point& p, const Point& q, const Point& r, bool right) {
  out.push_back({{p, r, q}, right});
}

inline void emit(std::vector<Exact_triangle>& out, const Point& p, const Point& q, const Point& r, bool right) {
  out.push_back({{p, q, r}, right});
}

/// Band j of both constructions, left of column `last`: the right triangle
/// on apex-e1 (hypotenuse W_j W_j+1, right angle at column j, level j) and
/// the rectangles between columns j .. last (two right triangles each).
/// `lo` holds the grid row at level j (columns j-1 .. ), `hi` receives the
/// row at level j+1 (columns j .. last), so every vertex is built once.
inline void apex_band_left(const Apex_grid& g, std::size_t j, long last, const std::vector<Point>& lo,
                           std::vector<Point>& hi, std::vector<Exact_triangle>& out) {
  const long q0 = long(j);
  hi.clear();
  for (long q = q0; q <= last; ++q) hi.push_back(g.at(q, j + 1));
  // lo[i] is column q0 - 1 + i, hi[i] is column q0 + i.
  emit_st(out, lo[0], lo[1], hi[0], true);
  for (long q = q0; q < last; ++q) {
    const std::size_t i = std::size_t(q - q0);
    emit_st(out, lo[i + 1], lo[i + 2], hi[i + 1], true);
    emit_st(out, lo[i + 1], hi[i + 1], hi[i], true);
  }
}

/// The grid row at level 0 (on apex-e2), columns -1 .. last.
inline std::vector<Point> apex_row0(const Apex_grid& g, long last) {
  std::vector<Point> r;
  for (long q = -1; q <= last; ++q) r.push_back(g.at(q, 0));
  return r;
}

}  // namespace two_edge_detail

/// Exact test of the text's 5.5.1 construction on an apex triangle: in every
/// band k (levels tau_k .. tau_k+1, k < n) the trapezoid A' = (s(e1), tau_k),
/// B' = V_k, C' = V_k+1, D' = (s(e1), tau_k+1) is split by A'C' into two
/// non-obtuse triangles iff the angle at C' is not obtuse. With h = tau_k+1 -
/// tau_k, b = rho_k - s(e1), c = rho_k+1 - s(e1) that is dot(A'-C', B'-C') =
/// h^2 - c (b - c) >= 0: Corollary 1 (rectangle w x z = b x h, x = c, y = h:
/// "if angle a e2 e1 is not obtuse, y >= x(w - x)/z"). The other diagonal B'D'
/// always leaves the angle at C' obtuse (dot = -c (b - c) < 0).
inline bool two_edge_text_5_5_1_holds(const Apex_triangle& T) {
  const two_edge_detail::Apex_grid g(T);
  for (std::size_t k = 0; k < g.n; ++k) {
    const Rational h = g.tau[k + 1] - g.tau[k];
    const Rational b = g.rho[k] - g.se1;
    const Rational c = g.rho[k + 1] - g.se1;
    if (h * h < c * (b - c)) return false;
  }
  return true;
}

/// Section 5.5.1 as written (figure 16 lost): "lines parallel to c2e2 at each
/// of the points along the bottom side ... Each such line intersects input
/// edge c2e1, and at each such intersection point a line perpendicular to
/// c2e2 is projected out to edge c2e2" (e1 included: its perpendicular is the
/// altitude of Note 1). Rectangles and right triangles on c2e1 on the left of
/// the altitude; right of it the trapezoids of two_edge_text_5_5_1_holds, cut
/// by their only possible diagonal A'C'. NOT non-obtuse for every input: the
/// harness keeps the exact counterexamples.
inline void triangulate_apex_text(const Apex_triangle& T, std::vector<Exact_triangle>& out) {
  using namespace two_edge_detail;
  const Apex_grid g(T);
  const long nn = long(g.n);
  std::vector<Point> lo = apex_row0(g, nn), hi;
  for (std::size_t j = 0; j <= g.n; ++j) {
    apex_band_left(g, j, nn, lo, hi, out);
    const Point& a = lo.back();             // A' on the altitude from e1 (column n, level j)
    const Point& b = g.V[j];                // B' = V_j
    const Point& c = g.V[j + 1];            // C' = V_j+1
    if (j == g.n) {
      emit_st(out, a, b, c, true);          // C' = D' = e1: right angle at A'
    } else {
      emit_st(out, a, b, c, false);         // the Corollary 1 triangle
      emit_st(out, a, c, hi.back(), true);  // right angle at D'
    }
    std::swap(lo, hi);
  }
}

/// Replacement 5.5.1*: the text's lines plus the perpendicular to c2e2 from
/// every base point, each line running until it meets c2e2, c2e1 or the base.
/// In the frame of c2e2 (levels parallel, columns perpendicular to it) band j
/// is crossed by exactly the columns started above it, sigma_j+1 .. sigma_n+1 =
/// rho_n+1 .. rho_j+1, so every cell is a rectangle (right angles by
/// construction), a right triangle with its hypotenuse on c2e1 (free) or a
/// right triangle with its hypotenuse V_j+1 V_j on the base (fixed, whole).
/// Vertices on the base are only the base points; every other new vertex is
/// inside or on the free sides. No lemma beyond "a rectangle's diagonal
/// makes two right triangles" is needed; the foot of e1 lies inside c2e2
/// because the angles at c2 and e2 are acute (angle at e1 not acute).
inline void triangulate_apex_grid(const Apex_triangle& T, std::vector<Exact_triangle>& out) {
  using namespace two_edge_detail;
  const Apex_grid g(T);
  const long nn = long(g.n);
  std::vector<Point> lo = apex_row0(g, 2 * nn + 1), hi;
  for (std::size_t j = 0; j <= g.n; ++j) {
    const long last = 2 * nn - long(j);  // column rho_j+1
    apex_band_left(g, j, last, lo, hi, out);
    // lo covers columns j-1 .. 2n+1-j: its last two are (rho_j+1, level j) and V_j.
    emit_st(out, lo[lo.size() - 2], g.V[j], g.V[j + 1], true);
    std::swap(lo, hi);
  }
}

/// Which fill 5.5.1* (and 5.5.2*'s upper triangle) uses: the graded one
/// (two_edge_graded.h, included at the end of this file), the full grid
/// above (5.5.2*'s default, and the graded one's reference), the banded one
/// (two_edge_banded.h) or the merged one (two_edge_merged.h; 5.5.1*'s
/// default, doc/cases_two_edge.md "The merged fill"); the others are asked
/// for by their tests and prover families, so that their results carry the
/// table's name.
enum class Apex_fill { grid, graded, banded, merged };

inline void triangulate_apex_graded(const Apex_triangle& T, std::vector<Exact_triangle>& out);
inline void triangulate_apex_banded(const Apex_triangle& T, std::vector<Exact_triangle>& out);
inline void triangulate_apex_merged(const Apex_triangle& T, std::vector<Exact_triangle>& out);
inline Apex_triangle cut_apex_bands(const Apex_triangle& T, std::vector<Exact_triangle>& out);

inline void triangulate_apex_replacement(const Apex_triangle& T, std::vector<Exact_triangle>& out, Apex_fill fill) {
  if (fill == Apex_fill::graded) triangulate_apex_graded(T, out);
  else if (fill == Apex_fill::banded) triangulate_apex_banded(T, out);
  else if (fill == Apex_fill::merged) triangulate_apex_merged(T, out);
  else triangulate_apex_grid(T, out);
}

inline Apex_triangle apex_triangle_5_5_1(const Two_edge_leaf& leaf) { return {c2(), leaf.e1, leaf.e2, leaf.side_points}; }

/// 5.5.2's split of the side points: bottom points (x1 < x < 2), right points
/// (0 < y < y2); c4 is a corner and always a vertex.
struct Two_edge_sides {
  std::vector<Rational> bottom, right;
};

inline Two_edge_sides two_edge_sides(const Two_edge_leaf& leaf) {
  Two_edge_sides s;
  for (const Point& p : leaf.side_points) {
    if (p == c4()) continue;
    if (p.y == 0) s.bottom.push_back(p.x);
    else s.right.push_back(p.y);
  }
  return s;
}

/// The lines of 5.5.2's lower part: levels eta_0 = 0 < right points < eta_m
/// = y2, and the verticals' abscissae L(eta_m-1) .. L(eta_0) = x1, the bottom
/// points, 2 (c2e1 is x = L(y) = x1 (2 - y)/2). What both the selector (the
/// upper triangle's base) and the lower grid read, computed once per leaf.
struct Lower_lines_5_5_2 {
  std::vector<Rational> eta, cols;
};

/// c2e1 at height y: x = x1 (2 - y)/2.
inline Rational c2e1_at(const Two_edge_leaf& leaf, const Rational& y) { return leaf.e1.x * (2 - y) / 2; }

inline Lower_lines_5_5_2 lower_lines_5_5_2(const Two_edge_leaf& leaf) {
  const Two_edge_sides sides = two_edge_sides(leaf);
  Lower_lines_5_5_2 g;
  g.eta.push_back(Rational(0));
  for (const Rational& y : sides.right) g.eta.push_back(y);
  g.eta.push_back(leaf.e2.y);
  const std::size_t m = g.eta.size() - 1;
  for (std::size_t j = m; j-- > 0;) g.cols.push_back(c2e1_at(leaf, g.eta[j]));
  for (const Rational& x : sides.bottom) g.cols.push_back(x);
  g.cols.push_back(Rational(2));
  return g;
}

/// Section 5.5.2, lower part (figure 17 lost): "Horizontal lines are
/// extended from each point along the right side until they intersect the
/// leftmost edge, c2e1. At each such intersection point, and from each bottom
/// point, a vertical line is extended up to the highest horizontal" (the one
/// through e2; e1 gets a vertical too). c2e1 decreases, so band k (eta_k ..
/// eta_k+1) is crossed by the verticals from L(eta_k) .. L(eta_0) = x1 and
/// from the bottom points: rectangles and one right triangle with hypotenuse
/// on c2e1. Always right by construction.
inline void triangulate_5_5_2_lower(const Two_edge_leaf& leaf, const Lower_lines_5_5_2& g,
                                    std::vector<Exact_triangle>& out) {
  const std::vector<Rational>& eta = g.eta;
  const std::vector<Rational>& cols = g.cols;
  const std::size_t m = eta.size() - 1;
  for (std::size_t k = 0; k < m; ++k) {
    const Rational &lo = eta[k], &hi = eta[k + 1];
    const std::size_t first = m - 1 - k;  // column L(eta_k)
    two_edge_detail::emit(out, pt(cols[first], lo), pt(cols[first], hi), pt(c2e1_at(leaf, hi), hi), true);
    for (std::size_t q = first; q + 1 < cols.size(); ++q) {
      const Point a = pt(cols[q], lo), b = pt(cols[q + 1], lo), c = pt(cols[q + 1], hi), d = pt(cols[q], hi);
      two_edge_detail::emit(out, a, b, c, true);
      two_edge_detail::emit(out, a, c, d, true);
    }
  }
}

/// The upper triangle of 5.5.2: (c2, b, e2), b = (L(y2), y2), whose base
/// points are the tops of the lower part's verticals.
inline Apex_triangle upper_triangle_5_5_2(const Two_edge_leaf& leaf, const Lower_lines_5_5_2& g) {
  const Rational& y2 = leaf.e2.y;
  Apex_triangle upper{c2(), pt(c2e1_at(leaf, y2), y2), leaf.e2, {}};
  for (std::size_t q = 0; q + 1 < g.cols.size(); ++q) upper.base.push_back(pt(g.cols[q], y2));
  return upper;
}

/// The upper triangle of 5.5.2 alone (for the exact text test).
inline Apex_triangle apex_triangle_5_5_2(const Two_edge_leaf& leaf) {
  return upper_triangle_5_5_2(leaf, lower_lines_5_5_2(leaf));
}

/// What the two-edge cases read, built once per leaf (two_edge_frame) so that
/// selecting and constructing share it: the leaf; the apex triangle that the
/// text's test and both fills work on (5.5.1: c2 e1 e2 over the side points;
/// 5.5.2: the upper triangle); 5.5.2's lower lines (empty for 5.5.1); and the
/// replacement's fill. `leaf` is referenced, not copied: the frame lives
/// while the leaf does.
struct Two_edge_frame {
  const Two_edge_leaf& leaf;
  Apex_fill fill;
  Lower_lines_5_5_2 lower;
  Apex_triangle apex;
};

/// e2 on the right side (5.5.2); e2 = c4 counts as 5.5.1.
inline bool two_edge_e2_on_right(const Two_edge_leaf& leaf) { return leaf.e2.y != 0; }

/// The fill the dispatcher gives the replacement: merged for 5.5.1*, the
/// grid for 5.5.2*'s upper triangle (doc/cases_two_edge.md).
inline Apex_fill dispatcher_fill(bool e2_on_right) { return e2_on_right ? Apex_fill::grid : Apex_fill::merged; }

/// The frame of `leaf` (two_edge_e2_on_right(leaf) is `e2_on_right`, asked
/// once by the caller: the prover forks on every comparison).
inline Two_edge_frame two_edge_frame(const Two_edge_leaf& leaf, bool e2_on_right, Apex_fill fill) {
  if (!e2_on_right) return Two_edge_frame{leaf, fill, {}, apex_triangle_5_5_1(leaf)};
  Lower_lines_5_5_2 lower = lower_lines_5_5_2(leaf);
  Apex_triangle upper = upper_triangle_5_5_2(leaf, lower);
  return Two_edge_frame{leaf, fill, std::move(lower), std::move(upper)};
}

/// Section 5.5.1, the text's construction (see triangulate_apex_text).
inline Case_triangles triangulate_two_edge_text_5_5_1(const Two_edge_frame& f) {
  Case_triangles t;
  triangulate_apex_text(f.apex, t);
  return t;
}

/// 5.5.1* (replacement of 5.5.1, see triangulate_apex_grid and triangulate_apex_graded).
inline Case_triangles triangulate_two_edge_5_5_1_star(const Two_edge_frame& f) {
  Case_triangles t;
  triangulate_apex_replacement(f.apex, t, f.fill);
  return t;
}

/// Section 5.5.2 as written: the lower grid, then the upper triangle "in
/// the same manner" as 5.5.1 (the text's construction; fails like 5.5.1).
inline Case_triangles triangulate_two_edge_text_5_5_2(const Two_edge_frame& f) {
  Case_triangles t;
  triangulate_5_5_2_lower(f.leaf, f.lower, t);
  triangulate_apex_text(f.apex, t);
  return t;
}

/// 5.5.2* (replacement of 5.5.2): the lower grid, then 5.5.1*'s fill on the upper triangle.
inline Case_triangles triangulate_two_edge_5_5_2_star(const Two_edge_frame& f) {
  Case_triangles t;
  triangulate_5_5_2_lower(f.leaf, f.lower, t);
  triangulate_apex_replacement(f.apex, t, f.fill);
  return t;
}

/// Throws nonobtuse::Error unless `leaf` is in the canonical position of
/// canonical_leaf.h: 0 < x1 < 2; e2 = (x2, 0), x1 < x2 <= 2, or e2 = (2, y2),
/// 0 <= y2 < 2; side points on the border strictly between e1 and e2 (c4 is
/// tolerated in 5.5.2), strictly increasing along it.
inline void check_two_edge_leaf(const Two_edge_leaf& leaf) {
  const Point &e1 = leaf.e1, &e2 = leaf.e2;
  auto fail = [&](const std::string& why) {
    throw Error("internal: two-edge leaf e1 " + to_string(e1) + " e2 " + to_string(e2) + ": " + why);
  };
  if (!(e1.y == 0 && e1.x > 0 && e1.x < 2)) fail("e1 is not inside the bottom side");
  const bool bottom = e2.y == 0 && e2.x > e1.x && e2.x <= 2;
  const bool right = e2.x == 2 && e2.y >= 0 && e2.y < 2;
  if (!bottom && !right) fail("e2 is neither right of e1 on the bottom side nor on the right side");
  const Rational t1 = border_param(e1), t2 = border_param(e2);
  Rational last = t1;
  for (const Point& p : leaf.side_points) {
    if (!on_border(p)) fail("side point " + to_string(p) + " is not on the border");
    const Rational t = border_param(p);
    if (!(t > last && t < t2)) fail("side point " + to_string(p) + " is out of order or outside (e1, e2)");
    last = t;
  }
}

/// Every case of section 5.5 (case_registry.h): key 0 for e2 on the bottom
/// side (5.5.1, e2 = c4 included), e2_on_right_side for 5.5.2. The text's
/// construction where Corollary 1 holds in every band
/// (two_edge_text_5_5_1_holds; for 5.5.2 on the upper triangle), the
/// replacement otherwise.
inline const std::array<Case_entry<Two_edge_frame, Two_edge_leaf>, 4>& two_edge_cases() {
  static const std::array<Case_entry<Two_edge_frame, Two_edge_leaf>, 4> table{{
      {"5.5.1", "Corollary 1 per band; Note 1 for the altitude", "Corollary 1 holds in every band", 0u,
       [](const Two_edge_frame& f) { return two_edge_text_5_5_1_holds(f.apex); },
       triangulate_two_edge_text_5_5_1,
       [] { return Two_edge_leaf{pt(ratio(1, 2), Rational(0)), c4(), {pt(1, 0)}}; },
       text_completed("text 5.5.1 ", "the text names too few lines for rectangles and right triangles right of the altitude: the trapezoids A'_k V_k V_k+1 D'_k need a diagonal, A'V_k+1 is the only one that can work; the library uses the completed text only where every band passes h^2 >= c(b - c)")},
      {"5.5.1*", "merged fill (bands, then graded strips merged in blocks): right triangles; a vertex absorbed where w^2 >= (b - a)(c - b) (Thales, in strips and bands); a column ended where (t - p)^2 >= (r0 - rm)(rm - r1)",
       "otherwise", 0u, nullptr, triangulate_two_edge_5_5_1_star,
       [] {
         return Two_edge_leaf{pt(ratio(1, 4), Rational(0)), pt(ratio(15, 8), Rational(0)),
                              {pt(ratio(3, 2), Rational(0)), pt(ratio(97, 64), Rational(0))}};
       },
       no_text_construction("the library's replacement for 5.5.1")},
      {"5.5.2", "lower grid: right angles; upper triangle: Corollary 1 per band",
       "Corollary 1 holds in every band of the upper triangle", e2_on_right_side,
       [](const Two_edge_frame& f) { return two_edge_text_5_5_1_holds(f.apex); },
       triangulate_two_edge_text_5_5_2, [] { return Two_edge_leaf{pt(ratio(1, 4), Rational(0)), pt(2, 1), {}}; },
       text_completed("text 5.5.2 ", "\"in the same manner\": the upper triangle is completed as 5.5.1, the lower grid always holds; the library uses it only where every band of the upper triangle passes the band test")},
      {"5.5.2*", "lower grid and upper grid: rectangles cut by a diagonal, right triangles only", "otherwise",
       e2_on_right_side, nullptr, triangulate_two_edge_5_5_2_star,
       [] {
         return Two_edge_leaf{pt(ratio(1, 4), Rational(0)), pt(Rational(2), ratio(1, 2)),
                              {pt(1, 0), pt(ratio(3, 2), Rational(0)), c4(), pt(Rational(2), ratio(1, 4))}};
       },
       no_text_construction("the library's replacement for 5.5.2")},
  }};
  return table;
}

/// The key of a two-edge leaf in two_edge_cases().
inline unsigned two_edge_key(bool e2_on_right) { return e2_on_right ? unsigned(e2_on_right_side) : 0u; }

/// The two-edge case `name` of two_edge_cases() on `leaf`, selected or not,
/// with the replacement's `fill`: the tests, the failure atlas and the
/// prover run the text's construction next to its replacement, and the
/// graded fill next to the grid. Throws nonobtuse::Error("internal: ...") if
/// the case is not one of the leaf's key (a 5.5.2 case on a 5.5.1 leaf).
inline Case_result two_edge_case(const std::string& name, const Two_edge_leaf& leaf, Apex_fill fill) {
  const auto& e = case_entry(two_edge_cases(), name);
  const bool right = two_edge_e2_on_right(leaf);
  if (e.key != two_edge_key(right)) throw Error("internal: two-edge case " + name + " on a leaf of the other key");
  return construct_case(e, two_edge_frame(leaf, right, fill));
}

/// The same with the dispatcher's fill.
inline Case_result two_edge_case(const std::string& name, const Two_edge_leaf& leaf) {
  return two_edge_case(name, leaf, dispatcher_fill(two_edge_e2_on_right(leaf)));
}

/// Section 5.5 entry: a two-edge leaf in canonical position, the first case
/// of the table that holds. `fill` is 5.5.1*'s (the merged fill unless
/// another is asked for); 5.5.2* keeps the grid (dispatcher_fill).
inline Case_result triangulate_two_edge(const Two_edge_leaf& leaf, Apex_fill fill = Apex_fill::merged) {
  check_two_edge_leaf(leaf);
  const bool right = two_edge_e2_on_right(leaf);
  return triangulate_by_table(two_edge_cases(), two_edge_key(right),
                              two_edge_frame(leaf, right, right ? dispatcher_fill(right) : fill), "two-edge");
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

// The graded, banded and merged fills define triangulate_apex_graded,
// triangulate_apex_banded and triangulate_apex_merged, declared above; they build on this file's frame
// and grid, so they come after them.
#include <nonobtuse/internal/cases/two_edge_graded.h>
#include <nonobtuse/internal/cases/two_edge_banded.h>
#include <nonobtuse/internal/cases/two_edge_merged.h>

#endif
