// Triangulation_updater_2: keeps a CGAL constrained (Delaunay) triangulation
// in step with an Adaptive_quadtree_mesh_2 (paper section 6).
//
//   Adaptive_quadtree_mesh_2<K> mesh(domain);
//   CDT cdt;
//   Triangulation_updater_2<CDT> link(mesh, cdt);      // fills cdt (make_nonobtuse_mesh_2's builder)
//   Mesh_changes c = mesh.refine(selection, level);
//   link.update(mesh, c);                              // cdt follows; is_valid() holds
//
// In place, O(size of the change): the faces of the removed triangles are
// deleted and the faces of the added ones created and linked to the faces
// around them: constrained boundary edges and is_in_domain() flags kept,
// vertex infos set. The new faces are non-obtuse, so every new unconstrained
// edge between them is locally Delaunay.
//
// A change near the boundary also splits boundary pieces (refinement puts
// new edge crossings on them) or joins them (coarsening takes crossings
// away). Then the out-of-domain faces change too: for each changed run of
// pieces between two vertices that stay, the fill faces around the removed
// crossings are replaced by an exact ear triangulation of the polygon they
// leave (a join), and the fill face across the piece is split into a fan at
// the new crossings (a split); in a constrained Delaunay triangulation
// Lawson flips from the new edges (CGAL's propagating_flip) make the fill
// Delaunay again. Flips never cross a constrained edge, so they stay
// outside the domain and our faces are untouched.
//
// Re-export: a change the in-place update cannot map (say, the fill faces
// around a removed crossing do not form one simple polygon) is detected
// before anything changes, and the whole triangulation is rebuilt
// (fill_triangulation); update() says which it did and why. The face of
// each of our triangles and the vertex of each of our vertices are kept
// (face(t), vertex(v)).
#ifndef NONOBTUSE_TRIANGULATION_UPDATER_2_H
#define NONOBTUSE_TRIANGULATION_UPDATER_2_H

#include <nonobtuse/Adaptive_quadtree_mesh_2.h>
#include <nonobtuse/internal/mesh/build_triangulation.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace nonobtuse {

struct Triangulation_update_report {
  bool in_place = true;  ///< false: a change the in-place update does not handle; the triangulation was rebuilt
  std::size_t faces_removed = 0, faces_added = 0, vertices_removed = 0, vertices_added = 0;
  std::size_t pieces_split = 0,
              pieces_joined = 0;     ///< boundary pieces split (refinement) / joined (coarsening) in place
  const char* rebuilt_because = "";  ///< when not in place: which check of the in-place update failed
  double microseconds = 0;
};

