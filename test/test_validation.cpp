// Ring validation on the integer grid (internal/input/validate_rings.h): every
// error kind named in its message, nesting of valid rings, and the sweep
// against a brute-force O(n^2) oracle on random small-integer configurations,
// where shared x, collinear and touching cases are frequent.
#include <nonobtuse/internal/input/validate_rings.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

using nonobtuse::Domain_error;
using nonobtuse::Grid_point;
using nonobtuse::internal::Ring_nesting;
using Rings = std::vector<std::vector<Grid_point>>;

namespace {

std::string describe(std::size_t r, std::size_t v) { return "vertex " + std::to_string(r) + ":" + std::to_string(v); }

Ring_nesting validate(const Rings& rings) { return nonobtuse::internal::validate_rings(rings, describe); }

std::vector<Grid_point> rectangle(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, bool ccw = true) {
  std::vector<Grid_point> r{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (!ccw) std::reverse(r.begin(), r.end());
  return r;
}

// ---- The oracle: every pair of segments, written independently of the sweep. ----

bool closed_segments_meet(Grid_point a, Grid_point b, Grid_point c, Grid_point d) {
  using nonobtuse::on_segment;
  using nonobtuse::orientation;
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

bool oracle_valid(const Rings& rings) {
  std::set<Grid_point> points;
  std::size_t total = 0;
  for (const auto& ring : rings) {
    if (ring.size() < 3) return false;
    points.insert(ring.begin(), ring.end());
    total += ring.size();
  }
  if (points.size() != total) return false;  // duplicate vertex or zero-length edge
  struct Seg { std::size_t r, i; Grid_point a, b; };
  std::vector<Seg> segs;
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (std::size_t i = 0; i < rings[r].size(); ++i)
      segs.push_back({r, i, rings[r][i], rings[r][(i + 1) % rings[r].size()]});
  for (std::size_t s = 0; s < segs.size(); ++s)
    for (std::size_t t = s + 1; t < segs.size(); ++t) {
      const Seg &g = segs[s], &h = segs[t];
      const std::size_t n = rings[g.r].size();
      if (g.r == h.r && ((g.i + 1) % n == h.i || (h.i + 1) % n == g.i)) {
        // Consecutive: they share one endpoint q; bad iff the other ends leave q the same way.
        const bool g_first = (g.i + 1) % n == h.i;
        const Grid_point q = g_first ? g.b : g.a, u = g_first ? g.a : g.b, w = g_first ? h.b : h.a;
        if (nonobtuse::orientation(q, u, w) == 0 && nonobtuse::dot_sign(q, u, w) > 0) return false;
      } else if (closed_segments_meet(g.a, g.b, h.a, h.b)) {
        return false;
      }
    }
  return true;
}

// Exact crossing number (half-open rule); v must not be on the ring.
bool strictly_inside(Grid_point v, const std::vector<Grid_point>& ring) {
  bool inside = false;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Grid_point p = ring[i], q = ring[(i + 1) % ring.size()];
    if ((p.y > v.y) == (q.y > v.y)) continue;
    const int o = nonobtuse::orientation(p, q, v);
    if (p.y < q.y ? o > 0 : o < 0) inside = !inside;
  }
  return inside;
}

Ring_nesting oracle_nesting(const Rings& rings) {
  const std::size_t n = rings.size();
  std::vector<std::vector<bool>> contains(n, std::vector<bool>(n, false));
  Ring_nesting res{std::vector<int>(n, -1), std::vector<int>(n, 0)};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && strictly_inside(rings[i][0], rings[j])) {
        contains[j][i] = true;
        ++res.depth[i];
      }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (contains[j][i] && res.depth[j] == res.depth[i] - 1) res.parent[i] = int(j);
  return res;
}

}  // namespace

// ---------------------------------------------------------------- error kinds

