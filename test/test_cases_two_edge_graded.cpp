// 5.5.1* graded (include/nonobtuse/internal/cases/two_edge_graded.h) against
// its reference, the full grid of triangulate_apex_grid, and 5.5.1* banded
// (two_edge_banded.h: bands that halve the base before the graded fill,
// with the proven uniform bound of doc/cases_two_edge.md) and 5.5.1* merged
// (two_edge_merged.h, the dispatcher's fill; measured bound): every fill is
// checked exactly (check_case: counter-clockwise, no obtuse angle by exact
// dot-product signs, exact tiling with only the given side points on the quad
// sides), every right_by_construction flag is checked to be a right angle,
// and the graded fill never has more triangles than the grid. Default run: a
// few seconds; the sweep of n = 0..200 with many positions is tagged [long]
// (CTest label "long").
#include <nonobtuse/internal/cases/two_edge_banded.h>

#include <catch2/catch.hpp>

#include "support/case_tests.h"

#include <algorithm>
#include <iostream>
#include <random>
#include <string>
#include <vector>

using namespace nonobtuse;
using namespace nonobtuse::internal;
using namespace nonobtuse::internal::cases;

namespace case_tests {
namespace {

Point B(const Rational& x) { return pt(x, Rational(0)); }

/// A dyadic in (lo, hi), denominator 2^bits.
Rational dyadic_between(std::mt19937_64& rng, const Rational& lo, const Rational& hi, int bits) {
  const long den = 1L << bits;
  for (;;) {
    const Rational x = lo + (hi - lo) * ratio(long(rng() % std::uint64_t(den - 1)) + 1, den);
    if (x > lo && x < hi) return x;
  }
}

/// A 5.5.1 leaf with n distinct dyadic bottom points strictly between e1 and
/// e2, at multiples of (x2 - x1)/2^bits: there are only 2^bits - 1 of those,
/// so n must be smaller than 2^bits (else the draw below never ends).
Two_edge_leaf random_leaf(std::mt19937_64& rng, std::size_t n, int bits) {
  REQUIRE(n < (std::size_t(1) << bits));
  Two_edge_leaf leaf;
  const Rational x1 = dyadic_between(rng, Rational(0), Rational(2), 12);
  const Rational x2 = rng() % 4 == 0 ? Rational(2) : dyadic_between(rng, x1, Rational(2), 12);
  leaf.e1 = B(x1);
  leaf.e2 = B(x2);
  std::vector<Rational> xs;
  while (xs.size() < n) {
    const Rational x = dyadic_between(rng, x1, x2, bits);
    if (std::find(xs.begin(), xs.end(), x) == xs.end()) xs.push_back(x);
  }
  std::sort(xs.begin(), xs.end());
  for (const Rational& x : xs) leaf.side_points.push_back(B(x));
  return leaf;
}

std::string describe(const Two_edge_leaf& leaf) {
  std::string s = "e1 " + to_string(leaf.e1) + " e2 " + to_string(leaf.e2) + " points";
  for (const Point& p : leaf.side_points) s += " " + to_string(p);
  return s;
}

/// The graded 5.5.1* on `leaf`, checked exactly; with `against_grid` the grid
/// too, and the graded count is at most the grid's. Returns the graded count.
std::size_t check_graded(const Two_edge_leaf& leaf, bool against_grid) {
  const Case_result g = two_edge_case("5.5.1*", leaf, Apex_fill::graded);
  const Tiling_result v = check_case(leaf, g);
  INFO(describe(leaf));
  REQUIRE(v.ok);
  REQUIRE(right_flags_true(g));
  if (against_grid) {
    const Case_result ref = two_edge_case("5.5.1*", leaf, Apex_fill::grid);
    REQUIRE(check_case(leaf, ref).ok);
    REQUIRE(ref.triangles.size() == 2 * (leaf.side_points.size() + 1) * (leaf.side_points.size() + 1));
    REQUIRE(g.triangles.size() <= ref.triangles.size());
  }
  return g.triangles.size();
}

/// n points x2 - (x2 - x1) / 2^i, i = 1 .. n: towards e1 every gap is at least
/// the distance to e2, so every strip takes the Thales end and keeps nothing
/// (doc/cases_two_edge.md, "Triangle count").
Two_edge_leaf graded_leaf(std::size_t n, const Rational& x1, const Rational& x2) {
  Two_edge_leaf leaf;
  leaf.e1 = B(x1);
  leaf.e2 = B(x2);
  Rational gap = x2 - x1;
  for (std::size_t i = 0; i < n; ++i) {
    gap /= 2;
    leaf.side_points.push_back(B(x2 - gap));
  }
  return leaf;
}

/// The placements of the banded tests, n points strictly between e1 and e2:
/// uniform (x1 + (x2 - x1) i/(n+1), end gaps included), clustered at e1
/// (f^2), clustered at e2 (1 - (1-f)^2), geometric towards e2 (gaps halving)
/// and geometric towards e1 (gaps halving away from e2).
enum class Placement { uniform, clustered_e1, clustered_e2, geometric_e2, geometric_e1 };

Two_edge_leaf placed_leaf(Placement p, std::size_t n, const Rational& x1, const Rational& x2) {
  if (p == Placement::geometric_e2) return graded_leaf(n, x1, x2);
  Two_edge_leaf leaf;
  leaf.e1 = B(x1);
  leaf.e2 = B(x2);
  Rational gap = x2 - x1;
  for (std::size_t i = 1; i <= n; ++i) {
    const Rational f = ratio(long(i), long(n + 1));
    Rational x = x1 + (x2 - x1) * f;
    if (p == Placement::clustered_e1) x = x1 + (x2 - x1) * f * f;
    if (p == Placement::clustered_e2) x = x1 + (x2 - x1) * (1 - (1 - f) * (1 - f));
    if (p == Placement::geometric_e1) {
      gap /= 2;
      x = x1 + gap;
    }
    leaf.side_points.push_back(B(x));
  }
  std::sort(leaf.side_points.begin(), leaf.side_points.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
  return leaf;
}

/// 5.5.1* with `fill` (banded or merged) on `leaf`, checked exactly (and its
/// right-angle flags), named by the case table. Returns its triangle count.
std::size_t check_fill(const Two_edge_leaf& leaf, Apex_fill fill) {
  const Case_result r = two_edge_case("5.5.1*", leaf, fill);
  const Tiling_result v = check_case(leaf, r);
  INFO(describe(leaf));
  INFO(v.why);
  REQUIRE(r.name == "5.5.1*");
  REQUIRE(v.ok);
  REQUIRE(right_flags_true(r));
  return r.triangles.size();
}

std::size_t check_banded(const Two_edge_leaf& leaf) { return check_fill(leaf, Apex_fill::banded); }

/// `fill` is the graded fill triangle for triangle on 20 random leaves with
/// n = 0, 1, 2 bottom points each (so the graded machine proofs for n <= 2
/// cover it).
void require_graded_below_three(Apex_fill fill, unsigned seed) {
  std::mt19937_64 rng(seed);
  for (std::size_t n = 0; n <= 2; ++n)
    for (int rep = 0; rep < 20; ++rep) {
      const Two_edge_leaf leaf = random_leaf(rng, n, 12);
      const Case_result a = two_edge_case("5.5.1*", leaf, fill);
      const Case_result b = two_edge_case("5.5.1*", leaf, Apex_fill::graded);
      REQUIRE(a.triangles.size() == b.triangles.size());
      for (std::size_t i = 0; i < a.triangles.size(); ++i) REQUIRE(a.triangles[i].v == b.triangles[i].v);
    }
}

/// The merged fill's measured bound (doc/cases_two_edge.md, "The merged
/// fill": at most 12.4 n for n >= 20 on these placements up to n = 800; not
/// a proof): 13 n + 60 on every placement and endpoint pair of the tests.
void check_merged_bound(std::size_t n, std::size_t count) {
  INFO("n = " << n << ": " << count << " triangles");
  REQUIRE(count <= 13 * n + 60);
}

const Placement all_placements[] = {Placement::uniform, Placement::clustered_e1, Placement::clustered_e2,
                                    Placement::geometric_e2, Placement::geometric_e1};

/// The proven bound for uniform points (doc/cases_two_edge.md, "The banded
/// fill", uniform bound): 3n + 4 log2(n+1) + 60, and the linear 4n + 73.
void check_uniform_bound(std::size_t n, std::size_t count) {
  std::size_t log2 = 0;  // ceil(log2(n + 1))
  while ((std::size_t(1) << log2) < n + 1) ++log2;
  INFO("n = " << n << ": " << count << " triangles");
  REQUIRE(count <= 3 * n + 4 * log2 + 60);
  REQUIRE(count <= 4 * n + 73);
}

const std::vector<std::pair<Rational, Rational>>& banded_endpoints() {
  static const std::vector<std::pair<Rational, Rational>> e{{ratio(1, 4), Rational(2)},
                                                            {ratio(1, 4), ratio(15, 8)},
                                                            {ratio(1, 64), ratio(129, 128)},
                                                            {ratio(3, 2), Rational(2)},
                                                            {ratio(63, 32), ratio(127, 64)}};
  return e;
}

}  // namespace

TEST_CASE("graded lemma: a rectangle absorbs one side vertex iff w^2 >= (b-a)(c-b)", "[cases][two-edge][graded]") {
  // graded_strip's absorbing cell in strip coordinates (x = v across, y = u
  // along): out side x = 0, in side x = w, in vertex R_b = (w, b) between
  // a = 0 and c = 4. The lemma triangle (L_a, R_b, L_c) is checked exactly
  // for every width k/64 up to 4, the right angle (b = 2, w = 2) included;
  // the other two triangles are right by construction.
  for (const Rational& b : {Rational(2), ratio(1, 2), Rational(1), ratio(7, 2)}) {
    const Rational thr = b * (4 - b);
    int ok = 0;
    for (long k = 1; k <= 256; ++k) {
      const Rational w = ratio(k, 64);
      const Exact_triangle t{{pt(Rational(0), Rational(0)), pt(w, b), pt(Rational(0), Rational(4))}, false};
      const bool fine = check_triangle(t, nullptr) == Triangle_verdict::ok;
      REQUIRE(fine == (w * w >= thr));
      ok += fine;
    }
    CHECK(ok > 0);
    CHECK(ok < 256);
  }
}

TEST_CASE("graded strip halving lemma: a strip half as wide as its incoming side keeps every other vertex",
          "[cases][two-edge][graded]") {
  // doc/cases_two_edge.md, "Towards a proved count": adjacent gaps a, b of the
  // incoming side satisfy a + b <= u_m - u_0 <= 2 w, so ab <= ((a + b)/2)^2 <=
  // w^2 and every absorption test of graded_strip passes: of the m + 1
  // incoming vertices it keeps at most ceil(m/2) + 1. Strip coordinates (v
  // across, u along) are drawn at (x, y) = (u, v), which undoes emit_st's
  // mirror; every strip is checked exactly (angles, counter-clockwise, tiling
  // of its pentagon with the incoming side's vertices fixed).
  using two_edge_detail::graded_strip;
  std::mt19937_64 rng(20261224);
  auto run = [&](const std::vector<Rational>& u, const Rational& w, const Rational& u_end) {
    const std::size_t m = u.size() - 1;
    auto in = [&](std::size_t k) { return pt(u[k], w); };
    auto out = [&](const Rational& t) { return pt(t, Rational(0)); };
    std::vector<Exact_triangle> tri;
    const std::vector<Rational> kept = graded_strip(u, w * w, u_end, in, out, pt(u_end, Rational(0)), tri);
    for (const Exact_triangle& t : tri) REQUIRE(check_triangle(t, nullptr) == Triangle_verdict::ok);
    std::vector<Boundary_segment> boundary{{pt(u[0], Rational(0)), pt(u_end, Rational(0)), true},
                                           {pt(u_end, Rational(0)), pt(u[m], w), false}};
    for (std::size_t k = m; k > 0; --k) boundary.push_back({pt(u[k], w), pt(u[k - 1], w), false});
    boundary.push_back({pt(u[0], w), pt(u[0], Rational(0)), false});
    const Tiling_result tiles = check_tiling(tri, boundary);
    INFO(tiles.why);
    REQUIRE(tiles.ok);
    return kept.size();
  };
  int strips = 0;
  for (std::size_t m = 1; m <= 40; ++m)
    for (int rep = 0; rep < 6; ++rep) {
      std::vector<Rational> u{Rational(0)};
      for (std::size_t k = 1; k < m; ++k) u.push_back(Rational(0));
      u.push_back(Rational(1));
      // m - 1 distinct inner positions, from uniform to clustered at one end.
      std::vector<Rational> inner;
      while (inner.size() + 1 < m) {
        Rational x = dyadic_between(rng, Rational(0), Rational(1), 12 + 3 * rep);
        if (rep % 3 == 2) x = x * x * x;  // clustered at u_0
        if (x > 0 && x < 1 && std::find(inner.begin(), inner.end(), x) == inner.end()) inner.push_back(x);
      }
      std::sort(inner.begin(), inner.end());
      std::copy(inner.begin(), inner.end(), u.begin() + 1);
      const Rational u_end = 1 + dyadic_between(rng, Rational(0), Rational(2), 10);
      for (const Rational& w : {ratio(1, 2), ratio(3, 4), Rational(3)}) {
        REQUIRE(run(u, w, u_end) <= (m + 1) / 2 + 1);
        ++strips;
      }
    }
  CHECK(strips == 40 * 6 * 3);
  // The width matters: uniform gaps g with w < g absorb nothing (and the
  // slanted end with u_end - u_m = g keeps u_m as well).
  for (std::size_t m = 2; m <= 40; ++m) {
    std::vector<Rational> u;
    for (std::size_t k = 0; k <= m; ++k) u.push_back(ratio(long(k), long(m)));
    REQUIRE(run(u, ratio(1, long(m)) - ratio(1, 1L << 20), 1 + ratio(1, long(m))) == m + 1);
  }
}

TEST_CASE("left part: a band between two altitude vertices is two triangles iff the vertices are far enough apart",
          "[cases][two-edge][graded]") {
  // doc/cases_two_edge.md, "Towards a proved count": left of the altitude e1 f
  // the parallel to c2e2 through A(l) = f + l (e1 - f) meets c2e1 at W(l) = c2 +
  // l (e1 - c2). The band between levels a < b is (A_a, W_b, A_b), right at
  // A_b, and (A_a, W_a, W_b), whose angle at W_b has dot proportional to
  // (b - a) - k (1 - b), k = |c2 f|^2 / |f e1|^2: two triangles iff 1 - a >=
  // (1 + k)(1 - b), so altitude vertices whose distances to e1 shrink by the
  // factor 1 + k need only 2 triangles a band (graded_left_part: k^2 in all).
  int two = 0, not_two = 0;
  for (const auto& xs : {std::pair<Rational, Rational>{ratio(1, 4), Rational(2)}, {ratio(1, 2), ratio(15, 8)},
                         {Rational(1), ratio(9, 8)}, {ratio(1, 16), ratio(1, 8)}}) {
    const Point c2 = pt(Rational(0), Rational(2)), e1 = B(xs.first), e2 = B(xs.second);
    const Rational dx = e2.x - c2.x, dy = e2.y - c2.y;
    const Rational s = ((e1.x - c2.x) * dx + (e1.y - c2.y) * dy) / (dx * dx + dy * dy);
    const Point f = pt(c2.x + s * dx, c2.y + s * dy);
    auto sq = [](const Point& p, const Point& q) { return (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y); };
    const Rational k = sq(c2, f) / sq(f, e1);
    auto A = [&](const Rational& l) { return pt(f.x + l * (e1.x - f.x), f.y + l * (e1.y - f.y)); };
    auto W = [&](const Rational& l) { return pt(c2.x + l * (e1.x - c2.x), c2.y + l * (e1.y - c2.y)); };
    for (long a = 0; a < 64; ++a)
      for (long b = a + 1; b < 64; ++b) {
        const Rational la = ratio(a, 64), lb = ratio(b, 64);
        REQUIRE(check_triangle(Exact_triangle{{A(la), W(lb), A(lb)}, true}, nullptr) == Triangle_verdict::ok);
        const bool ok = check_triangle(Exact_triangle{{A(la), W(la), W(lb)}, false}, nullptr) == Triangle_verdict::ok;
        REQUIRE(ok == (lb - la >= k * (1 - lb)));
        (ok ? two : not_two)++;
      }
  }
  CHECK(two > 100);
  CHECK(not_two > 100);
}

TEST_CASE("banded right end: a Thales end ties the band's height to the last gap within a factor tau^2 + 1",
          "[cases][two-edge][banded]") {
  // doc/cases_two_edge.md, "Towards a proved count": the row at height Y ends
  // at x_k, then c2e2 at X(Y) = x2 - Y/tau, gap g = X(Y) - x_k. A band of
  // height H whose right end is (x_k, X(Y), A), A = (X(Y + H), Y + H) on c2e2,
  // and (x_k, A, top of x_k) (right at the top of x_k) is non-obtuse iff
  // H/tau < g <= H (tau + 1/tau): the angle at A has dot H ((x_k - X(Y + H))/tau
  // + H). The banded fill's end H = tau g is the top of that range.
  int inside = 0, outside = 0;
  for (const Rational& x2 : {Rational(2), ratio(15, 8), Rational(1), ratio(1, 2)}) {
    const Rational tau = 2 / x2;
    auto X = [&](const Rational& y) { return x2 - y / tau; };
    for (const Rational& Y : {Rational(0), x2 / 8}) {
      const Rational xk = X(Y) - x2 / 16;  // g = x2 / 16
      const Rational g = X(Y) - xk;
      for (long k = 1; k <= 128; ++k) {
        const Rational H = tau * g * ratio(k, 128);  // (0, tau g]
        const Point P = pt(xk, Y), R = pt(X(Y), Y), A = pt(X(Y + H), Y + H), Q = pt(xk, Y + H);
        const bool end_ok = check_triangle(Exact_triangle{{P, R, A}, false}, nullptr) == Triangle_verdict::ok;
        if (k == 128) {  // A is the top of x_k: the single right triangle of the banded fill
          int rights = 0;
          REQUIRE(check_triangle(Exact_triangle{{P, R, A}, true}, &rights) == Triangle_verdict::ok);
          REQUIRE(rights == 1);
          continue;
        }
        const bool top_ok = check_triangle(Exact_triangle{{P, A, Q}, true}, nullptr) == Triangle_verdict::ok;
        const bool lemma = H / tau < g && g <= H * (tau + 1 / tau);
        REQUIRE((end_ok && top_ok) == lemma);
        (lemma ? inside : outside)++;
      }
    }
  }
  CHECK(inside > 50);
  CHECK(outside > 50);
}

TEST_CASE("banded right end: one vertex under the slant", "[cases][two-edge][banded]") {
  // doc/cases_two_edge.md, "What is left for O(n) on every placement": a
  // band's right end over x_j < x_k < x2 with H = tau (x2 - x_j) (so c2e2 meets
  // the top row at A = (x_j, H)) and F the foot of x_k on c2e2 is (x_j, x_k,
  // A), (x_k, F, A), (x_k, x2, F), none obtuse; the angle of (x_k, F, A') at
  // x_k, A' = (x_j, H'), is right at H' = tau (x_k - x_j) and obtuse below.
  int cases = 0;
  for (const Rational& x2 : {Rational(2), ratio(15, 8), Rational(1), ratio(1, 2)}) {
    const Rational tau = 2 / x2;
    const Point c = pt(Rational(0), Rational(2));
    const Point d = pt(x2, Rational(-2));  // the direction of c2e2
    for (long a = 1; a < 32; ++a)
      for (long b = a + 1; b < 32; ++b) {
        const Rational xj = x2 * ratio(a, 32), xk = x2 * ratio(b, 32);
        const Rational s = ((xk - c.x) * d.x + (0 - c.y) * d.y) / (d.x * d.x + d.y * d.y);
        const Point F = pt(c.x + s * d.x, c.y + s * d.y);
        const Point A = pt(xj, tau * (x2 - xj));
        for (const Exact_triangle& t : {Exact_triangle{{B(xj), B(xk), A}, true}, Exact_triangle{{B(xk), F, A}, false},
                                        Exact_triangle{{B(xk), B(x2), F}, true}})
          REQUIRE(check_triangle(t, nullptr) == Triangle_verdict::ok);
        const Rational h = tau * (xk - xj);
        int rights = 0;
        REQUIRE(check_triangle(Exact_triangle{{B(xk), F, pt(xj, h)}, false}, &rights) == Triangle_verdict::ok);
        REQUIRE(rights >= 1);
        REQUIRE(check_triangle(Exact_triangle{{B(xk), F, pt(xj, h - ratio(1, 1 << 20))}, false}, nullptr) ==
                Triangle_verdict::obtuse);
        ++cases;
      }
  }
  CHECK(cases == 4 * 31 * 30 / 2);
}

TEST_CASE("graded 5.5.1*: exact and never larger than the grid, n = 0..40", "[cases][two-edge][graded]") {
  std::mt19937_64 rng(20261218);
  for (std::size_t n = 0; n <= 40; ++n)
    for (int rep = 0; rep < 3; ++rep) check_graded(random_leaf(rng, n, rep == 0 ? 6 : 30), n <= 24);
}

TEST_CASE("graded 5.5.1*: O(n) where the lemma holds (geometric spacing), n = 10, 50, 200", "[cases][two-edge][graded]") {
  for (std::size_t n : {10u, 50u, 200u}) {
    const Two_edge_leaf leaf = graded_leaf(n, ratio(1, 4), Rational(2));
    const std::size_t count = check_graded(leaf, n <= 50);
    INFO("n = " << n << ": " << count << " triangles");
    CHECK(count == 2 * (n + 1));
  }
}

TEST_CASE("graded 5.5.1*: the text's counterexamples and the 5.5.2* upper triangle", "[cases][two-edge][graded]") {
  // The brief's counterexample (text fails): the dispatcher fills it merged
  // (two points: the graded fill's text).
  Two_edge_leaf l{B(ratio(1, 4)), B(ratio(15, 8)), {B(ratio(3, 2)), B(ratio(3, 2) + ratio(1, 64))}};
  const Case_result r = triangulate_two_edge(l);
  CHECK(r.name == "5.5.1*");
  CHECK(check_case(l, r).ok);
  CHECK(r.triangles.size() < triangulate_two_edge(l, Apex_fill::grid).triangles.size());
  // 5.5.2*: the atlas leaf, graded and grid, both exact.
  Two_edge_leaf m{B(ratio(1, 4)), pt(Rational(2), ratio(1, 2)), {B(Rational(1)), B(ratio(3, 2)), c4(), pt(Rational(2), ratio(1, 4))}};
  for (Apex_fill fill : {Apex_fill::graded, Apex_fill::grid}) {
    const Case_result s = two_edge_case("5.5.2*", m, fill);
    CHECK(check_case(m, s).ok);
    CHECK(right_flags_true(s));
  }
}

TEST_CASE("banded 5.5.1*: exact for n = 0..40, uniform, clustered, geometric and random dyadic", "[cases][two-edge][banded]") {
  std::mt19937_64 rng(20261223);
  for (std::size_t n = 0; n <= 40; ++n) {
    for (const auto& e : banded_endpoints()) {
      for (Placement p : {Placement::uniform, Placement::clustered_e1, Placement::clustered_e2, Placement::geometric_e2,
                          Placement::geometric_e1}) {
        const Two_edge_leaf leaf = placed_leaf(p, n, e.first, e.second);
        const std::size_t count = check_banded(leaf);
        if (p == Placement::uniform) check_uniform_bound(n, count);
      }
    }
    for (int rep = 0; rep < 4; ++rep) check_banded(random_leaf(rng, n, rep % 2 == 0 ? 6 : 30));
  }
}

TEST_CASE("banded 5.5.1*: the bands are the graded fill below three points, and a different fill above", "[cases][two-edge][banded]") {
  // n <= 2: no band is cut, the banded fill is the graded one triangle for
  // triangle (so the graded machine proofs for n <= 2 cover it).
  require_graded_below_three(Apex_fill::banded, 11);
  // Uniform n = 10 / 50 / 200 (e1 = (1/4, 0), e2 = c4): far below the graded fill.
  for (std::size_t n : {10u, 50u, 200u}) {
    const Two_edge_leaf leaf = placed_leaf(Placement::uniform, n, ratio(1, 4), Rational(2));
    const std::size_t banded = check_banded(leaf);
    const std::size_t graded = two_edge_case("5.5.1*", leaf, Apex_fill::graded).triangles.size();
    INFO("n = " << n << ": banded " << banded << ", graded " << graded);
    check_uniform_bound(n, banded);
    CHECK(2 * banded < graded);
    if (n >= 50) CHECK(10 * banded < graded);
  }
}

TEST_CASE("banded and merged fills on 5.5.2's upper triangle (horizontal base, c2e2 flatter than 45 degrees): exact", "[cases][two-edge][banded][merged]") {
  // The lower grid of 5.5.2* and the banded or merged fill on its upper
  // triangle, whose base points are the tops of the lower verticals; checked
  // as a 5.5.2 leaf.
  std::mt19937_64 rng(52);
  for (std::size_t nb = 0; nb <= 24; nb += 3)
    for (std::size_t nr = 0; nr <= 6; nr += 2) {
      Two_edge_leaf leaf = random_leaf(rng, nb, 14);
      leaf.e2 = pt(Rational(2), ratio(long(1 + rng() % 255), 128));
      for (std::size_t i = 1; i <= nr; ++i) leaf.side_points.push_back(pt(Rational(2), leaf.e2.y * ratio(long(i), long(nr + 1))));
      for (Apex_fill fill : {Apex_fill::banded, Apex_fill::merged}) {
        const Case_result r = two_edge_case("5.5.2*", leaf, fill);
        INFO(describe(leaf));
        const Tiling_result v = check_case(leaf, r);
        INFO(v.why);
        REQUIRE(v.ok);
        REQUIRE(right_flags_true(r));
      }
    }
}

TEST_CASE("merged 5.5.1*: exact for n = 0..40, five placements and random dyadic, within its bound", "[cases][two-edge][merged]") {
  std::mt19937_64 rng(20261224);
  for (std::size_t n = 0; n <= 40; ++n) {
    for (const auto& e : banded_endpoints())
      for (Placement p : all_placements) check_merged_bound(n, check_fill(placed_leaf(p, n, e.first, e.second), Apex_fill::merged));
    for (int rep = 0; rep < 4; ++rep) check_fill(random_leaf(rng, n, rep % 2 == 0 ? 6 : 30), Apex_fill::merged);
  }
}

TEST_CASE("merged 5.5.1*: the graded fill below three points, and against graded and banded at n = 10, 50, 200", "[cases][two-edge][merged]") {
  // n <= 2: no band, every block one strip: the graded fill triangle for
  // triangle (so the graded machine proofs for n <= 2 cover it).
  require_graded_below_three(Apex_fill::merged, 12);
  // e1 = (1/4, 0), e2 = c4. Where the gaps shrink towards e2 the banded fill
  // cuts no band and is the graded fill; the merged strips merge there.
  for (std::size_t n : {10u, 50u, 200u})
    for (Placement p : all_placements) {
      const Two_edge_leaf leaf = placed_leaf(p, n, ratio(1, 4), Rational(2));
      const std::size_t merged = check_fill(leaf, Apex_fill::merged);
      const std::size_t graded = two_edge_case("5.5.1*", leaf, Apex_fill::graded).triangles.size();
      const std::size_t banded = two_edge_case("5.5.1*", leaf, Apex_fill::banded).triangles.size();
      INFO("placement " << int(p) << " n = " << n << ": graded " << graded << ", banded " << banded << ", merged " << merged);
      check_merged_bound(n, merged);
      CHECK(merged <= graded);
      CHECK(merged <= banded + 2);
      if (n == 200 && p == Placement::clustered_e2) CHECK(10 * merged < graded);
    }
}

TEST_CASE("merged 5.5.1*: no more than 14 triangles over the graded fill on 300 random leaves", "[cases][two-edge][merged]") {
  // The 1 500-leaf comparison of doc/cases_two_edge.md, in part (3 to 32
  // dyadic bottom points with 8 to 27 bits).
  std::mt19937_64 rng(5);
  std::size_t fewer = 0;
  for (int r = 0; r < 300; ++r) {
    const std::size_t n = 3 + rng() % 30;
    const Two_edge_leaf leaf = random_leaf(rng, n, 8 + int(rng() % 20));
    const std::size_t merged = check_fill(leaf, Apex_fill::merged);
    const std::size_t graded = two_edge_case("5.5.1*", leaf, Apex_fill::graded).triangles.size();
    INFO(describe(leaf));
    REQUIRE(merged <= graded + 14);
    fewer += merged < graded;
  }
  CHECK(fewer > 200);
}

TEST_CASE("merged 5.5.1* is the dispatcher's fill", "[cases][two-edge][merged]") {
  // The entry and two_edge_case without a fill give the merged fill triangle
  // for triangle wherever 5.5.1* is selected (random leaves, 3 to 30 points,
  // where the text's construction fails on most of them).
  std::mt19937_64 rng(2026122301);
  int star = 0;
  for (int r = 0; r < 60; ++r) {
    const Two_edge_leaf leaf = random_leaf(rng, 3 + rng() % 28, 10 + int(rng() % 16));
    const Case_result entry = triangulate_two_edge(leaf);
    if (entry.name != "5.5.1*") continue;
    ++star;
    const Case_result merged = two_edge_case("5.5.1*", leaf, Apex_fill::merged);
    const Case_result by_name = two_edge_case("5.5.1*", leaf);
    REQUIRE(entry.triangles.size() == merged.triangles.size());
    REQUIRE(by_name.triangles.size() == merged.triangles.size());
    for (std::size_t i = 0; i < merged.triangles.size(); ++i) {
      REQUIRE(entry.triangles[i].v == merged.triangles[i].v);
      REQUIRE(by_name.triangles[i].v == merged.triangles[i].v);
    }
    REQUIRE(check_case(leaf, entry).ok);
  }
  CHECK(star > 30);
}

TEST_CASE("merged 5.5.1*: the creep placement (clustered at e2 near c4) stays under 12 n, n = 100 to 1600", "[cases][two-edge][merged]") {
  // doc/cases_two_edge.md, "Count: measured, not proved": e1 = (63/32, 0),
  // e2 = (127/64, 0), points clustered at e2, is where triangles per point
  // grew the longest (7.08 n at n = 25, 11.38 n at n = 1 600, then down to
  // 11.16 n at n = 12 800). Every mesh checked exactly (0.3 s of CPU in all).
  for (std::size_t n : {100u, 200u, 400u, 800u, 1600u}) {
    const std::size_t count = check_fill(placed_leaf(Placement::clustered_e2, n, ratio(63, 32), ratio(127, 64)), Apex_fill::merged);
    INFO("n = " << n << ": " << count << " triangles");
    CHECK(count <= 12 * n);
    CHECK(count > 8 * n);  // the placement still is the one that creeps
  }
}

TEST_CASE("merged 5.5.1*: bound up to n = 200, every placement exact", "[.][long][slow][cases][two-edge][merged]") {
  for (std::size_t n = 41; n <= 200; ++n)
    for (const auto& e : banded_endpoints())
      for (Placement p : all_placements) check_merged_bound(n, check_fill(placed_leaf(p, n, e.first, e.second), Apex_fill::merged));
}

TEST_CASE("banded 5.5.1*: uniform bound up to n = 200, every placement exact", "[.][long][slow][cases][two-edge][banded]") {
  for (std::size_t n = 41; n <= 200; ++n)
    for (const auto& e : banded_endpoints()) {
      check_uniform_bound(n, check_banded(placed_leaf(Placement::uniform, n, e.first, e.second)));
      if (n % 10 == 0)
        for (Placement p : {Placement::clustered_e1, Placement::clustered_e2, Placement::geometric_e2, Placement::geometric_e1})
          check_banded(placed_leaf(p, n, e.first, e.second));
    }
}

TEST_CASE("graded 5.5.1*: sweep n = 0..200, many positions", "[.][long][slow][cases][two-edge][graded]") {
  std::mt19937_64 rng(7);
  for (std::size_t n = 0; n <= 200; ++n) {
    if (n % 25 == 0) std::cerr << "graded sweep: n = " << n << "\n";  // a long run shows where it is
    // The coarsest positions (denominator 2^6) hold at most 63 points: 2^8 from n = 64 on.
    for (int rep = 0; rep < 6; ++rep)
      check_graded(random_leaf(rng, n, std::max(6 + 8 * rep, n < 64 ? 6 : 8)), n <= 60 || n % 50 == 0);
  }
}

}  // namespace case_tests

