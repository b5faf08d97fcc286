// Quadtree_2's section 6 operations: refine leaves after the base level
// (vertex and edge conditions on the new quads, then the balance ripple),
// and coarsen (merge sibling groups back where the conditions and the
// balance condition allow, rippling to balance-only splits). Transactional
// (adaptation_journal.h).
// The class first, outside the guard: included on its own, this file then
// comes back through Quadtree_2.h's list of definitions, in its order.
#include <nonobtuse/Quadtree_2.h>
#ifndef NONOBTUSE_INTERNAL_QUADTREE_REFINE_AND_COARSEN_H
#define NONOBTUSE_INTERNAL_QUADTREE_REFINE_AND_COARSEN_H

#include <nonobtuse/Errors.h>

#include <algorithm>
#include <string>
#include <vector>

namespace nonobtuse {

inline void Quadtree_2::refine_leaves(const std::vector<std::int32_t>& leaves) {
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
      throw Error("refine: " + describe_cell(node(n).cell()) + " is not a leaf");
    }
    if (!node(n).in_domain()) throw Error("refine: " + describe_cell(node(n).cell()) + " is exterior to the domain");
    if (node(n).cell().level >= max_depth_)
      throw Depth_limit_error("refine: " + describe_cell(node(n).cell()) + " is at the depth limit " +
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
      if (node(c).is_leaf()) buckets[std::size_t(node(c).cell().level)].push_back(c);
    }
  rebalance(buckets);
  t.commit();
}

inline std::vector<std::int32_t> Quadtree_2::refine_leaf(std::int32_t n) {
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

inline bool Quadtree_2::can_merge(std::int32_t p) const {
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
      if (node(m).cell().level > q.cell().level + 1) return false;
  }
  return true;
}

inline std::size_t Quadtree_2::coarsen_nodes(std::vector<std::int32_t> parents) {
  Scoped_adaptation t(*this);
  std::sort(parents.begin(), parents.end(), [&](std::int32_t a, std::int32_t b) {
    return node(a).cell().level > node(b).cell().level || (node(a).cell().level == node(b).cell().level && a < b);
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

}  // namespace nonobtuse

#endif
