// Adaptive_quadtree_mesh_2: a non-obtuse mesh that stays live (paper section
// 6). Built like Quadtree_mesher_2 from a Polygonal_domain_2, it keeps the
// quadtree and the exact mesh, and then refines and coarsens any region:
//
//   Adaptive_quadtree_mesh_2<> m(domain);
//   Mesh_changes c = m.refine(Cell_selection::disk(x, y, r), m.base_level_plus(2));
//   for (auto t : c.triangles_added) ...   // carry solver data to the new triangles
//   m.coarsen(Cell_selection::all());     // back towards the base level
//
// Each operation is a transaction: the quadtree's splits and merges
// (Quadtree_2::refine_leaves / coarsen_nodes, with the balance ripple and its
// undeepening counterpart), then the re-triangulation of exactly the leaves
// that changed: the new leaves, and the neighbours whose side points changed.
// Every re-triangulated leaf is checked exactly (its case's check, or the
// interior pattern proved once), and the changed region is checked for
// conformity with its neighbours (internal/adapt/local_conformity.h). If
// anything fails (depth limit, a failing construction), tree and mesh are
// restored exactly and the error names the leaf and the limit.
//
// Ids (internal/adapt/mesh_store.h): triangles and vertices live in slots; a
// removed one's slot is reused by a later addition. A change set lists the
// triangles and vertices removed (ids in the mesh before) and added (ids in
// the mesh after), with each triangle's leaf, so a solver can move its data.
// A vertex that stays in the mesh keeps its id.
#ifndef NONOBTUSE_ADAPTIVE_QUADTREE_MESH_2_H
#define NONOBTUSE_ADAPTIVE_QUADTREE_MESH_2_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/adapt/cell_selection.h>
#include <nonobtuse/internal/adapt/local_conformity.h>
#include <nonobtuse/internal/adapt/mesh_store.h>
#include <nonobtuse/internal/mesh/vertex_origin_in_leaf.h>
#include <nonobtuse/internal/cases/leaf_dispatch.h>
#include <nonobtuse/internal/mesh/check_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_set>
#include <vector>