TEST_CASE("a ring with fewer than 3 vertices is rejected", "[validation]") {
  const Rings rings{rectangle(0, 0, 4, 4), {{5, 5}, {6, 6}}};
  REQUIRE_THROWS_AS(validate(rings), Domain_error);
  REQUIRE_THROWS_WITH(validate(rings), Catch::Contains("ring 1 has fewer than 3 vertices (2)"));
  REQUIRE_THROWS_WITH(validate(Rings{{}}), Catch::Contains("ring 0 has fewer than 3 vertices (0)"));
}

TEST_CASE("a zero-length edge is named with both vertices", "[validation]") {
  const Rings inner{{{0, 0}, {4, 0}, {4, 0}, {4, 4}, {0, 4}}};
  REQUIRE_THROWS_WITH(validate(inner),
                      Catch::Contains("ring 0 has a zero-length edge from vertex 0:1 to vertex 0:2") &&
                          Catch::Contains("grid point (4, 0)"));
  // The closing edge: the first vertex repeated at the end.
  const Rings closed{rectangle(10, 10, 20, 20), {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}}};
  REQUIRE_THROWS_WITH(validate(closed), Catch::Contains("ring 1 has a zero-length edge from vertex 1:4 to vertex 1:0") &&
                                            Catch::Contains("repeated"));
}

TEST_CASE("a duplicate vertex is named twice, in one ring or two", "[validation]") {
  // Two triangles pinched at (2, 2).
  const Rings pinched{{{0, 0}, {2, 2}, {4, 0}, {4, 4}, {2, 2}, {0, 4}}};
  REQUIRE_THROWS_WITH(validate(pinched),
                      Catch::Contains("ring 0 touches itself: duplicate vertex: vertex 0:1 of ring 0 and vertex 0:4 of ring 0") &&
                          Catch::Contains("grid point (2, 2)"));
  const Rings corner{rectangle(0, 0, 2, 2), rectangle(2, 2, 4, 4)};
  REQUIRE_THROWS_WITH(validate(corner),
                      Catch::Contains("rings 0 and 1 touch: duplicate vertex: vertex 0:2 of ring 0 and vertex 1:0 of ring 1"));
}

TEST_CASE("a proper crossing names both segments and the exact point", "[validation]") {
  const Rings bowtie{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}};
  REQUIRE_THROWS_WITH(validate(bowtie), Catch::Contains("ring 0 crosses itself") &&
                                            Catch::Contains("segment from vertex 0:0 to vertex 0:1") &&
                                            Catch::Contains("segment from vertex 0:2 to vertex 0:3") &&
                                            Catch::Contains("cross at grid point (1, 1)"));
  // Off the grid: (3/2, 1/2), given exactly and approximately.
  const Rings thin{{{0, 0}, {3, 1}, {3, 0}, {0, 1}}};
  REQUIRE_THROWS_WITH(validate(thin), Catch::Contains("(3/2, 1/2) in exact rational grid coordinates") &&
                                          Catch::Contains("about (1.5, 0.5)"));
  const Rings two{rectangle(0, 0, 4, 4), rectangle(2, 1, 6, 3, false)};
  REQUIRE_THROWS_WITH(validate(two), Catch::Contains("rings 0 and 1 cross") &&
                                         Catch::Contains("segment from vertex 0:1 to vertex 0:2") &&
                                         Catch::Contains("grid point (4, "));
}

TEST_CASE("a vertex inside another segment (T-junction) is a touch", "[validation]") {
  const Rings two{rectangle(0, 0, 4, 4), {{4, 2}, {6, 1}, {6, 3}}};
  REQUIRE_THROWS_WITH(validate(two), Catch::Contains("rings 0 and 1 touch") &&
                                         Catch::Contains("segment from vertex 0:1 to vertex 0:2") &&
                                         Catch::Contains("touch at vertex 1:0, grid point (4, 2)"));
  // A U whose notch reaches down to its own bottom edge.
  const Rings notch{{{0, 0}, {6, 0}, {6, 4}, {4, 4}, {3, 0}, {2, 4}, {0, 4}}};
  REQUIRE_THROWS_WITH(validate(notch), Catch::Contains("ring 0 touches itself") &&
                                           Catch::Contains("segment from vertex 0:0 to vertex 0:1") &&
                                           Catch::Contains("touch at vertex 0:4, grid point (3, 0)"));
  // The same with a vertical segment touched from the left.
  const Rings vertical{rectangle(4, 0, 8, 6), {{4, 3}, {1, 2}, {1, 5}}};
  REQUIRE_THROWS_WITH(validate(vertical), Catch::Contains("rings 0 and 1 touch") &&
                                              Catch::Contains("segment from vertex 0:3 to vertex 0:0") &&
                                              Catch::Contains("grid point (4, 3)"));
}

