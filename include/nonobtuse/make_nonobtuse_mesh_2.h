// make_nonobtuse_mesh_2(domain, ct, np): the CGAL entry point. Meshes a
// domain with no angle above 90 degrees and fills a CGAL constrained
// (Delaunay) triangulation with it: in-domain faces are exactly our
// triangles, domain-boundary edges are constrained, holes and hull pockets are
// out-of-domain faces, and ct.is_valid() holds (internal/mesh/build_triangulation.h).
//
//   CGAL::Polygon_with_holes_2<K> pwh = ...;
//   CDT cdt;  // e.g. CGAL::Constrained_Delaunay_triangulation_2<K, Tds> with Delaunay_mesh_face_base_2
//   nonobtuse::make_nonobtuse_mesh_2(pwh, cdt, nonobtuse::parameters::precision(16));
//
// `domain`: a Polygonal_domain_2<K>, a CGAL::Polygon_with_holes_2<K>, a
// CGAL::Polygon_2<K>, or a range of either (disjoint polygons), with K the
// triangulation's geometric traits, a model of QuadtreeMeshTraits_2
// (doc/concepts.md). Named parameters: nonobtuse/parameters.h.
//
// Vertex info: with a vertex base such as
// CGAL::Triangulation_vertex_base_with_info_2<nonobtuse::Vertex_origin, K>,
// every vertex's info() says where it came from (kind, and the leaf case
// that emitted it: case_index into the names that
// parameters::case_names(&names) receives); an integral info() gets the
// vertex's index in the mesh. See internal/mesh/build_triangulation.h.
#ifndef NONOBTUSE_MAKE_NONOBTUSE_MESH_2_H
#define NONOBTUSE_MAKE_NONOBTUSE_MESH_2_H

#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/mesh/build_triangulation.h>
#include <nonobtuse/parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <string>
#include <type_traits>
#include <vector>

namespace nonobtuse {
namespace internal {

template <class K>
Polygonal_domain_2<K> to_domain(const Polygonal_domain_2<K>& d, const Domain_options&) {
  return d;  // already prepared with its own options
}
template <class K>
Polygonal_domain_2<K> to_domain(const CGAL::Polygon_with_holes_2<K>& p, const Domain_options& o) {
  return Polygonal_domain_2<K>(p, o);
}
template <class K>
Polygonal_domain_2<K> to_domain(const CGAL::Polygon_2<K>& p, const Domain_options& o) {
  return Polygonal_domain_2<K>(p, o);
}
/// A range of polygons (with or without holes).
template <class K, class Range>
Polygonal_domain_2<K> to_domain(const Range& r, const Domain_options& o) {
  return Polygonal_domain_2<K>::from_polygons(r, o);
}

}  // namespace internal

template <class Domain, class CT, class NP = parameters::Default>
Mesh_statistics make_nonobtuse_mesh_2(const Domain& domain, CT& ct, const NP& np = NP()) {
  using K = typename CT::Geom_traits;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Domain_options dopt;
  const int precision = choose_parameter(get_parameter(np, internal_np::precision_t()), 0);
  if (precision > 0) dopt.precision = precision;
  dopt.max_depth = choose_parameter(get_parameter(np, internal_np::max_depth_t()), default_max_depth);
  Mesher_options mopt;
  mopt.verify = choose_parameter(get_parameter(np, internal_np::verify_t()), true);
  mopt.max_fallbacks = choose_parameter(get_parameter(np, internal_np::max_fallbacks_t()), mopt.max_fallbacks);
  Polygonal_domain_2<K> d = [&] {
    if constexpr (std::is_same<Domain, Polygonal_domain_2<K>>::value ||
                  std::is_same<Domain, CGAL::Polygon_with_holes_2<K>>::value ||
                  std::is_same<Domain, CGAL::Polygon_2<K>>::value)
      return internal::to_domain(domain, dopt);
    else
      return internal::to_domain<K>(domain, dopt);
  }();
  const Quadtree_mesher_2<K> mesher(d, mopt);
  internal::fill_triangulation(mesher.mesh(), mesher.rings(), ct, nullptr);
  std::vector<std::string>* names = choose_parameter(get_parameter(np, internal_np::case_names_t()),
                                                     static_cast<std::vector<std::string>*>(nullptr));
  if (names) *names = mesher.mesh().case_names;
  return mesher.statistics();
}

}  // namespace nonobtuse

#endif