namespace nonobtuse {

/// What one adaptation changed. Removed ids refer to the mesh before the
/// operation, added ids to the mesh after it; a triangle id can be in both
/// lists when its slot was reused. Vertices that stay keep their ids.
struct Mesh_changes {
  std::vector<std::uint32_t> triangles_removed, triangles_added;
  std::vector<std::int32_t> leaf_of_removed, leaf_of_added;  ///< quadtree node of each (ids at that time)
  std::vector<std::uint32_t> vertices_removed, vertices_added;
  std::size_t leaves_refined = 0;         ///< splits, the balance ripple's included
  std::size_t leaves_coarsened = 0;       ///< merges of four leaves into their parent
  std::size_t balance_splits = 0;         ///< of leaves_refined, those the balance condition forced
  std::size_t leaves_retriangulated = 0;  ///< new leaves and neighbours whose side points changed
  double microseconds = 0;                ///< the whole operation, checks included
  bool empty() const { return triangles_removed.empty() && triangles_added.empty(); }
};

/// The change of `first` followed by `then`, as one change set (removed ids
/// against the mesh before `first`, added ids against the mesh after
/// `then`): what a CGAL triangulation or a solver that skipped the
/// intermediate mesh needs. A triangle or vertex added by `first` and removed
/// by `then` is in neither list.
inline Mesh_changes combine(const Mesh_changes& first, const Mesh_changes& then) {
  Mesh_changes c;
  auto merge = [](const std::vector<std::uint32_t>& removed1, const std::vector<std::int32_t>* leaf1,
                  const std::vector<std::uint32_t>& added1, const std::vector<std::int32_t>* added_leaf1,
                  const std::vector<std::uint32_t>& removed2, const std::vector<std::int32_t>* leaf2,
                  const std::vector<std::uint32_t>& added2, const std::vector<std::int32_t>* added_leaf2,
                  std::vector<std::uint32_t>& removed, std::vector<std::int32_t>* leaf,
                  std::vector<std::uint32_t>& added, std::vector<std::int32_t>* added_leaf) {
    const std::unordered_set<std::uint32_t> a1(added1.begin(), added1.end()), r2(removed2.begin(), removed2.end());
    for (std::size_t k = 0; k < removed1.size(); ++k) {
      removed.push_back(removed1[k]);
      if (leaf) leaf->push_back((*leaf1)[k]);
    }
    for (std::size_t k = 0; k < removed2.size(); ++k)
      if (!a1.count(removed2[k])) {
        removed.push_back(removed2[k]);
        if (leaf) leaf->push_back((*leaf2)[k]);
      }
    for (std::size_t k = 0; k < added1.size(); ++k)
      if (!r2.count(added1[k])) {
        added.push_back(added1[k]);
        if (added_leaf) added_leaf->push_back((*added_leaf1)[k]);
      }
    for (std::size_t k = 0; k < added2.size(); ++k) {
      added.push_back(added2[k]);
      if (added_leaf) added_leaf->push_back((*added_leaf2)[k]);
    }
  };
  merge(first.triangles_removed, &first.leaf_of_removed, first.triangles_added, &first.leaf_of_added,
        then.triangles_removed, &then.leaf_of_removed, then.triangles_added, &then.leaf_of_added, c.triangles_removed,
        &c.leaf_of_removed, c.triangles_added, &c.leaf_of_added);
  merge(first.vertices_removed, nullptr, first.vertices_added, nullptr, then.vertices_removed, nullptr,
        then.vertices_added, nullptr, c.vertices_removed, nullptr, c.vertices_added, nullptr);
  c.leaves_refined = first.leaves_refined + then.leaves_refined;
  c.leaves_coarsened = first.leaves_coarsened + then.leaves_coarsened;
  c.balance_splits = first.balance_splits + then.balance_splits;
  c.leaves_retriangulated = first.leaves_retriangulated + then.leaves_retriangulated;
  c.microseconds = first.microseconds + then.microseconds;
  return c;
}

/// Where an exact point lies in the mesh.
struct Mesh_location {
  enum Kind { outside, in_face, on_edge, on_vertex } kind = outside;
  std::int32_t leaf = -1;                               ///< the leaf holding it (half-open cells), -1 outside the root
  std::uint32_t triangle = internal::Mesh_store::none;  ///< a triangle containing it (closed)
  int index = -1;  ///< on_vertex: the vertex (0..2); on_edge: the edge opposite vertex `index`
};

template <class Traits = CGAL::Epeck>
class Adaptive_quadtree_mesh_2 {
 public:
  using Geom_traits = Traits;
  static constexpr std::uint32_t no_id = internal::Mesh_store::none;

  /// Builds the base level (sections 3-5) and its mesh. The domain must outlive the mesh.
  /// `limits` bounds the quadtree's leaves for the base level and for every
  /// later refinement: one that would pass it throws Leaf_limit_error and,
  /// like any failing operation, changes nothing.
  explicit Adaptive_quadtree_mesh_2(const Polygonal_domain_2<Traits>& domain, int max_fallbacks = 8,
                                    const Resource_limits& limits = {})
      : frame_(domain.frame()), rings_(domain.rational_rings()), qt_(domain, limits.for_adaptive_mesh()) {
    internal::assert_exact_kernel<Traits>();
    for (const Grid_ring& r : qt_.domain().rings) input_vertices_.insert(r.points.begin(), r.points.end());
    for (int attempt = 0;; ++attempt) {
      try {
        store_ = internal::Mesh_store();
        leaf_.clear();
        std::vector<std::int32_t> all;
        for (std::int32_t n : qt_.leaves())
          if (qt_.node(n).in_domain()) all.push_back(n);
        // In batches of leaves, each applied as its own transaction, in leaf
        // order (so with the ids one would give): the staged triangulations
        // and the undo log never hold a second copy of the whole mesh.
        std::vector<Staged>& staged = scratch_.staged;
        staged.resize(std::min(all.size(), base_batch_leaves));
        for (std::size_t b = 0; b < all.size(); b += base_batch_leaves) {
          const std::size_t e = std::min(all.size(), b + base_batch_leaves);
          for (std::size_t k = b; k < e; ++k) stage(all[k], staged[k - b]);
          Mesh_changes ignored;
          apply(staged, e - b, {}, ignored, /*check_conformity=*/false);
        }
        break;
      } catch (const Leaf_failure& f) {
        // Safety net, as Quadtree_mesher_2's: deepen the failing leaf (0 times on every test domain).
        if (attempt >= max_fallbacks)
          throw Error(std::string(f.what()) + " (after " + std::to_string(attempt) + " fallback deepenings)");
        qt_.refine_leaf(f.leaf);
        ++fallbacks_;
      }
    }
  }

