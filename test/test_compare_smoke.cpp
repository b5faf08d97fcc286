// Smoke test of the CGAL comparison (benchmark/compare_with_cgal.h): on two
// small shared domains our mesh has no obtuse triangle and passes check_mesh,
// every CGAL mesher produced its row, and CGAL's in-domain faces cover the
// domain (hole seeds keep the hole of triangle_A empty). Plus the exact
// obtuse counter on hand-made triangles.
#include "../benchmark/compare_with_cgal.h"
#include "support/domain_table.h"

#include <CGAL/Polygon_2_algorithms.h>
#include <catch2/catch.hpp>

#include <set>
#include <sstream>

using namespace compare_with_cgal;
using nonobtuse::ratio;

namespace {

const nonobtuse::test::Shared_domain& table_entry(const std::string& file) {
  for (const auto& d : nonobtuse::test::shared_polygon_domains())
    if (file == d.file) return d;
  FAIL("not in the domain table: " << file);
  throw;
}

}  // namespace

TEST_CASE("compare with CGAL: exact obtuse count and angles", "[compare]") {
  Mesh_measure m;
  m.add({0, 0}, {1, 0}, {0, 1});                         // right
  m.add({0, 0}, {4, 0}, {ratio(1, 2), ratio(1, 10)});    // obtuse at the apex
  m.add({0, 0}, {2, 0}, {1, 3});                         // acute
  m.finish();
  CHECK(m.triangles == 3);
  CHECK(m.obtuse == 1);
  CHECK(m.max_angle > 90);
  Mesh_measure r;
  r.add({0, 0}, {1, 0}, {0, 1});
  r.finish();
  CHECK(r.obtuse == 0);
  CHECK(r.max_angle == 90);  // decided exactly, not rounded
  CHECK(r.min_angle == Approx(45));
}

TEST_CASE("compare with CGAL: two small shared domains", "[compare]") {
  Compare_options opt;
  opt.bisection_steps = 4;
  std::vector<Compare_row> all;
  for (const char* file : {"triangle_A.poly", "p2t_deadly_quad.poly"}) {
    INFO(file);
    const auto& entry = table_entry(file);
    const std::string path = nonobtuse::test::domain_path(file);
    const std::vector<Compare_row> rows = compare_file(path, entry.precision, opt);
    REQUIRE(rows.size() >= 4);
    const Compare_row& ours = rows.front();
    CHECK(ours.method == "nonobtuse");
    CHECK(ours.domain == base_name(file));
    CHECK(ours.obtuse == 0);
    CHECK(ours.check == "ok");
    CHECK(ours.max_angle <= 90);
    CHECK(ours.triangles > 0);
    std::set<std::string> methods;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      INFO(rows[i].method);
      methods.insert(rows[i].method);
      CHECK(rows[i].triangles > 0);
      CHECK(rows[i].vertices >= 3);
      CHECK(rows[i].ratio > 0);
      CHECK(rows[i].obtuse_rounded == rows[i].obtuse);  // CGAL's coordinates are doubles already
    }
    CHECK(methods.count("cgal_gabriel") == 1);
    CHECK(methods.count("cgal_delaunay") == 1);
    CHECK(methods.count("cgal_mesh_2") == 1);
    all.insert(all.end(), rows.begin(), rows.end());
  }
  // Our meshes are far denser than CGAL's unbounded refinement, so the sized
  // run happens, and its vertex count is near ours.
  for (const auto& r : all)
    if (r.method == "cgal_mesh_2_sized") {
      const Compare_row& ours = *std::find_if(all.begin(), all.end(), [&](const Compare_row& o) {
        return o.domain == r.domain && o.method == "nonobtuse";
      });
      CHECK(double(r.vertices) > 0.5 * double(ours.vertices));
      CHECK(double(r.vertices) < 2.0 * double(ours.vertices));
    }
  CHECK(std::count_if(all.begin(), all.end(), [](const Compare_row& r) { return r.method == "cgal_mesh_2_sized"; }) ==
        2);

  std::ostringstream json, table;
  print_json(json, all);
  print_table(table, all);
  const std::string j = json.str(), t = table.str();
  CHECK(std::count(j.begin(), j.end(), '\n') == long(all.size()));
  CHECK(j.find("\"method\": \"nonobtuse\"") != std::string::npos);
  CHECK(std::count(t.begin(), t.end(), '\n') == long(all.size() + 1));
}

TEST_CASE("compare with CGAL: hole seeds keep triangle_A's hole empty", "[compare]") {
  const auto& entry = table_entry("triangle_A.poly");
  nonobtuse::Domain_options o;
  o.precision = entry.precision;
  const nonobtuse::Polygonal_domain_2<> d(
      nonobtuse::read_domain_file(nonobtuse::test::domain_path("triangle_A.poly")), o);
  const Rings rings = d.rational_rings();
  REQUIRE(rings.size() == 2);
  const Cgal_input in = cgal_input(rings);
  CHECK(in.not_double == 0);
  const std::vector<Point> seeds = hole_seeds(in);
  CHECK(seeds.size() == 1);
  double ms = 0;
  for (Cgal_method method : {Cgal_method::gabriel, Cgal_method::delaunay, Cgal_method::mesh_2}) {
    const Cgal_mesh m = run_cgal(in, method, seeds, 0, ms);
    // Every in-domain face of CGAL's mesh has its centroid strictly inside the
    // exact domain (outer ring, outside the hole), decided exactly on the
    // double coordinates CGAL produced: the hole stays empty.
    REQUIRE(!m.triangles.empty());
    for (const auto& t : m.triangles) {
      Rational cx = 0, cy = 0;
      for (std::size_t k : t) {
        cx += Rational(m.vertices[k].x());
        cy += Rational(m.vertices[k].y());
      }
      cx /= 3;
      cy /= 3;
      int crossings = 0;  // even-odd over all rings, exact
      for (const auto& ring : rings)
        for (std::size_t i = 0; i < ring.size(); ++i) {
          const Rational_point& a = ring[i];
          const Rational_point& b = ring[(i + 1) % ring.size()];
          if ((a.y > cy) != (b.y > cy)) {
            const Rational x = a.x + (cy - a.y) * (b.x - a.x) / (b.y - a.y);
            if (x > cx) ++crossings;
          }
        }
      INFO(int(method));
      REQUIRE(crossings % 2 == 1);
    }
  }
  // The seed lies inside the hole ring (the second ring, clockwise).
  std::vector<Point> hole;
  for (const Rational_point& p : rings[1]) hole.emplace_back(CGAL::to_double(p.x), CGAL::to_double(p.y));
  CHECK(CGAL::bounded_side_2(hole.begin(), hole.end(), seeds.front(), K()) == CGAL::ON_BOUNDED_SIDE);
}
