// The live mesh's data layout (adaptivity, paper section 6): vertex and
// triangle slots with stable ids, shared vertices found by exact identity,
// and an undo log so that a change that fails its check leaves the store
// exactly as it was.
//
// Layout, chosen so that one operation costs what it touches:
// - Vertices: grid coordinates (int64 pairs) for the grid points that almost
//   every vertex is; the few genuinely rational vertices (perpendicular feet,
//   chord intersections) keep their exact grid-unit rational beside it.
//   Integer vertices are keyed in a flat open-addressing table of the two
//   int64 (grid_point_index.h: no allocation per vertex), rational ones by an
//   ordered map of exact points. A rational vertex also keeps the floors of
//   its coordinates and which of them are integers, so that the exact
//   "is it on this grid line / in this cell" questions of the conformity
//   check are answered without rational arithmetic. A reference count (the triangles using the
//   vertex) decides when a vertex leaves the mesh.
// - Triangles: three vertex ids, the leaf (quadtree node id) that emitted it
//   and its case; slot `leaf < 0` is free.
// - Ids: a removed vertex's or triangle's slot goes on a free list and is
//   reused, most recently freed first, by a later addition. An id therefore
//   names one vertex or triangle from its addition to its removal; a change
//   set lists removals against the mesh before and additions against the mesh
//   after, so one id may be in both when its slot was reused.
#ifndef NONOBTUSE_INTERNAL_ADAPT_MESH_STORE_H
#define NONOBTUSE_INTERNAL_ADAPT_MESH_STORE_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/geometry/check_tiling.h>
#include <nonobtuse/internal/mesh/grid_point_index.h>

#include <array>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

namespace nonobtuse {
namespace internal {

class Mesh_store {
 public:
  static constexpr std::uint32_t none = 0xffffffffu;

  // ---- vertices --------------------------------------------------------------
  std::size_t vertex_slots() const { return vgrid_.size(); }
  std::size_t number_of_vertices() const { return vertices_; }
  bool is_vertex(std::uint32_t v) const { return v < vrefs_.size() && vrefs_[v] > 0; }
  bool vertex_is_rational(std::uint32_t v) const { return vrational_[v] != 0; }
  /// Exact grid-unit coordinates (valid only when !vertex_is_rational).
  Grid_point vertex_grid(std::uint32_t v) const { return vgrid_[v]; }
  /// The floors of the grid-unit coordinates of any vertex (exact).
  Grid_point vertex_floor(std::uint32_t v) const { return vgrid_[v]; }
  /// Is the x (y) coordinate an integer? Then it equals vertex_floor's.
  bool vertex_x_is_integer(std::uint32_t v) const { return (vrational_[v] & 2) == 0; }
  bool vertex_y_is_integer(std::uint32_t v) const { return (vrational_[v] & 4) == 0; }
  /// Exact grid-unit coordinates of any vertex.
  Rational_point vertex_point(std::uint32_t v) const {
    if (vrational_[v]) return rational_.at(v);
    return {Rational(vgrid_[v].x), Rational(vgrid_[v].y)};
  }
  /// Exact grid-unit coordinates of a rational vertex, without a copy.
  const Rational_point& vertex_rational(std::uint32_t v) const { return rational_.at(v); }
  const Vertex_origin& vertex_origin(std::uint32_t v) const { return vorigin_[v]; }

