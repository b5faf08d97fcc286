// Exact O(n log n) validation of the input rings on the integer grid, and
// their nesting.
//
// One Shamos-Hoey sweep (stop at the first bad pair) does both. Why it is
// enough, in the degenerate cases too:
// - The sweep is lexicographic (x, then y): a vertical line turned by an
//   infinitesimal angle. No segment is then vertical, a vertical segment is
//   swept bottom to top, and "above a segment" is the left side of it directed
//   from its lexicographically smaller end: orientation tests only, exact in
//   __int128, no y-at-x computation at all.
// - Duplicate vertices are rejected first, so events are distinct points and
//   every point is the endpoint of exactly two segments, consecutive in one
//   ring. Then two segments may meet only at their shared endpoint, and a
//   pair conflicts iff segment_contact() says touch, cross or overlap.
// - Let q be the lexicographically first bad point. If q is not a vertex, the
//   segments through q cross properly there and two of them are neighbours in
//   the status after the last event before q: they were tested when they became
//   neighbours. If q is a vertex, either a segment has q in its interior (found
//   by locating q in the status, which is still ordered at q) or the two edges
//   at q leave it in the same direction (tested at q). Until q, the status
//   order is consistent, so std::set is never fed an inconsistent comparator.
// - Nesting: when a ring's lexicographically smallest vertex v is reached, the
//   segment t directly below v says it: if the region just above t is inside
//   t's ring R, R is v's parent; otherwise v is in the region around R, and
//   R's parent is v's parent (R started before v, so it is known).
#ifndef NONOBTUSE_INTERNAL_INPUT_VALIDATE_RINGS_H
#define NONOBTUSE_INTERNAL_INPUT_VALIDATE_RINGS_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/input/segment_contact.h>

#include <algorithm>
#include <climits>
#include <cstddef>
#include <functional>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace nonobtuse::internal {

struct Ring_nesting {
  std::vector<int> parent;  ///< index of the ring directly enclosing ring i, or -1
  std::vector<int> depth;   ///< 0 = inside no ring (outer); odd = hole, even = outer
};

/// `describe(ring, vertex)` names a vertex in messages, e.g. "vertex 17 (line 23) at (0.1, 2)".
using Vertex_describer = std::function<std::string(std::size_t ring, std::size_t vertex)>;
/// `place(p)` names a point given in grid units (a crossing may be rational), e.g. "(4, 4)" in the
/// file's coordinates; without one, messages name grid points (the grid is all the validator knows).
using Place_describer = std::function<std::string(const Rational_point& grid_units)>;

namespace ring_validation {

struct Sweep_segment {
  Grid_point left, right;  ///< lexicographic order: the sweep meets `left` first
  int ring, vertex;        ///< the edge from `vertex` to `vertex + 1` (cyclically) of `ring`
  bool forward;            ///< `left` is `vertex`: the ring runs along it left to right
};

/// Bottom-to-top order of the segments on the (turned) sweep line. Exact for any two
/// segments on it that do not meet except at a common left endpoint, which is all the
/// sweep ever compares before it stops. Also locates a point (heterogeneous lookup).
struct Below {
  using is_transparent = void;
  const std::vector<Sweep_segment>* segments;

  bool operator()(int s, int t) const {
    if (s == t) return false;
    const Sweep_segment& a = (*segments)[s];
    const Sweep_segment& b = (*segments)[t];
    int o;  // > 0: a below b. Test the later-starting one against the other's line.
    if (a.left == b.left) {
      o = orientation(a.left, a.right, b.right);
    } else if (b.left < a.left) {
      o = -orientation(b.left, b.right, a.left);
      if (o == 0) o = -orientation(b.left, b.right, a.right);
    } else {
      o = orientation(a.left, a.right, b.left);
      if (o == 0) o = orientation(a.left, a.right, b.right);
    }
    return o != 0 ? o > 0 : s < t;  // the tie only happens on pairs already known to be bad
  }
  bool operator()(int s, Grid_point p) const {
    const Sweep_segment& a = (*segments)[s];
    return orientation(a.left, a.right, p) > 0;
  }
  bool operator()(Grid_point p, int s) const {
    const Sweep_segment& a = (*segments)[s];
    return orientation(a.left, a.right, p) < 0;
  }
};

class Ring_validator {
 public:
  Ring_validator(const std::vector<std::vector<Grid_point>>& rings, const Vertex_describer& describe,
                 const Place_describer& place, bool names_give_places)
      : rings_(rings), describe_(describe), place_(place), names_give_places_(names_give_places) {}

