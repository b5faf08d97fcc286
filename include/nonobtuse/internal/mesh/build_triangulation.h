// CGAL output: an Exact_mesh_2 as a CGAL constrained (Delaunay) triangulation
// whose in-domain faces are exactly our triangles, and a rounded copy for
// floating-point CGAL tools.
//
// fill_triangulation(mesh, rings, ct)
//   CT: CGAL::Constrained_Delaunay_triangulation_2<K, Tds, Itag> or
//   CGAL::Constrained_triangulation_2<K, Tds, Itag>, K with exact
//   constructions (CGAL::Epeck, CGAL::Simple_cartesian<CGAL::Gmpq>; checked
//   by a static_assert). If the face base has set_in_domain/is_in_domain
//   (CGAL::Delaunay_mesh_face_base_2 does), our triangles are marked in
//   domain and every other face out of it; without them the flag is skipped.
//
//   The triangulation data structure is built directly, with no insertion:
//   right triangles make cocircular ties, and inserting the points and the
//   boundary would let CGAL choose other diagonals. Steps:
//   1. our triangles, as they are (counter-clockwise index triples);
//   2. the region of the convex hull of all vertices that is not the domain
//      (holes, hull pockets, the gaps between the polygons of a
//      multi-polygon, the part of a hole around an island) is filled with
//      the out-of-domain faces of ONE auxiliary CGAL CDT of the domain's
//      boundary pieces (every boundary vertex, every boundary edge a
//      constraint). A hole with an island, or a region enclosed by two outer
//      polygons, is not one simple polygon; one CDT of all the pieces covers
//      every such region at once, and its faces outside the domain are a CDT
//      of that region, so the union passes is_valid()'s Delaunay test (an
//      unconstrained edge is either inside our mesh, which is non-obtuse and
//      hence locally Delaunay, or between two fill faces);
//   3. the infinite vertex and one infinite face per convex hull edge;
//   4. neighbours linked by matching each directed edge with its reverse;
//      both sides of every domain-boundary edge constrained;
//      set_dimension(2); then, for a CDT, every finite edge is tested with
//      is_flipable(f, i, false) (the error names the first non-Delaunay
//      edge; a CGAL build with assertions would abort inside is_valid()),
//      and ct.is_valid() is asserted (a nonobtuse::Error is thrown
//      otherwise: it is the certificate, O(n)).
//   fill_triangulation(mesh, rings, ct, &faces) also returns, for each mesh
//   triangle k, its face handle faces[k].
//
//   Vertex info. Every finite vertex of ct is a mesh vertex (the fill faces
//   of step 2 use boundary vertices only). If the vertex base has an info()
//   that a nonobtuse::Vertex_origin can be assigned to (e.g.
//   CGAL::Triangulation_vertex_base_with_info_2<nonobtuse::Vertex_origin, K>,
//   whose default base Triangulation_vertex_base_2<K> is what a CDT needs),
//   vertex i gets mesh.vertex_origin[i]: its kind (input vertex, quad corner,
//   side point, edge crossing, steiner point) and the leaf case that first
//   emitted it (case_index into mesh.case_names). Otherwise, if info() is of
//   an integral type other than bool (std::size_t, int, ...), it gets the
//   mesh vertex index i (an Error if i does not fit). A mesh without
//   vertex_origin (built by hand) leaves Vertex_origin infos
//   default-constructed; the infinite vertex's info is never touched.
//   `rings` (outer CCW, holes CW, exact world coordinates, as
//   Quadtree_mesher_2::rings()) is used to check that the mesh boundary is
//   exactly the pieces of the ring segments, in their direction; a mismatch
//   throws nonobtuse::Error before ct is touched beyond clear().
//
// Limitations
//   - Written against CGAL 5.5 (Debian 5.5.1): it relies on the TDS API
//     (create_vertex, create_face, set_neighbor, set_dimension, delete_face)
//     and on Triangulation_2::set_infinite_vertex, public there; it does not
//     support Constrained_triangulation_plus_2 (its constraint hierarchy is
//     not filled). Vertices are created with a point only: a vertex base
//     whose extra data is neither the info() above nor default-constructible
//     data is not supported.
//   - Any later insertion or removal in ct (including refine_Delaunay_mesh_2
//     and lloyd_optimize_mesh_2) may flip tied (cocircular) diagonals of our
//     triangles, and then the in-domain faces are no longer our mesh.
//   - The fill faces are arbitrary out-of-domain faces (a CDT of the
//     complement in the convex hull), not part of the mesh.
//   - CGAL 5.5 tools that re-mark the domain: refine_Delaunay_mesh_2(ct,
//     criteria) without seeds marks every bounded region (holes included) as
//     in domain; call refine_Delaunay_mesh_2(ct, criteria, true) (domain
//     specified: our marks are kept) or pass one seed per hole with
//     mark = false. lloyd_optimize_mesh_2 re-marks after every move from its
//     seeds alone: pass seeds_begin/seeds_end in the holes. (The named
//     parameter domain_is_initialized does not exist in 5.5.)
//
// convert_to_epick(exact_ct, epick_ct)
//   Copies the data structure (same vertices, faces, neighbours, constraint
//   flags and in-domain flags) with every point rounded to the nearest
//   double (MPFR, round-to-nearest-even), for CGAL tools that need square
//   roots and do not compile with exact kernels (lloyd_optimize_mesh_2).
//   What is lost: exactness; possibly the non-obtuse property (a right angle
//   at a non-dyadic vertex usually becomes slightly obtuse or acute); and
//   possibly even the validity of the triangulation (a rounded face can
//   become flat or flipped, a hull vertex can move inside, an edge can stop
//   being Delaunay). Call epick_ct.is_valid() before trusting the copy (with
//   CGAL's assertions on, no NDEBUG, it throws CGAL::Failure_exception
//   instead of returning false); when every coordinate is a double
//   (internal::is_double) nothing is lost.
#ifndef NONOBTUSE_INTERNAL_MESH_BUILD_TRIANGULATION_H
#define NONOBTUSE_INTERNAL_MESH_BUILD_TRIANGULATION_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/kernel_traits.h>
#include <nonobtuse/internal/geometry/check_tiling.h>
#include <nonobtuse/internal/mesh/rounding.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {

