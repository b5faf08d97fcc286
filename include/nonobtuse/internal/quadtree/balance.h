// Quadtree_2's balance condition (paper section 3.3): a leaf with a side
// neighbour more than one level deeper is subdivided unless it is exterior
// or a two-edge case. The base tree ripples over internal nodes, deepest
// level first; adaptation ripples over the new leaves and records chains.
// The class first, outside the guard: included on its own, this file then
// comes back through Quadtree_2.h's list of definitions, in its order.
#include <nonobtuse/Quadtree_2.h>
#ifndef NONOBTUSE_INTERNAL_QUADTREE_BALANCE_H
#define NONOBTUSE_INTERNAL_QUADTREE_BALANCE_H

#include <algorithm>
#include <vector>

namespace nonobtuse {

inline bool Quadtree_2::balanceable(const Quad_node& q) const {
  return q.cls != Quad_class::exterior && q.kind != Boundary_kind::two_edge_case;
}

/// Ripple balance: every leaf in the buckets (by level, deepest first)
/// subdivides its too-shallow, balanceable side neighbours.
inline void Quadtree_2::rebalance(std::vector<std::vector<std::int32_t>>& buckets) {
  for (int level = int(buckets.size()) - 1; level >= 2; --level) {
    for (std::size_t k = 0; k < buckets[std::size_t(level)].size(); ++k) {
      const std::int32_t n = buckets[std::size_t(level)][k];
      if (!node(n).is_leaf()) continue;
      for (int s = 0; s < 4; ++s) {
        if (across_is_sibling(node(n).cell(), s)) continue;  // a node of n's own level: never too shallow
        for (;;) {
          const std::int32_t m = neighbour(n, s);
          if (m < 0 || !node(m).is_leaf() || node(m).cell().level >= level - 1 || !balanceable(node(m))) break;
          split(m, Split_origin::balance, open_ > 0 ? chain_of(n) + 1 : 0);
          ++stats_.balance_splits;
          for (int i = 0; i < 4; ++i) buckets[std::size_t(node(m).cell().level + 1)].push_back(node(m).first_child + i);
        }
      }
    }
  }
}

/// Does side s of c face a sibling (a child of the same parent)?
inline bool Quadtree_2::across_is_sibling(const Cell& c, int s) {
  const int i = c.child_index();
  switch (s) {
    case bottom:
      return (i & 2) != 0;
    case right:
      return (i & 1) == 0;
    case top:
      return (i & 2) == 0;
    default:
      return (i & 1) != 0;
  }
}

/// The base tree's balance ripple. The balance condition holds iff no
/// internal node has a leaf shallower than itself across a side (a leaf two
/// levels deeper than its side neighbour has a parent on that side whose
/// neighbour is that leaf), so internal nodes are visited, deepest level
/// first, and a too-shallow balanceable leaf across a side is split until
/// the node across has the visitor's level; each split makes an internal
/// node of a shallower level, visited later. The result is the one the leaf
/// ripple gives (the least refinement in which every violation is at an
/// exempt leaf), with a sixth of its neighbour searches (a third of the nodes,
/// two of four sides: the others face siblings); node ids may differ.
/// Adaptation keeps the leaf ripple (rebalance), which records chains.
///
/// A side of p that faces no sibling lies on the same side of p's parent, so
/// the node across it is found by descending from the node across the
/// parent's side: one neighbour search a parent and side, shared by the two
/// children on that side (siblings are adjacent in a bucket), one level up
/// less, and a step down; the neighbour walks' cache misses are most of the
/// balance's time.
inline void Quadtree_2::balance_base() {
  std::vector<std::vector<std::int32_t>> buckets(std::size_t(max_supported_depth) + 2);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (!nodes_[i].is_leaf()) buckets[std::size_t(nodes_[i].cell().level)].push_back(std::int32_t(i));
  constexpr std::int32_t unknown = -2;
  for (int level = int(buckets.size()) - 1; level >= 1; --level) {
    std::vector<std::int32_t>& bucket = buckets[std::size_t(level)];
    std::int32_t parent = -1;
    std::int32_t across_parent[4] = {unknown, unknown, unknown, unknown};  // neighbour(parent, s), found when needed
    for (std::size_t k = 0; k < bucket.size(); ++k) {
      const std::int32_t p = bucket[k];
      const Cell c = node(p).cell();
      if (node(p).parent != parent) {
        parent = node(p).parent;
        std::fill(across_parent, across_parent + 4, unknown);
      }
      for (int s = 0; s < 4; ++s) {
        if (across_is_sibling(c, s)) continue;  // a node of p's own level
        if (across_parent[s] == unknown) across_parent[s] = neighbour(parent, s);
        if (across_parent[s] < 0) continue;  // p's side s is on the root's border
        const Cell target = c.across(s);
        for (;;) {
          // Splits add nodes and remove none, so across_parent[s] still holds the target: descend from it.
          const std::int32_t m = descend_toward(across_parent[s], node(across_parent[s]).level(), target);
          if (!node(m).is_leaf() || node(m).cell().level >= level || !balanceable(node(m))) break;
          split(m, Split_origin::balance, 0);
          ++stats_.balance_splits;
          buckets[std::size_t(node(m).cell().level)].push_back(m);
        }
      }
    }
    std::vector<std::int32_t>().swap(bucket);
  }
}

}  // namespace nonobtuse

#endif
