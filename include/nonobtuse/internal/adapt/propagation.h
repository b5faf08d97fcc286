// Measuring section 6.1's claims on a real tree: Lemma 3 (deepening a non
// two-edge leaf at depth d by one level needs at most a constant number of
// further deepenings per level, "at most 7", O(d) in all) and Theorem 2 (a
// leaf at depth d' < d affected by it is O(d - d') quads away), and the same
// for undeepening (section 6.2).
//
// Each measurement is a transaction that is rolled back (Quadtree_2's
// journal), so the tree is exactly as before afterwards and every leaf of a
// domain can be tried on "a fresh copy" at the cost of its own ripple.
#ifndef NONOBTUSE_INTERNAL_ADAPT_PROPAGATION_H
#define NONOBTUSE_INTERNAL_ADAPT_PROPAGATION_H

#include <nonobtuse/Quadtree_2.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

namespace nonobtuse {
namespace internal {

struct Propagation {
  int depth = 0;                 ///< d, the refined leaf's level
  bool two_edge = false;         ///< the lemma excludes two-edge leaves
  std::size_t further = 0;       ///< splits besides the leaf's own
  std::map<int, std::size_t> further_by_level;  ///< level d' of the split quad -> count
  /// Theorem 2: for each level d' the longest ripple chain (splits from the
  /// refined leaf to a quad of that level), and the farthest such quad in
  /// units of its own side (L-infinity gap between the two closed squares).
  std::map<int, std::int32_t> chain_by_level;
  std::map<int, std::int64_t> gap_by_level;
  /// Undeepening: merging the new children again (coarsen_nodes on the leaf).
  std::size_t merges = 0;                        ///< the leaf's own merge included
  std::map<int, std::size_t> merges_by_level;    ///< besides the leaf's own
  bool restored = false;                          ///< the merges undid every split
};

/// Gap between two cells in units of b's side (0 when they touch).
inline std::int64_t gap_in_sides(const Cell& a, const Cell& b) {
  const std::int64_t dx = std::max<std::int64_t>({0, b.xmin() - a.xmax(), a.xmin() - b.xmax()});
  const std::int64_t dy = std::max<std::int64_t>({0, b.ymin() - a.ymax(), a.ymin() - b.ymax()});
  const std::int64_t d = std::max(dx, dy);
  return (d + b.size() - 1) / b.size();
}

/// Deepens in-domain leaf n by one level, records the ripple, merges it
/// back with the undeepening ripple, records that, and rolls everything back.
inline Propagation measure_propagation(Quadtree_2& qt, std::int32_t n) {
  Propagation p;
  const Cell cell = qt.node(n).cell();
  p.depth = cell.level;
  p.two_edge = qt.node(n).kind == Boundary_kind::two_edge_case;
  qt.begin_adaptation();
  try {
    qt.refine_leaves({n});
    const auto& j = qt.adaptation_journal();
    const std::size_t splits = j.size();
    for (std::size_t k = 1; k < splits; ++k) {
      const Cell& c = qt.node(j[k].node).cell();
      ++p.further;
      ++p.further_by_level[c.level];
      p.chain_by_level[c.level] = std::max(p.chain_by_level[c.level], j[k].chain);
      p.gap_by_level[c.level] = std::max(p.gap_by_level[c.level], gap_in_sides(cell, c));
    }
    qt.coarsen_nodes({n});
    const auto& after = qt.adaptation_journal();
    for (std::size_t k = splits; k < after.size(); ++k) {
      ++p.merges;
      if (after[k].node != n) ++p.merges_by_level[qt.node(after[k].node).cell().level];
    }
    p.restored = p.merges == splits;
  } catch (...) {
    qt.rollback_adaptation();
    throw;
  }
  qt.rollback_adaptation();
  return p;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
