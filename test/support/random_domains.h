// Deterministic random polygonal domains with holes, for tests.
//
// WHAT IT PRODUCES
//   random_domain(seed, options) returns a Raw_domain whose rings are
//   Role::outer or Role::hole (never unknown), labelled "ring r vertex i", and
//   whose coordinates are exact dyadic rationals. No hole points are emitted.
//   A domain has one outer ring with 0..max_holes holes, and sometimes a
//   second disjoint outer polygon (a multi-polygon) and/or an island (an
//   outer ring) inside a big hole. Holes may sit in either outer polygon.
//   Rings come in a random order (a hole may precede its outer ring), each in
//   a random orientation (clockwise or counter-clockwise, for outer rings and
//   holes alike) and with a random first vertex.
//
// HOW IT WORKS
//   1. A std::mt19937_64 is seeded with `seed`. Only its raw 64-bit output is
//      used: bounded integers come from our own rejection sampler
//      (Rng::uniform), never from std::uniform_int_distribution (whose
//      algorithm is implementation-defined), and there is no floating point
//      anywhere in the generator. The same seed and options therefore give
//      the same domain with every compiler and standard library.
//   2. Everything is built on the integer grid [0, 2^k]^2, k drawn from
//      [min_grid_bits, max_grid_bits] (default 6..8). Shapes are drawn in
//      random boxes: rectangles, rectangles with 45-degree chamfered corners,
//      diamonds (45-degree edges), orthogonal "histograms" (axis-parallel
//      edges, many reflex vertices), star-shaped polygons through random grid
//      points (general edges, reflex vertices) and triangles. Features are
//      then added to accepted rings: spikes (a thin triangle, tip angle
//      atan(1/L) or 2 atan(1/L), i.e. down to about 5 degrees, pointing
//      into or out of the domain) and extra vertices on lattice points of
//      edges (collinear consecutive vertices).
//   3. Every step (a new ring, a spike, an inserted vertex) is checked at once
//      with the exact brute-force test below, run on the integers, plus the
//      quality test (item QUALITY); a step that fails is undone and the next
//      draw of the same generator is tried, a bounded number of times
//      (max_attempts). If no outer ring is accepted, the outer box itself
//      (a rectangle, always valid) is used, so the generator always returns.
//   4. The accepted integer domain is mapped to world coordinates by
//      x = X / 2^d + ox / 2^e (same for y), d, e in [0, max_denominator_bits],
//      with a random integer offset ox in [-2^(k+1), 2^(k+1)] (only when
//      `translate` is set, and then in half of the domains). This map is a
//      positive scaling plus a translation, so it preserves every predicate.
//
// WHAT IT GUARANTEES (checked by test/test_random_domains.cpp for seeds 0..1999)
//   VALIDITY (exactly what is_valid_domain_bruteforce checks):
//   - at least one ring, each with >= 3 vertices, no vertex repeated anywhere;
//   - every ring is simple: non-adjacent edges do not meet, adjacent edges
//     meet only in their common vertex (no fold-back). Collinear consecutive
//     vertices (a straight angle) are allowed and do occur;
//   - rings are pairwise disjoint: no common point at all (no touching);
//   - nesting matches the roles: a ring inside an even number of other rings
//     is Role::outer, inside an odd number is Role::hole. Hence every hole is
//     strictly inside an outer ring and every island strictly inside a hole.
//   QUALITY (extra, keeps the domains cheap to mesh):
//   - total number of vertices <= max_vertices (default 40);
//   - coordinates: X, Y integers in [0, 2^k] before the dyadic map above;
//   - every angle between two consecutive edges is >= atan(1 / min_angle_cot)
//     (default cot 12, about 4.76 degrees), on both sides of the boundary;
//   - every vertex is at distance >= min_clearance grid units (default 1,
//     i.e. >= extent / 2^max_grid_bits in world units) from every edge that
//     is not incident to it or to one of its two neighbours (any ring).
//
// ALSO HERE
//   is_valid_domain_bruteforce(domain, why): the exact O(n^2) oracle (on
//   Rational), usable for any Raw_domain, including non-dyadic ones and ones
//   with Role::unknown rings or hole points. ring_depths, ring_orientation,
//   describe (one-line summary) and write_svg (picture for debugging).
#ifndef NONOBTUSE_TEST_SUPPORT_RANDOM_DOMAINS_H
#define NONOBTUSE_TEST_SUPPORT_RANDOM_DOMAINS_H

#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/input/raw_domain.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <numeric>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace test {

struct Random_domain_options {
  /// The integer grid is [0, 2^k]^2 with k drawn from [min_grid_bits, max_grid_bits] (clamped to [4, 20]).
  int min_grid_bits = 6;
  int max_grid_bits = 8;
  /// Holes drawn per domain: 0..max_holes (an island's big hole counts as one of them).
  int max_holes = 3;
  /// Bound on the total number of vertices (clamped to >= 4).
  std::size_t max_vertices = 40;
  /// World coordinates are X / 2^d (+ offset), d in [0, max_denominator_bits] (clamped to [0, 10]).
  int max_denominator_bits = 3;
  /// Sometimes translate by a dyadic offset (possibly negative).
  bool translate = true;
  /// Percent of domains with a second, disjoint outer polygon.
  int multi_polygon_percent = 20;
  /// Percent of domains that try a big hole with an island inside.
  int island_percent = 15;
  /// Percent chance, per ring, of trying spikes, and of trying collinear vertices.
  int spike_percent = 45;
  int collinear_percent = 40;
  /// Every angle between consecutive edges has tangent >= 1 / min_angle_cot (straight angles excepted).
  std::int64_t min_angle_cot = 12;
  /// Minimum vertex-to-non-neighbouring-edge distance, in grid units.
  std::int64_t min_clearance = 1;
  /// Draws per step before giving up on that step.
  int max_attempts = 40;
};

