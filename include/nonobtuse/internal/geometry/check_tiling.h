// Exact tiling check: do counter-clockwise triangles tile a region exactly?
//
// Every directed triangle edge is cancelled against its reverse. What remains
// must run along the region's boundary segments, in their direction (region
// on the LEFT), covering each exactly once. A segment marked fixed (a quad
// side between required points) must remain as one single edge; a free one
// (an input edge, where Steiner points are allowed) may be a chain of
// collinear edges. With all triangles counter-clockwise this is equivalent to
// winding number one inside the region and zero outside: no gap, no overlap,
// no hanging vertex (a T-junction leaves uncancelled pieces). A directed
// edge used twice is an overlap and fails at once (as in check_mesh.h).
#ifndef NONOBTUSE_INTERNAL_GEOMETRY_CHECK_TILING_H
#define NONOBTUSE_INTERNAL_GEOMETRY_CHECK_TILING_H

#include <nonobtuse/internal/geometry/exact_triangle.h>

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace nonobtuse {

template <class Point>
struct Basic_boundary_segment {
  Point a, b;                ///< the region lies to the left of a -> b
  bool may_subdivide = true; ///< false: no vertex may lie inside it
};
using Boundary_segment = Basic_boundary_segment<Rational_point>;

struct Tiling_result {
  bool ok = true;
  std::string why;
  explicit operator bool() const { return ok; }
};

namespace internal {

struct Point_less {
  template <class Point>
  bool operator()(const Point& p, const Point& q) const {
    if (p.x != q.x) return p.x < q.x;
    return p.y < q.y;
  }
};

template <class Point>
std::string show(const Point& p) {
  return to_string(p);
}

namespace check_tiling_detail {

/// Hash of a canonical rational's limbs: equal values have equal limbs.
/// (Templated so that the prover's symbolic copy of this header, whose
/// numbers have no limbs, takes the overload below: one bucket, exact
/// equality decides.)
template <class R>
auto tiling_hash(const R& r, std::uint64_t h, int) -> decltype(r.get_mpq_t(), std::uint64_t()) {
  const mpq_srcptr q = r.get_mpq_t();
  for (const mpz_srcptr z : {mpq_numref(q), mpq_denref(q)}) {
    h = (h ^ std::uint64_t(std::int64_t(z->_mp_size))) * 0x100000001B3ULL;
    for (int i = 0, n = std::abs(z->_mp_size); i < n; ++i) h = (h ^ std::uint64_t(z->_mp_d[i])) * 0x9E3779B97F4A7C15ULL;
  }
  return h;
}
template <class R>
std::uint64_t tiling_hash(const R&, std::uint64_t h, long) {
  return h;
}

/// The distinct points of a few triangles, each with a small index, found by
/// a hash of the exact values and confirmed by exact equality. (A number
/// type of its own brings tiling_hash(r, h, 0), found by argument-dependent
/// lookup: Small_rational's is in geometry/small_point.h.)
template <class Point>
class Point_table {
 public:
  Point_table() = default;
  explicit Point_table(std::size_t expected) { reset(expected); }
  /// Empties the table for about `expected` points, keeping its storage.
  void reset(std::size_t expected) {
    std::size_t c = 16;
    while (c < 2 * expected) c *= 2;
    slot_.assign(c, -1);
    points_.clear();
    points_.reserve(expected);
  }
  /// Index of p, adding it if `add`; -1 if absent and not added.
  int find(const Point& p, bool add) {
    const std::size_t mask = slot_.size() - 1;
    std::size_t i = std::size_t(tiling_hash(p.y, tiling_hash(p.x, 0xCBF29CE484222325ULL, 0), 0) >> 7) & mask;
    for (;; i = (i + 1) & mask) {
      const int k = slot_[i];
      if (k < 0) break;
      if (*points_[std::size_t(k)] == p) return k;
    }
    if (!add) return -1;
    if (2 * (points_.size() + 1) > slot_.size()) {  // grow and re-insert
      std::vector<const Point*> old;
      old.swap(points_);
      slot_.assign(2 * slot_.size(), -1);
      for (const Point* q : old) find(*q, true);
      return find(p, true);
    }
    slot_[i] = int(points_.size());
    points_.push_back(&p);
    return slot_[i];
  }
  const Point& operator[](int k) const { return *points_[std::size_t(k)]; }
  std::size_t size() const { return points_.size(); }

 private:
  std::vector<int> slot_;
  std::vector<const Point*> points_;
};

inline std::uint64_t key(std::uint32_t u, std::uint32_t v) { return (std::uint64_t(u) << 32) | v; }

/// check_tiling's tables, kept by each thread from one call to the next: a
/// leaf's check then allocates nothing once the first leaves have been
/// checked (the mesher checks every boundary leaf).
template <class Point>
struct Tiling_scratch {
  Point_table<Point> pts;
  std::vector<std::uint64_t> edges, rest;
  std::vector<std::uint8_t> used;

  /// Ready for `triangles` triangles.
  void reset(std::size_t triangles) {
    if (edges.capacity() > 3 * max_kept) *this = Tiling_scratch();  // one huge leaf: do not keep its tables
    pts.reset(3 * triangles);
    edges.clear();
    edges.reserve(3 * triangles);
    rest.clear();
    used.clear();
  }
  static constexpr std::size_t max_kept = 1 << 12;  ///< triangles
};

/// Does the step from `from` to w run along boundary segment s: w on the
/// segment's line, strictly beyond `from` towards s.b, not beyond s.b?
/// (Angle classes rather than dot products: the sign of the same dot
/// product, with the 128-bit fast path where the coordinates allow.)
template <class Point>
bool steps_along(const Basic_boundary_segment<Point>& s, const Point& from, const Point& w) {
  if (orientation(s.a, s.b, w) != 0) return false;
  if (angle_kind(from, w, s.b) >= 0) return false;  // not towards b
  return angle_kind(w, from, s.b) >= 0;             // not beyond b
}

/// check_tiling's walk for at most 64 points (every leaf's check), on bit
/// masks instead of sorted keys: out[u] has bit v for each edge u -> v. The
/// candidates from a point are tried in increasing end index, the order of
/// the sorted keys, so the walk takes the same steps and succeeds exactly
/// when the general one does. True when the triangles tile the region; false
/// when not (the caller then runs the general walk, which says why).
template <class Point>
bool tiles_by_masks(Point_table<Point>& pts, const std::vector<std::uint64_t>& edges,
                    const std::vector<Basic_boundary_segment<Point>>& boundary) {
  const std::size_t n = pts.size();
  std::array<std::uint64_t, 64> out{}, in{};
  for (std::uint64_t e : edges) {
    const std::uint32_t u = std::uint32_t(e >> 32), v = std::uint32_t(e & 0xffffffffu);
    const std::uint64_t bit = std::uint64_t(1) << v;
    if (out[u] & bit) return false;  // a directed edge twice
    out[u] |= bit;
    in[v] |= std::uint64_t(1) << u;
  }
  // The triangles' boundary: edges whose reverse is absent.
  std::size_t left = 0;
  for (std::size_t u = 0; u < n; ++u) {
    out[u] &= ~in[u];
    left += std::size_t(__builtin_popcountll(out[u]));
  }
  const Point* last_b = nullptr;
  int last_end = -1;
  for (const auto& s : boundary) {
    if (s.a == s.b) {
      if (!s.may_subdivide) return false;
      continue;
    }
    int at = last_b != nullptr && *last_b == s.a ? last_end : pts.find(s.a, false);
    const int end = pts.find(s.b, false);
    last_b = &s.b;
    last_end = end;
    if (at < 0) return false;
    int steps = 0;
    while (at != end) {
      int found = -1;
      for (std::uint64_t c = out[std::size_t(at)]; c != 0; c &= c - 1) {
        const int w = __builtin_ctzll(c);
        if (w == end || steps_along(s, pts[at], pts[w])) {
          found = w;
          break;
        }
      }
      if (found < 0) return false;
      out[std::size_t(at)] &= ~(std::uint64_t(1) << found);  // used
      --left;
      at = found;
      ++steps;
    }
    if (!s.may_subdivide && steps != 1) return false;
  }
  return left == 0;
}

}  // namespace check_tiling_detail

/// Checks `triangles` (which must all be counter-clockwise: check_triangle first)
/// against the boundary. Points get small indices (exact equality), edges
/// become 64-bit keys, sorted: O(n log n) with no rational copied. Up to 64
/// points, a success is found on bit masks first (tiles_by_masks, the same
/// walk); `shortcut` false skips that (for its test).
template <class Point>
Tiling_result check_tiling(const std::vector<Basic_exact_triangle<Point>>& triangles,
                           const std::vector<Basic_boundary_segment<Point>>& boundary, bool shortcut = true) {
  using namespace check_tiling_detail;
  Tiling_result r;
  auto fail = [&](std::string why) {
    r.ok = false;
    r.why = std::move(why);
    return r;
  };
  static thread_local Tiling_scratch<Point> scratch;
  scratch.reset(triangles.size());
  Point_table<Point>& pts = scratch.pts;
  std::vector<std::uint64_t>& edges = scratch.edges;
  for (const auto& t : triangles) {
    std::array<std::uint32_t, 3> k{};
    for (std::size_t i = 0; i < 3; ++i) k[i] = std::uint32_t(pts.find(t.v[i], true));
    for (std::size_t i = 0; i < 3; ++i) edges.push_back(key(k[i], k[(i + 1) % 3]));
  }
  if (shortcut && pts.size() <= 64 && tiles_by_masks(pts, edges, boundary)) return r;
  std::sort(edges.begin(), edges.end());
  // A directed edge twice: two counter-clockwise triangles on the same side of it.
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i] == edges[i - 1])
      return fail("edge " + show(pts[int(edges[i] >> 32)]) + " -> " + show(pts[int(edges[i] & 0xffffffffu)]) +
                  " is used 2 times in the same direction (overlapping triangles)");
  // The triangles' boundary: edges whose reverse is absent, sorted by start point.
  std::vector<std::uint64_t>& rest = scratch.rest;
  for (std::uint64_t e : edges)
    if (!std::binary_search(edges.begin(), edges.end(), key(std::uint32_t(e & 0xffffffffu), std::uint32_t(e >> 32))))
      rest.push_back(e);
  std::vector<std::uint8_t>& used = scratch.used;
  used.assign(rest.size(), 0);
  std::size_t left = rest.size();
  // A region's boundary is a closed chain (each segment starts where the
  // one before ended): the end found for one segment is the start of the
  // next, looked up again only when the chain is broken.
  const Point* last_b = nullptr;
  int last_end = -1;
  for (const auto& s : boundary) {
    if (s.a == s.b) {  // nothing to cover; a fixed one must still be one edge
      if (!s.may_subdivide)
        return fail("fixed boundary segment " + show(s.a) + " -> " + show(s.b) + " is split into 0 edges");
      continue;
    }
    int at = last_b != nullptr && *last_b == s.a ? last_end : pts.find(s.a, false);
    const int end = pts.find(s.b, false);
    last_b = &s.b;
    last_end = end;
    int steps = 0;
    if (at < 0) return fail("boundary segment " + show(s.a) + " -> " + show(s.b) + " is not covered from " + show(s.a));
    while (at != end) {
      std::size_t found = rest.size();
      for (auto it = std::lower_bound(rest.begin(), rest.end(), key(std::uint32_t(at), 0));
           it != rest.end() && int(*it >> 32) == at; ++it) {
        const std::size_t j = std::size_t(it - rest.begin());
        if (used[j]) continue;
        const int wi = int(*it & 0xffffffffu);
        if (wi == end) {  // w = b: the tests below hold for it by themselves (collinear; b is not beyond b)
          found = j;
          break;
        }
        if (!steps_along(s, pts[at], pts[wi])) continue;
        found = j;
        break;
      }
      if (found == rest.size())
        return fail("boundary segment " + show(s.a) + " -> " + show(s.b) + " is not covered from " + show(pts[at]));
      used[found] = 1;
      --left;
      at = int(rest[found] & 0xffffffffu);
      ++steps;
    }
    if (!s.may_subdivide && steps != 1)
      return fail("fixed boundary segment " + show(s.a) + " -> " + show(s.b) + " is split into " +
                  std::to_string(steps) + " edges: a vertex lies on a quad side where the neighbour has none");
  }
  if (left != 0)
    for (std::size_t j = 0; j < rest.size(); ++j)
      if (!used[j])
        return fail("edge " + show(pts[int(rest[j] >> 32)]) + " -> " + show(pts[int(rest[j] & 0xffffffffu)]) +
                    " is on the triangles' boundary but not on the region's (gap or overlap)");
  return r;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
