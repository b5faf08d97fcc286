// Mesh_vertices (internal/mesh/mesh_vertices.h), the compact exact vertex
// layout of Exact_mesh_2: grid points as two int64, other points in a
// fixed-width rational form or as GMP rationals. Every point read back is
// the exact value stored, whichever form holds it.
#include "support/random_domains.h"

#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/mesh/mesh_vertices.h>

#include <catch2/catch.hpp>

#include <limits>
#include <vector>

using namespace nonobtuse;

namespace {
// A frame as the mesher builds one: root corner (-256, 5/8), side 2^9, so a
// grid unit is 2^(9 - 62).
const Rational origin_x(-256), origin_y(Rational(5) / 8);
constexpr long unit = 9 - grid_bits;

/// origin + g * 2^unit, by plain rational arithmetic (the reference).
Rational world_coordinate(const Rational& g, const Rational& origin) {
  return origin + g * internal::power_of_two(unit);
}
Rational_point world(const Rational& gx, const Rational& gy) {
  return {world_coordinate(gx, origin_x), world_coordinate(gy, origin_y)};
}
Rational big(long shift) { return internal::power_of_two(shift); }
}  // namespace

TEST_CASE("Mesh_vertices: grid points, fixed-width and GMP rationals read back exactly", "[mesh][vertices]") {
  Mesh_vertices v(origin_x, origin_y, unit);
  std::vector<Rational_point> expected;
  auto add = [&](const Rational_point& w) {
    v.push_back(w);
    expected.push_back(w);
  };
  // Grid points, including both ends of the 62-bit grid, pushed as grid points and as world points.
  const std::int64_t top = std::int64_t(1) << grid_bits;
  for (Grid_point g : {Grid_point{0, 0}, Grid_point{top, top}, Grid_point{12345, top - 7}, Grid_point{top / 3, 1}}) {
    v.push_grid(g);
    expected.push_back(world(Rational(g.x), Rational(g.y)));
    add(world(Rational(g.x), Rational(g.y)));
  }
  // Not grid points, fitting the fixed-width form: a third, a negative
  // numerator (left of the root corner), a 125-bit numerator, the largest
  // 64-bit denominator, one coordinate on the grid and the other not.
  const Rational third = Rational(1) / 3;
  add(world(third, Rational(7)));
  add(world(Rational(-5) / 7, Rational(top) + Rational(1) / 2));
  add(world((big(125) - 1) / 3, -(big(124) + 1) / 5));
  add(world(Rational(1) / (big(64) - 1), Rational(3)));
  add(world(big(70), Rational(1)));  // an integer beyond int64: not a grid point
  // Too large for it: GMP rationals.
  add(world(Rational(1) / (big(64) + 1), Rational(0)));
  add(world((big(130) + 1) / 3, Rational(1) / 2));

  REQUIRE(v.size() == expected.size());
  CHECK(v.number_of_compact_points() == 5);
  CHECK(v.number_of_gmp_points() == 2);
  for (std::size_t i = 0; i < v.size(); ++i) {
    CHECK(v[i] == expected[i]);
    CHECK(v.is_grid(i) == (i < 8));
  }
  CHECK(v.grid_point(3) == Grid_point{top, top});
  CHECK(v.grid_point(7) == Grid_point{top / 3, 1});  // the world point was recognised as a grid point
  CHECK(v.to_vector() == expected);
  CHECK(std::vector<Rational_point>(v.begin(), v.end()) == expected);

  // The same points under the default frame (unit 1 at the origin) compare equal.
  const Mesh_vertices plain(expected);
  CHECK(plain == v);
  Mesh_vertices changed = v;
  changed.set(9, expected[0]);
  CHECK(changed != v);
  CHECK(changed[9] == expected[0]);
  CHECK(changed.is_grid(9));
  changed.resize(3);
  CHECK(changed.to_vector() == std::vector<Rational_point>(expected.begin(), expected.begin() + 3));
}

TEST_CASE("Mesh_vertices: a mesher's vertices are mostly grid points and equal their rationals", "[mesh][vertices]") {
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const Polygonal_domain_2<> domain(test::random_domain(seed));
    const Quadtree_mesher_2 mesher(domain);
    const Mesh_vertices& v = mesher.mesh().vertices;
    std::size_t grid = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v.is_grid(i)) continue;
      ++grid;
      REQUIRE(v[i] == domain.frame().world(v.grid_point(i)));
    }
    CHECK(grid + v.number_of_compact_points() + v.number_of_gmp_points() == v.size());
    CHECK(2 * grid > v.size());
    // Rebuilt from plain rationals under the mesher's frame: the same layout decisions.
    Mesh_vertices again = v.empty_copy();
    for (const Rational_point& p : v) again.push_back(p);
    REQUIRE(again == v);
    CHECK(again.number_of_compact_points() == v.number_of_compact_points());
  }
}

