// Triangle .poly reader (io/read_poly.h) and the extension dispatch of
// io/read_domain.h: shared domains parse, PSLGs are refused with the vertex
// that makes them one, and every error says "file:line:".
#include "support/domain_table.h"

#include <catch2/catch.hpp>

#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/io/read_poly.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

using nonobtuse::Domain_error;
using nonobtuse::Parse_error;
using nonobtuse::Rational;
using nonobtuse::Rational_point;
using nonobtuse::Raw_domain;
using nonobtuse::Raw_ring;

namespace fs = std::filesystem;

namespace {

Raw_domain poly(const std::string& text) {
  std::istringstream is(text);
  return nonobtuse::read_poly(is, "t.poly");
}

std::vector<fs::path> poly_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".poly") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// The vertex count in the header line (first non-comment line) of a .poly file.
std::size_t header_vertex_count(const fs::path& file) {
  std::ifstream is(file);
  std::string line;
  while (std::getline(is, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream ls(line);
    std::size_t n;
    if (ls >> n) return n;
  }
  return 0;
}

// The repository's copy of the shared domains (all but the two large slow-only ones).
const fs::path shared_domains = fs::path(nonobtuse::test::test_data_dir()) / "domains";

const char* const unit_square_1 =
    "4 2 0 0\n"
    "1 0 0\n"
    "2 1 0\n"
    "3 1 1\n"
    "4 0 1\n"
    "4 0\n"
    "1 1 2\n"
    "2 2 3\n"
    "3 3 4\n"
    "4 4 1\n"
    "0\n";

}  // namespace

TEST_CASE("read_poly: every shared polygonal domain parses into closed rings", "[io]") {
  std::vector<fs::path> files = poly_files(shared_domains);
  const std::vector<fs::path> cgshop = poly_files(shared_domains / "cgshop2025");
  REQUIRE(files.size() == 20);  // the 22 polygon domains less the two slow-only ones kept outside
  REQUIRE(cgshop.size() == 35);
  files.insert(files.end(), cgshop.begin(), cgshop.end());
  for (const fs::path& file : files) {
    INFO(file.string());
    Raw_domain d;
    REQUIRE_NOTHROW(d = nonobtuse::read_poly_file(file.string()));
    CHECK(d.source == file.string());
    REQUIRE_FALSE(d.rings.empty());
    std::size_t points = 0;
    for (const Raw_ring& r : d.rings) {
      CHECK(r.points.size() >= 3);
      CHECK(r.labels.size() == r.points.size());
      CHECK(r.role == Raw_ring::Role::unknown);
      points += r.points.size();
    }
    // Nothing lost: every declared vertex is on exactly one ring.
    CHECK(points == header_vertex_count(file));
  }
}

TEST_CASE("read_poly: shared domains give the expected rings and holes", "[io]") {
  const Raw_domain a = nonobtuse::read_poly_file((shared_domains / "triangle_A.poly").string());
  REQUIRE(a.rings.size() == 2);
  CHECK(a.rings[0].points.size() == 26);
  CHECK(a.rings[1].points.size() == 3);
  // Ring 1 starts at vertex 1 and follows segment 1 (29 -> 1) before segment 2 (1 -> 2).
  CHECK(a.rings[0].points[0] == Rational_point{Rational(1, 5), Rational(-1941, 2500)});
  CHECK(a.rings[0].points[1] == Rational_point{Rational(1, 5), Rational(-1981, 2500)});
  CHECK(a.rings[0].labels[0] == "vertex 1 (line 8)");
  CHECK(a.rings[0].labels[1] == "vertex 29 (line 36)");
  REQUIRE(a.hole_points.size() == 1);
  CHECK(a.hole_points[0] == Rational_point{Rational(47, 100), Rational(-1, 2)});

  const Raw_domain g = nonobtuse::read_poly_file((shared_domains / "gmsh_t1_rectangle.poly").string());
  REQUIRE(g.rings.size() == 1);
  const std::vector<Rational_point> expected = {{Rational(0), Rational(0)},
                                                {Rational(1, 10), Rational(0)},
                                                {Rational(1, 10), Rational(3, 10)},
                                                {Rational(0), Rational(3, 10)}};
  CHECK(g.rings[0].points == expected);
  CHECK(g.hole_points.empty());

  const Raw_domain h = nonobtuse::read_poly_file((shared_domains / "burkardt_double_hex.poly").string());
  REQUIRE(h.rings.size() == 3);
  CHECK(h.rings[0].points.size() == 72);
  CHECK(h.rings[1].points.size() == 12);
  CHECK(h.rings[2].points.size() == 12);
  CHECK(h.hole_points.size() == 2);
}

