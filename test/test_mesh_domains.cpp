// The whole pipeline (sections 3-5) on real and random domains: every mesh is
// checked exactly by the mesher (per leaf) and again here by the independent
// mesh checker: distinct vertices, every triangle counter-clockwise with
// positive area and no obtuse angle, and the triangles tile the domain
// (boundary chain equals the domain's boundary, with orientation).
#include "support/domain_table.h"
#include "support/random_domains.h"

#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/mesh/check_mesh.h>

#include <catch2/catch.hpp>

#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>

#include <set>

using namespace nonobtuse;

namespace {

Mesh_statistics mesh_and_check(const Polygonal_domain_2<>& domain) {
  const Quadtree_mesher_2 mesher(domain);
  const auto r = check_mesh(mesher.mesh(), domain.rational_rings());
  INFO(r.why);
  REQUIRE(r.ok);
  REQUIRE(mesher.mesh().number_of_triangles() > 0);
  CHECK(mesher.statistics().fallbacks == 0);
  CHECK(mesher.statistics().max_angle <= 90);
  return mesher.statistics();
}

}  // namespace

TEST_CASE("mesh sections 3-5: shared polygon domains", "[mesh][domains]") {
  for (const auto& d : test::shared_polygon_domains()) {
    if (d.slow) continue;
    INFO(d.file);
    mesh_and_check(Polygonal_domain_2<>(read_domain_file(test::domain_path(d.file)), test::options_for(d)));
  }
}

TEST_CASE("mesh sections 3-5: large shared domains", "[mesh][domains][slow]") {
  for (const auto& d : test::shared_polygon_domains()) {
    if (!d.slow) continue;
    INFO(d.file);
    mesh_and_check(Polygonal_domain_2<>(read_domain_file(test::domain_path(d.file)), test::options_for(d)));
  }
}

TEST_CASE("mesh sections 3-5: CG:SHOP 2025 instances, unsnapped", "[mesh][domains][cgshop]") {
  for (const auto& f : test::cgshop2025_files()) {
    INFO(f);
    mesh_and_check(Polygonal_domain_2<>(read_domain_file(f)));
  }
}

TEST_CASE("mesh sections 3-5: 1000 random polygons with holes", "[mesh][random]") {
  std::map<std::string, std::size_t> cases;
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    const Raw_domain raw = test::random_domain(seed);
    INFO(test::describe(raw));
    const Mesh_statistics s = mesh_and_check(Polygonal_domain_2<>(raw));
    for (const auto& [name, n] : s.cases) cases[name] += n;
  }
  // The random sample reaches every family.
  auto hits = [&](const std::string& prefix) {
    std::size_t n = 0;
    for (const auto& [name, k] : cases)
      if (name.rfind(prefix, 0) == 0 || name.find("+" + prefix) != std::string::npos) n += k;
    return n;
  };
  CHECK(hits("interior") > 0);
  CHECK(hits("BL") > 0);
  CHECK(hits("BR") > 0);
  CHECK(hits("AR") > 0);
  CHECK(hits("BA") + hits("BB") > 0);
}

TEST_CASE("mesh vertex info: every vertex knows where it came from", "[mesh][vertex-info]") {
  std::size_t counts[5] = {0, 0, 0, 0, 0};
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Polygonal_domain_2<> domain(test::random_domain(seed));
    const Quadtree_mesher_2 mesher(domain);
    const Exact_mesh_2& m = mesher.mesh();
    REQUIRE(m.vertex_origin.size() == m.vertices.size());
    std::set<std::pair<Rational, Rational>> inputs;
    for (const auto& ring : mesher.rings())
      for (const auto& p : ring) inputs.insert({p.x, p.y});
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      const Vertex_origin& o = m.vertex_origin[i];
      ++counts[o.kind];
      REQUIRE(o.case_index < m.case_names.size());
      // Exactly the input vertices are marked as such.
      CHECK((o.kind == Vertex_origin::input_vertex) == (inputs.count({m.vertices[i].x, m.vertices[i].y}) == 1));
    }
  }
  for (std::size_t k = 0; k < 5; ++k) {
    INFO(to_string(Vertex_origin::Kind(k)));
    CHECK(counts[k] > 0);
  }
}

TEST_CASE("mesh traits: Epeck and Simple_cartesian<Gmpq> give identical meshes", "[mesh][traits]") {
  using SC = CGAL::Simple_cartesian<CGAL::Gmpq>;
  for (std::uint64_t seed = 100; seed < 120; ++seed) {
    const Raw_domain raw = test::random_domain(seed);
    const Polygonal_domain_2<CGAL::Epeck> a(raw);
    const Polygonal_domain_2<SC> b(raw);
    const Quadtree_mesher_2 ma(a);
    const Quadtree_mesher_2 mb(b);
    REQUIRE(ma.mesh().vertices == mb.mesh().vertices);
    REQUIRE(ma.mesh().triangles == mb.mesh().triangles);
  }
}
