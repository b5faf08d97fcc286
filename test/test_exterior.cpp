// Paper section 4, Theorem 1 generalised (doc/exterior.md): children are
// classified from the parent's border alone, with several rings, contacts at
// corners and along sides, the anchor on the curve, and no contact at all.
#include "support/domain_table.h"
#include "support/make_domain.h"
#include "support/quadtree_checks.h"
#include "support/random_domains.h"

#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/quadtree/corner_class.h>

#include <catch2/catch.hpp>

using namespace nonobtuse;

namespace {
void check_domain(const Raw_domain& raw, std::size_t min_exterior = 0) {
  const Polygonal_domain_2<> domain(raw);
  const Quadtree_2 qt(domain);
  const auto r = test::check_quadtree(qt);
  INFO(r.why);
  CHECK(r.ok);
  CHECK(qt.statistics().exterior >= min_exterior);
}
}  // namespace

TEST_CASE("section 4: a domain equal to the root square is one interior leaf", "[exterior]") {
  const Polygonal_domain_2<> domain(test::make_domain({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}));
  const Quadtree_2 qt(domain);
  REQUIRE(qt.statistics().leaves == 1);
  CHECK(qt.node(Quadtree_2::root()).cls == Quad_class::interior);
}

TEST_CASE("section 4: a hole strictly inside one quad (no contact on its border) carries the border class down",
          "[exterior]") {
  // The hole [9,10]x[9,10] lies strictly inside the level-2 quad [8,16]^2 of
  // the root [0,32]^2 (corner of the first-level split far away).
  check_domain(test::make_domain({{{0, 0}, {32, 0}, {32, 32}, {0, 32}}, {{9, 9}, {9, 10}, {10, 10}, {10, 9}}}), 1);
  // Same with the outer ring clockwise and the hole counter-clockwise.
  check_domain(test::make_domain({{{0, 0}, {0, 32}, {32, 32}, {32, 0}}, {{9, 9}, {10, 9}, {10, 10}, {9, 10}}}), 1);
}

TEST_CASE("section 4: contacts through corners and along sides", "[exterior]") {
  // A diamond whose vertices sit on quad corners and midpoints: edges pass
  // exactly through corners of many quads.
  // Extra collinear vertices at (8,8) and (24,24) force level-2 quads whose
  // corner touches the curve: [0,8]^2 is exterior, touching it at (8,8) only.
  check_domain(test::make_domain({{{16, 0}, {32, 16}, {24, 24}, {16, 32}, {0, 16}, {8, 8}}}), 2);
  // An L-shape with edges along grid lines and a diagonal notch.
  check_domain(test::make_domain({{{0, 0}, {32, 0}, {32, 8}, {16, 8}, {8, 16}, {8, 32}, {0, 32}}}), 4);
  // Two polygons, one an island inside the other's hole, all touching grid lines.
  check_domain(test::make_domain({{{0, 0}, {32, 0}, {32, 32}, {0, 32}}, {{8, 8}, {24, 8}, {24, 24}, {8, 24}}}), 1);
  Raw_domain island = test::make_domain({{{0, 0}, {32, 0}, {32, 32}, {0, 32}},
                                         {{8, 8}, {24, 8}, {24, 24}, {8, 24}},
                                         {{12, 12}, {20, 12}, {20, 20}, {12, 20}}},
                                        false);
  island.hole_points.push_back({Rational(10), Rational(10)});
  check_domain(island, 4);
}

TEST_CASE("section 4: the anchor on the curve: a child next to a vertex at the parent's corner", "[exterior]") {
  // A triangle with its vertices at quad corners; children whose anchor is a
  // vertex are classified from the domain sector at that vertex.
  // The collinear vertex (16,0) forces the root to split.
  const Raw_domain raw = test::make_domain({{{0, 0}, {16, 0}, {32, 0}, {0, 32}}});
  const Polygonal_domain_2<> domain(raw);
  const Quadtree_2 qt(domain);
  const auto r = test::check_quadtree(qt);
  INFO(r.why);
  CHECK(r.ok);
  REQUIRE(!qt.node(Quadtree_2::root()).is_leaf());
  // The upper-right quadrant of the root lies beyond the hypotenuse: exterior.
  const std::int32_t ur = qt.node(Quadtree_2::root()).first_child + 3;
  CHECK(qt.node(ur).cls == Quad_class::exterior);
  const std::int32_t ll = qt.node(Quadtree_2::root()).first_child + 0;
  CHECK(qt.node(ll).cls == Quad_class::interior);
}