  Ring_nesting run() {
    check_rings();
    build_segments();
    return sweep(sorted_distinct_vertices());
  }

 private:
  using Status = std::set<int, Below>;

  struct Vertex_ref {
    Grid_point p;
    int ring, vertex;
  };

  int ring_size(int r) const { return int(rings_[r].size()); }
  int next(int r, int i) const { return i + 1 == ring_size(r) ? 0 : i + 1; }
  std::string name(int r, int i) const { return describe_(std::size_t(r), std::size_t(i)); }
  std::string ring_name(int r) const { return "ring " + std::to_string(r); }
  std::string place(const Rational_point& p) const { return place_ ? place_(p) : grid_place(p); }
  std::string place(Grid_point p) const {
    return place_ ? place_(Rational_point{Rational(p.x), Rational(p.y)}) : grid_place(p);
  }
  /// ", (x, y)" after a vertex's name, unless the name says where the vertex is already.
  std::string vertex_place(Grid_point p) const { return names_give_places_ ? std::string() : ", " + place(p); }
  std::string segment_name(int s) const {
    const Sweep_segment& g = segments_[s];
    return "segment from " + name(g.ring, g.vertex) + " to " + name(g.ring, next(g.ring, g.vertex));
  }

  void check_rings() const {
    std::size_t total = 0;
    for (std::size_t r = 0; r < rings_.size(); ++r) {
      if (rings_[r].size() < 3)
        throw Domain_error(ring_name(int(r)) + " has fewer than 3 vertices (" + std::to_string(rings_[r].size()) +
                           "); a ring needs at least 3");
      total += rings_[r].size();
    }
    if (total >= std::size_t(INT_MAX) || rings_.size() >= std::size_t(INT_MAX))
      throw Domain_error("too many vertices (" + std::to_string(total) + ") for ring validation");
    for (int r = 0; r < int(rings_.size()); ++r) {
      for (int i = 0; i < ring_size(r); ++i) {
        const Grid_point p = rings_[r][i];
        if (p.x < 0 || p.x > grid_size || p.y < 0 || p.y > grid_size)
          throw Domain_error(ring_name(r) + ": " + name(r, i) + " is off the grid [0, 2^62]^2");
        if (p == rings_[r][next(r, i)])
          throw Domain_error(
              ring_name(r) + " has a zero-length edge from " + name(r, i) + " to " + name(r, next(r, i)) +
              " (both at " + place(p) + ")" +
              (next(r, i) == 0 ? "; is the first vertex repeated at the end? Rings are closed implicitly" : ""));
      }
    }
  }

  void build_segments() {
    offset_.assign(rings_.size() + 1, 0);
    for (std::size_t r = 0; r < rings_.size(); ++r) offset_[r + 1] = offset_[r] + int(rings_[r].size());
    segments_.reserve(std::size_t(offset_.back()));
    for (int r = 0; r < int(rings_.size()); ++r)
      for (int i = 0; i < ring_size(r); ++i) {
        const Grid_point p = rings_[r][i], q = rings_[r][next(r, i)];
        segments_.push_back(p < q ? Sweep_segment{p, q, r, i, true} : Sweep_segment{q, p, r, i, false});
      }
  }

  std::vector<Vertex_ref> sorted_distinct_vertices() const {
    std::vector<Vertex_ref> v;
    v.reserve(segments_.size());
    for (int r = 0; r < int(rings_.size()); ++r)
      for (int i = 0; i < ring_size(r); ++i) v.push_back({rings_[r][i], r, i});
    // Merge sort: introsort hits its heap-sort fallback on the angularly ordered input of stars.
    std::stable_sort(v.begin(), v.end(), [](const Vertex_ref& a, const Vertex_ref& b) {
      if (a.p != b.p) return a.p < b.p;
      return a.ring != b.ring ? a.ring < b.ring : a.vertex < b.vertex;
    });
    for (std::size_t k = 1; k < v.size(); ++k) {
      if (v[k].p != v[k - 1].p) continue;
      const Vertex_ref &a = v[k - 1], &b = v[k];
      const std::string who = a.ring == b.ring
                                  ? ring_name(a.ring) + " touches itself"
                                  : "rings " + std::to_string(a.ring) + " and " + std::to_string(b.ring) + " touch";
      throw Domain_error(who + ": duplicate vertex: " + name(a.ring, a.vertex) + " of " + ring_name(a.ring) + " and " +
                         name(b.ring, b.vertex) + " of " + ring_name(b.ring) + " are at the same point, " + place(a.p));
    }
    return v;
  }

