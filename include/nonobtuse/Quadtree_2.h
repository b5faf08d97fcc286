// Quadtree_2: the 2:1-balanced quadtree of paper sections 3 and 4 over a
// Polygonal_domain_2, with exterior filtering.
//
// Construction is breadth-first, level by level: a quad is subdivided while
// the vertex or edge condition holds (internal/quadtree/conditions.h); each
// child is classified from its parent and siblings alone
// (internal/quadtree/classify_child.h, exterior_test.h, border_walk.h), and
// exterior quads are never subdivided. Then the balance condition is
// restored by a ripple from the deepest level up: a leaf with a side
// neighbour more than one level deeper is subdivided unless it is exterior or
// a two-edge case (paper section 3.3). Everything is integer arithmetic on the
// grid; the build uses no GMP.
//
// Built for what comes next: nodes live in one array with parent/child
// links, so a leaf can be deepened later (refine_leaf) with balance
// propagating locally, neighbours are found by walking up and down from the
// node (no global search), and points are located by descent.
//
// This header is the interface: the class with its documented members.
// The member functions are defined in internal/quadtree/, one file per idea:
// tree_queries.h (location, neighbours, side points), build.h (the
// breadth-first build and splits), balance.h (the balance ripples),
// leaf_counts.h (statistics), adaptation_journal.h (section 6 transactions)
// and refine_and_coarsen.h (section 6 operations).
#ifndef NONOBTUSE_QUADTREE_2_H
#define NONOBTUSE_QUADTREE_2_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Resource_limits.h>
#include <nonobtuse/internal/input/grid_domain.h>
#include <nonobtuse/internal/input/grid_frame.h>
#include <nonobtuse/internal/quadtree/cell.h>
#include <nonobtuse/internal/quadtree/conditions.h>
#include <nonobtuse/internal/quadtree/node_store.h>
#include <nonobtuse/internal/quadtree/quad_node.h>
#include <nonobtuse/internal/quadtree/size_estimate.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace nonobtuse {

struct Quadtree_statistics {
  std::vector<std::size_t> leaves_per_level;
  std::size_t leaves = 0, interior = 0, exterior = 0, boundary = 0;
  std::size_t one_edge = 0, separate_edges = 0, two_edge = 0;
  std::size_t vertex_splits = 0, edge_splits = 0, balance_splits = 0;
  std::size_t border_walks = 0;  ///< children whose class took Theorem 1's border walk
  int max_depth = 0;
  double build_ms = 0, balance_ms = 0;
};

/// The part of an input edge inside a leaf: exact entry and exit points on its
/// border (grid units), in the direction of the edge.
struct Clipped_edge {
  std::int32_t edge = -1;
  Rational_point entry, exit;
};

class Quadtree_2 {
 public:
  /// The domain must outlive the quadtree. Refuses (Leaf_limit_error) a
  /// domain whose estimated tree is above the leaf limit, and stops the
  /// build, and any later refinement, before a split would pass it. The
  /// vertex and edge conditions are enforced on `threads` threads (0: one
  /// per hardware thread); the tree, its node ids and its statistics are the
  /// same for every value.
  template <class K>
  explicit Quadtree_2(const Polygonal_domain_2<K>& d, const Resource_limits& limits = {}, int threads = 1)
      : Quadtree_2(d.grid(), d.frame(), d.options().max_depth, limits, threads) {}

  Quadtree_2(const Grid_domain& g, const Grid_frame& f, int max_depth, const Resource_limits& limits = {},
             int threads = 1)
      : domain_(&g),
        frame_(f),
        max_depth_(max_depth),
        limits_(limits),
        max_leaves_(limits.leaf_limit()),
        threads_(threads) {
    estimate_ = internal::estimate_quadtree_size(g);
    internal::refuse_if_above_limit(estimate_, limits_);
    build();
  }

  const Grid_domain& domain() const { return *domain_; }
  const Grid_frame& frame() const { return frame_; }
  int max_depth_limit() const { return max_depth_; }
  /// The leaf limit every split checks (refinements after the build too).
  const Resource_limits& limits() const { return limits_; }
  void set_limits(const Resource_limits& limits) {
    limits_ = limits;
    max_leaves_ = limits.leaf_limit();
  }
  /// The size estimated from the domain before the build (no size bound).
  const Quadtree_size_estimate& size_estimate() const { return estimate_; }

