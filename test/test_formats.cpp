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