/// Does the face type offer set_in_domain(bool) and is_in_domain() (CGAL::Delaunay_mesh_face_base_2)?
template <class F, class = void>
struct Has_in_domain_flag : std::false_type {};
template <class F>
struct Has_in_domain_flag<F, std::void_t<decltype(std::declval<F&>().set_in_domain(true)),
                                         decltype(bool(std::declval<const F&>().is_in_domain()))>>
    : std::true_type {};

/// Does the element type carry a time stamp (CGAL::Delaunay_mesh_face_base_2, Has_timestamp)?
template <class T, class = void>
struct Has_time_stamp : std::false_type {};
template <class T>
struct Has_time_stamp<T, std::void_t<decltype(std::declval<T&>().set_time_stamp(std::size_t()))>> : std::true_type {};

/// Marks a freshly made element "no time stamp yet", so the container gives it
/// a new one. Delaunay_mesh_face_base_2 leaves its stamp uninitialised, and
/// the container keeps a stamp that is not size_t(-1) as if it had been copied
/// (Time_stamper::set_time_stamp): an element copied from a temporary would
/// carry stack garbage, two faces could share a stamp, and whatever orders
/// handles by stamp (lloyd_optimize_mesh_2's sets of faces) would confuse
/// them; with CGAL assertions on, Time_stamper::less fails.
template <class T>
void clear_time_stamp(T& t) {
  if constexpr (Has_time_stamp<T>::value) t.set_time_stamp(std::size_t(-1));
}

/// Is CT a constrained Delaunay triangulation (has is_flipable(f, i, perturb))?
template <class CT, class = void>
struct Has_is_flipable : std::false_type {};
template <class CT>
struct Has_is_flipable<CT, std::void_t<decltype(std::declval<const CT&>().is_flipable(
                               std::declval<typename CT::Face_handle>(), 0, false))>> : std::true_type {};

/// Can a Vertex_origin be assigned to the vertex's info() (Triangulation_vertex_base_with_info_2<Vertex_origin, K>)?
template <class V, class = void>
struct Has_vertex_origin_info : std::false_type {};
template <class V>
struct Has_vertex_origin_info<V, std::void_t<decltype(std::declval<V&>().info() = std::declval<const Vertex_origin&>())>>
    : std::true_type {};

