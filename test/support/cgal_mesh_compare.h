// The live mesh against a CGAL triangulation kept in step with it
// (Triangulation_updater_2): is_valid(), the in-domain faces exactly our
// triangles (as exact point triples), every boundary piece constrained,
// vertex infos set.
#ifndef NONOBTUSE_TEST_SUPPORT_CGAL_MESH_COMPARE_H
#define NONOBTUSE_TEST_SUPPORT_CGAL_MESH_COMPARE_H

#include <nonobtuse/Triangulation_updater_2.h>

#include <catch2/catch.hpp>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <set>

namespace nonobtuse {
namespace test {

using K = CGAL::Epeck;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<Vertex_origin, K>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<Vb, CGAL::Delaunay_mesh_face_base_2<K>>, CGAL::Exact_predicates_tag>;
using Mesh = Adaptive_quadtree_mesh_2<K>;
using Triple = std::array<std::pair<Rational, Rational>, 3>;

inline Triple canonical(std::array<Rational_point, 3> p) {
  // Rotate so the smallest point comes first (orientation kept).
  std::size_t m = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::pair(p[i].x, p[i].y) < std::pair(p[m].x, p[m].y)) m = i;
  Triple t;
  for (std::size_t i = 0; i < 3; ++i) t[i] = {p[(m + i) % 3].x, p[(m + i) % 3].y};
  return t;
}

inline Rational_point exact_point(const K::Point_2& q) { return {internal::to_rational(q.x()), internal::to_rational(q.y())}; }

inline void require_same(const Mesh& m, const Cdt& cdt) {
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

}  // namespace test
}  // namespace nonobtuse

#endif
