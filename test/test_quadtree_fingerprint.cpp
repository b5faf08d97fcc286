// The quadtree build is deterministic and speed work on it must not change
// it: golden fingerprints (internal/quadtree/tree_fingerprint.h: every node's
// cell, class, kind, border class, split origin and edge lists in depth-first
// order) of the trees of a few shared domains, recorded from the build before
// the issue 9 speed work. (test_quadtree_domains.cpp checks the same trees
// against the exact oracles.)
#include "support/domain_table.h"

#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/quadtree/segment_box.h>
#include <nonobtuse/internal/quadtree/size_estimate.h>
#include <nonobtuse/internal/quadtree/tree_fingerprint.h>
#include <nonobtuse/io/read_domain.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <tuple>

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

TEST_CASE("quadtree sections 3-4: the tree is the same for 1, 2 and 3 build threads", "[quadtree][fingerprint]") {
  // Node by node (ids, links, cells, classes, edge lists), the statistics
  // (border walks included: the parallel levels ask the tree again with what
  // a sequential build saw) and the fingerprint. Greenland's deep levels have
  // tens of thousands of nodes, so they run on the threads in many chunks.
  for (const char* file : {"ne50_greenland.poly", "ne50_lake_superior.poly", "p2t_bird.poly"}) {
    INFO(file);
    Domain_options opt;
    opt.precision = 16;
    const Polygonal_domain_2<> domain(read_domain_file(test::domain_path(file)), opt);
    const Quadtree_2 one(domain, Resource_limits{}, 1);
    for (int threads : {2, 3}) {
      INFO("threads " << threads);
      const Quadtree_2 qt(domain, Resource_limits{}, threads);
      REQUIRE(qt.number_of_nodes() == one.number_of_nodes());
      std::size_t differing = 0;
      for (std::int32_t i = 0; i < std::int32_t(qt.number_of_nodes()); ++i) {
        const Quad_node &a = one.node(i), &b = qt.node(i);
        const bool same = a.cell() == b.cell() && a.parent == b.parent && a.first_child == b.first_child &&
                          a.cls == b.cls && a.kind == b.kind && a.border_class == b.border_class &&
                          a.split_origin == b.split_origin && a.proper_edges == b.proper_edges &&
                          std::equal(a.edges.begin(), a.edges.end(), b.edges.begin(), b.edges.end());
        differing += same ? 0 : 1;
      }
      CHECK(differing == 0);
      const Quadtree_statistics &s = one.statistics(), &t = qt.statistics();
      CHECK(t.leaves_per_level == s.leaves_per_level);
      CHECK(t.leaves == s.leaves);
      CHECK(t.exterior == s.exterior);
      CHECK(t.two_edge == s.two_edge);
      CHECK(t.vertex_splits == s.vertex_splits);
      CHECK(t.edge_splits == s.edge_splits);
      CHECK(t.balance_splits == s.balance_splits);
      CHECK(t.border_walks == s.border_walks);
      CHECK(internal::tree_fingerprint(qt) == internal::tree_fingerprint(one));
    }
    CHECK(one.statistics().border_walks > 0);
  }
}

TEST_CASE("quadtree: a leaf limit reached in a parallel level names the node a sequential build stops at",
          "[quadtree][fingerprint]") {
  Domain_options opt;
  opt.precision = 16;
  // Estimated at 399 leaves, its vertex and edge conditions alone make 7942:
  // the limit passes the estimate and stops the build in its deep levels.
  const Polygonal_domain_2<> domain(read_domain_file(test::domain_path("p2t_deadly_quad.poly")), opt);
  Resource_limits limits;
  limits.max_leaves = 5000;
  auto message = [&](int threads) {
    try {
      const Quadtree_2 qt(domain, limits, threads);
    } catch (const Leaf_limit_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string one = message(1);
  CHECK(one.find("vertex or edge condition") != std::string::npos);
  CHECK(message(2) == one);
  CHECK(message(3) == one);
}

TEST_CASE("size estimate: the vertex chains' cells by Morton order equal a set of every chain's cells",
          "[quadtree][estimate]") {
  // Vertices in clusters (chains sharing deep cells), on the root's upper and
  // right sides (the last cell of a level), repeated, and at depth 0.
  std::mt19937_64 rng(12);
  const std::int64_t side = std::int64_t(1) << grid_bits;
  for (int round = 0; round < 200; ++round) {
    Grid_domain g;
    g.rings.resize(1 + round % 3);
    const int depth = 1 + round % 24;
    const std::int64_t step = side >> depth;
    const std::int64_t cx = std::int64_t(rng() % (std::uint64_t(1) << depth)) * step;
    const std::int64_t cy = std::int64_t(rng() % (std::uint64_t(1) << depth)) * step;
    for (Grid_ring& r : g.rings)
      for (int i = 0; i < 40; ++i) {
        const int spread = int(rng() % std::uint64_t(depth + 1));
        auto coordinate = [&](std::int64_t c) {
          const std::uint64_t pick = rng() % 16;
          if (pick == 0) return side;
          if (pick == 1) return std::int64_t(0);
          const std::int64_t off = std::int64_t(rng() % (std::uint64_t(1) << spread)) * step;
          return std::min(side, c + off);
        };
        r.points.push_back(Grid_point{coordinate(cx), coordinate(cy)});
        if (i % 7 == 0) r.points.push_back(r.points.back());
      }
    std::set<std::tuple<int, std::int64_t, std::int64_t>> cells;
    for (const Grid_ring& r : g.rings)
      for (const Grid_point& p : r.points) {
        const int k = std::max(internal::coordinate_depth(p.x), internal::coordinate_depth(p.y));
        for (int l = 0; l < k; ++l) {
          const std::int64_t last = (std::int64_t(1) << l) - 1;
          cells.insert({l, std::min(p.x >> (grid_bits - l), last), std::min(p.y >> (grid_bits - l), last)});
        }
      }
    INFO("round " << round);
    REQUIRE(internal::vertex_chain_cells(g) == double(cells.size()));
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