  /// The vertex at grid point g, created if new; one reference more.
  std::uint32_t acquire(Grid_point g, Vertex_origin origin) {
    std::uint32_t v = by_grid_.find(g);
    if (v == none) {
      v = new_slot(g, 0, origin);
      by_grid_.insert(g, v);
    } else {
      refine_origin(v, origin.kind);
    }
    add_ref(v);
    return v;
  }
  std::uint32_t acquire(const Rational_point& p, Vertex_origin origin) {
    if (p.x.get_den() == 1 && p.y.get_den() == 1)  // grid points fit in int64 (62-bit grid)
      return acquire(Grid_point{p.x.get_num().get_si(), p.y.get_num().get_si()}, origin);
    auto [it, fresh] = by_rational_.try_emplace(p, none);
    if (fresh) {
      const std::uint8_t flags = std::uint8_t(1 | (p.x.get_den() != 1 ? 2 : 0) | (p.y.get_den() != 1 ? 4 : 0));
      it->second = new_slot(Grid_point{floor_of(p.x), floor_of(p.y)}, flags, origin);
      rational_[it->second] = p;
    } else {
      refine_origin(it->second, origin.kind);
    }
    add_ref(it->second);
    return it->second;
  }
  /// One reference less; the vertex leaves the mesh (its slot freed) at zero.
  void release(std::uint32_t v) {
    log_.push_back({Undo::release, v, 0});
    if (--vrefs_[v] > 0) return;
    --vertices_;
    removed_vertices_.push_back(v);
    if (vrational_[v]) by_rational_.erase(rational_.at(v));
    else by_grid_.erase(vgrid_[v]);
    free_vertices_.push_back(v);
  }

  // ---- triangles -------------------------------------------------------------
  std::size_t triangle_slots() const { return tleaf_.size(); }
  std::size_t number_of_triangles() const { return triangles_; }
  bool is_triangle(std::uint32_t t) const { return t < tleaf_.size() && tleaf_[t] >= 0; }
  const std::array<std::uint32_t, 3>& triangle(std::uint32_t t) const { return tvert_[t]; }
  std::int32_t triangle_leaf(std::uint32_t t) const { return tleaf_[t]; }
  std::uint16_t triangle_case(std::uint32_t t) const { return tcase_[t]; }

  std::uint32_t add_triangle(const std::array<std::uint32_t, 3>& v, std::int32_t leaf, std::uint16_t case_index) {
    std::uint32_t t;
    if (!free_triangles_.empty()) {
      t = free_triangles_.back();
      free_triangles_.pop_back();
      log_.push_back({Undo::triangle_from_free_list, t, 0});
    } else {
      t = std::uint32_t(tleaf_.size());
      tvert_.emplace_back();
      tleaf_.push_back(-1);
      tcase_.push_back(0);
      log_.push_back({Undo::triangle_appended, t, 0});
    }
    tvert_[t] = v;
    tleaf_[t] = leaf;
    tcase_[t] = case_index;
    ++triangles_;
    return t;
  }
  /// Frees the slot; the caller releases the three vertices.
  void remove_triangle(std::uint32_t t) {
    log_.push_back({Undo::triangle_removed, t, std::uint32_t(tleaf_[t]), tcase_[t]});
    tleaf_[t] = -1;
    --triangles_;
    free_triangles_.push_back(t);
  }

  // ---- undo ------------------------------------------------------------------
  /// Start recording; rollback() returns to this point exactly (ids, free
  /// lists, reference counts), commit() forgets the record.
  void begin() {
    log_.clear();
    removed_vertices_.clear();
  }
  void commit() { log_.clear(); }
  void rollback() {
    for (auto it = log_.rbegin(); it != log_.rend(); ++it) {
      switch (it->what) {
        case Undo::vertex_appended:
          unkey(it->id);
          vgrid_.pop_back();
          vrational_.pop_back();
          vrefs_.pop_back();
          vorigin_.pop_back();
          rational_.erase(it->id);
          break;
        case Undo::vertex_from_free_list:
          unkey(it->id);
          vrefs_[it->id] = 0;
          rational_.erase(it->id);
          free_vertices_.push_back(it->id);
          break;
        case Undo::add_ref:
          if (--vrefs_[it->id] == 0) --vertices_;
          break;
        case Undo::release:
          if (vrefs_[it->id]++ == 0) {  // it had left the mesh: back in, slot off the free list
            ++vertices_;
            free_vertices_.pop_back();
            rekey(it->id);
          }
          break;
        case Undo::triangle_appended:
          tvert_.pop_back();
          tleaf_.pop_back();
          tcase_.pop_back();
          --triangles_;
          break;
        case Undo::triangle_from_free_list:
          tleaf_[it->id] = -1;
          --triangles_;
          free_triangles_.push_back(it->id);
          break;
        case Undo::triangle_removed:
          tleaf_[it->id] = std::int32_t(it->arg);
          tcase_[it->id] = it->arg2;
          ++triangles_;
          free_triangles_.pop_back();
          break;
      }
    }
    log_.clear();
    removed_vertices_.clear();
  }
  /// Vertices created since begin() (in order) and those that left the mesh.
  std::vector<std::uint32_t> added_vertices() const {
    std::vector<std::uint32_t> out;
    for (const auto& u : log_)
      if (u.what == Undo::vertex_appended || u.what == Undo::vertex_from_free_list) out.push_back(u.id);
    return out;
  }
  const std::vector<std::uint32_t>& removed_vertices() const { return removed_vertices_; }

