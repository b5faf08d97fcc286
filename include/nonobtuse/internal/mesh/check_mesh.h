// The mesh checker (library side of --verify and nonobtuse-check): vertices
// pairwise distinct; every triangle counter-clockwise with positive area and
// no obtuse angle (exact predicates: classify_mesh_triangle.h); after
// cancelling each directed edge against its reverse, the remaining edges lie
// on the input segments, run with the domain on their LEFT (outer rings
// counter-clockwise, holes clockwise) and cover each segment exactly once.
// The orientation matters: without it a mesh that fills a hole twice would
// pass.
//
// It works on vertex indices, so that a mesh of tens of millions of
// triangles is checked in a few bytes per edge: once the vertices are known
// to be pairwise distinct, two edges are the same segment exactly when their
// index pairs are equal. Directed edges are grouped by their smaller end
// (a counting sort) and then by the other end, so that an edge meets its
// reverse; a directed edge present twice is an overlap (two
// counter-clockwise triangles on the same side of it); the edges whose
// reverse is absent are the triangles' boundary, walked along each ring
// segment with exact predicates on the vertices' stored forms
// (mesh_vertex_predicates.h; rationals for GMP points). Triangles and edge
// passes run on several threads with the same verdict and message for any
// number (every result is combined in index order).
// It uses nothing of the quadtree: only the vertices, the triangles and the
// rings, so it checks any mesh (nonobtuse-check reads one from a file).
#ifndef NONOBTUSE_INTERNAL_MESH_CHECK_MESH_H
#define NONOBTUSE_INTERNAL_MESH_CHECK_MESH_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/geometry/check_tiling.h>
#include <nonobtuse/internal/geometry/exact_triangle.h>
#include <nonobtuse/internal/mesh/classify_mesh_triangle.h>
#include <nonobtuse/internal/mesh/double_conversion.h>
#include <nonobtuse/internal/mesh/mesh_vertex_predicates.h>
#include <nonobtuse/internal/mesh/parallel_chunks.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <mutex>
#include <numeric>
#include <string>
#include <vector>

namespace nonobtuse {

struct Mesh_check_result {
  bool ok = true;
  std::string why;
  std::size_t triangles = 0, right_angles = 0;
  explicit operator bool() const { return ok; }
};

namespace internal {
namespace check_mesh_detail {

/// Lexicographic (x, then y) order of vertices: the nearest doubles decide
/// when they differ (rounding to nearest is monotone), the rationals when
/// they tie and one of the two vertices is not exactly its doubles. Without
/// doubles, Mesh_vertices' exact integer comparison of the stored forms.
class Vertex_order {
 public:
  Vertex_order(const Mesh_vertices& v, const Vertex_doubles& d) : v_(v), d_(d) {}
  int compare(std::uint32_t a, std::uint32_t b) const {
    if (d_.xy.empty()) {
      const int c = v_.compare_coordinate(a, b, 0);
      return c != 0 ? c : v_.compare_coordinate(a, b, 1);
    }
    const bool exact = d_.exact[a] && d_.exact[b];
    for (std::size_t k = 0; k < 2; ++k) {
      const double da = d_.xy[a][k], db = d_.xy[b][k];
      if (da != db) return da < db ? -1 : 1;
      if (!exact) {
        const Rational_point pa = v_[a], pb = v_[b];
        const int c = cmp(k == 0 ? pa.x : pa.y, k == 0 ? pb.x : pb.y);
        if (c != 0) return c < 0 ? -1 : 1;
      }
    }
    return 0;
  }