/// Does CT restore the Delaunay property by flips (a constrained Delaunay triangulation)?
template <class CT, class = void>
struct Has_propagating_flip : std::false_type {};
template <class CT>
struct Has_propagating_flip<
    CT, std::void_t<decltype(std::declval<CT&>().propagating_flip(std::declval<typename CT::List_edges&>()))>>
    : std::true_type {};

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
    r.in_place = try_in_place(mesh, c, r);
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

  struct Across {
    Face_handle g;  ///< the kept face across an outer edge of the changed region
    int j;          ///< the edge's index in g
    bool constrained;
  };
  /// A run of the domain's boundary between two vertices a and b that stay,
  /// whose pieces changed: removed pieces a = q0, ..., qk = b through removed
  /// crossings, added pieces a = p0, ..., pm = b through new ones (k or m is
  /// 1 for a plain split or join). Outside the domain the fill faces around
  /// the removed crossings are replaced by a triangulation of the polygon
  /// they leave, closed by (a, b) (a join); then the fill face across (a, b)
  /// is split into a fan at the new crossings.
  struct Boundary_run {
    std::vector<std::uint32_t> removed_chain, added_chain;
    Across fill;  ///< the fill face across (a, b) when nothing is joined
    // The join, when removed_chain has crossings:
    std::vector<Face_handle> faces;                     ///< the fill faces that go
    std::vector<Vertex_handle> poly;                    ///< the polygon they leave: a, ..., b (closed by b -> a)
    std::vector<std::pair<Face_handle, int>> link;      ///< edge i (poly[i] -> poly[i + 1]) as an edge of those faces
    std::vector<std::array<std::size_t, 3>> triangles;  ///< the polygon's triangulation (indices into poly)
  };
  /// New fill face edges whose face across is also replaced: linked to each
  /// other at the end, by their vertices.
  using Pending = std::map<std::pair<const void*, const void*>, std::pair<Face_handle, int>>;

  /// The in-place update; false (and ct untouched) if the change is not one
  /// it handles. Boundary pieces split (refinement) or joined (coarsening)
  /// are handled on the out-of-domain side too; a CDT is then made Delaunay
  /// again there by flips, which never cross the constrained boundary, so
  /// our faces stay as they are.
  template <class K>
  bool try_in_place(const Adaptive_quadtree_mesh_2<K>& mesh, const Mesh_changes& c, Triangulation_update_report& r) {
    auto fail = [&r](const char* why) {
      r.rebuilt_because = why;
      return false;
    };
    // ---- plan (nothing changes until every check has passed) ----
    // The removed faces, and across each of their outer edges (whose other
    // side is not removed) the face and index it must be linked to again.
    std::unordered_set<const void*> removed;
    for (std::uint32_t t : c.triangles_removed) removed.insert(&*face_[t]);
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
    // The added triangles' outer edges must be those, but for boundary pieces split or joined.
    std::unordered_map<std::uint64_t, std::pair<std::size_t, int>> inner;  // directed edge -> (added k, index)
    for (std::size_t k = 0; k < c.triangles_added.size(); ++k) {
      const auto& f = mesh.triangle(c.triangles_added[k]);
      for (int i = 0; i < 3; ++i)
        inner.emplace(key(f[std::size_t((i + 1) % 3)], f[std::size_t((i + 2) % 3)]), std::pair{k, i});
    }
    std::unordered_map<std::uint32_t, std::uint32_t> new_piece, old_piece;  // boundary pieces without a match, a -> b
    for (const auto& [e, where] : inner) {
      const std::uint32_t a = std::uint32_t(e >> 32), b = std::uint32_t(e & 0xffffffffu);
      if (inner.count(key(b, a)) || outer.count(e)) continue;
      if (!new_piece.emplace(a, b).second) return fail("two new boundary pieces start at one vertex");
    }
    for (const auto& [e, x] : outer)
      if (!inner.count(e)) {
        if (!x.constrained) return fail("an unmatched outer edge is not a boundary piece");
        if (!old_piece.emplace(std::uint32_t(e >> 32), std::uint32_t(e & 0xffffffffu)).second)
          return fail("two old boundary pieces start at one vertex");
      }
    const std::unordered_set<std::uint32_t> added_vertex(c.vertices_added.begin(), c.vertices_added.end()),
        removed_vertex(c.vertices_removed.begin(), c.vertices_removed.end());
    // Edges are keyed by vertex ids. One operation never reuses a slot it
    // freed, but a change set combined over several (combine()) can name one
    // id as removed (the old vertex) and added (a new one in its slot): the
    // keys would then mix the two vertices.
    for (std::uint32_t v : c.vertices_added)
      if (removed_vertex.count(v)) return fail("a vertex id is both removed and added (a combined change set reused its slot)");
    // Follows pieces from a while the vertices reached are in `through`.
    auto chain = [](const std::unordered_map<std::uint32_t, std::uint32_t>& piece, std::uint32_t a,
                    const std::unordered_set<std::uint32_t>& through, std::vector<std::uint32_t>& out) {
      out.assign(1, a);
      for (std::size_t steps = 0; steps <= piece.size(); ++steps) {
        const auto it = piece.find(out.back());
        if (it == piece.end()) return false;
        out.push_back(it->second);
        if (!through.count(it->second)) return true;
      }
      return false;
    };
    // Runs start at vertices that stay.
    std::vector<Boundary_run> runs;
    std::size_t new_used = 0, old_used = 0;
    std::unordered_set<const void*> fill_deleted;  // old fill faces replaced, each once
    for (const auto& [a, b] : old_piece) {
      if (removed_vertex.count(a)) continue;  // inside a run
      Boundary_run run;
      if (!chain(old_piece, a, removed_vertex, run.removed_chain) ||
          !chain(new_piece, a, added_vertex, run.added_chain) || run.removed_chain.back() != run.added_chain.back())
        return fail("a changed run of boundary pieces does not start and end at the same vertices");
      new_used += run.added_chain.size() - 1;
      old_used += run.removed_chain.size() - 1;
      if (run.removed_chain.size() > 2) {
        if (!plan_join(run.removed_chain, removed, run))
          return fail("the fill faces around the removed crossings are not one simple polygon");
        for (const Face_handle& f : run.faces)
          if (!fill_deleted.insert(&*f).second) return fail("two joins share a fill face");
      } else {
        run.fill = outer.at(key(a, run.removed_chain.back()));
        if (!fill_deleted.insert(&*run.fill.g).second) return fail("two split pieces share their fill face");
      }
      const auto& p = run.added_chain;
      for (std::size_t i = 1; i + 1 < p.size(); ++i)  // the new points lie on the piece (a, b), in order
        if (!on_segment(mesh.point(p[i - 1]), mesh.point(p[i]), mesh.point(p.back())))
          return fail("a new point is not on the piece it splits");
      runs.push_back(std::move(run));
    }
    if (new_used != new_piece.size() || old_used != old_piece.size()) return fail("unmatched pieces left over");

    // ---- replace: new vertices, the out-of-domain side, our faces, links; then the old faces and vertices go ----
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
    std::vector<typename CT::Edge> to_flip;
    std::vector<Face_handle> fill_gone;
    Pending pending;
    for (Boundary_run& run : runs) {
      if (run.removed_chain.size() > 2)
        run.fill = join_fill_faces(run, removed, fill_deleted, outer, pending, to_flip, fill_gone);
      if (run.added_chain.size() > 2) split_fill_face(run, removed, fill_deleted, outer, pending, to_flip, fill_gone);
    }
    for (auto& [e, fe] : pending) {  // both sides of each are new faces now
      const auto twin = pending.find({e.second, e.first});
      if (twin == pending.end()) {
        r.rebuilt_because = "a replaced fill face edge has no replacement across";
        return false;  // the caller rebuilds from scratch (fill_triangulation clears ct first)
      }
      fe.first->set_neighbor(fe.second, twin->second.first);
    }
    std::vector<Face_handle> added(c.triangles_added.size());
    for (std::size_t k = 0; k < added.size(); ++k) {
      const auto& f = mesh.triangle(c.triangles_added[k]);
      added[k] = tds.create_face(vertex_[f[0]], vertex_[f[1]], vertex_[f[2]]);
      if constexpr (internal::Has_in_domain_flag<typename CT::Face>::value) added[k]->set_in_domain(true);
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
          const auto it = outer.find(key(a, b));
          if (it == outer.end()) {
            r.rebuilt_because = "an outer edge of the added faces has no face across";
            return false;  // as above: the caller rebuilds
          }
          const Across& x = it->second;
          added[k]->set_neighbor(i, x.g);
          x.g->set_neighbor(x.j, added[k]);
          added[k]->set_constraint(i, x.constrained);
          x.g->set_constraint(x.j, x.constrained);
        }
      }
      for (int i = 0; i < 3; ++i) added[k]->vertex(i)->set_face(added[k]);
    }
    for (std::uint32_t t : c.triangles_removed) tds.delete_face(face_[t]);
    for (const Face_handle& g : fill_gone) tds.delete_face(g);
    for (const Vertex_handle& v : old_vertices) {
      id_.erase(&*v);
      tds.delete_vertex(v);
    }
    for (std::size_t k = 0; k < added.size(); ++k) face_[c.triangles_added[k]] = added[k];
    {  // edges of faces that went (a join's face split again) are not flipped
      std::unordered_set<const void*> dead;
      for (const Face_handle& g : fill_gone) dead.insert(&*g);
      std::vector<typename CT::Edge> live;
      for (const auto& e : to_flip)
        if (!dead.count(&*e.first)) live.push_back(e);
      restore_delaunay(live);
    }
    for (const Boundary_run& run : runs) {
      r.pieces_split += run.added_chain.size() > 2;
      r.pieces_joined += run.removed_chain.size() > 2;
    }
    return true;
  }

  /// Is q strictly inside the segment p r (exact)?
  static bool on_segment(const Rational_point& p, const Rational_point& q, const Rational_point& r) {
    if (internal::orientation(p, r, q) != 0) return false;
    return (p.x - q.x) * (r.x - q.x) + (p.y - q.y) * (r.y - q.y) < 0;
  }

  /// The fill faces around the removed crossings of chain q0..qk, the
  /// polygon they leave (a to b along their outer edges, closed by b -> a)
  /// and its ear triangulation, decided exactly. False if that region is not
  /// a simple polygon of finite faces (or the single infinite face of a hull piece).
  bool plan_join(const std::vector<std::uint32_t>& q, const std::unordered_set<const void*>& removed, Boundary_run& j) {
    std::unordered_set<const void*> gone;
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
      const Vertex_handle v = vertex_[q[i]];
      auto fc = ct_.incident_faces(v), done = fc;
      do {
        const Face_handle f = fc;
        if (!removed.count(&*f) && gone.insert(&*f).second) j.faces.push_back(f);
      } while (++fc != done);
    }
    // The region's boundary but the chain pieces (seen from outside they run
    // q(i+1) -> q(i)): edges of those faces whose face across does not go.
    std::unordered_set<std::uint64_t> chain_edge;
    for (std::size_t i = 0; i + 1 < q.size(); ++i) chain_edge.insert(key(q[i + 1], q[i]));
    std::unordered_map<const void*, std::pair<Face_handle, int>> from;  // start vertex -> edge
    for (const Face_handle& f : j.faces)
      for (int i = 0; i < 3; ++i) {
        if (gone.count(&*f->neighbor(i))) continue;
        const Vertex_handle u = f->vertex(CT::ccw(i)), w = f->vertex(CT::cw(i));
        if (removed.count(&*f->neighbor(i)) && chain_edge.count(key(id_of(u), id_of(w)))) continue;
        if (!from.emplace(&*u, std::pair{f, i}).second) return false;  // pinched: not one simple polygon
      }
    // Walk from a to b counter-clockwise around the region; b -> a closes it.
    Vertex_handle at = vertex_[q.front()];
    const Vertex_handle end = vertex_[q.back()];
    std::vector<Vertex_handle>& poly = j.poly;
    poly.assign(1, at);
    while (at != end) {
      const auto it = from.find(&*at);
      if (it == from.end() || j.link.size() >= from.size()) return false;
      j.link.push_back(it->second);
      at = it->second.first->vertex(CT::cw(it->second.second));
      poly.push_back(at);
    }
    if (j.link.size() != from.size() || poly.size() < 3) return false;  // more than one loop
    for (const Vertex_handle& v : poly)
      if (ct_.is_infinite(v)) {
        if (poly.size() != 3) return false;
        j.triangles.push_back({0, 1, 2});  // a, infinite, b: the hull piece's infinite face
        return true;
      }
    // Ear clipping with exact orientation tests.
    const auto orient = ct_.geom_traits().orientation_2_object();
    std::vector<std::size_t> rest(poly.size());
    for (std::size_t i = 0; i < rest.size(); ++i) rest[i] = i;
    auto pt = [&](std::size_t i) -> const Point& { return poly[i]->point(); };
    while (rest.size() > 3) {
      bool clipped = false;
      for (std::size_t k = 0; k < rest.size() && !clipped; ++k) {
        const std::size_t u = rest[(k + rest.size() - 1) % rest.size()], v = rest[k], w = rest[(k + 1) % rest.size()];
        if (orient(pt(u), pt(v), pt(w)) != CGAL::LEFT_TURN) continue;
        bool empty = true;
        for (std::size_t x : rest) {
          if (x == u || x == v || x == w) continue;
          if (orient(pt(u), pt(v), pt(x)) != CGAL::RIGHT_TURN && orient(pt(v), pt(w), pt(x)) != CGAL::RIGHT_TURN &&
              orient(pt(w), pt(u), pt(x)) != CGAL::RIGHT_TURN) {
            empty = false;
            break;
          }
        }
        if (!empty) continue;
        j.triangles.push_back({u, v, w});
        rest.erase(rest.begin() + std::ptrdiff_t(k));
        clipped = true;
      }
      if (!clipped) return false;
    }
    if (orient(pt(rest[0]), pt(rest[1]), pt(rest[2])) != CGAL::LEFT_TURN) return false;
    j.triangles.push_back({rest[0], rest[1], rest[2]});
    return true;
  }

  /// Links new fill face f's edge i to what is across it: one of our faces
  /// that goes (the new one across links in later, through `outer`), an old
  /// fill face that goes (its replacement links at the end, `pending`), or a
  /// face that stays (linked now).
  void link_fill_edge(Face_handle f, int i, Face_handle replaced, Face_handle across, int mirror, bool constrained,
                      const std::unordered_set<const void*>& removed,
                      const std::unordered_set<const void*>& fill_deleted,
                      std::unordered_map<std::uint64_t, Across>& outer, Pending& pending,
                      std::vector<typename CT::Edge>& to_flip) {
    const Vertex_handle u = f->vertex(CT::ccw(i)), w = f->vertex(CT::cw(i));
    f->set_constraint(i, constrained);
    if (across == Face_handle()) {
      // `replaced` was made just before (a join's face, now split) and not
      // linked on this edge yet: f takes over its entry in `outer` or `pending`.
      const auto it = outer.find(key(id_of(w), id_of(u)));
      if (it != outer.end() && it->second.g == replaced) it->second = Across{f, i, constrained};
      else pending[{&*u, &*w}] = {f, i};
    } else if (removed.count(&*across)) {
      outer[key(id_of(w), id_of(u))] = Across{f, i, constrained};
    } else if (fill_deleted.count(&*across)) {
      pending[{&*u, &*w}] = {f, i};
      to_flip.push_back({f, i});
    } else {
      f->set_neighbor(i, across);
      across->set_neighbor(mirror, f);
      to_flip.push_back({f, i});
    }
  }

  /// Join: the planned triangulation of the polygon replaces the fill faces
  /// around the removed crossings. Returns the face across the new piece (a, b).
  Across join_fill_faces(const Boundary_run& j, const std::unordered_set<const void*>& removed,
                         const std::unordered_set<const void*>& fill_deleted,
                         std::unordered_map<std::uint64_t, Across>& outer, Pending& pending,
                         std::vector<typename CT::Edge>& to_flip, std::vector<Face_handle>& gone) {
    auto& tds = ct_.tds();
    // Entries whose face across is one of the faces that go (the chain pieces', and
    // any other piece of ours on the polygon) are replaced by the new faces below.
    std::unordered_set<const void*> going;
    for (const Face_handle& f : j.faces) going.insert(&*f);
    for (auto it = outer.begin(); it != outer.end();)
      it = going.count(&*it->second.g) ? outer.erase(it) : std::next(it);
    // Polygon edge i runs poly[i] -> poly[i + 1]; the last, poly.back() -> poly[0], is the new piece b -> a.
    std::unordered_map<std::uint64_t, std::pair<Face_handle, int>> made;  // directed (index pair) -> new face edge
    std::vector<Face_handle> faces;
    for (const auto& t : j.triangles) {
      Face_handle f = tds.create_face(j.poly[t[0]], j.poly[t[1]], j.poly[t[2]]);
      if constexpr (internal::Has_in_domain_flag<typename CT::Face>::value) f->set_in_domain(false);
      faces.push_back(f);
      for (int i = 0; i < 3; ++i)
        made.emplace((std::uint64_t(t[std::size_t((i + 1) % 3)]) << 32) | t[std::size_t((i + 2) % 3)], std::pair{f, i});
    }
    Across piece{Face_handle(), 0, true};
    for (const auto& [e, fe] : made) {
      const std::size_t u = std::size_t(e >> 32), w = std::size_t(e & 0xffffffffu);
      const Face_handle f = fe.first;
      const int i = fe.second;
      const auto twin = made.find((std::uint64_t(w) << 32) | u);
      if (twin != made.end()) {
        f->set_neighbor(i, twin->second.first);
        f->set_constraint(i, false);
        to_flip.push_back({f, i});
      } else if (u + 1 == w) {  // link edge u
        const auto& [h, k] = j.link[u];
        link_fill_edge(f, i, h, h->neighbor(k), ct_.mirror_index(h, k), h->is_constrained(k), removed, fill_deleted,
                       outer, pending, to_flip);
      } else {  // u = n - 1, w = 0: the new piece, b -> a from outside; our face across links in later
        f->set_constraint(i, true);
        piece = Across{f, i, true};
      }
    }
    outer[key(j.removed_chain.front(), j.removed_chain.back())] = piece;
    for (const Face_handle& f : faces)
      for (int k = 0; k < 3; ++k) f->vertex(k)->set_face(f);
    for (const Face_handle& f : j.faces) gone.push_back(f);
    return piece;
  }

  /// Split: the fill face (b, a, x) across the piece (a, b) becomes the fan
  /// (p(i+1), p(i), x) at the new crossings; its edges (a, x) and (x, b)
  /// keep what is across them.
  void split_fill_face(const Boundary_run& run, const std::unordered_set<const void*>& removed,
                       const std::unordered_set<const void*>& fill_deleted,
                       std::unordered_map<std::uint64_t, Across>& outer, Pending& pending,
                       std::vector<typename CT::Edge>& to_flip, std::vector<Face_handle>& gone) {
    auto& tds = ct_.tds();
    const auto& p = run.added_chain;
    const Face_handle g = run.fill.g;
    const std::uint32_t a = p.front(), b = p.back();
    const Vertex_handle x = g->vertex(run.fill.j), va = vertex_[a], vb = vertex_[b];
    const int ia = g->index(va), ib = g->index(vb);
    outer.erase(key(a, b));
    std::vector<Face_handle> fan;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      Face_handle f = tds.create_face(vertex_[p[i + 1]], vertex_[p[i]], x);
      if constexpr (internal::Has_in_domain_flag<typename CT::Face>::value) f->set_in_domain(false);
      f->set_constraint(2, true);
      fan.push_back(f);
      outer[key(p[i], p[i + 1])] = Across{f, 2, true};
    }
    for (std::size_t i = 0; i < fan.size(); ++i) {
      const Face_handle f = fan[i];
      if (i == 0) {  // (a, x): g's edge opposite b
        const Face_handle n = g->neighbor(ib);
        link_fill_edge(f, 0, g, n, n == Face_handle() ? 0 : ct_.mirror_index(g, ib), g->is_constrained(ib), removed,
                       fill_deleted, outer, pending, to_flip);
      } else {
        f->set_neighbor(0, fan[i - 1]);
        f->set_constraint(0, false);
        to_flip.push_back({f, 0});
      }
      if (i + 1 == fan.size()) {  // (x, b): g's edge opposite a
        const Face_handle n = g->neighbor(ia);
        link_fill_edge(f, 1, g, n, n == Face_handle() ? 0 : ct_.mirror_index(g, ia), g->is_constrained(ia), removed,
                       fill_deleted, outer, pending, to_flip);
      } else {
        f->set_neighbor(1, fan[i + 1]);
        f->set_constraint(1, false);
      }
      for (int k = 0; k < 3; ++k) f->vertex(k)->set_face(f);
    }
    gone.push_back(g);
  }

  /// A constrained Delaunay triangulation is made Delaunay again by flips
  /// from the edges the out-of-domain changes made (CGAL's propagating_flip).
  void restore_delaunay(const std::vector<typename CT::Edge>& edges) {
    if constexpr (Has_propagating_flip<CT>::value) {
      typename CT::List_edges list;
      for (const auto& e : edges)
        if (!ct_.is_infinite(e.first)) list.push_back(e);
      ct_.propagating_flip(list);
    } else {
      (void)edges;
    }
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
