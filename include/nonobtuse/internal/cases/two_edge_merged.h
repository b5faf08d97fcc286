// Section 5.5.1* merged: the graded fill's strips merged in blocks, so that
// cells grow away from the base in both directions (doc/cases_two_edge.md,
// "The merged fill"). Same input, frame and left part as the graded fill
// (two_edge_graded.h); `Rational` is the cases' number type (case_number.h).
//
// Why: a graded strip of width w keeps its vertices about w apart, so a
// column of length tau_j keeps about tau_j / w_j of them and the graded fill
// costs about the sum of (distance to e2) / gap, quadratic where the gaps
// shrink towards e2. Below a height t* two neighbouring blocks of strips are
// one strip of their joint width, which keeps fewer vertices; the column
// between them ends at t* on the top side of that strip's last cell, a
// T-junction the graded lemma absorbs (turned): the cell of height h and
// width w_l + w_r with the vertex between w_r and w_l on its top side has
// the dot h^2 - w_l w_r at that vertex.
#ifndef NONOBTUSE_INTERNAL_CASES_TWO_EDGE_MERGED_H
#define NONOBTUSE_INTERNAL_CASES_TWO_EDGE_MERGED_H

#include <nonobtuse/internal/cases/two_edge.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {
namespace two_edge_detail {

/// How many heights t* a block tries (highest first) before it stays unmerged.
constexpr int merge_tries = 2;

/// The strips j0 .. j1-1 of the right part above level P[0], between
/// columns rho_j1 (outgoing) and rho_j0 (incoming, vertices at P[0] < .. <
/// P.back() = tau_j0, the last one V_j0), under the base edges V_j0 .. V_j1.
/// One strip is a graded strip. A block of two or more is split at jm = (j0 +
/// j1) / 2 and merged at the highest incoming vertex t* = P[i] < tau_j0
/// (of at most merge_tries) whose cell [P[i-1], t*] passes (t* - P[i-1])^2
/// >= (rho_j0 - rho_jm)(rho_jm - rho_j1) and above which both halves can be
/// built on a straight bottom: below t* one graded strip of the block's
/// width, ended by that cell (absorbing the halves' common column at
/// (rho_jm, t*)); above t* the two halves, each with `straight_bottom` (no
/// inner column of theirs may reach t*, the merged cell's top side).
/// Unmerged, the halves share the block's bottom: allowed only if
/// `straight_bottom` is false (the bottom is apex-e2, free), and then taken
/// where it is the cheaper of the two. Returns false (and emits nothing) if
/// a straight bottom cannot be had; else the positions kept on column
/// rho_j1 (P[0] first) in `kept`.
inline bool merged_block(const Apex_grid& g, std::size_t j0, std::size_t j1, const std::vector<Rational>& P,
                         bool straight_bottom, std::vector<Rational>& kept, std::vector<Exact_triangle>& out) {
  if (j1 == j0 + 1) {
    kept = graded_right_strip(g, j0, P, out);
    return true;
  }
  const std::size_t jm = (j0 + j1) / 2;
  auto halves = [&](const std::vector<Rational>& lower_in, bool straight, std::vector<Rational>& k,
                    std::vector<Exact_triangle>& tri) {
    std::vector<Rational> k1;
    if (!merged_block(g, j0, jm, lower_in, straight, k1, tri)) return false;
    k1.push_back(g.tau[jm]);
    return merged_block(g, jm, j1, k1, straight, k, tri);
  };
  const Rational &r_in = g.rho[j0], &r_mid = g.rho[jm], &r_out = g.rho[j1];
  const Rational cut = (r_in - r_mid) * (r_mid - r_out);
  const std::size_t m = P.size() - 1;
  std::vector<Exact_triangle> tri;  // the merged block, if one is found
  std::vector<Rational> k;
  bool merged = false;
  int tries = merge_tries;  // bounds the search: each try builds both halves
  for (std::size_t i = m - 1; i >= 1 && i < m && tries > 0; --i) {
    const Rational h = P[i] - P[i - 1];
    if (h * h < cut) continue;
    --tries;
    std::vector<Exact_triangle> upper;
    std::vector<Rational> upper_kept;
    if (!halves(std::vector<Rational>(P.begin() + long(i), P.end()), true, upper_kept, upper)) continue;
    // Below t* = P[i]: the block's width as one strip, plain and absorbing
    // cells greedy from P[0] up to P[i-1] (graded_strip's cells, without its
    // slanted end), then the cell [P[i-1], t*] with (rho_jm, t*) on its top.
    auto in = [&](std::size_t q) { return apex_frame_point(g.f, r_in, P[q]); };
    auto out_at = [&](const Rational& t) { return apex_frame_point(g.f, r_out, t); };
    const Rational w2 = (r_in - r_out) * (r_in - r_out);
    k.assign(1, P[0]);
    for (std::size_t a = 0; a + 1 < i;) {
      const std::size_t b = (a + 2 <= i - 1 && w2 >= (P[a + 1] - P[a]) * (P[a + 2] - P[a + 1])) ? a + 2 : a + 1;
      const Point la = out_at(P[a]), lc = out_at(P[b]);
      emit_st(tri, la, in(a), in(a + 1), true);  // right at in(a)
      if (b == a + 1) {
        emit_st(tri, la, in(b), lc, true);  // right at out(b)
      } else {
        emit_st(tri, in(a + 1), in(b), lc, true);  // right at in(b)
        emit_st(tri, la, in(a + 1), lc, false);    // the lemma at in(a + 1)
      }
      k.push_back(P[b]);
      a = b;
    }
    const Point oa = out_at(P[i - 1]), ia = in(i - 1), it = in(i), ot = out_at(P[i]);
    const Point T = apex_frame_point(g.f, r_mid, P[i]);
    emit_st(tri, ia, it, T, true);   // right at in(t*)
    emit_st(tri, T, ot, oa, true);   // right at out(t*)
    emit_st(tri, oa, ia, T, false);  // the turned lemma at T: h^2 >= w_l w_r
    tri.insert(tri.end(), upper.begin(), upper.end());
    k.insert(k.end(), upper_kept.begin(), upper_kept.end());  // upper_kept starts at t*
    merged = true;
    break;
  }
  if (straight_bottom && !merged) return false;
  if (!straight_bottom) {
    // On a free bottom the block may also stay unmerged (the graded fill's
    // strips, two passes of absorption where the merged strip makes one):
    // the cheaper of the two, counting each kept vertex as the two triangles
    // it costs the next strip at least; ties stay unmerged.
    std::vector<Exact_triangle> plain_tri;
    std::vector<Rational> plain_kept;
    halves(P, false, plain_kept, plain_tri);
    if (!merged || plain_tri.size() + 2 * plain_kept.size() <= tri.size() + 2 * k.size()) {
      tri.swap(plain_tri);
      k.swap(plain_kept);
    }
  }
  out.insert(out.end(), tri.begin(), tri.end());
  kept.swap(k);
  return true;
}

}  // namespace two_edge_detail

