// 5.5.1* graded (include/nonobtuse/internal/cases/two_edge_graded.h) against
// its reference, the full grid of triangulate_apex_grid: every fill is
// checked exactly (check_case: counter-clockwise, no obtuse angle by exact
// dot-product signs, exact tiling with only the given side points on the quad
// sides), every right_by_construction flag is checked to be a right angle,
// and the graded fill never has more triangles than the grid. Default run: a
// few seconds; the sweep of n = 0..200 with many positions is tagged [long]
// (CTest label "long").
#include <nonobtuse/internal/cases/two_edge.h>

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
  // The brief's counterexample (text fails): the dispatcher now fills it graded.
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

