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
#ifndef NONOBTUSE_QUADTREE_2_H
#define NONOBTUSE_QUADTREE_2_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Resource_limits.h>
#include <nonobtuse/internal/input/grid_domain.h>
#include <nonobtuse/internal/input/grid_frame.h>
#include <nonobtuse/internal/quadtree/border_walk.h>
#include <nonobtuse/internal/quadtree/cell.h>
#include <nonobtuse/internal/quadtree/classify_child.h>
#include <nonobtuse/internal/quadtree/conditions.h>
#include <nonobtuse/internal/quadtree/exterior_test.h>
#include <nonobtuse/internal/quadtree/node_store.h>
#include <nonobtuse/internal/quadtree/quad_node.h>
#include <nonobtuse/internal/quadtree/segment_box.h>
#include <nonobtuse/internal/quadtree/size_estimate.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace nonobtuse {

struct Quadtree_statistics {
  std::vector<std::size_t> leaves_per_level;
  std::size_t leaves = 0, interior = 0, exterior = 0, boundary = 0;
  std::size_t one_edge = 0, separate_edges = 0, two_edge = 0;
  std::size_t vertex_splits = 0, edge_splits = 0, balance_splits = 0;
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
  /// build, and any later refinement, before a split would pass it.
  template <class K>
  explicit Quadtree_2(const Polygonal_domain_2<K>& d, const Resource_limits& limits = {})
      : Quadtree_2(d.grid(), d.frame(), d.options().max_depth, limits) {}

