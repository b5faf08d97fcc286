// Section 6 and CGAL: a triangulation filled from an Adaptive_quadtree_mesh_2
// follows every change set (Triangulation_updater_2): is_valid() holds, the
// in-domain faces are exactly our triangles, the constrained edges are
// exactly the domain's boundary pieces, and vertex infos are set.
#include "support/domain_table.h"
#include "support/random_domains.h"

#include "support/cgal_mesh_compare.h"

#include <catch2/catch.hpp>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <random>
#include <set>

using namespace nonobtuse;
using nonobtuse::test::Cdt;
using nonobtuse::test::exact_point;
using nonobtuse::test::K;
using nonobtuse::test::require_same;
using Mesh = Adaptive_quadtree_mesh_2<K>;

TEST_CASE("section 6: a CGAL triangulation follows every change set", "[adaptivity][cgal]") {
  test::Random_domain_options holes;
  holes.max_holes = 3;
  std::vector<Polygonal_domain_2<K>> domains;
  domains.emplace_back(test::random_domain(17, holes));
  {
    Domain_options o;
    o.precision = 14;
    domains.emplace_back(read_domain_file(test::domain_path("cgal_lettre_A_2.poly")), o);
  }
  for (const auto& d : domains) {
    Mesh m(d);
    Cdt cdt;
    Triangulation_updater_2<Cdt> link(m, cdt);
    require_same(m, cdt);
    std::mt19937_64 rng(99);
    std::size_t in_place = 0, rebuilt = 0, split = 0, joined = 0;
    for (int op = 0; op < 120; ++op) {
      std::vector<std::int32_t> leaves;
      for (std::int32_t n : m.quadtree().leaves())
        if (m.quadtree().node(n).in_domain()) leaves.push_back(n);
      const std::int32_t n = leaves[rng() % leaves.size()];
      Mesh_changes c;
      if (rng() % 2 == 0 && m.quadtree().node(n).cell().level < m.base_level(n) + 3) c = m.refine_leaf(n);
      else c = m.coarsen_leaves({n});
      const Triangulation_update_report r = link.update(m, c);
      (r.in_place ? in_place : rebuilt) += 1;
      INFO("operation " << op << (r.in_place ? "" : ": rebuilt because ") << r.rebuilt_because);
      split += r.pieces_split;
      joined += r.pieces_joined;
      for (std::uint32_t t : c.triangles_added) {
        const auto& f = m.triangle(t);
        const auto h = link.face(t);
        REQUIRE(h->is_in_domain());
        for (int i = 0; i < 3; ++i) REQUIRE(exact_point(h->vertex(i)->point()) == m.point(f[std::size_t(i)]));
      }
      if (op % 10 == 9) require_same(m, cdt);  // is_valid() (constrained Delaunay), our faces, the boundary pieces
    }
    require_same(m, cdt);
    INFO("in place " << in_place << ", rebuilt " << rebuilt << ", boundary pieces split " << split << ", joined "
                     << joined);
    // Every change in place, those that split or join boundary pieces too
    // (the fill faces outside are replaced and flipped Delaunay again).
    CHECK(in_place == 120);
    CHECK(rebuilt == 0);
    CHECK(split > 10);
    CHECK(joined > 5);
  }
}

TEST_CASE("section 6: a combined change set that reuses vertex slots updates the CGAL triangulation correctly",
          "[adaptivity][cgal]") {
  // refine leaf a, then (combined) coarsen it back and refine leaf b: the
  // coarsening frees vertex slots that b's refinement reuses, so one id is
  // both removed (the old vertex) and added (the new one). The in-place
  // update keys edges by id; it must notice and re-export, never mix them.
  Domain_options o;
  o.precision = 14;
  const Polygonal_domain_2<K> d(read_domain_file(test::domain_path("cgal_lettre_A_2.poly")), o);
  Mesh m(d);
  Cdt cdt;
  Triangulation_updater_2<Cdt> link(m, cdt);
  std::vector<std::int32_t> leaves;
  for (std::int32_t n : m.quadtree().leaves())
    if (m.quadtree().node(n).in_domain()) leaves.push_back(n);
  std::size_t reused = 0;
  for (std::size_t k = 0; k + 1 < leaves.size() && k < 400; k += 37) {
    const std::int32_t a = leaves[k], b = leaves[k + 1];
    if (!m.quadtree().node(a).is_leaf() || !m.quadtree().node(b).is_leaf()) continue;
    link.update(m, m.refine_leaf(a));
    const Mesh_changes down = m.coarsen_leaves({m.quadtree().node(a).first_child});
    if (!m.quadtree().node(b).is_leaf()) continue;
    const Mesh_changes both = combine(down, m.refine_leaf(b));
    std::set<std::uint32_t> removed(both.vertices_removed.begin(), both.vertices_removed.end());
    for (std::uint32_t v : both.vertices_added) reused += removed.count(v);
    link.update(m, both);
    require_same(m, cdt);
  }
  CHECK(reused > 0);  // the case this test is for did occur
}