TEST_CASE("collinear overlaps are touches, with the shared stretch", "[validation]") {
  // The top of the lower square lies inside the bottom of the upper one.
  const Rings inside{rectangle(0, 2, 4, 6), rectangle(1, 0, 3, 2)};
  REQUIRE_THROWS_WITH(validate(inside), Catch::Contains("rings 0 and 1 touch") &&
                                            Catch::Contains("segment from vertex 0:0 to vertex 0:1") &&
                                            Catch::Contains("segment from vertex 1:2 to vertex 1:3") &&
                                            Catch::Contains("overlap (collinear) from vertex 1:3, grid point (1, 2), "
                                                            "to vertex 1:2, grid point (3, 2)"));
  // Staggered vertical edges: each has one end inside the other.
  const Rings staggered{rectangle(0, 0, 2, 4), rectangle(2, 2, 5, 7)};
  REQUIRE_THROWS_WITH(validate(staggered), Catch::Contains("rings 0 and 1 touch") && Catch::Contains("overlap (collinear)"));
}

TEST_CASE("a ring folding back on itself is an overlap of consecutive segments", "[validation]") {
  const Rings fold{{{0, 0}, {4, 0}, {4, 4}, {4, 2}}};
  REQUIRE_THROWS_WITH(validate(fold), Catch::Contains("ring 0 folds back on itself: consecutive "
                                                      "segment from vertex 0:1 to vertex 0:2 and segment from vertex "
                                                      "0:2 to vertex 0:3 overlap (collinear)"));
  // Folding at the ring's smallest vertex (both edges start there): (3, 1) is on the first edge.
  const Rings spike{{{0, 0}, {6, 2}, {6, 6}, {3, 1}}};
  REQUIRE_THROWS_WITH(validate(spike), Catch::Contains("ring 0 folds back on itself: consecutive "
                                                       "segment from vertex 0:0 to vertex 0:1 and segment from vertex "
                                                       "0:3 to vertex 0:0 overlap (collinear) from vertex 0:0"));
}

TEST_CASE("rings of zero area are caught as overlaps", "[validation]") {
  for (const Rings& flat : {Rings{{{0, 0}, {1, 1}, {2, 2}, {3, 3}}}, Rings{{{0, 0}, {0, 5}, {0, 2}}},
                            Rings{{{0, 0}, {2, 0}, {1, 0}}}, Rings{{{5, 5}, {1, 1}, {3, 3}}},
                            Rings{rectangle(0, 0, 9, 9), {{2, 2}, {4, 3}, {6, 4}}}}) {
    REQUIRE_THROWS_AS(validate(flat), Domain_error);
    REQUIRE_THROWS_WITH(validate(flat), Catch::Contains("overlap (collinear)"));
    REQUIRE_FALSE(oracle_valid(flat));
  }
}

TEST_CASE("an off-grid coordinate is rejected", "[validation]") {
  REQUIRE_THROWS_WITH(validate(Rings{{{0, 0}, {-1, 3}, {4, 4}}}), Catch::Contains("vertex 0:1 is off the grid"));
}

