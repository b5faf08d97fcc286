// CGAL output (internal/mesh/build_triangulation.h): the mesh as a CGAL
// constrained Delaunay triangulation built directly on the TDS, checked
// against an independent slower oracle (every mesh edge inserted as a
// constraint into a CGAL::Constrained_triangulation_2), and handed to CGAL's
// own tools: point location, refine_Delaunay_mesh_2 (on a copy, domain
// kept), and lloyd_optimize_mesh_2 on the rounded Epick copy.
//
// "A non-obtuse triangulation is constrained Delaunay" (the two angles
// opposite an interior edge are at most 90 degrees each): is_valid() of the
// CDT certifies it, exactly, with every tie (right triangles) kept as we
// built it.
#include "support/domain_table.h"
#include "support/random_domains.h"

#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/mesh/build_triangulation.h>
#include <nonobtuse/make_nonobtuse_mesh_2.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/lloyd_optimize_mesh_2.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

using namespace nonobtuse;

namespace {

using Index = std::uint32_t;
using Triple = std::array<Index, 3>;
using Edge = std::pair<Index, Index>;  // undirected: first < second
using Rings = std::vector<std::vector<Rational_point>>;

template <class K>
using Mesh_tds = CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<K>, CGAL::Delaunay_mesh_face_base_2<K>>;
template <class K>
using Mesh_cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Mesh_tds<K>, CGAL::Exact_predicates_tag>;
using Cdt_epeck = Mesh_cdt<CGAL::Epeck>;
using Cdt_gmpq = Mesh_cdt<CGAL::Simple_cartesian<CGAL::Gmpq>>;
// A plain CT2 with CGAL's default face base: no in-domain flag.
using Ct_plain = CGAL::Constrained_triangulation_2<CGAL::Epeck>;
// What lloyd_optimize_mesh_2 needs: Epick, sizing info in the vertices, in-domain/blind faces.
using Cdt_epick = CGAL::Constrained_Delaunay_triangulation_2<
    CGAL::Epick,
    CGAL::Triangulation_data_structure_2<CGAL::Delaunay_mesh_vertex_base_2<CGAL::Epick>,
                                         CGAL::Delaunay_mesh_face_base_2<CGAL::Epick>>,
    CGAL::Exact_predicates_tag>;

// Vertex info (research use): where each vertex came from, or its mesh index.
template <class Info>
using Info_cdt = CGAL::Constrained_Delaunay_triangulation_2<
    CGAL::Epeck,
    CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_with_info_2<Info, CGAL::Epeck>,
                                         CGAL::Delaunay_mesh_face_base_2<CGAL::Epeck>>,
    CGAL::Exact_predicates_tag>;
using Cdt_origin = Info_cdt<Vertex_origin>;
using Cdt_index = Info_cdt<std::size_t>;

template <class P>
Rational_point exact_point(const P& p) {
  return {internal::to_rational(p.x()), internal::to_rational(p.y())};
}

Edge undirected(Index a, Index b) { return a < b ? Edge(a, b) : Edge(b, a); }

/// Rotated so that the smallest index comes first (keeps the orientation).
Triple canonical(Triple t) {
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

int orient(const Rational_point& p, const Rational_point& q, const Rational_point& w) {
  const Rational d = (q.x - p.x) * (w.y - p.y) - (q.y - p.y) * (w.x - p.x);
  return CGAL::sign(d);
}

template <class K>
typename K::Point_2 centroid_of(const typename K::Point_2& a, const typename K::Point_2& b, const typename K::Point_2& c) {
  return CGAL::centroid(a, b, c);
}

Rational_point centroid_of(const Rational_point& a, const Rational_point& b, const Rational_point& c) {
  const Rational third = ratio(1, 3);
  const Rational x = (a.x + b.x + c.x) * third;
  const Rational y = (a.y + b.y + c.y) * third;
  return {x, y};
}

/// What the tests compare: the mesh seen through exact points.
struct Reference {
  const Exact_mesh_2& mesh;
  const Rings& rings;
  std::map<Rational_point, Index, internal::Point_less> index;
  std::set<Triple> triangles;  // canonical
  std::set<Edge> boundary;     // mesh edges with one triangle
  std::vector<std::vector<std::size_t>> incident;  // vertex -> triangles

  Reference(const Exact_mesh_2& m, const Rings& r) : mesh(m), rings(r), incident(m.vertices.size()) {
    for (Index i = 0; i < m.vertices.size(); ++i) index.emplace(m.vertices[i], i);
    std::set<std::pair<Index, Index>> directed;
    for (std::size_t k = 0; k < m.triangles.size(); ++k) {
      const Triple& t = m.triangles[k];
      triangles.insert(canonical(t));
      for (int i = 0; i < 3; ++i) {
        directed.emplace(t[std::size_t(i)], t[std::size_t((i + 1) % 3)]);
        incident[t[std::size_t(i)]].push_back(k);
      }
    }
    for (const auto& e : directed)
      if (!directed.count({e.second, e.first})) boundary.insert(undirected(e.first, e.second));
  }

  template <class P>
  Index of(const P& p) const {
    const auto it = index.find(exact_point(p));
    if (it == index.end()) FAIL("a point that is no mesh vertex: " << to_decimal_string(exact_point(p)));
    return it->second;
  }
  bool strictly_inside_triangle(std::size_t k, const Rational_point& w) const {
    const Triple& t = mesh.triangles[k];
    for (int i = 0; i < 3; ++i)
      if (orient(mesh.vertices[t[std::size_t(i)]], mesh.vertices[t[std::size_t((i + 1) % 3)]], w) <= 0) return false;
    return true;
  }

  /// The pieces of the ring segments: the mesh vertices on each segment,
  /// sorted along it, consecutive pairs (brute force over an x-sorted list).
  std::set<Edge> ring_pieces() const {
    std::vector<Index> by_x(mesh.vertices.size());
    for (Index i = 0; i < by_x.size(); ++i) by_x[i] = i;
    std::sort(by_x.begin(), by_x.end(), [&](Index a, Index b) { return mesh.vertices[a].x < mesh.vertices[b].x; });
    std::set<Edge> out;
    for (const auto& ring : rings)
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Rational_point& p = ring[i];
        const Rational_point& q = ring[(i + 1) % ring.size()];
        const Rational x0 = std::min(p.x, q.x), x1 = std::max(p.x, q.x);
        const Rational y0 = std::min(p.y, q.y), y1 = std::max(p.y, q.y);
        auto lo = std::lower_bound(by_x.begin(), by_x.end(), x0,
                                   [&](Index a, const Rational& x) { return mesh.vertices[a].x < x; });
        std::vector<std::pair<Rational, Index>> on;
        for (auto it = lo; it != by_x.end() && mesh.vertices[*it].x <= x1; ++it) {
          const Rational_point& w = mesh.vertices[*it];
          if (w.y < y0 || w.y > y1 || orient(p, q, w) != 0) continue;
          const Rational t = (w.x - p.x) * (q.x - p.x) + (w.y - p.y) * (q.y - p.y);
          on.emplace_back(t, *it);
        }
        std::sort(on.begin(), on.end());
        for (std::size_t j = 1; j < on.size(); ++j) out.insert(undirected(on[j - 1].second, on[j].second));
      }
    return out;
  }
};

/// Vertex -> mesh index for one triangulation (one exact lookup per vertex).
class Ids {
 public:
  template <class CT>
  Ids(const CT& ct, const Reference& ref) {
    for (auto v = ct.finite_vertices_begin(); v != ct.finite_vertices_end(); ++v) map_.emplace(&*v, ref.of(v->point()));
  }
  template <class VH>
  Index operator()(VH v) const {
    const auto it = map_.find(&*v);
    if (it == map_.end()) FAIL("an infinite or unknown vertex");
    return it->second;
  }
  std::size_t size() const { return map_.size(); }
  std::set<Index> values() const {
    std::set<Index> out;
    for (const auto& kv : map_) out.insert(kv.second);
    return out;
  }