namespace detail {

using Int = std::int64_t;
using Role = Raw_ring::Role;

/// A point of the generator's integer grid.
struct Ipt {
  Int x = 0, y = 0;
  friend bool operator==(const Ipt& a, const Ipt& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Ipt& a, const Ipt& b) { return !(a == b); }
};

inline std::string point_string(const Ipt& p) {
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
}
inline std::string point_string(const Rational_point& p) { return to_string(p); }

/// Coordinate type of a point type (Int or Rational).
template <class P>
using Coord = decltype(P{}.x);

/// Sign of (b - a) x (c - a). Exact for Rational, and for Int while |coordinates| < 2^30.
template <class P>
int orient(const P& a, const P& b, const P& c) {
  using T = Coord<P>;
  const T d = T(b.x - a.x) * T(c.y - a.y) - T(b.y - a.y) * T(c.x - a.x);
  return (d > T(0)) - (d < T(0));
}

/// Sign of (b - a) . (c - a).
template <class P>
int dot_sign(const P& a, const P& b, const P& c) {
  using T = Coord<P>;
  const T d = T(b.x - a.x) * T(c.x - a.x) + T(b.y - a.y) * T(c.y - a.y);
  return (d > T(0)) - (d < T(0));
}

/// c lies in the axis box of a and b (used once c is known to be collinear with a, b).
template <class P>
bool in_box(const P& a, const P& b, const P& c) {
  return ((a.x <= c.x && c.x <= b.x) || (b.x <= c.x && c.x <= a.x)) &&
         ((a.y <= c.y && c.y <= b.y) || (b.y <= c.y && c.y <= a.y));
}

template <class P>
bool on_segment(const P& a, const P& b, const P& c) {
  return orient(a, b, c) == 0 && in_box(a, b, c);
}

/// Closed segments [a, b] and [c, d] have a common point.
template <class P>
bool segments_meet(const P& a, const P& b, const P& c, const P& d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d);
  const int o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && in_box(a, b, c)) || (o2 == 0 && in_box(a, b, d)) ||
         (o3 == 0 && in_box(c, d, a)) || (o4 == 0 && in_box(c, d, b));
}

/// q strictly inside the ring (q must not be on it): winding number != 0, exact.
template <class P>
bool strictly_inside(const std::vector<P>& ring, const P& q) {
  int wn = 0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const P& p = ring[i];
    const P& r = ring[(i + 1) % n];
    if (p.y <= q.y) {
      if (r.y > q.y && orient(p, r, q) > 0) ++wn;
    } else {
      if (r.y <= q.y && orient(p, r, q) < 0) --wn;
    }
  }
  return wn != 0;
}

template <class P>
bool on_ring(const std::vector<P>& ring, const P& q) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i)
    if (on_segment(ring[i], ring[(i + 1) % n], q)) return true;
  return false;
}

inline const char* role_name(Role r) {
  return r == Role::outer ? "outer" : r == Role::hole ? "hole" : "unknown";
}

/// Number of other rings containing each ring (valid once the rings are known disjoint).
template <class P>
std::vector<int> depths(const std::vector<std::vector<P>>& rings) {
  std::vector<int> depth(rings.size(), 0);
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (std::size_t s = 0; s < rings.size(); ++s)
      if (r != s && !rings[r].empty() && rings[s].size() >= 3 && strictly_inside(rings[s], rings[r][0]))
        ++depth[r];
  return depth;
}