  // Endpoint k of segment_contact(first, second): 0, 1 of `first` and 2, 3 of `second`, in ring order.
  std::string endpoint_name(int first, int second, int k) const {
    const Sweep_segment& g = segments_[k < 2 ? first : second];
    return name(g.ring, k % 2 == 0 ? g.vertex : next(g.ring, g.vertex));
  }
  Grid_point endpoint(int first, int second, int k) const {
    const Sweep_segment& g = segments_[k < 2 ? first : second];
    return rings_[g.ring][k % 2 == 0 ? g.vertex : next(g.ring, g.vertex)];
  }

  /// Throws if segments s and t meet anywhere but at a shared endpoint.
  void check_pair(int s, int t) const {
    const Sweep_segment* a = &segments_[s];
    const Sweep_segment* b = &segments_[t];
    if (b->ring < a->ring || (b->ring == a->ring && b->vertex < a->vertex)) {
      std::swap(s, t);
      std::swap(a, b);
    }
    const Grid_point p[4] = {endpoint(s, t, 0), endpoint(s, t, 1), endpoint(s, t, 2), endpoint(s, t, 3)};
    const Segment_contact c = segment_contact(p[0], p[1], p[2], p[3]);
    if (c.kind == Contact_kind::none || c.kind == Contact_kind::shared_endpoint) return;
    if (c.kind == Contact_kind::touch) {
      // If the touching vertex's other edge runs along the touched segment, the overlap says more.
      const int k = c.touching_endpoint, own = k < 2 ? s : t, touched = k < 2 ? t : s;
      const Sweep_segment& g = segments_[own];
      const int n = ring_size(g.ring);
      const int other = offset_[g.ring] + (k % 2 == 0 ? (g.vertex + n - 1) % n : next(g.ring, g.vertex));
      const Sweep_segment& h = segments_[touched];
      if (segment_contact(segments_[other].left, segments_[other].right, h.left, h.right).kind == Contact_kind::overlap)
        check_pair(other, touched);
    }

    const bool cross = c.kind == Contact_kind::cross;
    const bool consecutive =
        a->ring == b->ring && (next(a->ring, a->vertex) == b->vertex || next(b->ring, b->vertex) == a->vertex);
    std::string msg;
    if (consecutive) msg = ring_name(a->ring) + " folds back on itself: consecutive ";
    else if (a->ring == b->ring) msg = ring_name(a->ring) + (cross ? " crosses itself: " : " touches itself: ");
    else
      msg = "rings " + std::to_string(a->ring) + " and " + std::to_string(b->ring) + (cross ? " cross: " : " touch: ");
    msg += segment_name(s) + " and " + segment_name(t);
    if (cross) {
      msg += " cross at " + place(line_intersection(p[0], p[1], p[2], p[3]));
    } else if (c.kind == Contact_kind::touch) {
      const int k = c.touching_endpoint;
      msg += " touch at " + endpoint_name(s, t, k) + vertex_place(p[k]) + ", which lies inside the " +
             (k < 2 ? "second" : "first") + " segment";
    } else {
      msg += " overlap (collinear) from " + endpoint_name(s, t, c.overlap_from) + vertex_place(p[c.overlap_from]) +
             ", to " + endpoint_name(s, t, c.overlap_to) + vertex_place(p[c.overlap_to]);
    }
    throw Domain_error(msg);
  }

  /// The vertex whose edges include `edge` lies inside segment t.
  [[noreturn]] void report_vertex_inside(int t, int edge) const {
    check_pair(t, edge);
    throw std::logic_error("validate_rings: a vertex inside a segment was not reported");
  }

