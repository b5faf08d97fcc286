// Section 5.5.1* graded: the replacement of the text's 5.5.1 construction
// that absorbs T-junctions instead of running every line to a free side
// (doc/cases_two_edge.md, "The graded fill"). Same input as
// triangulate_apex_grid (an Apex_triangle: angle at e1 not acute, base points
// fixed, apex-e1 and apex-e2 free), same frame of apex-e2 (s along it, t
// across), the same exact rationals: `Rational` is the cases' number type
// (case_number.h), and the prover compiles this text on its symbolic one.
//
// The one lemma: a rectangle of width w whose side of length c - a carries
// one extra vertex R_b at distance b - a from R_a is cut into three triangles
// (L_a R_a R_b) and (R_b R_c L_c), right at R_a and R_c, and (L_a R_b L_c),
// whose angle at R_b has dot (L_a - R_b).(L_c - R_b) = w^2 - (b - a)(c - b):
// non-obtuse iff w^2 >= (b - a)(c - b) (R_b outside the disk on L_a L_c, the
// Thales circle); its angles at L_a and L_c have dots w^2 + ... > 0. A
// rectangle no narrower than half its long side absorbs any one vertex.
// Where the test fails the vertex's line continues across the strip (the grid
// of triangulate_apex_grid does that for every vertex), so the fill is
// non-obtuse for every input and never has more strips' lines than the grid.
#ifndef NONOBTUSE_INTERNAL_CASES_TWO_EDGE_GRADED_H
#define NONOBTUSE_INTERNAL_CASES_TWO_EDGE_GRADED_H

#include <nonobtuse/internal/cases/two_edge.h>

#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {
namespace two_edge_detail {

/// One strip of the graded fill, in strip coordinates (v across, u along,
/// counter-clockwise like the (s, t) frame): the incoming side v = w carries
/// vertices at u[0] < .. < u[m] (u[0], u[m] its ends), the outgoing side
/// v = 0 is free to receive vertices, u = u[0] is a right-angle end and the
/// slanted end runs from in(m) to out_end = (0, u_end), u_end > u[m].
/// Greedy from u[0]: a cell [u_i, u_i+2] absorbs u_i+1 if w^2 >= (u_i+1 -
/// u_i)(u_i+2 - u_i+1), else [u_i, u_i+1] is a plain rectangle. The end is
/// the right triangle (out(u_m), in(m), out_end), or, when the last cell is
/// plain from u_a and w^2 >= (u_m - u_a)(u_end - u_m) (the same lemma with
/// the slanted end's far vertex), the triangle (out(u_a), in(m), out_end)
/// without a vertex at u_m. Returns the positions of the outgoing side's
/// vertices (u[0] first), the only lines that continue into the next strip.
/// in(k) is the incoming vertex at u[k], out(u) the outgoing one at u.
template <class In, class Out>
std::vector<Rational> graded_strip(const std::vector<Rational>& u, const Rational& w2, const Rational& u_end, const In& in,
                                   const Out& out, const Point& out_end, std::vector<Exact_triangle>& tri) {
  const std::size_t m = u.size() - 1;
  std::vector<Rational> kept{u[0]};
  if (m == 0) {  // the strip is a right triangle
    emit_st(tri, out(u[0]), in(0), out_end, true);
    return kept;
  }
  struct Cell {
    std::size_t lo, hi;
  };
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < m;) {
    const std::size_t hi = (i + 2 <= m && w2 >= (u[i + 1] - u[i]) * (u[i + 2] - u[i + 1])) ? i + 2 : i + 1;
    cells.push_back({i, hi});
    i = hi;
  }
  const Cell last = cells.back();
  const bool slanted_thales = last.hi == last.lo + 1 && w2 >= (u[m] - u[last.lo]) * (u_end - u[m]);
  for (const Cell& c : cells) {
    const Point la = out(u[c.lo]);
    emit_st(tri, la, in(c.lo), in(c.lo + 1), true);  // right at in(lo)
    if (slanted_thales && c.lo == last.lo) {
      emit_st(tri, la, in(m), out_end, false);  // the lemma at in(m)
      break;
    }
    const Point lc = out(u[c.hi]);
    if (c.hi == c.lo + 1) {
      emit_st(tri, la, in(c.hi), lc, true);  // right at out(hi)
    } else {
      emit_st(tri, in(c.lo + 1), in(c.hi), lc, true);  // right at in(hi)
      emit_st(tri, la, in(c.lo + 1), lc, false);       // the lemma at in(lo + 1)
    }
    kept.push_back(u[c.hi]);
  }
  if (!slanted_thales) emit_st(tri, out(u[m]), in(m), out_end, true);  // right at out(u_m)
  return kept;
}

/// The point at (s, t) of the frame of apex-e2 (exact: P = apex + (s d + t n) / |d|^2).
inline Point apex_frame_point(const Apex_frame& f, const Rational& s, const Rational& t) {
  const Point c = f.column(s), l = f.level(t);
  return Point{f.a.x + c.x + l.x, f.a.y + c.y + l.y};
}

