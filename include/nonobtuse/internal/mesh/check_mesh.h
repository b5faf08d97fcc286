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
// index pairs are equal. The vertices are sorted exactly without a
// comparison sort's indirections: grid vertices as packed integer keys,
// the others by the floors of their coordinates (exact fractions only
// where two share a unit interval), the two runs merged. Directed edges
// are grouped by their smaller end (a counting sort) and then by the other
// end, so that an edge meets its reverse; a directed edge present twice is
// an overlap (two counter-clockwise triangles on the same side of it); the
// edges whose reverse is absent are the triangles' boundary (counting
// sorted by start vertex), walked along each ring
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
#include <nonobtuse/internal/huge_pages.h>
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
/// and whether the coordinate is that integer, if vertex i has a
/// fixed-width form.
inline bool coordinate_floor(const Mesh_vertices& v, std::uint32_t i, int k, std::int64_t& f, bool& integral) {
  Int128 n;
  std::uint64_t d;
  if (!v.fixed_coordinate(i, k, n, d)) return false;
  Int128 q = n / Int128(d);
  integral = n % Int128(d) == 0;
  if (!integral && n < 0) --q;
  const Int128 lo = std::numeric_limits<std::int64_t>::min(), hi = std::numeric_limits<std::int64_t>::max();
  integral = integral && q >= lo && q <= hi;
  f = std::int64_t(q < lo ? lo : q > hi ? hi : q);
  return true;
}

/// A vertex with the floors of its coordinates and whether each coordinate
/// is its floor (a grid vertex's are its coordinates). Most pairs differ in
/// a floor, or tie with one of the two coordinates an integer (crossings on
/// a grid line, grid vertices): then the integer is the smaller or they are
/// equal, and only two non-integers in one unit interval are compared
/// exactly. x's floor, then x, then y's floor, then y, then the index is the
/// exact order (the floor is monotone).
struct Floored_vertex {
  std::int64_t fx, fy;
  std::uint32_t i;
  bool x_integral, y_integral;
};
/// Exact order of coordinate k of a and b, whose floors are equal.
inline int compare_in_unit(const Mesh_vertices& v, const Floored_vertex& a, const Floored_vertex& b, int k) {
  const bool ia = k == 0 ? a.x_integral : a.y_integral, ib = k == 0 ? b.x_integral : b.y_integral;
  // The integer is the floor, below any other value in the unit (unless
  // the floor is the clamp of values below int64).
  if ((ia || ib) && (k == 0 ? a.fx : a.fy) != std::numeric_limits<std::int64_t>::min()) return int(ib) - int(ia);
  return v.compare_coordinate(a.i, b.i, k);
}
inline bool floored_less(const Mesh_vertices& v, const Floored_vertex& a, const Floored_vertex& b) {
  if (a.fx != b.fx) return a.fx < b.fx;
  if (const int c = compare_in_unit(v, a, b, 0)) return c < 0;
  if (a.fy != b.fy) return a.fy < b.fy;
  if (const int c = compare_in_unit(v, a, b, 1)) return c < 0;
  return a.i < b.i;
}
/// Whether a and b are the same point.
inline bool floored_same(const Mesh_vertices& v, const Floored_vertex& a, const Floored_vertex& b) {
  return a.fx == b.fx && a.fy == b.fy && compare_in_unit(v, a, b, 0) == 0 && compare_in_unit(v, a, b, 1) == 0;
}

/// The non-grid vertices [first, last) with their floors, sorted by
/// floored_less (the exact order, ties by index); false, with nothing
/// sorted, if one is a GMP point (no fixed-width form). Costs 24 bytes a
/// non-grid vertex while it runs.
template <class It>
bool sort_non_grid_vertices(const Mesh_vertices& v, It first, It last, unsigned threads,
                            std::vector<Floored_vertex>& keyed) {
  keyed.clear();
  keyed.reserve(std::size_t(last - first));
  for (It p = first; p != last; ++p) {
    Floored_vertex k{0, 0, *p, false, false};
    if (!coordinate_floor(v, k.i, 0, k.fx, k.x_integral) || !coordinate_floor(v, k.i, 1, k.fy, k.y_integral))
      return false;
    keyed.push_back(k);
  }
  sort_on_threads(
      keyed.begin(), keyed.end(), [&](const Floored_vertex& a, const Floored_vertex& b) { return floored_less(v, a, b); },
      threads);
  return true;
}