/// The exact brute-force validity test shared by the oracle (P = Rational_point)
/// and the generator (P = Ipt). See VALIDITY at the top of the file.
template <class P>
bool check_rings(const std::vector<std::vector<P>>& rings, const std::vector<Role>& roles,
                 const std::vector<P>& hole_points, std::string* why) {
  auto fail = [why](const std::string& msg) {
    if (why) *why = msg;
    return false;
  };
  auto where = [](std::size_t r, std::size_t i) {
    return "ring " + std::to_string(r) + " vertex " + std::to_string(i);
  };
  if (rings.empty()) return fail("no rings");
  for (std::size_t r = 0; r < rings.size(); ++r)
    if (rings[r].size() < 3)
      return fail("ring " + std::to_string(r) + " has " + std::to_string(rings[r].size()) + " vertices (< 3)");

  // Flatten the vertices; every vertex is distinct from every other one.
  struct Vref { std::size_t r, i; };
  std::vector<Vref> verts;
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (std::size_t i = 0; i < rings[r].size(); ++i) verts.push_back({r, i});
  for (std::size_t a = 0; a < verts.size(); ++a)
    for (std::size_t b = a + 1; b < verts.size(); ++b)
      if (rings[verts[a].r][verts[a].i] == rings[verts[b].r][verts[b].i])
        return fail("duplicate vertex " + point_string(rings[verts[a].r][verts[a].i]) + ": " +
                    where(verts[a].r, verts[a].i) + " and " + where(verts[b].r, verts[b].i));

  // Adjacent edges meet only in their common vertex: no fold-back.
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto& R = rings[r];
    const std::size_t n = R.size();
    for (std::size_t i = 0; i < n; ++i) {
      const P& u = R[(i + n - 1) % n];
      const P& v = R[i];
      const P& w = R[(i + 1) % n];
      if (orient(u, v, w) == 0 && dot_sign(v, u, w) > 0)
        return fail("edges fold back at " + where(r, i) + " " + point_string(v));
    }
  }

  // All other pairs of edges are disjoint (closed segments), within a ring and across rings.
  struct Edge { std::size_t r, i; P a, b; Coord<P> x0, x1, y0, y1; };
  std::vector<Edge> edges;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto& R = rings[r];
    const std::size_t n = R.size();
    for (std::size_t i = 0; i < n; ++i) {
      const P& a = R[i];
      const P& b = R[(i + 1) % n];
      edges.push_back({r, i, a, b, std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y),
                       std::max(a.y, b.y)});
    }
  }
  for (std::size_t e = 0; e < edges.size(); ++e) {
    for (std::size_t f = e + 1; f < edges.size(); ++f) {
      const Edge& E = edges[e];
      const Edge& F = edges[f];
      if (E.r == F.r) {
        const std::size_t n = rings[E.r].size();
        if (F.i == E.i + 1 || (E.i == 0 && F.i == n - 1)) continue;  // adjacent: checked above
      }
      if (E.x1 < F.x0 || F.x1 < E.x0 || E.y1 < F.y0 || F.y1 < E.y0) continue;
      if (segments_meet(E.a, E.b, F.a, F.b)) {
        const std::string what = E.r == F.r ? "ring " + std::to_string(E.r) + " is not simple: "
                                            : "rings " + std::to_string(E.r) + " and " + std::to_string(F.r) +
                                                  " touch or cross: ";
        return fail(what + "edge " + where(E.r, E.i) + " " + point_string(E.a) + "-" + point_string(E.b) +
                    " meets edge " + where(F.r, F.i) + " " + point_string(F.a) + "-" + point_string(F.b));
      }
    }
  }

  // Nesting parity must match the declared roles.
  const std::vector<int> depth = depths(rings);
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const Role role = r < roles.size() ? roles[r] : Role::unknown;
    if (role == Role::unknown) continue;
    const bool want_even = role == Role::outer;
    if ((depth[r] % 2 == 0) != want_even)
      return fail("ring " + std::to_string(r) + " is declared " + role_name(role) + " but lies inside " +
                  std::to_string(depth[r]) + " other ring(s)" +
                  (role == Role::hole ? " (a hole must be inside an odd number)"
                                      : " (an outer ring must be inside an even number)"));
  }

  // Hole points: off every ring, in a region bounded by a hole (inside an even, positive number of rings).
  for (std::size_t h = 0; h < hole_points.size(); ++h) {
    const P& q = hole_points[h];
    int inside = 0;
    for (std::size_t r = 0; r < rings.size(); ++r) {
      if (on_ring(rings[r], q))
        return fail("hole point " + std::to_string(h) + " " + point_string(q) + " lies on ring " +
                    std::to_string(r));
      if (strictly_inside(rings[r], q)) ++inside;
    }
    if (inside == 0 || inside % 2 != 0)
      return fail("hole point " + std::to_string(h) + " " + point_string(q) + " is inside " +
                  std::to_string(inside) + " ring(s), not inside a hole");
  }
  return true;
}

/// Quality test of the generator (integers only): see QUALITY at the top of the file.
inline bool check_quality(const std::vector<std::vector<Ipt>>& rings, Int grid, Int min_angle_cot,
                          Int min_clearance) {
  using I128 = __int128;
  for (const auto& R : rings) {
    const std::size_t n = R.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Ipt& v = R[i];
      if (v.x < 0 || v.y < 0 || v.x > grid || v.y > grid) return false;
      const Ipt& u = R[(i + n - 1) % n];
      const Ipt& w = R[(i + 1) % n];
      const Int px = u.x - v.x, py = u.y - v.y, qx = w.x - v.x, qy = w.y - v.y;
      const I128 cr = I128(px) * qy - I128(py) * qx;
      const I128 dt = I128(px) * qx + I128(py) * qy;
      if (dt > 0 && I128(min_angle_cot) * (cr < 0 ? -cr : cr) < dt) return false;
    }
  }
  const I128 c2 = I128(min_clearance) * min_clearance;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const std::size_t n = rings[r].size();
    for (std::size_t i = 0; i < n; ++i) {
      const Ipt& p = rings[r][i];
      for (std::size_t s = 0; s < rings.size(); ++s) {
        const std::size_t m = rings[s].size();
        for (std::size_t j = 0; j < m; ++j) {
          const std::size_t j1 = (j + 1) % m;
          if (s == r) {
            auto near = [&](std::size_t k) { return k == i || k == (i + 1) % n || k == (i + n - 1) % n; };
            if (near(j) || near(j1)) continue;
          }
          const Ipt& a = rings[s][j];
          const Ipt& b = rings[s][j1];
          const I128 abx = b.x - a.x, aby = b.y - a.y, apx = p.x - a.x, apy = p.y - a.y;
          const I128 t = abx * apx + aby * apy;
          const I128 len2 = abx * abx + aby * aby;
          if (t <= 0) {
            if (apx * apx + apy * apy < c2) return false;
          } else if (t >= len2) {
            const I128 bpx = p.x - b.x, bpy = p.y - b.y;
            if (bpx * bpx + bpy * bpy < c2) return false;
          } else {
            const I128 cr = abx * apy - aby * apx;
            if (cr * cr < c2 * len2) return false;
          }
        }
      }
    }
  }
  return true;
}

