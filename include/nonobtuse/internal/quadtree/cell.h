// Quadtree cells as exact integers: (level, ix, iy) covers
// [ix, ix + 1] x [iy, iy + 1] * 2^(grid_bits - level) grid units.
// No floating point and no kernel: neighbours, children and point-in-cell are
// integer operations.
#ifndef NONOBTUSE_INTERNAL_QUADTREE_CELL_H
#define NONOBTUSE_INTERNAL_QUADTREE_CELL_H

#include <nonobtuse/internal/input/grid.h>

#include <array>
#include <cassert>
#include <cstdint>

namespace nonobtuse {

/// Corners and sides of a quad, counter-clockwise from the lower-left corner:
/// corner k and corner k+1 bound side k (0 bottom, 1 right, 2 top, 3 left).
/// (The paper labels corners c1..c4 clockwise from the lower left: c1 = corner 0,
/// c2 = corner 3, c3 = corner 2, c4 = corner 1.)
enum Corner : int { lower_left = 0, lower_right = 1, upper_right = 2, upper_left = 3 };
enum Side : int { bottom = 0, right = 1, top = 2, left = 3 };

struct Cell {
  int level = 0;
  std::int64_t ix = 0, iy = 0;

  std::int64_t size() const { return std::int64_t(1) << (grid_bits - level); }
  std::int64_t xmin() const { return ix * size(); }
  std::int64_t ymin() const { return iy * size(); }
  std::int64_t xmax() const { return xmin() + size(); }
  std::int64_t ymax() const { return ymin() + size(); }

  Grid_point corner(int k) const {
    switch (k & 3) {
      case lower_left: return {xmin(), ymin()};
      case lower_right: return {xmax(), ymin()};
      case upper_right: return {xmax(), ymax()};
      default: return {xmin(), ymax()};
    }
  }
  /// The centre: a grid point for every level up to max_supported_depth (size >= 2).
  Grid_point center() const { return {xmin() + size() / 2, ymin() + size() / 2}; }

  /// Child index: bit 0 = right half, bit 1 = upper half.
  Cell child(int i) const { return {level + 1, 2 * ix + (i & 1), 2 * iy + ((i >> 1) & 1)}; }
  Cell parent() const { return {level - 1, ix >> 1, iy >> 1}; }
  int child_index() const { return int(ix & 1) | (int(iy & 1) << 1); }
  /// The corner of the parent that this child contains (its anchor, paper Definition 2).
  int anchor_corner() const {
    static constexpr std::array<int, 4> corner_of_child = {lower_left, lower_right, upper_left, upper_right};
    return corner_of_child[std::size_t(child_index())];
  }

  /// The same-level cell across side s; may lie outside the root (check `inside_root`).
  Cell across(int s) const {
    static constexpr std::array<int, 4> dx = {0, 1, 0, -1}, dy = {-1, 0, 1, 0};
    return {level, ix + dx[std::size_t(s & 3)], iy + dy[std::size_t(s & 3)]};
  }
  bool inside_root() const {
    const std::int64_t n = std::int64_t(1) << level;
    return ix >= 0 && iy >= 0 && ix < n && iy < n;
  }
  /// True if this cell contains (or equals) cell c.
  bool contains(const Cell& c) const {
    if (c.level < level) return false;
    const int d = c.level - level;
    return (c.ix >> d) == ix && (c.iy >> d) == iy;
  }
  /// Closed-cell point test.
  bool contains_closed(Grid_point p) const { return xmin() <= p.x && p.x <= xmax() && ymin() <= p.y && p.y <= ymax(); }
  bool contains_open(Grid_point p) const { return xmin() < p.x && p.x < xmax() && ymin() < p.y && p.y < ymax(); }
  bool is_corner(Grid_point p) const {
    return (p.x == xmin() || p.x == xmax()) && (p.y == ymin() || p.y == ymax());
  }

  friend bool operator==(const Cell& a, const Cell& b) { return a.level == b.level && a.ix == b.ix && a.iy == b.iy; }
};

/// Unit direction of side s walked counter-clockwise.
inline Grid_point side_direction(int s) {
  static constexpr std::array<std::int64_t, 4> dx = {1, 0, -1, 0}, dy = {0, 1, 0, -1};
  return {dx[std::size_t(s & 3)], dy[std::size_t(s & 3)]};
}

}  // namespace nonobtuse

#endif
