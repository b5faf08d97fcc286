// make_nonobtuse_mesh_2: the CGAL entry point with named parameters, on every
// accepted domain type, with both exact kernels; the filled triangulation is
// valid and its in-domain faces are the mesher's triangles.
#include "support/random_domains.h"

#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/make_nonobtuse_mesh_2.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>

#include <catch2/catch.hpp>

#include <sstream>

using namespace nonobtuse;

namespace {
template <class K>
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<K>, CGAL::Delaunay_mesh_face_base_2<K>>,
    CGAL::Exact_predicates_tag>;

template <class CT>
std::size_t in_domain_faces(const CT& ct) {
  std::size_t n = 0;
  for (auto f : ct.finite_face_handles()) n += f->is_in_domain();
  return n;
}

template <class K>
CGAL::Polygon_2<K> square(int x0, int y0, int s) {
  CGAL::Polygon_2<K> p;
  p.push_back(typename K::Point_2(x0, y0));
  p.push_back(typename K::Point_2(x0 + s, y0));
  p.push_back(typename K::Point_2(x0 + s, y0 + s));
  p.push_back(typename K::Point_2(x0, y0 + s));
  return p;
}
}  // namespace

TEST_CASE("make_nonobtuse_mesh_2: every domain type, named parameters, valid CGAL output", "[cgal][make]") {
  using K = CGAL::Epeck;
  CGAL::Polygon_2<K> outer = square<K>(0, 0, 16), hole = square<K>(5, 5, 3);
  hole.reverse_orientation();
  const CGAL::Polygon_with_holes_2<K> pwh(outer, &hole, &hole + 1);
  Cdt<K> a, b, c, d;
  const Mesh_statistics sa = make_nonobtuse_mesh_2(pwh, a);
  const Mesh_statistics sb = make_nonobtuse_mesh_2(outer, b, parameters::verify(true, parameters::max_depth(30)));
  const std::vector<CGAL::Polygon_with_holes_2<K>> two = {pwh, CGAL::Polygon_with_holes_2<K>(square<K>(20, 0, 4))};
  const Mesh_statistics sc = make_nonobtuse_mesh_2(two, c);
  const Polygonal_domain_2<K> dom(pwh);
  const Mesh_statistics sd = make_nonobtuse_mesh_2(dom, d);
  for (const auto* ct : {&a, &b, &c, &d}) CHECK(ct->is_valid());
  CHECK(in_domain_faces(a) == sa.triangles);
  CHECK(in_domain_faces(b) == sb.triangles);
  CHECK(in_domain_faces(c) == sc.triangles);
  CHECK(in_domain_faces(d) == sd.triangles);
  CHECK(sa.triangles == sd.triangles);
  CHECK(sc.triangles > sa.triangles);  // the second polygon adds triangles
  CHECK(sb.triangles < sa.triangles);  // no hole: fewer constraints, fewer triangles
}

TEST_CASE("make_nonobtuse_mesh_2: precision reaches the domain: a non-dyadic input without it is an error",
          "[cgal][make]") {
  using K = CGAL::Epeck;
  CGAL::Polygon_2<K> p;
  p.push_back(K::Point_2(0, 0));
  p.push_back(K::Point_2(K::FT(1) / 10, 0));  // 1/10: not dyadic
  p.push_back(K::Point_2(K::FT(1) / 10, K::FT(3) / 10));
  p.push_back(K::Point_2(0, K::FT(3) / 10));
  Cdt<K> ct;
  CHECK_THROWS_AS(make_nonobtuse_mesh_2(p, ct), Domain_error);
  const Mesh_statistics s = make_nonobtuse_mesh_2(p, ct, parameters::precision(12));
  CHECK(ct.is_valid());
  CHECK(in_domain_faces(ct) == s.triangles);
  CHECK_THROWS_AS(make_nonobtuse_mesh_2(p, ct, parameters::precision(12, parameters::max_depth(8))), Domain_error);
}

TEST_CASE("make_nonobtuse_mesh_2: Epeck and Simple_cartesian<Gmpq> give the same triangulation", "[cgal][make][traits]") {
  using SC = CGAL::Simple_cartesian<CGAL::Gmpq>;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const Raw_domain raw = test::random_domain(seed);
    const Polygonal_domain_2<CGAL::Epeck> da(raw);
    const Polygonal_domain_2<SC> db(raw);
    Cdt<CGAL::Epeck> a;
    Cdt<SC> b;
    const Mesh_statistics sa = make_nonobtuse_mesh_2(da, a);
    const Mesh_statistics sb = make_nonobtuse_mesh_2(db, b);
    REQUIRE(a.is_valid());
    REQUIRE(b.is_valid());
    CHECK(sa.triangles == sb.triangles);
    CHECK(a.number_of_vertices() == b.number_of_vertices());
    CHECK(in_domain_faces(a) == in_domain_faces(b));
  }
}