TEST_CASE("exact at the 2^62 bound: one unit decides touch, cross or clear", "[validation]") {
  const std::int64_t g = nonobtuse::grid_size, h = g / 2;
  // The long edge from (0, 0) to (2^62, 2^62 - 2) passes through (2^61, 2^61 - 1).
  // and, at x = 2^61 + 1, 2^-61 below y = 2^61.
  const std::vector<Grid_point> big{{0, 0}, {g, g - 2}, {0, g}};
  auto with_apex = [&](std::int64_t x, std::int64_t y) { return Rings{big, {{x, y}, {x, 1000}, {x + 1000, 1000}}}; };
  REQUIRE_THROWS_WITH(validate(with_apex(h, h - 1)), Catch::Contains("rings 0 and 1 touch") &&
                                                         Catch::Contains("touch at vertex 1:0") &&
                                                         Catch::Contains("which lies inside the first segment"));
  REQUIRE_THROWS_WITH(validate(with_apex(h + 1, h)), Catch::Contains("rings 0 and 1 cross") &&
                                                         Catch::Contains("in exact rational grid coordinates"));
  for (const Rings& clear : {with_apex(h, h - 2), with_apex(h + 1, h - 1)}) {
    REQUIRE(validate(clear).depth == std::vector<int>{0, 0});
    REQUIRE(oracle_valid(clear));
  }
  REQUIRE_FALSE(oracle_valid(with_apex(h + 1, h)));
  // Inside rather than below: a hole.
  const Ring_nesting hole = validate(Rings{big, {{h, h + 2}, {h - 1000, h + 2}, {h - 1000, h + 1000}}});
  REQUIRE(hole.parent == std::vector<int>{-1, 0});
}

// ---------------------------------------------------------------- valid input

TEST_CASE("valid rings are accepted with their nesting", "[validation]") {
  SECTION("squares of either orientation") {
    for (bool ccw : {true, false}) {
      const Ring_nesting n = validate(Rings{rectangle(0, 0, 1, 1, ccw)});
      REQUIRE(n.parent == std::vector<int>{-1});
      REQUIRE(n.depth == std::vector<int>{0});
    }
  }
  SECTION("consecutive collinear vertices") {
    const Rings r{{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}},
                  {{3, 0}, {4, 1}, {5, 2}, {6, 3}, {3, 3}}};
    REQUIRE(validate(r).depth == std::vector<int>{0, 0});
  }
  SECTION("a comb with vertical teeth") {
    std::vector<Grid_point> comb{{0, 0}, {20, 0}};
    for (std::int64_t x = 20; x > 0; x -= 4) {
      comb.push_back({x, 10});
      comb.push_back({x - 2, 10});
      comb.push_back({x - 2, 2});
      comb.push_back({x - 4, 2});
    }
    comb.back() = {0, 10};
    REQUIRE(validate(Rings{comb}).depth == std::vector<int>{0});
  }
  SECTION("an island in a hole, listed inner first, mixed orientations") {
    const Rings r{rectangle(4, 4, 6, 6, false), rectangle(0, 0, 10, 10, false), rectangle(2, 2, 8, 8, false),
                  rectangle(12, 0, 13, 10)};
    const Ring_nesting n = validate(r);
    REQUIRE(n.parent == std::vector<int>{2, -1, 1, -1});
    REQUIRE(n.depth == std::vector<int>{2, 0, 1, 0});
  }
  SECTION("many holes sharing x coordinates, the outer ring last") {
    Rings r;
    const int k = 20;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) r.push_back(rectangle(3 * i + 1, 3 * j + 1, 3 * i + 2, 3 * j + 2, (i + j) % 2 == 0));
    r.push_back(rectangle(0, 0, 3 * k, 3 * k));
    const Ring_nesting n = validate(r);
    for (int i = 0; i < k * k; ++i) {
      REQUIRE(n.parent[i] == k * k);
      REQUIRE(n.depth[i] == 1);
    }
    REQUIRE(n.parent[k * k] == -1);
  }
  SECTION("nested triangles whose smallest vertices are stacked on one vertical line") {
    const Rings r{{{0, 0}, {30, 15}, {0, 30}}, {{0, 5}, {0, 25}, {20, 15}}, {{0, 10}, {10, 15}, {0, 20}}};
    REQUIRE_THROWS_AS(validate(r), Domain_error);  // they share the vertical line x = 0: overlaps
    const Rings s{{{0, 0}, {30, 15}, {0, 30}}, {{1, 5}, {1, 25}, {20, 15}}, {{2, 10}, {10, 15}, {2, 20}}};
    REQUIRE(validate(s).depth == std::vector<int>{0, 1, 2});
    REQUIRE(oracle_nesting(s).depth == std::vector<int>{0, 1, 2});
  }
}