/// Is the vertex's info() of an integral type other than bool (it then gets the mesh vertex index)?
template <class V, class = void>
struct Has_index_info : std::false_type {};
template <class V>
struct Has_index_info<V, std::void_t<decltype(std::declval<V&>().info())>> {
  using Info = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<V&>().info())>>;
  static constexpr bool value = std::is_integral<Info>::value && !std::is_same<Info, bool>::value &&
                                std::is_assignable<decltype(std::declval<V&>().info()), Info>::value;
};

namespace build_triangulation_detail {

using Index = std::uint32_t;
using Triple = std::array<Index, 3>;

inline std::uint64_t key(Index a, Index b) { return (std::uint64_t(a) << 32) | b; }

/// Sign of (q - p) x (w - p), exact.
inline int orientation(const Rational_point& p, const Rational_point& q, const Rational_point& w) {
  const Rational d = (q.x - p.x) * (w.y - p.y) - (q.y - p.y) * (w.x - p.x);
  return CGAL::sign(d);
}

/// Sign of (w - c) . (q - p), exact.
inline int dot_sign(const Rational_point& c, const Rational_point& w, const Rational_point& p, const Rational_point& q) {
  const Rational d = (w.x - c.x) * (q.x - p.x) + (w.y - c.y) * (q.y - p.y);
  return CGAL::sign(d);
}

/// Walks every ring segment along the outgoing boundary half-edges of the
/// mesh; throws unless the walk uses every boundary half-edge exactly once.
inline void check_boundary_follows_rings(const Exact_mesh_2& mesh,
                                         const std::vector<std::vector<Rational_point>>& rings,
                                         const std::vector<std::pair<Index, Index>>& boundary) {
  std::map<Rational_point, Index, Point_less> index;
  std::unordered_map<Index, std::vector<std::size_t>> out;  // vertex -> its outgoing boundary half-edges
  for (std::size_t e = 0; e < boundary.size(); ++e) {
    index.emplace(mesh.vertices[boundary[e].first], boundary[e].first);
    out[boundary[e].first].push_back(e);
  }
  std::vector<char> used(boundary.size(), 0);
  std::size_t n_used = 0;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto& ring = rings[r];
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Rational_point& p = ring[i];
      const Rational_point& q = ring[(i + 1) % ring.size()];
      const std::string where = "ring " + std::to_string(r) + " segment " + std::to_string(i) + " " + to_string(p) +
                                " -> " + to_string(q);
      auto ip = index.find(p), iq = index.find(q);
      if (ip == index.end() || iq == index.end())
        throw Error("fill_triangulation: " + where + ": an endpoint is not a boundary vertex of the mesh");
      Index cur = ip->second;
      while (cur != iq->second) {
        bool advanced = false;
        for (std::size_t e : out[cur]) {
          const Rational_point& w = mesh.vertices[boundary[e].second];
          if (used[e] || orientation(p, q, w) != 0 || dot_sign(mesh.vertices[cur], w, p, q) <= 0 ||
              dot_sign(w, q, p, q) < 0)
            continue;
          used[e] = 1;
          ++n_used;
          cur = boundary[e].second;
          advanced = true;
          break;
        }
        if (!advanced)
          throw Error("fill_triangulation: " + where + ": the mesh boundary leaves the segment at " +
                      to_string(mesh.vertices[cur]));
      }
    }
  }
  if (n_used != boundary.size())
    throw Error("fill_triangulation: " + std::to_string(boundary.size() - n_used) +
                " mesh boundary edge(s) lie on no ring segment");
}