/// Bounded integers from the raw output of std::mt19937_64 (fully specified by the standard).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [lo, hi] (lo <= hi), by rejection: identical on every platform.
  Int uniform(Int lo, Int hi) {
    if (hi <= lo) return lo;
    const std::uint64_t range = std::uint64_t(hi) - std::uint64_t(lo) + 1;  // 0 means 2^64
    std::uint64_t x = engine_();
    if (range == 0) return Int(x);
    const std::uint64_t threshold = (std::uint64_t(0) - range) % range;  // 2^64 mod range
    while (x < threshold) x = engine_();
    return Int(std::uint64_t(lo) + x % range);
  }
  bool percent(int p) { return uniform(0, 99) < p; }
  bool coin() { return uniform(0, 1) == 1; }

 private:
  std::mt19937_64 engine_;
};

struct Box {
  Int x0, y0, x1, y1;
  Int w() const { return x1 - x0; }
  Int h() const { return y1 - y0; }
};

class Generator {
 public:
  Generator(std::uint64_t seed, const Random_domain_options& opt) : rng_(seed), opt_(opt) {
    min_bits_ = std::clamp(opt.min_grid_bits, 4, 20);
    max_bits_ = std::clamp(opt.max_grid_bits, min_bits_, 20);
    max_vertices_ = std::max<std::size_t>(opt.max_vertices, 4);
    attempts_ = std::max(opt.max_attempts, 1);
    cot_ = std::max<Int>(opt.min_angle_cot, 1);
    clearance_ = std::max<Int>(opt.min_clearance, 0);
  }

  Raw_domain run(std::uint64_t seed) {
    bits_ = int(rng_.uniform(min_bits_, max_bits_));
    N_ = Int(1) << bits_;
    build();
    return to_raw(seed);
  }

 private:
  // ----- state -----
  Rng rng_;
  Random_domain_options opt_;
  int min_bits_ = 6, max_bits_ = 8, bits_ = 6, attempts_ = 40;
  std::size_t max_vertices_ = 40;
  Int cot_ = 12, clearance_ = 1, N_ = 64;
  std::vector<std::vector<Ipt>> rings_;
  std::vector<Role> roles_;

  std::size_t total() const {
    std::size_t t = 0;
    for (const auto& r : rings_) t += r.size();
    return t;
  }
  std::size_t budget() const { return max_vertices_ - std::min(max_vertices_, total()); }

  bool valid() const {
    return check_rings<Ipt>(rings_, roles_, {}, nullptr) && check_quality(rings_, N_, cot_, clearance_);
  }

  // ----- shapes (all in the closed box b, counter-clockwise before randomisation) -----
  Box sub_box(const Box& region, Int min_side, Int max_side) {
    const Int w = rng_.uniform(std::min(min_side, region.w()), std::min(max_side, region.w()));
    const Int h = rng_.uniform(std::min(min_side, region.h()), std::min(max_side, region.h()));
    const Int x0 = rng_.uniform(region.x0, region.x1 - w);
    const Int y0 = rng_.uniform(region.y0, region.y1 - h);
    return {x0, y0, x0 + w, y0 + h};
  }

