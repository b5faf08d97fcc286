// The exact mesh checker rejects every way a mesh can be wrong: obtuse or
// clockwise triangles, coincident vertices, gaps, overlaps, hanging vertices,
// a boundary run the wrong way (a filled hole), and accepts right triangles.
#include <nonobtuse/internal/mesh/check_mesh.h>

#include <catch2/catch.hpp>

using namespace nonobtuse;

namespace {
Rational_point P(long x, long y) { return {Rational(x), Rational(y)}; }
// The square [0,4]^2 with the hole [1,3]^2 (outer CCW, hole CW).
const std::vector<std::vector<Rational_point>> square_with_hole = {
    {P(0, 0), P(4, 0), P(4, 4), P(0, 4)}, {P(1, 1), P(1, 3), P(3, 3), P(3, 1)}};

Exact_mesh_2 ring_mesh() {
  // 8 outer-ring right trapezoid pieces, each split into two right triangles.
  Exact_mesh_2 m;
  m.vertices = {P(0, 0), P(4, 0), P(4, 4), P(0, 4), P(1, 1), P(3, 1), P(3, 3), P(1, 3),
                P(1, 0), P(3, 0), P(4, 1), P(4, 3), P(3, 4), P(1, 4), P(0, 3), P(0, 1)};
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) { m.triangles.push_back({a, b, c}); };
  // bottom strip
  add(0, 8, 4); add(0, 4, 15); add(8, 9, 5); add(8, 5, 4); add(9, 1, 10); add(9, 10, 5);
  // right strip
  add(5, 10, 11); add(5, 11, 6); add(11, 2, 12); add(11, 12, 6);
  // top strip
  add(6, 12, 13); add(6, 13, 7); add(13, 3, 14); add(13, 14, 7);
  // left strip
  add(7, 14, 15); add(7, 15, 4);
  return m;
}
}  // namespace

TEST_CASE("mesh checker: a correct mesh of a square with a hole passes, right angles counted", "[mesh][checker]") {
  const Exact_mesh_2 m = ring_mesh();
  const auto r = check_mesh(m, square_with_hole);
  INFO(r.why);
  REQUIRE(r.ok);
  CHECK(r.triangles == 16);
  CHECK(r.right_angles >= 16);
}

TEST_CASE("mesh checker: each kind of defect is caught", "[mesh][checker]") {
  SECTION("obtuse triangle") {
    Exact_mesh_2 m;
    m.vertices = {P(0, 0), P(4, 0), P(1, 1)};
    m.triangles = {{0, 1, 2}};
    const auto r = check_mesh(m, {{P(0, 0), P(4, 0), P(1, 1)}});
    CHECK_FALSE(r.ok);
    CHECK_THAT(r.why, Catch::Contains("obtuse"));
  }
  SECTION("clockwise triangle") {
    Exact_mesh_2 m = ring_mesh();
    std::swap(m.triangles[0][1], m.triangles[0][2]);
    CHECK_THAT(check_mesh(m, square_with_hole).why, Catch::Contains("counter-clockwise"));
  }
  SECTION("coincident vertices") {
    Exact_mesh_2 m = ring_mesh();
    m.vertices.push_back(P(4, 4));
    m.triangles[8][1] = 16;  // use the duplicate of vertex 2
    CHECK_THAT(check_mesh(m, square_with_hole).why, Catch::Contains("coincide"));
  }
  SECTION("gap: a triangle missing") {
    Exact_mesh_2 m = ring_mesh();
    m.triangles.pop_back();
    CHECK_FALSE(check_mesh(m, square_with_hole).ok);
  }
  SECTION("overlap: a triangle twice") {
    Exact_mesh_2 m = ring_mesh();
    m.triangles.push_back(m.triangles[3]);
    CHECK_FALSE(check_mesh(m, square_with_hole).ok);
  }
  SECTION("the hole filled: its boundary must run clockwise, so filling it fails") {
    Exact_mesh_2 m = ring_mesh();
    m.triangles.push_back({4, 5, 6});
    m.triangles.push_back({4, 6, 7});
    CHECK_FALSE(check_mesh(m, square_with_hole).ok);
    // ...and it would pass if the hole were (wrongly) given counter-clockwise and ignored.
    const auto r = check_mesh(m, {square_with_hole[0]});
    INFO(r.why);
    CHECK(r.ok);
  }
  SECTION("hanging vertex on an interior edge") {
    Exact_mesh_2 m;
    m.vertices = {P(0, 0), P(2, 0), P(2, 2), P(0, 2), P(1, 1)};
    // Split the lower triangle at the midpoint of the diagonal, not the upper one.
    m.triangles = {{0, 1, 4}, {1, 2, 4}, {0, 2, 3}};
    CHECK_FALSE(check_mesh(m, {{P(0, 0), P(2, 0), P(2, 2), P(0, 2)}}).ok);
  }
  SECTION("boundary split is fine: points on input edges are allowed") {
    Exact_mesh_2 m;
    m.vertices = {P(0, 0), P(2, 0), P(2, 2), P(0, 2), P(1, 0)};
    m.triangles = {{0, 4, 3}, {4, 1, 2}, {4, 2, 3}};
    const auto r = check_mesh(m, {{P(0, 0), P(2, 0), P(2, 2), P(0, 2)}});
    INFO(r.why);
    CHECK(r.ok);
  }
}
