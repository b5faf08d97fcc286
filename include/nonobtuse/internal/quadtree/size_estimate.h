// A cheap estimate of the balanced quadtree's number of leaves, from the
// input alone, made before the tree is built so that an input whose tree
// cannot fit is refused at once (Resource_limits). Not a bound: paper
// section 7 gives none that is useful (Lemmas 4 and 5 bound the depth, not
// the size). It adds three parts, each what the paper says drives the size:
//
// * vertex depth (Lemma 4's b): every vertex of depth k needs the chain of
//   quads above it split down to level k. The distinct cells of all chains
//   are counted exactly (vertices close together share their upper cells);
//   the balance ripple grows each split into about `balance_factor` more
//   leaves (section 8: balance is 64-70% of all splits on the shared domains).
// * acute angles (Lemma 5): the two edges of an interior angle theta below
//   90 degrees that straddles no axis must be separated by quads of width
//   about theta r at distance r, about 1/theta quads per halving of r, from
//   the vertex's own quad (of level k, its depth; inside it the two arms are
//   a two-edge case) out to the shorter edge.
// * a size bound (--max-size, level l): area / s^2 + 3 perimeter / s leaves
//   of side s = 2^-l, the in-domain ones plus the boundary and the exterior
//   siblings along the edges.
//
// Not counted: narrow gaps between non-adjacent edges (Lemma 4's smallest
// feature f'), which need a pairwise search; the guard during the build
// (Quadtree_2 counts its leaves) catches what the estimate misses.
#ifndef NONOBTUSE_INTERNAL_QUADTREE_SIZE_ESTIMATE_H
#define NONOBTUSE_INTERNAL_QUADTREE_SIZE_ESTIMATE_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Resource_limits.h>
#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/input/grid_domain.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace nonobtuse {

struct Quadtree_size_estimate {
  double vertex_leaves = 0;  ///< vertex chains and their balance ripple
  double angle_leaves = 0;   ///< quads separating the arms of acute angles
  double size_leaves = 0;    ///< the size bound's level, if any
  double total() const { return vertex_leaves + angle_leaves + size_leaves; }
  /// The part that dominates, in words (the vertex with the sharpest angle, the level).
  std::string main_cause;
};

namespace internal {

/// Leaves of the ripple per vertex-condition split (fitted on the shared
/// domains: the vertex-only tree's leaves times this is within a factor of
/// two of the balanced tree; doc/quadtree.md).
constexpr double balance_factor = 3.0;

/// Level at which a grid coordinate is a quad corner.
inline int coordinate_depth(std::int64_t c) {
  if (c == 0) return 0;
  int tz = 0;
  while (((c >> tz) & 1) == 0) ++tz;
  return grid_bits - std::min(tz, grid_bits);
}

/// The number of distinct cells (level, ix, iy) of the chains above the
/// vertices: a vertex of depth k has the cells of levels 0 .. k-1 that hold
/// it (a coordinate on the root's upper or right side in the last cell). In
/// Morton order the vertices in one cell of any level are consecutive, so
/// each vertex adds only the levels of its chain below the deepest cell it
/// shares with the vertices before it: a sort instead of a hash set of every
/// chain's cells (which was a tenth of afroeurasia's quadtree build, twice
/// in a mesher run).
inline double vertex_chain_cells(const Grid_domain& g) {
  struct Chain {
    std::uint64_t x, y;  // clamped below 2^grid_bits: the cell of a level is a prefix
    int depth;
  };
  const std::uint64_t top = (std::uint64_t(1) << grid_bits) - 1;
  std::vector<Chain> chains;
  for (const Grid_ring& r : g.rings)
    for (const Grid_point& p : r.points) {
      const int k = std::max(coordinate_depth(p.x), coordinate_depth(p.y));
      if (k > 0) chains.push_back({std::min(std::uint64_t(p.x), top), std::min(std::uint64_t(p.y), top), k});
    }
  // Is the highest set bit of a below that of b?
  const auto msb_below = [](std::uint64_t a, std::uint64_t b) { return a < b && a < (a ^ b); };
  std::sort(chains.begin(), chains.end(), [&](const Chain& a, const Chain& b) {
    return msb_below(a.x ^ b.x, a.y ^ b.y) ? a.y < b.y : a.x < b.x;
  });
  const auto bit_length = [](std::uint64_t v) {
    int n = 0;
    for (; v != 0; v >>= 1) ++n;
    return n;
  };
  double cells = 0;
  int counted = 0;  // the levels 0 .. counted-1 of the current vertex's chain are counted
  for (std::size_t i = 0; i < chains.size(); ++i) {
    if (i > 0) {
      // The levels 0 .. shared at which the vertex and the one before lie in one cell.
      const int shared = grid_bits - std::max(bit_length(chains[i].x ^ chains[i - 1].x),
                                              bit_length(chains[i].y ^ chains[i - 1].y));
      counted = std::min(counted, shared + 1);
    }
    if (chains[i].depth > counted) {
      cells += chains[i].depth - counted;
      counted = chains[i].depth;
    }
  }
  return cells;
}

/// `size_level`: the level a size bound refines every in-domain quad to (0: none).
inline Quadtree_size_estimate estimate_quadtree_size(const Grid_domain& g, int size_level = 0) {
  Quadtree_size_estimate est;
  // Vertex chains: the distinct cells (level, ix, iy) above every vertex.
  const double splits = vertex_chain_cells(g);
  est.vertex_leaves = (1 + 3 * splits) * balance_factor;

  // Acute angles that straddle no axis (Lemma 5), in doubles: an estimate.
  double worst_angle = 10;
  std::string worst_vertex;
  for (const Grid_ring& r : g.rings) {
    const std::size_t n = r.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Grid_point& v = r.points[i];
      const Grid_point& next = r.points[(i + 1) % n];
      const Grid_point& prev = r.points[(i + n - 1) % n];
      const double ax = double(next.x - v.x), ay = double(next.y - v.y);
      const double bx = double(prev.x - v.x), by = double(prev.y - v.y);
      // Domain on the left of v -> next: the interior runs counter-clockwise from a to b.
      double theta = std::atan2(ax * by - ay * bx, ax * bx + ay * by);
      if (theta <= 0) theta += 2 * M_PI;
      if (!(theta < M_PI / 2)) continue;
      // An arm along a grid line lies on quad sides, never properly inside
      // a quad: the other arm alone meets the quads of the cone (no edge condition).
      if (ax == 0 || ay == 0 || bx == 0 || by == 0) continue;
      const double a0 = std::atan2(ay, ax);
      bool straddles = false;
      for (int axis = 0; axis < 4; ++axis) {
        double d = axis * M_PI / 2 - a0;
        while (d < 0) d += 2 * M_PI;
        while (d >= 2 * M_PI) d -= 2 * M_PI;
        straddles |= d > 0 && d < theta;
      }
      if (straddles) continue;
      const int k = std::max(coordinate_depth(v.x), coordinate_depth(v.y));
      const double arm = std::min(std::hypot(ax, ay), std::hypot(bx, by));
      // Within the quad that has v at its corner (level k at most) the two
      // arms are a two-edge case (Definition 1) and cost nothing; beyond it
      // the arms share quads until those are about as narrow as the cone.
      const double own = std::ldexp(1.0, grid_bits - std::max(k, 1));
      if (!(arm > own)) continue;
      const double halvings = std::log2(arm / own);
      est.angle_leaves += 2 / std::max(theta, 1e-300) * halvings;
      if (theta < worst_angle) {
        worst_angle = theta;
        worst_vertex = r.labels.empty() ? std::to_string(i) : r.labels[i];
      }
    }
  }

