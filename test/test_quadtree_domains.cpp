// Paper sections 3 and 4 on real domains: every shared polygon domain (snapped
// where decimal), all 35 CG:SHOP 2025 instances unsnapped, and 1000 random
// polygons with holes. Every invariant is checked against exact oracles that
// do not use the tree (test/support/quadtree_checks.h).
#include "support/domain_table.h"
#include "support/quadtree_checks.h"
#include "support/random_domains.h"

#include <nonobtuse/Quadtree_2.h>

#include <catch2/catch.hpp>

using namespace nonobtuse;

namespace {

void check_file(const std::string& path, const Domain_options& opt) {
  INFO(path);
  const Raw_domain raw = read_domain_file(path);
  const Polygonal_domain_2<> domain(raw, opt);
  const Quadtree_2 qt(domain);
  const auto r = test::check_quadtree(qt);
  INFO(r.why);
  CHECK(r.ok);
  CHECK(r.checked_vertices == domain.number_of_vertices());
  CHECK(r.leaves == qt.statistics().leaves);
}

}  // namespace

TEST_CASE("quadtree sections 3-4: shared polygon domains", "[quadtree][domains]") {
  for (const auto& d : test::shared_polygon_domains()) {
    if (d.slow) continue;
    check_file(test::domain_path(d.file), test::options_for(d));
  }
}

TEST_CASE("quadtree sections 3-4: large shared domains", "[quadtree][domains][slow]") {
  for (const auto& d : test::shared_polygon_domains())
    if (d.slow) check_file(test::domain_path(d.file), test::options_for(d));
}

TEST_CASE("quadtree sections 3-4: CG:SHOP 2025 instances, unsnapped", "[quadtree][domains][cgshop]") {
  const auto files = test::cgshop2025_files();
  REQUIRE(files.size() == 35);
  for (const auto& f : files) check_file(f, {});
}

TEST_CASE("quadtree sections 3-4: 1000 random polygons with holes", "[quadtree][random]") {
  std::size_t two_edge = 0, separate = 0, exterior = 0;
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    const Raw_domain raw = test::random_domain(seed);
    INFO(test::describe(raw));
    const Polygonal_domain_2<> domain(raw);
    const Quadtree_2 qt(domain);
    const auto r = test::check_quadtree(qt);
    INFO(r.why);
    REQUIRE(r.ok);
    two_edge += qt.statistics().two_edge;
    separate += qt.statistics().separate_edges;
    exterior += qt.statistics().exterior;
  }
  // The sample must exercise the rare kinds, or the checks above prove little.
  CHECK(two_edge > 100);
  CHECK(separate > 100);
  CHECK(exterior > 1000);
}
