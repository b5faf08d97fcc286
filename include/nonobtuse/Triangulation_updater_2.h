// Triangulation_updater_2: keeps a CGAL constrained (Delaunay) triangulation
// in step with an Adaptive_quadtree_mesh_2 (paper section 6).
//
//   Adaptive_quadtree_mesh_2<K> mesh(domain);
//   CDT cdt;
//   Triangulation_updater_2<CDT> link(mesh, cdt);      // fills cdt (make_nonobtuse_mesh_2's builder)
//   Mesh_changes c = mesh.refine(selection, level);
//   link.update(mesh, c);                              // cdt follows; is_valid() holds
//
// In place: when a change leaves the domain boundary's pieces as they were
// (every change away from the boundary, and most near it), the faces of the
// removed triangles are deleted and the faces of the added ones created and
// linked to the unchanged faces around them: constrained boundary edges and
// is_in_domain() flags kept, vertex infos set, O(size of the change). The
// new faces are non-obtuse, so every new unconstrained edge is locally
// Delaunay and the triangulation stays a valid CDT.
//
// Re-export: a change that splits or joins boundary pieces (a refined
// boundary leaf puts new edge crossings on the domain's boundary) also
// changes the out-of-domain fill faces and possibly the infinite faces
// across them; then the whole triangulation is rebuilt (fill_triangulation).
// update() says which it did. The face of each of our triangles and the
// vertex of each of our vertices are kept (face(t), vertex(v)).
#ifndef NONOBTUSE_TRIANGULATION_UPDATER_2_H
#define NONOBTUSE_TRIANGULATION_UPDATER_2_H

#include <nonobtuse/Adaptive_quadtree_mesh_2.h>
#include <nonobtuse/internal/mesh/build_triangulation.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace nonobtuse {

struct Triangulation_update_report {
  bool in_place = true;  ///< false: the boundary pieces changed and the triangulation was rebuilt
  std::size_t faces_removed = 0, faces_added = 0, vertices_removed = 0, vertices_added = 0;
  double microseconds = 0;
};

template <class CT>
class Triangulation_updater_2 {
 public:
  using Face_handle = typename CT::Face_handle;
  using Vertex_handle = typename CT::Vertex_handle;
  using Point = typename CT::Geom_traits::Point_2;
  using FT = typename CT::Geom_traits::FT;

  template <class K>
  Triangulation_updater_2(const Adaptive_quadtree_mesh_2<K>& mesh, CT& ct) : ct_(ct) {
    rebuild(mesh);
  }

  Face_handle face(std::uint32_t triangle) const { return face_[triangle]; }
  Vertex_handle vertex(std::uint32_t v) const { return vertex_[v]; }
  const CT& triangulation() const { return ct_; }

  /// Brings the triangulation up to date with `mesh` after the change `c`
  /// (the last operation on it).
  template <class K>
  Triangulation_update_report update(const Adaptive_quadtree_mesh_2<K>& mesh, const Mesh_changes& c) {
    const auto t0 = std::chrono::steady_clock::now();
    Triangulation_update_report r;
    r.faces_removed = c.triangles_removed.size();
    r.faces_added = c.triangles_added.size();
    r.vertices_removed = c.vertices_removed.size();
    r.vertices_added = c.vertices_added.size();
    r.in_place = try_in_place(mesh, c);
    if (!r.in_place) rebuild(mesh);
    r.microseconds = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }

