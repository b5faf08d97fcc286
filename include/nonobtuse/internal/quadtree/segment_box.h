// Exact segment-versus-quad geometry on the integer grid.
//
// Open versus closed sets decide termination (doc/quadtree.md): an edge
// "properly intersects" a quad when it meets the OPEN square. An edge from a
// corner into the quad does; an edge along a side, or touching only a corner,
// does not. The tests are separating-axis tests with exact integer signs.
#ifndef NONOBTUSE_INTERNAL_QUADTREE_SEGMENT_BOX_H
#define NONOBTUSE_INTERNAL_QUADTREE_SEGMENT_BOX_H

#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/quadtree/cell.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace nonobtuse {
namespace internal {

/// Signs of the four corners of c with respect to the line through p and q.
inline void corner_signs(const Cell& c, Grid_point p, Grid_point q, int& plus, int& minus) {
  plus = minus = 0;
  for (int k = 0; k < 4; ++k) {
    const int o = orientation(p, q, c.corner(k));
    plus += o > 0;
    minus += o < 0;
  }
}

/// Does the closed segment pq meet the open square of c?
inline bool meets_open_box(const Cell& c, Grid_point p, Grid_point q) {
  if (std::max(p.x, q.x) <= c.xmin() || std::min(p.x, q.x) >= c.xmax()) return false;
  if (std::max(p.y, q.y) <= c.ymin() || std::min(p.y, q.y) >= c.ymax()) return false;
  int plus, minus;
  corner_signs(c, p, q, plus, minus);
  return plus > 0 && minus > 0;
}

/// Does the closed segment pq meet the closed square of c?
inline bool meets_closed_box(const Cell& c, Grid_point p, Grid_point q) {
  if (std::max(p.x, q.x) < c.xmin() || std::min(p.x, q.x) > c.xmax()) return false;
  if (std::max(p.y, q.y) < c.ymin() || std::min(p.y, q.y) > c.ymax()) return false;
  int plus, minus;
  corner_signs(c, p, q, plus, minus);
  return !(plus == 4 || minus == 4);
}

/// How the closed segment pq meets cell c: 0 not at all, 1 the closed square
/// only (touching), 2 the open square (meets_open_box). One pass: the four
/// corners' signs from one determinant and two steps of it (the side value
/// is affine; every corner value is a grid determinant, below 2^125).
inline int box_contact(const Cell& c, Grid_point p, Grid_point q) {
  const std::int64_t xlo = std::min(p.x, q.x), xhi = std::max(p.x, q.x), ylo = std::min(p.y, q.y),
                     yhi = std::max(p.y, q.y);
  if (xhi < c.xmin() || xlo > c.xmax() || yhi < c.ymin() || ylo > c.ymax()) return 0;
  const Int128 dx = Int128(q.x) - p.x, dy = Int128(q.y) - p.y, L = c.size();
  const Int128 v00 = dx * (Int128(c.ymin()) - p.y) - dy * (Int128(c.xmin()) - p.x);
  const Int128 v10 = v00 - dy * L, v01 = v00 + dx * L, v11 = v10 + dx * L;
  const int plus = (v00 > 0) + (v10 > 0) + (v01 > 0) + (v11 > 0);
  const int minus = (v00 < 0) + (v10 < 0) + (v01 < 0) + (v11 < 0);
  if (plus == 4 || minus == 4) return 0;
  if (xhi <= c.xmin() || xlo >= c.xmax() || yhi <= c.ymin() || ylo >= c.ymax()) return 1;
  return plus > 0 && minus > 0 ? 2 : 1;
}

/// box_contact of pq with each of the four children of c (child index
/// order), in one pass: the side value at the 3 x 3 grid of the children's
/// corners is one determinant and steps of it (no overflow: grid coordinates
/// are in [0, 2^62], so every value is a determinant of differences below
/// 2^62, under 2^125 in magnitude, and the one step past the grid that each
/// loop takes lands at a coordinate below 2^63, under 2^126), and its nine signs, kept
/// as two bit masks, serve the four children: a split classifies its
/// parent's edges for all four children at the cost of about one.
inline void child_box_contacts(const Cell& c, Grid_point p, Grid_point q, std::uint8_t contact[4]) {
  const std::int64_t xlo = std::min(p.x, q.x), xhi = std::max(p.x, q.x), ylo = std::min(p.y, q.y),
                     yhi = std::max(p.y, q.y);
  const std::int64_t h = c.size() / 2, x0 = c.xmin(), y0 = c.ymin();
  const std::int64_t xs[3] = {x0, x0 + h, x0 + 2 * h}, ys[3] = {y0, y0 + h, y0 + 2 * h};
  const Int128 dx = Int128(q.x) - p.x, dy = Int128(q.y) - p.y;
  const Int128 step_x = -dy * h, step_y = dx * h;
  // Bit 3 * j + i of `positive` / `negative`: the side value at (xs[i], ys[j]) is > 0 / < 0.
  unsigned positive = 0, negative = 0;
  Int128 row = dx * (Int128(y0) - p.y) - dy * (Int128(x0) - p.x);
  for (int j = 0; j < 3; ++j, row += step_y) {
    Int128 v = row;
    for (int i = 0; i < 3; ++i, v += step_x) {
      positive |= unsigned(v > 0) << (3 * j + i);
      negative |= unsigned(v < 0) << (3 * j + i);
    }
  }
  for (int k = 0; k < 4; ++k) {
    const int i = k & 1, j = k >> 1;
    if (xhi < xs[i] || xlo > xs[i + 1] || yhi < ys[j] || ylo > ys[j + 1]) {
      contact[k] = 0;
      continue;
    }
    const unsigned corners = 0x1bu << (3 * j + i);  // lattice points (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)
    const bool plus = (positive & corners) != 0, minus = (negative & corners) != 0;
    if ((positive & corners) == corners || (negative & corners) == corners) contact[k] = 0;
    else if (xhi <= xs[i] || xlo >= xs[i + 1] || yhi <= ys[j] || ylo >= ys[j + 1]) contact[k] = 1;
    else contact[k] = plus && minus ? 2 : 1;
  }
}

/// An exact point in grid units (rational: crossings of edges with quad sides).
using Grid_rational_point = Rational_point;

inline Grid_rational_point to_rational_point(Grid_point p) { return {Rational(p.x), Rational(p.y)}; }

/// The part of segment pq inside the closed square, as parameters
/// 0 <= t0 <= t1 <= 1 along p -> q (Liang-Barsky, exact). Returns false if empty.
inline bool clip_parameters(const Cell& c, Grid_point p, Grid_point q, Rational& t0, Rational& t1) {
  t0 = 0;
  t1 = 1;
  const std::int64_t d[2] = {q.x - p.x, q.y - p.y};
  const std::int64_t s[2] = {p.x, p.y};
  const std::int64_t lo[2] = {c.xmin(), c.ymin()}, hi[2] = {c.xmax(), c.ymax()};
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0) {
      if (s[a] < lo[a] || s[a] > hi[a]) return false;
      continue;
    }
    Rational ta = ratio(lo[a] - s[a], d[a]), tb = ratio(hi[a] - s[a], d[a]);
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
    if (t0 > t1) return false;
  }
  return true;
}