/// The out-of-domain faces of a CGAL CDT of the boundary pieces (see step 2 at the top).
template <class Gt>
std::vector<Triple> fill_faces(const Exact_mesh_2& mesh, const std::vector<std::pair<Index, Index>>& boundary,
                               const std::unordered_map<std::uint64_t, std::size_t>& boundary_index) {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<Index, Gt>;
  using Fb = CGAL::Triangulation_face_base_with_info_2<int, Gt, CGAL::Constrained_triangulation_face_base_2<Gt>>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  // Boundary pieces never cross: an intersection would throw.
  using Aux = CGAL::Constrained_Delaunay_triangulation_2<Gt, Tds, CGAL::No_constraint_intersection_tag>;
  using FT = typename Gt::FT;
  using Point = typename Gt::Point_2;

  std::vector<std::pair<Point, Index>> points;
  {
    std::vector<char> seen(mesh.vertices.size(), 0);
    for (const auto& e : boundary)
      if (!seen[e.first]) {
        seen[e.first] = 1;
        const Rational_point& p = mesh.vertices[e.first];
        points.emplace_back(Point(from_rational<FT>(p.x), from_rational<FT>(p.y)), e.first);
      }
  }
  Aux aux;
  aux.insert(points.begin(), points.end());
  if (aux.number_of_vertices() != points.size())
    throw Error("fill_triangulation: two boundary vertices coincide");
  std::vector<typename Aux::Vertex_handle> handle(mesh.vertices.size());
  for (auto v = aux.finite_vertices_begin(); v != aux.finite_vertices_end(); ++v) handle[v->info()] = v;
  for (const auto& e : boundary) aux.insert_constraint(handle[e.first], handle[e.second]);
  if (aux.number_of_vertices() != points.size())
    throw Error("fill_triangulation: the boundary pieces meet outside their endpoints");
  if (aux.dimension() != 2) throw Error("fill_triangulation: the boundary is flat");

  // Side of each face (its info): 1 in the domain, -1 out, 0 not yet known.
  // A constrained edge a -> b of a counter-clockwise face is a boundary
  // half-edge a -> b (domain on the left: the face is in) or b -> a (the face
  // is out); the side spreads over unconstrained edges.
  for (auto f = aux.all_faces_begin(); f != aux.all_faces_end(); ++f) f->info() = 0;
  std::vector<typename Aux::Face_handle> component, stack;
  for (auto f = aux.finite_faces_begin(); f != aux.finite_faces_end(); ++f) {
    if (f->info() != 0) continue;
    int s = 0;
    component.clear();
    f->info() = 2;  // visited
    stack.assign(1, f);
    while (!stack.empty()) {
      const typename Aux::Face_handle g = stack.back();
      stack.pop_back();
      component.push_back(g);
      for (int i = 0; i < 3; ++i) {
        if (g->is_constrained(i)) {
          const Index a = g->vertex(Aux::ccw(i))->info(), b = g->vertex(Aux::cw(i))->info();
          const int t = boundary_index.count(key(a, b)) ? 1 : boundary_index.count(key(b, a)) ? -1 : 0;
          if (t == 0 || (s != 0 && s != t))
            throw Error("fill_triangulation: the boundary does not separate the domain from its complement");
          s = t;
          continue;
        }
        const typename Aux::Face_handle h = g->neighbor(i);
        if (aux.is_infinite(h) || h->info() != 0) continue;
        h->info() = 2;
        stack.push_back(h);
      }
    }
    if (s == 0) throw Error("fill_triangulation: a region of the convex hull touches no boundary edge");
    for (const auto& g : component) g->info() = s;
  }
  std::vector<Triple> out;
  for (auto f = aux.finite_faces_begin(); f != aux.finite_faces_end(); ++f)
    if (f->info() < 0) out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return out;
}

}  // namespace build_triangulation_detail

