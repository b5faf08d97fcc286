// A size bound on top of the base level (nonobtuse-mesh --max-size H): every
// in-domain leaf is split until its side is at most H (world units), with the
// balance ripple after each batch. Exact: the side of a level-l leaf is
// root_side / 2^l, compared with H as rationals.
#ifndef NONOBTUSE_INTERNAL_ADAPT_REFINE_TO_SIZE_H
#define NONOBTUSE_INTERNAL_ADAPT_REFINE_TO_SIZE_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Quadtree_2.h>

#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {

/// The shallowest level whose quads have side at most h (h > 0).
inline int level_for_size(const Grid_frame& f, const Rational& h) {
  if (h <= 0) throw Error("--max-size must be positive");
  int level = 0;
  Rational side = f.side();
  while (side > h) {
    side /= 2;
    ++level;
    if (level > max_supported_depth) break;
  }
  return level;
}

/// Throws Depth_limit_error if a size bound needs quads of `level`, below the depth limit.
inline void check_size_level(int level, int max_depth) {
  if (level > max_depth)
    throw Depth_limit_error("--max-size needs quads of level " + std::to_string(level) + ", below the depth limit " +
                            std::to_string(max_depth) + " (raise --max-depth, at most " +
                            std::to_string(max_supported_depth) + ", or use a larger size)");
}

/// Splits in-domain leaves shallower than `level` in batches (Quadtree_2::refine_leaves);
/// throws Depth_limit_error, with the tree unchanged, if `level` is below the depth limit.
inline std::size_t refine_tree_to_level(Quadtree_2& qt, int level) {
  check_size_level(level, qt.max_depth_limit());
  std::size_t splits = 0;
  for (;;) {
    std::vector<std::int32_t> marks;
    for (std::int32_t n : qt.leaves())
      if (qt.node(n).in_domain() && qt.node(n).cell().level < level) marks.push_back(n);
    if (marks.empty()) return splits;
    splits += marks.size();
    qt.refine_leaves(marks);
  }
}

}  // namespace internal
}  // namespace nonobtuse

#endif