TEST_CASE("Mesh_vertices: one stored form per point, with one grid coordinate or none", "[mesh][vertices]") {
  // Points in grid units: x an int64 and y not (an input edge crossing a
  // vertical grid line), the mirror case, both fractions, and an integer x
  // beyond int64 (so not the one-integer form) with a fractional y.
  const Rational third = Rational(1) / 3;
  const std::vector<std::pair<Rational, Rational>> points = {
      {Rational(7), third}, {third, Rational(7)}, {-(big(124) + 1) / 5, Rational(12)},
      {third, Rational(2) / 3}, {big(70), third}, {Rational(7), Rational(2) / 3}};
  Mesh_vertices v(origin_x, origin_y, unit);
  for (const auto& [gx, gy] : points) {
    v.push_back(world(gx, gy));  // from world coordinates
    v.push_grid_units({gx, gy});  // from grid units: the same form
  }
  REQUIRE(v.size() == 2 * points.size());
  // Given in the fixed-width form (the mesher's chunks, without GMP): the same form again.
  Mesh_vertices f(origin_x, origin_y, unit);
  for (std::size_t k = 0; k < points.size(); ++k) {
    Mesh_vertices::Fixed_width_point p;
    REQUIRE(Mesh_vertices::to_fixed_width(points[k].first, p.nx, p.dx));
    REQUIRE(Mesh_vertices::to_fixed_width(points[k].second, p.ny, p.dy));
    f.push_fixed_width(p);
    f.push_grid_units({points[k].first, points[k].second});
    CHECK(f[2 * k] == v[2 * k]);
    CHECK(f.same_point(2 * k, 2 * k + 1));
    CHECK(f.stored_hash(2 * k) == v.stored_hash(2 * k));
  }
  CHECK(f == v);
  Mesh_vertices::Fixed_width_point grid{Int128(5), Int128(-3), 1, 1};  // both integers: a grid point
  f.push_fixed_width(grid);
  CHECK(f.is_grid(f.size() - 1));
  CHECK(f.grid_point(f.size() - 1) == Grid_point{5, -3});
  CHECK(v.number_of_compact_points() == v.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::size_t a = 2 * k, b = 2 * k + 1;
    CHECK(v[a] == world(points[k].first, points[k].second));
    CHECK(v[b] == v[a]);
    CHECK(v.same_point(a, b));
    CHECK(v.stored_hash(a) == v.stored_hash(b));
    // The fixed-width reading is the coordinate in lowest terms.
    for (int c = 0; c < 2; ++c) {
      Int128 n;
      std::uint64_t d;
      REQUIRE(v.fixed_coordinate(a, c, n, d));
      const Rational expected = c == 0 ? points[k].first : points[k].second;
      CHECK(Mesh_vertices::from_fixed_width(n, d) == expected);
      CHECK(d == expected.get_den().get_ui());
    }
    for (std::size_t j = 0; j < points.size(); ++j)
      if (j != k) CHECK_FALSE(v.same_point(a, 2 * j));
  }
  // Popping takes the last point off its own store: what is left reads back.
  Mesh_vertices w(origin_x, origin_y, unit);
  for (const auto& [gx, gy] : points) w.push_grid_units({gx, gy});
  w.pop_back();
  w.pop_back();
  w.push_grid_units({Rational(9), Rational(1) / 5});
  REQUIRE(w.size() == points.size() - 1);
  for (std::size_t k = 0; k + 2 < points.size(); ++k) CHECK(w[k] == world(points[k].first, points[k].second));
  CHECK(w[points.size() - 2] == world(Rational(9), Rational(1) / 5));
  CHECK(w.number_of_compact_points() == w.size());
}