/// Fills `ct` with the mesh: see the top of this file. If `mesh_faces` is not
/// null it receives, for each mesh triangle k, the face of ct that is it.
template <class CT>
void fill_triangulation(const Exact_mesh_2& mesh, const std::vector<std::vector<Rational_point>>& rings, CT& ct,
                        std::vector<typename CT::Face_handle>* mesh_faces) {
  using namespace build_triangulation_detail;
  using Gt = typename CT::Geom_traits;
  using FT = typename Gt::FT;
  using Point = typename Gt::Point_2;
  using Vertex_handle = typename CT::Vertex_handle;
  using Face_handle = typename CT::Face_handle;
  static_assert(Is_exact_field<FT>::value,
                "fill_triangulation needs a kernel with exact constructions (CGAL::Epeck, "
                "CGAL::Simple_cartesian<CGAL::Gmpq>): the fill faces are a CDT computed in it, and a "
                "rounded point would not be our vertex");

  auto mesh_point = [&](Vertex_handle v) { return Rational_point{to_rational(v->point().x()), to_rational(v->point().y())}; };
  ct.clear();
  if (mesh_faces) mesh_faces->clear();
  if (mesh.triangles.empty()) return;
  const std::size_t n = mesh.vertices.size();
  if (n >= std::size_t(UINT32_MAX)) throw Error("fill_triangulation: too many vertices");
  const Index inf = Index(n);

  // 1. Our triangles; each directed edge once.
  std::vector<Triple> faces;
  faces.reserve(2 * n + 8);
  std::unordered_map<std::uint64_t, std::size_t> half_edge;  // directed edge (a, b) -> 3 * face + index of the opposite vertex
  half_edge.reserve(6 * n + 16);
  auto add_face = [&](const Triple& t) {
    for (int i = 0; i < 3; ++i) {
      const Index a = t[std::size_t((i + 1) % 3)], b = t[std::size_t((i + 2) % 3)];
      if (!half_edge.emplace(key(a, b), 3 * faces.size() + std::size_t(i)).second)
        throw Error("fill_triangulation: the directed edge " + std::to_string(a) + " -> " + std::to_string(b) +
                    " belongs to two faces (overlapping or non-conforming mesh)");
    }
    faces.push_back(t);
  };
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const Triple& t = mesh.triangles[k];
    for (Index i : t)
      if (i >= n) throw Error("fill_triangulation: triangle " + std::to_string(k) + " names a missing vertex");
    add_face(t);
  }
  const std::size_t n_mesh = faces.size();

  // The boundary half-edges (domain on their left): those without a reverse.
  std::vector<std::pair<Index, Index>> boundary;
  std::unordered_map<std::uint64_t, std::size_t> boundary_index;
  for (std::size_t f = 0; f < n_mesh; ++f)
    for (int i = 0; i < 3; ++i) {
      const Index a = faces[f][std::size_t((i + 1) % 3)], b = faces[f][std::size_t((i + 2) % 3)];
      if (!half_edge.count(key(b, a))) {
        boundary_index.emplace(key(a, b), boundary.size());
        boundary.emplace_back(a, b);
      }
    }
  check_boundary_follows_rings(mesh, rings, boundary);

  // 2. The fill faces.
  for (const Triple& t : fill_faces<Gt>(mesh, boundary, boundary_index)) add_face(t);
  const std::size_t n_finite = faces.size();

  // 3. One infinite face per hull edge (a directed edge still without a reverse).
  for (std::size_t f = 0; f < n_finite; ++f)
    for (int i = 0; i < 3; ++i) {
      const Index a = faces[f][std::size_t((i + 1) % 3)], b = faces[f][std::size_t((i + 2) % 3)];
      if (!half_edge.count(key(b, a))) add_face({inf, b, a});
    }

  // 4. The CGAL data structure. ct.clear() leaves the infinite vertex and one
  // dimension -1 face: delete the face, keep the vertex.
  auto& tds = ct.tds();
  // (faces_begin() skips faces of dimension < 2: walk the container itself.)
  while (!tds.faces().empty()) tds.delete_face(tds.faces().begin());
  std::vector<Vertex_handle> vh(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    vh[i] = tds.create_vertex();
    vh[i]->set_point(Point(from_rational<FT>(mesh.vertices[i].x), from_rational<FT>(mesh.vertices[i].y)));
  }
  using Vertex = typename CT::Vertex;
  if constexpr (Has_vertex_origin_info<Vertex>::value) {
    if (mesh.vertex_origin.size() == n)
      for (std::size_t i = 0; i < n; ++i) vh[i]->info() = mesh.vertex_origin[i];
  } else if constexpr (Has_index_info<Vertex>::value) {
    using Info = typename Has_index_info<Vertex>::Info;
    if (n - 1 > static_cast<std::make_unsigned_t<Info>>(std::numeric_limits<Info>::max()))
      throw Error("fill_triangulation: " + std::to_string(n) + " vertices: the index does not fit the vertex info type");
    for (std::size_t i = 0; i < n; ++i) vh[i]->info() = static_cast<Info>(i);
  }
  vh[n] = ct.infinite_vertex();
  std::vector<Face_handle> fh(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    fh[f] = tds.create_face(vh[faces[f][0]], vh[faces[f][1]], vh[faces[f][2]]);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const Index a = faces[f][std::size_t((i + 1) % 3)], b = faces[f][std::size_t((i + 2) % 3)];
      const auto twin = half_edge.find(key(b, a));
      if (twin == half_edge.end())
        throw Error("fill_triangulation: internal error, the edge " + std::to_string(a) + " -> " +
                    std::to_string(b) + " has one side only");
      const std::size_t g = twin->second / 3;
      fh[f]->set_neighbor(i, fh[g]);
      // A domain-boundary edge: one side is ours, the other is not.
      fh[f]->set_constraint(i, (f < n_mesh) != (g < n_mesh));
    }
    if constexpr (Has_in_domain_flag<typename CT::Face>::value) fh[f]->set_in_domain(f < n_mesh);
    for (int i = 0; i < 3; ++i) vh[faces[f][std::size_t(i)]]->set_face(fh[f]);
  }
  tds.set_dimension(2);
  ct.set_infinite_vertex(vh[n]);
  if (mesh_faces) mesh_faces->assign(fh.begin(), fh.begin() + std::ptrdiff_t(n_mesh));

  // The Delaunay test first, with a message naming the edge (and because a
  // CGAL build with assertions aborts inside is_valid() instead of returning false).
  if constexpr (Has_is_flipable<CT>::value) {
    for (auto f = ct.finite_faces_begin(); f != ct.finite_faces_end(); ++f)
      for (int i = 0; i < 3; ++i)
        if (ct.is_flipable(f, i, false))
          throw Error("fill_triangulation: the edge " + to_decimal_string(mesh_point(f->vertex(CT::ccw(i)))) + " - " +
                      to_decimal_string(mesh_point(f->vertex(CT::cw(i)))) +
                      " is not locally Delaunay (an obtuse angle opposite it?)");
  }
  if (!ct.is_valid()) throw Error("fill_triangulation: CGAL's is_valid() rejects the triangulation");
}

