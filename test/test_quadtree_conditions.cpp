// Paper section 3: vertex, edge and balance conditions, the two-edge case,
// the open-set rule that makes construction terminate, and section 6's
// refinement of single leaves.
#include "support/make_domain.h"
#include "support/quadtree_checks.h"
#include "support/random_domains.h"

#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_2.h>

#include <gmpxx.h>
#include <catch2/catch.hpp>

#include <random>
#include <string>

using namespace nonobtuse;

namespace {

std::int32_t leaf_at(const Quadtree_2& qt, Grid_point p) { return qt.locate(p); }

/// Grid coordinate of an integer world coordinate for a domain in [0, 8]^2 (root side 8).
std::int64_t g8(long v) { return std::int64_t(v) << (grid_bits - 3); }

}  // namespace

TEST_CASE("section 3 open sets: a reflex vertex at a corner with both edges in one quad is not subdivided forever",
          "[quadtree][open-sets]") {
  // Square [0,8]^2 with a triangular hole whose vertex (4,4) sits at a quad
  // corner; both hole edges leave (4,4) into the quad [4,5]^2. The domain
  // angle there is about 323 degrees: the two open domain half-planes meet
  // only in the opposite quadrant, never inside [4,5]^2.
  const Raw_domain raw = test::make_domain({{{0, 0}, {8, 0}, {8, 8}, {0, 8}}, {{4, 4}, {7, 5}, {5, 7}}});
  const Polygonal_domain_2<> domain(raw);
  REQUIRE(domain.frame().side_exponent() == 3);
  const Quadtree_2 qt(domain);
  const auto r = test::check_quadtree(qt);
  INFO(r.why);
  CHECK(r.ok);
  // The leaf just above-right of (4,4) holds both edges with separate domain
  // sides (case 2a), and it is not subdivided further although both edges
  // enter it: its level is above the vertices' depth 3.
  const std::int32_t n = leaf_at(qt, {g8(4) + 1, g8(4) + 1});
  const Quad_node& q = qt.node(n);
  CHECK(q.cell().level <= 3);
  CHECK(q.cell().corner(lower_left) == Grid_point{g8(4), g8(4)});
  CHECK(q.kind == Boundary_kind::separate_edges);
  REQUIRE(q.proper_edges == 2);
  // With closed half-planes the corner (4,4) would be a common point and the
  // quad would split at every level; the open test says no.
  const Grid_edge& e = domain.grid().edges[std::size_t(q.edges[0])];
  const Grid_edge& f = domain.grid().edges[std::size_t(q.edges[1])];
  CHECK_FALSE(internal::half_planes_meet_in(q.cell(), e, f));
  CHECK_FALSE(internal::half_planes_meet_in(q.cell().child(0), e, f));
  CHECK(qt.statistics().max_depth == 3);
}

TEST_CASE(
    "section 3 two-edge case: an acute domain angle at a quad corner stops subdivision, and balance does not apply",
    "[quadtree][two-edge]") {
  // A triangle with a 23 degree angle at (0,0): the wedge leaf [0,32]^2 is a
  // two-edge case. A small hole inside the spike just past x = 32 makes the
  // neighbours across its right side deep, and balance may not split it.
  const Raw_domain raw = test::make_domain({{{0, 0}, {64, 16}, {64, 48}}, {{33, 15}, {34, 15}, {34, 16}, {33, 16}}});
  const Polygonal_domain_2<> domain(raw);
  const Quadtree_2 qt(domain);
  const auto r = test::check_quadtree(qt);
  INFO(r.why);
  CHECK(r.ok);
  REQUIRE(qt.statistics().two_edge >= 1);
  bool deep_neighbour = false, many_side_points = false;
  for (std::int32_t n : qt.leaves()) {
    const Quad_node& q = qt.node(n);
    if (q.kind != Boundary_kind::two_edge_case) continue;
    CHECK(internal::is_two_edge_case(q.cell(), domain.grid(), std::size_t(q.edges[0]), std::size_t(q.edges[1])));
    for (int s = 0; s < 4; ++s) {
      std::vector<std::int32_t> across;
      qt.leaves_across(n, s, across);
      for (std::int32_t m : across) deep_neighbour |= qt.node(m).cell().level >= q.cell().level + 2;
      many_side_points |= qt.side_points(n, s).size() >= 2;
    }
  }
  // The exceptions of section 3.3 are exercised: an unbalanced two-edge leaf
  // with several points on one side (section 5.5 must handle them).
  CHECK(deep_neighbour);
  CHECK(many_side_points);
}

TEST_CASE("section 3 balance: deeper exterior neighbours force balance, exterior leaves are never split for it",
          "[quadtree][balance]") {
  std::size_t exterior_forcing = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Polygonal_domain_2<> domain(test::random_domain(seed));
    const Quadtree_2 qt(domain);
    for (std::int32_t n : qt.leaves()) {
      const Quad_node& q = qt.node(n);
      if (q.cls != Quad_class::exterior) continue;
      for (int s = 0; s < 4; ++s) {
        const std::int32_t m = qt.neighbour(n, s);
        if (m < 0 || !qt.node(m).is_leaf()) continue;
        // An exterior leaf two levels deeper than an in-domain, non-two-edge neighbour would be a violation.
        if (qt.node(m).in_domain() && qt.node(m).kind != Boundary_kind::two_edge_case)
          REQUIRE(q.cell().level <= qt.node(m).cell().level + 1);
        if (qt.node(m).in_domain() && q.cell().level == qt.node(m).cell().level + 1) ++exterior_forcing;
      }
    }
  }
  CHECK(exterior_forcing > 100);
}