TEST_CASE("read_poly: every shared PSLG is refused with a Domain_error", "[io]") {
  std::vector<fs::path> files = poly_files(shared_domains / "pslg");
  const std::vector<fs::path> cgshop = poly_files(shared_domains / "pslg" / "cgshop2025");
  REQUIRE(files.size() == 8);
  REQUIRE(cgshop.size() == 115);
  files.insert(files.end(), cgshop.begin(), cgshop.end());
  for (const fs::path& file : files) {
    INFO(file.string());
    REQUIRE_THROWS_AS(nonobtuse::read_poly_file(file.string()), Domain_error);
    REQUIRE_THROWS_WITH(nonobtuse::read_poly_file(file.string()),
                        Catch::StartsWith(file.string() + ":") && Catch::Contains("general PSLG"));
  }
  // The fish's tail touches its body at vertex 1: a degree-4 pinch.
  const std::string fish = (shared_domains / "pslg" / "cgal_fish.poly").string();
  REQUIRE_THROWS_WITH(nonobtuse::read_poly_file(fish),
                      Catch::StartsWith(fish + ":8: vertex 1 has 4 segments (lines 24, 25, 36 and 37)"));
}

TEST_CASE("read_poly: 1-based and 0-based ids give the same ring", "[io]") {
  const Raw_domain one = poly(unit_square_1);
  const Raw_domain zero = poly(
      "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n"
      "4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n"
      "0\n");
  REQUIRE(one.rings.size() == 1);
  REQUIRE(zero.rings.size() == 1);
  CHECK(one.rings[0].points == zero.rings[0].points);
  CHECK(one.rings[0].points[2] == Rational_point{Rational(1), Rational(1)});
  CHECK(one.rings[0].labels[0] == "vertex 1 (line 2)");
  CHECK(zero.rings[0].labels[0] == "vertex 0 (line 2)");
  CHECK(one.source == "t.poly");
}

TEST_CASE("read_poly: rings start at the smallest id and follow the first segment in the file", "[io]") {
  // Two squares; segments listed out of order. Vertex 0's first segment is
  // (3, 0), so its ring runs 0, 3, 2, 1; the second ring starts at vertex 4.
  const Raw_domain d = poly(
      "8 2 0 0\n"
      "0 0 0\n1 4 0\n2 4 4\n3 0 4\n"
      "4 1 1\n5 2 1\n6 2 2\n7 1 2\n"
      "8 0\n"
      "0 2 3\n1 6 7\n2 3 0\n3 0 1\n4 7 4\n5 5 4\n6 1 2\n7 5 6\n"
      "1\n0 3/2 3/2\n");
  REQUIRE(d.rings.size() == 2);
  const std::vector<Rational_point> outer = {
      {Rational(0), Rational(0)}, {Rational(0), Rational(4)}, {Rational(4), Rational(4)}, {Rational(4), Rational(0)}};
  CHECK(d.rings[0].points == outer);
  const std::vector<std::string> labels = {"vertex 4 (line 6)", "vertex 7 (line 9)", "vertex 6 (line 8)",
                                           "vertex 5 (line 7)"};
  CHECK(d.rings[1].labels == labels);
  REQUIRE(d.hole_points.size() == 1);
  CHECK(d.hole_points[0] == Rational_point{Rational(3, 2), Rational(3, 2)});
}

TEST_CASE("read_poly: comments, blank lines, CRLF, attributes, markers and regional attributes", "[io]") {
  const Raw_domain d = poly(
      "# header comment\r\n"
      "\r\n"
      "3 2 2 1   # three vertices, two attributes, one marker\r\n"
      "1 0.5 0 7 8 1\r\n"
      "   # a comment between vertices\n"
      "2\t1e1 0   -1.5 2 0\n"
      "3 0 .25 # no attributes, no marker: Triangle defaults them\n"
      "3 1\n"
      "1 1 2 5\n"
      "2 2 3\n"
      "3 3 1 -2\n"
      "0 # no holes\n"
      "1\n"
      "1 0.1 0.1 5 0.5\n");
  REQUIRE(d.rings.size() == 1);
  const std::vector<Rational_point> expected = {
      {Rational(1, 2), Rational(0)}, {Rational(10), Rational(0)}, {Rational(0), Rational(1, 4)}};
  CHECK(d.rings[0].points == expected);
  CHECK(d.rings[0].labels[2] == "vertex 3 (line 7)");
  CHECK(d.hole_points.empty());
}