template <class CT>
void fill_triangulation(const Exact_mesh_2& mesh, const std::vector<std::vector<Rational_point>>& rings, CT& ct) {
  fill_triangulation(mesh, rings, ct, static_cast<std::vector<typename CT::Face_handle>*>(nullptr));
}

/// Rounded copy for floating-point CGAL tools: see the top of this file.
template <class CT_epick, class CT_exact>
void convert_to_epick(const CT_exact& src, CT_epick& dst) {
  using Vertex_src = typename CT_exact::Vertex;
  using Face_src = typename CT_exact::Face;
  using Vertex_tgt = typename CT_epick::Vertex;
  using Face_tgt = typename CT_epick::Face;
  using Point_tgt = typename CT_epick::Point;
  struct Convert_vertex {
    const Vertex_src* infinite;
    Vertex_tgt operator()(const Vertex_src& v) const {
      Vertex_tgt t;
      clear_time_stamp(t);
      if (&v != infinite)
        t.set_point(Point_tgt(nearest_double(to_rational(v.point().x())), nearest_double(to_rational(v.point().y()))));
      return t;
    }
    void operator()(const Vertex_src&, Vertex_tgt&) const {}
  };
  struct Convert_face {
    Face_tgt operator()(const Face_src& f) const {
      Face_tgt t;
      clear_time_stamp(t);
      for (int i = 0; i < 3; ++i) t.set_constraint(i, f.is_constrained(i));
      if constexpr (Has_in_domain_flag<Face_src>::value && Has_in_domain_flag<Face_tgt>::value)
        t.set_in_domain(f.is_in_domain());
      return t;
    }
    void operator()(const Face_src&, Face_tgt&) const {}
  };
  const Convert_vertex cv{&*src.infinite_vertex()};
  dst.set_infinite_vertex(dst.tds().copy_tds(src.tds(), src.infinite_vertex(), cv, Convert_face()));
}

}  // namespace internal
}  // namespace nonobtuse

#endif