  // ---- the mesh --------------------------------------------------------------
  const Quadtree_2& quadtree() const { return qt_; }
  /// The leaf limit of later refinements (Quadtree_2::set_limits); the current tree may be above a lower one.
  void set_limits(const Resource_limits& limits) { qt_.set_limits(limits.for_adaptive_mesh()); }
  const Grid_frame& frame() const { return frame_; }
  const std::vector<std::vector<Rational_point>>& rings() const { return rings_; }
  std::size_t number_of_triangles() const { return store_.number_of_triangles(); }
  std::size_t number_of_vertices() const { return store_.number_of_vertices(); }
  /// Slots: ids are below these; is_triangle / is_vertex say which are in use.
  std::size_t triangle_slots() const { return store_.triangle_slots(); }
  std::size_t vertex_slots() const { return store_.vertex_slots(); }
  bool is_triangle(std::uint32_t t) const { return store_.is_triangle(t); }
  bool is_vertex(std::uint32_t v) const { return store_.is_vertex(v); }
  /// Counter-clockwise vertex ids.
  const std::array<std::uint32_t, 3>& triangle(std::uint32_t t) const { return store_.triangle(t); }
  std::int32_t triangle_leaf(std::uint32_t t) const { return store_.triangle_leaf(t); }
  const std::string& triangle_case(std::uint32_t t) const { return case_names_[store_.triangle_case(t)]; }
  /// Exact world coordinates.
  Rational_point point(std::uint32_t v) const {
    if (!store_.vertex_is_rational(v)) return frame_.world(store_.vertex_grid(v));
    const Rational_point g = store_.vertex_point(v);
    return {frame_.world_x(g.x), frame_.world_y(g.y)};
  }
  /// Exact grid-unit coordinates (the quadtree's integer frame).
  Rational_point grid_point(std::uint32_t v) const { return store_.vertex_point(v); }
  const Vertex_origin& vertex_origin(std::uint32_t v) const { return store_.vertex_origin(v); }
  /// The triangles of an in-domain leaf.
  const std::vector<std::uint32_t>& triangles_of_leaf(std::int32_t n) const {
    static const std::vector<std::uint32_t> nothing;
    return std::size_t(n) < leaf_.size() ? leaf_[std::size_t(n)].triangles : nothing;
  }
  std::size_t fallbacks() const { return fallbacks_; }
  std::size_t bytes() const {
    std::size_t b = store_.bytes() + leaf_.capacity() * sizeof(Leaf_record) + qt_.number_of_nodes() * sizeof(Quad_node);
    for (const Leaf_record& r : leaf_) b += r.triangles.capacity() * 4;
    return b;
  }

  /// The mesh as a compact Exact_mesh_2 (vertices and triangles renumbered
  /// in slot order). `triangle_ids` / `vertex_ids`, when given, receive the
  /// id of each compact triangle / vertex.
  Exact_mesh_2 exact_mesh(std::vector<std::uint32_t>* triangle_ids = nullptr,
                          std::vector<std::uint32_t>* vertex_ids = nullptr) const {
    Exact_mesh_2 m;
    m.vertices = Mesh_vertices(frame_.x0(), frame_.y0(), frame_.side_exponent() - grid_bits);  // grid vertices as integers
    m.case_names = case_names_;
    std::vector<std::uint32_t> compact(store_.vertex_slots(), no_id);
    for (std::uint32_t v = 0; v < store_.vertex_slots(); ++v) {
      if (!store_.is_vertex(v)) continue;
      compact[v] = std::uint32_t(m.vertices.size());
      if (store_.vertex_is_rational(v)) m.vertices.push_back(point(v));
      else m.vertices.push_grid(store_.vertex_grid(v));
      m.vertex_origin.push_back(store_.vertex_origin(v));
      if (vertex_ids) vertex_ids->push_back(v);
    }
    for (std::uint32_t t = 0; t < store_.triangle_slots(); ++t) {
      if (!store_.is_triangle(t)) continue;
      const auto& f = store_.triangle(t);
      m.triangles.push_back({compact[f[0]], compact[f[1]], compact[f[2]]});
      m.triangle_case.push_back(store_.triangle_case(t));
      m.triangle_level.push_back(std::uint8_t(qt_.node(store_.triangle_leaf(t)).cell().level));
      if (triangle_ids) triangle_ids->push_back(t);
    }
    return m;
  }

