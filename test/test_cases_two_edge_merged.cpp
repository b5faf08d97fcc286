// 5.5.1* merged (include/nonobtuse/internal/cases/two_edge_merged.h, the
// dispatcher's fill) is not O(n): a placement on which it is quadratic, and
// the exact facts that make it so (doc/cases_two_edge.md, "Fourth attempt").
// The placement: geometric towards e1 (x1 + (x2 - x1)/2^i, i = 1 .. n-1)
// behind one point at (x2 - x1)/2^(n+10) from e2. That point stops every band
// (the band's height is tau times the last gap), and on what is left the
// merged strips keep every base point's line: right of the third column no
// strip or merged block is wide enough to absorb any level the column carries
// (the sliver lemma below), so all of them reach the altitude. Every mesh is
// checked exactly (check_case, right-angle flags).
#include <nonobtuse/internal/cases/two_edge.h>

#include <catch2/catch.hpp>

#include "support/case_tests.h"

#include <set>
#include <vector>

using namespace nonobtuse;
using namespace nonobtuse::internal;
using namespace nonobtuse::internal::cases;

namespace case_tests {
namespace {

/// The counterexample placement: e1 = (x1, 0), e2 = (x2, 0), bottom points
/// x1 + (x2 - x1)/2^i for i = 1 .. n-1 and x2 - (x2 - x1)/2^(n+10).
Two_edge_leaf geometric_behind_one_point(std::size_t n, const Rational& x1, const Rational& x2) {
  Two_edge_leaf leaf;
  leaf.e1 = pt(x1, Rational(0));
  leaf.e2 = pt(x2, Rational(0));
  Rational gap = x2 - x1;
  for (std::size_t i = 1; i < n; ++i) {
    gap /= 2;
    leaf.side_points.push_back(pt(x1 + gap, Rational(0)));
  }
  Rational near_e2 = gap;
  for (int i = 0; i < 11; ++i) near_e2 /= 2;
  if (n > 0) leaf.side_points.push_back(pt(x2 - near_e2, Rational(0)));
  std::sort(leaf.side_points.begin(), leaf.side_points.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
  return leaf;
}

/// The mesh's distinct vertices strictly inside the segment from a to b.
std::size_t vertices_inside(const Case_result& r, const Point& a, const Point& b) {
  std::set<std::pair<Rational, Rational>> on;
  for (const Exact_triangle& t : r.triangles)
    for (const Point& p : t.v) {
      const Rational cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      const Rational along = (b.x - a.x) * (p.x - a.x) + (b.y - a.y) * (p.y - a.y);
      const Rational len2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
      if (cross == 0 && along > 0 && along < len2) on.insert({p.x, p.y});
    }
  return on.size();
}

const std::pair<Rational, Rational> endpoints[] = {{ratio(1, 4), Rational(2)}, {ratio(1, 64), ratio(129, 128)}};

}  // namespace

TEST_CASE("merged 5.5.1*: not O(n), geometric towards e1 behind one point next to e2", "[cases][two-edge][merged]") {
  for (const auto& e : endpoints) {
    std::size_t previous = 0;
    for (std::size_t n : {8u, 16u, 32u, 64u, 128u}) {
      const Two_edge_leaf leaf = geometric_behind_one_point(n, e.first, e.second);
      REQUIRE(leaf.side_points.size() == n);
      // The dispatcher selects 5.5.1* (the text's band test fails at e2) and
      // builds the merged fill; the mesh is exact.
      const Case_result r = triangulate_two_edge(leaf);
      const Tiling_result v = check_case(leaf, r);
      INFO("e1 = " << to_string(leaf.e1) << ", n = " << n << ": " << r.triangles.size() << " triangles; " << v.why);
      REQUIRE(r.name == "5.5.1*");
      REQUIRE(v.ok);
      REQUIRE(right_flags_true(r));
      // No band is cut: the point next to e2 makes the first band's height
      // tau (x2 - x1)/2^(n+10), too low to absorb a third of the base.
      const Apex_triangle T = apex_triangle_5_5_1(leaf);
      std::vector<Exact_triangle> band_triangles;
      REQUIRE(cut_apex_bands(T, band_triangles).base.size() == n);
      REQUIRE(band_triangles.empty());
      // The levels tau_2 .. tau_n-1 of the base points (all but the two next
      // to e2 and the one next to e1, whose line strip n's slanted end may
      // absorb) reach the altitude from e1 (its foot f on c2e2): the merged
      // strips hand on every line they receive.
      const two_edge_detail::Apex_grid g(T);
      const Point f = two_edge_detail::apex_frame_point(g.f, g.se1, Rational(0));
      CHECK(vertices_inside(r, f, leaf.e1) >= n - 2);
      // Quadratic: above the measured 13 n + 60 of the other placements from
      // n = 32 on, and more than n^2/4 there; each doubling of n multiplies
      // the count by more than 2.5 from n = 32 on.
      if (n >= 32) {
        CHECK(r.triangles.size() > 13 * n + 60);
        CHECK(4 * r.triangles.size() > n * n);
        CHECK(2 * r.triangles.size() > 5 * previous);
      }
      previous = r.triangles.size();
    }
  }
}

TEST_CASE("merged strips: the sliver lemma, no level of the placement is absorbed right of the third column",
          "[cases][two-edge][merged]") {
  // Frame of c2e2 (rho_j = s(V_j), tau_j = t(V_j), V_1 the point next to e2,
  // V_2 = x1 + (x2 - x1)/2, .., V_n+1 = e1). For j >= 3 the part right of
  // column rho_j has width W_j = rho_j - s(e1). Column j carries (a subset
  // of) the levels 0, tau_2, .., tau_j. Two facts, checked exactly:
  //  (a) W_j <= every gap between consecutive levels of 0, tau_2, .., tau_j;
  //  (b) each gap is larger than the sum of the gaps above it (up to tau_j).
  // For any subset, two adjacent gaps A (lower) and B are sums of runs of
  // these gaps, so A > B >= (the smallest gap) >= W_j by (b) and (a), and
  // A B > W_j^2: the graded lemma's test w^2 >= A B fails for every strip or
  // merged block right of column j (its width is at most W_j), so no level
  // is absorbed there and every one of them reaches the altitude. The
  // slanted Thales end of strip j < n fails too: w_j^2 < (tau_j - tau_j-1)
  // (tau_j+1 - tau_j), checked below (w_j = w_j-1 / 2 there).
  for (const auto& e : endpoints)
    for (std::size_t n : {5u, 12u, 40u}) {
      const two_edge_detail::Apex_grid g(apex_triangle_5_5_1(geometric_behind_one_point(n, e.first, e.second)));
      for (std::size_t j = 3; j <= n; ++j) {
        const Rational W = g.rho[j] - g.se1;
        std::vector<Rational> levels{Rational(0)};
        for (std::size_t i = 2; i <= j; ++i) levels.push_back(g.tau[i]);
        Rational above = 0;  // the sum of the gaps above the current one
        for (std::size_t i = levels.size() - 1; i >= 1; --i) {
          const Rational gap = levels[i] - levels[i - 1];
          INFO("n = " << n << ", j = " << j << ", gap " << i);
          REQUIRE(W <= gap);
          REQUIRE(gap > above);
          above += gap;
        }
        if (j == n) continue;  // strip n's width equals strip n-1's: its end passes where tau = 1
        const Rational w = g.rho[j] - g.rho[j + 1];
        REQUIRE(w * w < (g.tau[j] - g.tau[j - 1]) * (g.tau[j + 1] - g.tau[j]));
      }
    }
}

}  // namespace case_tests
