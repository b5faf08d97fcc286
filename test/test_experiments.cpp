// Paper sections 7 and 8 on the four domains of examples/data/ (issue 12;
// doc/experiments.md has the full runs, benchmark/experiments.sh makes them).
// Section 8's text is what the domains were designed to: the wrench has no
// two-edge case, the hammer and sickle exactly one (at the hammer's upper
// tip), the arch reaches its base level at depth 5; every mesh passes the
// exact check. Section 7's bounds are computed exactly and compared with the
// deepest leaf made. Light: the sweep here is a few precisions only.
#include "../benchmark/experiments.h"
#include "support/domain_table.h"

#include <catch2/catch.hpp>

using namespace experiments;
using nonobtuse::Polygonal_domain_2;
using nonobtuse::Quadtree_mesher_2;

namespace {

std::string data(const std::string& name) { return std::string(NONOBTUSE_SOURCE_DIR) + "/examples/data/" + name + ".poly"; }

/// Meshes (verified by the mesher) and re-checks with the independent checker.
void require_checked(const Quadtree_mesher_2<>& m) {
  const auto r = nonobtuse::check_mesh(m.mesh(), m.rings());
  INFO(r.why);
  REQUIRE(r.ok);
  CHECK(m.statistics().fallbacks == 0);
}

}  // namespace

TEST_CASE("experiments, section 8: the wrench, 40 vertices, no two-edge case", "[experiments][section8]") {
  const Polygonal_domain_2<> d(nonobtuse::read_domain_file(data("wrench")));
  CHECK(d.number_of_vertices() == 40);
  CHECK(d.grid().vertex_depth == 24);  // long binary expansions, as in the paper
  const Quadtree_mesher_2 m(d);
  require_checked(m);
  CHECK(m.quadtree().statistics().two_edge == 0);
  CHECK(two_edge_corners(m.quadtree()).empty());
  // Why none: its corners are designed 90, 135 or reflex; two right angles
  // came out just acute when rounded to 24 digits, and they straddle an axis
  // (Definition 9), so no acute angle lies inside one quadrant.
  const Section7_bounds s = section7_bounds(d.grid());
  CHECK(s.theta_vertices == 0);
}

TEST_CASE("experiments, section 8: the hammer and sickle, 35 vertices, one two-edge case at the hammer's upper tip",
          "[experiments][section8]") {
  const nonobtuse::Raw_domain raw = nonobtuse::read_domain_file(data("hammer_sickle"));
  const Polygonal_domain_2<> d(raw);
  CHECK(d.number_of_vertices() == 35);
  const Quadtree_mesher_2 m(d);
  require_checked(m);
  const auto corners = two_edge_corners(m.quadtree());
  REQUIRE(corners.size() == 1);
  CHECK(m.quadtree().statistics().two_edge == corners[0].leaves);
  // File vertex 22 is the hammer head's point (section8_domains.py, head[2]).
  const Rational_point tip = raw.rings[0].points[21];
  CHECK(d.frame().world(corners[0].vertex) == tip);
  // The blade tip is acute too, but straddles the x-axis (Definition 9): it
  // is never a two-edge case. One theta vertex, the hammer's tip.
  const Section7_bounds s = section7_bounds(d.grid());
  CHECK(s.theta_vertices == 1);
  CHECK(s.acute == s.acute_straddling + 1);
}

TEST_CASE("experiments, section 8: the almost-unit square, 4 vertices of 24 binary digits, exact right angles",
          "[experiments][section8]") {
  const Polygonal_domain_2<> d(nonobtuse::read_domain_file(data("almost_square")));
  CHECK(d.number_of_vertices() == 4);
  CHECK(d.grid().vertex_depth == 24);
  const Quadtree_mesher_2 m(d);
  require_checked(m);
  CHECK(m.quadtree().statistics().two_edge == 0);
  CHECK(section7_bounds(d.grid()).acute == 0);  // an exact square: four right angles
  CHECK(m.quadtree().statistics().max_depth == 24);
}

TEST_CASE("experiments, section 8: the arch reaches its base level at depth 5", "[experiments][section8]") {
  const Polygonal_domain_2<> d(nonobtuse::read_domain_file(data("arch")));
  CHECK(d.grid().vertex_depth == 5);
  const Quadtree_mesher_2 m(d);
  require_checked(m);
  CHECK(m.quadtree().statistics().max_depth == 5);
  CHECK(m.quadtree().statistics().edge_splits == 0);  // only the vertex condition and balance deepen it
}