 private:
  std::unordered_map<const void*, Index> map_;
};

template <class CT>
std::set<Edge> constrained_edges(const CT& ct, const Ids& id) {
  std::set<Edge> out;
  for (auto e = ct.finite_edges_begin(); e != ct.finite_edges_end(); ++e)
    if (ct.is_constrained(*e))
      out.insert(undirected(id(e->first->vertex(CT::ccw(e->second))), id(e->first->vertex(CT::cw(e->second)))));
  return out;
}

template <class FH>
Triple face_triple(FH f, const Ids& id) {
  return canonical({id(f->vertex(0)), id(f->vertex(1)), id(f->vertex(2))});
}

template <class CT>
std::set<Triple> in_domain_faces(const CT& ct, const Ids& id) {
  std::set<Triple> out;
  for (auto f = ct.finite_faces_begin(); f != ct.finite_faces_end(); ++f)
    if (f->is_in_domain()) out.insert(face_triple(f, id));
  return out;
}

/// The structural checks shared by every kernel: valid, our faces are faces,
/// constrained edges are the boundary pieces, Euler, vertices.
template <class CT>
void check_structure(const CT& ct, const Reference& ref, const Ids& id,
                     const std::vector<typename CT::Face_handle>& mesh_faces) {
  REQUIRE(ct.is_valid());
  REQUIRE(ct.dimension() == 2);
  CHECK(ct.number_of_vertices() == ref.mesh.vertices.size());
  CHECK(id.values().size() == ref.mesh.vertices.size());
  // mesh_faces[k] is triangle k.
  REQUIRE(mesh_faces.size() == ref.mesh.triangles.size());
  std::size_t wrong = 0;
  for (std::size_t k = 0; k < mesh_faces.size(); ++k)
    wrong += face_triple(mesh_faces[k], id) != canonical(ref.mesh.triangles[k]);
  CHECK(wrong == 0);
  // Constrained edges = the mesh boundary edges.
  CHECK(constrained_edges(ct, id) == ref.boundary);
  // Euler on the triangulated convex hull (a disk): V - E + F = 1, and
  // F = 2V - h - 2 with h the number of hull vertices.
  std::size_t edges = 0, faces = 0;
  for (auto e = ct.finite_edges_begin(); e != ct.finite_edges_end(); ++e) ++edges;
  for (auto f = ct.finite_faces_begin(); f != ct.finite_faces_end(); ++f) ++faces;
  const std::size_t v = ct.number_of_vertices(), h = ct.degree(ct.infinite_vertex());
  CHECK(v + faces == edges + 1);
  CHECK(faces == 2 * v - h - 2);
  CHECK(faces == ct.number_of_faces());
  CHECK(faces >= ref.mesh.triangles.size());
}

/// Point location: each triangle's centroid is located in that very face.
template <class CT>
void check_locate(const CT& ct, const Reference& ref, const Ids& id) {
  using K = typename CT::Geom_traits;
  using FT = typename K::FT;
  using Point = typename K::Point_2;
  std::size_t wrong = 0;
  typename CT::Face_handle hint;
  for (const Triple& t : ref.mesh.triangles) {
    Point p[3];
    for (int i = 0; i < 3; ++i) {
      const Rational_point& w = ref.mesh.vertices[t[std::size_t(i)]];
      p[i] = Point(internal::from_rational<FT>(w.x), internal::from_rational<FT>(w.y));
    }
    typename CT::Locate_type lt;
    int li = -1;
    hint = ct.locate(centroid_of<K>(p[0], p[1], p[2]), lt, li, hint);
    wrong += lt != CT::FACE || face_triple(hint, id) != canonical(t);
  }
  CHECK(wrong == 0);
}

/// The oracle: a CT2 with every mesh edge as a constraint; a face is in the
/// domain when its centroid lies strictly inside one of our triangles. Small
/// meshes: brute force over all triangles. Larger ones: over the triangles at
/// the face's first vertex (with every mesh edge constrained, a face that
/// overlaps our triangle T lies inside T, and T has no vertex inside, so the
/// face has T's vertices).
struct Oracle_result {
  std::set<Triple> in_domain;
  std::set<Edge> boundary;  // edges between an in-domain face and another face
};

Oracle_result oracle(const Reference& ref) {
  using K = CGAL::Epeck;
  using Ct = CGAL::Constrained_triangulation_2<K, CGAL::Default, CGAL::No_constraint_intersection_tag>;
  const bool brute_force = ref.mesh.triangles.size() <= 400;
  Ct ct;
  std::vector<K::Point_2> points;
  for (const Rational_point& w : ref.mesh.vertices)
    points.emplace_back(internal::from_rational<K::FT>(w.x), internal::from_rational<K::FT>(w.y));
  ct.insert(points.begin(), points.end());
  REQUIRE(ct.number_of_vertices() == ref.mesh.vertices.size());
  const Ids id(ct, ref);
  std::vector<Ct::Vertex_handle> vh(ref.mesh.vertices.size());
  for (auto v = ct.finite_vertices_begin(); v != ct.finite_vertices_end(); ++v) vh[id(v)] = v;
  std::set<Edge> edges;
  for (const Triple& t : ref.mesh.triangles)
    for (int i = 0; i < 3; ++i) edges.insert(undirected(t[std::size_t(i)], t[std::size_t((i + 1) % 3)]));
  for (const Edge& e : edges) ct.insert_constraint(vh[e.first], vh[e.second]);
  REQUIRE(ct.number_of_vertices() == ref.mesh.vertices.size());

  std::unordered_map<const void*, bool> in;
  Oracle_result r;
  for (auto f = ct.all_faces_begin(); f != ct.all_faces_end(); ++f) {
    bool inside = false;
    if (!ct.is_infinite(f)) {
      const Rational_point c = centroid_of(ref.mesh.vertices[id(f->vertex(0))], ref.mesh.vertices[id(f->vertex(1))],
                                           ref.mesh.vertices[id(f->vertex(2))]);
      if (brute_force) {
        for (std::size_t k = 0; k < ref.mesh.triangles.size() && !inside; ++k) inside = ref.strictly_inside_triangle(k, c);
      } else {
        for (std::size_t k : ref.incident[id(f->vertex(0))])
          if ((inside = ref.strictly_inside_triangle(k, c))) break;
      }
    }
    in[&*f] = inside;
    if (inside) r.in_domain.insert(face_triple(f, id));
  }
  for (auto e = ct.finite_edges_begin(); e != ct.finite_edges_end(); ++e) {
    const Ct::Face_handle f = e->first, g = f->neighbor(e->second);
    if (in[&*f] != in[&*g])
      r.boundary.insert(undirected(id(f->vertex(Ct::ccw(e->second))), id(f->vertex(Ct::cw(e->second)))));
  }
  return r;
}

/// A seed in every out-of-domain region that is not connected to the
/// infinite faces (holes, enclosed gaps): the centroid of one of its faces.
template <class CT>
std::vector<typename CT::Point> hole_seeds(const CT& ct) {
  std::vector<typename CT::Point> seeds;
  std::set<typename CT::Face_handle> done;
  for (auto f = ct.finite_faces_begin(); f != ct.finite_faces_end(); ++f) {
    if (f->is_in_domain() || done.count(f)) continue;
    bool touches_infinity = false;
    std::vector<typename CT::Face_handle> stack{f};
    done.insert(f);
    while (!stack.empty()) {
      const typename CT::Face_handle g = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        const typename CT::Face_handle h = g->neighbor(i);
        if (g->is_constrained(i)) continue;
        if (ct.is_infinite(h)) {
          touches_infinity = true;
          continue;
        }
        if (done.insert(h).second) stack.push_back(h);
      }
    }
    if (!touches_infinity)
      seeds.push_back(CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
  }
  return seeds;
}

/// The original domain for the refined triangulations, in the kernel's own
/// (filtered, exact) predicates: crossing parity and on-boundary test.
template <class K>
class Domain_test {
 public:
  using Point = typename K::Point_2;
  explicit Domain_test(const Rings& rings) {
    for (const auto& ring : rings)
      for (std::size_t i = 0; i < ring.size(); ++i) segments_.emplace_back(point(ring[i]), point(ring[(i + 1) % ring.size()]));
  }
  /// 1 inside, 0 outside, -1 on the boundary.
  int classify(const Point& w) const {
    bool in = false;
    for (const auto& [p, q] : segments_) {
      const CGAL::Orientation o = CGAL::orientation(p, q, w);
      if (o == CGAL::COLLINEAR && CGAL::collinear_are_ordered_along_line(p, w, q)) return -1;
      const bool p_above = CGAL::compare_y(p, w) == CGAL::LARGER, q_above = CGAL::compare_y(q, w) == CGAL::LARGER;
      // The crossing is to the right of w <=> w is left of the edge going up, right of it going down.
      if (p_above != q_above && o == (q_above ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN)) in = !in;
    }
    return in ? 1 : 0;
  }