  if (size_level > 0) {
    double area = 0, perimeter = 0;
    for (const Grid_ring& r : g.rings) {
      const std::size_t n = r.points.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Grid_point &p = r.points[i], &q = r.points[(i + 1) % n];
        area += (double(p.x) * double(q.y) - double(q.x) * double(p.y)) / 2;
        perimeter += std::hypot(double(q.x - p.x), double(q.y - p.y));
      }
    }
    const double s = std::ldexp(1.0, grid_bits - size_level);
    est.size_leaves = std::abs(area) / (s * s) + 3 * perimeter / s;
  }

  std::ostringstream why;
  why.precision(3);
  if (est.size_leaves >= est.vertex_leaves && est.size_leaves >= est.angle_leaves)
    why << "mostly the size bound (every in-domain quad down to level " << size_level << ")";
  else if (est.angle_leaves >= est.vertex_leaves)
    why << "mostly the acute angle of " << worst_angle << " radians at " << worst_vertex
        << " (Lemma 5: about 1/angle quads per halving of the distance to it)";
  else why << "mostly the vertex depths (deepest " << g.vertex_depth << ", Lemma 4)";
  est.main_cause = why.str();
  return est;
}

/// "3.2e+08": leaf counts in messages.
inline std::string leaves_in_words(double x) {
  if (x < 1e6) return std::to_string(std::int64_t(std::llround(x)));
  std::ostringstream os;
  os.precision(3);
  os << x;
  return os.str();
}

/// Throws Leaf_limit_error, naming the estimate and the limit, if the
/// estimated tree is above the limit. Nothing has been built yet.
inline void refuse_if_above_limit(const Quadtree_size_estimate& est, const Resource_limits& lim) {
  if (!(est.total() > double(lim.leaf_limit()))) return;
  throw Leaf_limit_error("the quadtree would have about " + leaves_in_words(est.total()) +
                         " leaves (estimated from the input before building: " + leaves_in_words(est.vertex_leaves) +
                         " from vertex depth, " + leaves_in_words(est.angle_leaves) + " from acute angles, " +
                         leaves_in_words(est.size_leaves) + " from the size bound; " + est.main_cause +
                         "), above the " + lim.describe());
}

}  // namespace internal
}  // namespace nonobtuse

#endif