TEST_CASE("Mesh_vertices: a leaf's origin of a fixed-width point is the rational rule's", "[mesh][vertices]") {
  // Every non-grid point the boundary leaves emit: origin_in_leaf on its
  // fixed-width form (128-bit integers) against the GMP rationals.
  std::size_t crossings = 0, others = 0;
  const internal::Grid_point_set no_input_vertices;  // only grid points can be input vertices
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    const Polygonal_domain_2<> domain(test::random_domain(seed));
    const Quadtree_mesher_2 mesher(domain);
    const Quadtree_2& qt = mesher.quadtree();
    for (std::int32_t n : qt.leaves()) {
      const Quad_node& q = qt.node(n);
      if (!q.in_domain() || q.cls == Quad_class::interior) continue;
      for (const auto& t : internal::cases::triangulate_leaf_in_case_numbers(qt, n, false).triangles)
        for (const auto& p : t.v) {
          const Rational_point r = internal::to_rational_point(p);
          if (r.x.get_den() == 1 && r.y.get_den() == 1) continue;
          Mesh_vertices::Fixed_width_point f;
          REQUIRE(Mesh_vertices::to_fixed_width(r.x, f.nx, f.dx));
          REQUIRE(Mesh_vertices::to_fixed_width(r.y, f.ny, f.dy));
          const Vertex_origin::Kind k = internal::origin_in_leaf(qt, no_input_vertices, q, r);
          REQUIRE(internal::origin_in_leaf(qt, no_input_vertices, q, f) == k);
          (k == Vertex_origin::edge_crossing ? crossings : others) += 1;
        }
    }
  }
  CHECK(crossings > 0);  // both answers were met
  CHECK(others > 0);
}

TEST_CASE("Mesh_vertices: int64 coordinates in the slots' tag range read back exactly, in one form", "[mesh][vertices]") {
  // A slot whose x lies in [INT64_MIN, -2^62) names a non-grid
  // entry, so integer points with a coordinate there are kept in the
  // fixed-width form: pushed as a grid point, a world point or a
  // fixed-width point, each is the same form and reads back exactly.
  const std::int64_t low = std::numeric_limits<std::int64_t>::min();
  const std::vector<Grid_point> points = {{low, 0},          {low + 5, low + 6}, {3, low},
                                          {low + (std::int64_t(1) << 62) - 1, 7}};
  Mesh_vertices v;  // unit 1 at the origin: every int64 pair is an integer point
  for (const Grid_point& g : points) {
    const Rational_point w{Rational(static_cast<long>(g.x)), Rational(static_cast<long>(g.y))};
    v.push_grid(g);
    v.push_back(w);
    Mesh_vertices::Fixed_width_point f{Int128(g.x), Int128(g.y), 1, 1};
    v.push_fixed_width(f);
    const std::size_t a = v.size() - 3;
    for (std::size_t i = a; i < a + 3; ++i) {
      CHECK_FALSE(v.is_grid(i));
      CHECK(v[i] == w);
      CHECK(v.same_point(a, i));
      CHECK(v.stored_hash(a) == v.stored_hash(i));
      Int128 n = 0;
      std::uint64_t d = 0;
      REQUIRE(v.fixed_coordinate(i, 0, n, d));
      CHECK((n == Int128(g.x) && d == 1));
      REQUIRE(v.fixed_coordinate(i, 1, n, d));
      CHECK((n == Int128(g.y) && d == 1));
    }
  }
  // The first integer above the range is a grid point again.
  v.push_grid(Grid_point{low + (std::int64_t(1) << 62), 1});
  CHECK(v.is_grid(v.size() - 1));
  // A crossing whose integer coordinate lies in the range, next to GMP and compact points.
  const Rational third = Rational(1) / 3;
  v.push_back({Rational(static_cast<long>(low + 3)), third});
  v.push_back({third, Rational(2) / 7});
  v.push_back({Rational(1) / (big(64) + 1), Rational(static_cast<long>(low))});
  const std::size_t n = v.size();
  CHECK(v[n - 3] == Rational_point{Rational(static_cast<long>(low + 3)), third});
  CHECK(v[n - 2] == Rational_point{third, Rational(2) / 7});
  CHECK(v[n - 1] == Rational_point{Rational(1) / (big(64) + 1), Rational(static_cast<long>(low))});
  CHECK(v.number_of_gmp_points() == 1);
  CHECK_FALSE(v.same_point(n - 3, n - 2));
  CHECK_FALSE(v.same_point(n - 1, n - 2));
  CHECK(v.compare_coordinate(n - 3, n - 2, 0) == -1);
  CHECK(v.compare_coordinate(n - 1, n - 2, 1) == -1);
  // Crossings whose denominator sits in the tag (below 2^27) or in the entry, on both sides of the limit.
  Mesh_vertices w(origin_x, origin_y, unit);
  const std::int64_t top = std::int64_t(1) << grid_bits;
  const std::vector<Rational> fractions = {Rational(top - 1) / ((std::int64_t(1) << 27) - 1),
                                           Rational(top - 1) / (std::int64_t(1) << 27), Rational(-5) / 3,
                                           (big(125) - 1) / ((std::int64_t(1) << 27) - 3)};
  for (const Rational& q : fractions) {
    w.push_grid_units({Rational(11), q});
    w.push_grid_units({q, Rational(-4)});
    Mesh_vertices::Fixed_width_point f;
    REQUIRE(Mesh_vertices::to_fixed_width(q, f.nx, f.dx));
    f.ny = -4, f.dy = 1;
    w.push_fixed_width(f);
  }
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    CHECK(w[3 * k] == world(Rational(11), fractions[k]));
    CHECK(w[3 * k + 1] == world(fractions[k], Rational(-4)));
    CHECK(w.same_point(3 * k + 1, 3 * k + 2));
    CHECK_FALSE(w.same_point(3 * k, 3 * k + 1));
    Int128 num = 0;
    std::uint64_t den = 0;
    REQUIRE(w.fixed_coordinate(3 * k, 1, num, den));
    CHECK(Mesh_vertices::from_fixed_width(num, den) == fractions[k]);
  }
  CHECK(w.number_of_compact_points() == w.size());
  w.pop_back();
  w.pop_back();
  w.pop_back();
  w.push_grid_units({Rational(2), Rational(1) / 9});
  CHECK(w[w.size() - 1] == world(Rational(2), Rational(1) / 9));
  CHECK(w[w.size() - 2] == world(fractions[2], Rational(-4)));
}