  /// The whole-mesh exact check (internal/mesh/check_mesh.h).
  Mesh_check_result check() const { return check_mesh(exact_mesh(), rings_); }

  // ---- levels ----------------------------------------------------------------
  /// The level leaf n had at the base level: its own for a base leaf, its
  /// nearest base ancestor's for a leaf made by adaptation.
  int base_level(std::int32_t n) const {
    while (qt_.node(n).adapted) n = qt_.node(n).parent;
    return qt_.node(n).cell().level;
  }

  // ---- refine ----------------------------------------------------------------
  /// One leaf, one level deeper (and the balance ripple).
  Mesh_changes refine_leaf(std::int32_t n) { return refine_leaves({n}); }

  /// Many marks in one batch pass: every listed in-domain leaf split once.
  Mesh_changes refine_leaves(const std::vector<std::int32_t>& leaves) {
    return adapt([&](Mesh_changes&) { qt_.refine_leaves(leaves); });
  }

  /// Every in-domain leaf that `sel` selects is refined until it is at
  /// `level` or deeper. Throws Depth_limit_error (and changes nothing) if
  /// that needs a leaf below the depth limit.
  Mesh_changes refine(const Cell_selection& sel, int level) {
    return refine_until(sel, [level](std::int32_t, const Quad_node& q) { return q.cell().level < level; });
  }

  /// Every selected in-domain leaf refined to `levels` below its base level.
  Mesh_changes refine_below_base(const Cell_selection& sel, int levels) {
    return refine_until(
        sel, [this, levels](std::int32_t n, const Quad_node& q) { return q.cell().level < base_level(n) + levels; });
  }

  /// Sizing field: refine until every in-domain leaf's side is at most
  /// h(centre) (world units, centre exact). `h` returns anything a Rational
  /// is built from (double, int, Rational); the comparison is exact.
  template <class H>
  Mesh_changes refine_to_size(H h) {
    return refine_until(Cell_selection::all(), [this, &h](std::int32_t, const Quad_node& q) {
      const Grid_point c = q.cell().center();
      const Rational side = frame_.side() / Rational(std::int64_t(1) << std::min(q.cell().level, 62));
      return side > Rational(h(frame_.world(c)));
    });
  }

  // ---- coarsen ---------------------------------------------------------------
  /// Section 6.2: merges every group of four sibling leaves that `sel`
  /// selects, that were made after the base level, when the balance
  /// condition allows; repeated until nothing more merges, with the
  /// undeepening ripple through neighbours split only for balance.
  Mesh_changes coarsen(const Cell_selection& sel) {
    return adapt([&](Mesh_changes&) {
      for (;;) {
        std::vector<std::int32_t> parents;
        collect_mergeable(sel, parents);
        if (parents.empty() || qt_.coarsen_nodes(parents) == 0) break;
      }
    });
  }

  /// Marks: the parent of each listed leaf is merged if it can be (one pass).
  Mesh_changes coarsen_leaves(const std::vector<std::int32_t>& leaves) {
    return adapt([&](Mesh_changes&) {
      std::vector<std::int32_t> parents;
      for (std::int32_t n : leaves)
        if (n > 0 && std::size_t(n) < qt_.number_of_nodes() && !qt_.node(n).freed)
          parents.push_back(qt_.node(n).parent);
      std::sort(parents.begin(), parents.end());
      parents.erase(std::unique(parents.begin(), parents.end()), parents.end());
      qt_.coarsen_nodes(parents);
    });
  }