  static std::vector<Ipt> rect(const Box& b) {
    return {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
  }

  std::vector<Ipt> chamfered(const Box& b) {
    const Int cmax = std::max<Int>(0, std::min(b.w(), b.h()) / 2 - 1);
    Int c[4];
    for (Int& ci : c) ci = rng_.percent(70) ? rng_.uniform(1, std::max<Int>(1, cmax)) : 0;
    if (cmax == 0) c[0] = c[1] = c[2] = c[3] = 0;
    std::vector<Ipt> out;
    auto add = [&out](Int x, Int y) {
      if (out.empty() || out.back() != Ipt{x, y}) out.push_back({x, y});
    };
    add(b.x0 + c[0], b.y0);
    add(b.x1 - c[1], b.y0);
    add(b.x1, b.y0 + c[1]);
    add(b.x1, b.y1 - c[2]);
    add(b.x1 - c[2], b.y1);
    add(b.x0 + c[3], b.y1);
    add(b.x0, b.y1 - c[3]);
    add(b.x0, b.y0 + c[0]);
    if (out.size() > 1 && out.front() == out.back()) out.pop_back();
    return out;
  }

  std::vector<Ipt> diamond(const Box& b) {
    const Int cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
    Int rx = std::min(cx - b.x0, b.x1 - cx), ry = std::min(cy - b.y0, b.y1 - cy);
    if (rng_.percent(70)) rx = ry = std::min(rx, ry);  // 45-degree edges
    return {{cx, cy - ry}, {cx + rx, cy}, {cx, cy + ry}, {cx - rx, cy}};
  }

  std::vector<Ipt> histogram(const Box& box, std::size_t max_v) {
    // Columns standing on one side of the box, adjacent heights distinct: 2 m + 2
    // vertices, axis-parallel edges, reflex vertices. Drawn in a local frame, then
    // maybe transposed and mirrored into the box (exact integer maps).
    const bool transpose = rng_.coin();
    const Int W = transpose ? box.h() : box.w(), H = transpose ? box.w() : box.h();
    Int m = rng_.uniform(2, 5);
    while (m > 1 && std::size_t(2 * m + 2) > max_v) --m;
    if (m < 2 || W < 2 * m || H < 4) return {};
    std::vector<Int> xs{0};
    for (Int j = 1; j < m; ++j) xs.push_back(rng_.uniform(1, W - 1));
    xs.push_back(W);
    std::sort(xs.begin(), xs.end());
    if (std::adjacent_find(xs.begin(), xs.end()) != xs.end()) return {};
    std::vector<Int> hs;
    for (Int j = 0; j < m; ++j) {
      Int h = rng_.uniform(std::max<Int>(1, H / 4), H);
      if (!hs.empty() && h == hs.back()) h = h == H ? h - 1 : h + 1;
      hs.push_back(h);
    }
    std::vector<Ipt> out{{0, 0}, {W, 0}};
    for (Int j = m - 1; j >= 0; --j) {
      out.push_back({xs[std::size_t(j) + 1], hs[std::size_t(j)]});
      out.push_back({xs[std::size_t(j)], hs[std::size_t(j)]});
    }
    const bool flip_x = rng_.coin(), flip_y = rng_.coin();
    for (Ipt& p : out) {
      Ipt q = transpose ? Ipt{p.y, p.x} : p;
      if (flip_x) q.x = box.w() - q.x;
      if (flip_y) q.y = box.h() - q.y;
      p = {box.x0 + q.x, box.y0 + q.y};
    }
    return out;
  }

  std::vector<Ipt> star(const Box& b, std::size_t max_v) {
    // Random grid points sorted by angle around the box centre (exactly, with cross products).
    const Int m = rng_.uniform(3, Int(std::min<std::size_t>(10, max_v)));
    const Ipt c{(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2};
    std::vector<Ipt> pts;
    for (Int j = 0; j < m; ++j) {
      const Ipt p{rng_.uniform(b.x0, b.x1), rng_.uniform(b.y0, b.y1)};
      if (p != c) pts.push_back(p);
    }
    auto half = [&c](const Ipt& p) { return (p.y > c.y || (p.y == c.y && p.x > c.x)) ? 0 : 1; };
    std::sort(pts.begin(), pts.end(), [&](const Ipt& p, const Ipt& q) {
      const int hp = half(p), hq = half(q);
      if (hp != hq) return hp < hq;
      const int o = orient(c, p, q);
      if (o != 0) return o > 0;
      return std::abs(p.x - c.x) + std::abs(p.y - c.y) < std::abs(q.x - c.x) + std::abs(q.y - c.y);
    });
    // Keep one point per direction from the centre.
    std::vector<Ipt> out;
    for (const Ipt& p : pts) {
      if (!out.empty() && half(out.back()) == half(p) && orient(c, out.back(), p) == 0) continue;
      out.push_back(p);
    }
    return out;
  }

  std::vector<Ipt> triangle(const Box& b) {
    std::vector<Ipt> out;
    for (int j = 0; j < 3; ++j) out.push_back({rng_.uniform(b.x0, b.x1), rng_.uniform(b.y0, b.y1)});
    return out;
  }

  /// One random shape in box b with at most max_v vertices; kinds weighted for outer rings or holes.
  std::vector<Ipt> shape(const Box& b, std::size_t max_v, bool for_hole) {
    const Int roll = rng_.uniform(0, 99);
    std::vector<Ipt> out;
    if (for_hole) {
      if (roll < 20) out = rect(b);
      else if (roll < 40) out = diamond(b);
      else if (roll < 55) out = chamfered(b);
      else if (roll < 70) out = triangle(b);
      else if (roll < 85) out = star(b, max_v);
      else out = histogram(b, max_v);
    } else {
      if (roll < 35) out = star(b, max_v);
      else if (roll < 55) out = histogram(b, max_v);
      else if (roll < 75) out = chamfered(b);
      else if (roll < 85) out = rect(b);
      else if (roll < 95) out = diamond(b);
      else out = triangle(b);
    }
    if (out.size() < 3 || out.size() > max_v) return {};
    if (rng_.coin()) std::reverse(out.begin(), out.end());
    std::rotate(out.begin(), out.begin() + rng_.uniform(0, Int(out.size()) - 1), out.end());
    return out;
  }

  /// Tries up to attempts_ shapes in random sub-boxes of region; keeps the first valid one.
  bool add_ring(const Box& region, Int min_side, Int max_side, Role role, bool for_hole) {
    for (int a = 0; a < attempts_; ++a) {
      if (budget() < 3) return false;
      const Box b = sub_box(region, min_side, max_side);
      std::vector<Ipt> s = shape(b, budget(), for_hole);
      if (s.empty()) continue;
      rings_.push_back(std::move(s));
      roles_.push_back(role);
      if (valid()) return true;
      rings_.pop_back();
      roles_.pop_back();
    }
    return false;
  }

  // ----- features -----
  /// Edge i of ring r as origin a, primitive lattice step s and number of steps g.
  struct Lattice_edge { Ipt a, s; Int g; };
  Lattice_edge lattice_edge(std::size_t r, std::size_t i) const {
    const auto& R = rings_[r];
    const Ipt a = R[i], b = R[(i + 1) % R.size()];
    const Int dx = b.x - a.x, dy = b.y - a.y;
    const Int g = std::gcd(std::abs(dx), std::abs(dy));
    return {a, {dx / g, dy / g}, g};
  }

  /// Replaces a -> b by a -> u -> tip -> w -> b, u and w on the edge; tip angle atan(1/L) or 2 atan(1/L).
  bool try_spike(std::size_t r) {
    if (budget() < 3) return false;
    auto& R = rings_[r];
    const std::size_t n = R.size();
    const std::size_t start = std::size_t(rng_.uniform(0, Int(n) - 1));
    const bool symmetric = rng_.coin();
    const Int step = symmetric ? 2 : 1;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = (start + k) % n;
      const Lattice_edge e = lattice_edge(r, i);
      if (e.g < step + 2) continue;
      const Int t = rng_.uniform(1, e.g - 1 - step);
      const Int L = symmetric ? rng_.uniform(2, 22) : rng_.uniform(2, 11);
      const Int side = rng_.coin() ? 1 : -1;
      const Ipt nrm{-e.s.y * side, e.s.x * side};
      const Ipt u{e.a.x + t * e.s.x, e.a.y + t * e.s.y};
      const Ipt w{u.x + step * e.s.x, u.y + step * e.s.y};
      const Ipt foot = symmetric ? Ipt{u.x + e.s.x, u.y + e.s.y} : u;
      const Ipt tip{foot.x + L * nrm.x, foot.y + L * nrm.y};
      const std::vector<Ipt> backup = R;
      R.insert(R.begin() + std::ptrdiff_t(i + 1), {u, tip, w});
      if (valid()) return true;
      R = backup;
      return false;  // one draw per call; the caller retries
    }
    return false;
  }

  /// Inserts 1..3 vertices on lattice points inside an edge (collinear consecutive vertices).
  bool try_collinear(std::size_t r) {
    if (budget() < 1) return false;
    auto& R = rings_[r];
    const std::size_t n = R.size();
    const std::size_t start = std::size_t(rng_.uniform(0, Int(n) - 1));
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = (start + k) % n;
      const Lattice_edge e = lattice_edge(r, i);
      if (e.g < 2) continue;
      const Int count = std::min<Int>({rng_.uniform(1, 3), e.g - 1, Int(budget())});
      std::vector<Int> ts;
      for (Int j = 0; j < count; ++j) ts.push_back(rng_.uniform(1, e.g - 1));
      std::sort(ts.begin(), ts.end());
      ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
      std::vector<Ipt> add;
      for (Int t : ts) add.push_back({e.a.x + t * e.s.x, e.a.y + t * e.s.y});
      const std::vector<Ipt> backup = R;
      R.insert(R.begin() + std::ptrdiff_t(i + 1), add.begin(), add.end());
      if (valid()) return true;
      R = backup;
      return false;
    }
    return false;
  }