 private:
  static Point point(const Rational_point& w) {
    return Point(internal::from_rational<typename K::FT>(w.x), internal::from_rational<typename K::FT>(w.y));
  }
  std::vector<std::pair<Point, Point>> segments_;
};

/// After refinement the in-domain faces are exactly the faces whose centroid
/// is inside the original domain: nothing meshed in a hole or a pocket,
/// nothing lost. Returns the number of in-domain faces.
template <class CT>
std::size_t check_refined_domain(const CT& ct, const Rings& rings) {
  const Domain_test<typename CT::Geom_traits> domain(rings);
  std::size_t in = 0, on = 0, wrong = 0;
  for (auto f = ct.finite_faces_begin(); f != ct.finite_faces_end(); ++f) {
    const int c = domain.classify(CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
    on += c < 0;
    wrong += f->is_in_domain() != (c == 1);
    in += f->is_in_domain();
  }
  CHECK(on == 0);
  CHECK(wrong == 0);
  return in;
}

template <class CT>
void check_refinement(const CT& ct, const Reference& ref, bool with_seeds) {
  using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CT>;
  CT copy = ct;  // the exported triangulation itself is not touched
  if (with_seeds) {
    const auto seeds = hole_seeds(copy);
    CGAL::refine_Delaunay_mesh_2(copy, seeds.begin(), seeds.end(), Criteria(0.125, 0), false);
  } else {
    CGAL::refine_Delaunay_mesh_2(copy, Criteria(0.125, 0), true);  // domain_specified: keep our marks
  }
  REQUIRE(copy.is_valid());
  CHECK(check_refined_domain(copy, ref.rings) >= ref.mesh.triangles.size());
  // The original is unchanged.
  CHECK(in_domain_faces(ct, Ids(ct, ref)) == ref.triangles);
}

struct Meshed {
  Polygonal_domain_2<> domain;
  Quadtree_mesher_2<> mesher;
  explicit Meshed(Polygonal_domain_2<> d) : domain(std::move(d)), mesher(domain) {}
};

/// Everything on one mesh with Epeck and the oracle; `full` adds the
/// refinements and the other kernels (Simple_cartesian<Gmpq>, plain CT2).
void check_all(const Exact_mesh_2& mesh, const Rings& rings, bool full) {
  const Reference ref(mesh, rings);
  CHECK(ref.ring_pieces() == ref.boundary);

  Cdt_epeck cdt;
  std::vector<Cdt_epeck::Face_handle> faces;
  internal::fill_triangulation(mesh, rings, cdt, &faces);
  const Ids id(cdt, ref);
  check_structure(cdt, ref, id, faces);
  CHECK(in_domain_faces(cdt, id) == ref.triangles);
  check_locate(cdt, ref, id);

  const Oracle_result o = oracle(ref);
  CHECK(o.in_domain == in_domain_faces(cdt, id));
  CHECK(o.boundary == constrained_edges(cdt, id));

  if (!full) return;
  check_refinement(cdt, ref, false);
  check_refinement(cdt, ref, true);

  Cdt_gmpq gq;
  std::vector<Cdt_gmpq::Face_handle> gfaces;
  internal::fill_triangulation(mesh, rings, gq, &gfaces);
  const Ids gid(gq, ref);
  check_structure(gq, ref, gid, gfaces);
  CHECK(in_domain_faces(gq, gid) == ref.triangles);

  Ct_plain ct;
  std::vector<Ct_plain::Face_handle> cfaces;
  internal::fill_triangulation(mesh, rings, ct, &cfaces);
  check_structure(ct, ref, Ids(ct, ref), cfaces);
}

// Shared domains whose mesh has at most about 30,000 triangles: the default
// run. The other non-slow ones (up to 280,000 triangles, about 1 minute in
// all) run under [slow].
bool quick_domain(const std::string& file) {
  static const std::set<std::string> quick = {
      "gmsh_t1_rectangle.poly", "p2t_deadly_quad.poly", "cgal_issue781_tiny_edge.poly", "triangle_A.poly",
      "cgal_lettre_A_2.poly", "burkardt_double_hex.poly", "burkardt_p08_pie_notch.poly",
      "burkardt_airfoil_exterior.poly", "burkardt_p13_sandia_fork.poly", "naca0012.poly", "earcut_hilbert.poly"};
  return quick.count(file) > 0;
}

void check_shared_domains(bool quick) {
  std::size_t n = 0;
  for (const auto& d : test::shared_polygon_domains()) {
    if (d.slow || quick_domain(d.file) != quick) continue;
    INFO(d.file);
    const Meshed m(Polygonal_domain_2<>(read_domain_file(test::domain_path(d.file)), test::options_for(d)));
    check_all(m.mesher.mesh(), m.mesher.rings(), false);
    ++n;
  }
  CHECK(n > 0);
}

}  // namespace

TEST_CASE("CGAL output: the face base trait", "[cgal]") {
  STATIC_REQUIRE(internal::Has_in_domain_flag<Cdt_epeck::Face>::value);
  STATIC_REQUIRE(internal::Has_in_domain_flag<Cdt_epick::Face>::value);
  STATIC_REQUIRE_FALSE(internal::Has_in_domain_flag<Ct_plain::Face>::value);
  STATIC_REQUIRE(internal::Has_is_flipable<Cdt_epeck>::value);
  STATIC_REQUIRE_FALSE(internal::Has_is_flipable<Ct_plain>::value);
}

TEST_CASE("CGAL output: shared polygon domains up to 30k triangles, against the CT2 oracle", "[cgal][domains]") {
  check_shared_domains(true);
}

TEST_CASE("CGAL output: the larger non-slow shared polygon domains, against the CT2 oracle",
          "[cgal][domains][slow]") {
  check_shared_domains(false);
}

TEST_CASE("CGAL output: the 35 CG:SHOP 2025 instances, against the CT2 oracle", "[cgal][domains][cgshop]") {
  std::size_t n = 0;
  for (const std::string& f : test::cgshop2025_files()) {
    INFO(f);
    const Meshed m{Polygonal_domain_2<>(read_domain_file(f))};
    check_all(m.mesher.mesh(), m.mesher.rings(), false);
    ++n;
  }
  CHECK(n == 35);
}

// ne50_afroeurasia (788k triangles). p2t_debug2 (20M triangles) is left out:
// the oracle and the reference maps would take about an hour there; its mesh
// is checked by check_mesh under [slow] in test_mesh_domains.cpp.
TEST_CASE("CGAL output: ne50_afroeurasia, against the CT2 oracle", "[cgal][domains][slow]") {
  for (const auto& d : test::shared_polygon_domains()) {
    if (std::string(d.file) != "ne50_afroeurasia.poly") continue;
    const Meshed m(Polygonal_domain_2<>(read_domain_file(test::domain_path(d.file)), test::options_for(d)));
    check_all(m.mesher.mesh(), m.mesher.rings(), false);
    return;
  }
  FAIL("ne50_afroeurasia.poly is not in the domain table");
}

TEST_CASE("CGAL output: 200 random domains with holes, against the CT2 oracle and refine_Delaunay_mesh_2",
          "[cgal][random]") {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Raw_domain raw = test::random_domain(seed);
    INFO(test::describe(raw));
    const Meshed m{Polygonal_domain_2<>(raw)};
    check_all(m.mesher.mesh(), m.mesher.rings(), true);
  }
}

