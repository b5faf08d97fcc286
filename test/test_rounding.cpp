// The doubles the floating-point writers output (round_to_doubles.h): every
// coordinate that is a double is kept, every other one is one of the two
// doubles bracketing it, and the number of triangles that become clockwise,
// flat or obtuse is never above plain nearest rounding. Each count is
// recomputed here independently, with rationals.
#include "support/domain_table.h"
#include "support/random_domains.h"

#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/geometry/exact_triangle.h>
#include <nonobtuse/internal/mesh/round_to_doubles.h>
#include <nonobtuse/internal/mesh/rounding.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

using namespace nonobtuse;

namespace {

/// Is d one of the two doubles bracketing r (r not a double), or r itself (r a double)?
bool brackets(double d, const Rational& r) {
  const Rational e(d);
  if (internal::is_double(r)) return e == r;
  const double inf = std::numeric_limits<double>::infinity();
  if (e < r) return Rational(std::nextafter(d, inf)) > r;
  if (e > r) return Rational(std::nextafter(d, -inf)) < r;
  return false;  // equal, yet r is not a double: impossible
}

/// Bad triangles with the vertices at `xy`, decided with rationals.
std::size_t bad_exactly(const Exact_mesh_2& m, const std::vector<std::array<double, 2>>& xy) {
  std::size_t bad = 0;
  for (const auto& f : m.triangles) {
    Exact_triangle t;
    for (std::size_t i = 0; i < 3; ++i) t.v[i] = {Rational(xy[f[i]][0]), Rational(xy[f[i]][1])};
    bad += internal::check_triangle(t) != internal::Triangle_verdict::ok;
  }
  return bad;
}

/// Checks every property of the rounding of m; returns it.
internal::Double_rounding check_rounding(const Exact_mesh_2& m) {
  const internal::Double_rounding dr = internal::round_to_doubles(m);
  REQUIRE(dr.xy.size() == m.vertices.size());
  std::size_t non_double = 0, moved = 0, off_bracket = 0;
  std::vector<std::array<double, 2>> nearest(m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Rational_point& v = m.vertices[i];
    non_double += !internal::is_double(v.x) || !internal::is_double(v.y);
    off_bracket += !brackets(dr.xy[i][0], v.x) || !brackets(dr.xy[i][1], v.y);
    nearest[i] = {internal::nearest_double(v.x), internal::nearest_double(v.y)};
    moved += dr.xy[i] != nearest[i];
  }
  CHECK(off_bracket == 0);
  CHECK(dr.nearest.xy == nearest);  // what the statistics reuse
  CHECK(dr.nearest.exact == internal::vertex_doubles(m.vertices).exact);
  CHECK(dr.non_double_vertices == non_double);
  CHECK(dr.moved == moved);
  CHECK(dr.bad == bad_exactly(m, dr.xy));
  CHECK(dr.bad_nearest == bad_exactly(m, nearest));
  std::size_t not_surviving = 0;  // the older, per-triangle count (rounding.h)
  for (const auto& f : m.triangles)
    not_surviving += !internal::survives_rounding(Exact_triangle{{m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]}});
  CHECK(dr.bad_nearest == not_surviving);
  CHECK(dr.bad <= dr.bad_nearest);
  return dr;
}

}  // namespace

TEST_CASE("rounding: a right angle at a rational vertex is kept acute by a bracketing double", "[rounding]") {
  // A = (0,0), B = (1,0), C = (x, y) with x (1 - x) = y^2: the angle at C is
  // exactly right. The doubles around C form a tiny box around a point of the
  // circle with diameter AB, so one corner lies strictly outside the circle
  // (angle at C acute), while A and B stay far from right: the best choice
  // leaves no bad triangle, whatever nearest rounding does.
  std::size_t bad_nearest = 0, cases = 0;
  for (int p = 2; p < 40; ++p)
    for (int q = 1; q < p; ++q) {
      // x = q^2 / (p^2 + q^2), y = p q / (p^2 + q^2): x (1 - x) = y^2.
      const Rational s(p * p + q * q);
      const Rational x = Rational(q * q) / s, y = Rational(p * q) / s;
      if (internal::is_double(x) && internal::is_double(y)) continue;
      Exact_mesh_2 m;
      m.vertices = {{Rational(0), Rational(0)}, {Rational(1), Rational(0)}, {x, y}};
      m.triangles = {{0, 1, 2}};
      REQUIRE(internal::check_triangle(Exact_triangle{{m.vertices[0], m.vertices[1], m.vertices[2]}}) ==
              internal::Triangle_verdict::ok);
      INFO("p " << p << " q " << q);
      const internal::Double_rounding dr = check_rounding(m);
      CHECK(dr.bad == 0);
      CHECK(dr.xy[0] == std::array<double, 2>{0, 0});  // double vertices never move
      CHECK(dr.xy[1] == std::array<double, 2>{1, 0});
      bad_nearest += dr.bad_nearest;
      ++cases;
    }
  CHECK(cases > 500);
  CHECK(bad_nearest > 0);  // nearest rounding really does break some of them
}

