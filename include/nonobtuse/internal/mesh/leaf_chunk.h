// The per-chunk buffer of the mesher's parallel leaf loop and the integer
// vertex index that shares vertices between leaves and between chunks.
//
// A chunk is a run of consecutive leaves (depth-first order). Its triangles
// name chunk-local vertices, numbered in order of first use; each local
// vertex keeps its key (a grid point, or for the few genuinely rational
// points the exact rational in grid units) and its origin; only the
// rational ones also carry their exact world coordinates (computed in the
// chunk, so on all threads). Grid vertices go into the mesh as grid points
// (Mesh_vertices): their world coordinates are never built here. Merging the
// chunks in order and numbering a vertex when it is first met reproduces
// exactly the numbering of one sequential loop over the leaves: a vertex new
// to the mesh is met first in the lowest chunk using it, and within a chunk
// in local order.
#ifndef NONOBTUSE_INTERNAL_MESH_LEAF_CHUNK_H
#define NONOBTUSE_INTERNAL_MESH_LEAF_CHUNK_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/input/grid_frame.h>
#include <nonobtuse/internal/mesh/check_tiling.h>
#include <nonobtuse/internal/mesh/grid_point_index.h>

#include <gmpxx.h>

#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {

/// Exact world coordinates of grid values: x0 + g * 2^(side_exponent - grid_bits),
/// by a power-of-two shift of the rational (mpq_mul_2exp / mpq_div_2exp keep
/// it canonical) instead of a multiplication by a freshly built 2^k.
class World_coordinates {
 public:
  explicit World_coordinates(const Grid_frame& f) : x0_(f.x0()), y0_(f.y0()), shift_(f.side_exponent() - grid_bits) {}
  Rational_point operator()(Grid_point g) const { return {convert(Rational(g.x), x0_), convert(Rational(g.y), y0_)}; }
  Rational_point operator()(const Rational_point& g) const { return {convert(g.x, x0_), convert(g.y, y0_)}; }

 private:
  Rational convert(Rational v, const Rational& origin) const {
    if (shift_ >= 0) mpq_mul_2exp(v.get_mpq_t(), v.get_mpq_t(), mp_bitcnt_t(shift_));
    else mpq_div_2exp(v.get_mpq_t(), v.get_mpq_t(), mp_bitcnt_t(-shift_));
    v += origin;
    return v;
  }
  Rational x0_, y0_;
  long shift_;
};

/// What one chunk of leaves produced (see the top of this file).
struct Leaf_chunk {
  static constexpr std::uint32_t grid_key = std::numeric_limits<std::uint32_t>::max();
  struct Vertex {
    Grid_point g;                      ///< the key when rational == grid_key
    std::uint32_t rational = grid_key; ///< else index into rational_keys
    Vertex_origin origin;              ///< case_index is chunk-local
  };
  std::vector<Vertex> vertices;
  /// Exact world coordinates of the rational vertices (index Vertex::rational).
  /// A deque: growing it copies no rational (mpq_class's move is not noexcept).
  std::deque<Rational_point> rational_world;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint16_t> triangle_case;   ///< chunk-local case index
  std::vector<std::uint8_t> triangle_level;
  std::vector<std::string> case_names;        ///< chunk-local, in order of first use
  std::vector<std::size_t> case_leaves;       ///< leaves per local case
  // A leaf whose triangulation failed: the chunk stopped there.
  bool failed = false;
  std::int32_t failed_leaf = -1;
  std::string failure;
};

/// Fills a Leaf_chunk: local vertex sharing by exact identity, local case
/// names. Grid points (every corner, midpoint, centre and most constructed
/// points) are keyed by integers; only genuinely rational points go through
/// an ordered map of rationals.
class Leaf_chunk_builder {
 public:
  Leaf_chunk_builder(Leaf_chunk& out, const World_coordinates& world, std::size_t expected_vertices)
      : c_(out), world_(world), grid_(expected_vertices) {
    c_.vertices.reserve(expected_vertices);
  }

