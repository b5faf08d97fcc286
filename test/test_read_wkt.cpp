// WKT reader (io/read_wkt.h): POLYGON and MULTIPOLYGON with exact
// coordinates, roles from ring order, closure required, errors at their line.
#include <catch2/catch.hpp>

#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/io/read_wkt.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using nonobtuse::Domain_error;
using nonobtuse::Parse_error;
using nonobtuse::Rational;
using nonobtuse::Rational_point;
using nonobtuse::Raw_domain;
using nonobtuse::Raw_ring;
using Role = nonobtuse::Raw_ring::Role;

namespace {

Raw_domain wkt(const std::string& text) {
  std::istringstream is(text);
  return nonobtuse::read_wkt(is, "t.wkt");
}

Rational_point pt(Rational x, Rational y) { return {x, y}; }

}  // namespace

TEST_CASE("read_wkt: POLYGON with exact coordinates, closing point dropped", "[io]") {
  const Raw_domain d = wkt("POLYGON ((0 0, 0.1 0, 0.1 0.3, 0 0.3, 0 0))");
  REQUIRE(d.rings.size() == 1);
  const std::vector<Rational_point> expected = {pt(0, 0), pt(Rational(1, 10), 0),
                                                pt(Rational(1, 10), Rational(3, 10)), pt(0, Rational(3, 10))};
  CHECK(d.rings[0].points == expected);
  CHECK(d.rings[0].role == Role::outer);
  CHECK(d.rings[0].labels.size() == 4);
  CHECK(d.rings[0].labels[1] == "polygon 1 ring 1 point 2 (line 1)");
  CHECK(d.hole_points.empty());
  CHECK(d.source == "t.wkt");
}

TEST_CASE("read_wkt: MULTIPOLYGON with a hole, any case, any white space", "[io]") {
  const Raw_domain d = wkt(
      "  multiPolygon\n"
      "(\n"
      "  ((0 0,10 0,10 10,0 10,0 0),\n"
      "   (2 2, 2 4,\t4 4, 4 2, 2 2)),\n"
      "  ( ( 20 0 , 1/3 -1e-2 , 25 5 , 20 0 ) )\n"
      ")\n");
  REQUIRE(d.rings.size() == 3);
  CHECK(d.rings[0].role == Role::outer);
  CHECK(d.rings[1].role == Role::hole);
  CHECK(d.rings[2].role == Role::outer);
  CHECK(d.rings[0].points.size() == 4);
  const std::vector<Rational_point> hole = {pt(2, 2), pt(2, 4), pt(4, 4), pt(4, 2)};
  CHECK(d.rings[1].points == hole);
  const std::vector<Rational_point> third = {pt(20, 0), pt(Rational(1, 3), Rational(-1, 100)), pt(25, 5)};
  CHECK(d.rings[2].points == third);
  CHECK(d.rings[1].labels[3] == "polygon 1 ring 2 point 4 (line 4)");
  CHECK(d.rings[2].labels[0] == "polygon 2 ring 1 point 1 (line 5)");
}

TEST_CASE("read_wkt: an unclosed ring is a Domain_error naming the ring and its line", "[io]") {
  const std::string text =
      "POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0),\n"
      "         (1 1, 1 2, 2 2, 2 1))";
  REQUIRE_THROWS_AS(wkt(text), Domain_error);
  REQUIRE_THROWS_WITH(wkt(text), Catch::StartsWith("t.wkt:2: ring not closed: polygon 1 ring 2") &&
                                     Catch::Contains("(2, 1)") && Catch::Contains("(1, 1)"));
  // Closure is exact: 0.1 and 0.10000000000000001 are different points.
  REQUIRE_THROWS_WITH(wkt("POLYGON ((0.1 0, 1 0, 1 1, 0.10000000000000001 0))"),
                      Catch::Contains("ring not closed"));
  REQUIRE_THROWS_WITH(wkt("POLYGON ((0 0, 1 0, 0 0))"), Catch::Contains("needs at least 4"));
}

