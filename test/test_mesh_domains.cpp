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
    mesh_and_check(Polygonal_domain_2<>(read_domain_file(test::shared_dir() + "/domains/" + d.file), test::options_for(d)));
  }
}

TEST_CASE("mesh sections 3-5: large shared domains", "[mesh][domains][slow]") {
  for (const auto& d : test::shared_polygon_domains()) {
    if (!d.slow) continue;
    INFO(d.file);
    mesh_and_check(Polygonal_domain_2<>(read_domain_file(test::shared_dir() + "/domains/" + d.file), test::options_for(d)));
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