TEST_CASE("read_poly: unreadable text raises Parse_error at its line", "[io]") {
  using Catch::Contains;
  using Catch::StartsWith;
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 nan 0\n"), StartsWith("t.poly:3: invalid number \"nan\" for x of vertex 2"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 0\n3 1 1.2.3\n"), StartsWith("t.poly:4: invalid number \"1.2.3\""));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 inf\n"), StartsWith("t.poly:3:") && Contains("y of vertex 2"));
  CHECK_THROWS_WITH(poly("0 2 0 0\n"), StartsWith("t.poly:1:") && Contains("not supported"));
  CHECK_THROWS_WITH(poly("4 3 0 0\n"), StartsWith("t.poly:1:") && Contains("dimension must be 2"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n2 0 0\n"), StartsWith("t.poly:2:") && Contains("expected 0 or 1"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n3 1 0\n"), StartsWith("t.poly:3:") && Contains("consecutive"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1\n"), StartsWith("t.poly:3:") && Contains("2 fields"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 0 9\n"), StartsWith("t.poly:3:") && Contains("4 fields"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1.5 0 0\n"), StartsWith("t.poly:2:") && Contains("not an integer"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 0\n"), StartsWith("t.poly:3: unexpected end of file") &&
                                                         Contains("vertex 3 of 4"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n"),
                    StartsWith("t.poly:5: unexpected end of file") && Contains("segment header"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 5\n0\n"),
                    StartsWith("t.poly:10:") && Contains("refers to vertex 5"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n3 2 3\n"),
                    StartsWith("t.poly:8:") && Contains("segment id 3, expected 2"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n"),
                    StartsWith("t.poly:10: unexpected end of file") && Contains("hole count"));
  CHECK_THROWS_WITH(poly(std::string(unit_square_1, std::strlen(unit_square_1) - 2) + "1\n2 0.5 0.5\n"),
                    StartsWith("t.poly:12:") && Contains("hole id 2, expected 1"));
  CHECK_THROWS_WITH(poly(""), StartsWith("t.poly:1: unexpected end of file"));
  CHECK_THROWS_AS(poly("4 2 0 0\n1 0 0x1\n"), Parse_error);
}

TEST_CASE("read_poly: PSLG features raise Domain_error naming the vertex or segment", "[io]") {
  using Catch::Contains;
  using Catch::StartsWith;
  const std::string v5 = "5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 2 2\n";
  // Vertex 5 not on any segment.
  CHECK_THROWS_WITH(poly(v5 + "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n"),
                    StartsWith("t.poly:6: vertex 5 is not on any segment"));
  // Dangling edge 3-5: vertex 3 has degree 3, vertex 5 degree 1.
  CHECK_THROWS_WITH(poly(v5 + "5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 3 5\n0\n"),
                    StartsWith("t.poly:4: vertex 3 has 3 segments (lines 9, 10 and 12)") &&
                        Contains("general PSLG, not a polygonal domain"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n3 0\n1 1 2\n2 2 3\n3 3 4\n0\n"),
                    StartsWith("t.poly:2: vertex 1 has 1 segment (line 7)"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 2 1\n0\n"),
                    StartsWith("t.poly:11: duplicate segment: segment 5") && Contains("segment 1 (line 7)"));
  CHECK_THROWS_WITH(poly("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0\n1 1 2\n2 2 3\n3 3 3\n4 3 4\n5 4 1\n0\n"),
                    StartsWith("t.poly:9: zero-length segment: segment 3"));
  CHECK_THROWS_AS(poly(v5 + "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n"), Domain_error);
}

TEST_CASE("read_poly: read_poly_file and read_domain_file report unreadable files", "[io]") {
  const std::string missing = "/nonexistent/nonobtuse/none.poly";
  CHECK_THROWS_AS(nonobtuse::read_poly_file(missing), Parse_error);
  CHECK_THROWS_WITH(nonobtuse::read_poly_file(missing), "cannot open " + missing);
  CHECK_THROWS_WITH(nonobtuse::read_domain_file(missing), "cannot open " + missing);
  CHECK_THROWS_WITH(nonobtuse::read_domain_file("mesh.off"), Catch::Contains("unsupported file type \".off\""));
  CHECK_THROWS_WITH(nonobtuse::read_domain_file("/tmp.d/mesh"), Catch::Contains("(no extension)"));
  // A directory named like a .poly file opens as a stream but cannot be read.
  const fs::path dir = fs::temp_directory_path() / ("nonobtuse_io_" + std::to_string(::getpid()) + ".poly");
  fs::create_directory(dir);
  CHECK_THROWS_WITH(nonobtuse::read_domain_file(dir.string()), "cannot open " + dir.string() + ": it is a directory");
  fs::remove(dir);
}

TEST_CASE("read_poly: read_domain_file reads .poly by extension, in any letter case", "[io]") {
  const fs::path file = fs::temp_directory_path() / ("nonobtuse_io_" + std::to_string(::getpid()) + ".POLY");
  { std::ofstream(file) << unit_square_1; }
  const Raw_domain d = nonobtuse::read_domain_file(file.string());
  fs::remove(file);
  REQUIRE(d.rings.size() == 1);
  CHECK(d.rings[0].points == poly(unit_square_1).rings[0].points);
  CHECK(d.source == file.string());
}

TEST_CASE("read_poly: every field's message, named only when it fails, is the text main gave", "[io]") {
  // Each message below is what nonobtuse-mesh printed (after "nonobtuse-mesh: ") before the field
  // names were made lazily and the numbers read in 64 bits.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"3 2 0 0\n1 0 0\n2 1 0\n",
       "t.poly:3: unexpected end of file, expected vertex 3 of 3"},
      {"3 2 0 0\n1 0 0\n2 1\n",
       "t.poly:3: vertex 2: 2 fields, expected 3"},
      {"3 2 0 0\n1 0\n",
       "t.poly:2: the first vertex: 2 fields, expected 3"},
      {"3 2 0 0\n1 0 0\n2 1 x\n",
       "t.poly:3: invalid number \"x\" for y of vertex 2: unexpected character 'x' at position 1"},
      {"3 2 0 0\n1 0 0\n2 1e 0\n",
       "t.poly:3: invalid number \"1e\" for x of vertex 2: exponent has no digits"},
      {"3 2 1 1\n1 0 0 0.5 1\n2 1 0 z 1\n",
       "t.poly:3: invalid number \"z\" for attribute of vertex 2: unexpected character 'z' at position 1"},
      {"3 2 1 1\n1 0 0 0.5 1\n2 1 0 0.5 1.5\n",
       "t.poly:3: \"1.5\" for boundary marker of vertex 2 is not an integer"},
      {"3 2 1 1\n1 0 0 0.5 1\n2 1 0 0.5 99999999999\n",
       "t.poly:3: \"99999999999\" for boundary marker of vertex 2 is too large"},
      {"3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n",
       "t.poly:7: unexpected end of file, expected segment 3 of 3"},
      {"3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2\n",
       "t.poly:7: segment 2: 2 fields, expected 3"},
      {"3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 q\n",
       "t.poly:7: invalid number \"q\" for an endpoint of segment 2: unexpected character 'q' at position 1"},
      {"3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 7\n",
       "t.poly:7: segment 2 refers to vertex 7, but vertex ids run from 1 to 3"},
      {"3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 1\n1 1 2 0\n2 2 3 -0.5\n",
       "t.poly:7: \"-0.5\" for boundary marker of segment 2 is not an integer"},
      {"3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 2\n3 3 1\n0\n",
       "t.poly:7: zero-length segment: segment 2 joins vertex 2 to itself"},
      {"3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 1\n3 3 1\n0\n",
       "t.poly:7: duplicate segment: segment 2 joins vertex 2 and vertex 1 like segment 1 (line 6)"},
      {"-3 2 0 0\n",
       "t.poly:1: the vertex count is negative"},
      {"3 2 0 0\n1 0 0\n3 1 0\n",
       "t.poly:3: vertex id 3, expected 2 (ids must be consecutive)"},
      {"3 2 0 0\n1 0 0\n2 +1 -.0\n3 0 1/0\n",
       "t.poly:4: invalid number \"1/0\" for y of vertex 3: zero denominator"},
      {"3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1e1\n0\n",
       "t.poly:8: segment 3 refers to vertex 10, but vertex ids run from 1 to 3"},
  };
  for (const auto& [text, message] : cases) {
    INFO(text);
    std::string got;
    try {
      poly(text);
    } catch (const nonobtuse::Error& e) { got = e.what(); }
    CHECK(got == message);
  }
  // Signs and integral decimals are ids and markers too.
  CHECK(poly("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n+2 2 3\n3 3 1.0\n0\n").rings.size() == 1);
}