inline Grid_rational_point point_at(Grid_point p, Grid_point q, const Rational& t) {
  return {Rational(p.x) + t * Rational(q.x - p.x), Rational(p.y) + t * Rational(q.y - p.y)};
}

/// Counter-clockwise border parameter of a point on the border of c, in
/// [0, 4 * size): side k covers [k * size, (k + 1) * size].
inline Rational border_parameter(const Cell& c, const Grid_rational_point& b) {
  const Rational L(c.size());
  if (b.y == Rational(c.ymin()) && b.x < Rational(c.xmax())) return b.x - Rational(c.xmin());
  if (b.x == Rational(c.xmax()) && b.y < Rational(c.ymax())) return L + (b.y - Rational(c.ymin()));
  if (b.y == Rational(c.ymax()) && b.x > Rational(c.xmin())) return 2 * L + (Rational(c.xmax()) - b.x);
  return 3 * L + (Rational(c.ymax()) - b.y);
}

/// Where the closed segment pq meets the border of c: crossing points, and
/// for a stretch along a side both of its ends (the exterior walk only needs
/// the first contact it meets, which is always one of these points).
struct Border_contact {
  Rational param;             ///< counter-clockwise border parameter of the first point
  Grid_rational_point point;  ///< that point
};

inline void border_contacts(const Cell& c, Grid_point p, Grid_point q, std::vector<Border_contact>& out) {
  for (int k = 0; k < 4; ++k) {
    const Grid_point a = c.corner(k), b = c.corner(k + 1);
    const int op = orientation(a, b, p), oq = orientation(a, b, q);
    if (op == 0 && oq == 0) {
      // Collinear with the side: every point of the overlap is a contact; the
      // walk only needs the ends of the overlap.
      Rational t0, t1;
      if (!clip_parameters(c, p, q, t0, t1)) continue;
      const Grid_rational_point e0 = point_at(p, q, t0), e1 = point_at(p, q, t1);
      out.push_back({border_parameter(c, e0), e0});
      out.push_back({border_parameter(c, e1), e1});
      continue;
    }
    if (op != 0 && op == oq) continue;
    // One crossing point with the side line; keep it if it lies on the side.
    Grid_rational_point x;
    if (op == 0) x = to_rational_point(p);
    else if (oq == 0) x = to_rational_point(q);
    else {
      const bool horizontal = (a.y == b.y);
      if (horizontal) {
        const Rational t = ratio(a.y - p.y, q.y - p.y);
        x = point_at(p, q, t);
      } else {
        const Rational t = ratio(a.x - p.x, q.x - p.x);
        x = point_at(p, q, t);
      }
    }
    const Rational lx(std::min(a.x, b.x)), hx(std::max(a.x, b.x)), ly(std::min(a.y, b.y)), hy(std::max(a.y, b.y));
    if (x.x < lx || x.x > hx || x.y < ly || x.y > hy) continue;
    out.push_back({border_parameter(c, x), x});
  }
}

}  // namespace internal
}  // namespace nonobtuse

#endif