TEST_CASE("rounding: random domains and shared domains: never worse than nearest, better on lettre_A",
          "[rounding]") {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const Polygonal_domain_2<> domain(test::random_domain(seed));
    INFO("seed " << seed);
    const Quadtree_mesher_2 mesher(domain);
    const internal::Double_rounding dr = check_rounding(mesher.mesh());
    // The mesher keeps exactly these doubles for the writers and reports their counts.
    CHECK(mesher.mesh().rounded_vertices == dr.xy);
    CHECK(mesher.statistics().obtuse_after_rounding == dr.bad);
    CHECK(mesher.statistics().obtuse_after_nearest_rounding == dr.bad_nearest);
  }
  for (const char* f : {"cgal_lettre_A_2.poly", "burkardt_p08_pie_notch.poly"})
    for (const auto& d : test::shared_polygon_domains())
      if (std::string(d.file) == f) {
        INFO(f);
        const Quadtree_mesher_2 mesher(
            Polygonal_domain_2<>(read_domain_file(test::domain_path(d.file)), test::options_for(d)));
        const internal::Double_rounding dr = check_rounding(mesher.mesh());
        CHECK(mesher.mesh().rounded_vertices == dr.xy);
        if (std::string(f) == "cgal_lettre_A_2.poly") {
          CHECK(dr.non_double_vertices > 0);
          CHECK(dr.bad < dr.bad_nearest);
        }
      }
}

TEST_CASE("rounding: the same doubles on 1, 2 and 3 threads, widths 1 and 2", "[rounding][parallel]") {
  std::vector<Exact_mesh_2> meshes;
  for (std::uint64_t seed = 0; seed < 8; ++seed) meshes.push_back(Quadtree_mesher_2(Polygonal_domain_2<>(test::random_domain(seed))).mesh());
  for (const auto& d : test::shared_polygon_domains())
    if (std::string(d.file) == "cgal_lettre_A_2.poly" || std::string(d.file) == "burkardt_p08_pie_notch.poly")
      meshes.push_back(Quadtree_mesher_2(Polygonal_domain_2<>(read_domain_file(test::domain_path(d.file)), test::options_for(d))).mesh());
  std::size_t moved = 0;
  for (const Exact_mesh_2& m : meshes)
    for (int width : {1, 2}) {
      internal::Rounding_options one;
      one.width = width;
      const internal::Double_rounding a = internal::round_to_doubles(m, one);
      moved += a.moved;
      for (unsigned threads : {2u, 3u}) {
        internal::Rounding_options many = one;
        many.threads = threads;
        const internal::Double_rounding b = internal::round_to_doubles(m, many);
        REQUIRE(b.xy == a.xy);
        CHECK(b.bad == a.bad);
        CHECK(b.bad_nearest == a.bad_nearest);
        CHECK(b.moved_nearest == a.moved_nearest);
        CHECK(b.sweeps == a.sweeps);
        CHECK(b.nearest.xy == a.nearest.xy);
      }
    }
  CHECK(moved > 100);  // the sweeps moved vertices (the early visits were tested against the one-thread ones)
}

TEST_CASE("rounding: doubles_of prefers the mesh's own doubles, else computes them", "[rounding]") {
  Exact_mesh_2 m;
  m.vertices = {{Rational(0), Rational(0)}, {Rational(1), Rational(0)}, {Rational(1) / 5, Rational(2) / 5}};
  m.triangles = {{0, 1, 2}};
  std::vector<std::array<double, 2>> storage;
  const auto& computed = internal::doubles_of(m, storage);
  CHECK(&computed == &storage);
  CHECK(computed == internal::round_to_doubles(m).xy);
  m.rounded_vertices = {{0, 0}, {1, 0}, {0.25, 0.5}};  // set by hand: used as is
  const auto& own = internal::doubles_of(m, storage);
  CHECK(&own == &m.rounded_vertices);
  m.rounded_vertices.pop_back();  // stale (wrong size): recomputed
  CHECK(&internal::doubles_of(m, storage) == &storage);
}