TEST_CASE("section 3 depth limit: the error names the acute angle that forced it", "[quadtree][errors]") {
  // A spike of 0.056 degrees at (0,0) next to a small square whose corner
  // (0,4) keeps the two-edge leaf at the apex small ([0,4]^2): beyond it the
  // two edges share quads down to about 8 levels below the vertices' depth
  // 10 (Lemma 5), so a limit of 12 is hit.
  const Raw_domain raw = test::make_domain({{{0, 0}, {1024, 1}, {1024, 2}}, {{0, 4}, {1, 4}, {1, 5}, {0, 5}}}, false);
  Domain_options opt;
  opt.max_depth = 12;
  const Polygonal_domain_2<> domain(raw, opt);
  try {
    const Quadtree_2 qt(domain);
    FAIL("expected a Depth_limit_error");
  } catch (const Depth_limit_error& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Catch::Contains("depth limit 12"));
    CHECK_THAT(m, Catch::Contains("quad ["));
    CHECK((m.find("acute angle") != std::string::npos || m.find("edges") != std::string::npos));
  }
  // With the default limit the same domain builds and passes every check.
  const Polygonal_domain_2<> deep(raw);
  const Quadtree_2 qt(deep);
  const auto r = test::check_quadtree(qt);
  INFO(r.why);
  CHECK(r.ok);
}

TEST_CASE("section 6: deepening a leaf restores balance locally", "[quadtree][adaptivity]") {
  const Polygonal_domain_2<> domain(test::random_domain(7));
  Quadtree_2 qt(domain);
  std::size_t refined = 0;
  for (int round = 0; round < 40; ++round) {
    // Deepen an in-domain leaf chosen by a fixed stride through the leaves.
    std::vector<std::int32_t> candidates;
    for (std::int32_t n : qt.leaves())
      if (qt.node(n).in_domain() && qt.node(n).cell().level < 20) candidates.push_back(n);
    REQUIRE(!candidates.empty());
    const std::int32_t n = candidates[std::size_t(round * 7919) % candidates.size()];
    const int d = qt.node(n).cell().level;
    const std::size_t created = qt.refine_leaf(n).size();
    ++refined;
    // Lemma 3: O(d) deepenings; each creates 4 leaves. A generous constant.
    CHECK(created <= std::size_t(4 * (8 * d + 1)));
  }
  CHECK(refined > 10);
  const auto r = test::check_quadtree(qt);
  INFO(r.why);
  CHECK(r.ok);
}

TEST_CASE("section 3 edge condition: the integer half-plane test agrees with the rational oracle up to 2^62",
          "[quadtree][edge-condition]") {
  // half_planes_meet_in works in 128-bit side values and 256-bit products;
  // half_planes_meet_oracle in rationals. Random cells at every level, edges
  // with endpoints anywhere on the grid or on the cell's corners and sides
  // (where the open/closed distinction decides), fixed seed.
  std::mt19937_64 rng(9);
  auto any = [&](std::int64_t lo, std::int64_t hi) { return lo + std::int64_t(rng() % std::uint64_t(hi - lo + 1)); };
  std::size_t met = 0, missed = 0;
  for (int i = 0; i < 20000; ++i) {
    const int level = int(rng() % std::uint64_t(max_supported_depth + 1));
    const std::int64_t n = (std::int64_t(1) << level) - 1;
    const Cell c{level, any(0, n), any(0, n)};
    auto point = [&]() -> Grid_point {
      switch (rng() % 4) {
        case 0:
          return c.corner(int(rng() % 4));
        case 1:
          return {c.xmin() + any(0, c.size()), rng() % 2 ? c.ymin() : c.ymax()};
        case 2:
          // Within one cell size of c, clamped to the grid (c.xmax() + c.size() overflows int64 at the root).
          return {any(std::max<std::int64_t>(0, c.xmin() - c.size()), c.xmax() + std::min(c.size(), grid_size - c.xmax())),
                  any(std::max<std::int64_t>(0, c.ymin() - c.size()), c.ymax() + std::min(c.size(), grid_size - c.ymax()))};
        default:
          return {any(0, grid_size), any(0, grid_size)};
      }
    };
    Grid_edge e, f;
    e.source = point();
    e.target = point();
    f.source = point();
    f.target = point();
    if (e.source == e.target || f.source == f.target) continue;
    const bool want = test::half_planes_meet_oracle(c, e, f);
    INFO("level " << level << " cell " << c.ix << "," << c.iy);
    REQUIRE(internal::half_planes_meet_in(c, e, f) == want);
    (want ? met : missed) += 1;
  }
  CHECK(met > 1000);
  CHECK(missed > 1000);
}

TEST_CASE("exact 256-bit sign of a*b - c*d against GMP", "[quadtree][edge-condition]") {
  std::mt19937_64 rng(10);
  auto value = [&]() {
    const int bits = int(rng() % 126);
    const unsigned __int128 u = ((unsigned __int128)(rng()) << 64) | rng();
    const Int128 v = Int128(u & (((unsigned __int128)(1) << bits) - 1));
    return rng() % 2 ? -v : v;
  };
  auto mpz = [](Int128 v) {
    const bool neg = v < 0;
    unsigned __int128 m = neg ? (unsigned __int128)(-v) : (unsigned __int128)v;
    mpz_class z(std::to_string(std::uint64_t(m >> 64)));
    z <<= 64;
    z += mpz_class(std::to_string(std::uint64_t(m)));
    return neg ? mpz_class(-z) : z;
  };
  for (int i = 0; i < 20000; ++i) {
    const Int128 a = value(), b = value(), c = i % 7 == 0 ? a : value(), d = i % 7 == 0 ? b : value();
    const mpz_class r = mpz(a) * mpz(b) - mpz(c) * mpz(d);
    REQUIRE(internal::sign_of_product_difference(a, b, c, d) == sgn(r));
  }
}