/// The grid vertices in (x, y, index) order as 128-bit keys x' << (by +
/// bi) | y' << bi | index (x', y': offsets from the smallest coordinate
/// without the low zero bits all share, of bx and by bits; bi bits an
/// index): no indirection through the vertex array while sorting, and each
/// comparison one integer comparison. Sorted
/// by their top 16 bits (one counting pass), then each bucket by
/// std::sort, the buckets on `threads` threads (a sorted array of distinct
/// keys is unique: the threads do not show). False, with nothing done,
/// when bx + by + bi exceed 128 bits. 16 bytes a grid vertex while it runs.
struct Packed_grid_order {
  using Key = unsigned __int128;
  std::vector<Key> keys;
  std::int64_t x0 = 0, y0 = 0;
  int tz = 0, by = 0, bi = 0;
  std::uint32_t index(Key k) const { return std::uint32_t(std::uint64_t(k) & ((std::uint64_t(1) << bi) - 1)); }
  Floored_vertex vertex(Key k) const {
    const std::uint64_t y_mask = by == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << by) - 1;
    return {std::int64_t(std::uint64_t(x0) + (std::uint64_t(k >> (by + bi)) << tz)),
            std::int64_t(std::uint64_t(y0) + ((std::uint64_t(k >> bi) & y_mask) << tz)), index(k), true, true};
  }
};
inline int bits_of(std::uint64_t x) { return x == 0 ? 0 : 64 - __builtin_clzll(x); }
inline bool sorted_grid_keys(const Mesh_vertices& v, unsigned threads, Packed_grid_order& out) {
  using Key = Packed_grid_order::Key;
  const std::size_t nv = v.size();
  std::int64_t x0 = std::numeric_limits<std::int64_t>::max(), y0 = x0, x1 = std::numeric_limits<std::int64_t>::min(),
               y1 = x1;
  std::size_t grid = 0;
  // The low bits every grid coordinate shares (the grid is 62-bit, the
  // quadtree's levels far fewer): the differences to one grid vertex, ORed.
  std::uint64_t differences = 0;
  Grid_point first{0, 0};
  for (std::size_t i = 0; i < nv; ++i)
    if (v.is_grid(i)) {
      const Grid_point g = v.grid_point(i);
      if (grid++ == 0) first = g;
      x0 = std::min(x0, g.x), x1 = std::max(x1, g.x), y0 = std::min(y0, g.y), y1 = std::max(y1, g.y);
      differences |= (std::uint64_t(g.x) - std::uint64_t(first.x)) | (std::uint64_t(g.y) - std::uint64_t(first.y));
    }
  if (grid == 0) return false;
  const int tz = differences == 0 ? 0 : __builtin_ctzll(differences);
  const int bx = bits_of((std::uint64_t(x1) - std::uint64_t(x0)) >> tz),
            by = bits_of((std::uint64_t(y1) - std::uint64_t(y0)) >> tz), bi = std::max(1, bits_of(std::uint64_t(nv - 1)));
  const int width = bx + by + bi;
  if (width > 128) return false;
  out.x0 = x0, out.y0 = y0, out.tz = tz, out.by = by, out.bi = bi;
  constexpr int digit = 16;
  const int shift = std::max(0, width - digit);
  auto key_of = [&](std::size_t i) {
    const Grid_point g = v.grid_point(i);
    return Key((std::uint64_t(g.x) - std::uint64_t(x0)) >> tz) << (by + bi) |
           Key((std::uint64_t(g.y) - std::uint64_t(y0)) >> tz) << bi | Key(i);
  };
  // Counted, then placed by their top 16 bits straight from the vertices
  // (one array: its pages fault once, on huge pages).
  std::vector<std::uint32_t> start((std::size_t(1) << digit) + 1, 0);
  for (std::size_t i = 0; i < nv; ++i)
    if (v.is_grid(i)) ++start[std::size_t(key_of(i) >> shift) + 1];
  for (std::size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
  resize_on_huge_pages(out.keys, grid);
  {
    std::vector<std::uint32_t> at(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < nv; ++i)
      if (v.is_grid(i)) {
        const Key k = key_of(i);
        out.keys[at[std::size_t(k >> shift)]++] = k;
      }
  }
  // Buckets in tasks of about 2^14 keys.
  std::vector<std::size_t> task_begin{0};
  for (std::size_t d = 1; d + 1 < start.size(); ++d)
    if (start[d] - start[task_begin.back()] >= (std::uint32_t(1) << 14)) task_begin.push_back(d);
  task_begin.push_back(start.size() - 1);
  run_tasks(
      task_begin.size() - 1, threads,
      [&](std::size_t t) {
        for (std::size_t d = task_begin[t]; d < task_begin[t + 1]; ++d)
          if (start[d + 1] - start[d] > 1)
            std::sort(out.keys.begin() + std::ptrdiff_t(start[d]), out.keys.begin() + std::ptrdiff_t(start[d + 1]));
        return true;
      },
      [](std::size_t) {});
  return true;
}

/// The vertices in Vertex_order, ties (coincident vertices) by index; if
/// `first_tie` is given, it is set to the first position i with order[i - 1]
/// and order[i] at the same point, or to the size if there is none. With
/// doubles, by Vertex_order itself; without them, the grid vertices by a
/// radix sort of their int64 pairs and the others by floored_less, then the
/// two runs merged by it.
inline std::vector<std::uint32_t> sorted_vertices(const Mesh_vertices& v, const Vertex_order& order_of, bool by_doubles,
                                                  unsigned threads, std::size_t* first_tie = nullptr) {
  const std::size_t nv = v.size();
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const int c = order_of.compare(a, b);
    return c != 0 ? c < 0 : a < b;
  };
  // The first tie of an order of indices, by Vertex_order.
  auto tie_of = [&](const std::vector<std::uint32_t>& order) {
    if (first_tie) {
      *first_tie = nv;
      for (std::size_t i = 1; i < nv; ++i)
        if (order_of.compare(order[i - 1], order[i]) == 0) return void(*first_tie = i);
    }
  };
  auto grid_less = [&](std::uint32_t a, std::uint32_t b) {
    const Grid_point p = v.grid_point(a), q = v.grid_point(b);
    return p.x != q.x ? p.x < q.x : p.y != q.y ? p.y < q.y : a < b;
  };
  std::vector<std::uint32_t> order;  // the grid run, unless sorted_grid_keys took it
  Packed_grid_order packed;
  const bool keyed_grid = !by_doubles && sorted_grid_keys(v, threads, packed);
  std::vector<std::uint32_t> non_grid;
  if (!keyed_grid) {
    order.resize(nv);
    std::iota(order.begin(), order.end(), std::uint32_t(0));
    if (by_doubles) {
      sort_on_threads(order.begin(), order.end(), less, threads);
      tie_of(order);
      return order;
    }
    const auto grid_end = std::stable_partition(order.begin(), order.end(), [&](std::uint32_t i) { return v.is_grid(i); });
    non_grid.assign(grid_end, order.end());
    order.erase(grid_end, order.end());
  } else {
    non_grid.reserve(nv - packed.keys.size());
    for (std::uint32_t i = 0; i < nv; ++i)
      if (!v.is_grid(i)) non_grid.push_back(i);
  }
  std::vector<Floored_vertex> keyed;
  if (!sort_non_grid_vertices(v, non_grid.begin(), non_grid.end(), threads, keyed)) {
    // A GMP point: comparison sorts and an in-place merge by Vertex_order.
    // Its pages, already faulted in, serve the arrays by vertex below.
  std::vector<std::uint32_t> by_vertex = std::move(order);
    order.reserve(nv);
    if (keyed_grid)
      for (const Packed_grid_order::Key k : packed.keys) order.push_back(packed.index(k));
    else
      sort_on_threads(order.begin(), order.end(), grid_less, threads);
    const std::size_t grid = order.size();
    order.insert(order.end(), non_grid.begin(), non_grid.end());
    sort_on_threads(order.begin() + std::ptrdiff_t(grid), order.end(), less, threads);
    std::inplace_merge(order.begin(), order.begin() + std::ptrdiff_t(grid), order.end(), less);
    tie_of(order);
    return order;
  }
  std::vector<std::uint32_t>().swap(non_grid);
  if (!keyed_grid) sort_on_threads(order.begin(), order.end(), grid_less, threads);
  const std::size_t grid = keyed_grid ? packed.keys.size() : order.size();
  auto grid_vertex = [&](std::size_t j) -> Floored_vertex {
    if (keyed_grid) return packed.vertex(packed.keys[j]);
    const Grid_point g = v.grid_point(order[j]);
    return {g.x, g.y, order[j], true, true};
  };
  // The merge, into a new array (the grid run may live in `order`), and the
  // first tie: equal points are next to each other in the merged order.
  std::vector<std::uint32_t> merged;
  merged.reserve(nv + 2);  // (check_mesh reuses it for its arrays by vertex: their pages fault once)
  merged.resize(nv);
  if (first_tie) *first_tie = nv;
  Floored_vertex last{0, 0, 0, true, true};
  for (std::size_t a = 0, b = 0, k = 0; k < nv; ++k) {
    Floored_vertex next;
    if (b == keyed.size()) {
      next = grid_vertex(a++);
    } else if (a == grid) {
      next = keyed[b++];
    } else {
      const Floored_vertex g = grid_vertex(a);
      if (floored_less(v, g, keyed[b])) next = g, ++a;
      else next = keyed[b++];
    }
    if (first_tie && k > 0 && *first_tie == nv && floored_same(v, last, next)) *first_tie = k;
    merged[k] = next.i;
    last = next;
  }
  return merged;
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
  std::size_t tie = nv;
  std::vector<std::uint32_t> order = sorted_vertices(V, order_of, !d.xy.empty(), threads, &tie);
  if (tie < nv)
    return fail("vertices " + std::to_string(order[tie - 1]) + " and " + std::to_string(order[tie]) + " coincide at " +
                to_string(V[order[tie]]));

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
  // Its pages, already faulted in, serve the arrays by vertex below.
  std::vector<std::uint32_t> by_vertex = std::move(order);

  // 3. Tiling. Directed edges, grouped by their smaller end; a repeated one
  // is an overlap. An edge and its reverse have the same smaller end, so the
  // edges are handled in a few passes, each over the edges whose smaller end
  // lies in a range of vertices: the passes hold about 3 bytes a triangle
  // (a quarter of all edges at once, which were the peak of a run), for a
  // few more reads of the triangle array. In a pass an edge is stored at
  // its smaller end m as other << 1 | (1 if it runs other -> m): 4 bytes
  // (8 for 2^31 vertices or more), and the order of these numbers is by the
  // other end, then m -> other first. The edges are placed by smaller end
  // (counting sort: the counts are known), and each vertex's few edges
  // sorted, so that an edge and its reverse, or a repeated edge, lie side
  // by side. Passes run on `threads` threads; the overlap reported is the
  // smallest repeated edge of the first pass that has one, as one sorted
  // pass after another found.
  const std::string not_tiled = "the triangles do not tile the domain: ";
  std::vector<std::uint64_t> rest;  // the triangles' boundary: edges whose reverse is absent
  auto tiling_passes = [&](auto entry_type) -> bool {
    using Entry = decltype(entry_type);
    auto low = [](std::uint32_t a, std::uint32_t b) { return a < b ? a : b; };
    // The passes: ranges [lo, hi) of smaller ends, each with at most
    // per_pass edges (or a single vertex), and their edge counts.
    const std::size_t per_pass =
        std::max<std::size_t>((std::size_t(1) << 18) / sizeof(Entry), 3 * mesh.triangles.size() / sizeof(Entry) + 1);
    std::vector<std::size_t> bounds{0}, counts;
    // Edges per smaller end, then (in each pass's range) the end of its
    // edges in the pass's array.
    std::vector<std::uint32_t>& slot = by_vertex;
    slot.assign(nv + 1, 0);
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
    std::vector<std::vector<Entry>> spare;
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
          std::vector<Entry> edges;
          {
            std::lock_guard<std::mutex> lock(spare_guard);
            if (!spare.empty()) edges.swap(spare.back()), spare.pop_back();
          }
          edges.reserve(most);
          edges.resize(counts[pass]);  // (every entry is written below)
          for (const auto& f : mesh.triangles)
            for (std::size_t i = 0; i < 3; ++i) {
              const std::uint32_t u = f[i], v = f[(i + 1) % 3];
              if (u < v) {
                if (u >= lo && u < hi) edges[slot[u + 1]++] = Entry(v) << 1;
              } else if (v >= lo && v < hi) {
                edges[slot[v + 1]++] = Entry(u) << 1 | 1;
              }
            }
          auto edge_of = [](std::uint32_t m, Entry e) {
            return e & 1 ? key(std::uint32_t(e >> 1), m) : key(m, std::uint32_t(e >> 1));
          };
          // (stored once at the end: the passes' slots share cache lines)
          std::vector<std::uint64_t> boundary;
          std::uint64_t overlap = std::numeric_limits<std::uint64_t>::max();
          for (std::size_t m = lo, b = 0; m < hi; b = slot[++m]) {
            const std::size_t e = slot[m + 1];
            std::sort(edges.begin() + std::ptrdiff_t(b), edges.begin() + std::ptrdiff_t(e));
            for (std::size_t i = b; i < e;) {
              std::size_t j = i + 1;  // [i, j): the edges between m and one other end
              while (j < e && edges[j] >> 1 == edges[i] >> 1) ++j;
              for (std::size_t k = i + 1; k < j; ++k)
                if (edges[k] == edges[k - 1]) overlap = std::min(overlap, edge_of(std::uint32_t(m), edges[k]));
              if (j - i == 1) boundary.push_back(edge_of(std::uint32_t(m), edges[i]));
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
    std::vector<std::vector<Entry>>().swap(spare);
    if (stop < passes) {
      const std::uint64_t e = overlap_of[stop];
      fail(not_tiled + "edge " + internal::show(V[from(e)]) + " -> " + internal::show(V[to(e)]) +
           " is used twice in the same direction (overlapping triangles)");
      return false;
    }
    for (auto& b : rest_of) {
      rest.insert(rest.end(), b.begin(), b.end());
      std::vector<std::uint64_t>().swap(b);
    }
    return true;
  };
  if (!(nv < (std::size_t(1) << 31) ? tiling_passes(std::uint32_t()) : tiling_passes(std::uint64_t()))) return r;
  // The boundary edges by start vertex, then end (a counting sort: the
  // start vertices are dense indices; a vertex starts one or two of them):
  // rest_of_vertex[u] .. rest_of_vertex[u + 1] are u's.
  std::vector<std::uint32_t>& rest_of_vertex = by_vertex;
  rest_of_vertex.assign(nv + 2, 0);
  {
    std::vector<std::uint64_t> by_start(rest.size());
    for (std::uint64_t e : rest) ++rest_of_vertex[from(e) + 2];
    for (std::size_t u = 2; u < nv + 2; ++u) rest_of_vertex[u] += rest_of_vertex[u - 1];
    for (std::uint64_t e : rest) by_start[rest_of_vertex[from(e) + 1]++] = e;
    rest.swap(by_start);
    rest_of_vertex.pop_back();
    for (std::size_t u = 0; u < nv; ++u)
      if (rest_of_vertex[u + 1] - rest_of_vertex[u] > 1)
        std::sort(rest.begin() + std::ptrdiff_t(rest_of_vertex[u]), rest.begin() + std::ptrdiff_t(rest_of_vertex[u + 1]));
  }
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
        for (std::size_t j = rest_of_vertex[at]; j < rest_of_vertex[at + 1]; ++j) {
          if (used[j]) continue;
          if (!advances(a, b, start, end, at, to(rest[j]))) continue;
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