// ---------------------------------------------------------------- sweep vs oracle

namespace {

using Rng = std::mt19937_64;

std::int64_t uniform(Rng& rng, std::int64_t lo, std::int64_t hi) {
  return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
}

// Rings of random points: mostly invalid, every degeneracy represented.
Rings random_points(Rng& rng) {
  const std::int64_t k = uniform(rng, 2, 6);
  Rings r(std::size_t(uniform(rng, 1, 3)));
  for (auto& ring : r) {
    const auto n = uniform(rng, 3, 6);
    for (int i = 0; i < n; ++i) ring.push_back({uniform(rng, 0, k), uniform(rng, 0, k)});
  }
  return r;
}

// Rectangles and triangles, some with extra collinear vertices: often valid and nested,
// often touching.
Rings random_shapes(Rng& rng) {
  const std::int64_t k = uniform(rng, 4, 12);
  Rings r(std::size_t(uniform(rng, 1, 5)));
  for (auto& ring : r) {
    if (uniform(rng, 0, 2) == 0) {
      for (int i = 0; i < 3; ++i) ring.push_back({uniform(rng, 0, k), uniform(rng, 0, k)});
    } else {
      std::int64_t x0 = uniform(rng, 0, k), x1 = uniform(rng, 0, k), y0 = uniform(rng, 0, k), y1 = uniform(rng, 0, k);
      if (x0 > x1) std::swap(x0, x1);
      if (y0 > y1) std::swap(y0, y1);
      for (const Grid_point p : rectangle(x0, y0, x1, y1)) {
        if (!ring.empty() && uniform(rng, 0, 2) == 0) {  // a collinear midpoint when it is on the grid
          const Grid_point q = ring.back();
          if ((q.x + p.x) % 2 == 0 && (q.y + p.y) % 2 == 0) ring.push_back({(q.x + p.x) / 2, (q.y + p.y) / 2});
        }
        ring.push_back(p);
      }
    }
    if (uniform(rng, 0, 1)) std::reverse(ring.begin(), ring.end());
    std::rotate(ring.begin(), ring.begin() + uniform(rng, 0, std::int64_t(ring.size()) - 1), ring.end());
  }
  return r;
}

// A valid nest (outer, holes, islands) with one vertex moved by at most 2 units.
Rings perturbed_nest(Rng& rng) {
  Rings r{rectangle(0, 0, 12, 12), rectangle(2, 2, 10, 10, false), rectangle(4, 4, 6, 6), {{7, 4}, {9, 5}, {7, 8}},
          {{13, 0}, {16, 3}, {13, 6}, {15, 3}}};
  auto& ring = r[std::size_t(uniform(rng, 0, std::int64_t(r.size()) - 1))];
  auto& p = ring[std::size_t(uniform(rng, 0, std::int64_t(ring.size()) - 1))];
  p.x = std::max<std::int64_t>(0, p.x + uniform(rng, -2, 2));
  p.y = std::max<std::int64_t>(0, p.y + uniform(rng, -2, 2));
  return r;
}

// Star-shaped rings around random centres (vertices sorted by angle, ties kept):
// valid or nested often, collinear with the centre or each other often.
Rings random_stars(Rng& rng) {
  Rings r(std::size_t(uniform(rng, 1, 4)));
  for (auto& ring : r) {
    const Grid_point c{uniform(rng, 2, 14), uniform(rng, 2, 14)};
    const std::int64_t spread = uniform(rng, 1, 6);
    const auto n = uniform(rng, 3, 8);
    for (int i = 0; i < n; ++i)
      ring.push_back({std::max<std::int64_t>(0, c.x + uniform(rng, -spread, spread)),
                      std::max<std::int64_t>(0, c.y + uniform(rng, -spread, spread))});
    auto half = [c](Grid_point p) { return p.y < c.y || (p.y == c.y && p.x < c.x); };
    std::sort(ring.begin(), ring.end(), [&](Grid_point a, Grid_point b) {
      if (half(a) != half(b)) return half(b);
      return nonobtuse::orientation(c, a, b) > 0;
    });
  }
  return r;
}

// Transposed, mirrored and scaled copies turn horizontal into vertical and test large values.
Rings transformed(const Rings& r, int how) {
  Rings out = r;
  for (auto& ring : out)
    for (auto& p : ring) {
      if (how == 1) std::swap(p.x, p.y);
      if (how == 2) p.x = 20 - p.x;
      if (how == 3) p = {p.x << 56, p.y << 56};  // coordinates below 64 go up to 2^62
    }
  return out;
}

}  // namespace

