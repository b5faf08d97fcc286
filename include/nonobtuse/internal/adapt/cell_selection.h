// Which quadtree cells an adaptation applies to: a box, a disk, a circle (its
// boundary curve), or a user predicate, all decided exactly.
//
// A selection has two tests. `descend(cell)` says whether the subtree under a
// cell can hold a selected leaf: the traversal skips the subtree otherwise, so
// an operation on a small region visits O(region * depth) nodes, not the
// whole tree. It must be true for every ancestor of a cell it is true for
// ("meets a region" is). `select(cell)` decides a leaf.
//
// Regions are given in world coordinates (exact rationals) and mapped once
// into grid units by the root square's affine map (a translation and a
// positive power-of-two scaling, so "meets" is preserved exactly).
#ifndef NONOBTUSE_INTERNAL_ADAPT_CELL_SELECTION_H
#define NONOBTUSE_INTERNAL_ADAPT_CELL_SELECTION_H

#include <nonobtuse/internal/input/grid_frame.h>
#include <nonobtuse/internal/quadtree/cell.h>

#include <algorithm>
#include <functional>
#include <memory>

namespace nonobtuse {

/// A quad as the user sees it: world coordinates, exact, and its level.
struct Cell_box {
  Rational xmin, ymin, xmax, ymax;
  int level = 0;
};

class Cell_selection {
 public:
  using Test = std::function<bool(const Cell&, const Grid_frame&)>;
  Cell_selection(Test descend, Test select) : descend_(std::move(descend)), select_(std::move(select)) {}

  bool descend(const Cell& c, const Grid_frame& f) const { return descend_(c, f); }
  bool select(const Cell& c, const Grid_frame& f) const { return select_(c, f); }

  /// Leaves meeting the closed box [x0, x1] x [y0, y1] (world coordinates).
  static Cell_selection box(const Rational& x0, const Rational& y0, const Rational& x1, const Rational& y1) {
    auto t = [=](const Cell& c, const Grid_frame& f) {
      return !(f.world_x(c.xmax()) < x0 || f.world_x(c.xmin()) > x1 || f.world_y(c.ymax()) < y0 ||
               f.world_y(c.ymin()) > y1);
    };
    return Cell_selection(t, t);
  }

  /// Leaves meeting the closed disk of centre (cx, cy) and radius r.
  static Cell_selection disk(const Rational& cx, const Rational& cy, const Rational& r) {
    const Rational r2 = r * r;
    auto t = [=](const Cell& c, const Grid_frame& f) { return nearest_squared(c, f, cx, cy) <= r2; };
    return Cell_selection(t, t);
  }

  /// Leaves meeting the circle of centre (cx, cy) and radius r (the curve):
  /// the nearest point of the closed cell is within r and the farthest corner
  /// at least r away.
  static Cell_selection circle(const Rational& cx, const Rational& cy, const Rational& r) {
    const Rational r2 = r * r;
    auto t = [=](const Cell& c, const Grid_frame& f) {
      return nearest_squared(c, f, cx, cy) <= r2 && farthest_squared(c, f, cx, cy) >= r2;
    };
    return Cell_selection(t, t);
  }

  /// Leaves for which `pred` holds. `pred` must hold for every ancestor of a
  /// cell it holds for (the traversal prunes on it); every leaf is visited
  /// when `descend_everywhere` is set, for predicates without that property.
  static Cell_selection cells(std::function<bool(const Cell_box&)> pred, bool descend_everywhere = false) {
    auto p = std::make_shared<std::function<bool(const Cell_box&)>>(std::move(pred));
    auto sel = [p](const Cell& c, const Grid_frame& f) {
      return (*p)(Cell_box{f.world_x(c.xmin()), f.world_y(c.ymin()), f.world_x(c.xmax()), f.world_y(c.ymax()), c.level});
    };
    if (descend_everywhere) return Cell_selection([](const Cell&, const Grid_frame&) { return true; }, sel);
    return Cell_selection(sel, sel);
  }

  /// Everything.
  static Cell_selection all() {
    auto t = [](const Cell&, const Grid_frame&) { return true; };
    return Cell_selection(t, t);
  }

  /// The leaves of this selection that `other` does not select (traversal as this one's).
  Cell_selection minus(const Cell_selection& other) const {
    auto a = select_;
    auto b = other.select_;
    return Cell_selection(descend_, [a, b](const Cell& c, const Grid_frame& f) { return a(c, f) && !b(c, f); });
  }

 private:
  static Rational clamp(const Rational& v, const Rational& lo, const Rational& hi) {
    return v < lo ? lo : (v > hi ? hi : v);
  }
  static Rational nearest_squared(const Cell& c, const Grid_frame& f, const Rational& cx, const Rational& cy) {
    const Rational dx = clamp(cx, f.world_x(c.xmin()), f.world_x(c.xmax())) - cx;
    const Rational dy = clamp(cy, f.world_y(c.ymin()), f.world_y(c.ymax())) - cy;
    return dx * dx + dy * dy;
  }
  static Rational farthest_squared(const Cell& c, const Grid_frame& f, const Rational& cx, const Rational& cy) {
    const Rational ax = f.world_x(c.xmin()) - cx, bx = f.world_x(c.xmax()) - cx;
    const Rational ay = f.world_y(c.ymin()) - cy, by = f.world_y(c.ymax()) - cy;
    const Rational dx = std::max(ax * ax, bx * bx), dy = std::max(ay * ay, by * by);
    return dx + dy;
  }

  Test descend_, select_;
};

}  // namespace nonobtuse

#endif