TEST_CASE("CGAL output: inserting points and boundary into a CDT picks other diagonals", "[cgal][random]") {
  // Why the builder writes the TDS: on right triangles the CDT's choice among
  // cocircular diagonals is not ours.
  std::size_t differ = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Meshed m{Polygonal_domain_2<>(test::random_domain(seed))};
    const Reference ref(m.mesher.mesh(), m.mesher.rings());
    Cdt_epeck cdt;
    auto point = [](const Rational_point& w) {
      return Cdt_epeck::Point(internal::from_rational<CGAL::Epeck::FT>(w.x), internal::from_rational<CGAL::Epeck::FT>(w.y));
    };
    for (const auto& ring : ref.rings)
      for (std::size_t i = 0; i < ring.size(); ++i) cdt.insert_constraint(point(ring[i]), point(ring[(i + 1) % ring.size()]));
    for (const Rational_point& w : ref.mesh.vertices) cdt.insert(point(w));
    REQUIRE(cdt.number_of_vertices() == ref.mesh.vertices.size());
    const Ids id(cdt, ref);
    const Domain_test<CGAL::Epeck> domain(ref.rings);
    std::set<Triple> in;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
      if (domain.classify(CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point())) == 1)
        in.insert(face_triple(f, id));
    REQUIRE(in.size() == ref.mesh.triangles.size());  // same vertices, same domain: same number of triangles
    differ += in != ref.triangles;
  }
  CHECK(differ > 0);
}

