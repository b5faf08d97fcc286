// A fingerprint of a quadtree: a 64-bit FNV-1a hash over its nodes in
// depth-first child order (node ids left out), each node's cell, class,
// boundary kind, border class, split origin and edge lists. Two trees with
// the same fingerprint have, but for a hash collision, the same nodes with
// the same classes; the tests and bench-quadtree use it to show that a
// faster build builds the same tree.
#ifndef NONOBTUSE_INTERNAL_QUADTREE_TREE_FINGERPRINT_H
#define NONOBTUSE_INTERNAL_QUADTREE_TREE_FINGERPRINT_H

#include <nonobtuse/Quadtree_2.h>

#include <cstdint>
#include <vector>

namespace nonobtuse {
namespace internal {

inline std::uint64_t tree_fingerprint(const Quadtree_2& qt) {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&h](std::uint64_t v) {
    for (int i = 0; i < 8; ++i, v >>= 8) h = (h ^ (v & 0xff)) * 1099511628211ull;
  };
  std::vector<std::int32_t> stack{Quadtree_2::root()};
  while (!stack.empty()) {
    const Quad_node& q = qt.node(stack.back());
    stack.pop_back();
    mix(std::uint64_t(q.cell().level));
    mix(std::uint64_t(q.cell().ix));
    mix(std::uint64_t(q.cell().iy));
    mix(std::uint64_t(q.cls) | std::uint64_t(q.kind) << 8 | std::uint64_t(q.border_class) << 16 |
        std::uint64_t(q.split_origin) << 24 | std::uint64_t(q.is_leaf()) << 32);
    mix(std::uint64_t(q.proper_edges));
    mix(q.edges.size());
    for (std::int32_t e : q.edges) mix(std::uint64_t(std::uint32_t(e)));
    if (!q.is_leaf())
      for (int i = 3; i >= 0; --i) stack.push_back(q.first_child + i);
  }
  return h;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
