// The per-chunk buffer of the mesher's parallel leaf loop and the integer
// vertex index that shares vertices between leaves and between chunks.
//
// A chunk is a run of consecutive leaves (depth-first order). Its triangles
// name chunk-local vertices, numbered in order of first use; each local
// vertex keeps its key (a grid point, or for the others the exact rational
// in grid units, in the mesh's fixed-width form when it fits) and its
// origin. The mesh keeps
// them in the same grid units (Mesh_vertices): no world coordinate is built
// here. Merging the
// chunks in order and numbering a vertex when it is first met reproduces
// exactly the numbering of one sequential loop over the leaves: a vertex new
// to the mesh is met first in the lowest chunk using it, and within a chunk
// in local order. Which vertices another chunk can share, and until which
// chunk, follows from the leaves' order (chunk_sharing.h): the merge looks
// up only those, and its index holds only the ones a later chunk can meet.
#ifndef NONOBTUSE_INTERNAL_MESH_LEAF_CHUNK_H
#define NONOBTUSE_INTERNAL_MESH_LEAF_CHUNK_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/input/grid_frame.h>
#include <nonobtuse/internal/geometry/check_tiling.h>
#include <nonobtuse/internal/mesh/chunk_sharing.h>
#include <nonobtuse/internal/mesh/grid_point_index.h>
#include <nonobtuse/internal/geometry/small_point.h>

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {

/// What one chunk of leaves produced (see the top of this file).
struct Leaf_chunk {
  static constexpr std::uint32_t grid_key = std::numeric_limits<std::uint32_t>::max();
  /// Vertex::rational with this bit: an index into fixed_keys.
  static constexpr std::uint32_t fixed_bit = 0x80000000u;
  using Fixed_point = Mesh_vertices::Fixed_width_point;
  struct Vertex {
    Grid_point g;                      ///< the key when rational == grid_key
    std::uint32_t rational = grid_key; ///< else index into rational_keys, or fixed_bit | index into fixed_keys
    Vertex_origin origin;              ///< case_index is chunk-local
  };
  std::vector<Vertex> vertices;
  /// The rational vertices in grid units, not integral, in the mesh's
  /// fixed-width form (n / d in lowest terms, |n| < 2^126, d < 2^64): no GMP.
  std::vector<Fixed_point> fixed_keys;
  /// Those too large for it (index Vertex::rational).
  /// A deque: growing it copies no rational (mpq_class's move is not noexcept).
  std::deque<Rational_point> rational_keys;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint16_t> triangle_case;   ///< chunk-local case index
  std::vector<std::uint8_t> triangle_level;
  std::vector<std::string> case_names;        ///< chunk-local, in order of first use
  std::vector<std::size_t> case_leaves;       ///< leaves per local case
  /// Per vertex, its Vertex_sharing bits (mark_sharing); and for each vertex
  /// with shared_after, in order, the last chunk that can emit it.
  std::vector<std::uint8_t> sharing;
  std::vector<std::uint32_t> last_chunk;
  /// The vertices the merge's ordered step places (Chunk_merger): shared
  /// with other chunks, or not stored as a grid point; ascending.
  std::vector<std::uint32_t> special;
  std::vector<std::uint32_t> to_mesh;  ///< per vertex, its mesh id (Chunk_merger)
  // A leaf whose triangulation failed: the chunk stopped there.
  bool failed = false;
  std::int32_t failed_leaf = -1;
  std::string failure;
};

/// Fills a Leaf_chunk: local vertex sharing by exact identity, local case
/// names. Grid points (every corner, midpoint, centre and most constructed
/// points) are keyed by integers, the other points by their fixed-width form
/// (a hash of four integers; a leaf case's Small_point gives it without
/// GMP); only points too large for that go through an ordered map of rationals.
class Leaf_chunk_builder {
 public:
  Leaf_chunk_builder(Leaf_chunk& out, std::size_t expected_vertices) : c_(out), grid_(expected_vertices) {
    c_.vertices.reserve(expected_vertices);
  }

  /// The local index of point g, which the leaf being filled emits.
  /// origin_of(p) (p the point as a Grid_point, Fixed_point or Rational_point) is that
  /// leaf's Vertex_origin kind for it (origin_in_leaf); it is asked only when
  /// it can change what is kept. A point seen before with kind input_vertex
  /// or quad_corner keeps it: whether a point is an input vertex does not
  /// depend on the leaf, so every leaf said input_vertex for it already or
  /// none will, and the others say quad_corner or less specific. Most calls
  /// are corners shared by four leaves, and this skips their origin.
  template <class Origin>
  std::uint32_t vertex(Grid_point g, const Origin& origin_of, std::uint16_t ci) {
    const auto [v, fresh] = grid_.insert(g, std::uint32_t(c_.vertices.size()));
    if (fresh) c_.vertices.push_back({g, Leaf_chunk::grid_key, {origin_of(g), ci}});
    else if (can_refine(v)) refine(v, origin_of(g));
    return v;
  }
  /// A point in the leaf cases' number type: grid points without GMP, the
  /// others read into the fixed-width form without a GMP copy.
  template <class Origin>
  std::uint32_t vertex(const Small_point& g, const Origin& origin_of, std::uint16_t ci) {
    if (g.x.is_small() && g.y.is_small() && g.x.small_den() == 1 && g.y.small_den() == 1)
      return vertex(Grid_point{g.x.small_num(), g.y.small_num()}, origin_of, ci);
    Leaf_chunk::Fixed_point f;
    if (!fixed_of(g.x, f.nx, f.dx) || !fixed_of(g.y, f.ny, f.dy)) return vertex(to_rational_point(g), origin_of, ci);
    if (f.dx == 1 && f.dy == 1) return vertex(to_rational_point(g), origin_of, ci);  // a grid point held as GMP
    return fixed_vertex(f, [&] { return origin_of(f); }, ci);
  }
  /// A point given in the fixed-width form (Leaf_mapper::to_grid_fixed_width):
  /// kept as the Small_point overload keeps the same point.
  template <class Origin>
  std::uint32_t vertex(const Leaf_chunk::Fixed_point& f, const Origin& origin_of, std::uint16_t ci) {
    if (f.dx == 1 && f.dy == 1) return vertex(Grid_point{std::int64_t(f.nx), std::int64_t(f.ny)}, origin_of, ci);
    return fixed_vertex(f, [&] { return origin_of(f); }, ci);
  }
  /// A grid point strictly inside the leaf being filled (an interior
  /// leaf's centre): no other leaf emits it, as the leaves' interiors are
  /// disjoint, so it is new and needs no entry in the index.
  std::uint32_t private_vertex(Grid_point g, Vertex_origin::Kind origin, std::uint16_t ci) {
    c_.vertices.push_back({g, Leaf_chunk::grid_key, {origin, ci}});
    return std::uint32_t(c_.vertices.size() - 1);
  }
  template <class Origin>
  std::uint32_t vertex(const Rational_point& g, const Origin& origin_of, std::uint16_t ci) {
    if (g.x.get_den() == 1 && g.y.get_den() == 1)  // grid points fit in int64 (62-bit grid)
      return vertex(Grid_point{g.x.get_num().get_si(), g.y.get_num().get_si()}, origin_of, ci);
    return rational_vertex(g, origin_of, ci);
  }
  /// Local index of a case name, counting one more leaf of it.
  std::uint16_t case_of_leaf(const std::string& name) {
    auto [it, fresh] = case_index_.try_emplace(name, std::uint16_t(c_.case_names.size()));
    if (fresh) {
      c_.case_names.push_back(name);
      c_.case_leaves.push_back(0);
    }
    ++c_.case_leaves[it->second];
    return it->second;
  }
  void triangle(const std::array<std::uint32_t, 3>& f, std::uint16_t ci, int level) {
    c_.triangles.push_back(f);
    c_.triangle_case.push_back(ci);
    c_.triangle_level.push_back(std::uint8_t(level));
  }

 private:
  /// r as n / d in the fixed-width form (canonical), if it fits.
  static bool fixed_of(const Small_rational& r, Int128& n, std::uint64_t& d) {
    if (!r.is_small()) return Mesh_vertices::to_fixed_width(r.big(), n, d);
    n = r.small_num(), d = std::uint64_t(r.small_den());
    return true;
  }
  /// A point that is not a grid point: by its fixed-width form when it has one.
  template <class Origin>
  std::uint32_t rational_vertex(const Rational_point& g, const Origin& origin_of, std::uint16_t ci) {
    Leaf_chunk::Fixed_point f;
    if (Mesh_vertices::to_fixed_width(g.x, f.nx, f.dx) && Mesh_vertices::to_fixed_width(g.y, f.ny, f.dy))
      return fixed_vertex(f, [&] { return origin_of(f); }, ci);
    const auto [it, fresh] = rational_.try_emplace(g, std::uint32_t(c_.vertices.size()));
    if (fresh) {
      c_.vertices.push_back({{}, std::uint32_t(c_.rational_keys.size()), {origin_of(g), ci}});
      c_.rational_keys.push_back(g);
    } else if (can_refine(it->second)) {
      refine(it->second, origin_of(g));
    }
    return it->second;
  }
  /// A point in the fixed-width form, not a grid point: open addressing
  /// over vertex ids, at most half full, compared by the four integers.
  template <class Origin>
  std::uint32_t fixed_vertex(const Leaf_chunk::Fixed_point& f, const Origin& origin, std::uint16_t ci) {
    if (2 * (c_.fixed_keys.size() + 1) > fixed_slots_.size()) grow_fixed();
    const std::size_t mask = fixed_slots_.size() - 1;
    for (std::size_t i = fixed_home(f) & mask;; i = (i + 1) & mask) {
      const std::uint32_t v = fixed_slots_[i];
      if (v == Leaf_chunk::grid_key) {
        const std::uint32_t id = std::uint32_t(c_.vertices.size());
        fixed_slots_[i] = id;
        c_.vertices.push_back({{}, Leaf_chunk::fixed_bit | std::uint32_t(c_.fixed_keys.size()), {origin(), ci}});
        c_.fixed_keys.push_back(f);
        return id;
      }
      const Leaf_chunk::Fixed_point& k = c_.fixed_keys[c_.vertices[v].rational & ~Leaf_chunk::fixed_bit];
      if (k.nx == f.nx && k.ny == f.ny && k.dx == f.dx && k.dy == f.dy) {
        if (can_refine(v)) refine(v, origin());
        return v;
      }
    }
  }
  static std::size_t fixed_home(const Leaf_chunk::Fixed_point& f) {
    auto mix = [](std::uint64_t z) {  // splitmix64's finaliser
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      return z ^ (z >> 31);
    };
    const auto ux = static_cast<unsigned __int128>(f.nx), uy = static_cast<unsigned __int128>(f.ny);
    return std::size_t(mix(std::uint64_t(ux) ^ mix(std::uint64_t(ux >> 64) ^ mix(std::uint64_t(uy) ^
                           mix(std::uint64_t(uy >> 64) ^ mix(f.dx ^ mix(f.dy)))))));
  }
  void grow_fixed() {
    std::vector<std::uint32_t> slots(std::max<std::size_t>(64, 2 * fixed_slots_.size()), Leaf_chunk::grid_key);
    const std::size_t mask = slots.size() - 1;
    for (std::uint32_t v : fixed_slots_) {
      if (v == Leaf_chunk::grid_key) continue;
      std::size_t i = fixed_home(c_.fixed_keys[c_.vertices[v].rational & ~Leaf_chunk::fixed_bit]) & mask;
      while (slots[i] != Leaf_chunk::grid_key) i = (i + 1) & mask;
      slots[i] = v;
    }
    fixed_slots_.swap(slots);
  }
  bool can_refine(std::uint32_t v) const { return c_.vertices[v].origin.kind > Vertex_origin::quad_corner; }
  void refine(std::uint32_t v, Vertex_origin::Kind kind) {
    Vertex_origin& o = c_.vertices[v].origin;
    if (kind < o.kind) o.kind = kind;  // the most specific origin wins
  }
  Leaf_chunk& c_;
  Grid_point_index grid_;
  std::vector<std::uint32_t> fixed_slots_;  ///< vertex ids of fixed_keys' points; grid_key: empty
  std::map<Rational_point, std::uint32_t, Point_less> rational_;
  std::map<std::string, std::uint16_t> case_index_;
};

/// Marks the vertices of chunk `index` with their sharing with other chunks
/// (chunk_sharing.h), on the thread that filled the chunk.
inline void mark_sharing(Leaf_chunk& c, std::size_t index, const Chunk_sharing& chunks) {
  c.sharing.resize(c.vertices.size());
  for (std::size_t i = 0; i < c.vertices.size(); ++i) {
    const Leaf_chunk::Vertex& v = c.vertices[i];
    std::uint32_t last = Chunk_sharing::never;
    std::uint8_t s = shared_before | shared_after;  // a GMP point (rare): looked up, kept to the end
    if (v.rational == Leaf_chunk::grid_key) s = chunks.of(unit_cells_around(v.g), index, last);
    else if (v.rational & Leaf_chunk::fixed_bit)
      s = chunks.of(unit_cells_around(c.fixed_keys[v.rational & ~Leaf_chunk::fixed_bit]), index, last);
    c.sharing[i] = s;
    if (s & shared_after) c.last_chunk.push_back(last);
    if (s != private_to_chunk || v.rational != Leaf_chunk::grid_key || !Mesh_vertices::stored_as_itself(v.g))
      c.special.push_back(std::uint32_t(i));
  }
  c.to_mesh.resize(c.vertices.size());
}

/// The mesh's vertices, hashed by their stored form (Mesh_vertices::
/// same_point): open addressing with linear probing over 4-byte vertex ids,
/// at most three quarters full. The keys are the mesh's own vertices, so the
/// index holds no copy of a point: 5-11 bytes a vertex, where a table of grid
/// keys and a map of rationals took 32 and 110. The merge erases a vertex
/// once no later chunk can meet it, so it holds the border between the
/// merged leaves and the others, not the mesh (it starts at 4096 slots).
class Mesh_vertex_index {
 public:
  Mesh_vertex_index(const Mesh_vertices& v, std::size_t expected) : v_(v) {
    std::size_t c = 64;
    while (3 * c < 4 * expected) c *= 2;
    slots_.assign(c, none);
  }
  /// The vertex equal to vertex `id` (the last one pushed) and false, or
  /// `id` and true when there is none (then nothing is added).
  std::pair<std::uint32_t, bool> find(std::uint32_t id) const {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = std::size_t(v_.stored_hash(id)) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == none) return {id, true};
      if (v_.same_point(slots_[i], id)) return {slots_[i], false};
    }
  }
  /// Removes vertex `id`, which is present. Backward shift, as in
  /// Grid_point_index: no tombstones, so probe runs stay short.
  void erase(std::uint32_t id) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = std::size_t(v_.stored_hash(id)) & mask;
    while (slots_[i] != id) i = (i + 1) & mask;
    --size_;
    for (std::size_t j = (i + 1) & mask; slots_[j] != none; j = (j + 1) & mask) {
      const std::size_t h = std::size_t(v_.stored_hash(slots_[j])) & mask;
      const bool stays = i <= j ? (i < h && h <= j) : (i < h || h <= j);
      if (stays) continue;
      slots_[i] = slots_[j];
      i = j;
    }
    slots_[i] = none;
  }
  /// The vertex equal to vertex `id` (the last one pushed), or `id` itself
  /// when it is new (then it is added). Returns it and whether it was new.
  std::pair<std::uint32_t, bool> insert(std::uint32_t id) {
    if (4 * (size_ + 1) > 3 * slots_.size()) grow();
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = std::size_t(v_.stored_hash(id)) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == none) {
        slots_[i] = id;
        ++size_;
        return {id, true};
      }
      if (v_.same_point(slots_[i], id)) return {slots_[i], false};
    }
  }

 private:
  static constexpr std::uint32_t none = 0xffffffffu;
  void grow() {
    std::vector<std::uint32_t> old(2 * slots_.size(), none);
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (std::uint32_t id : old) {
      if (id == none) continue;
      std::size_t i = std::size_t(v_.stored_hash(id)) & mask;
      while (slots_[i] != none) i = (i + 1) & mask;
      slots_[i] = id;
    }
  }
  const Mesh_vertices& v_;
  std::vector<std::uint32_t> slots_;
  std::size_t size_ = 0;
};

