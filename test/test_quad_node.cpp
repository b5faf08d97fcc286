// The packed quadtree node (internal/quadtree/quad_node.h): a node keeps its
// cell's coordinates and a level byte instead of a padded Cell, and its edge
// list keeps a heap block's address in its two inline words. Both must give
// back exactly what was stored, at the deepest level and for every list size.
#include <nonobtuse/internal/quadtree/quad_node.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <utility>
#include <vector>

using namespace nonobtuse;

namespace {
std::vector<std::int32_t> list_of(const Edge_list& l) { return {l.begin(), l.end()}; }
}  // namespace

TEST_CASE("quad node: the packed cell reads back every level and coordinate", "[quadtree][quad_node]") {
  CHECK(sizeof(Quad_node) <= 48);
  const std::int64_t last = (std::int64_t(1) << max_supported_depth) - 1;
  for (const Cell c : {Cell{0, 0, 0}, Cell{1, 1, 0}, Cell{17, 5, 131071}, Cell{max_supported_depth, last, 0},
                       Cell{max_supported_depth, 0, last}, Cell{max_supported_depth, last, last},
                       Cell{grid_bits, (std::int64_t(1) << grid_bits) - 1, 3}}) {
    Quad_node q;
    q.set_cell(c);
    CHECK(q.cell() == c);
    CHECK(q.level() == c.level);
    // The other fields are not disturbed by the cell, nor the cell by them.
    q.parent = 7;
    q.first_child = 9;
    q.cls = Quad_class::exterior;
    q.freed = true;
    CHECK(q.cell() == c);
    CHECK(q.parent == 7);
    CHECK(q.first_child == 9);
    CHECK(q.cls == Quad_class::exterior);
    CHECK_FALSE(q.adapted);
  }
}

TEST_CASE("quad node: edge lists of every size survive copy, move and reassignment", "[quadtree][quad_node]") {
  for (std::int32_t n = 0; n <= 9; ++n) {
    std::vector<std::int32_t> a, b;
    for (std::int32_t i = 0; i < n; ++i) (i % 3 == 0 ? b : a).push_back(1000 * i - 5);
    std::vector<std::int32_t> want = a;
    want.insert(want.end(), b.begin(), b.end());
    Edge_list l;
    l.assign(a.data(), a.data() + a.size(), b.data(), b.data() + b.size());
    REQUIRE(l.size() == want.size());
    CHECK(list_of(l) == want);
    CHECK((l.heap_bytes() > 0) == (want.size() > Edge_list::inline_capacity));
    const Edge_list copy(l);
    CHECK(list_of(copy) == want);
    Edge_list moved(std::move(l));
    CHECK(list_of(moved) == want);
    CHECK(l.empty());  // a moved-from list is empty, by design
    Edge_list assigned;
    const std::int32_t three[3] = {1, 2, 3};
    assigned.assign(three, three + 3);
    assigned = copy;
    CHECK(list_of(assigned) == want);
    assigned = std::move(moved);
    CHECK(list_of(assigned) == want);
    // Nodes carry their lists through the node array's moves.
    Quad_node q;
    q.edges = copy;
    Quad_node r;
    r = std::move(q);
    CHECK(list_of(r.edges) == want);
  }
}