  // ---- locate ----------------------------------------------------------------
  /// The leaf (half-open cells, by descent) and a triangle whose closed face
  /// holds p (world coordinates), decided exactly; `outside` if p is not in
  /// the closed domain.
  Mesh_location locate(const Rational_point& p) const {
    Mesh_location loc;
    const Rational gx = frame_.relative_x(p.x) * internal::power_of_two(grid_bits);
    const Rational gy = frame_.relative_y(p.y) * internal::power_of_two(grid_bits);
    const Rational top = internal::power_of_two(grid_bits);
    if (gx < 0 || gy < 0 || gx > top || gy > top) return loc;
    const Rational_point g{gx, gy};
    // The half-open leaf, then every leaf whose closed cell holds p (a point
    // on a leaf's border may be covered only by the leaf across).
    std::int32_t n = Quadtree_2::root();
    while (!qt_.node(n).is_leaf()) {
      const Grid_point c = qt_.node(n).cell().center();
      n = qt_.node(n).first_child + (gx >= Rational(c.x) ? 1 : 0) + (gy >= Rational(c.y) ? 2 : 0);
    }
    loc.leaf = n;
    if (find_in_leaf(n, g, loc)) return loc;
    std::vector<std::int32_t> stack{Quadtree_2::root()};
    while (!stack.empty()) {
      const std::int32_t a = stack.back();
      stack.pop_back();
      const Cell& c = qt_.node(a).cell();
      if (gx < Rational(c.xmin()) || gx > Rational(c.xmax()) || gy < Rational(c.ymin()) || gy > Rational(c.ymax()))
        continue;
      if (qt_.node(a).is_leaf()) {
        if (a != n && find_in_leaf(a, g, loc)) return loc;
        continue;
      }
      for (int i = 0; i < 4; ++i) stack.push_back(qt_.node(a).first_child + i);
    }
    loc.kind = Mesh_location::outside;
    loc.triangle = no_id;
    return loc;
  }

 private:
  struct Leaf_failure : Error {
    Leaf_failure(const std::string& w, std::int32_t n) : Error(w), leaf(n) {}
    std::int32_t leaf;
  };
  /// Leaves staged at once while the base mesh is built (a few MB of buffers).
  static constexpr std::size_t base_batch_leaves = 4096;
  struct Leaf_record {
    std::vector<std::uint32_t> triangles;
    /// The side points the triangulation was built against (midpoint_mask).
    std::uint8_t side_midpoints = 0;
  };
  /// A leaf's new triangulation, computed and checked before the mesh changes.
  struct Staged {
    std::int32_t leaf = -1;
    std::uint16_t case_index = 0;
    std::vector<std::array<Grid_point, 3>> grid;  ///< interior leaves
    /// Boundary leaves: the cases' own exact output in grid units (fixed
    /// width where it fits), taken into the store without GMP.
    std::vector<internal::cases::Exact_triangle> exact;
    std::vector<Grid_point> side_points;  ///< buffer
    std::uint8_t side_midpoints = 0;
    std::vector<std::array<std::uint32_t, 3>> ids;
  };

  /// The side points of leaf n, all four sides in order, into `out`.
  void side_points_of(std::int32_t n, std::vector<Grid_point>& out) const {
    out.clear();
    for (int s = 0; s < 4; ++s) qt_.append_side_points(n, s, out, scratch_.across);
  }
  /// Side points of leaf n as a mask: bit s for the midpoint of side s. In
  /// a balanced tree a side's only possible side point is its midpoint (the
  /// cases refuse any other), so the mask names the side points exactly, in
  /// one byte a leaf where the list took a vector; any other point sets bit
  /// 7, and a leaf with bit 7 is always re-staged.
  std::uint8_t midpoint_mask(std::int32_t n, const std::vector<Grid_point>& points) const {
    const Cell& c = qt_.node(n).cell();
    const Grid_point m = c.center();
    const Grid_point mid[4] = {{m.x, c.ymin()}, {c.xmax(), m.y}, {m.x, c.ymax()}, {c.xmin(), m.y}};
    std::uint8_t mask = 0;
    for (Grid_point p : points) {
      int s = 0;
      while (s < 4 && p != mid[s]) ++s;
      mask |= std::uint8_t(s < 4 ? 1 << s : 0x80);
    }
    return mask;
  }

  std::uint16_t index_of_case(const std::string& name) {
    auto it = case_index_.find(name);
    if (it == case_index_.end()) {
      it = case_index_.emplace(name, std::uint16_t(case_names_.size())).first;
      case_names_.push_back(name);
    }
    return it->second;
  }

