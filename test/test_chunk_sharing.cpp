// Issue 9: what the ordered merge of the leaf chunks relies on
// (internal/mesh/chunk_sharing.h): the leaves' depth-first order is the
// Z-order of their cells, and the leaves holding a point lie between those
// holding its SW and NE unit cells; the merge's vertex index finds and
// erases exactly (internal/mesh/leaf_chunk.h).
#include "support/domain_table.h"

#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/mesh/leaf_chunk.h>
#include <nonobtuse/io/read_domain.h>

#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <vector>

using namespace nonobtuse;

TEST_CASE("issue 9: leaves in depth-first order are in Z-order, and a point's leaves lie between its SW and NE cells",
          "[parallel][mesh]") {
  Domain_options o;
  o.precision = 16;
  const Polygonal_domain_2<> d(read_domain_file(test::domain_path("burkardt_p08_pie_notch.poly")), o);
  const Quadtree_2 qt(d);
  const std::vector<std::int32_t> leaves = qt.leaves();
  REQUIRE(leaves.size() > 2000);
  std::map<std::int32_t, std::size_t> position;
  for (std::size_t k = 0; k < leaves.size(); ++k) position[leaves[k]] = k;
  auto corner = [&](std::int32_t n) {
    const Cell c = qt.node(n).cell();
    return Grid_point{c.xmin(), c.ymin()};
  };
  using internal::Chunk_sharing;
  for (std::size_t k = 0; k + 1 < leaves.size(); ++k) {
    REQUIRE(Chunk_sharing::z_before(corner(leaves[k]), corner(leaves[k + 1])));
    REQUIRE_FALSE(Chunk_sharing::z_before(corner(leaves[k + 1]), corner(leaves[k])));
  }
  const std::int64_t top = std::int64_t(1) << grid_bits;
  std::size_t checked = 0;
  for (std::size_t k = 0; k < leaves.size(); ++k) {
    const Cell c = qt.node(leaves[k]).cell();
    // Corners, side midpoints and a point strictly inside: every point of the
    // closed cell that a leaf case can emit lies on one of those kinds.
    for (const Grid_point p : {Grid_point{c.xmin(), c.ymin()}, Grid_point{c.xmax(), c.ymax()},
                               Grid_point{c.xmin(), c.ymax()}, Grid_point{c.xmax(), c.ymin()},
                               Grid_point{c.xmin() + c.size() / 2, c.ymin()}, c.center()}) {
      const internal::Unit_cells_around u = internal::unit_cells_around(p);
      if (u.sw.x < 0 || u.sw.y < 0 || u.ne.x >= top || u.ne.y >= top) continue;
      const std::size_t sw = position.at(qt.locate(u.sw)), ne = position.at(qt.locate(u.ne));
      REQUIRE(sw <= k);
      REQUIRE(k <= ne);
      ++checked;
    }
  }
  CHECK(checked > 5 * leaves.size());
  // A fraction's unit cells: floor on both sides; an integer coordinate: the
  // two cells it bounds; left of the root: outside (a negative coordinate).
  const internal::Unit_cells_around f =
      internal::unit_cells_around(internal::Fixed_width_point{Int128(7), Int128(12), 2, 1});
  CHECK(f.sw == Grid_point{3, 11});
  CHECK(f.ne == Grid_point{3, 12});
  const internal::Unit_cells_around g =
      internal::unit_cells_around(internal::Fixed_width_point{Int128(-7), Int128(12), 2, 1});
  CHECK(g.sw.x < 0);
  CHECK(g.ne.x < 0);
}

TEST_CASE("issue 9: the merge's vertex index finds, adds and erases vertices exactly", "[parallel][mesh]") {
  Mesh_vertices v;
  internal::Mesh_vertex_index index(v, 16);
  std::mt19937_64 rng(9);
  std::vector<Grid_point> points;
  for (int i = 0; i < 3000; ++i) points.push_back({std::int64_t(rng() % 64), std::int64_t(rng() % 64)});
  std::map<std::pair<std::int64_t, std::int64_t>, std::uint32_t> first;  // the reference: point -> first id
  std::vector<std::uint32_t> present;
  for (const Grid_point& g : points) {
    v.push_grid(g);
    const std::uint32_t id = std::uint32_t(v.size() - 1);
    const auto it = first.find({g.x, g.y});
    const std::pair<std::uint32_t, bool> f = index.find(id);
    REQUIRE(f.second == (it == first.end()));
    const std::pair<std::uint32_t, bool> r = index.insert(id);
    REQUIRE(r.second == f.second);
    if (r.second) {
      first[{g.x, g.y}] = id;
      present.push_back(id);
    } else {
      REQUIRE(r.first == it->second);
    }
    // Now and then, erase a third of what is present (backward shift keeps the others findable).
    if (present.size() > 300) {
      for (std::size_t k = 0; k < present.size(); k += 3) {
        const Grid_point e = v.grid_point(present[k]);
        index.erase(present[k]);
        first.erase({e.x, e.y});
      }
      std::vector<std::uint32_t> kept;
      for (std::size_t k = 0; k < present.size(); ++k)
        if (k % 3 != 0) kept.push_back(present[k]);
      present.swap(kept);
      for (std::uint32_t id : present) {
        const std::pair<std::uint32_t, bool> f2 = index.find(id);
        REQUIRE_FALSE(f2.second);
        REQUIRE(f2.first == id);
      }
    }
  }
}
