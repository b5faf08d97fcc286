// The three lines a CGAL user writes: a polygon with a hole in, a CGAL
// constrained Delaunay triangulation with in-domain faces out, every angle at
// most 90 degrees (decided exactly), ready for CGAL's own tools.
#include <nonobtuse/make_nonobtuse_mesh_2.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <iostream>

using K = CGAL::Epeck;
using Tds = CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<K>,
                                                 CGAL::Delaunay_mesh_face_base_2<K>>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

int main() {
  CGAL::Polygon_2<K> outer, hole;
  for (auto [x, y] : {std::pair{0, 0}, {8, 0}, {8, 5}, {3, 7}, {0, 5}}) outer.push_back(K::Point_2(x, y));
  for (auto [x, y] : {std::pair{2, 2}, {3, 4}, {5, 3}}) hole.push_back(K::Point_2(x, y));
  const CGAL::Polygon_with_holes_2<K> pwh(outer, &hole, &hole + 1);

  CDT cdt;                                        // 1
  nonobtuse::make_nonobtuse_mesh_2(pwh, cdt);     // 2
  std::size_t in_domain = 0;                      // 3: use it like any CGAL mesh
  for (auto f : cdt.finite_face_handles()) in_domain += f->is_in_domain();

  std::cout << cdt.number_of_vertices() << " vertices, " << in_domain << " triangles in the domain, is_valid() = "
            << std::boolalpha << cdt.is_valid() << "\n";
  return cdt.is_valid() ? 0 : 1;
}