TEST_CASE("CGAL output: the builder refuses a mesh that is not the domain, or not Delaunay", "[cgal]") {
  const Meshed m{Polygonal_domain_2<>(test::random_domain(7))};
  Exact_mesh_2 mesh = m.mesher.mesh();
  Cdt_epeck cdt;
  internal::fill_triangulation(mesh, m.mesher.rings(), cdt);
  CHECK(cdt.is_valid());
  mesh.triangles.pop_back();  // a gap: the boundary no longer follows the rings
  CHECK_THROWS_AS(internal::fill_triangulation(mesh, m.mesher.rings(), cdt), Error);
  mesh.triangles.push_back(mesh.triangles.front());  // an overlap
  CHECK_THROWS_AS(internal::fill_triangulation(mesh, m.mesher.rings(), cdt), Error);

  // A kite with its non-Delaunay diagonal (an obtuse angle opposite it): a
  // CT2 takes it, a CDT does not.
  Exact_mesh_2 kite;
  kite.vertices = {{Rational(0), Rational(0)}, {Rational(2), Rational(-1)}, {Rational(4), Rational(0)},
                   {Rational(2), Rational(1)}};
  kite.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Rings rings = {kite.vertices.to_vector()};
  Ct_plain ct;
  internal::fill_triangulation(kite, rings, ct);
  CHECK(ct.is_valid());
  CHECK(ct.number_of_faces() == 2);
  CHECK_THROWS_WITH(internal::fill_triangulation(kite, rings, cdt), Catch::Contains("not locally Delaunay"));
  kite.triangles = {{0, 1, 3}, {1, 2, 3}};  // the other diagonal
  internal::fill_triangulation(kite, rings, cdt);
  CHECK(cdt.is_valid());
  CHECK(cdt.number_of_faces() == 2);
  // Rings that are not the mesh boundary.
  const Rings wrong = {{kite.vertices[0], kite.vertices[2], kite.vertices[3]}};
  CHECK_THROWS_AS(internal::fill_triangulation(kite, wrong, cdt), Error);
  // An empty mesh gives an empty triangulation.
  internal::fill_triangulation(Exact_mesh_2(), Rings(), cdt);
  CHECK(cdt.number_of_vertices() == 0);
  CHECK(cdt.is_valid());
}