  void decorate(std::size_t r) {
    if (rng_.percent(opt_.spike_percent)) {
      const Int want = rng_.uniform(1, 2);
      Int got = 0;
      for (int a = 0; a < attempts_ / 4 + 1 && got < want; ++a) got += try_spike(r) ? 1 : 0;
    }
    if (rng_.percent(opt_.collinear_percent)) {
      for (int a = 0; a < 4; ++a)
        if (try_collinear(r)) break;
    }
  }

  static Box bbox(const std::vector<Ipt>& R) {
    Box b{R[0].x, R[0].y, R[0].x, R[0].y};
    for (const Ipt& p : R) {
      b.x0 = std::min(b.x0, p.x);
      b.y0 = std::min(b.y0, p.y);
      b.x1 = std::max(b.x1, p.x);
      b.y1 = std::max(b.y1, p.y);
    }
    return b;
  }

  // ----- the domain -----
  void build() {
    const Int margin = N_ / 16;
    const bool multi = rng_.percent(opt_.multi_polygon_percent);
    std::vector<Box> regions;
    if (multi) {
      const Int mid = N_ / 2, gap = std::max<Int>(2, N_ / 32);
      if (rng_.coin()) {
        regions.push_back({margin, margin, mid - gap, N_ - margin});
        regions.push_back({mid + gap, margin, N_ - margin, N_ - margin});
      } else {
        regions.push_back({margin, margin, N_ - margin, mid - gap});
        regions.push_back({margin, mid + gap, N_ - margin, N_ - margin});
      }
    } else {
      regions.push_back({margin, margin, N_ - margin, N_ - margin});
    }

    // Outer rings: big boxes of their region; fall back to the box itself (always valid).
    std::vector<std::size_t> outers;
    for (const Box& region : regions) {
      const Int side = std::min(region.w(), region.h());
      if (add_ring(region, side * 3 / 5, side, Role::outer, false)) {
        outers.push_back(rings_.size() - 1);
      } else if (outers.empty()) {
        rings_.push_back(rect(region));
        roles_.push_back(Role::outer);
        if (!valid()) {  // cannot happen; keep the guarantee anyway
          rings_.back() = {{0, 0}, {N_, 0}, {N_, N_}, {0, N_}};
        }
        outers.push_back(rings_.size() - 1);
      }
    }
    for (std::size_t r : outers) decorate(r);

    // Holes, maybe starting with a big one holding an island.
    const Int holes = rng_.uniform(0, std::max(0, opt_.max_holes));
    Int made = 0;
    if (holes > 0 && rng_.percent(opt_.island_percent)) {
      const std::size_t o = outers[std::size_t(rng_.uniform(0, Int(outers.size()) - 1))];
      const Box ob = bbox(rings_[o]);
      const Box inner{ob.x0 + ob.w() / 8, ob.y0 + ob.h() / 8, ob.x1 - ob.w() / 8, ob.y1 - ob.h() / 8};
      const Int side = std::min(inner.w(), inner.h());
      ++made;
      if (side >= 8 && add_ring(inner, side / 2, side, Role::hole, true)) {
        const std::size_t h = rings_.size() - 1;
        const Box hb = bbox(rings_[h]);
        const Box hin{hb.x0 + 1, hb.y0 + 1, hb.x1 - 1, hb.y1 - 1};
        const Int hs = std::min(hin.w(), hin.h());
        if (hs >= 3 && add_ring(hin, std::max<Int>(2, hs / 3), hs, Role::outer, false)) {
          decorate(rings_.size() - 1);
        }
      }
    }
    for (; made < holes; ++made) {
      const std::size_t o = outers[std::size_t(rng_.uniform(0, Int(outers.size()) - 1))];
      const Box ob = bbox(rings_[o]);
      const Int side = std::min(ob.w(), ob.h());
      if (side < 6) continue;
      if (add_ring(ob, 3, std::max<Int>(3, side / 3), Role::hole, true)) decorate(rings_.size() - 1);
    }
  }

