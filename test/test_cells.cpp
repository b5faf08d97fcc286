// Integer cell geometry and the exact segment/quad predicates of
// internal/quadtree: the open-versus-closed rules that decide termination.
#include "support/quadtree_checks.h"

#include <nonobtuse/internal/quadtree/cell.h>
#include <nonobtuse/internal/quadtree/segment_box.h>

#include <catch2/catch.hpp>

#include <random>

using namespace nonobtuse;

namespace {
Grid_point G(std::int64_t x, std::int64_t y) { return {x, y}; }
// A cell of side 4 grid units at (4, 4): level grid_bits - 2.
const Cell unit_cell{grid_bits - 2, 1, 1};
}  // namespace

TEST_CASE("cells: corners, children, anchors and neighbours are exact integers", "[cells]") {
  const Cell c{3, 5, 2};
  CHECK(c.size() == (std::int64_t(1) << (grid_bits - 3)));
  CHECK(c.corner(lower_left) == G(5 * c.size(), 2 * c.size()));
  CHECK(c.corner(upper_right) == G(6 * c.size(), 3 * c.size()));
  for (int i = 0; i < 4; ++i) {
    const Cell ch = c.child(i);
    CHECK(ch.parent() == c);
    CHECK(ch.child_index() == i);
    CHECK(c.contains(ch));
    CHECK_FALSE(ch.contains(c));
    // The anchor (Definition 2) is the parent's corner inside the child.
    CHECK(ch.contains_closed(c.corner(ch.anchor_corner())));
    CHECK(ch.is_corner(c.corner(ch.anchor_corner())));
  }
  CHECK(c.across(right) == Cell{3, 6, 2});
  CHECK(c.across(bottom).across(top) == c);
  CHECK_FALSE(Cell{3, 7, 0}.across(right).inside_root());
  CHECK_FALSE(Cell{3, 0, 0}.across(bottom).inside_root());
  const Cell deepest{grid_bits, (std::int64_t(1) << grid_bits) - 1, 0};
  CHECK(deepest.size() == 1);
  CHECK(deepest.xmax() == grid_size);
}

TEST_CASE("cells: an edge from a corner into the quad properly intersects it: along a side or at a corner it does not",
          "[cells][open-sets]") {
  const Cell& c = unit_cell;                                    // [4, 8] x [4, 8]
  CHECK(internal::meets_open_box(c, G(4, 4), G(9, 6)));         // from the corner inwards
  CHECK(internal::meets_open_box(c, G(4, 4), G(8, 8)));         // the diagonal
  CHECK_FALSE(internal::meets_open_box(c, G(4, 4), G(8, 4)));   // along the bottom side
  CHECK_FALSE(internal::meets_open_box(c, G(2, 4), G(12, 4)));  // along the side, longer
  CHECK_FALSE(internal::meets_open_box(c, G(2, 6), G(6, 2)));   // touches the corner (4, 4) only
  CHECK_FALSE(internal::meets_open_box(c, G(0, 0), G(4, 4)));   // ends at the corner from outside
  CHECK(internal::meets_closed_box(c, G(0, 0), G(4, 4)));
  CHECK(internal::meets_closed_box(c, G(2, 6), G(6, 2)));
  CHECK_FALSE(internal::meets_closed_box(c, G(0, 0), G(3, 5)));
}

TEST_CASE("cells: open/closed box predicates agree with the clipping oracle on random degenerate segments",
          "[cells][open-sets]") {
  std::mt19937_64 rng(12345);
  auto coord = [&]() { return std::int64_t(rng() % 13); };  // 0..12 around the cell [4, 8]
  int open_hits = 0, closed_only = 0;
  for (int i = 0; i < 200000; ++i) {
    const Grid_point p = G(coord(), coord()), q = G(coord(), coord());
    if (p == q) continue;
    const Grid_edge e{p, q, 0, 0};
    const bool open = internal::meets_open_box(unit_cell, p, q);
    REQUIRE(open == test::meets_open_oracle(unit_cell, e));
    Rational t0, t1;
    const bool closed = internal::clip_parameters(unit_cell, p, q, t0, t1);
    REQUIRE(internal::meets_closed_box(unit_cell, p, q) == closed);
    open_hits += open;
    closed_only += closed && !open;
  }
  CHECK(open_hits > 1000);
  CHECK(closed_only > 1000);  // touching along sides and at corners is common, as intended
}