  /// Triangulates leaf n and checks it exactly (leaf_dispatch.h), without
  /// touching the mesh. `s` is reused: its buffers keep their capacity.
  void stage(std::int32_t n, Staged& s) {
    s.leaf = n;
    s.grid.clear();
    s.exact.clear();
    s.ids.clear();
    side_points_of(n, s.side_points);
    s.side_midpoints = midpoint_mask(n, s.side_points);
    try {
      if (qt_.node(n).cls == Quad_class::interior) {
        const auto& pat = internal::cases::triangulate_interior_leaf_on_grid(qt_, n, s.grid);
        s.case_index = index_of_case(pat.name);
      } else {
        auto lt = internal::cases::triangulate_leaf_in_case_numbers(qt_, n, /*verify=*/true);
        s.case_index = index_of_case(lt.case_name);
        s.exact = std::move(lt.triangles);
      }
    } catch (const Leaf_failure&) { throw; } catch (const Error& e) {
      throw Leaf_failure(e.what(), n);
    }
  }

  /// Replaces the triangles of the staged leaves and of the `cleared` nodes
  /// (which are no longer in-domain leaves) by the staged triangulations.
  /// The store's undo log makes it all-or-nothing.
  void apply(std::vector<Staged>& staged_pool, std::size_t count, const std::vector<std::int32_t>& cleared,
             Mesh_changes& ch, bool check_conformity) {
    store_.begin();
    const auto staged = [&]() { return Staged_range{staged_pool.data(), staged_pool.data() + count}; };
    // New vertices first, so that a vertex that stays keeps its id.
    for (Staged& s : staged()) {
      const Quad_node& q = qt_.node(s.leaf);
      for (const auto& t : s.grid) {
        std::array<std::uint32_t, 3> f{};
        for (std::size_t i = 0; i < 3; ++i)
          f[i] = store_.acquire(t[i], {internal::origin_in_leaf(qt_, input_vertices_, q, t[i]), s.case_index});
        s.ids.push_back(f);
      }
      for (const auto& t : s.exact) {
        std::array<std::uint32_t, 3> f{};
        for (std::size_t i = 0; i < 3; ++i) {
          const internal::Stored_point p = internal::stored_point(t.v[i]);
          f[i] = store_.acquire(p, {internal::origin_in_leaf(qt_, input_vertices_, q, p), s.case_index});
        }
        s.ids.push_back(f);
      }
    }
    if (check_conformity) {
      std::vector<internal::Staged_leaf>& view = scratch_.view;
      view.clear();
      for (const Staged& s : staged()) view.push_back({s.leaf, &s.ids});
      const std::string why = internal::check_local_conformity(
          qt_, store_, view,
          [this](std::int32_t n) -> const std::vector<std::uint32_t>& { return triangles_of_leaf(n); },
          scratch_.conformity);
      if (!why.empty()) {
        store_.rollback();
        throw Leaf_failure("adaptation: the changed region does not conform: " + why,
                           count == 0 ? 0 : staged_pool[0].leaf);
      }
    }
    auto clear_leaf = [&](std::int32_t n) {
      if (std::size_t(n) >= leaf_.size()) return;
      Leaf_record& r = leaf_[std::size_t(n)];
      for (std::uint32_t t : r.triangles) {
        const std::array<std::uint32_t, 3> f = store_.triangle(t);
        ch.triangles_removed.push_back(t);
        ch.leaf_of_removed.push_back(n);
        store_.remove_triangle(t);
        for (std::uint32_t v : f) store_.release(v);
      }
      r.triangles.clear();
      r.side_midpoints = 0;
    };
    for (std::int32_t n : cleared) clear_leaf(n);
    for (const Staged& s : staged()) clear_leaf(s.leaf);
    if (leaf_.size() < qt_.number_of_nodes()) leaf_.resize(qt_.number_of_nodes());
    for (Staged& s : staged()) {
      Leaf_record& r = leaf_[std::size_t(s.leaf)];
      for (const auto& f : s.ids) {
        const std::uint32_t t = store_.add_triangle(f, s.leaf, s.case_index);
        r.triangles.push_back(t);
        ch.triangles_added.push_back(t);
        ch.leaf_of_added.push_back(s.leaf);
      }
      r.side_midpoints = s.side_midpoints;
    }
    ch.vertices_added = store_.added_vertices();
    ch.vertices_removed = store_.removed_vertices();
    ch.leaves_retriangulated = count;
    store_.commit();
  }