  std::uint32_t vertex(Grid_point g, Vertex_origin::Kind kind, std::uint16_t ci) {
    const auto [v, fresh] = grid_.insert(g, std::uint32_t(c_.vertices.size()));
    if (fresh) c_.vertices.push_back({g, Leaf_chunk::grid_key, {kind, ci}});
    else refine(v, kind);
    return v;
  }
  std::uint32_t vertex(const Rational_point& g, Vertex_origin::Kind kind, std::uint16_t ci) {
    if (g.x.get_den() == 1 && g.y.get_den() == 1)  // grid points fit in int64 (62-bit grid)
      return vertex(Grid_point{g.x.get_num().get_si(), g.y.get_num().get_si()}, kind, ci);
    const auto [it, fresh] = rational_.try_emplace(g, std::uint32_t(c_.vertices.size()));
    if (fresh) {
      c_.vertices.push_back({{}, std::uint32_t(c_.rational_world.size()), {kind, ci}});
      c_.rational_world.push_back(world_(g));
    } else {
      refine(it->second, kind);
    }
    return it->second;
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
  void refine(std::uint32_t v, Vertex_origin::Kind kind) {
    Vertex_origin& o = c_.vertices[v].origin;
    if (kind < o.kind) o.kind = kind;  // the most specific origin wins
  }
  Leaf_chunk& c_;
  const World_coordinates& world_;
  Grid_point_index grid_;
  std::map<Rational_point, std::uint32_t, Point_less> rational_;
  std::map<std::string, std::uint16_t> case_index_;
};

/// Merges chunks, in order, into one mesh (see the top of this file).
class Chunk_merger {
 public:
  Chunk_merger(Exact_mesh_2& mesh, std::map<std::string, std::size_t>& case_leaves, std::size_t expected_vertices)
      : mesh_(mesh), cases_(case_leaves), grid_(expected_vertices) {}

  /// Consumes c (its buffers are released).
  void merge(Leaf_chunk& c) {
    std::vector<std::uint16_t> case_map(c.case_names.size());
    for (std::size_t i = 0; i < c.case_names.size(); ++i) {
      auto [it, fresh] = case_index_.try_emplace(c.case_names[i], std::uint16_t(mesh_.case_names.size()));
      if (fresh) mesh_.case_names.push_back(c.case_names[i]);
      case_map[i] = it->second;
      cases_[c.case_names[i]] += c.case_leaves[i];
    }
    std::vector<std::uint32_t> to_mesh(c.vertices.size());
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
      const Leaf_chunk::Vertex& v = c.vertices[i];
      const std::uint32_t next = std::uint32_t(mesh_.vertices.size());
      std::pair<std::uint32_t, bool> r;
      const Rational_point* world = nullptr;
      if (v.rational == Leaf_chunk::grid_key) {
        r = grid_.insert(v.g, next);
      } else {
        // Keyed by world coordinates: the same identity as grid units (the
        // frame's map is a bijection), and the mesh needs them anyway.
        auto [it, fresh] = rational_.try_emplace(std::move(c.rational_world[v.rational]), next);
        r = {it->second, fresh};
        world = &it->first;
      }
      if (r.second) {
        if (world) mesh_.vertices.push_back(*world);  // not a grid point: stored as a rational
        else mesh_.vertices.push_grid(v.g);
        mesh_.vertex_origin.push_back({v.origin.kind, case_map[v.origin.case_index]});
      } else if (v.origin.kind < mesh_.vertex_origin[r.first].kind) {
        mesh_.vertex_origin[r.first].kind = v.origin.kind;
      }
      to_mesh[i] = r.first;
    }
    for (std::size_t t = 0; t < c.triangles.size(); ++t) {
      const auto& f = c.triangles[t];
      mesh_.triangles.push_back({to_mesh[f[0]], to_mesh[f[1]], to_mesh[f[2]]});
      mesh_.triangle_case.push_back(case_map[c.triangle_case[t]]);
    }
    mesh_.triangle_level.insert(mesh_.triangle_level.end(), c.triangle_level.begin(), c.triangle_level.end());
    c = Leaf_chunk();
  }

 private:
  Exact_mesh_2& mesh_;
  std::map<std::string, std::size_t>& cases_;
  Grid_point_index grid_;
  std::map<Rational_point, std::uint32_t, Point_less> rational_;
  std::map<std::string, std::uint16_t> case_index_;
};

}  // namespace internal
}  // namespace nonobtuse

#endif