TEST_CASE("cells: border parameters run counter-clockwise from the lower-left corner", "[cells]") {
  const Cell& c = unit_cell;
  using internal::border_parameter;
  CHECK(border_parameter(c, internal::to_rational_point(G(4, 4))) == 0);
  CHECK(border_parameter(c, internal::to_rational_point(G(6, 4))) == 2);
  CHECK(border_parameter(c, internal::to_rational_point(G(8, 4))) == 4);
  CHECK(border_parameter(c, internal::to_rational_point(G(8, 8))) == 8);
  CHECK(border_parameter(c, internal::to_rational_point(G(4, 8))) == 12);
  CHECK(border_parameter(c, {Rational(4), ratio(11, 2)}) == ratio(29, 2));
  std::vector<internal::Border_contact> contacts;
  internal::border_contacts(c, G(2, 6), G(10, 7), contacts);  // crosses left and right sides
  REQUIRE(contacts.size() == 2);
  internal::border_contacts(c, G(5, 4), G(7, 4), contacts);  // along the bottom: both ends
  REQUIRE(contacts.size() == 4);
  CHECK(contacts[2].param == 1);
  CHECK(contacts[3].param == 3);
}

TEST_CASE("box_contact: one pass agrees with meets_closed_box and meets_open_box", "[quadtree][cells]") {
  // Random cells at every level and segments with ends on the cell's corners,
  // on its side lines, near it or anywhere on the 2^62 grid (fixed seed).
  std::mt19937_64 rng(11);
  auto any = [&](std::int64_t lo, std::int64_t hi) { return lo + std::int64_t(rng() % std::uint64_t(hi - lo + 1)); };
  std::size_t seen[3] = {0, 0, 0};
  for (int i = 0; i < 100000; ++i) {
    const int level = int(rng() % std::uint64_t(max_supported_depth + 1));
    const std::int64_t n = (std::int64_t(1) << level) - 1;
    const Cell c{level, any(0, n), any(0, n)};
    auto point = [&]() -> Grid_point {
      // Within one cell size of c, clamped to the grid (c.xmax() + c.size()
      // would overflow int64 for the root: 2^62 + 2^62).
      const std::int64_t lo = std::max<std::int64_t>(0, c.xmin() - c.size()),
                         hi = c.xmax() + std::min(c.size(), grid_size - c.xmax());
      const std::int64_t ylo = std::max<std::int64_t>(0, c.ymin() - c.size()),
                         yhi = c.ymax() + std::min(c.size(), grid_size - c.ymax());
      switch (rng() % 4) {
        case 0:
          return c.corner(int(rng() % 4));
        case 1:
          return {any(lo, hi), rng() % 2 ? c.ymin() : c.ymax()};
        case 2:
          return {rng() % 2 ? c.xmin() : c.xmax(), any(ylo, yhi)};
        default:
          return rng() % 4 ? Grid_point{any(lo, hi), any(ylo, yhi)} : Grid_point{any(0, grid_size), any(0, grid_size)};
      }
    };
    const Grid_point p = point(), q = point();
    const int want = internal::meets_open_box(c, p, q) ? 2 : internal::meets_closed_box(c, p, q) ? 1 : 0;
    INFO("level " << level);
    REQUIRE(internal::box_contact(c, p, q) == want);
    ++seen[want];
  }
  CHECK(seen[0] > 1000);
  CHECK(seen[1] > 1000);
  CHECK(seen[2] > 1000);
}