  struct Staged_range {
    Staged *b, *e;
    Staged* begin() const { return b; }
    Staged* end() const { return e; }
  };

  /// One transaction: tree operations, then the mesh brought up to date.
  template <class Tree_ops>
  Mesh_changes adapt(Tree_ops ops) {
    const auto t0 = std::chrono::steady_clock::now();
    Mesh_changes ch;
    qt_.begin_adaptation();
    try {
      ops(ch);
      update_mesh(ch);
    } catch (...) {
      qt_.rollback_adaptation();
      if (leaf_.size() > qt_.number_of_nodes()) leaf_.resize(qt_.number_of_nodes());
      throw;
    }
    qt_.commit_adaptation();
    ch.microseconds = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    return ch;
  }

  template <class Needs_more>
  Mesh_changes refine_until(const Cell_selection& sel, Needs_more needs_more) {
    return adapt([&](Mesh_changes&) {
      for (;;) {
        std::vector<std::int32_t> marks;
        collect_leaves(sel, [&](std::int32_t n) {
          const Quad_node& q = qt_.node(n);
          if (q.in_domain() && needs_more(n, q)) marks.push_back(n);
        });
        if (marks.empty()) break;
        qt_.refine_leaves(marks);
      }
    });
  }

  /// Calls f on every leaf `sel` selects, visiting only subtrees it descends into.
  template <class F>
  void collect_leaves(const Cell_selection& sel, F f) const {
    std::vector<std::int32_t> stack{Quadtree_2::root()};
    while (!stack.empty()) {
      const std::int32_t a = stack.back();
      stack.pop_back();
      const Quad_node& q = qt_.node(a);
      if (!sel.descend(q.cell(), frame_)) continue;
      if (q.is_leaf()) {
        if (sel.select(q.cell(), frame_)) f(a);
        continue;
      }
      for (int i = 3; i >= 0; --i) stack.push_back(q.first_child + i);
    }
  }

  /// Parents whose four children are selected leaves made after the base level.
  void collect_mergeable(const Cell_selection& sel, std::vector<std::int32_t>& out) const {
    std::vector<std::int32_t> stack{Quadtree_2::root()};
    while (!stack.empty()) {
      const std::int32_t a = stack.back();
      stack.pop_back();
      const Quad_node& q = qt_.node(a);
      if (q.is_leaf() || !sel.descend(q.cell(), frame_)) continue;
      bool group = true;
      for (int i = 0; i < 4 && group; ++i) {
        const Quad_node& c = qt_.node(q.first_child + i);
        group = c.is_leaf() && c.adapted && sel.select(c.cell(), frame_);
      }
      if (group) out.push_back(a);
      else
        for (int i = 3; i >= 0; --i) stack.push_back(q.first_child + i);
    }
  }