/// Merges chunks into one mesh (see the top of this file) in two steps a
/// chunk. resolve(), one chunk at a time in chunk order, does what depends
/// on the chunks before it: the ids of the vertices another chunk can share
/// (the index) and of the non-grid points (their stores number entries in
/// vertex order), the case names, and the room the chunk takes at the end
/// of every array. copy(), on any thread, beside other copies and the next
/// resolves, writes the rest: the chunk's private grid vertices (most of
/// its vertices) and all its triangles. It writes what one ordered loop
/// would: a private vertex is new to the mesh, so its id is the chunk's
/// first id plus the new vertices before it in local order, that is its
/// local index less the vertices before it that resolve found in earlier
/// chunks (those, and only those, have ids below the chunk's first id).
/// A copy writes through pointers taken by resolve, inside arrays that a
/// later resolve grows only within their capacity, or after every copy in
/// flight is done; and it writes no vertex that resolve reads or refines.
class Chunk_merger {
 public:
  /// Where resolve put a chunk: its first vertex id and the arrays at its place.
  struct Placement {
    std::uint32_t first_vertex = 0;
    Grid_point* slots = nullptr;
    Vertex_origin* origins = nullptr;
    std::array<std::uint32_t, 3>* triangles = nullptr;
    std::uint16_t* triangle_case = nullptr;
    std::uint8_t* triangle_level = nullptr;
    std::vector<std::uint16_t> case_map;  ///< chunk-local case index -> the mesh's
  };

