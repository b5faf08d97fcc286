// Section 5.5.1* banded: horizontal bands that halve the base's vertices
// before the graded fill (doc/cases_two_edge.md, "The banded fill"). Input:
// an Apex_triangle whose base e1e2 is horizontal (5.5.1, and 5.5.2's upper
// triangle), so the bands' lines are exact rationals in the leaf's own frame;
// `Rational` is the cases' number type (case_number.h).
//
// Why bands: the graded fill's strips are perpendicular to apex-e2, one per
// base point, so their widths are the base spacing and a strip can absorb a
// vertex only where the gaps on its side are about its width (w^2 >= (b-a)(c-b));
// uniform points keep about n^2/4 vertices (measured). A band parallel to the base has a
// height we choose: the same lemma, turned by 90 degrees, absorbs every
// other base vertex once the height is at least the gaps. The band's height
// is fixed by its right end: its top row ends on apex-e2 exactly above the
// last vertex, so the end is one right triangle and no vertex lies under the
// slanted side.
#ifndef NONOBTUSE_INTERNAL_CASES_TWO_EDGE_BANDED_H
#define NONOBTUSE_INTERNAL_CASES_TWO_EDGE_BANDED_H

#include <nonobtuse/internal/cases/two_edge.h>

#include <cstddef>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {
namespace two_edge_detail {

/// One band of the banded fill, from row y (vertices x[0] < .. < x[k+1], x[0]
/// on apex-e1, x[k+1] on apex-e2, k >= 1) up to row y + H, H chosen so that
/// apex-e2 meets the top row at x[k]. Cells over [x[0], x[k]] greedy from
/// x[k] leftward: [x_i-2, x_i] absorbs x_i-1 if H^2 >= (x_i - x_i-1)(x_i-1 - x_i-2)
/// (the graded lemma, turned: the base vertex is R_b, the top row L_a L_c),
/// else [x_i-1, x_i] is a rectangle. Ends: the right triangle (x[k], x[k+1],
/// top of x[k]) and, left, the right triangle (x[0], top of x[0], apex-e1 at
/// y + H). `slope_1`, `slope_2`: dx/dy of apex-e1 and apex-e2.
struct Apex_band {
  Rational y, top;
  std::vector<Rational> x;  // the top row's vertices, x[0] on apex-e1, last on apex-e2
};

inline Apex_band apex_band(const Rational& y, const std::vector<Rational>& x, const Rational& slope_1,
                           const Rational& slope_2, std::vector<Exact_triangle>* tri) {
  const std::size_t k = x.size() - 2;
  Apex_band b;
  b.y = y;
  const Rational H = (x[k] - x[k + 1]) / slope_2;  // x[k+1] + slope_2 H = x[k]; slope_2 < 0
  b.top = y + H;
  const Rational h2 = H * H;
  std::vector<Rational> kept{x[k]};  // the top row's vertices over [x[0], x[k]], right to left
  for (std::size_t i = k; i > 0;) {
    if (i >= 2 && h2 >= (x[i] - x[i - 1]) * (x[i - 1] - x[i - 2])) {
      if (tri) {
        const Point ba = pt(x[i - 2], y), bb = pt(x[i - 1], y), bc = pt(x[i], y);
        const Point ta = pt(x[i - 2], b.top), tc = pt(x[i], b.top);
        tri->push_back({{ba, bb, ta}, true});   // right at ba
        tri->push_back({{bb, bc, tc}, true});   // right at bc
        tri->push_back({{bb, tc, ta}, false});  // the lemma at bb
      }
      i -= 2;
    } else {
      if (tri) {
        const Point ba = pt(x[i - 1], y), bb = pt(x[i], y), ta = pt(x[i - 1], b.top), tb = pt(x[i], b.top);
        tri->push_back({{ba, bb, tb}, true});  // right at bb
        tri->push_back({{ba, tb, ta}, true});  // right at ta
      }
      i -= 1;
    }
    kept.push_back(x[i]);
  }
  const Rational left = x[0] + slope_1 * H;  // apex-e1 at the top row
  b.x.push_back(left);
  for (std::size_t i = kept.size(); i-- > 0;)
    if (kept[i] > left) b.x.push_back(kept[i]);
  if (tri) {
    if (left < x[0]) tri->push_back({{pt(x[0], y), pt(x[0], b.top), pt(left, b.top)}, true});  // right at the top
    tri->push_back({{pt(x[k], y), pt(x[k + 1], y), pt(x[k], b.top)}, true});                   // right at x[k]
  }
  return b;
}

}  // namespace two_edge_detail

/// The bands of 5.5.1* banded. While the base row has k >= 3 vertices
/// between its ends and a band would leave at most 2k/3 of them (so the bands
/// cost O(n) triangles for every input), one band (apex_band) is cut off.
/// Returns the triangle that is left, (apex, row's ends) with the row's
/// vertices as base points: similar in shape to the input (angle at e1 not
/// acute, the same sides), an apex triangle for the graded or merged fill.
/// Every band triangle is right by construction or passed the exact lemma
/// test; the new vertices lie on the rows, on apex-e1 and on apex-e2 (free),
/// none on the base. A base that is not horizontal, or with fewer than
/// three points, is returned as it is.
inline Apex_triangle cut_apex_bands(const Apex_triangle& T, std::vector<Exact_triangle>& out) {
  using namespace two_edge_detail;
  if (T.e1.y != T.e2.y || T.base.size() < 3) return T;
  const Rational dy = T.apex.y - T.e1.y;
  const Rational slope_1 = (T.apex.x - T.e1.x) / dy, slope_2 = (T.apex.x - T.e2.x) / dy;
  Rational y = T.e1.y;
  std::vector<Rational> x{T.e1.x};
  for (const Point& p : T.base) x.push_back(p.x);
  x.push_back(T.e2.x);
  while (x.size() >= 5) {
    const Apex_band b = apex_band(y, x, slope_1, slope_2, nullptr);
    const std::size_t k = x.size() - 2, k_new = b.x.size() - 2;
    if (3 * k_new > 2 * k) break;
    apex_band(y, x, slope_1, slope_2, &out);
    y = b.top;
    x = b.x;
  }
  Apex_triangle rest{T.apex, pt(x.front(), y), pt(x.back(), y), {}};
  for (std::size_t i = 1; i + 1 < x.size(); ++i) rest.base.push_back(pt(x[i], y));
  return rest;
}

/// 5.5.1* banded: the bands (cut_apex_bands), then the graded fill on the
/// triangle left.
inline void triangulate_apex_banded(const Apex_triangle& T, std::vector<Exact_triangle>& out) {
  triangulate_apex_graded(cut_apex_bands(T, out), out);
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