  /// After the tree's journal: clear the leaves that went away, stage the
  /// new leaves and the neighbours whose side points changed, apply.
  void update_mesh(Mesh_changes& ch) {
    const auto& journal = qt_.adaptation_journal();
    Scratch& w = scratch_;
    w.cleared.clear();
    w.fresh.clear();
    w.touched.clear();
    for (const auto& st : journal) {
      w.touched.push_back(st.node);
      if (st.split) {
        ++ch.leaves_refined;
        ch.balance_splits += st.origin == Split_origin::balance;
        w.cleared.push_back(st.node);
        for (int i = 0; i < 4; ++i) w.fresh.push_back(st.block + i);
      } else {
        ++ch.leaves_coarsened;
        for (int i = 0; i < 4; ++i) w.cleared.push_back(st.block + i);
        w.fresh.push_back(st.node);
      }
    }
    auto live_leaf = [&](std::int32_t n) {
      const Quad_node& q = qt_.node(n);
      return !q.freed && q.is_leaf();
    };
    auto sort_unique = [](std::vector<std::int32_t>& v) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    };
    // Only nodes that are not in-domain leaves now lose their triangles here;
    // the staged leaves replace theirs in apply().
    w.gone.clear();
    for (std::int32_t n : w.cleared)
      if (!(live_leaf(n) && qt_.node(n).in_domain())) w.gone.push_back(n);
    sort_unique(w.gone);
    // The leaves to stage: the new in-domain leaves, and the in-domain
    // neighbours of every touched node whose side points are no longer the
    // ones their triangulation was built against. Sorted: deterministic ids.
    w.order.clear();
    for (std::int32_t n : w.fresh)
      if (live_leaf(n) && qt_.node(n).in_domain()) w.order.push_back(n);
    sort_unique(w.order);
    const std::size_t fresh_count = w.order.size();
    w.candidates.clear();
    for (std::int32_t x : w.touched) {
      if (qt_.node(x).freed) continue;
      for (int s = 0; s < 4; ++s) {
        qt_.leaves_across(x, s, w.across_touched);
        for (std::int32_t m : w.across_touched)
          if (qt_.node(m).in_domain() &&
              !std::binary_search(w.order.begin(), w.order.begin() + std::ptrdiff_t(fresh_count), m))
            w.candidates.push_back(m);
      }
    }
    sort_unique(w.candidates);
    for (std::int32_t m : w.candidates) {
      side_points_of(m, w.side_now);
      const std::uint8_t now = midpoint_mask(m, w.side_now);  // bit 7: not named by the mask, so re-staged
      if (std::size_t(m) >= leaf_.size() || (now & 0x80) || now != leaf_[std::size_t(m)].side_midpoints)
        w.order.push_back(m);
    }
    sort_unique(w.order);
    if (w.staged.size() < w.order.size()) w.staged.resize(w.order.size());
    for (std::size_t k = 0; k < w.order.size(); ++k) stage(w.order[k], w.staged[k]);
    apply(w.staged, w.order.size(), w.gone, ch, /*check_conformity=*/true);
  }

  bool find_in_leaf(std::int32_t n, const Rational_point& g, Mesh_location& loc) const {
    for (std::uint32_t t : triangles_of_leaf(n)) {
      const auto& f = store_.triangle(t);
      const Rational_point a = store_.vertex_point(f[0]), b = store_.vertex_point(f[1]), c = store_.vertex_point(f[2]);
      const int o[3] = {internal::orientation(b, c, g), internal::orientation(c, a, g), internal::orientation(a, b, g)};
      if (o[0] < 0 || o[1] < 0 || o[2] < 0) continue;
      loc.leaf = n;
      loc.triangle = t;
      const int zeros = (o[0] == 0) + (o[1] == 0) + (o[2] == 0);
      if (zeros == 0) {
        loc.kind = Mesh_location::in_face;
      } else if (zeros == 1) {
        loc.kind = Mesh_location::on_edge;
        loc.index = o[0] == 0 ? 0 : (o[1] == 0 ? 1 : 2);
      } else {
        loc.kind = Mesh_location::on_vertex;  // on two edge lines: the vertex they share
        loc.index = o[0] != 0 ? 0 : (o[1] != 0 ? 1 : 2);
      }
      return true;
    }
    return false;
  }

  Grid_frame frame_;
  std::vector<std::vector<Rational_point>> rings_;
  Quadtree_2 qt_;
  internal::Grid_point_set input_vertices_;
  internal::Mesh_store store_;
  std::vector<Leaf_record> leaf_;
  std::vector<std::string> case_names_;
  std::map<std::string, std::uint16_t> case_index_;
  std::size_t fallbacks_ = 0;
  /// Buffers one adaptation reuses from the last (their capacity stays):
  /// with them an operation allocates almost nothing but what its new
  /// triangles need. Mutable: side_points_of is const and uses `across`.
  struct Scratch {
    std::vector<std::int32_t> cleared, fresh, touched, gone, order, candidates, across, across_touched;
    std::vector<Grid_point> side_now;
    std::vector<Staged> staged;
    std::vector<internal::Staged_leaf> view;
    internal::Conformity_scratch conformity;
  };
  mutable Scratch scratch_;
};

template <class K>
Adaptive_quadtree_mesh_2(const Polygonal_domain_2<K>&, int = 8) -> Adaptive_quadtree_mesh_2<K>;

}  // namespace nonobtuse

#endif