/// Right of the altitude from e1, strip j (between columns rho_j+1 and
/// rho_j) above level u[0]: a graded strip along t whose incoming side is
/// column rho_j with vertices at u[0] < .. < u[m] = tau_j (the last one V_j)
/// and whose slanted end is the base edge V_j V_j+1. Returns the positions
/// kept on column rho_j+1 (u[0] first).
inline std::vector<Rational> graded_right_strip(const Apex_grid& g, std::size_t j, const std::vector<Rational>& u,
                                                std::vector<Exact_triangle>& out) {
  const Rational &r_in = g.rho[j], &r_out = g.rho[j + 1];
  const std::size_t m = u.size() - 1;
  auto in = [&](std::size_t k) { return k == m ? g.V[j] : apex_frame_point(g.f, r_in, u[k]); };
  auto out_at = [&](const Rational& t) { return apex_frame_point(g.f, r_out, t); };
  return graded_strip(u, (r_in - r_out) * (r_in - r_out), g.tau[j + 1], in, out_at, g.V[j + 1], out);
}

/// Left of the altitude: the parallels to apex-e2 through the altitude's
/// vertices z_1 < .. < z_k (`kept` without its first entry, 0) up to apex-e1
/// (free) cut bands i = k .. 0, each a graded strip along -s whose incoming
/// side is level z_i+1 (altitude vertex first, apex-e1 vertex last) and whose
/// slanted end lies on apex-e1; band 0's outgoing side is apex-e2 (free).
inline void graded_left_part(const Apex_triangle& T, const Apex_grid& g, const std::vector<Rational>& kept,
                             std::vector<Exact_triangle>& out) {
  auto at = [&](const Rational& s, const Rational& t) { return apex_frame_point(g.f, s, t); };
  // Levels z_0 = 0 < z_1 .. z_k (kept on the altitude) < z_k+1 = t(e1).
  std::vector<Rational> z{Rational(0)};
  for (std::size_t k = 1; k < kept.size(); ++k) z.push_back(kept[k]);
  z.push_back(g.tau[g.n + 1]);
  const std::size_t k = z.size() - 2;
  const Rational& se1 = g.se1;
  const Rational slope = se1 / g.tau[g.n + 1];  // apex-e1 is s = slope t
  auto W = [&](std::size_t i) { return i == 0 ? T.apex : i == k + 1 ? T.e1 : at(z[i] * slope, z[i]); };
  std::vector<Rational> top;  // band i+1's kept vertices (u = -s), the altitude's first
  for (std::size_t i = k + 1; i-- > 0;) {
    std::vector<Rational> u{-se1};
    for (std::size_t q = 1; q < top.size(); ++q) u.push_back(top[q]);
    if (i < k) u.push_back(-(z[i + 1] * slope));
    const std::size_t m = u.size() - 1;
    const Rational &z_in = z[i + 1], &z_out = z[i];
    auto in = [&](std::size_t q) { return q == m ? W(i + 1) : at(-u[q], z_in); };
    auto out_at = [&](const Rational& v) { return at(-v, z_out); };
    top = graded_strip(u, (z_in - z_out) * (z_in - z_out), -(z[i] * slope), in, out_at, W(i), out);
  }
}

}  // namespace two_edge_detail

/// 5.5.1* graded. Right of the altitude from e1 (s > s(e1)): the
/// perpendiculars to apex-e2 from every base point V_j down to apex-e2 (free)
/// cut strips j = 0 .. n between columns rho_j+1 and rho_j, each a graded strip
/// along t whose incoming side is column rho_j (V_j and the vertices kept by
/// strip j-1) and whose slanted end is the base edge V_j V_j+1; strip n's
/// outgoing side is the altitude. Left of it: the parallels to apex-e2
/// through the altitude's vertices up to apex-e1 (graded_left_part).
/// Every triangle is right by construction or passed the exact lemma test
/// of graded_strip. Strip j has at most j + 2 incoming vertices; with the
/// lemma holding everywhere every strip keeps at most its own end vertex:
/// O(n) triangles (doc/cases_two_edge.md).
inline void triangulate_apex_graded(const Apex_triangle& T, std::vector<Exact_triangle>& out) {
  using namespace two_edge_detail;
  const Apex_grid g(T);
  // Right part: strip j, incoming column rho_j (u = t), outgoing column rho_j+1.
  std::vector<Rational> kept;  // vertices kept by the last strip (t), 0 first
  for (std::size_t j = 0; j <= g.n; ++j) {
    std::vector<Rational> u{Rational(0)};
    for (std::size_t k = 1; k < kept.size(); ++k) u.push_back(kept[k]);
    if (j > 0) u.push_back(g.tau[j]);
    kept = graded_right_strip(g, j, u, out);
  }
  graded_left_part(T, g, kept, out);
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