  Raw_domain to_raw(std::uint64_t seed) {
    // Random ring order (Fisher-Yates with our own draws).
    std::vector<std::size_t> order(rings_.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    for (std::size_t i = order.size(); i > 1; --i)
      std::swap(order[i - 1], order[std::size_t(rng_.uniform(0, Int(i) - 1))]);

    const int max_den = std::clamp(opt_.max_denominator_bits, 0, 10);
    const int d = int(rng_.uniform(0, max_den));
    Rational ox(0), oy(0);
    if (opt_.translate && rng_.coin()) {
      const int e = int(rng_.uniform(0, max_den));
      const Rational pe(long(1) << e);
      ox = Rational(long(rng_.uniform(-2 * N_, 2 * N_))) / pe;
      oy = Rational(long(rng_.uniform(-2 * N_, 2 * N_))) / pe;
    }
    const Rational scale(long(1) << d);

    Raw_domain out;
    out.source = "random_domain(seed=" + std::to_string(seed) + ")";
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto& R = rings_[order[k]];
      Raw_ring ring;
      ring.role = roles_[order[k]];
      for (std::size_t i = 0; i < R.size(); ++i) {
        ring.points.push_back({Rational(long(R[i].x)) / scale + ox, Rational(long(R[i].y)) / scale + oy});
        ring.labels.push_back("ring " + std::to_string(k) + " vertex " + std::to_string(i));
      }
      out.rings.push_back(std::move(ring));
    }
    return out;
  }
};

}  // namespace detail

/// A random valid domain, a pure function of (seed, opt): see the top of this file.
inline Raw_domain random_domain(std::uint64_t seed, const Random_domain_options& opt = {}) {
  detail::Generator g(seed, opt);
  return g.run(seed);
}

/// Exact O(n^2) validity oracle for any Raw_domain (see VALIDITY at the top of the file).
/// Rings with Role::unknown take whatever role their nesting gives. On failure,
/// `why` (if not null) receives a one-line reason.
inline bool is_valid_domain_bruteforce(const Raw_domain& d, std::string* why = nullptr) {
  std::vector<std::vector<Rational_point>> rings;
  std::vector<Raw_ring::Role> roles;
  for (const Raw_ring& r : d.rings) {
    rings.push_back(r.points);
    roles.push_back(r.role);
  }
  return detail::check_rings(rings, roles, d.hole_points, why);
}

/// For each ring, the number of other rings containing it (meaningful for valid domains:
/// even = outer, odd = hole).
inline std::vector<int> ring_depths(const Raw_domain& d) {
  std::vector<std::vector<Rational_point>> rings;
  for (const Raw_ring& r : d.rings) rings.push_back(r.points);
  return detail::depths(rings);
}

/// +1 counter-clockwise, -1 clockwise, 0 degenerate (exact sign of the shoelace area).
inline int ring_orientation(const Raw_ring& r) {
  Rational a2(0);
  const std::size_t n = r.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Rational_point& p = r.points[i];
    const Rational_point& q = r.points[(i + 1) % n];
    a2 += p.x * q.y - p.y * q.x;
  }
  return (a2 > 0) - (a2 < 0);
}