  std::size_t number_of_nodes() const { return nodes_.size(); }
  const Quad_node& node(std::int32_t i) const { return nodes_[std::size_t(i)]; }
  static constexpr std::int32_t root() { return 0; }

  /// All leaves, depth-first in child order.
  std::vector<std::int32_t> leaves() const;

  /// The leaf whose half-open cell [xmin, xmax) x [ymin, ymax) holds p (the
  /// root's upper and right sides count as inside). Descent from the root.
  std::int32_t locate(Grid_point p) const;

  /// The node across side s covering the same-size cell, or the leaf holding
  /// it if that is shallower; -1 outside the root. Walks up then down.
  std::int32_t neighbour(std::int32_t n, int s) const;

  /// The leaves touching side s of leaf n from the other side along a stretch
  /// of positive length, in counter-clockwise order of n's border.
  void leaves_across(std::int32_t n, int s, std::vector<std::int32_t>& out) const;

  /// Points strictly inside side s of an in-domain leaf that its in-domain
  /// neighbours put there (their corners in the closed domain), sorted
  /// counter-clockwise along the side. At most the midpoint for a balanced
  /// leaf; any number for a two-edge leaf, whose deeper neighbours the balance
  /// condition does not bound. Corners of exterior leaves are nobody's vertices.
  std::vector<Grid_point> side_points(std::int32_t n, int s) const;

  /// The same, appended to `out`; `across` is scratch space (no allocation
  /// once it has grown, for callers that ask for many sides).
  void append_side_points(std::int32_t n, int s, std::vector<Grid_point>& out, std::vector<std::int32_t>& across) const;

  /// Is a point of the closed leaf n in the closed domain? Decided locally
  /// from the leaf's class and its (at most two) properly intersecting edges.
  bool point_in_closed_domain(std::int32_t n, Grid_point p) const;

  /// The properly intersecting edges of a leaf, clipped to its closed square.
  std::vector<Clipped_edge> clipped_edges(std::int32_t n) const;

  const Quadtree_statistics& statistics() const { return stats_; }

  /// Bytes held by the node array (its capacity) and the nodes' edge lists on
  /// the heap (each block counted as glibc's malloc rounds it: 16-byte
  /// multiples with an 8-byte header, at least 32 bytes).
  std::size_t memory_bytes() const;

  // ---- Section 6: adaptation after the base level ---------------------------
  //
  // Every adaptation is a transaction. Splits and merges are journaled; an
  // operation that throws (depth limit, a leaf that cannot be split) undoes
  // the journal in reverse order, so tree, free list and statistics are
  // exactly as before. A caller that must do more work before the change is
  // final (the adaptive mesh re-triangulates and checks the changed leaves)
  // opens the transaction itself with begin_adaptation() and ends it with
  // commit_adaptation() or rollback_adaptation(); operations called inside an
  // open transaction only add to its journal.
  //
  // Node ids: a split takes a block of four sibling slots from the free list
  // (the most recently freed first) or appends one; a merge returns its
  // children's block to the free list when the transaction commits (never
  // earlier, so a rollback can re-attach them intact). Ids of nodes that stay
  // in the tree never change.

  /// One step of the journal: `node` was split (its four children appended or
  /// taken from the free list) or merged (its four leaf children removed).
  struct Adaptation_step {
    bool split = true;
    std::int32_t node = -1;
    Split_origin origin = Split_origin::none;  ///< why it was split; for a merge, why it had been
    /// Balance ripple: the number of splits in the chain from the refined
    /// leaf to this one (0 for a leaf the caller refined). Theorem 2's distance.
    std::int32_t chain = 0;
    std::int32_t block = -1;
    bool appended = false;
  };

  void begin_adaptation();
  void commit_adaptation();
  /// Undoes every split and merge of the open transaction, newest first.
  void rollback_adaptation();
  bool adaptation_open() const { return open_ > 0; }
  /// The steps of the open transaction, or of the last committed one.
  const std::vector<Adaptation_step>& adaptation_journal() const { return open_ > 0 ? journal_ : log_; }

  /// Splits every listed in-domain leaf once, then enforces the vertex and
  /// edge conditions on the new quads (only a two-edge leaf's children can
  /// need them: section 6) and restores the balance condition with one ripple
  /// seeded by the new leaves. Throws (and undoes everything) for a node that
  /// is not a leaf, an exterior leaf, or a leaf at the depth limit.
  void refine_leaves(const std::vector<std::int32_t>& leaves);