TEST_CASE("experiments, section 8: vertices grow with the precision (small sweep)", "[experiments][section8]") {
  // Figures 31-33 in miniature: every snapped domain meshes and checks, the
  // quadtree is exactly as deep as the digits, and each digit adds vertices.
  for (const char* name : {"wrench", "almost_square"}) {
    INFO(name);
    const nonobtuse::Raw_domain raw = nonobtuse::read_domain_file(data(name));
    std::size_t previous = 0;
    for (int b = 8; b <= 12; ++b) {
      INFO("b = " << b);
      const Precision_row r = precision_row(raw, b);
      INFO(r.why);
      REQUIRE(r.valid);
      CHECK(r.checked);
      CHECK(r.max_depth == b);
      CHECK(r.vertices > previous);
      previous = r.vertices;
    }
  }
  // Extra digits do not change the arch: its coordinates have 5.
  const nonobtuse::Raw_domain arch = nonobtuse::read_domain_file(data("arch"));
  CHECK(precision_row(arch, 5).vertices == precision_row(arch, 12).vertices);
}

TEST_CASE("experiments, section 7: the exact floor(log2(sqrt(q) / sqrt 2)) of Lemmas 4 and 5", "[experiments][section7]") {
  CHECK(floor_log2_of_root_over_sqrt2(Rational(2)) == 0);        // sqrt(2)/sqrt(2) = 1
  CHECK(floor_log2_of_root_over_sqrt2(Rational(8)) == 1);        // 2
  CHECK(floor_log2_of_root_over_sqrt2(Rational(1, 2)) == -1);    // 1/2
  CHECK(floor_log2_of_root_over_sqrt2(Rational(199, 100)) == -1);  // just below 1
  CHECK(floor_log2_of_root_over_sqrt2(Rational(1, 8)) == -2);    // 1/4
  CHECK(floor_log2_of_root_over_sqrt2(Rational(1, 7)) == -2);    // 0.267
}

TEST_CASE("experiments, section 7: the four domains stay within Lemmas 4 and 5", "[experiments][section7]") {
  for (const char* name : {"wrench", "hammer_sickle", "almost_square", "arch"}) {
    INFO(name);
    const Polygonal_domain_2<> d(nonobtuse::read_domain_file(data(name)));
    const Section7_bounds s = section7_bounds(d.grid());
    const nonobtuse::Quadtree_2 qt(d);
    CHECK(qt.statistics().max_depth >= s.b);  // the vertex condition alone
    CHECK(qt.statistics().max_depth <= s.allowed_level());
  }
}

TEST_CASE("experiments, section 7 finding: Lemma 5 as stated is broken by a wide cone (d > 0)", "[experiments][section7]") {
  // The Sandia fork has two acute corners of 87.24 degrees inside one
  // quadrant: two-edge cases with cone width d' = 20.7 at distance 1, so
  // d = floor(log2(d' / sqrt 2)) = 3 and Lemma 5 as stated allows quads no
  // smaller than min(2^(d-b), 2^(d+f)) = 2^-13, while the vertex condition
  // alone needs 2^-b = 2^-16 (b = 16). Lemma 5 can only weaken Lemma 4's
  // bound: with d capped at 0 the fork is within it.
  const Polygonal_domain_2<> d(nonobtuse::read_domain_file(nonobtuse::test::domain_path("burkardt_p13_sandia_fork.poly")),
                               [] {
                                 nonobtuse::Domain_options o;
                                 o.precision = 16;
                                 return o;
                               }());
  const Section7_bounds s = section7_bounds(d.grid());
  REQUIRE(s.theta_vertices == 2);
  CHECK(s.b == 16);
  CHECK(s.d == 3);
  CHECK(s.lemma5_level == 13);
  const nonobtuse::Quadtree_2 qt(d);
  CHECK(qt.statistics().max_depth == 16);
  CHECK(qt.statistics().max_depth > s.lemma5_level);         // as stated: broken
  CHECK(qt.statistics().max_depth <= s.lemma5_capped_level);  // capped: within
}