  Ring_nesting sweep(const std::vector<Vertex_ref>& events) const {
    const int n_rings = int(rings_.size());
    Ring_nesting nesting{std::vector<int>(std::size_t(n_rings), -1), std::vector<int>(std::size_t(n_rings), 0)};
    std::vector<char> seen(std::size_t(n_rings), 0), ccw(std::size_t(n_rings), 0);
    Status status(Below{&segments_});

    for (const Vertex_ref& e : events) {
      const int r = e.ring, n = ring_size(r);
      const int before = offset_[r] + (e.vertex + n - 1) % n;  // edge (vertex - 1, vertex)
      const int after = offset_[r] + e.vertex;                 // edge (vertex, vertex + 1)
      int starting[2], n_start = 0;
      for (int s : {before, after})
        if (segments_[s].left == e.p) starting[n_start++] = s;

      // The segments through e.p must be exactly the edges of e ending here.
      // One search, then a short walk: lower_bound leaves only "p below *it" to test.
      std::pair<Status::iterator, Status::iterator> through{status.lower_bound(e.p), {}};
      int n_through = 0;
      for (through.second = through.first; through.second != status.end() && !status.key_comp()(e.p, *through.second);
           ++through.second, ++n_through)
        if (*through.second != before && *through.second != after) report_vertex_inside(*through.second, after);
      if (n_through != 2 - n_start) throw std::logic_error("validate_rings: sweep status out of order");

      if (n_start == 2) {
        check_pair(before, after);  // leaving e.p in the same direction
        if (!status.key_comp()(starting[0], starting[1])) std::swap(starting[0], starting[1]);
      }
      if (!seen[std::size_t(r)]) {  // e.p is the ring's smallest vertex, hence convex
        seen[std::size_t(r)] = 1;
        const Grid_point prev = rings_[r][std::size_t((e.vertex + n - 1) % n)];
        ccw[std::size_t(r)] = orientation(prev, e.p, rings_[r][std::size_t(next(r, e.vertex))]) > 0;
        if (through.first != status.begin()) {
          const Sweep_segment& t = segments_[*std::prev(through.first)];
          const bool inside_t_ring = t.forward == bool(ccw[std::size_t(t.ring)]);
          const int parent = inside_t_ring ? t.ring : nesting.parent[std::size_t(t.ring)];
          nesting.parent[std::size_t(r)] = parent;
          nesting.depth[std::size_t(r)] = parent < 0 ? 0 : nesting.depth[std::size_t(parent)] + 1;
        }
      }

      const auto above = status.erase(through.first, through.second);
      if (n_start == 0) {
        if (above != status.begin() && above != status.end()) check_pair(*std::prev(above), *above);
        continue;
      }
      const auto lowest = status.insert(above, starting[0]);
      const auto highest = n_start == 2 ? status.insert(above, starting[1]) : lowest;
      if (lowest != status.begin()) check_pair(*std::prev(lowest), *lowest);
      if (std::next(highest) != status.end()) check_pair(*highest, *std::next(highest));
    }
    return nesting;
  }

  const std::vector<std::vector<Grid_point>>& rings_;
  const Vertex_describer& describe_;
  const Place_describer& place_;
  const bool names_give_places_;
  std::vector<int> offset_;  ///< segment id of edge (ring r, vertex i) is offset_[r] + i
  std::vector<Sweep_segment> segments_;
};

}  // namespace ring_validation

/// Checks that the closed rings (last point not repeated, any orientation) are simple and
/// pairwise disjoint: at least 3 vertices each, no zero-length edge, no two vertices at the
/// same point, no two segments meeting except consecutive ones at their shared endpoint
/// (consecutive collinear vertices are fine; folding back is not). Throws Domain_error
/// naming the ring(s) (0-based indices), the segments via `describe` and the place, else
/// returns the nesting. O(n log n), exact; coordinates must lie in [0, 2^62]. Places in
/// messages go through `place` (grid units in, the user's coordinates out) when given;
/// `names_give_places`: `describe` already says where each vertex is (so a touching or
/// overlapping vertex is not followed by its place a second time).
inline Ring_nesting validate_rings(const std::vector<std::vector<Grid_point>>& rings, const Vertex_describer& describe,
                                   const Place_describer& place = {}, bool names_give_places = false) {
  return ring_validation::Ring_validator(rings, describe, place, names_give_places).run();
}

}  // namespace nonobtuse::internal

#endif
