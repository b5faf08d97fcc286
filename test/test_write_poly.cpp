// Exact .poly writer (io/write_poly.h): the file layout, and the round trip
// read_poly(write_poly(x)) == x with exact rationals.
#include "support/domain_table.h"

#include <catch2/catch.hpp>

#include <nonobtuse/io/read_poly.h>
#include <nonobtuse/io/write_poly.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using nonobtuse::Domain_error;
using nonobtuse::Rational;
using nonobtuse::Rational_point;
using nonobtuse::Raw_domain;
using nonobtuse::Raw_ring;

namespace fs = std::filesystem;

namespace {

using Rings = std::vector<std::vector<Rational_point>>;

std::string written(const Rings& rings, const std::vector<Rational_point>& holes,
                    const std::vector<std::string>& comments) {
  std::ostringstream os;
  nonobtuse::write_poly(os, rings, holes, comments);
  return os.str();
}

Raw_domain round_trip(const Rings& rings, const std::vector<Rational_point>& holes) {
  std::istringstream is(written(rings, holes, {"round trip"}));
  return nonobtuse::read_poly(is, "round_trip.poly");
}

Rings rings_of(const Raw_domain& d) {
  Rings rings;
  for (const Raw_ring& r : d.rings) rings.push_back(r.points);
  return rings;
}

Rational big() {
  Rational r(1);
  for (int i = 0; i < 30; ++i) r *= 10;
  return r;  // 10^30: beyond any double's exact integers
}

}  // namespace

TEST_CASE("write_poly: layout with comments, 1-based ids and one chain per ring", "[io]") {
  const Rings rings = {{{0, 0}, {Rational(1, 3), 0}, {0, Rational(-7, 2)}}, {{5, 5}, {6, 5}, {6, 6}}};
  const std::string text = written(rings, {{Rational(1, 10), Rational(-1, 10)}}, {"first line", "second\nthird"});
  const std::string expected =
      "# first line\n"
      "# second\n"
      "# third\n"
      "6 2 0 0\n"
      "1 0 0\n"
      "2 1/3 0\n"
      "3 0 -7/2\n"
      "4 5 5\n"
      "5 6 5\n"
      "6 6 6\n"
      "6 0\n"
      "1 1 2\n"
      "2 2 3\n"
      "3 3 1\n"
      "4 4 5\n"
      "5 5 6\n"
      "6 6 4\n"
      "1\n"
      "1 1/10 -1/10\n";
  CHECK(text == expected);
}

TEST_CASE("write_poly: stream flags of the caller do not change the numbers", "[io]") {
  const Rings rings = {{{0, 0}, {Rational(31, 17), 0}, {0, 20}}};
  std::ostringstream os;
  os << std::hex << std::showpos;
  nonobtuse::write_poly(os, rings, {}, {});
  CHECK(os.str() == written(rings, {}, {}));
  CHECK(os.str().find("2 31/17 0\n") != std::string::npos);
}

TEST_CASE("write_poly: round trip read_poly(write_poly(x)) is exact", "[io]") {
  const Rings rings = {
      {{0, 0}, {big(), 0}, {big(), big() + Rational(1, 3)}, {Rational(-1, 10), big()}},
      {{1, 1}, {1, 2}, {Rational(2, 3), Rational(5, 7)}},
      {{Rational(1, 1024), Rational(-3, 8)}, {Rational(9007199254740993L), 2}, {1, 1}}};  // shares (1, 1)
  const std::vector<Rational_point> holes = {{Rational(17, 19), Rational(1, 1000000007)}};
  const Raw_domain d = round_trip(rings, holes);
  CHECK(rings_of(d) == rings);
  CHECK(d.hole_points == holes);
}

TEST_CASE("write_poly: every shared polygonal domain survives write and read unchanged", "[io]") {
  const fs::path dir = fs::path(nonobtuse::test::test_data_dir()) / "domains";
  std::size_t files = 0;
  for (const fs::path& sub : {dir, dir / "cgshop2025"})
    for (const fs::directory_entry& e : fs::directory_iterator(sub)) {
      if (e.path().extension() != ".poly") continue;
      INFO(e.path().string());
      const Raw_domain original = nonobtuse::read_poly_file(e.path().string());
      const Raw_domain again = round_trip(rings_of(original), original.hole_points);
      CHECK(rings_of(again) == rings_of(original));
      CHECK(again.hole_points == original.hole_points);
      ++files;
    }
  CHECK(files == 55);  // 20 + 35: the two slow-only domains are not in the repository
}

TEST_CASE("write_poly: no rings or a ring of fewer than 3 points is refused", "[io]") {
  CHECK_THROWS_AS(written({{{0, 0}, {1, 1}}}, {}, {}), Domain_error);
  CHECK_THROWS_WITH(written({{{0, 0}, {1, 0}, {1, 1}}, {{2, 2}}}, {}, {}),
                    Catch::Contains("ring 2 has 1 points"));
  CHECK_THROWS_WITH(written({}, {}, {}), Catch::Contains("no rings"));
}