/// The merged strips: the graded fill's right part with its strips 1 .. n
/// grouped in blocks [2^q, 2^q+1) (the last one cut at n + 1; strip 0 alone),
/// each built by merged_block on apex-e2 (free, so a block may also stay
/// unmerged), then the graded fill's left part on what the altitude keeps.
/// Every triangle is right by construction or passed its exact lemma test.
/// For n <= 2 every block is one strip: the graded fill, triangle for
/// triangle.
inline void triangulate_apex_merged_strips(const Apex_triangle& T, std::vector<Exact_triangle>& out) {
  using namespace two_edge_detail;
  const Apex_grid g(T);
  std::vector<Rational> kept = graded_right_strip(g, 0, {Rational(0)}, out);
  for (std::size_t j0 = 1; j0 <= g.n; j0 *= 2) {
    const std::size_t j1 = std::min(2 * j0, g.n + 1);
    std::vector<Rational> P = kept;
    P.push_back(g.tau[j0]);
    merged_block(g, j0, j1, P, false, kept, out);
  }
  graded_left_part(T, g, kept, out);
}

/// 5.5.1* merged: the banded fill's bands (cut_apex_bands: they halve the
/// base where its gaps grow towards e2 or are even), then the merged strips
/// on the triangle left (they merge where the gaps shrink towards e2, where
/// no band is cut). For n <= 2 no band is cut and the merged strips are the
/// graded fill: the graded fill, triangle for triangle.
inline void triangulate_apex_merged(const Apex_triangle& T, std::vector<Exact_triangle>& out) {
  triangulate_apex_merged_strips(cut_apex_bands(T, out), out);
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
