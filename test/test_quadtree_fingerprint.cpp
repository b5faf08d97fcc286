// The quadtree build is deterministic and speed work on it must not change
// it: golden fingerprints (internal/quadtree/tree_fingerprint.h: every node's
// cell, class, kind, border class, split origin and edge lists in depth-first
// order) of the trees of a few shared domains, recorded from the build before
// the issue 9 speed work. (test_quadtree_domains.cpp checks the same trees
// against the exact oracles.)
#include "support/domain_table.h"

#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/quadtree/segment_box.h>
#include <nonobtuse/internal/quadtree/tree_fingerprint.h>
#include <nonobtuse/io/read_domain.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <string>

using namespace nonobtuse;

TEST_CASE("quadtree sections 3-4: the build's tree is unchanged (golden fingerprints)", "[quadtree][fingerprint]") {
  struct Golden {
    const char* file;
    int precision;
    std::size_t leaves;
    std::uint64_t fingerprint;
  };
  const Golden golden[] = {
      {"ne50_lake_superior.poly", 16, 36583, 0x3abb59a5e47b48e2ull},
      {"p2t_bird.poly", 16, 26296, 0x9f3e969b1c57a5e4ull},
      {"naca0012.poly", 16, 12328, 0x94ec1b3ab4d5a4f1ull},
      {"burkardt_p13_sandia_fork.poly", 16, 8995, 0x5998b8cd094c51beull},
  };
  for (const Golden& g : golden) {
    INFO(g.file);
    Domain_options opt;
    opt.precision = g.precision;
    const Polygonal_domain_2<> domain(read_domain_file(test::domain_path(g.file)), opt);
    const Quadtree_2 qt(domain);
    CHECK(qt.statistics().leaves == g.leaves);
    CHECK(internal::tree_fingerprint(qt) == g.fingerprint);
  }
}

TEST_CASE("quadtree section 3: a split's edge contacts for four children agree with box_contact", "[quadtree][cells]") {
  // Small cells with endpoints on and around their 3 x 3 corner grid (every
  // touching case: corners, stretches along sides), and level-1 cells with
  // endpoints anywhere on the 62-bit grid (the determinants near 2^125).
  std::mt19937_64 rng(9);
  std::size_t seen[3] = {0, 0, 0};
  for (int round = 0; round < 20000; ++round) {
    const bool small = round % 2 == 0;
    const Cell c = small ? Cell{60, std::int64_t(rng() % 8), std::int64_t(rng() % 8)}
                         : Cell{1, std::int64_t(rng() % 2), std::int64_t(rng() % 2)};
    auto coordinate = [&](std::int64_t lo) {
      return small ? lo - 2 + std::int64_t(rng() % 9) : std::int64_t(rng() >> 2);  // [0, 2^62)
    };
    const Grid_point p{coordinate(c.xmin()), coordinate(c.ymin())}, q{coordinate(c.xmin()), coordinate(c.ymin())};
    if (p == q) continue;
    std::uint8_t contact[4];
    internal::child_box_contacts(c, p, q, contact);
    for (int i = 0; i < 4; ++i) {
      const int expected = internal::box_contact(c.child(i), p, q);
      INFO("cell level " << c.level << " (" << c.ix << ", " << c.iy << ") child " << i << " segment (" << p.x << ", "
                         << p.y << ") - (" << q.x << ", " << q.y << ")");
      REQUIRE(int(contact[i]) == expected);
      ++seen[expected];
    }
  }
  CHECK(seen[0] > 1000);
  CHECK(seen[1] > 1000);
  CHECK(seen[2] > 1000);
}
