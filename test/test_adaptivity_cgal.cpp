// Section 6 and CGAL: a triangulation filled from an Adaptive_quadtree_mesh_2
// follows every change set (Triangulation_updater_2): is_valid() holds, the
// in-domain faces are exactly our triangles, the constrained edges are
// exactly the domain's boundary pieces, and vertex infos are set.
#include "support/domain_table.h"
#include "support/random_domains.h"

#include <nonobtuse/Triangulation_updater_2.h>

#include <catch2/catch.hpp>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <random>
#include <set>

using namespace nonobtuse;

namespace {

using K = CGAL::Epeck;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<Vertex_origin, K>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<Vb, CGAL::Delaunay_mesh_face_base_2<K>>, CGAL::Exact_predicates_tag>;
using Mesh = Adaptive_quadtree_mesh_2<K>;
using Triple = std::array<std::pair<Rational, Rational>, 3>;

Triple canonical(std::array<Rational_point, 3> p) {
  // Rotate so the smallest point comes first (orientation kept).
  std::size_t m = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::pair(p[i].x, p[i].y) < std::pair(p[m].x, p[m].y)) m = i;
  Triple t;
  for (std::size_t i = 0; i < 3; ++i) t[i] = {p[(m + i) % 3].x, p[(m + i) % 3].y};
  return t;
}

Rational_point exact_point(const K::Point_2& q) { return {internal::to_rational(q.x()), internal::to_rational(q.y())}; }

void require_same(const Mesh& m, const Cdt& cdt) {
  REQUIRE(cdt.is_valid());
  std::multiset<Triple> ours, theirs;
  for (std::uint32_t t = 0; t < m.triangle_slots(); ++t)
    if (m.is_triangle(t)) {
      const auto& f = m.triangle(t);
      ours.insert(canonical({m.point(f[0]), m.point(f[1]), m.point(f[2])}));
    }
  std::size_t constrained = 0, boundary = 0;
  for (auto f : cdt.finite_face_handles()) {
    for (int i = 0; i < 3; ++i) constrained += f->is_constrained(i);
    if (!f->is_in_domain()) continue;
    theirs.insert(canonical({exact_point(f->vertex(0)->point()), exact_point(f->vertex(1)->point()),
                             exact_point(f->vertex(2)->point())}));
    for (int i = 0; i < 3; ++i) {
      const bool out = cdt.is_infinite(f->neighbor(i)) || !f->neighbor(i)->is_in_domain();
      boundary += out;
      if (out) REQUIRE(f->is_constrained(i));
    }
  }
  REQUIRE(ours == theirs);
  // Every boundary piece is constrained (from its in-domain side, counted
  // above); a fill face may add the same edge from its side, nothing more.
  REQUIRE(constrained >= boundary);
  REQUIRE(constrained <= 2 * boundary);
  for (auto v : cdt.finite_vertex_handles()) REQUIRE(v->info().kind <= Vertex_origin::steiner);
}

}  // namespace

TEST_CASE("section 6: a CGAL triangulation follows every change set", "[adaptivity][cgal]") {
  test::Random_domain_options holes;
  holes.max_holes = 3;
  std::vector<Polygonal_domain_2<K>> domains;
  domains.emplace_back(test::random_domain(17, holes));
  {
    Domain_options o;
    o.precision = 14;
    domains.emplace_back(read_domain_file(test::shared_dir() + "/domains/cgal_lettre_A_2.poly"), o);
  }
  for (const auto& d : domains) {
    Mesh m(d);
    Cdt cdt;
    Triangulation_updater_2<Cdt> link(m, cdt);
    require_same(m, cdt);
    std::mt19937_64 rng(99);
    std::size_t in_place = 0, rebuilt = 0;
    for (int op = 0; op < 200; ++op) {
      std::vector<std::int32_t> leaves;
      for (std::int32_t n : m.quadtree().leaves())
        if (m.quadtree().node(n).in_domain()) leaves.push_back(n);
      const std::int32_t n = leaves[rng() % leaves.size()];
      Mesh_changes c;
      if (rng() % 2 == 0 && m.quadtree().node(n).cell.level < m.base_level(n) + 3) c = m.refine_leaf(n);
      else c = m.coarsen_leaves({n});
      const Triangulation_update_report r = link.update(m, c);
      (r.in_place ? in_place : rebuilt) += 1;
      for (std::uint32_t t : c.triangles_added) {
        const auto& f = m.triangle(t);
        const auto h = link.face(t);
        REQUIRE(h->is_in_domain());
        for (int i = 0; i < 3; ++i) REQUIRE(exact_point(h->vertex(i)->point()) == m.point(f[std::size_t(i)]));
      }
      if (op % 20 == 19) require_same(m, cdt);
    }
    require_same(m, cdt);
    CHECK(in_place > 20);
    INFO("in place " << in_place << ", rebuilt " << rebuilt);
    CHECK(in_place + rebuilt == 200);
  }
}
