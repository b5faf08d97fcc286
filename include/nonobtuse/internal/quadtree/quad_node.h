// One node of the quadtree: a cell, its links, its class, and the input edges
// that meet its closed square (those entering the open square come first).
#ifndef NONOBTUSE_INTERNAL_QUADTREE_QUAD_NODE_H
#define NONOBTUSE_INTERNAL_QUADTREE_QUAD_NODE_H

#include <nonobtuse/internal/quadtree/cell.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace nonobtuse {

/// Paper section 5's first split: exterior, interior, or boundary (an edge meets the open quad).
enum class Quad_class : std::uint8_t { interior, exterior, boundary };

/// Paper section 5's split of boundary quads.
enum class Boundary_kind : std::uint8_t {
  none,            ///< interior or exterior quad
  one_edge,        ///< case 1: one edge properly intersects
  separate_edges,  ///< case 2a: two edges whose domain sides do not meet inside
  two_edge_case    ///< case 2b: two edges from a corner with an acute domain angle (Definition 1)
};

inline const char* to_string(Quad_class c) {
  switch (c) {
    case Quad_class::interior:
      return "interior";
    case Quad_class::exterior:
      return "exterior";
    default:
      return "boundary";
  }
}

inline const char* to_string(Boundary_kind k) {
  switch (k) {
    case Boundary_kind::one_edge:
      return "one-edge";
    case Boundary_kind::separate_edges:
      return "separate-edges";
    case Boundary_kind::two_edge_case:
      return "two-edge";
    default:
      return "none";
  }
}

/// The input edges of a quad: up to two held inline (nearly every leaf), more
/// in one heap block. Read like a const std::vector<std::int32_t>. 12 bytes,
/// 4-byte aligned (the heap pointer is kept in the two inline words), so a
/// Quad_node packs it without padding.
class Edge_list {
 public:
  static constexpr std::size_t inline_capacity = 2;

  Edge_list() = default;
  Edge_list(const Edge_list& o) { assign(o.begin(), o.end()); }
  Edge_list(Edge_list&& o) noexcept : size_(o.size_) {
    std::copy(o.words_, o.words_ + inline_capacity, words_);
    o.size_ = 0;
  }
  Edge_list& operator=(const Edge_list& o) {
    if (this != &o) assign(o.begin(), o.end());
    return *this;
  }
  Edge_list& operator=(Edge_list&& o) noexcept {
    if (this != &o) {
      release();
      size_ = o.size_;
      std::copy(o.words_, o.words_ + inline_capacity, words_);
      o.size_ = 0;
    }
    return *this;
  }
  ~Edge_list() { release(); }

  /// Replaces the list by [first, last) followed by [first2, last2).
  void assign(const std::int32_t* first, const std::int32_t* last, const std::int32_t* first2 = nullptr,
              const std::int32_t* last2 = nullptr) {
    release();
    const std::size_t n = std::size_t(last - first), m = std::size_t(last2 - first2);
    size_ = std::uint32_t(n + m);
    std::int32_t* out = words_;
    if (size_ > inline_capacity) {
      out = new std::int32_t[size_];
      set_heap(out);
    }
    std::copy(first, last, out);
    if (m > 0) std::copy(first2, last2, out + n);
  }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const std::int32_t* begin() const { return size_ > inline_capacity ? heap() : words_; }
  const std::int32_t* end() const { return begin() + size_; }
  std::int32_t operator[](std::size_t i) const { return begin()[i]; }
  /// Bytes on the heap (0 when inline), as glibc's malloc rounds a block.
  std::size_t heap_bytes() const {
    return size_ > inline_capacity ? std::max<std::size_t>(32, (size_ * 4 + 8 + 15) / 16 * 16) : 0;
  }

 private:
  static_assert(sizeof(std::int32_t*) <= inline_capacity * sizeof(std::int32_t), "the heap pointer fits the words");
  std::int32_t* heap() const {
    std::int32_t* p;
    std::memcpy(&p, words_, sizeof p);
    return p;
  }
  void set_heap(std::int32_t* p) { std::memcpy(words_, &p, sizeof p); }
  void release() {
    if (size_ > inline_capacity) delete[] heap();
    size_ = 0;
  }
  std::uint32_t size_ = 0;
  std::int32_t words_[inline_capacity] = {};  ///< the edges, or (more than two) the heap block's address
};

/// Why an internal node was split (section 6 needs it to undo splits): the
/// vertex or edge condition, the balance condition, or a refinement asked for
/// after the base level.
enum class Split_origin : std::uint8_t { none, condition, balance, refinement };

/// 48 bytes: the cell (coordinates and a level byte, not a padded Cell),
/// links, class bytes, and the edge list (inline for up to two edges). Four
/// nodes fill three cache lines; the node array is a third of the mesher's
/// peak memory. What the balance's neighbour walks read (coordinates, level,
/// links, class) is in the first 32 bytes, so a node that straddles two
/// lines at byte 32 still gives it from one.
struct Quad_node {
 private:
  std::int64_t ix_ = 0, iy_ = 0;

 public:
  std::int32_t parent = -1;
  std::int32_t first_child = -1;  ///< children are first_child + child index (0..3); -1 for a leaf

 private:
  std::uint8_t level_ = 0;

 public:
  Quad_class cls = Quad_class::boundary;
  Boundary_kind kind = Boundary_kind::none;
  /// Class of every point of the border when no edge meets the border; boundary otherwise.
  Quad_class border_class = Quad_class::boundary;
  Split_origin split_origin = Split_origin::none;
  /// Created after the base level (section 6): its sibling group may be
  /// merged away again. The base tree's nodes never are.
  bool adapted = false;
  /// A slot on the free list (its sibling group was merged away); not in the tree.
  bool freed = false;
  /// The first `proper_edges` entries of `edges` meet the open square.
  std::int32_t proper_edges = 0;
  /// Input edges meeting the closed square; the first `proper_edges` of them meet the open square.
  Edge_list edges;

  Cell cell() const { return Cell{level_, ix_, iy_}; }
  void set_cell(const Cell& c) {
    ix_ = c.ix;
    iy_ = c.iy;
    level_ = std::uint8_t(c.level);
  }
  int level() const { return level_; }

  bool is_leaf() const { return first_child < 0; }
  bool in_domain() const { return cls != Quad_class::exterior; }
};

static_assert(max_supported_depth <= 255, "a level fits Quad_node's level byte");
static_assert(sizeof(void*) != 8 || sizeof(Quad_node) == 48, "Quad_node packs into 48 bytes");

}  // namespace nonobtuse

#endif