TEST_CASE("Mesh_vertices: vertices written in place are stored as pushed ones, and unset gives the entry back", "[mesh][vertices]") {
  // The chunk merge (leaf_chunk.h) sizes the store first, then writes the
  // non-grid points in vertex order with set_*, a grid point straight into
  // its slot, and undoes a vertex it finds already in the mesh.
  const Rational third = Rational(1) / 3;
  const Mesh_vertices::Fixed_width_point crossing{Int128(7), Int128(2), 3, 1}, compact{Int128(1), Int128(5), 3, 7};
  const Rational_point gmp{Rational(1) / (big(64) + 1), third};  // in grid units: no fixed-width form
  const std::int64_t low = std::numeric_limits<std::int64_t>::min();
  Mesh_vertices pushed(origin_x, origin_y, unit), placed(origin_x, origin_y, unit);
  pushed.push_grid({4, 5});
  pushed.push_fixed_width(crossing);
  pushed.push_grid({low, 1});  // a tag value: not stored as itself
  pushed.push_grid_units(gmp);
  pushed.push_fixed_width(compact);
  pushed.push_grid({6, 7});

  placed.resize(7);
  placed.grid_slots()[0] = Grid_point{4, 5};
  REQUIRE(Mesh_vertices::stored_as_itself({4, 5}));
  REQUIRE_FALSE(Mesh_vertices::stored_as_itself({low, 1}));
  placed.set_fixed_width(1, crossing);
  placed.set_grid(2, {low, 1});
  placed.set_grid_units(3, gmp);
  placed.set_fixed_width(4, compact);
  // The same point again, as a merge meets one found in the mesh: given
  // back, and the next vertex takes its place.
  const std::size_t compact_before = placed.number_of_compact_points();
  placed.set_fixed_width(5, compact);
  REQUIRE(placed.number_of_compact_points() == compact_before + 1);
  placed.unset(5);
  REQUIRE(placed.number_of_compact_points() == compact_before);
  REQUIRE(placed[5] == Rational_point{origin_x, origin_y});  // (0, 0) again
  placed.grid_slots()[5] = Grid_point{6, 7};
  placed.resize(6);

  REQUIRE(placed == pushed);
  REQUIRE(placed.number_of_compact_points() == pushed.number_of_compact_points());
  REQUIRE(placed.number_of_gmp_points() == pushed.number_of_gmp_points());
  for (std::size_t i = 0; i < pushed.size(); ++i) {
    CHECK(placed.is_grid(i) == pushed.is_grid(i));
    CHECK(placed.stored_hash(i) == pushed.stored_hash(i));
  }
  CHECK(placed[1] == world(Rational(7) / 3, Rational(2)));
  CHECK(placed[2] == world(Rational(static_cast<long>(low)), Rational(1)));
}