/// One line: source, ring counts by role and orientation, vertices, bounding box.
inline std::string describe(const Raw_domain& d) {
  std::ostringstream os;
  os << (d.source.empty() ? std::string("<domain>") : d.source) << ": " << d.rings.size() << " ring(s)";
  std::size_t verts = 0, outers = 0, holes = 0;
  for (const Raw_ring& r : d.rings) {
    verts += r.points.size();
    outers += r.role == Raw_ring::Role::outer;
    holes += r.role == Raw_ring::Role::hole;
  }
  os << " (" << outers << " outer, " << holes << " hole";
  if (outers + holes < d.rings.size()) os << ", " << d.rings.size() - outers - holes << " unknown";
  os << "), " << verts << " vertices [";
  for (std::size_t k = 0; k < d.rings.size(); ++k) {
    const Raw_ring& r = d.rings[k];
    const int o = ring_orientation(r);
    os << (k ? " " : "") << detail::role_name(r.role) << ":" << r.points.size() << (o > 0 ? "ccw" : o < 0 ? "cw" : "flat");
  }
  os << "]";
  if (!d.hole_points.empty()) os << ", " << d.hole_points.size() << " hole point(s)";
  bool first = true;
  Rational x0, y0, x1, y1;
  for (const Raw_ring& r : d.rings)
    for (const Rational_point& p : r.points) {
      if (first) { x0 = x1 = p.x; y0 = y1 = p.y; first = false; }
      x0 = std::min(x0, p.x); x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y); y1 = std::max(y1, p.y);
    }
  if (!first) os << ", bbox [" << to_string(x0) << ", " << to_string(x1) << "] x [" << to_string(y0) << ", " << to_string(y1) << "]";
  return os.str();
}

/// Debug picture: the domain filled (even-odd rule), outer rings blue, holes red,
/// vertices as dots, the first vertex of each ring larger and its first edge thicker
/// (shows the orientation). Doubles are used here for drawing only.
inline void write_svg(const Raw_domain& d, std::ostream& os) {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
  bool first = true;
  for (const Raw_ring& r : d.rings)
    for (const Rational_point& p : r.points) {
      const double x = CGAL::to_double(p.x), y = CGAL::to_double(p.y);
      if (first) { x0 = x1 = x; y0 = y1 = y; first = false; }
      x0 = std::min(x0, x); x1 = std::max(x1, x);
      y0 = std::min(y0, y); y1 = std::max(y1, y);
    }
  const double ext = std::max({x1 - x0, y1 - y0, 1e-9});
  const double m = 0.05 * ext, sw = ext / 400, pr = ext / 250;
  const double W = 600, H = 600 * (y1 - y0 + 2 * m) / (x1 - x0 + 2 * m);
  auto X = [&](const Rational& v) { return CGAL::to_double(v) - x0 + m; };
  auto Y = [&](const Rational& v) { return y1 + m - CGAL::to_double(v); };  // y up
  std::ostringstream title;
  title << describe(d);
  std::string t = title.str();
  std::string esc;
  for (char c : t) esc += c == '<' ? std::string("&lt;") : c == '>' ? std::string("&gt;") : c == '&' ? std::string("&amp;") : std::string(1, c);
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H + 24 << "\" viewBox=\"0 "
     << -0.04 * ext << " " << (x1 - x0 + 2 * m) << " " << (y1 - y0 + 2 * m) + 0.04 * ext << "\">\n";
  os << "<rect x=\"0\" y=\"" << -0.04 * ext << "\" width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << "<text x=\"" << m / 4 << "\" y=\"" << -0.01 * ext << "\" font-size=\"" << ext / 60 << "\" font-family=\"monospace\">" << esc << "</text>\n";
  os << "<path fill-rule=\"evenodd\" fill=\"#cfe3f7\" stroke=\"none\" d=\"";
  for (const Raw_ring& r : d.rings) {
    for (std::size_t i = 0; i < r.points.size(); ++i)
      os << (i ? " L " : "M ") << X(r.points[i].x) << " " << Y(r.points[i].y);
    os << " Z ";
  }
  os << "\"/>\n";
  for (const Raw_ring& r : d.rings) {
    const char* col = r.role == Raw_ring::Role::hole ? "#c0392b" : r.role == Raw_ring::Role::outer ? "#1f4e9c" : "#555555";
    os << "<polygon fill=\"none\" stroke=\"" << col << "\" stroke-width=\"" << sw << "\" points=\"";
    for (const Rational_point& p : r.points) os << X(p.x) << "," << Y(p.y) << " ";
    os << "\"/>\n";
    if (r.points.size() >= 2)
      os << "<line x1=\"" << X(r.points[0].x) << "\" y1=\"" << Y(r.points[0].y) << "\" x2=\"" << X(r.points[1].x)
         << "\" y2=\"" << Y(r.points[1].y) << "\" stroke=\"" << col << "\" stroke-width=\"" << 3 * sw << "\"/>\n";
    for (std::size_t i = 0; i < r.points.size(); ++i)
      os << "<circle cx=\"" << X(r.points[i].x) << "\" cy=\"" << Y(r.points[i].y) << "\" r=\"" << (i ? pr : 2.5 * pr)
         << "\" fill=\"" << col << "\"/>\n";
  }
  os << "</svg>\n";
}

}  // namespace test
}  // namespace nonobtuse

#endif
