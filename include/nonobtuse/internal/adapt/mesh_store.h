// The live mesh's data layout (adaptivity, paper section 6): vertex and
// triangle slots with stable ids, shared vertices found by exact identity,
// and an undo log so that a change that fails its check leaves the store
// exactly as it was.
//
// Layout, chosen so that one operation costs what it touches:
// - Vertices: in the static mesh's forms (stored_point.h), read from the
//   leaf cases' fixed-width output without GMP: grid coordinates (int64
//   pairs) for the grid points that almost every vertex is; the rational
//   vertices (edge crossings, perpendicular feet, chord intersections) keep
//   their fixed-width form (48 bytes, in a pool) and, beyond it, GMP
//   rationals. Grid vertices are keyed in a flat open-addressing table of
//   the two int64 (grid_point_index.h); fixed-width ones in a second such
//   table by the floors of their coordinates (the unit grid cell holding
//   them), the rare ones sharing a cell chained from there: no allocation
//   per vertex, and the 48-byte form stays in the pool. GMP ones are keyed
//   by an ordered map of exact points. A rational vertex also keeps the floors of its
//   coordinates and which of them are integers, so that the exact "is it on
//   this grid line / in this cell" questions of the conformity check are
//   answered without rational arithmetic. A reference count (the triangles
//   using the vertex) decides when a vertex leaves the mesh.
// - Triangles: three vertex ids, the leaf (quadtree node id) that emitted it
//   and its case; slot `leaf < 0` is free.
// - Ids: a removed vertex's or triangle's slot goes on a free list and is
//   reused, most recently freed first, by a later addition. An id therefore
//   names one vertex or triangle from its addition to its removal; a change
//   set lists removals against the mesh before and additions against the mesh
//   after, so one id may be in both when its slot was reused.
// - Within one transaction every acquisition comes before the releases (as
//   Adaptive_quadtree_mesh_2::apply does them), so a slot freed in it is not
//   reused in it, and its data is still there when a rollback takes it back.
#ifndef NONOBTUSE_INTERNAL_ADAPT_MESH_STORE_H
#define NONOBTUSE_INTERNAL_ADAPT_MESH_STORE_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/adapt/stored_point.h>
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
  /// Beyond the fixed-width form (then vertex_fixed does not apply).
  bool vertex_is_gmp(std::uint32_t v) const { return (vrational_[v] & gmp_flag) != 0; }
  /// Exact grid-unit coordinates (valid only when !vertex_is_rational).
  Grid_point vertex_grid(std::uint32_t v) const { return vgrid_[v]; }
  /// The floors of the grid-unit coordinates of any vertex (exact).
  Grid_point vertex_floor(std::uint32_t v) const { return vgrid_[v]; }
  /// Is the x (y) coordinate an integer? Then it equals vertex_floor's.
  bool vertex_x_is_integer(std::uint32_t v) const { return (vrational_[v] & 2) == 0; }
  bool vertex_y_is_integer(std::uint32_t v) const { return (vrational_[v] & 4) == 0; }
  /// The fixed-width form of any vertex but a GMP one (a grid point over denominators 1).
  Fixed_width_point vertex_fixed(std::uint32_t v) const {
    return vrational_[v] ? fixed_[vexact_[v]] : fixed_width_point(vgrid_[v]);
  }
  /// Exact grid-unit coordinates of any vertex (GMP: for export and messages).
  Rational_point vertex_point(std::uint32_t v) const {
    if (vertex_is_gmp(v)) return gmp_.at(v);
    if (vrational_[v]) return rational_point(fixed_[vexact_[v]]);
    return {Rational(vgrid_[v].x), Rational(vgrid_[v].y)};
  }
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
  /// The vertex at point p (the store's form), created if new; one reference more.
  std::uint32_t acquire(const Stored_point& p, Vertex_origin origin) {
    if (p.kind == Stored_point::grid) return acquire(p.g, origin);
    const std::uint8_t flags = std::uint8_t(1 | (p.x_integer ? 0 : 2) | (p.y_integer ? 0 : 4) |
                                            (p.kind == Stored_point::gmp ? gmp_flag : 0));
    std::uint32_t v;
    if (p.kind == Stored_point::fixed) {
      v = by_cell_.find(p.g);
      while (v != none && !(fixed_[vexact_[v]] == p.f)) v = fixed_next_[vexact_[v]];
      if (v == none) {
        v = new_slot(p.g, flags, origin);
        give_fixed(v, p.f);
        key_fixed(v);
      } else {
        refine_origin(v, origin.kind);
      }
    } else {
      Rational_point r = p.rational();
      auto [it, fresh] = by_gmp_.try_emplace(r, none);
      if (fresh) {
        it->second = new_slot(p.g, flags, origin);
        gmp_[it->second] = std::move(r);
      } else {
        refine_origin(it->second, origin.kind);
      }
      v = it->second;
    }
    add_ref(v);
    return v;
  }
  /// One reference less; the vertex leaves the mesh (its slot freed) at zero.
  void release(std::uint32_t v) {
    log_.push_back({Undo::release, v, 0});
    if (--vrefs_[v] > 0) return;
    --vertices_;
    removed_vertices_.push_back(v);
    unkey(v);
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
          take_exact(it->id);
          vgrid_.pop_back();
          vrational_.pop_back();
          vrefs_.pop_back();
          vorigin_.pop_back();
          vexact_.pop_back();
          break;
        case Undo::vertex_from_free_list:
          unkey(it->id);
          take_exact(it->id);
          vrefs_[it->id] = 0;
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

  /// Bytes held (capacity), for the benchmark; GMP vertices (none on the shared domains) not counted.
  std::size_t bytes() const {
    return vgrid_.capacity() * sizeof(Grid_point) + vrational_.capacity() + vrefs_.capacity() * 4 +
           vorigin_.capacity() * sizeof(Vertex_origin) + vexact_.capacity() * 4 +
           fixed_.capacity() * sizeof(Fixed_width_point) + fixed_next_.capacity() * 4 + free_fixed_.capacity() * 4 +
           tvert_.capacity() * 12 + tleaf_.capacity() * 4 + tcase_.capacity() * 2 + by_grid_.bytes() +
           by_cell_.bytes();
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

  static constexpr std::uint8_t gmp_flag = 8;  // vrational_: 1 rational, 2 and 4 x and y not integers, 8 GMP

  std::uint32_t new_slot(Grid_point g, std::uint8_t rational, Vertex_origin origin) {
    std::uint32_t v;
    if (!free_vertices_.empty()) {
      v = free_vertices_.back();
      free_vertices_.pop_back();
      take_exact(v);  // what the slot's last vertex kept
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
      vexact_.push_back(none);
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
  /// Vertex v's fixed-width form, in a pool entry.
  void give_fixed(std::uint32_t v, const Fixed_width_point& f) {
    if (free_fixed_.empty()) {
      vexact_[v] = std::uint32_t(fixed_.size());
      fixed_.push_back(f);
      fixed_next_.push_back(none);
    } else {
      vexact_[v] = free_fixed_.back();
      free_fixed_.pop_back();
      fixed_[vexact_[v]] = f;
    }
  }
  /// Frees what slot v keeps beyond its grid point (pool entry, GMP point).
  void take_exact(std::uint32_t v) {
    if (vrational_[v] & gmp_flag) gmp_.erase(v);
    else if (vrational_[v] && vexact_[v] != none) free_fixed_.push_back(vexact_[v]);
    vexact_[v] = none;
  }
  /// Fixed-width vertex v at the head of its cell's chain.
  void key_fixed(std::uint32_t v) {
    fixed_next_[vexact_[v]] = by_cell_.find(vgrid_[v]);
    by_cell_.assign(vgrid_[v], v);
  }
  void unkey_fixed(std::uint32_t v) {
    const std::uint32_t head = by_cell_.find(vgrid_[v]), next = fixed_next_[vexact_[v]];
    if (head == v) {
      if (next == none) by_cell_.erase(vgrid_[v]);
      else by_cell_.assign(vgrid_[v], next);
      return;
    }
    std::uint32_t u = head;
    while (fixed_next_[vexact_[u]] != v) u = fixed_next_[vexact_[u]];
    fixed_next_[vexact_[u]] = next;
  }
  void unkey(std::uint32_t v) {
    if (vrational_[v] & gmp_flag) by_gmp_.erase(gmp_.at(v));
    else if (vrational_[v]) unkey_fixed(v);
    else by_grid_.erase(vgrid_[v]);
  }
  void rekey(std::uint32_t v) {
    if (vrational_[v] & gmp_flag) by_gmp_[gmp_.at(v)] = v;
    else if (vrational_[v]) key_fixed(v);
    else by_grid_.assign(vgrid_[v], v);
  }

  std::vector<Grid_point> vgrid_;
  std::vector<std::uint8_t> vrational_;
  std::vector<std::uint32_t> vrefs_;
  std::vector<Vertex_origin> vorigin_;
  std::vector<std::uint32_t> vexact_;     ///< a fixed-width vertex's entry in fixed_
  std::vector<Fixed_width_point> fixed_;  ///< pool; free entries in free_fixed_
  std::vector<std::uint32_t> fixed_next_; ///< per pool entry: the next vertex in its unit cell, or none
  std::vector<std::uint32_t> free_fixed_;
  std::unordered_map<std::uint32_t, Rational_point> gmp_;
  Grid_point_index by_grid_;
  Grid_point_index by_cell_;  ///< fixed-width vertices by their floors: the first of the cell's chain
  std::map<Rational_point, std::uint32_t, Point_less> by_gmp_;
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