  Chunk_merger(Exact_mesh_2& mesh, std::map<std::string, std::size_t>& case_leaves, std::size_t chunks)
      : mesh_(mesh), cases_(case_leaves), index_(mesh.vertices, 4096), drops_(chunks) {}

  /// The ordered step for chunk `index` (marked by mark_sharing), the next
  /// one in order; one call at a time. Then copy(c, placement) must follow.
  Placement resolve(Leaf_chunk& c, std::size_t index) {
    Placement p;
    p.case_map.resize(c.case_names.size());
    for (std::size_t i = 0; i < c.case_names.size(); ++i) {
      auto [it, fresh] = case_index_.try_emplace(c.case_names[i], std::uint16_t(mesh_.case_names.size()));
      if (fresh) mesh_.case_names.push_back(c.case_names[i]);
      p.case_map[i] = it->second;
      cases_[c.case_names[i]] += c.case_leaves[i];
    }
    const std::size_t base = mesh_.vertices.size(), local = c.vertices.size();
    const std::size_t first_triangle = mesh_.triangles.size(), triangles = c.triangles.size();
    // Growing an array moves it under the copies still writing into it.
    if (base + local > mesh_.vertices.capacity() || base + local > mesh_.vertex_origin.capacity() ||
        first_triangle + triangles > mesh_.triangles.capacity() ||
        first_triangle + triangles > mesh_.triangle_case.capacity() ||
        first_triangle + triangles > mesh_.triangle_level.capacity())
      while (copying_.load(std::memory_order_acquire) != 0) std::this_thread::yield();
    // Room for every local vertex; the ones found in earlier chunks give theirs back below.
    mesh_.vertices.resize(base + local);
    mesh_.vertex_origin.resize(base + local);
    std::size_t found = 0, after = 0;  // after: into c.last_chunk
    for (const std::uint32_t i : c.special) {
      const Leaf_chunk::Vertex& v = c.vertices[i];
      const std::uint32_t id = std::uint32_t(base + i - found);
      // Written first, then looked up: the index compares stored forms, and
      // a vertex already in the mesh is unset again.
      if (v.rational == Leaf_chunk::grid_key) mesh_.vertices.set_grid(id, v.g);
      else if (v.rational & Leaf_chunk::fixed_bit) mesh_.vertices.set_fixed_width(id, c.fixed_keys[v.rational & ~Leaf_chunk::fixed_bit]);
      else mesh_.vertices.set_grid_units(id, c.rational_keys[v.rational]);
      // A vertex no other chunk can emit (chunk_sharing.h) is new, and the
      // index neither looks it up nor keeps it; one a later chunk can emit
      // stays until that chunk is merged.
      const std::uint8_t s = c.sharing[i];
      std::pair<std::uint32_t, bool> r{id, true};
      if (s & shared_after) {
        r = index_.insert(id);
        const std::uint32_t last = c.last_chunk[after++];
        if (r.second && last != Chunk_sharing::never) drops_[last].push_back(id);
      } else if (s & shared_before) {
        r = index_.find(id);
      }
      if (r.second) {
        mesh_.vertex_origin[id] = {v.origin.kind, p.case_map[v.origin.case_index]};
      } else {
        mesh_.vertices.unset(id);
        ++found;
        if (v.origin.kind < mesh_.vertex_origin[r.first].kind) mesh_.vertex_origin[r.first].kind = v.origin.kind;
      }
      c.to_mesh[i] = r.first;
    }
    mesh_.vertices.resize(base + local - found);
    mesh_.vertex_origin.resize(base + local - found);
    mesh_.triangles.resize(first_triangle + triangles);
    mesh_.triangle_case.resize(first_triangle + triangles);
    mesh_.triangle_level.resize(first_triangle + triangles);
    for (std::uint32_t id : drops_[index]) index_.erase(id);
    std::vector<std::uint32_t>().swap(drops_[index]);
    p.first_vertex = std::uint32_t(base);
    p.slots = mesh_.vertices.grid_slots() + base;
    p.origins = mesh_.vertex_origin.data() + base;
    p.triangles = mesh_.triangles.data() + first_triangle;
    p.triangle_case = mesh_.triangle_case.data() + first_triangle;
    p.triangle_level = mesh_.triangle_level.data() + first_triangle;
    copying_.fetch_add(1, std::memory_order_relaxed);
    return p;
  }