 private:
  static std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; }

  template <class K>
  void rebuild(const Adaptive_quadtree_mesh_2<K>& mesh) {
    std::vector<std::uint32_t> tids, vids;
    const Exact_mesh_2 em = mesh.exact_mesh(&tids, &vids);
    std::vector<Face_handle> faces;
    internal::fill_triangulation(em, mesh.rings(), ct_, &faces);
    face_.assign(mesh.triangle_slots(), Face_handle());
    vertex_.assign(mesh.vertex_slots(), Vertex_handle());
    for (std::size_t k = 0; k < faces.size(); ++k) {
      face_[tids[k]] = faces[k];
      for (int i = 0; i < 3; ++i) vertex_[vids[em.triangles[k][std::size_t(i)]]] = faces[k]->vertex(i);
    }
    id_.clear();
    for (std::uint32_t v = 0; v < vertex_.size(); ++v)
      if (vertex_[v] != Vertex_handle()) id_[&*vertex_[v]] = v;
  }

  /// The in-place update; false (and ct untouched) if the boundary pieces changed.
  template <class K>
  bool try_in_place(const Adaptive_quadtree_mesh_2<K>& mesh, const Mesh_changes& c) {
    // The removed faces, and across each of their outer edges (whose other
    // side is not removed) the face and index it must be linked to again.
    std::unordered_set<const void*> removed;
    for (std::uint32_t t : c.triangles_removed) removed.insert(&*face_[t]);
    struct Across {
      Face_handle g;
      int j;
      bool constrained;
    };
    std::unordered_map<std::uint64_t, Across> outer;
    for (std::uint32_t t : c.triangles_removed) {
      const Face_handle f = face_[t];
      for (int i = 0; i < 3; ++i) {
        const Face_handle g = f->neighbor(i);
        if (removed.count(&*g)) continue;
        const std::uint32_t a = id_of(f->vertex(CT::ccw(i))), b = id_of(f->vertex(CT::cw(i)));
        outer.emplace(key(a, b), Across{g, g->index(f), f->is_constrained(i)});
      }
    }
    // The added triangles' outer edges must be exactly those.
    std::unordered_map<std::uint64_t, std::pair<std::size_t, int>> inner;  // directed edge -> (added k, index)
    for (std::size_t k = 0; k < c.triangles_added.size(); ++k) {
      const auto& f = mesh.triangle(c.triangles_added[k]);
      for (int i = 0; i < 3; ++i) inner.emplace(key(f[std::size_t((i + 1) % 3)], f[std::size_t((i + 2) % 3)]), std::pair{k, i});
    }
    std::size_t outer_new = 0;
    for (const auto& [e, where] : inner) {
      const std::uint32_t a = std::uint32_t(e >> 32), b = std::uint32_t(e & 0xffffffffu);
      if (inner.count(key(b, a))) continue;
      ++outer_new;
      if (!outer.count(e)) return false;  // a new boundary piece, or a side the old faces did not have
    }
    if (outer_new != outer.size()) return false;

    // Replace: new vertices, then faces, then links; then the old faces and vertices go.
    auto& tds = ct_.tds();
    if (vertex_.size() < mesh.vertex_slots()) vertex_.resize(mesh.vertex_slots());
    if (face_.size() < mesh.triangle_slots()) face_.resize(mesh.triangle_slots());
    std::vector<Vertex_handle> old_vertices;
    for (std::uint32_t v : c.vertices_removed) old_vertices.push_back(vertex_[v]);
    for (std::uint32_t v : c.vertices_added) {
      const Rational_point p = mesh.point(v);
      Vertex_handle h = tds.create_vertex();
      h->set_point(Point(internal::from_rational<FT>(p.x), internal::from_rational<FT>(p.y)));
      set_info(h, mesh, v);
      vertex_[v] = h;
      id_[&*h] = v;
    }
    std::vector<Face_handle> added(c.triangles_added.size());
    for (std::size_t k = 0; k < added.size(); ++k) {
      const auto& f = mesh.triangle(c.triangles_added[k]);
      added[k] = tds.create_face(vertex_[f[0]], vertex_[f[1]], vertex_[f[2]]);
      if constexpr (internal::Has_in_domain_flag<typename CT::Face>::value)
        added[k]->set_in_domain(true);
    }
    for (std::size_t k = 0; k < added.size(); ++k) {
      const auto& f = mesh.triangle(c.triangles_added[k]);
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = f[std::size_t((i + 1) % 3)], b = f[std::size_t((i + 2) % 3)];
        const auto twin = inner.find(key(b, a));
        if (twin != inner.end()) {
          added[k]->set_neighbor(i, added[twin->second.first]);
          added[k]->set_constraint(i, false);
        } else {
          const Across& x = outer.at(key(a, b));
          added[k]->set_neighbor(i, x.g);
          x.g->set_neighbor(x.j, added[k]);
          added[k]->set_constraint(i, x.constrained);
        }
      }
      for (int i = 0; i < 3; ++i) added[k]->vertex(i)->set_face(added[k]);
    }
    for (std::uint32_t t : c.triangles_removed) tds.delete_face(face_[t]);
    for (const Vertex_handle& v : old_vertices) {
      id_.erase(&*v);
      tds.delete_vertex(v);
    }
    for (std::size_t k = 0; k < added.size(); ++k) face_[c.triangles_added[k]] = added[k];
    return true;
  }

  /// Our vertex id of a vertex handle (the infinite vertex has none).
  std::uint32_t id_of(Vertex_handle h) const {
    const auto it = id_.find(&*h);
    return it == id_.end() ? 0xffffffffu : it->second;
  }

  template <class K>
  void set_info(Vertex_handle h, const Adaptive_quadtree_mesh_2<K>& mesh, std::uint32_t v) {
    using Vertex = typename CT::Vertex;
    if constexpr (internal::Has_vertex_origin_info<Vertex>::value) {
      h->info() = mesh.vertex_origin(v);
    } else if constexpr (internal::Has_index_info<Vertex>::value) {
      using Info = typename internal::Has_index_info<Vertex>::Info;
      h->info() = static_cast<Info>(v);  // our stable vertex id
    }
  }

  CT& ct_;
  std::vector<Face_handle> face_;
  std::vector<Vertex_handle> vertex_;
  std::unordered_map<const void*, std::uint32_t> id_;
};

}  // namespace nonobtuse

#endif
