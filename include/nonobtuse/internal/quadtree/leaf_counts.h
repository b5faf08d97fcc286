// Quadtree_2's leaf counts behind statistics(): per level, per class and
// per boundary kind, kept up to date incrementally by every split and merge
// (and undone by a rollback), recounted from scratch after the base build.
// The class first, outside the guard: included on its own, this file then
// comes back through Quadtree_2.h's list of definitions, in its order.
#include <nonobtuse/Quadtree_2.h>
#ifndef NONOBTUSE_INTERNAL_QUADTREE_LEAF_COUNTS_H
#define NONOBTUSE_INTERNAL_QUADTREE_LEAF_COUNTS_H

#include <cstdint>

namespace nonobtuse {

/// Incremental leaf counts: +1 when q becomes a leaf, -1 when it stops being one.
inline void Quadtree_2::count_leaf(const Quad_node& q, int sign) {
  Quadtree_statistics& s = stats_;
  auto add = [sign](std::size_t& c) { c = std::size_t(std::int64_t(c) + sign); };
  if (level_count_.size() < std::size_t(max_supported_depth) + 2)
    level_count_.resize(std::size_t(max_supported_depth) + 2, 0);
  add(s.leaves);
  add(level_count_[std::size_t(q.cell().level)]);
  switch (q.cls) {
    case Quad_class::interior:
      add(s.interior);
      break;
    case Quad_class::exterior:
      add(s.exterior);
      break;
    default:
      add(s.boundary);
  }
  if (q.kind == Boundary_kind::one_edge) add(s.one_edge);
  if (q.kind == Boundary_kind::separate_edges) add(s.separate_edges);
  if (q.kind == Boundary_kind::two_edge_case) add(s.two_edge);
  if (open_ > 0) stats_dirty_ = true;
}

/// leaves_per_level and max_depth from the incremental counts.
inline void Quadtree_2::finish_statistics() {
  int top = 0;
  for (std::size_t l = 0; l < level_count_.size(); ++l)
    if (level_count_[l] > 0) top = int(l);
  stats_.max_depth = top;
  stats_.leaves_per_level.assign(level_count_.begin(), level_count_.begin() + top + 1);
  stats_dirty_ = false;
}

/// Statistics from scratch (after the base build); adaptation keeps them
/// up to date incrementally (count_leaf).
inline void Quadtree_2::compute_statistics() {
  Quadtree_statistics& s = stats_;
  s.leaves = s.interior = s.exterior = s.boundary = s.one_edge = s.separate_edges = s.two_edge = 0;
  level_count_.assign(std::size_t(max_supported_depth) + 2, 0);
  const int saved = open_;
  open_ = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].is_leaf() && !nodes_[i].freed) count_leaf(nodes_[i], +1);
  open_ = saved;
  finish_statistics();
}

}  // namespace nonobtuse

#endif
