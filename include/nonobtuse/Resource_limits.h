// Resource_limits: how large a quadtree a run may build. A tree that would
// not fit is refused before it is built (its estimated size,
// internal/quadtree/size_estimate.h) and, since the estimate can be wrong,
// again while it is built: Quadtree_2 counts its leaves and throws
// Leaf_limit_error before a split would pass the limit, so a big input ends
// with a message naming the limit instead of std::bad_alloc or the kernel's
// out-of-memory killer.
#ifndef NONOBTUSE_RESOURCE_LIMITS_H
#define NONOBTUSE_RESOURCE_LIMITS_H

#include <cstddef>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace nonobtuse {

/// Peak resident bytes of a whole static run (Quadtree_mesher_2) per quadtree
/// leaf: the tree, the leaf triangles, the exact mesh, its exact check and
/// the statistics. Measured on main of 2026-12-23 (`/usr/bin/time -f %M`,
/// `--stats`): p2t_debug2 at precision 16, 10.4M leaves in 1.95 GB (188 B a
/// leaf); triangle_A at --max-size 1/16384, 22.7M leaves in 3.13 GB (138 B);
/// ne50_greenland at precision 40 (GMP points), 839k leaves in 158 MB (192 B);
/// at precision 16, 133k leaves in 27 MB (203 B). Smaller trees pay a fixed
/// start (about 8 MB) that no limit is needed for. With a margin of 1.5x.
constexpr std::size_t bytes_per_leaf = 320;

/// The same for an adaptive mesh (Adaptive_quadtree_mesh_2), which keeps
/// stable ids, per-leaf records and an undo log beside the mesh: ne50_greenland
/// 114k leaves in 65 MB (595 B a leaf), ne50_lake_superior at precision 24
/// 89k leaves in 52 MB (597 B), ne50_afroeurasia 336k leaves in 155 MB (472 B);
/// a large refine_to_size stages all its new leaves at once, hence the margin.
constexpr std::size_t adaptive_bytes_per_leaf = 1200;

/// Physical memory of the machine (sysconf), 0 if unknown.
inline std::size_t physical_memory_bytes() {
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) return std::size_t(pages) * std::size_t(page);
#endif
  return 0;
}

struct Resource_limits {
  /// Most quadtree leaves a run may build; 0: memory_budget_mb / bytes_of_a_leaf().
  std::size_t max_leaves = 0;
  /// Memory a run may use, in MB (2^20 bytes); 0: half of the machine's
  /// physical memory (4 GB if unknown), leaving the other half to the rest
  /// of the system. Turned into leaves with bytes_of_a_leaf().
  std::size_t memory_budget_mb = 0;
  /// Bytes a leaf is taken to cost when the budget is turned into leaves;
  /// 0: bytes_per_leaf, or adaptive_bytes_per_leaf for an adaptive mesh.
  std::size_t leaf_bytes = 0;

  std::size_t budget_mb() const {
    if (memory_budget_mb > 0) return memory_budget_mb;
    const std::size_t phys = physical_memory_bytes();
    return phys > 0 ? phys / 2 / (std::size_t(1) << 20) : 4096;
  }
  std::size_t bytes_of_a_leaf() const { return leaf_bytes > 0 ? leaf_bytes : bytes_per_leaf; }
  /// These limits with an adaptive mesh's cost of a leaf, unless set.
  Resource_limits for_adaptive_mesh() const {
    Resource_limits l = *this;
    if (l.leaf_bytes == 0) l.leaf_bytes = adaptive_bytes_per_leaf;
    return l;
  }
  /// The leaf limit these settings give.
  std::size_t leaf_limit() const {
    if (max_leaves > 0) return max_leaves;
    const std::size_t leaves = budget_mb() * ((std::size_t(1) << 20) / bytes_of_a_leaf());
    return leaves > 0 ? leaves : 1;
  }
  /// Where the limit comes from and how to raise it, for messages.
  std::string describe() const {
    const std::string raise = "raise it with --max-leaves N or --memory-budget MB (Resource_limits)";
    if (max_leaves > 0) return "leaf limit " + std::to_string(max_leaves) + " (--max-leaves); " + raise;
    return "leaf limit " + std::to_string(leaf_limit()) + " (memory budget " + std::to_string(budget_mb()) + " MB" +
           (memory_budget_mb > 0 ? "" : ", half of physical memory") + ", at " + std::to_string(bytes_of_a_leaf()) +
           " bytes a leaf); " + raise;
  }
};

}  // namespace nonobtuse

#endif
