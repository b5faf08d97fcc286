// Section 5.1: interior quads, all 16 midpoint configurations, checked
// exactly (non-obtuse, counter-clockwise, exact tiling with the quad sides
// split only at corners and present midpoints), and the square's symmetries.
#include <nonobtuse/internal/cases/interior.h>
#include <nonobtuse/internal/cases/square_symmetry.h>

#include <catch2/catch.hpp>

#include "support/case_tests.h"

#include <array>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

using namespace nonobtuse;
using namespace nonobtuse::internal::cases;

// The cases' number type, where it hides GMP's (support/case_tests.h).
namespace case_tests {

namespace {
nonobtuse::Tiling_result check_interior(const std::array<bool, 4>& m, const Case_result& r) {
  std::vector<Boundary_segment> b;
  std::vector<Point> mids;
  for (int i = 0; i < 4; ++i)
    if (m[std::size_t(i)]) mids.push_back(midpoint(i));
  border_stretch(c1(), c1(), mids, b);
  for (const auto& t : r.triangles)
    if (nonobtuse::internal::check_triangle(t) != nonobtuse::internal::Triangle_verdict::ok) {
      nonobtuse::Tiling_result bad;
      bad.ok = false;
      bad.why = "bad triangle";
      return bad;
    }
  return nonobtuse::internal::check_tiling(r.triangles, b);
}
/// The square [0, n]^2 of unit squares, each split into two right triangles.
Case_triangles grid(int n) {
  Case_triangles t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      t.push_back({{{pt(i, j), pt(i + 1, j), pt(i + 1, j + 1)}}});
      t.push_back({{{pt(i, j), pt(i + 1, j + 1), pt(i, j + 1)}}});
    }
  return t;
}
}  // namespace

TEST_CASE("section 5.1: every midpoint configuration of an interior quad is tiled by non-obtuse triangles",
          "[cases][interior]") {
  std::set<std::string> names;
  for (int mask = 0; mask < 16; ++mask) {
    const std::array<bool, 4> m{{bool(mask & 1), bool(mask & 2), bool(mask & 4), bool(mask & 8)}};
    const Case_result r = triangulate_interior(m);
    INFO("mask " << mask << " case " << r.name);
    const auto t = check_interior(m, r);
    INFO(t.why);
    REQUIRE(t.ok);
    names.insert(r.name);
    for (const auto& tri : r.triangles) {
      CHECK(tri.right_by_construction);
      for (const auto& v : tri.v) {  // dyadic: the integer path
        CHECK(v.x.get_den() == 1);
        CHECK(v.y.get_den() == 1);
      }
    }
  }
  CHECK(names.size() == 6);  // the six configurations of figure 4
}

TEST_CASE("section 5.1: the checker rejects a fan that ignores a midpoint", "[cases][interior]") {
  const std::array<bool, 4> with_m4{{false, false, false, true}};
  const Case_result plain = triangulate_interior({{false, false, false, false}});
  CHECK_FALSE(check_interior(with_m4, plain).ok);  // m4 left hanging: the neighbour's vertex is not matched
  const Case_result fan = triangulate_interior(with_m4);
  CHECK_FALSE(check_interior({{false, false, false, false}}, fan).ok);  // a vertex where the neighbour has none
}

TEST_CASE("square symmetries: the eight maps are exact, invertible, and keep triangles counter-clockwise",
          "[cases][symmetry]") {
  std::vector<Square_symmetry> all;
  for (int k = 0; k < 4; ++k) {
    all.push_back(Square_symmetry::rotation(k));
    all.push_back(Square_symmetry::diagonal_reflection().after(Square_symmetry::rotation(k)));
  }
  std::set<std::array<int, 4>> distinct;
  for (const auto& s : all) {
    distinct.insert({s.a, s.b, s.c, s.d});
    const Point p = pt(ratio(1, 3), ratio(7, 5));
    CHECK(s.inverse()(s(p)) == p);
    for (int mask = 0; mask < 16; ++mask) {
      const std::array<bool, 4> m{{bool(mask & 1), bool(mask & 2), bool(mask & 4), bool(mask & 8)}};
      Case_result r = triangulate_interior(s.inverse()(m));
      s.apply(r);  // the image of a valid tiling of s^-1(m) is a valid tiling of m
      const auto t = check_interior(m, r);
      INFO(t.why);
      REQUIRE(t.ok);
    }
  }
  CHECK(distinct.size() == 8);
  CHECK(Square_symmetry::rotation(1)(c1()) == c4());
  CHECK(Square_symmetry::antidiagonal_reflection()(c2()) == c2());
  CHECK(Square_symmetry::antidiagonal_reflection()(m3()) == m4());
  CHECK(Square_symmetry::diagonal_reflection().reverses_orientation());
  CHECK_FALSE(Square_symmetry::rotation(3).reverses_orientation());
}

