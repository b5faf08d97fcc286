// Quadtree_2's construction (paper sections 3-5): the root's edge lists,
// then breadth-first, level by level, a quad is subdivided while the vertex
// or edge condition holds (conditions.h); each fresh child is classified from
// its parent and its siblings alone (classify_child.h, exterior_test.h,
// border_walk.h). A split checks the leaf limit before it allocates and
// takes its four sibling slots from the free list or the end of the array.
// The class first, outside the guard: included on its own, this file then
// comes back through Quadtree_2.h's list of definitions, in its order.
#include <nonobtuse/Quadtree_2.h>
#ifndef NONOBTUSE_INTERNAL_QUADTREE_BUILD_H
#define NONOBTUSE_INTERNAL_QUADTREE_BUILD_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/mesh/parallel_chunks.h>
#include <nonobtuse/internal/quadtree/classify_child.h>
#include <nonobtuse/internal/quadtree/corner_class.h>
#include <nonobtuse/internal/quadtree/segment_box.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace nonobtuse {

/// Fills edges/proper_edges/cls/kind of a fresh child from its parent's closed edge list
/// (scratch_contacts_ holds child_contacts of the parent).
inline void Quadtree_2::classify_child(std::int32_t child, std::int32_t parent) {
  const auto node_of = [this](std::int32_t id) -> const Quad_node& { return nodes_[std::size_t(id)]; };
  internal::classify_child(*domain_, node_of, parent, nodes_[std::size_t(child)], scratch_contacts_, scratch_proper_,
                           scratch_touching_, stats_.border_walks);
}

inline void Quadtree_2::set_kind(Quad_node& q) const { q.kind = internal::boundary_kind(*domain_, q); }

/// Why quad n must be subdivided by the vertex or edge condition.
inline internal::Split_reason Quadtree_2::split_reason(const Quad_node& q) const {
  return internal::split_reason(*domain_, q);
}

inline void Quadtree_2::depth_limit(const Quad_node& q, const internal::Split_reason& r) const {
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
  throw Depth_limit_error("depth limit " + std::to_string(max_depth_) + " reached at " + describe_cell(q.cell()) + ": " +
                          what + " (raise --max-depth, at most " + std::to_string(max_supported_depth) + ")");
}

/// A split adds three leaves; refuse it, before any allocation, if that passes the limit.
inline void Quadtree_2::check_leaf_limit(std::int32_t n, Split_origin why) const {
  if (stats_.leaves + 3 <= max_leaves_) return;
  const char* what = why == Split_origin::balance     ? "the balance condition"
                     : why == Split_origin::condition ? "the vertex or edge condition"
                                                      : "a refinement";
  throw Leaf_limit_error("leaf limit reached: the quadtree has " + std::to_string(stats_.leaves) +
                         " leaves (max depth so far " + std::to_string(deepest_level()) + ") and splitting " +
                         describe_cell(node(n).cell()) + " for " + what + " would pass the " + limits_.describe());
}

inline int Quadtree_2::deepest_level() const {
  for (std::size_t l = level_count_.size(); l-- > 0;)
    if (level_count_[l] > 0) return int(l);
  return 0;
}