/// is_valid() of a triangulation that may be invalid: with CGAL's assertions on
/// (no NDEBUG) is_valid() throws at the first violation instead of returning false.
template <class T>
bool valid_or_false(const T& t) {
  try {
    return t.is_valid();
  } catch (const CGAL::Failure_exception&) {
    return false;
  }
}

TEST_CASE("CGAL output: rounded Epick copy, lloyd_optimize_mesh_2 runs on it", "[cgal]") {
  std::size_t exact_copies = 0, optimized = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Meshed m{Polygonal_domain_2<>(test::random_domain(seed))};
    INFO("seed " << seed);
    const Exact_mesh_2& mesh = m.mesher.mesh();
    const Reference ref(mesh, m.mesher.rings());
    Cdt_epeck cdt;
    internal::fill_triangulation(mesh, m.mesher.rings(), cdt);

    Cdt_epick e;
    internal::convert_to_epick(cdt, e);
    // Same structure and flags, points rounded to the nearest double.
    CHECK(e.number_of_vertices() == cdt.number_of_vertices());
    CHECK(e.number_of_faces() == cdt.number_of_faces());
    std::set<std::pair<double, double>> rounded, copied;
    for (const Rational_point& w : mesh.vertices) rounded.emplace(internal::nearest_double(w.x), internal::nearest_double(w.y));
    for (auto v = e.finite_vertices_begin(); v != e.finite_vertices_end(); ++v) copied.emplace(v->point().x(), v->point().y());
    CHECK(copied == rounded);
    std::size_t in = 0, constrained = 0;
    for (auto f = e.finite_faces_begin(); f != e.finite_faces_end(); ++f) in += f->is_in_domain();
    for (auto ed = e.finite_edges_begin(); ed != e.finite_edges_end(); ++ed) constrained += e.is_constrained(*ed);
    CHECK(in == mesh.triangles.size());
    CHECK(constrained == ref.boundary.size());
    // With every coordinate a double nothing is lost; otherwise the copy may
    // even be invalid (documented), and is used only if it is valid.
    if (m.mesher.statistics().non_double_vertices == 0) {
      ++exact_copies;
      REQUIRE(e.is_valid());
    }
    if (!valid_or_false(e) || mesh.triangles.size() > 800 || optimized >= 3) continue;
    const auto seeds = hole_seeds(e);
    const CGAL::Mesh_optimization_return_code rc = CGAL::lloyd_optimize_mesh_2(
        e, CGAL::parameters::max_iteration_number = 10, CGAL::parameters::seeds_begin = seeds.begin(),
        CGAL::parameters::seeds_end = seeds.end());
    CHECK(rc != CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR);
    CHECK(e.is_valid());
    ++optimized;
  }
  CHECK(exact_copies > 0);
  CHECK(optimized == 3);
}