  /// Bytes held (capacity), for the benchmark.
  std::size_t bytes() const {
    return vgrid_.capacity() * sizeof(Grid_point) + vrational_.capacity() + vrefs_.capacity() * 4 +
           vorigin_.capacity() * sizeof(Vertex_origin) + tvert_.capacity() * 12 + tleaf_.capacity() * 4 +
           tcase_.capacity() * 2 + by_grid_.bytes();
  }

 private:
  struct Undo {
    enum What : std::uint8_t {
      vertex_appended,
      vertex_from_free_list,
      add_ref,
      release,
      triangle_appended,
      triangle_from_free_list,
      triangle_removed
    } what;
    std::uint32_t id;
    std::uint32_t arg;
    std::uint16_t arg2 = 0;
  };

  /// floor(r) for a grid-unit coordinate (below 2^62 in magnitude: fits int64).
  static std::int64_t floor_of(const Rational& r) {
    mpz_t q;
    mpz_init(q);
    mpz_fdiv_q(q, r.get_num_mpz_t(), r.get_den_mpz_t());
    const std::int64_t f = mpz_get_si(q);
    mpz_clear(q);
    return f;
  }

  std::uint32_t new_slot(Grid_point g, std::uint8_t rational, Vertex_origin origin) {
    std::uint32_t v;
    if (!free_vertices_.empty()) {
      v = free_vertices_.back();
      free_vertices_.pop_back();
      vgrid_[v] = g;
      vrational_[v] = rational;
      vrefs_[v] = 0;
      vorigin_[v] = origin;
      log_.push_back({Undo::vertex_from_free_list, v, 0});
    } else {
      v = std::uint32_t(vgrid_.size());
      vgrid_.push_back(g);
      vrational_.push_back(rational);
      vrefs_.push_back(0);
      vorigin_.push_back(origin);
      log_.push_back({Undo::vertex_appended, v, 0});
    }
    return v;
  }
  void add_ref(std::uint32_t v) {
    if (vrefs_[v]++ == 0) ++vertices_;
    log_.push_back({Undo::add_ref, v, 0});
  }
  void refine_origin(std::uint32_t v, Vertex_origin::Kind kind) {
    if (kind < vorigin_[v].kind) vorigin_[v].kind = kind;  // the most specific origin wins (not undone: a label)
  }
  void unkey(std::uint32_t v) {
    if (vrational_[v]) by_rational_.erase(rational_.at(v));
    else by_grid_.erase(vgrid_[v]);
  }
  void rekey(std::uint32_t v) {
    if (vrational_[v]) by_rational_[rational_.at(v)] = v;
    else by_grid_.assign(vgrid_[v], v);
  }

  std::vector<Grid_point> vgrid_;
  std::vector<std::uint8_t> vrational_;
  std::vector<std::uint32_t> vrefs_;
  std::vector<Vertex_origin> vorigin_;
  std::unordered_map<std::uint32_t, Rational_point> rational_;
  Grid_point_index by_grid_;
  std::map<Rational_point, std::uint32_t, Point_less> by_rational_;
  std::vector<std::uint32_t> free_vertices_;
  std::size_t vertices_ = 0;

  std::vector<std::array<std::uint32_t, 3>> tvert_;
  std::vector<std::int32_t> tleaf_;
  std::vector<std::uint16_t> tcase_;
  std::vector<std::uint32_t> free_triangles_;
  std::size_t triangles_ = 0;

  std::vector<Undo> log_;
  std::vector<std::uint32_t> removed_vertices_;
};

}  // namespace internal
}  // namespace nonobtuse

#endif
