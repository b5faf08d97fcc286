// Doubles for floating-point formats: every vertex of an Exact_mesh_2 gets a
// pair of doubles, chosen so that as few triangles as a small local search
// can manage become clockwise, flat or obtuse.
//
// Candidates (Rounding_options::width = w, default 1)
//   A coordinate that is exactly a double keeps it (so a vertex whose two
//   coordinates are doubles does not move). A coordinate r that is not a
//   double has 2w candidates: the w largest doubles below r and the w
//   smallest doubles above r (w = 1: the two doubles bracketing r, one of them
//   the nearest). A vertex's candidates are the pairs: at most (2w)^2. So
//   fewer than w doubles lie strictly between r and the chosen coordinate
//   (w = 1: none; the error is below one ulp).
//   Candidates are ranked by their exact Euclidean distance to the exact
//   vertex, ties by coordinate rank, the round-to-nearest-even double of
//   each coordinate first; the first candidate is therefore the plain
//   nearest rounding (internal::nearest_double of each coordinate). The
//   distances are compared in fixed-width integers from the vertex's stored
//   form, rationals only for GMP points (rounding_candidates.h).
//
// Verdict of a rounded triangle
//   good = counter-clockwise with positive area and no obtuse angle, decided
//   with CGAL::Epick's orientation_2 and angle_2 on the doubles: these are
//   exact (filtered, exact fallback) on double input. No epsilon. A triangle
//   of grid vertices that are exactly doubles (they never move) is decided
//   on their grid integers instead, the same verdict without conversions;
//   the final count re-decides only triangles with a vertex that moved.
//
// Greedy
//   Every vertex starts at its nearest pair. The non-double vertices of the
//   bad triangles are queued. A sweep visits the queued vertices in index
//   order; a visit scores each candidate by the number of bad triangles
//   incident to the vertex with the vertex there (its neighbours where they
//   are), and takes the first candidate in rank order with score 0, else the
//   lowest score, nearest first. When a vertex moves, the non-double
//   vertices of its triangles are queued for the next sweep. A move never
//   increases the number of bad triangles, and a move at equal score goes to
//   a nearer candidate, so (bad triangles, sum of ranks) decreases strictly
//   with every move and the greedy stops by itself; max_sweeps only bounds
//   the time. Adjacency (vertex -> triangles) is built once in flat arrays;
//   a sweep costs O(queued vertices x candidates x degree), and the two full
//   counts (nearest, final) O(triangles).
//
// Threads (Rounding_options::threads): the conversions, the two counts and
// a sweep's visits run on all of them; the moves are made in queue order on
// one, and a visit whose inputs a move of this sweep changed is made again
// then (see the sweep below), so xy, every count and the number of sweeps
// are those of one thread, for any number.
//
// Guarantee: none. The result is never worse than nearest rounding
// (bad <= bad_nearest), but a triangle can stay bad whichever candidates its
// vertices take (for instance a right angle at a vertex whose legs, rounded,
// cannot stay perpendicular), and a simultaneous move of two neighbours is
// not searched.
//
// doubles_of(mesh, storage): the doubles writers use. mesh.rounded_vertices
// when it holds one pair per vertex (Quadtree_mesher_2 fills it), otherwise
// round_to_doubles(mesh).xy computed into `storage`.
#ifndef NONOBTUSE_INTERNAL_MESH_ROUND_TO_DOUBLES_H
#define NONOBTUSE_INTERNAL_MESH_ROUND_TO_DOUBLES_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/mesh/classify_mesh_triangle.h>
#include <nonobtuse/internal/mesh/double_conversion.h>
#include <nonobtuse/internal/huge_pages.h>
#include <nonobtuse/internal/mesh/parallel_chunks.h>
#include <nonobtuse/internal/mesh/rounding_candidates.h>
#include <nonobtuse/internal/geometry/integer_triangle.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace nonobtuse {
namespace internal {

struct Rounding_options {
  int width = 1;        ///< candidates per non-double coordinate: `width` doubles on each side of it
  int max_sweeps = 64;  ///< bound on the sweeps (the greedy stops by itself; see above)
  /// Fill Double_rounding::nearest (16 bytes a vertex more). Without it the
  /// nearest pairs are xy except at the vertices in moved_nearest.
  bool keep_nearest = true;
  /// Threads for the per-vertex conversions and the per-triangle counts
  /// (parallel_chunks.h); the result is the same for any number.
  unsigned threads = 1;
};

struct Double_rounding {
  std::vector<std::array<double, 2>> xy;  ///< one pair per mesh vertex
  std::size_t non_double_vertices = 0;    ///< vertices with a coordinate that is not a double
  std::size_t bad_nearest = 0;  ///< triangles not CCW, flat or obtuse with every coordinate rounded to nearest
  std::size_t bad = 0;          ///< the same with xy (never more than bad_nearest)
  std::size_t moved = 0;        ///< vertices whose xy is not the nearest pair
  Vertex_doubles nearest;       ///< the nearest doubles of every vertex, and which vertices are exactly doubles (keep_nearest)
  /// The vertices whose xy is not the nearest pair, ascending, with their nearest pairs.
  std::vector<std::pair<std::uint32_t, std::array<double, 2>>> moved_nearest;
  int sweeps = 0;               ///< sweeps the greedy ran
};

namespace round_to_doubles_detail {

using Point = CGAL::Epick::Point_2;

/// Items per task of the parallel loops: a task's bookkeeping is noise
/// beside 2^14 triangles or vertices.
constexpr std::size_t chunk_items = std::size_t(1) << 14;

/// Calls work(begin, end, task) over [0, n) in chunks of `chunk` items on `threads` threads.
template <class Work>
void for_chunks(std::size_t n, unsigned threads, Work&& work, std::size_t chunk = chunk_items) {
  const std::size_t tasks = (n + chunk - 1) / chunk;
  run_tasks(
      tasks, threads,
      [&](std::size_t t) {
        work(t * chunk, std::min(n, (t + 1) * chunk), t);
        return true;
      },
      [](std::size_t) {});
}

/// Queued vertices per task of a sweep's parallel visits: a visit costs
/// thousands of instructions, and a sweep late in the greedy has few.
constexpr std::size_t visit_chunk = 256;

/// Counter-clockwise, positive area, no angle above 90 degrees: exact on
/// doubles. First in 128-bit integers (integer_triangle.h), which decides the
/// right angles where Epick's filter fails and falls back to rationals.
inline bool good(const Integer_triangle_classes& k) {
  return k.orientation > 0 && k.angle[0] <= 0 && k.angle[1] <= 0 && k.angle[2] <= 0;
}
inline bool good(const Point& a, const Point& b, const Point& c) {
  Integer_triangle t;
  if (to_integer_triangle({a.x(), a.y(), b.x(), b.y(), c.x(), c.y()}, t)) return good(classes_of(t));
  if (CGAL::orientation(a, b, c) != CGAL::LEFT_TURN) return false;
  return CGAL::angle(c, a, b) != CGAL::OBTUSE && CGAL::angle(a, b, c) != CGAL::OBTUSE &&
         CGAL::angle(b, c, a) != CGAL::OBTUSE;
}

}  // namespace round_to_doubles_detail

/// See the top of this file.
inline Double_rounding round_to_doubles(const Exact_mesh_2& m, const Rounding_options& opt = {}) {
  using namespace round_to_doubles_detail;
  const std::size_t nv = m.vertices.size(), nt = m.triangles.size();
  const int width = std::max(1, opt.width);
  Double_rounding out;
  resize_on_huge_pages(out.xy, nv);
  if (opt.keep_nearest) out.nearest.exact.resize(nv);
  std::vector<std::uint8_t> free_mask(nv, 0);  // bit k: coordinate k is not a double
  {
    std::vector<std::size_t> non_double((nv + chunk_items - 1) / chunk_items, 0);  // per task
    for_chunks(nv, opt.threads, [&](std::size_t b, std::size_t e, std::size_t task) {
      Double_converter conv;  // (one MPFR variable reused for every coordinate of the chunk)
      std::size_t count = 0;  // (stored once: the tasks' slots share cache lines)
      for (std::size_t i = b; i < e; ++i) {
        // From the stored form, in integers (double_conversion.h).
        const auto [cx, cy] = vertex_double_coordinates(m.vertices, i, conv);
        out.xy[i] = {cx.nearest, cy.nearest};
        free_mask[i] = std::uint8_t((cx.exact ? 0 : 1) | (cy.exact ? 0 : 2));
        count += free_mask[i] != 0;
        if (opt.keep_nearest) out.nearest.exact[i] = free_mask[i] == 0;
      }
      non_double[task] = count;
    });
    for (std::size_t c : non_double) out.non_double_vertices += c;
  }
  // out.xy starts as the nearest pairs; the nearest pairs themselves are
  // copied out only at the end (a second array of 16 bytes a vertex during
  // the sweeps otherwise), from out.xy and the vertices that moved.
  auto point = [&](std::uint32_t v) { return Point(out.xy[v][0], out.xy[v][1]); };
  // `memo`: the classes of grid triangles by shape (each task its own), or none.
  auto triangle_good = [&](std::size_t t, Grid_classes_memo* memo) {
    const auto& f = m.triangles[t];
    // Vertices that are exactly their doubles never move, and grid ones
    // decide in their integers (the frame keeps the classes): no conversion.
    Integer_triangle it;
    if ((free_mask[f[0]] | free_mask[f[1]] | free_mask[f[2]]) == 0 && grid_integer_triangle(m.vertices, f, it))
      return good(memo ? memo->get(it, [](const Integer_triangle& shape) { return classes_of(shape); }) : classes_of(it));
    return good(point(f[0]), point(f[1]), point(f[2]));
  };

  // Vertex -> triangles, flat (CSR), for the non-double vertices only: only
  // they are ever moved, so only their triangles are rescored (a mesh of
  // mostly grid vertices needs a small part of 3 entries a triangle).
  // 32-bit offsets (3 per triangle): half the memory of size_t; a mesh too
  // big for them (over 1.4 billion triangles) is refused rather than wrapped.
  if (3 * std::uint64_t(nt) >= std::uint64_t(std::numeric_limits<std::uint32_t>::max()))
    throw std::length_error("round_to_doubles: too many triangles for 32-bit offsets");
  // Filled backwards from each vertex's end, so `first` ends up at the
  // starts without a second offset array.
  std::vector<std::uint32_t> first(nv + 1, 0);
  for (const auto& f : m.triangles)
    for (std::uint32_t v : f) first[v + 1] += free_mask[v] != 0;
  for (std::size_t i = 0; i < nv; ++i) first[i + 1] += first[i];
  std::vector<std::uint32_t> incident(first[nv]);
  for (std::size_t t = nt; t-- > 0;)
    for (std::uint32_t v : m.triangles[t])
      if (free_mask[v]) incident[--first[v + 1]] = std::uint32_t(t);
  // first[v + 1] now holds v's start: shift them down by one.
  for (std::size_t i = 0; i < nv; ++i) first[i] = first[i + 1];
  first[nv] = std::uint32_t(incident.size());

  // bit 0: queued; bit 1: moved at some time (in `touched`); bit 2: moved in this sweep (in `moved_now`)
  std::vector<std::uint8_t> queued(nv, 0);
  std::vector<std::uint32_t> queue, next, touched;
  std::vector<bool> bad_at_nearest(nt, false);  // for the final count: 1 bit a triangle
  {
    // The bad triangles of each chunk found in parallel, then taken in
    // triangle order, as one loop would.
    std::vector<std::vector<std::uint32_t>> bad_of_chunk((nt + chunk_items - 1) / chunk_items);
    for_chunks(nt, opt.threads, [&](std::size_t b, std::size_t e, std::size_t task) {
      Grid_classes_memo memo;
      std::vector<std::uint32_t> bad;  // (moved in once: the tasks' vectors share cache lines)
      for (std::size_t t = b; t < e; ++t)
        if (!triangle_good(t, &memo)) bad.push_back(std::uint32_t(t));
      bad_of_chunk[task] = std::move(bad);
    });
    for (const auto& bad : bad_of_chunk)
      for (std::uint32_t t : bad) {
        ++out.bad_nearest;
        bad_at_nearest[t] = true;
        for (std::uint32_t v : m.triangles[t])
          if (free_mask[v] && !queued[v]) queued[v] = 1, queue.push_back(v);
      }
  }

  // Bad triangles around v with v at p (its neighbours where they are),
  // stopping once `limit` is reached. Reads out.xy but never writes it, so
  // visits can run side by side.
  auto score = [&](std::uint32_t v, const Double_pair& p, std::size_t limit) {
    auto at = [&](std::uint32_t u) { return u == v ? Point(p[0], p[1]) : point(u); };
    std::size_t bad = 0;
    for (std::size_t k = first[v]; k < first[v + 1] && bad < limit; ++k) {
      const auto& f = m.triangles[incident[k]];
      bad += !good(at(f[0]), at(f[1]), at(f[2]));
    }
    return bad;
  };
  // A visit: the pair v takes (see the top of this file). It reads only the
  // stored vertex v and the doubles of the other vertices of v's triangles.
  struct Visit_scratch {
    Double_converter conv;
    Candidate_scratch candidates;
    std::vector<Double_pair> ranked;
  };
  auto visit = [&](std::uint32_t v, Visit_scratch& scratch) {
    // A vertex that never moved (bit 1 of queued) is still at its nearest
    // pair; the conversion is needed for the others, and for the candidates.
    std::array<Double_coordinate, 2> k;
    const bool converted = (queued[v] & 2) != 0;
    if (converted) k = vertex_double_coordinates(m.vertices, v, scratch.conv);
    Double_pair best = converted ? Double_pair{k[0].nearest, k[1].nearest} : out.xy[v];
    std::size_t best_score = score(v, best, std::numeric_limits<std::size_t>::max());
    if (best_score > 0) {
      if (!converted) k = vertex_double_coordinates(m.vertices, v, scratch.conv);
      // Every candidate, by exact distance to the vertex (rounding_candidates.h); the first is `best`.
      rank_candidates(m.vertices, v, k, free_mask[v], width, scratch.candidates, scratch.ranked);
      for (std::size_t c = 1; c < scratch.ranked.size() && best_score > 0; ++c) {
        const std::size_t s = score(v, scratch.ranked[c], best_score);
        if (s < best_score) best_score = s, best = scratch.ranked[c];
      }
    }
    return best;
  };

  // A sweep on several threads: every queued vertex is visited first with
  // the doubles as they are at the start of the sweep (in parallel: the
  // visits only read), then the moves are made in queue order, as one
  // thread makes them. Why the result is the one-thread sweep's: a visit of
  // v is a function of the doubles of the other vertices of v's triangles
  // (above), and those change during the sweep only when one of them moves
  // (bit 2 of queued). When v's turn comes and none of them has moved
  // earlier in this sweep, the early visit saw exactly what the one-thread
  // visit sees, so its pair is that visit's pair; otherwise v is visited
  // again, then. v itself does not move before its turn (it is queued once).
  Visit_scratch scratch;
  std::vector<Double_pair> early;  // per queue position: the early visit's pair
  std::vector<std::uint32_t> moved_now;
  const bool early_visits = opt.threads > 1;
  while (!queue.empty() && out.sweeps < opt.max_sweeps) {
    ++out.sweeps;
    std::sort(queue.begin(), queue.end());
    next.clear();
    moved_now.clear();
    for (std::uint32_t v : queue) queued[v] &= 2;
    if (early_visits) {
      early.resize(queue.size());
      for_chunks(
          queue.size(), opt.threads,
          [&](std::size_t b, std::size_t e, std::size_t) {
            Visit_scratch own;  // (each task its own)
            for (std::size_t i = b; i < e; ++i) early[i] = visit(queue[i], own);
          },
          visit_chunk);
    }
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const std::uint32_t v = queue[i];
      bool stale = !early_visits;
      for (std::size_t k = first[v]; k < first[v + 1] && !stale; ++k)
        for (std::uint32_t u : m.triangles[incident[k]]) stale |= (queued[u] & 4) != 0;
      const Double_pair best = stale ? visit(v, scratch) : early[i];
      if (best == out.xy[v]) continue;
      if (!(queued[v] & 2)) queued[v] |= 2, touched.push_back(v);
      out.xy[v] = best;
      queued[v] |= 4, moved_now.push_back(v);
      for (std::size_t k = first[v]; k < first[v + 1]; ++k)
        for (std::uint32_t u : m.triangles[incident[k]])
          if (free_mask[u] && !(queued[u] & 1)) queued[u] |= 1, next.push_back(u);
    }
    for (std::uint32_t v : moved_now) queued[v] &= 3;
    queue.swap(next);
  }