TEST_CASE("check_tiling: the bit-mask walk (up to 64 points) succeeds exactly when the sorted walk does",
          "[cases][interior]") {
  // tiles_by_masks is check_tiling's shortcut for a success; on its false
  // check_tiling runs the sorted walk. Both must agree on every input:
  // grids of 1 to 7 squares a side (4 to 64 points), valid, with a diagonal
  // flipped (valid), a triangle missing, one doubled, a side point added
  // on the border (valid only where the side may be split), and against
  // boundaries with free or fixed sides.
  using nonobtuse::internal::check_tiling;
  using namespace nonobtuse::internal::check_tiling_detail;
  std::mt19937_64 rng(8);
  auto square = [](int n, bool fixed) {
    std::vector<Boundary_segment> b;
    for (int k = 0; k < n; ++k) b.push_back({pt(k, 0), pt(k + 1, 0), !fixed});
    b.push_back({pt(n, 0), pt(n, n), true});  // the other sides free: chains of unit edges
    b.push_back({pt(n, n), pt(0, n), true});
    b.push_back({pt(0, n), pt(0, 0), true});
    return b;
  };
  int agreed_ok = 0, agreed_not = 0;
  for (int round = 0; round < 2000; ++round) {
    const int n = 1 + int(rng() % 7);
    Case_triangles t = grid(n);
    const std::size_t k = std::size_t(rng() % t.size());
    std::uint64_t change = rng() % 5;
    if (n == 7 && change == 4) change = 0;  // 64 points already: a side point would make 65
    switch (change) {
      case 0: break;
      case 1: {  // flip the diagonal of square k / 2
        const std::size_t q = k & ~std::size_t(1);
        const Point a = t[q].v[0], b = t[q].v[1], c = t[q].v[2], d = t[q + 1].v[2];
        t[q] = {{{a, b, d}}};
        t[q + 1] = {{{b, c, d}}};
        break;
      }
      case 2: t.erase(t.begin() + long(k)); break;
      case 3: t.push_back(t[k]); break;
      default: {  // split a bottom-row triangle's bottom edge at its midpoint
        const std::size_t q = std::size_t(rng() % std::size_t(n)) * std::size_t(n) * 2;  // square (i, 0), lower triangle
        const Point a = t[q].v[0], b = t[q].v[1], c = t[q].v[2];
        const Point m{(a.x + b.x) / 2, a.y};
        t[q] = {{{a, m, c}}};
        t.push_back({{{m, b, c}}});
        break;
      }
    }
    const auto boundary = square(n, rng() % 2 == 0);
    Point_table<Point> pts(3 * t.size());
    std::vector<std::uint64_t> edges;
    for (const auto& tr : t) {
      std::array<std::uint32_t, 3> id{};
      for (std::size_t i = 0; i < 3; ++i) id[i] = std::uint32_t(pts.find(tr.v[i], true));
      for (std::size_t i = 0; i < 3; ++i) edges.push_back(key(id[i], id[(i + 1) % 3]));
    }
    REQUIRE(pts.size() <= 64);
    const bool masks = tiles_by_masks(pts, edges, boundary);
    const bool sorted = check_tiling(t, boundary, false).ok;
    REQUIRE(check_tiling(t, boundary).ok == sorted);
    REQUIRE(masks == sorted);
    (sorted ? agreed_ok : agreed_not) += 1;
  }
  CHECK(agreed_ok > 500);
  CHECK(agreed_not > 500);
}

}  // namespace case_tests

namespace case_tests {

// check_tiling keeps its tables per thread (geometry/check_tiling.h): a
// verdict must not depend on what was checked before, whatever the sizes,
// and a boundary edge that ends at its segment's end (taken without the
// geometric tests) must still be exactly the segment's.
TEST_CASE("check_tiling: verdicts independent of the previous calls, large and small, valid and broken",
          "[cases][interior]") {
  using nonobtuse::internal::check_tiling;
  auto square = [](int n, bool fixed) {
    std::vector<Boundary_segment> b;
    const std::array<Point, 4> c{{pt(0, 0), pt(n, 0), pt(n, n), pt(0, n)}};
    for (std::size_t k = 0; k < 4; ++k) b.push_back({c[k], c[(k + 1) % 4], !fixed});
    return b;
  };
  const Case_triangles big = grid(50), small = grid(2);  // 5000 triangles (more than the tables keep), 8
  Case_triangles gap = small, overlap = small;
  gap.pop_back();
  overlap.push_back(overlap.front());
  for (int round = 0; round < 3; ++round) {
    REQUIRE(check_tiling(big, square(50, false)).ok);
    REQUIRE(check_tiling(small, square(2, false)).ok);
    // The sides of the 2x2 square are chains of two edges: a fixed side must fail.
    const auto split = check_tiling(small, square(2, true));
    REQUIRE_FALSE(split.ok);
    CHECK_THAT(split.why, Catch::Contains("is split into 2 edges"));
    const auto g = check_tiling(gap, square(2, false));
    REQUIRE_FALSE(g.ok);
    const auto o = check_tiling(overlap, square(2, false));
    REQUIRE_FALSE(o.ok);
    CHECK_THAT(o.why, Catch::Contains("used 2 times"));
    // One triangle: each segment is one edge ending at the segment's end.
    const Case_triangles one{{{{pt(0, 0), pt(2, 0), pt(0, 2)}}}};
    REQUIRE(check_tiling(one, {{pt(0, 0), pt(2, 0), false}, {pt(2, 0), pt(0, 2), false}, {pt(0, 2), pt(0, 0), false}}).ok);
    // The same edges against a boundary that does not end where they do.
    REQUIRE_FALSE(check_tiling(one, {{pt(0, 0), pt(1, 0), true}, {pt(1, 0), pt(0, 2), true}, {pt(0, 2), pt(0, 0), true}}).ok);
  }
}

}  // namespace case_tests
