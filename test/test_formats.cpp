// Output formats: exact OFF round-trips exactly; standard OFF carries the
// nearest doubles; the SVG draws every triangle.
#include "support/random_domains.h"

#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/io/read_eoff.h>
#include <nonobtuse/io/write_off.h>
#include <nonobtuse/io/write_svg_mesh.h>

#include <catch2/catch.hpp>

#include <sstream>

using namespace nonobtuse;

TEST_CASE("formats: .eoff round-trips exactly, .off holds the writers' doubles", "[mesh][formats]") {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Polygonal_domain_2<> domain(test::random_domain(seed));
    const Quadtree_mesher_2 mesher(domain);
    const Exact_mesh_2& m = mesher.mesh();
    std::stringstream ss;
    write_eoff(ss, m);
    const Exact_mesh_2 back = read_eoff(ss, "round-trip");
    REQUIRE(back.vertices == m.vertices);
    REQUIRE(back.triangles == m.triangles);
    std::stringstream so;
    write_off(so, m);
    const Exact_mesh_2 dbl = read_eoff(so, "off");
    REQUIRE(dbl.vertices.size() == m.vertices.size());
    // 17 significant digits read back to the very double that was written:
    // the mesher's chosen doubles (round_to_doubles.h), the same as recomputed.
    REQUIRE(m.rounded_vertices.size() == m.vertices.size());
    const std::vector<std::array<double, 2>> again = internal::round_to_doubles(m).xy;
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      REQUIRE(internal::nearest_double(dbl.vertices[i].x) == m.rounded_vertices[i][0]);
      REQUIRE(internal::nearest_double(dbl.vertices[i].y) == m.rounded_vertices[i][1]);
      REQUIRE(again[i] == m.rounded_vertices[i]);
    }
    std::stringstream svg;
    write_svg(svg, m, mesher.rings());
    const std::string s = svg.str();
    std::size_t polys = 0;
    for (std::size_t p = s.find("<polygon"); p != std::string::npos; p = s.find("<polygon", p + 1)) ++polys;
    CHECK(polys == m.triangles.size() + domain.grid().rings.size());
  }
}

namespace {
/// What write_eoff wrote before it printed in integers: GMP's operator<<.
std::string gmp_eoff(const Exact_mesh_2& m) {
  std::ostringstream os;
  os << "OFF\n" << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
  for (const auto& v : m.vertices) os << v.x << ' ' << v.y << " 0\n";
  for (const auto& f : m.triangles) os << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  return os.str();
}
}  // namespace

TEST_CASE("formats: .eoff printed from the stored forms is GMP's text, byte for byte", "[mesh][formats]") {
  // Frames with the grid unit 2^e for e below and above 0 (both ways a power
  // of two cancels), negative origins, and points that are grid points,
  // fixed-width fractions (odd and even denominators, numerators past 64 and
  // 128 bits once scaled) and GMP rationals (past the fixed width).
  const Rational big = Rational(mpz_class(1) << 100) + 7;
  for (long e : {-200L, -70L, -3L, 0L, 5L, 64L, 130L}) {
    INFO(e);
    Rational unit = 1;
    if (e >= 0) mpq_mul_2exp(unit.get_mpq_t(), unit.get_mpq_t(), mp_bitcnt_t(e));
    else mpq_div_2exp(unit.get_mpq_t(), unit.get_mpq_t(), mp_bitcnt_t(-e));
    // Origins past int64 too (earcut_eberly6's frame: 2^64 grid units), where
    // o d overflows 128 bits for the largest denominators (GMP's text then).
    const mpz_class two64 = mpz_class(1) << 64;
    for (const mpz_class& origin : {mpz_class(0), mpz_class(-3), mpz_class(12345), two64, mpz_class(-two64 - 3),
                                    mpz_class((mpz_class(1) << 100) + 5)}) {
      Exact_mesh_2 m;
      m.vertices = Mesh_vertices(Rational(origin) * unit, Rational(-origin) * unit, e);
      auto q = [](const mpz_class& n, const mpz_class& d) {
        Rational r(n, d);
        r.canonicalize();
        return r;
      };
      const mpz_class one = 1;
      const std::vector<Rational> units = {0, 1, -1, q(1, 2), q(-3, 8), q(5, 12), q(7, 3), q((one << 90) + 1, 6),
                                           q(1, (one << 63) + 1), q(-(one << 120), 999), big, 1 / big,
                                           Rational(-(one << 62)), Rational(one << 62)};
      for (const Rational& x : units)
        for (const Rational& y : units) m.vertices.push_back({m.vertices.origin_x() + x * unit, m.vertices.origin_y() + y * unit});
      REQUIRE(m.vertices.number_of_compact_points() > 0);
      REQUIRE(m.vertices.number_of_gmp_points() > 0);
      m.triangles = {{0, 1, 2}, {3, 4, 5}};
      std::ostringstream os;
      write_eoff(os, m);
      REQUIRE(os.str() == gmp_eoff(m));
    }
  }
  // And a mesher's meshes (grid points, edge crossings).
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const Quadtree_mesher_2 mesher{Polygonal_domain_2<>(test::random_domain(seed))};
    std::ostringstream os;
    write_eoff(os, mesher.mesh());
    REQUIRE(os.str() == gmp_eoff(mesher.mesh()));
  }
  // A stream in another number format gets GMP's printing of it.
  Exact_mesh_2 m;
  m.vertices = {{Rational(255, 16), Rational(-1)}};
  std::ostringstream hex;
  hex << std::hex;
  write_eoff(hex, m);
  CHECK(hex.str() == "OFF\n1 0 0\nff/10 -1 0\n");
}