  Quadtree_2(const Grid_domain& g, const Grid_frame& f, int max_depth, const Resource_limits& limits = {})
      : domain_(&g), frame_(f), max_depth_(max_depth), limits_(limits), max_leaves_(limits.leaf_limit()) {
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
  std::vector<std::int32_t> leaves() const {
    std::vector<std::int32_t> out, stack{root()};
    while (!stack.empty()) {
      const std::int32_t n = stack.back();
      stack.pop_back();
      if (node(n).is_leaf()) out.push_back(n);
      else
        for (int i = 3; i >= 0; --i) stack.push_back(node(n).first_child + i);
    }
    return out;
  }

  /// The leaf whose half-open cell [xmin, xmax) x [ymin, ymax) holds p (the
  /// root's upper and right sides count as inside). Descent from the root.
  std::int32_t locate(Grid_point p) const {
    std::int32_t n = root();
    while (!node(n).is_leaf()) {
      const Grid_point c = node(n).cell.center();
      n = node(n).first_child + (p.x >= c.x ? 1 : 0) + (p.y >= c.y ? 2 : 0);
    }
    return n;
  }

  /// The node across side s covering the same-size cell, or the leaf holding
  /// it if that is shallower; -1 outside the root. Walks up then down.
  std::int32_t neighbour(std::int32_t n, int s) const {
    const Cell target = node(n).cell.across(s);
    if (!target.inside_root()) return -1;
    std::int32_t a = n;
    while (!node(a).cell.contains(target)) a = node(a).parent;
    while (!node(a).is_leaf() && node(a).cell.level < target.level) {
      const int d = target.level - node(a).cell.level - 1;
      const int i = int((target.ix >> d) & 1) | (int((target.iy >> d) & 1) << 1);
      a = node(a).first_child + i;
    }
    return a;
  }

  /// The leaves touching side s of leaf n from the other side along a stretch
  /// of positive length, in counter-clockwise order of n's border.
  void leaves_across(std::int32_t n, int s, std::vector<std::int32_t>& out) const {
    out.clear();
    const std::int32_t m = neighbour(n, s);
    if (m < 0) return;
    // Descend to the leaves of m that touch the shared side (side s + 2 of m).
    // Each step pops one node and pushes at most two, so the stack never
    // holds more than one node per level plus one: a fixed array, no allocation.
    std::array<std::int32_t, 2 * max_supported_depth + 4> stack;
    std::size_t top = 0;
    stack[top++] = m;
    const int opposite = (s + 2) & 3;
    while (top > 0) {
      const std::int32_t a = stack[--top];
      if (node(a).is_leaf()) {
        out.push_back(a);
        continue;
      }
      // Children of a on its side `opposite`, pushed so that they pop in n's counter-clockwise order.
      static constexpr int on_side[4][2] = {{0, 1}, {1, 3}, {2, 3}, {0, 2}};  // a's bottom, right, top, left
      const int c0 = on_side[opposite][0], c1 = on_side[opposite][1];
      // n walks side s counter-clockwise; along the shared line that is the reverse of a's walk.
      const bool increasing = (s == bottom || s == right);
      const int first = increasing ? c0 : c1, second = increasing ? c1 : c0;
      stack[top++] = node(a).first_child + second;
      stack[top++] = node(a).first_child + first;
    }
  }

  /// Points strictly inside side s of an in-domain leaf that its in-domain
  /// neighbours put there (their corners in the closed domain), sorted
  /// counter-clockwise along the side. At most the midpoint for a balanced
  /// leaf; any number for a two-edge leaf, whose deeper neighbours the balance
  /// condition does not bound. Corners of exterior leaves are nobody's vertices.
  std::vector<Grid_point> side_points(std::int32_t n, int s) const {
    std::vector<Grid_point> out;
    std::vector<std::int32_t> across;
    append_side_points(n, s, out, across);
    return out;
  }
  /// The same, appended to `out`; `across` is scratch space (no allocation
  /// once it has grown, for callers that ask for many sides).
  void append_side_points(std::int32_t n, int s, std::vector<Grid_point>& out, std::vector<std::int32_t>& across) const {
    leaves_across(n, s, across);
    const Cell& c = node(n).cell;
    // Deeper leaves tile the side; their breakpoints are the candidate points.
    for (std::size_t i = 0; i + 1 < across.size(); ++i) {
      const Quad_node& m = node(across[i]);
      if (!m.in_domain() && !node(across[i + 1]).in_domain()) continue;
      const Cell& mc = m.cell;
      Grid_point p;
      switch (s) {
        case bottom:
          p = {mc.xmax(), c.ymin()};
          break;
        case right:
          p = {c.xmax(), mc.ymax()};
          break;
        case top:
          p = {mc.xmin(), c.ymax()};
          break;
        default:
          p = {c.xmin(), mc.ymin()};
          break;
      }
      if (point_in_closed_domain(n, p)) out.push_back(p);
    }
  }

  /// Is a point of the closed leaf n in the closed domain? Decided locally
  /// from the leaf's class and its (at most two) properly intersecting edges.
  bool point_in_closed_domain(std::int32_t n, Grid_point p) const {
    const Quad_node& q = node(n);
    if (q.cls == Quad_class::interior) return true;
    if (q.cls == Quad_class::exterior) return false;
    auto left = [&](std::int32_t e) {
      const Grid_edge& g = domain_->edges[std::size_t(e)];
      return orientation(g.source, g.target, p) >= 0;
    };
    switch (q.kind) {
      case Boundary_kind::one_edge:
        return left(q.edges[0]);
      case Boundary_kind::separate_edges:
        return left(q.edges[0]) || left(q.edges[1]);
      default:
        return left(q.edges[0]) && left(q.edges[1]);
    }
  }

  /// The properly intersecting edges of a leaf, clipped to its closed square.
  std::vector<Clipped_edge> clipped_edges(std::int32_t n) const {
    std::vector<Clipped_edge> out;
    const Quad_node& q = node(n);
    for (std::int32_t k = 0; k < q.proper_edges; ++k) {
      const Grid_edge& g = domain_->edges[std::size_t(q.edges[std::size_t(k)])];
      Rational t0, t1;
      internal::clip_parameters(q.cell, g.source, g.target, t0, t1);
      out.push_back({q.edges[std::size_t(k)], internal::point_at(g.source, g.target, t0),
                     internal::point_at(g.source, g.target, t1)});
    }
    return out;
  }

  const Quadtree_statistics& statistics() const { return stats_; }

  /// Bytes held by the node array (its capacity) and the nodes' edge lists on
  /// the heap (each block counted as glibc's malloc rounds it: 16-byte
  /// multiples with an 8-byte header, at least 32 bytes).
  std::size_t memory_bytes() const {
    std::size_t b = nodes_.capacity() * sizeof(Quad_node);
    for (std::size_t i = 0; i < nodes_.size(); ++i) b += nodes_[i].edges.heap_bytes();
    return b;
  }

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

  void begin_adaptation() {
    if (open_++ > 0) return;
    journal_.clear();
    saved_splits_ = {stats_.vertex_splits, stats_.edge_splits, stats_.balance_splits};
  }
  void commit_adaptation() {
    if (open_ == 0) throw Error("commit_adaptation: no adaptation is open");
    if (--open_ > 0) return;
    free_blocks_.insert(free_blocks_.end(), pending_free_.begin(), pending_free_.end());
    pending_free_.clear();
    log_ = std::move(journal_);
    journal_.clear();
    finish_statistics();
  }
  /// Undoes every split and merge of the open transaction, newest first.
  void rollback_adaptation() {
    if (open_ == 0) throw Error("rollback_adaptation: no adaptation is open");
    open_ = 0;
    for (auto it = journal_.rbegin(); it != journal_.rend(); ++it) {
      Quad_node& n = nodes_[std::size_t(it->node)];
      if (it->split) {
        for (int i = 0; i < 4; ++i) count_leaf(nodes_[std::size_t(it->block + i)], -1);
        n.first_child = -1;
        n.split_origin = Split_origin::none;
        count_leaf(n, +1);
        if (it->appended) nodes_.shrink_to(std::size_t(it->block));  // newest block is the last one
        else free_blocks_.push_back(it->block);
      } else {
        count_leaf(n, -1);
        n.first_child = it->block;
        n.split_origin = it->origin;
        for (int i = 0; i < 4; ++i) {
          nodes_[std::size_t(it->block + i)].freed = false;
          count_leaf(nodes_[std::size_t(it->block + i)], +1);
        }
        pending_free_.pop_back();  // pushed by this merge, after every later one was undone
      }
    }
    journal_.clear();
    stats_.vertex_splits = saved_splits_[0];
    stats_.edge_splits = saved_splits_[1];
    stats_.balance_splits = saved_splits_[2];
    finish_statistics();
  }
  bool adaptation_open() const { return open_ > 0; }
  /// The steps of the open transaction, or of the last committed one.
  const std::vector<Adaptation_step>& adaptation_journal() const { return open_ > 0 ? journal_ : log_; }

  /// Splits every listed in-domain leaf once, then enforces the vertex and
  /// edge conditions on the new quads (only a two-edge leaf's children can
  /// need them: section 6) and restores the balance condition with one ripple
  /// seeded by the new leaves. Throws (and undoes everything) for a node that
  /// is not a leaf, an exterior leaf, or a leaf at the depth limit.
  void refine_leaves(const std::vector<std::int32_t>& leaves) {
    Scoped_adaptation t(*this);
    std::vector<std::int32_t> children;
    const std::size_t first_step = journal_.size();
    for (std::int32_t n : leaves) {
      if (n < 0 || std::size_t(n) >= nodes_.size() || node(n).freed)
        throw Error("refine: node " + std::to_string(n) + " is not in the quadtree");
      if (!node(n).is_leaf()) {
        bool listed_twice = false;  // a batch may name a leaf twice; split it once
        for (std::size_t k = first_step; k < journal_.size(); ++k) listed_twice |= journal_[k].node == n;
        if (listed_twice) continue;
        throw Error("refine: " + describe_cell(node(n).cell) + " is not a leaf");
      }
      if (!node(n).in_domain()) throw Error("refine: " + describe_cell(node(n).cell) + " is exterior to the domain");
      if (node(n).cell.level >= max_depth_)
        throw Depth_limit_error("refine: " + describe_cell(node(n).cell) + " is at the depth limit " +
                                std::to_string(max_depth_) + " (raise --max-depth, at most " +
                                std::to_string(max_supported_depth) + ")");
      split(n, Split_origin::refinement, 0);
      for (int i = 0; i < 4; ++i) children.push_back(node(n).first_child + i);
    }
    enforce_conditions(children);
    std::vector<std::vector<std::int32_t>> buckets(std::size_t(max_depth_) + 2);
    for (std::size_t k = first_step; k < journal_.size(); ++k)
      for (int i = 0; i < 4; ++i) {
        const std::int32_t c = journal_[k].block + i;
        if (node(c).is_leaf()) buckets[std::size_t(node(c).cell.level)].push_back(c);
      }
    rebalance(buckets);
    t.commit();
  }

  /// Section 6: deepen one in-domain leaf after the base level, then restore
  /// the balance condition locally. Returns the leaves created. Transactional.
  std::vector<std::int32_t> refine_leaf(std::int32_t n) {
    Scoped_adaptation t(*this);
    const std::size_t first_step = journal_.size();
    refine_leaves({n});
    std::vector<std::int32_t> created;
    for (std::size_t k = first_step; k < journal_.size(); ++k)
      for (int i = 0; i < 4; ++i)
        if (node(journal_[k].block + i).is_leaf()) created.push_back(journal_[k].block + i);
    t.commit();
    return created;
  }

  /// Can the four children of internal node p be merged back into p
  /// (section 6.2)? They must be leaves created after the base level, p must
  /// satisfy the vertex and edge conditions as a leaf, and the balance
  /// condition must hold afterwards: no leaf across p's sides more than one
  /// level deeper than p, unless p itself is exempt (two-edge).
  bool can_merge(std::int32_t p) const {
    if (p < 0 || std::size_t(p) >= nodes_.size()) return false;
    const Quad_node& q = node(p);
    if (q.freed || q.is_leaf()) return false;
    for (int i = 0; i < 4; ++i) {
      const Quad_node& c = node(q.first_child + i);
      if (!c.is_leaf() || !c.adapted) return false;
    }
    if (split_reason(q).kind != internal::Split_reason::none) return false;
    if (!balanceable(q)) return true;
    std::vector<std::int32_t> across;
    for (int s = 0; s < 4; ++s) {
      leaves_across(p, s, across);
      for (std::int32_t m : across)
        if (node(m).cell.level > q.cell.level + 1) return false;
    }
    return true;
  }

  /// Section 6.2: merges each listed node whose children can be merged
  /// (deepest first), then ripples: a neighbour that had been split only for
  /// the balance condition is merged too when the balance condition allows.
  /// Returns the number of merges. Nodes that cannot be merged are skipped.
  std::size_t coarsen_nodes(std::vector<std::int32_t> parents) {
    Scoped_adaptation t(*this);
    std::sort(parents.begin(), parents.end(), [&](std::int32_t a, std::int32_t b) {
      return node(a).cell.level > node(b).cell.level || (node(a).cell.level == node(b).cell.level && a < b);
    });
    std::size_t merges = 0;
    std::vector<std::int32_t> work, across;
    for (std::int32_t p : parents) {
      if (!can_merge(p)) continue;
      work.assign(1, p);
      while (!work.empty()) {
        const std::int32_t x = work.back();
        work.pop_back();
        if (!can_merge(x)) continue;
        merge(x);
        ++merges;
        for (int s = 0; s < 4; ++s) {
          leaves_across(x, s, across);
          for (std::int32_t m : across) {
            const std::int32_t up = node(m).parent;
            if (up >= 0 && up != x && node(up).split_origin == Split_origin::balance) work.push_back(up);
          }
        }
      }
    }
    t.commit();
    return merges;
  }

  /// "[x0, x1] x [y0, y1] (level d)" in world coordinates, for messages.
  std::string describe_cell(const Cell& c) const {
    return "quad [" + to_decimal_string(frame_.world_x(c.xmin())) + ", " + to_decimal_string(frame_.world_x(c.xmax())) +
           "] x [" + to_decimal_string(frame_.world_y(c.ymin())) + ", " + to_decimal_string(frame_.world_y(c.ymax())) +
           "] (level " + std::to_string(c.level) + ")";
  }

 private:
  std::string describe_edge(long e) const {
    return "edge from " + domain_->source_label(std::size_t(e)) + " to " + domain_->target_label(std::size_t(e));
  }

  /// Fills edges/proper_edges/cls/kind of a fresh child from its parent's closed edge list.
  void classify_child(std::int32_t child, std::int32_t parent) {
    const Quad_node& p = nodes_[std::size_t(parent)];
    const Quad_node* siblings[4];
    for (int i = 0; i < 4; ++i) siblings[i] = &nodes_[std::size_t(p.first_child + i)];
    internal::classify_child(*domain_, p, siblings, nodes_[std::size_t(child)], scratch_proper_, scratch_touching_);
  }

  void set_kind(Quad_node& q) const { q.kind = internal::boundary_kind(*domain_, q); }

  /// Why quad n must be subdivided by the vertex or edge condition.
  internal::Split_reason split_reason(const Quad_node& q) const { return internal::split_reason(*domain_, q); }

  [[noreturn]] void depth_limit(const Quad_node& q, const internal::Split_reason& r) const {
    std::string what;
    switch (r.kind) {
      case internal::Split_reason::vertex:
        what = "vertex " + domain_->source_label(std::size_t(r.a)) + " lies on it, not at a corner";
        break;
      case internal::Split_reason::too_many_edges:
        what = "three edges cross it: " + describe_edge(r.a) + "; " + describe_edge(r.b) + "; " + describe_edge(r.c);
        break;
      default: {
        const auto s = internal::shared_vertex(*domain_, std::size_t(r.a), std::size_t(r.b));
        if (s.exists)
          what = "the acute angle at vertex " + domain_->target_label(s.in) + " between " + describe_edge(long(s.in)) +
                 " and " + describe_edge(long(s.out)) + " needs smaller quads";
        else what = "two edges whose domain sides meet cross it: " + describe_edge(r.a) + "; " + describe_edge(r.b);
      }
    }
    throw Depth_limit_error("depth limit " + std::to_string(max_depth_) + " reached at " + describe_cell(q.cell) +
                            ": " + what + " (raise --max-depth, at most " + std::to_string(max_supported_depth) + ")");
  }

  /// A split adds three leaves; refuse it, before any allocation, if that passes the limit.
  void check_leaf_limit(std::int32_t n, Split_origin why) const {
    if (stats_.leaves + 3 <= max_leaves_) return;
    const char* what = why == Split_origin::balance     ? "the balance condition"
                       : why == Split_origin::condition ? "the vertex or edge condition"
                                                        : "a refinement";
    throw Leaf_limit_error("leaf limit reached: the quadtree has " + std::to_string(stats_.leaves) +
                           " leaves (max depth so far " + std::to_string(deepest_level()) + ") and splitting " +
                           describe_cell(node(n).cell) + " for " + what + " would pass the " + limits_.describe());
  }

  int deepest_level() const {
    for (std::size_t l = level_count_.size(); l-- > 0;)
      if (level_count_[l] > 0) return int(l);
    return 0;
  }

  void split(std::int32_t n, Split_origin why, std::int32_t chain) {
    check_leaf_limit(n, why);
    std::int32_t first;
    bool appended = false;
    if (!free_blocks_.empty()) {
      first = free_blocks_.back();
      free_blocks_.pop_back();
    } else {
      first = std::int32_t(nodes_.size());
      nodes_.grow_by(4);
      appended = true;
    }
    count_leaf(nodes_[std::size_t(n)], -1);
    for (int i = 0; i < 4; ++i) {
      Quad_node c;
      c.cell = nodes_[std::size_t(n)].cell.child(i);
      c.parent = n;
      c.adapted = open_ > 0;
      nodes_[std::size_t(first + i)] = std::move(c);
    }
    nodes_[std::size_t(n)].first_child = first;
    nodes_[std::size_t(n)].split_origin = why;
    for (int i = 0; i < 4; ++i) {
      classify_child(first + i, n);
      count_leaf(nodes_[std::size_t(first + i)], +1);
    }
    if (open_ > 0) {
      Adaptation_step st;
      st.split = true;
      st.node = n;
      st.origin = why;
      st.chain = chain;
      st.block = first;
      st.appended = appended;
      journal_.push_back(st);
      const std::size_t b = std::size_t((first - 1) / 4);
      if (chain_of_block_.size() <= b) chain_of_block_.resize(b + 1, 0);
      chain_of_block_[b] = chain;
    }
  }

  /// Section 6.2: the four leaf children of p are removed; p is a leaf again.
  void merge(std::int32_t p) {
    Quad_node& q = nodes_[std::size_t(p)];
    Adaptation_step st;
    st.split = false;
    st.node = p;
    st.origin = q.split_origin;
    st.block = q.first_child;
    for (int i = 0; i < 4; ++i) {
      count_leaf(nodes_[std::size_t(q.first_child + i)], -1);
      nodes_[std::size_t(q.first_child + i)].freed = true;
    }
    q.first_child = -1;
    q.split_origin = Split_origin::none;
    count_leaf(q, +1);
    pending_free_.push_back(st.block);
    journal_.push_back(st);
  }

  /// Opens a transaction unless one is open; rolls back on unwinding unless committed.
  class Scoped_adaptation {
   public:
    explicit Scoped_adaptation(Quadtree_2& t) : t_(t), nested_(t.open_ > 0) { t_.begin_adaptation(); }
    void commit() {
      if (!done_) t_.commit_adaptation();
      done_ = true;
    }
    /// Unwinding: the outermost transaction undoes everything; a nested one
    /// only closes its level and leaves the undo to the outer one.
    ~Scoped_adaptation() {
      if (done_) return;
      if (nested_) --t_.open_;
      else t_.rollback_adaptation();
    }
    Scoped_adaptation(const Scoped_adaptation&) = delete;
    Scoped_adaptation& operator=(const Scoped_adaptation&) = delete;

   private:
    Quadtree_2& t_;
    bool nested_;
    bool done_ = false;
  };

  /// Incremental leaf counts: +1 when q becomes a leaf, -1 when it stops being one.
  void count_leaf(const Quad_node& q, int sign) {
    Quadtree_statistics& s = stats_;
    auto add = [sign](std::size_t& c) { c = std::size_t(std::int64_t(c) + sign); };
    if (level_count_.size() < std::size_t(max_supported_depth) + 2)
      level_count_.resize(std::size_t(max_supported_depth) + 2, 0);
    add(s.leaves);
    add(level_count_[std::size_t(q.cell.level)]);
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
  void finish_statistics() {
    int top = 0;
    for (std::size_t l = 0; l < level_count_.size(); ++l)
      if (level_count_[l] > 0) top = int(l);
    stats_.max_depth = top;
    stats_.leaves_per_level.assign(level_count_.begin(), level_count_.begin() + top + 1);
    stats_dirty_ = false;
  }

  bool balanceable(const Quad_node& q) const {
    return q.cls != Quad_class::exterior && q.kind != Boundary_kind::two_edge_case;
  }

  /// Ripple balance: every leaf in the buckets (by level, deepest first)
  /// subdivides its too-shallow, balanceable side neighbours.
  void rebalance(std::vector<std::vector<std::int32_t>>& buckets) {
    for (int level = int(buckets.size()) - 1; level >= 2; --level) {
      for (std::size_t k = 0; k < buckets[std::size_t(level)].size(); ++k) {
        const std::int32_t n = buckets[std::size_t(level)][k];
        if (!node(n).is_leaf()) continue;
        for (int s = 0; s < 4; ++s) {
          if (across_is_sibling(node(n).cell, s)) continue;  // a node of n's own level: never too shallow
          for (;;) {
            const std::int32_t m = neighbour(n, s);
            if (m < 0 || !node(m).is_leaf() || node(m).cell.level >= level - 1 || !balanceable(node(m))) break;
            split(m, Split_origin::balance, open_ > 0 ? chain_of(n) + 1 : 0);
            ++stats_.balance_splits;
            for (int i = 0; i < 4; ++i) buckets[std::size_t(node(m).cell.level + 1)].push_back(node(m).first_child + i);
          }
        }
      }
    }
  }

  /// Does side s of c face a sibling (a child of the same parent)?
  static bool across_is_sibling(const Cell& c, int s) {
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
  void balance_base() {
    std::vector<std::vector<std::int32_t>> buckets(std::size_t(max_supported_depth) + 2);
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      if (!nodes_[i].is_leaf()) buckets[std::size_t(nodes_[i].cell.level)].push_back(std::int32_t(i));
    for (int level = int(buckets.size()) - 1; level >= 1; --level) {
      std::vector<std::int32_t>& bucket = buckets[std::size_t(level)];
      for (std::size_t k = 0; k < bucket.size(); ++k) {
        const std::int32_t p = bucket[k];
        for (int s = 0; s < 4; ++s) {
          if (across_is_sibling(node(p).cell, s)) continue;  // a node of p's own level
          for (;;) {
            const std::int32_t m = neighbour(p, s);
            if (m < 0 || !node(m).is_leaf() || node(m).cell.level >= level || !balanceable(node(m))) break;
            split(m, Split_origin::balance, 0);
            ++stats_.balance_splits;
            buckets[std::size_t(node(m).cell.level)].push_back(m);
          }
        }
      }
      std::vector<std::int32_t>().swap(bucket);
    }
  }

  /// Breadth-first, level by level: subdivide while the vertex or edge condition holds.
  void enforce_conditions(std::vector<std::int32_t> current) {
    std::vector<std::int32_t> next;
    while (!current.empty()) {
      next.clear();
      for (std::int32_t n : current) {
        const internal::Split_reason why = split_reason(node(n));
        if (why.kind == internal::Split_reason::none) continue;
        if (node(n).cell.level >= max_depth_) depth_limit(node(n), why);
        (why.kind == internal::Split_reason::vertex ? stats_.vertex_splits : stats_.edge_splits) += 1;
        split(n, Split_origin::condition, open_ > 0 ? chain_of(n) : 0);
        for (int i = 0; i < 4; ++i) next.push_back(node(n).first_child + i);
      }
      current.swap(next);
    }
  }

  void build() {
    const auto t0 = std::chrono::steady_clock::now();
    nodes_.clear();
    Quad_node r;
    r.cell = Cell{0, 0, 0};
    std::vector<std::int32_t> proper, touching;
    for (std::size_t e = 0; e < domain_->edges.size(); ++e) {
      const Grid_edge& g = domain_->edges[e];
      (internal::meets_open_box(r.cell, g.source, g.target) ? proper : touching).push_back(std::int32_t(e));
    }
    r.proper_edges = std::int32_t(proper.size());
    r.edges.assign(proper.data(), proper.data() + proper.size(), touching.data(), touching.data() + touching.size());
    // The domain lies in the closed root. If no edge meets the open root the
    // domain fills it; the root's border is exterior (or on the curve).
    r.cls = r.proper_edges > 0 ? Quad_class::boundary : Quad_class::interior;
    r.border_class = Quad_class::exterior;
    set_kind(r);
    nodes_.grow_by(1);
    nodes_[0] = std::move(r);
    count_leaf(nodes_[0], +1);  // the leaf count the limit checks; compute_statistics() recounts at the end

    enforce_conditions({root()});
    const auto t1 = std::chrono::steady_clock::now();

    balance_base();
    const auto t2 = std::chrono::steady_clock::now();
    stats_.build_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    stats_.balance_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    compute_statistics();
  }

  /// Statistics from scratch (after the base build); adaptation keeps them
  /// up to date incrementally (count_leaf).
  void compute_statistics() {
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

  /// The balance-ripple chain length of the split that created leaf n (0 for base nodes).
  std::int32_t chain_of(std::int32_t n) const {
    if (!node(n).adapted) return 0;
    const std::size_t b = std::size_t((n - 1) / 4);  // sibling blocks start at 1, 5, 9, ... (the root is node 0)
    return b < chain_of_block_.size() ? chain_of_block_[b] : 0;
  }

  const Grid_domain* domain_;
  Grid_frame frame_;
  int max_depth_;
  Resource_limits limits_;
  std::size_t max_leaves_;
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
  std::vector<std::int32_t> scratch_proper_, scratch_touching_;  // classify_child's buffers
};

}  // namespace nonobtuse

#endif