 private:
  const Mesh_vertices& v_;
  const Vertex_doubles& d_;
};

inline std::uint64_t key(std::uint32_t u, std::uint32_t v) { return (std::uint64_t(u) << 32) | v; }
inline std::uint32_t from(std::uint64_t k) { return std::uint32_t(k >> 32); }
inline std::uint32_t to(std::uint64_t k) { return std::uint32_t(k & 0xffffffffu); }

/// Triangles per task of the parallel triangle check.
constexpr std::size_t triangles_per_task = std::size_t(1) << 14;

/// Sorts [first, last) by `less` (a strict total order) on `threads`
/// threads: one piece each, sorted side by side, then merged. A total order
/// has one sorted result, so the threads do not show in it.
template <class It, class Less>
void sort_on_threads(It first, It last, Less less, unsigned threads) {
  const std::size_t n = std::size_t(last - first);
  const std::size_t pieces = n < (std::size_t(1) << 15) ? 1 : std::max(1u, threads);
  std::vector<std::size_t> bound(pieces + 1);
  for (std::size_t k = 0; k <= pieces; ++k) bound[k] = n * k / pieces;
  run_tasks(
      pieces, threads,
      [&](std::size_t k) {
        std::sort(first + std::ptrdiff_t(bound[k]), first + std::ptrdiff_t(bound[k + 1]), less);
        return true;
      },
      [](std::size_t) {});
  for (std::size_t k = 1; k < pieces; ++k)
    std::inplace_merge(first, first + std::ptrdiff_t(bound[k]), first + std::ptrdiff_t(bound[k + 1]), less);
}

/// The floor of coordinate k of vertex i in grid units, clamped to int64
/// (floor and clamp are monotone, so a < b implies floor(a) <= floor(b)),
/// if vertex i has a fixed-width form.
inline bool coordinate_floor(const Mesh_vertices& v, std::uint32_t i, int k, std::int64_t& f) {
  Int128 n;
  std::uint64_t d;
  if (!v.fixed_coordinate(i, k, n, d)) return false;
  Int128 q = n / Int128(d);
  if (n % Int128(d) != 0 && n < 0) --q;
  const Int128 lo = std::numeric_limits<std::int64_t>::min(), hi = std::numeric_limits<std::int64_t>::max();
  f = std::int64_t(q < lo ? lo : q > hi ? hi : q);
  return true;
}

/// Sorts the non-grid vertices [first, last) by `exact_less` (the exact
/// order, ties by index). The exact comparison reads two fixed-width
/// fractions a coordinate (128-bit products); most pairs already differ in
/// the floor of a coordinate, so each vertex's two floors are taken once and
/// compared first, the exact order only where they tie: x's floor, then x,
/// then y's floor, then y, then the index is the exact order (the floor is
/// monotone). Costs 24 bytes a non-grid vertex while it runs; a GMP point
/// (no fixed-width form) sends the run to `exact_less` alone.
template <class It, class Less>
void sort_non_grid_vertices(const Mesh_vertices& v, It first, It last, Less exact_less, unsigned threads) {
  struct Keyed {
    std::int64_t fx, fy;
    std::uint32_t i;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(std::size_t(last - first));
  for (It p = first; p != last; ++p) {
    Keyed k{0, 0, *p};
    if (!coordinate_floor(v, k.i, 0, k.fx) || !coordinate_floor(v, k.i, 1, k.fy)) {
      sort_on_threads(first, last, exact_less, threads);
      return;
    }
    keyed.push_back(k);
  }
  sort_on_threads(
      keyed.begin(), keyed.end(),
      [&](const Keyed& a, const Keyed& b) {
        if (a.fx != b.fx) return a.fx < b.fx;
        if (const int c = v.compare_coordinate(a.i, b.i, 0)) return c < 0;
        if (a.fy != b.fy) return a.fy < b.fy;
        if (const int c = v.compare_coordinate(a.i, b.i, 1)) return c < 0;
        return a.i < b.i;
      },
      threads);
  for (std::size_t j = 0; j < keyed.size(); ++j) first[std::ptrdiff_t(j)] = keyed[j].i;
}

/// The vertices in Vertex_order, ties (coincident vertices) by index. With
/// doubles, by Vertex_order itself; without them, the grid vertices by their
/// int64 pairs (a few instructions a comparison) and the others by the
/// exact order, then the two runs merged by the exact order.
inline std::vector<std::uint32_t> sorted_vertices(const Mesh_vertices& v, const Vertex_order& order_of, bool by_doubles,
                                                  unsigned threads) {
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const int c = order_of.compare(a, b);
    return c != 0 ? c < 0 : a < b;
  };
  std::vector<std::uint32_t> order(v.size());
  std::iota(order.begin(), order.end(), std::uint32_t(0));
  if (by_doubles) {
    sort_on_threads(order.begin(), order.end(), less, threads);
    return order;
  }
  const auto grid_end = std::stable_partition(order.begin(), order.end(), [&](std::uint32_t i) { return v.is_grid(i); });
  sort_on_threads(
      order.begin(), grid_end,
      [&](std::uint32_t a, std::uint32_t b) {
        const Grid_point p = v.grid_point(a), q = v.grid_point(b);
        return p.x != q.x ? p.x < q.x : p.y != q.y ? p.y < q.y : a < b;
      },
      threads);
  sort_non_grid_vertices(v, grid_end, order.end(), less, threads);
  std::inplace_merge(order.begin(), grid_end, order.end(), less);
  return order;
}

}  // namespace check_mesh_detail
}  // namespace internal

/// `rings`: the domain's rings in exact world coordinates, oriented (outer CCW, holes CW).
/// `d`: the nearest doubles of mesh.vertices and their exactness
/// (internal::vertex_doubles(mesh.vertices)), or empty: then the vertices'
/// exact integer forms decide the order and grid triangles (Mesh_vertices),
/// rationals the rest, and the check holds no per-vertex doubles.
/// `threads`: threads of the per-triangle and per-edge work (parallel_chunks.h);
/// the verdict and its message are the same for any number.
inline Mesh_check_result check_mesh(const Exact_mesh_2& mesh, const std::vector<std::vector<Rational_point>>& rings,
                                    const internal::Vertex_doubles& d, unsigned threads = 1) {
  using namespace internal::check_mesh_detail;
  Mesh_check_result r;
  auto fail = [&](std::string why) {
    r.ok = false;
    r.why = std::move(why);
    return r;
  };
  const Mesh_vertices& V = mesh.vertices;
  const std::size_t nv = V.size();
  if (nv >= std::numeric_limits<std::uint32_t>::max())
    return fail(std::to_string(nv) + " vertices: more than 32-bit vertex indices can name");
  if (!(d.xy.empty() && d.exact.empty()) && (d.xy.size() != nv || d.exact.size() != nv))
    return fail("internal: vertex doubles of another mesh");

  // 1. Pairwise distinct vertices.
  const Vertex_order order_of(V, d);
  std::vector<std::uint32_t> order = sorted_vertices(V, order_of, !d.xy.empty(), threads);
  for (std::size_t i = 1; i < nv; ++i)
    if (order_of.compare(order[i - 1], order[i]) == 0)
      return fail("vertices " + std::to_string(order[i - 1]) + " and " + std::to_string(order[i]) + " coincide at " +
                  to_string(V[order[i]]));

  // 2. Every triangle counter-clockwise, no obtuse angle: in chunks on
  // `threads` threads, each with its own count of right angles; the defect
  // reported is the first in triangle order (the lowest stopping chunk's
  // first), whatever the threads.
  {
    const std::size_t nt = mesh.triangles.size(), tasks = (nt + triangles_per_task - 1) / triangles_per_task;
    std::vector<std::size_t> rights_of(tasks, 0), defect_of(tasks, nt);
    auto defect = [&](std::size_t k, std::size_t& rights_out, internal::Grid_classes_memo& memo) -> bool {
      const auto& f = mesh.triangles[k];
      for (std::uint32_t i : f)
        if (i >= nv) return true;
      int rights = 0;
      if (internal::classify_mesh_triangle(V, d, f, &memo).verdict(&rights) != internal::Triangle_verdict::ok)
        return true;
      rights_out += std::size_t(rights);
      return false;
    };
    const std::size_t stop = internal::run_tasks(
        tasks, threads,
        [&](std::size_t task) {
          const std::size_t end = std::min(nt, (task + 1) * triangles_per_task);
          internal::Grid_classes_memo memo;  // (each task its own: no locks, no schedule in the result)
          std::size_t rights = 0;  // (stored once: the tasks' slots share cache lines)
          for (std::size_t k = task * triangles_per_task; k < end; ++k)
            if (defect(k, rights, memo)) {
              defect_of[task] = k;
              return false;
            }
          rights_of[task] = rights;
          return true;
        },
        [](std::size_t) {});
    if (stop < tasks) {
      const std::size_t k = defect_of[stop];
      const auto& f = mesh.triangles[k];
      for (std::uint32_t i : f)
        if (i >= nv)
          return fail("triangle " + std::to_string(k) + " names vertex " + std::to_string(i) + " that does not exist");
      const internal::Triangle_verdict v = internal::classify_mesh_triangle(V, d, f).verdict();
      return fail("triangle " + std::to_string(k) + " (" + to_decimal_string(V[f[0]]) + ", " +
                  to_decimal_string(V[f[1]]) + ", " + to_decimal_string(V[f[2]]) + ") " +
                  (v == internal::Triangle_verdict::obtuse ? "has an obtuse angle"
                                                           : "is not counter-clockwise with positive area"));
    }
    for (std::size_t c : rights_of) r.right_angles += c;
  }
  r.triangles = mesh.triangles.size();

  // A ring point's vertex index, or nv if no vertex is there.
  auto vertex_at = [&](const Rational_point& p) -> std::size_t {
    Grid_point g;
    if (V.grid_point_at(p, g)) {  // (ring points are grid points for a mesher's mesh) in integers
      auto compare = [&](std::uint32_t a) {
        const int c = V.compare_coordinate_to_grid(a, 0, g.x);
        return c != 0 ? c : V.compare_coordinate_to_grid(a, 1, g.y);
      };
      auto it = std::lower_bound(order.begin(), order.end(), g,
                                 [&](std::uint32_t a, const Grid_point&) { return compare(a) < 0; });
      return it != order.end() && compare(*it) == 0 ? *it : nv;
    }
    internal::Point_less less;
    auto it = std::lower_bound(order.begin(), order.end(), p,
                               [&](std::uint32_t a, const Rational_point& q) { return less(V[a], q); });
    return it != order.end() && V[*it] == p ? *it : nv;
  };
  // Looked up now, so that `order` is freed before the edges are built; on
  // `threads` threads, in pieces of a ring (a lookup reads the point's
  // rationals: about 0.5 us, 5 ms for afroeurasia's 10k points).
  std::vector<std::vector<std::size_t>> ring_vertex(rings.size());
  {
    constexpr std::size_t points_per_task = 1024;
    std::vector<std::pair<std::size_t, std::size_t>> pieces;  // (ring, first point)
    for (std::size_t k = 0; k < rings.size(); ++k) {
      ring_vertex[k].resize(rings[k].size());
      for (std::size_t i = 0; i < rings[k].size(); i += points_per_task) pieces.emplace_back(k, i);
    }
    internal::run_tasks(
        pieces.size(), threads,
        [&](std::size_t t) {
          const auto [k, b] = pieces[t];
          for (std::size_t i = b; i < std::min(rings[k].size(), b + points_per_task); ++i)
            ring_vertex[k][i] = vertex_at(rings[k][i]);
          return true;
        },
        [](std::size_t) {});
  }
  std::vector<std::uint32_t>().swap(order);

  // 3. Tiling. Directed edges, grouped by their smaller end; a repeated one
  // is an overlap. An edge and its reverse have the same smaller end, so the
  // edges are handled in a few passes, each over the edges whose smaller end
  // lies in a range of vertices: the passes hold an eighth of the 3 x 8
  // bytes a triangle that all edges at once would (they were the peak of a
  // run), for a few more reads of the triangle array. In a pass the edges
  // are placed by smaller end (counting sort: the counts are known), and
  // each vertex's few edges sorted by their other end, so that an edge and
  // its reverse, or a repeated edge, lie side by side. Passes run on
  // `threads` threads; the overlap reported is the smallest repeated edge
  // of the first pass that has one, as one sorted pass after another found.
  const std::string not_tiled = "the triangles do not tile the domain: ";
  std::vector<std::uint64_t> rest;  // the triangles' boundary: edges whose reverse is absent
  {
    auto low = [](std::uint32_t a, std::uint32_t b) { return a < b ? a : b; };
    // The passes: ranges [lo, hi) of smaller ends, each with at most
    // per_pass edges (or a single vertex), and their edge counts.
    const std::size_t per_pass = std::max<std::size_t>(std::size_t(1) << 16, 3 * mesh.triangles.size() / 8 + 1);
    std::vector<std::size_t> bounds{0}, counts;
    // Edges per smaller end, then (in each pass's range) the end of its
    // edges in the pass's array.
    std::vector<std::uint32_t> slot(nv + 1, 0);
    for (const auto& f : mesh.triangles)
      for (std::size_t i = 0; i < 3; ++i) ++slot[low(f[i], f[(i + 1) % 3]) + 1];
    for (std::size_t lo = 0; lo < nv;) {
      std::size_t hi = lo, count = 0;
      while (hi < nv && (hi == lo || count + slot[hi + 1] <= per_pass)) count += slot[++hi];
      bounds.push_back(hi);
      counts.push_back(count);
      lo = hi;
    }
    const std::size_t passes = counts.size();
    // The passes' edge arrays, handed from one pass to the next (at most one
    // per thread at a time): a fresh array a pass faulted in its pages again
    // (a fault costs about 10 us here: internal/huge_pages.h), on two threads twice
    // as many, as each thread's heap keeps its own.
    const std::size_t most = counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
    std::mutex spare_guard;
    std::vector<std::vector<std::uint64_t>> spare;
    std::vector<std::vector<std::uint64_t>> rest_of(passes);
    std::vector<std::uint64_t> overlap_of(passes, std::numeric_limits<std::uint64_t>::max());
    const std::size_t stop = internal::run_tasks(
        passes, threads,
        [&](std::size_t pass) {
          const std::size_t lo = bounds[pass], hi = bounds[pass + 1];
          // slot[m + 1] (m in [lo, hi)): first the start of m's edges, after placing them their end.
          std::uint32_t start = 0;
          for (std::size_t m = lo; m < hi; ++m) {
            const std::uint32_t c = slot[m + 1];
            slot[m + 1] = start;
            start += c;
          }
          std::vector<std::uint64_t> edges;
          {
            std::lock_guard<std::mutex> lock(spare_guard);
            if (!spare.empty()) edges.swap(spare.back()), spare.pop_back();
          }
          edges.reserve(most);
          edges.assign(counts[pass], 0);
          for (const auto& f : mesh.triangles)
            for (std::size_t i = 0; i < 3; ++i) {
              const std::uint32_t u = f[i], v = f[(i + 1) % 3], m = low(u, v);
              if (m >= lo && m < hi) edges[slot[m + 1]++] = key(u, v);
            }
          // Within one smaller end m: by the other end, then m -> other first.
          auto other_first = [](std::uint32_t m, std::uint64_t e) {
            return from(e) == m ? std::uint64_t(to(e)) << 1 : (std::uint64_t(from(e)) << 1) | 1;
          };
          // (stored once at the end: the passes' slots share cache lines)
          std::vector<std::uint64_t> boundary;
          std::uint64_t overlap = std::numeric_limits<std::uint64_t>::max();
          for (std::size_t m = lo, b = 0; m < hi; b = slot[++m]) {
            const std::size_t e = slot[m + 1];
            auto by_other = [&](std::uint64_t x, std::uint64_t y) { return other_first(std::uint32_t(m), x) < other_first(std::uint32_t(m), y); };
            std::sort(edges.begin() + std::ptrdiff_t(b), edges.begin() + std::ptrdiff_t(e), by_other);
            for (std::size_t i = b; i < e;) {
              std::size_t j = i + 1;  // [i, j): the edges between m and one other end
              while (j < e && other_first(std::uint32_t(m), edges[j]) >> 1 == other_first(std::uint32_t(m), edges[i]) >> 1) ++j;
              for (std::size_t k = i + 1; k < j; ++k)
                if (edges[k] == edges[k - 1]) overlap = std::min(overlap, edges[k]);
              if (j - i == 1) boundary.push_back(edges[i]);
              i = j;
            }
          }
          {
            std::lock_guard<std::mutex> lock(spare_guard);
            spare.push_back(std::move(edges));
          }
          rest_of[pass] = std::move(boundary);
          overlap_of[pass] = overlap;
          return overlap == std::numeric_limits<std::uint64_t>::max();
        },
        [](std::size_t) {});
    std::vector<std::vector<std::uint64_t>>().swap(spare);
    if (stop < passes) {
      const std::uint64_t e = overlap_of[stop];
      return fail(not_tiled + "edge " + internal::show(V[from(e)]) + " -> " + internal::show(V[to(e)]) +
                  " is used twice in the same direction (overlapping triangles)");
    }
    for (auto& b : rest_of) {
      rest.insert(rest.end(), b.begin(), b.end());
      std::vector<std::uint64_t>().swap(b);
    }
  }
  std::sort(rest.begin(), rest.end());  // by start vertex
  std::vector<std::uint8_t> used(rest.size(), 0);
  // Whether vertex w lies on segment ab (the ring points, vertices `start`
  // and `end` when they are ones), strictly beyond vertex `at` towards b and
  // not beyond b. On the stored forms (mesh_vertex_predicates.h) when all
  // have one, else in rationals.
  auto advances = [&](const Rational_point& a, const Rational_point& b, std::size_t start, std::size_t end,
                      std::size_t at, std::uint32_t w) {
    int side = 0, ahead = 0, behind = 0;
    if (end != nv && internal::vertex_orientation(V, start, end, w, side) &&
        internal::vertex_dot_sign(V, at, w, end, ahead) && internal::vertex_dot_sign(V, w, at, end, behind))
      return side == 0 && (ahead > 0 || w == end) && behind <= 0;  // distinct vertices: w is b iff w == end
    const Rational_point p = V[w];
    return internal::orientation(a, b, p) == 0 && (internal::dot(V[at], p, b) > 0 || p == b) &&
           internal::dot(p, V[at], b) <= 0;
  };

  for (std::size_t k = 0; k < rings.size(); ++k)
    for (std::size_t i = 0; i < rings[k].size(); ++i) {
      const auto& ring = rings[k];
      const Rational_point& a = ring[i];
      const Rational_point& b = ring[(i + 1) % ring.size()];
      const std::size_t start = ring_vertex[k][i], end = ring_vertex[k][(i + 1) % ring.size()];
      std::size_t at = start;
      if (at == nv)
        return fail(not_tiled + "boundary segment " + internal::show(a) + " -> " + internal::show(b) +
                    " is not covered from " + internal::show(a) + ": no mesh vertex there");
      while (at != end) {
        std::size_t found = rest.size();
        auto lo = std::lower_bound(rest.begin(), rest.end(), key(std::uint32_t(at), 0));
        for (auto it = lo; it != rest.end() && from(*it) == at; ++it) {
          const std::size_t j = std::size_t(it - rest.begin());
          if (used[j]) continue;
          if (!advances(a, b, start, end, at, to(*it))) continue;
          found = j;
          break;
        }
        if (found == rest.size())
          return fail(not_tiled + "boundary segment " + internal::show(a) + " -> " + internal::show(b) +
                      " is not covered from " + internal::show(V[at]));
        used[found] = 1;
        at = to(rest[found]);
      }
    }
  for (std::size_t j = 0; j < rest.size(); ++j)
    if (!used[j])
      return fail(not_tiled + "edge " + internal::show(V[from(rest[j])]) + " -> " + internal::show(V[to(rest[j])]) +
                  " is on the triangles' boundary but not on the region's (gap or overlap)");
  return r;
}

inline Mesh_check_result check_mesh(const Exact_mesh_2& mesh, const std::vector<std::vector<Rational_point>>& rings,
                                    unsigned threads = 1) {
  if (mesh.vertices.size() >= std::numeric_limits<std::uint32_t>::max()) {
    Mesh_check_result r;
    r.ok = false;
    r.why = std::to_string(mesh.vertices.size()) + " vertices: more than 32-bit vertex indices can name";
    return r;
  }
  // Doubles pay off only for a mesh of mostly non-grid vertices (one read
  // from a file under the default frame); a mesher's mesh is mostly grid
  // points, decided in integers without them.
  const std::size_t non_grid = mesh.vertices.number_of_compact_points() + mesh.vertices.number_of_gmp_points();
  if (2 * non_grid > mesh.vertices.size())
    return check_mesh(mesh, rings, internal::vertex_doubles(mesh.vertices), threads);
  return check_mesh(mesh, rings, internal::Vertex_doubles(), threads);
}

}  // namespace nonobtuse

#endif