inline void Quadtree_2::split(std::int32_t n, Split_origin why, std::int32_t chain) {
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
  // The base build keeps only the counts it reads (the leaf limit, the
  // depth-limit message's deepest level); compute_statistics() recounts the
  // rest once at its end instead of five count_leaf calls a split.
  const int level = nodes_[std::size_t(n)].level();
  if (base_build_) {
    stats_.leaves += 3;
    --level_count_[std::size_t(level)];
    level_count_[std::size_t(level) + 1] += 4;
  } else {
    count_leaf(nodes_[std::size_t(n)], -1);
  }
  for (int i = 0; i < 4; ++i) {
    Quad_node c;
    c.set_cell(nodes_[std::size_t(n)].cell().child(i));
    c.parent = n;
    c.adapted = open_ > 0;
    nodes_[std::size_t(first + i)] = std::move(c);
  }
  nodes_[std::size_t(n)].first_child = first;
  nodes_[std::size_t(n)].split_origin = why;
  internal::child_contacts(*domain_, nodes_[std::size_t(n)], scratch_contacts_);
  for (int i = 0; i < 4; ++i) {
    classify_child(first + i, n);
    if (!base_build_) count_leaf(nodes_[std::size_t(first + i)], +1);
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

/// Breadth-first, level by level: subdivide while the vertex or edge condition
/// holds (adaptation's new quads, whose splits may reuse freed ids; the base
/// build is build_levels).
inline void Quadtree_2::enforce_conditions(std::vector<std::int32_t> current) {
  std::vector<std::int32_t> next;
  while (!current.empty()) {
    next.clear();
    for (std::int32_t n : current) {
      const internal::Split_reason why = split_reason(node(n));
      if (why.kind == internal::Split_reason::none) continue;
      if (node(n).cell().level >= max_depth_) depth_limit(node(n), why);
      (why.kind == internal::Split_reason::vertex ? stats_.vertex_splits : stats_.edge_splits) += 1;
      split(n, Split_origin::condition, open_ > 0 ? chain_of(n) : 0);
      for (int i = 0; i < 4; ++i) next.push_back(node(n).first_child + i);
    }
    current.swap(next);
  }
}

/// The base build's breadth-first pass, one level at a time, each level's
/// work on threads_ threads, building the tree enforce_conditions would: the
/// same nodes with the same ids (children appended in the order of their
/// parents), the same statistics, the same error at the same node. A level
/// is two steps. (1) In node order, alone: the depth and leaf limits and the
/// counts, as split() does them, and the children's ids, so that a level's
/// children are one range, the next level. (2) The children's cells, edge
/// lists and classes, and whether each must split in turn (split_reason reads
/// the node alone), in parallel by chunks of parents: one parallel step a
/// level, since each is a join that a loaded machine can stall. A child's
/// class reads the tree around it (corner_class_from_tree), which a
/// sequential build sees with the children of this level's earlier parents;
/// here those are being written by other threads, so step (2) reads the tree
/// up to the parents' level only. The class it finds is a fact of the domain
/// either way; only the count of border walks could differ, so for each
/// child that walked, the tree is asked again, once every child is written,
/// with exactly the part a sequential build had seen (the children of the
/// parents before its own), and the walk is counted if that finds nothing.
inline void Quadtree_2::build_levels() {
  const unsigned threads = internal::resolve_threads(threads_);
  // Parents a task (about a millisecond of work); a level of fewer than two
  // tasks runs on the calling thread, where starting a thread would cost
  // more than it saves (the result is the same).
  constexpr std::size_t chunk_parents = 256;
  const auto node_of = [this](std::int32_t id) -> const Quad_node& { return nodes_[std::size_t(id)]; };
  // Per node of the level: its Split_reason::Kind; the next level's, filled by step (2).
  std::vector<std::uint8_t> splits{std::uint8_t(split_reason(node(root())).kind)}, next_splits;
  std::vector<std::int32_t> parents;   // the level's nodes that split, in order
  std::vector<std::vector<std::int32_t>> walked;  // per chunk of parents: children that walked, in order
  std::int32_t begin = root(), end = root() + 1;  // the level's nodes: one range of ids
  while (begin < end) {
    const std::size_t count = std::size_t(end - begin);
    parents.clear();
    for (std::size_t k = 0; k < count; ++k) {
      if (splits[k] == internal::Split_reason::none) continue;
      const std::int32_t n = begin + std::int32_t(k);
      if (node(n).cell().level >= max_depth_) depth_limit(node(n), split_reason(node(n)));
      (splits[k] == internal::Split_reason::vertex ? stats_.vertex_splits : stats_.edge_splits) += 1;
      check_leaf_limit(n, Split_origin::condition);
      const int level = node(n).level();
      stats_.leaves += 3;
      --level_count_[std::size_t(level)];
      level_count_[std::size_t(level) + 1] += 4;
      parents.push_back(n);
    }
    const std::int32_t first = std::int32_t(nodes_.size());
    nodes_.grow_by(4 * parents.size());
    for (std::size_t k = 0; k < parents.size(); ++k) {
      Quad_node& p = nodes_[std::size_t(parents[k])];
      p.first_child = first + 4 * std::int32_t(k);
      p.split_origin = Split_origin::condition;
    }
    const std::size_t chunks = (parents.size() + chunk_parents - 1) / chunk_parents;
    if (walked.size() < chunks) walked.resize(chunks);
    next_splits.assign(4 * parents.size(), 0);
    const auto chunk = [&](std::size_t t) {
      const std::size_t b = t * chunk_parents, e = std::min(parents.size(), b + chunk_parents);
      std::vector<std::int32_t>& walks = walked[t];
      walks.clear();
      std::vector<std::uint8_t> contacts;
      std::vector<std::int32_t> proper, touching;
      for (std::size_t k = b; k < e; ++k) {
        const std::int32_t n = parents[k];
        const Quad_node& p = node(n);
        for (int i = 0; i < 4; ++i) {
          Quad_node& c = nodes_[std::size_t(p.first_child + i)];
          c.set_cell(p.cell().child(i));
          c.parent = n;
        }
        internal::child_contacts(*domain_, p, contacts);
        for (int i = 0; i < 4; ++i) {
          std::size_t walk = 0;
          internal::classify_child(*domain_, node_of, n, nodes_[std::size_t(p.first_child + i)], contacts, proper,
                                   touching, walk, first);
          if (walk > 0) walks.push_back(p.first_child + i);
          next_splits[4 * k + std::size_t(i)] = std::uint8_t(split_reason(node(p.first_child + i)).kind);
        }
      }
      return true;
    };
    if (threads > 1 && chunks >= 2) {
      internal::run_tasks(chunks, threads, chunk, [](std::size_t) {});
    } else {
      for (std::size_t t = 0; t < chunks; ++t) chunk(t);
    }
    for (std::size_t t = 0; t < chunks; ++t)
      for (std::int32_t c : walked[t]) {
        const std::int32_t parent = node(c).parent;
        if (internal::corner_class_from_tree(node_of, parent, node(c).cell().anchor_corner(),
                                             node(parent).first_child) == Quad_class::boundary)
          ++stats_.border_walks;
      }
    splits.swap(next_splits);
    begin = first;
    end = std::int32_t(nodes_.size());
  }
}

inline void Quadtree_2::build() {
  const auto t0 = std::chrono::steady_clock::now();
  nodes_.clear();
  Quad_node r;
  r.set_cell(Cell{0, 0, 0});
  std::vector<std::int32_t> proper, touching;
  for (std::size_t e = 0; e < domain_->edges.size(); ++e) {
    const Grid_edge& g = domain_->edges[e];
    (internal::meets_open_box(r.cell(), g.source, g.target) ? proper : touching).push_back(std::int32_t(e));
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

  base_build_ = true;
  build_levels();
  const auto t1 = std::chrono::steady_clock::now();

  balance_base();
  base_build_ = false;
  nodes_.release_unused();  // the last huge page's unused part (node_store.h)
  const auto t2 = std::chrono::steady_clock::now();
  stats_.build_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  stats_.balance_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  compute_statistics();
}

}  // namespace nonobtuse

#endif
