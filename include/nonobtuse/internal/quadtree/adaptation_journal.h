// Quadtree_2's section 6 transactions: the journal of splits and merges,
// commit (freed blocks go to the free list), rollback (the journal undone
// newest first, so tree, free list and statistics are exactly as before),
// the scope that rolls back on unwinding, and a merge of four leaf children.
// The class first, outside the guard: included on its own, this file then
// comes back through Quadtree_2.h's list of definitions, in its order.
#include <nonobtuse/Quadtree_2.h>
#ifndef NONOBTUSE_INTERNAL_QUADTREE_ADAPTATION_JOURNAL_H
#define NONOBTUSE_INTERNAL_QUADTREE_ADAPTATION_JOURNAL_H

#include <nonobtuse/Errors.h>

#include <utility>

namespace nonobtuse {

/// Opens a transaction unless one is open; rolls back on unwinding unless committed.
class Quadtree_2::Scoped_adaptation {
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

inline void Quadtree_2::begin_adaptation() {
  if (open_++ > 0) return;
  journal_.clear();
  saved_splits_ = {stats_.vertex_splits, stats_.edge_splits, stats_.balance_splits};
}

inline void Quadtree_2::commit_adaptation() {
  if (open_ == 0) throw Error("commit_adaptation: no adaptation is open");
  if (--open_ > 0) return;
  free_blocks_.insert(free_blocks_.end(), pending_free_.begin(), pending_free_.end());
  pending_free_.clear();
  log_ = std::move(journal_);
  journal_.clear();
  finish_statistics();
}

inline void Quadtree_2::rollback_adaptation() {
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

/// Section 6.2: the four leaf children of p are removed; p is a leaf again.
inline void Quadtree_2::merge(std::int32_t p) {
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

/// The balance-ripple chain length of the split that created leaf n (0 for base nodes).
inline std::int32_t Quadtree_2::chain_of(std::int32_t n) const {
  if (!node(n).adapted) return 0;
  const std::size_t b = std::size_t((n - 1) / 4);  // sibling blocks start at 1, 5, 9, ... (the root is node 0)
  return b < chain_of_block_.size() ? chain_of_block_[b] : 0;
}

}  // namespace nonobtuse

#endif