TEST_CASE("CGAL output: the vertex info traits", "[cgal][info]") {
  STATIC_REQUIRE(internal::Has_vertex_origin_info<Cdt_origin::Vertex>::value);
  STATIC_REQUIRE_FALSE(internal::Has_index_info<Cdt_origin::Vertex>::value);
  STATIC_REQUIRE(internal::Has_index_info<Cdt_index::Vertex>::value);
  STATIC_REQUIRE(internal::Has_index_info<Info_cdt<int>::Vertex>::value);
  STATIC_REQUIRE_FALSE(internal::Has_vertex_origin_info<Cdt_index::Vertex>::value);
  STATIC_REQUIRE_FALSE(internal::Has_index_info<Info_cdt<bool>::Vertex>::value);
  STATIC_REQUIRE_FALSE(internal::Has_vertex_origin_info<Cdt_epeck::Vertex>::value);
  STATIC_REQUIRE_FALSE(internal::Has_index_info<Cdt_epeck::Vertex>::value);
  STATIC_REQUIRE_FALSE(internal::Has_vertex_origin_info<Cdt_epick::Vertex>::value);
}

TEST_CASE("CGAL output: vertex info is the mesh's vertex origin (kind and case): every kind on domains with holes",
          "[cgal][info]") {
  std::map<Vertex_origin::Kind, std::size_t> kinds;
  auto check_mesh = [&](const Exact_mesh_2& mesh, const Rings& rings) {
    const Reference ref(mesh, rings);
    REQUIRE(mesh.vertex_origin.size() == mesh.vertices.size());
    Cdt_origin cdt;
    std::vector<Cdt_origin::Face_handle> faces;
    internal::fill_triangulation(mesh, rings, cdt, &faces);
    const Ids id(cdt, ref);
    check_structure(cdt, ref, id, faces);  // the info vertex base changes nothing else
    CHECK(in_domain_faces(cdt, id) == ref.triangles);
    std::size_t wrong_kind = 0, wrong_case = 0, n = 0;
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v, ++n) {
      const Vertex_origin& want = mesh.vertex_origin[id(v)];
      wrong_kind += v->info().kind != want.kind;
      REQUIRE(v->info().case_index < mesh.case_names.size());
      wrong_case += mesh.case_names[v->info().case_index] != mesh.case_names[want.case_index];
      ++kinds[v->info().kind];
    }
    CHECK(n == mesh.vertices.size());  // every vertex is a mesh vertex: the fills add none
    CHECK(wrong_kind == 0);
    CHECK(wrong_case == 0);

    Cdt_index icdt;
    internal::fill_triangulation(mesh, rings, icdt);
    REQUIRE(icdt.is_valid());
    std::size_t wrong_index = 0;
    for (auto v = icdt.finite_vertices_begin(); v != icdt.finite_vertices_end(); ++v)
      wrong_index += v->info() != ref.of(v->point());
    CHECK(wrong_index == 0);
  };
  for (const char* f : {"cgal_lettre_A_2.poly", "burkardt_double_hex.poly", "burkardt_p08_pie_notch.poly"}) {
    INFO(f);
    for (const auto& d : test::shared_polygon_domains())
      if (std::string(d.file) == f) {
        const Meshed m(Polygonal_domain_2<>(read_domain_file(test::domain_path(d.file)), test::options_for(d)));
        REQUIRE(m.mesher.rings().size() > 1);  // holes
        check_mesh(m.mesher.mesh(), m.mesher.rings());
      }
  }
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Raw_domain raw = test::random_domain(seed);
    INFO(test::describe(raw));
    const Meshed m{Polygonal_domain_2<>(raw)};
    check_mesh(m.mesher.mesh(), m.mesher.rings());
  }
  for (auto k : {Vertex_origin::input_vertex, Vertex_origin::quad_corner, Vertex_origin::edge_crossing,
                 Vertex_origin::steiner}) {
    INFO(to_string(k));
    CHECK(kinds[k] > 0);
  }
  // A side point of a leaf is a corner of the deeper in-domain neighbour that
  // put it there, and the more specific origin wins (quad corner before side
  // point): after the merge no vertex is left a side point.
  CHECK(kinds[Vertex_origin::side_point] == 0);
}