  // Only a triangle with a vertex that ever moved (bit 1 of queued) can have changed.
  {
    std::vector<std::size_t> bad((nt + chunk_items - 1) / chunk_items, 0);  // per task
    for_chunks(nt, opt.threads, [&](std::size_t b, std::size_t e, std::size_t task) {
      std::size_t count = 0;  // (stored once: the tasks' slots share cache lines)
      for (std::size_t t = b; t < e; ++t) {
        const auto& f = m.triangles[t];
        // (a triangle with a vertex that moved has a vertex that is not a double: no grid shortcut, no memo)
        count += ((queued[f[0]] | queued[f[1]] | queued[f[2]]) & 2) ? !triangle_good(t, nullptr) : bool(bad_at_nearest[t]);
      }
      bad[task] = count;
    });
    for (std::size_t c : bad) out.bad += c;
  }
  std::vector<std::uint32_t>().swap(incident);
  std::vector<std::uint32_t>().swap(first);
  std::sort(touched.begin(), touched.end());
  for (std::uint32_t v : touched) {
    const auto [kx, ky] = vertex_double_coordinates(m.vertices, v, scratch.conv);
    const std::array<double, 2> p = {kx.nearest, ky.nearest};
    if (out.xy[v] != p) out.moved_nearest.emplace_back(v, p);
  }
  out.moved = out.moved_nearest.size();
  if (opt.keep_nearest) {
    out.nearest.xy = out.xy;
    for (const auto& [v, p] : out.moved_nearest) out.nearest.xy[v] = p;
  }
  return out;
}

/// What floating-point writers output: see the top of this file.
inline const std::vector<std::array<double, 2>>& doubles_of(const Exact_mesh_2& m,
                                                            std::vector<std::array<double, 2>>& storage) {
  if (m.rounded_vertices.size() == m.vertices.size()) return m.rounded_vertices;
  storage = round_to_doubles(m).xy;
  return storage;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