  /// Section 6: deepen one in-domain leaf after the base level, then restore
  /// the balance condition locally. Returns the leaves created. Transactional.
  std::vector<std::int32_t> refine_leaf(std::int32_t n);

  /// Can the four children of internal node p be merged back into p
  /// (section 6.2)? They must be leaves created after the base level, p must
  /// satisfy the vertex and edge conditions as a leaf, and the balance
  /// condition must hold afterwards: no leaf across p's sides more than one
  /// level deeper than p, unless p itself is exempt (two-edge).
  bool can_merge(std::int32_t p) const;

  /// Section 6.2: merges each listed node whose children can be merged
  /// (deepest first), then ripples: a neighbour that had been split only for
  /// the balance condition is merged too when the balance condition allows.
  /// Returns the number of merges. Nodes that cannot be merged are skipped.
  std::size_t coarsen_nodes(std::vector<std::int32_t> parents);

  /// "[x0, x1] x [y0, y1] (level d)" in world coordinates, for messages.
  std::string describe_cell(const Cell& c) const;

 private:
  // Construction: breadth-first build under the vertex and edge conditions,
  // child classification, splits and the leaf limit (internal/quadtree/build.h).
  void build();
  void build_levels();
  void enforce_conditions(std::vector<std::int32_t> current);
  void split(std::int32_t n, Split_origin why, std::int32_t chain);
  void classify_child(std::int32_t child, std::int32_t parent);
  void set_kind(Quad_node& q) const;
  internal::Split_reason split_reason(const Quad_node& q) const;
  [[noreturn]] void depth_limit(const Quad_node& q, const internal::Split_reason& r) const;
  void check_leaf_limit(std::int32_t n, Split_origin why) const;
  int deepest_level() const;
  std::string describe_edge(long e) const;
  // The balance condition: the base tree's ripple and the adaptation's
  // leaf ripple (internal/quadtree/balance.h).
  void balance_base();
  void rebalance(std::vector<std::vector<std::int32_t>>& buckets);
  bool balanceable(const Quad_node& q) const;
  static bool across_is_sibling(const Cell& c, int s);
  std::int32_t descend_toward(std::int32_t a, int level, const Cell& target) const;
  // Leaf counts behind statistics() (internal/quadtree/leaf_counts.h).
  void count_leaf(const Quad_node& q, int sign);
  void finish_statistics();
  void compute_statistics();
  // Section 6 transactions: merges, the journal's scope, ripple chains
  // (internal/quadtree/adaptation_journal.h).
  void merge(std::int32_t p);
  std::int32_t chain_of(std::int32_t n) const;
  class Scoped_adaptation;

  const Grid_domain* domain_;
  Grid_frame frame_;
  int max_depth_;
  Resource_limits limits_;
  std::size_t max_leaves_;
  int threads_;  // the base build's (build_levels)
  Quadtree_size_estimate estimate_;
  internal::Chunked_array<Quad_node> nodes_;
  Quadtree_statistics stats_;
  std::vector<std::size_t> level_count_;
  // Section 6 adaptation state (see begin_adaptation).
  int open_ = 0;
  std::vector<Adaptation_step> journal_, log_;
  std::vector<std::int32_t> free_blocks_, pending_free_;
  std::array<std::size_t, 3> saved_splits_{};
  std::vector<std::int32_t> chain_of_block_;
  bool stats_dirty_ = false;
  bool base_build_ = false;  // build() is running: splits count only leaves and levels (see split)
  std::vector<std::int32_t> scratch_proper_, scratch_touching_;  // classify_child's buffers
  std::vector<std::uint8_t> scratch_contacts_;                   // a split's child_contacts
};

}  // namespace nonobtuse

// The member functions' definitions: machinery, one file per idea, in this
// order (refine_and_coarsen.h needs adaptation_journal.h's scope class).
#include <nonobtuse/internal/quadtree/adaptation_journal.h>
#include <nonobtuse/internal/quadtree/balance.h>
#include <nonobtuse/internal/quadtree/build.h>
#include <nonobtuse/internal/quadtree/leaf_counts.h>
#include <nonobtuse/internal/quadtree/refine_and_coarsen.h>
#include <nonobtuse/internal/quadtree/tree_queries.h>

#endif