TEST_CASE("CGAL output: a hand-built mesh without origins leaves the info default", "[cgal][info]") {
  Exact_mesh_2 kite;
  kite.vertices = {{Rational(0), Rational(0)}, {Rational(2), Rational(-1)}, {Rational(4), Rational(0)},
                   {Rational(2), Rational(1)}};
  kite.triangles = {{0, 1, 3}, {1, 2, 3}};
  const Rings rings = {kite.vertices.to_vector()};
  Cdt_origin cdt;
  internal::fill_triangulation(kite, rings, cdt);
  REQUIRE(cdt.is_valid());
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    CHECK(v->info().kind == Vertex_origin().kind);
    CHECK(v->info().case_index == 0);
  }
  Info_cdt<int> icdt;
  internal::fill_triangulation(kite, rings, icdt);
  const Reference ref(kite, rings);
  std::set<int> indices;
  for (auto v = icdt.finite_vertices_begin(); v != icdt.finite_vertices_end(); ++v) {
    CHECK(v->info() == int(ref.of(v->point())));
    indices.insert(v->info());
  }
  CHECK(indices == std::set<int>{0, 1, 2, 3});
}

TEST_CASE("make_nonobtuse_mesh_2: vertex info and case names through the CGAL entry point", "[cgal][info][make]") {
  using K = CGAL::Epeck;
  CGAL::Polygon_2<K> outer, hole;
  for (auto [x, y] : {std::pair{0, 0}, {8, 0}, {8, 5}, {3, 7}, {0, 5}}) outer.push_back(K::Point_2(x, y));
  for (auto [x, y] : {std::pair{2, 2}, {3, 4}, {5, 3}}) hole.push_back(K::Point_2(x, y));
  const CGAL::Polygon_with_holes_2<K> pwh(outer, &hole, &hole + 1);

  Cdt_origin cdt;
  std::vector<std::string> names;
  nonobtuse::make_nonobtuse_mesh_2(pwh, cdt, parameters::case_names(&names));
  REQUIRE(cdt.is_valid());
  // The same mesh through the mesher: same origin and case name at every point.
  const Meshed m{Polygonal_domain_2<>(pwh, Domain_options())};
  const Exact_mesh_2& mesh = m.mesher.mesh();
  REQUIRE(names == mesh.case_names);
  const Reference ref(mesh, m.mesher.rings());
  REQUIRE(cdt.number_of_vertices() == mesh.vertices.size());
  std::size_t wrong = 0, inputs = 0;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    const Vertex_origin& want = mesh.vertex_origin[ref.of(v->point())];
    REQUIRE(v->info().case_index < names.size());
    wrong += v->info().kind != want.kind || names[v->info().case_index] != mesh.case_names[want.case_index];
    inputs += v->info().kind == Vertex_origin::input_vertex;
  }
  CHECK(wrong == 0);
  CHECK(inputs == outer.size() + hole.size());
  // Without the parameter, and with the ordinary vertex base: still fine.
  Cdt_epeck plain;
  nonobtuse::make_nonobtuse_mesh_2(pwh, plain);
  CHECK(plain.is_valid());
  CHECK(plain.number_of_vertices() == cdt.number_of_vertices());
}
