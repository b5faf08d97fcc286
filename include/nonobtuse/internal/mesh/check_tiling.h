// Exact tiling check: do counter-clockwise triangles tile a region exactly?
//
// Every directed triangle edge is cancelled against its reverse. What remains
// must run along the region's boundary segments, in their direction (region
// on the LEFT), covering each exactly once. A segment marked fixed (a quad
// side between required points) must remain as one single edge; a free one
// (an input edge, where Steiner points are allowed) may be a chain of
// collinear edges. With all triangles counter-clockwise this is equivalent to
// winding number one inside the region and zero outside: no gap, no overlap,
// no hanging vertex (a T-junction leaves uncancelled pieces).
#ifndef NONOBTUSE_INTERNAL_MESH_CHECK_TILING_H
#define NONOBTUSE_INTERNAL_MESH_CHECK_TILING_H

#include <nonobtuse/internal/mesh/exact_triangle.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace nonobtuse {

struct Boundary_segment {
  Rational_point a, b;       ///< the region lies to the left of a -> b
  bool may_subdivide = true; ///< false: no vertex may lie inside it
};

struct Tiling_result {
  bool ok = true;
  std::string why;
  explicit operator bool() const { return ok; }
};

namespace internal {

struct Point_less {
  bool operator()(const Rational_point& p, const Rational_point& q) const {
    if (p.x != q.x) return p.x < q.x;
    return p.y < q.y;
  }
};

inline std::string show(const Rational_point& p) { return to_string(p); }

/// Checks `triangles` (which must all be counter-clockwise: check_triangle first)
/// against the boundary. O(n log n).
inline Tiling_result check_tiling(const std::vector<Exact_triangle>& triangles,
                                  const std::vector<Boundary_segment>& boundary) {
  Tiling_result r;
  using Edge = std::pair<Rational_point, Rational_point>;
  struct Edge_less {
    bool operator()(const Edge& a, const Edge& b) const {
      Point_less l;
      if (l(a.first, b.first)) return true;
      if (l(b.first, a.first)) return false;
      return l(a.second, b.second);
    }
  };
  std::map<Edge, int, Edge_less> count;
  for (const auto& t : triangles)
    for (int i = 0; i < 3; ++i) {
      const Rational_point& u = t.v[std::size_t(i)];
      const Rational_point& v = t.v[std::size_t((i + 1) % 3)];
      auto rev = count.find({v, u});
      if (rev != count.end()) {
        if (--rev->second == 0) count.erase(rev);
      } else {
        ++count[{u, v}];
      }
    }
  // Remaining edges by start point.
  std::multimap<Rational_point, Rational_point, Point_less> out;
  for (const auto& [e, n] : count) {
    if (n != 1) {
      r.ok = false;
      r.why = "edge " + show(e.first) + " -> " + show(e.second) + " is used " + std::to_string(n) +
              " times in the same direction (overlapping triangles)";
      return r;
    }
    out.insert({e.first, e.second});
  }
  for (const auto& s : boundary) {
    Rational_point at = s.a;
    int steps = 0;
    while (at != s.b) {
      auto range = out.equal_range(at);
      auto found = out.end();
      for (auto it = range.first; it != range.second; ++it) {
        const Rational_point& w = it->second;
        // w must lie on the segment, strictly beyond `at` towards b.
        if (cross(s.a, s.b, w) != 0) continue;
        if (dot(at, w, s.b) <= 0 && w != s.b) continue;
        if (dot(w, at, s.b) > 0) continue;  // beyond b
        found = it;
        break;
      }
      if (found == out.end()) {
        r.ok = false;
        r.why = "boundary segment " + show(s.a) + " -> " + show(s.b) + " is not covered from " + show(at);
        return r;
      }
      at = found->second;
      out.erase(found);
      ++steps;
    }
    if (!s.may_subdivide && steps != 1) {
      r.ok = false;
      r.why = "fixed boundary segment " + show(s.a) + " -> " + show(s.b) + " is split into " + std::to_string(steps) +
              " edges: a vertex lies on a quad side where the neighbour has none";
      return r;
    }
  }
  if (!out.empty()) {
    r.ok = false;
    r.why = "edge " + show(out.begin()->first) + " -> " + show(out.begin()->second) +
            " is on the triangles' boundary but not on the region's (gap or overlap)";
  }
  return r;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