TEST_CASE("read_wkt: EMPTY, Z and M are refused", "[io]") {
  CHECK_THROWS_AS(wkt("POLYGON EMPTY"), Domain_error);
  CHECK_THROWS_WITH(wkt("\n\npolygon empty"), Catch::StartsWith("t.wkt:3:") && Catch::Contains("empty"));
  CHECK_THROWS_WITH(wkt("MULTIPOLYGON EMPTY"), Catch::Contains("EMPTY"));
  CHECK_THROWS_WITH(wkt("MULTIPOLYGON (EMPTY, ((0 0, 1 0, 1 1, 0 0)))"), Catch::Contains("polygon 1 is EMPTY"));
  CHECK_THROWS_WITH(wkt("POLYGON ((0 0, 1 0, 1 1, 0 0), EMPTY)"), Catch::StartsWith("t.wkt:1: polygon 1 ring 2 is EMPTY"));
  CHECK_THROWS_AS(wkt("POLYGON Z ((0 0 0, 1 0 0, 1 1 0, 0 0 0))"), Parse_error);
  CHECK_THROWS_WITH(wkt("POLYGON M ((0 0 0, 1 0 0, 1 1 0, 0 0 0))"), Catch::Contains("not supported"));
  CHECK_THROWS_WITH(wkt("POLYGONZ ((0 0 0, 1 0 0, 1 1 0, 0 0 0))"), Catch::Contains("not supported"));
  CHECK_THROWS_WITH(wkt("POLYGON ((0 0,\n1 0 5, 1 1, 0 0))"),
                    Catch::StartsWith("t.wkt:2:") && Catch::Contains("more than 2 coordinates"));
}

TEST_CASE("read_wkt: syntax errors raise Parse_error with the line", "[io]") {
  using Catch::Contains;
  using Catch::StartsWith;
  CHECK_THROWS_WITH(wkt("POLYGON ((0 0, 1 0,\n 1 nan, 0 0))"),
                    StartsWith("t.wkt:2: invalid number \"nan\" for y of polygon 1 ring 1 point 3"));
  CHECK_THROWS_WITH(wkt("POLYGON ((0 0, 1 0,\n\n 1 1.2.3, 0 0))"), StartsWith("t.wkt:3: invalid number \"1.2.3\""));
  CHECK_THROWS_WITH(wkt("POLYGON (0 0, 1 0, 1 1, 0 0)"), StartsWith("t.wkt:1:") && Contains("expected '('"));
  CHECK_THROWS_WITH(wkt("POLYGON ((0 0, 1 0, 1 1, 0 0)\n"), StartsWith("t.wkt:2:") && Contains("end of input"));
  CHECK_THROWS_WITH(wkt("POLYGON ((0 0, 1 0, 1 1, 0 0)) x"), StartsWith("t.wkt:1:") && Contains("after the end"));
  CHECK_THROWS_WITH(wkt("POLYGON ((0 0, 1 0, 1 1, 0 0)) ((0 0, 1 0, 1 1, 0 0))"), Contains("after the end"));
  CHECK_THROWS_WITH(wkt("LINESTRING (0 0, 1 1)"), Contains("expected POLYGON or MULTIPOLYGON"));
  CHECK_THROWS_WITH(wkt("POLYGON ((0 0, 1 0, 1, 0 0))"), Contains("expected a number for y of polygon 1 ring 1 point 3"));
  CHECK_THROWS_WITH(wkt("POLYGON ((0 0; 1 0, 1 1, 0 0))"), Contains("invalid number \"0;\""));
  CHECK_THROWS_WITH(wkt(""), StartsWith("t.wkt:1:") && Contains("empty input"));
  CHECK_THROWS_WITH(wkt("  \n  "), StartsWith("t.wkt:2:") && Contains("empty input"));
  CHECK_THROWS_AS(wkt("MULTIPOLYGON ((0 0, 1 0, 1 1, 0 0))"), Parse_error);
}

TEST_CASE("read_wkt: read_wkt_file and read_domain_file read .wkt files", "[io]") {
  const std::string missing = "/nonexistent/nonobtuse/none.wkt";
  CHECK_THROWS_WITH(nonobtuse::read_wkt_file(missing), "cannot open " + missing);
  CHECK_THROWS_WITH(nonobtuse::read_domain_file(missing), "cannot open " + missing);
  // A directory opens as a stream, then its stream buffer throws on reading.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("nonobtuse_io_dir_" + std::to_string(::getpid()) + ".wkt");
  std::filesystem::create_directory(dir);
  CHECK_THROWS_WITH(nonobtuse::read_wkt_file(dir.string()), "cannot open " + dir.string() + ": it is a directory");
  std::ifstream dir_stream(dir);
  CHECK_THROWS_WITH(nonobtuse::read_wkt(dir_stream, "d.wkt"), Catch::StartsWith("d.wkt: read error"));
  std::filesystem::remove(dir);

  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("nonobtuse_io_" + std::to_string(::getpid()) + ".wkt");
  { std::ofstream(file) << "MULTIPOLYGON (((0 0, 3 0, 3 3, 0 0)),\n((5 5, 6 5, 6 6, 5 5)))\n"; }
  const Raw_domain d = nonobtuse::read_domain_file(file.string());
  std::filesystem::remove(file);
  REQUIRE(d.rings.size() == 2);
  CHECK(d.rings[1].points[0] == pt(5, 5));
  CHECK(d.rings[1].role == Role::outer);
  CHECK(d.source == file.string());
}