TEST_CASE("section 4: the anchor test at the deepest supported level (61)", "[exterior]") {
  // A vertex 2^-61 from the root corner forces quads of level 61, whose
  // anchors lie on the curve; the sector direction must point into the child.
  Raw_domain raw;
  raw.source = "deep";
  Raw_ring r;
  const Rational tiny = internal::power_of_two(-61);
  r.points = {{Rational(0), Rational(0)}, {tiny, Rational(0)}, {Rational(1), ratio(1, 2)}, {Rational(0), Rational(1)}};
  r.labels = {"v0", "v1", "v2", "v3"};
  raw.rings.push_back(r);
  Domain_options opt;
  opt.max_depth = max_supported_depth;
  const Polygonal_domain_2<> domain(raw, opt);
  const Quadtree_2 qt(domain);
  CHECK(qt.statistics().max_depth == 61);
  const auto res = test::check_quadtree(qt);
  INFO(res.why);
  CHECK(res.ok);
}

TEST_CASE("section 4: the integer border walk agrees with the rational one on every child and corner", "[exterior]") {
  // border_walk.h decides Theorem 1's walk with 128-bit integers; the
  // rational reference (exterior_test.h) is the definition; the O(1) class of
  // a touched child and a corner's class read from the tree
  // (corner_class_from_tree) must agree too. Every child of
  // every boundary quad, and every corner of it off the curve, of 200 random
  // domains with holes and of a snapped shared domain.
  std::size_t children = 0, corners = 0, touched = 0, known_corners = 0;
  auto compare = [&](const Quadtree_2& qt) {
    const Grid_domain& g = qt.domain();
    const auto node_of = [&qt](std::int32_t id) -> const Quad_node& { return qt.node(id); };
    for (std::size_t i = 0; i < qt.number_of_nodes(); ++i) {
      const Quad_node& p = qt.node(std::int32_t(i));
      if (p.freed || p.is_leaf() || p.cls != Quad_class::boundary) continue;
      const std::vector<std::int32_t> edges(p.edges.begin(), p.edges.end());
      for (int k = 0; k < 4; ++k) {
        const Quad_node& q = qt.node(p.first_child + k);
        if (q.proper_edges == 0) {
          INFO(qt.describe_cell(q.cell()));
          const Quad_class want = internal::non_boundary_child_class_rational(p.cell(), p.border_class, g, edges, q.cell());
          REQUIRE(internal::non_boundary_child_class(p.cell(), p.border_class, g, edges, q.cell()) == want);
          ++children;
          // Every edge touching the child decides alone (touched_quad_class), vertex or not.
          for (std::int32_t e : q.edges) {
            REQUIRE(internal::touched_quad_class(g, e, q.cell()) == want);
            ++touched;
          }
        }
        bool on_curve = false;
        for (std::int32_t e : edges)
          on_curve |= on_segment(g.edges[std::size_t(e)].source, g.edges[std::size_t(e)].target, p.cell().corner(k));
        if (on_curve) continue;
        INFO(qt.describe_cell(p.cell()) << " corner " << k);
        const Quad_class want = internal::border_point_class_rational(p.cell(), p.border_class, g, edges, k);
        REQUIRE(internal::border_point_class(p.cell(), p.border_class, g, edges, k) == want);
        ++corners;
        // The corner's class read from the quads around it, when one of them is not a boundary quad.
        const Quad_class known = internal::corner_class_from_tree(node_of, std::int32_t(i), k);
        if (known != Quad_class::boundary) {
          REQUIRE(known == want);
          ++known_corners;
        }
      }
    }
  };
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Raw_domain raw = test::random_domain(seed);
    INFO(test::describe(raw));
    const Polygonal_domain_2<> domain(raw);
    compare(Quadtree_2(domain));
  }
  Domain_options opt;
  opt.precision = 12;
  const Polygonal_domain_2<> lake(read_domain_file(test::domain_path("ne50_lake_superior.poly")), opt);
  compare(Quadtree_2(lake));
  CHECK(children > 10000);
  CHECK(corners > 10000);
  CHECK(touched > 1000);
  CHECK(known_corners > corners / 2);
}