  /// The rest of chunk c after resolve(c) gave p; any thread. Consumes the
  /// chunk (its buffers are released).
  void copy(Leaf_chunk& c, const Placement& p) {
    std::size_t found = 0, k = 0;  // k: into c.special
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
      if (k < c.special.size() && c.special[k] == i) {
        found += c.to_mesh[i] < p.first_vertex;
        ++k;
        continue;
      }
      const Leaf_chunk::Vertex& v = c.vertices[i];
      const std::size_t j = i - found;
      p.slots[j] = v.g;
      p.origins[j] = {v.origin.kind, p.case_map[v.origin.case_index]};
      c.to_mesh[i] = std::uint32_t(p.first_vertex + j);
    }
    for (std::size_t t = 0; t < c.triangles.size(); ++t) {
      const auto& f = c.triangles[t];
      p.triangles[t] = {c.to_mesh[f[0]], c.to_mesh[f[1]], c.to_mesh[f[2]]};
      p.triangle_case[t] = p.case_map[c.triangle_case[t]];
    }
    std::copy(c.triangle_level.begin(), c.triangle_level.end(), p.triangle_level);
    c = Leaf_chunk();
    copying_.fetch_sub(1, std::memory_order_release);
  }

 private:
  Exact_mesh_2& mesh_;
  std::map<std::string, std::size_t>& cases_;
  Mesh_vertex_index index_;
  /// Per chunk: the vertices to erase from the index once it is merged.
  std::vector<std::vector<std::uint32_t>> drops_;
  std::map<std::string, std::uint16_t> case_index_;
  std::atomic<std::size_t> copying_{0};  ///< resolved chunks not copied yet
};

}  // namespace internal
}  // namespace nonobtuse

#endif