namespace {

// Runs `trials` random configurations (four transforms each) through both; returns {valid, invalid}.
std::pair<int, int> compare_with_oracle(std::uint64_t seed, int trials) {
  Rng rng(seed);
  int valid = 0, invalid = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const int family = trial % 4;
    const Rings base = family == 0   ? random_points(rng)
                       : family == 1 ? random_shapes(rng)
                       : family == 2 ? perturbed_nest(rng)
                                     : random_stars(rng);
    for (int how = 0; how < 4; ++how) {
      const Rings rings = transformed(base, how);
      const bool expected = oracle_valid(rings);
      bool got = true;
      Ring_nesting nesting;
      try {
        nesting = validate(rings);
      } catch (const Domain_error&) {
        got = false;
      }
      INFO("seed " << seed << " trial " << trial << " transform " << how);
      REQUIRE(got == expected);
      if (got) {
        const Ring_nesting o = oracle_nesting(rings);
        REQUIRE(nesting.parent == o.parent);
        REQUIRE(nesting.depth == o.depth);
        ++valid;
      } else {
        ++invalid;
      }
    }
  }
  return {valid, invalid};
}

}  // namespace

TEST_CASE("the sweep agrees with the O(n^2) oracle on random degenerate configurations", "[validation][random]") {
  const auto [valid, invalid] = compare_with_oracle(20240611, 8000);
  // Both outcomes must be well represented, or the comparison proves little.
  std::cout << "random configurations: " << valid << " valid, " << invalid << " invalid\n";
  REQUIRE(valid > 5000);
  REQUIRE(invalid > 5000);
}

TEST_CASE("the sweep agrees with the oracle on many more seeds", "[validation][random][slow][.]") {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const auto [valid, invalid] = compare_with_oracle(seed, 20000);
    REQUIRE(valid > 0);
    REQUIRE(invalid > 0);
  }
}

// ---------------------------------------------------------------- size

namespace {

// A comb with horizontal teeth: every sweep line crosses all of them.
std::vector<Grid_point> horizontal_comb(std::int64_t teeth) {
  std::vector<Grid_point> c;
  for (std::int64_t k = 0; k < teeth; ++k) {
    c.push_back({k == 0 ? 0 : 1, 2 * k});
    c.push_back({1000, 2 * k});
    c.push_back({1000, 2 * k + 1});
    c.push_back({k + 1 == teeth ? 0 : 1, 2 * k + 1});
  }
  return c;
}

template <class F>
double milliseconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("a 100k-vertex comb and 10^4 holes validate", "[validation][large]") {
  const Rings comb{horizontal_comb(25000)};
  REQUIRE(comb[0].size() == 100000);
  Ring_nesting n;
  const double ms = milliseconds([&] { n = validate(comb); });
  std::cout << "validate_rings: 100k-vertex comb in " << ms << " ms\n";
  REQUIRE(n.depth == std::vector<int>{0});

  Rings holes;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) holes.push_back(rectangle(3 * i + 1, 3 * j + 1, 3 * i + 2, 3 * j + 2, false));
  holes.push_back(rectangle(0, 0, 300, 300));
  const double ms_holes = milliseconds([&] { n = validate(holes); });
  std::cout << "validate_rings: 10^4 square holes in " << ms_holes << " ms\n";
  for (std::size_t i = 0; i + 1 < holes.size(); ++i) REQUIRE(n.depth[i] == 1);
  REQUIRE(n.parent.back() == -1);
}
