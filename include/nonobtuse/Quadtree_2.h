// Quadtree_2: the 2:1-balanced quadtree of paper sections 3 and 4 over a
// Polygonal_domain_2, with exterior filtering.
//
// Construction is breadth-first, level by level: a quad is subdivided while
// the vertex or edge condition holds (internal/quadtree/conditions.h); each
// child is classified from its parent alone (internal/quadtree/exterior_test.h),
// and exterior quads are never subdivided. Then the balance condition is
// restored by a ripple from the deepest level up: a leaf with a side
// neighbour more than one level deeper is subdivided unless it is exterior or
// a two-edge case (paper section 3.3).
//
// Built for what comes next: nodes live in one array with parent/child
// links, so a leaf can be deepened later (refine_leaf) with balance
// propagating locally, neighbours are found by walking up and down from the
// node (no global search), and points are located by descent.
#ifndef NONOBTUSE_QUADTREE_2_H
#define NONOBTUSE_QUADTREE_2_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/internal/input/grid_domain.h>
#include <nonobtuse/internal/input/grid_frame.h>
#include <nonobtuse/internal/quadtree/cell.h>
#include <nonobtuse/internal/quadtree/conditions.h>
#include <nonobtuse/internal/quadtree/exterior_test.h>
#include <nonobtuse/internal/quadtree/quad_node.h>
#include <nonobtuse/internal/quadtree/segment_box.h>

#include <algorithm>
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
  /// The domain must outlive the quadtree.
  template <class K>
  explicit Quadtree_2(const Polygonal_domain_2<K>& d) : Quadtree_2(d.grid(), d.frame(), d.options().max_depth) {}

  Quadtree_2(const Grid_domain& g, const Grid_frame& f, int max_depth)
      : domain_(&g), frame_(f), max_depth_(max_depth) {
    build();
  }

  const Grid_domain& domain() const { return *domain_; }
  const Grid_frame& frame() const { return frame_; }
  int max_depth_limit() const { return max_depth_; }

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
    std::vector<std::int32_t> stack{m};
    const int opposite = (s + 2) & 3;
    while (!stack.empty()) {
      const std::int32_t a = stack.back();
      stack.pop_back();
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
      stack.push_back(node(a).first_child + second);
      stack.push_back(node(a).first_child + first);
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
    leaves_across(n, s, across);
    const Cell& c = node(n).cell;
    // Deeper leaves tile the side; their breakpoints are the candidate points.
    for (std::size_t i = 0; i + 1 < across.size(); ++i) {
      const Quad_node& m = node(across[i]);
      if (!m.in_domain() && !node(across[i + 1]).in_domain()) continue;
      const Cell& mc = m.cell;
      Grid_point p;
      switch (s) {
        case bottom: p = {mc.xmax(), c.ymin()}; break;
        case right: p = {c.xmax(), mc.ymax()}; break;
        case top: p = {mc.xmin(), c.ymax()}; break;
        default: p = {c.xmin(), mc.ymin()}; break;
      }
      if (point_in_closed_domain(n, p)) out.push_back(p);
    }
    return out;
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
      case Boundary_kind::one_edge: return left(q.edges[0]);
      case Boundary_kind::separate_edges: return left(q.edges[0]) || left(q.edges[1]);
      default: return left(q.edges[0]) && left(q.edges[1]);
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

  /// Section 6: deepen one in-domain leaf after the base level, then restore
  /// the balance condition locally. Returns the leaves created.
  std::vector<std::int32_t> refine_leaf(std::int32_t n) {
    if (!node(n).is_leaf()) throw Error("refine_leaf: node " + std::to_string(n) + " is not a leaf");
    if (node(n).cell.level >= max_depth_)
      throw Depth_limit_error("refine_leaf: " + describe_cell(node(n).cell) + " is at the depth limit " +
                              std::to_string(max_depth_));
    if (!node(n).in_domain()) throw Error("refine_leaf: " + describe_cell(node(n).cell) + " is exterior");
    const std::size_t before = nodes_.size();
    split(n);
    // Children of a two-edge leaf may need the edge condition; others never do (section 6).
    std::vector<std::int32_t> children;
    for (int i = 0; i < 4; ++i) children.push_back(node(n).first_child + i);
    enforce_conditions(children);
    std::vector<std::vector<std::int32_t>> buckets(std::size_t(max_depth_) + 2);
    for (std::size_t i = before; i < nodes_.size(); ++i)
      if (nodes_[i].is_leaf()) buckets[std::size_t(nodes_[i].cell.level)].push_back(std::int32_t(i));
    rebalance(buckets);
    std::vector<std::int32_t> created;
    for (std::size_t i = before; i < nodes_.size(); ++i)
      if (nodes_[i].is_leaf()) created.push_back(std::int32_t(i));
    compute_statistics();
    return created;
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
    Quad_node& q = nodes_[std::size_t(child)];
    const Quad_node& p = nodes_[std::size_t(parent)];
    std::vector<std::int32_t> proper, touching;
    for (std::int32_t e : p.edges) {
      const Grid_edge& g = domain_->edges[std::size_t(e)];
      if (!internal::meets_closed_box(q.cell, g.source, g.target)) continue;
      (internal::meets_open_box(q.cell, g.source, g.target) ? proper : touching).push_back(e);
    }
    q.proper_edges = std::int32_t(proper.size());
    q.edges = std::move(proper);
    q.edges.insert(q.edges.end(), touching.begin(), touching.end());
    if (p.cls != Quad_class::boundary) {
      q.cls = p.cls;
      q.border_class = p.cls;
    } else if (q.proper_edges > 0) {
      q.cls = Quad_class::boundary;
    } else {
      q.cls = internal::non_boundary_child_class(p.cell, p.border_class, *domain_, p.edges, q.cell);
    }
    if (p.cls == Quad_class::boundary) {
      // The child's border class matters only if no edge meets its border.
      bool border_free = true;
      for (std::int32_t e : q.edges) {
        const Grid_edge& g = domain_->edges[std::size_t(e)];
        if (!(q.cell.contains_open(g.source) && q.cell.contains_open(g.target))) {
          border_free = false;
          break;
        }
      }
      q.border_class = !border_free ? Quad_class::boundary
                       : q.cls != Quad_class::boundary
                           ? q.cls
                           : internal::border_point_class(p.cell, p.border_class, *domain_, p.edges,
                                                          q.cell.anchor_corner());
    }
    set_kind(q);
  }

  void set_kind(Quad_node& q) const {
    q.kind = Boundary_kind::none;
    if (q.cls != Quad_class::boundary) return;
    if (q.proper_edges == 1) q.kind = Boundary_kind::one_edge;
    else if (q.proper_edges == 2)
      q.kind = internal::is_two_edge_case(q.cell, *domain_, std::size_t(q.edges[0]), std::size_t(q.edges[1]))
                   ? Boundary_kind::two_edge_case
                   : Boundary_kind::separate_edges;
  }

  /// Why quad n must be subdivided by the vertex or edge condition.
  internal::Split_reason split_reason(const Quad_node& q) const {
    internal::Split_reason r;
    if (q.cls == Quad_class::exterior) return r;
    const long v = internal::vertex_condition(q.cell, *domain_, q.edges);
    if (v >= 0) return {internal::Split_reason::vertex, v};
    if (q.proper_edges >= 3) return {internal::Split_reason::too_many_edges, q.edges[0], q.edges[1], q.edges[2]};
    if (q.proper_edges == 2 && q.kind != Boundary_kind::two_edge_case) {
      const Grid_edge& e = domain_->edges[std::size_t(q.edges[0])];
      const Grid_edge& f = domain_->edges[std::size_t(q.edges[1])];
      if (internal::half_planes_meet_in(q.cell, e, f)) return {internal::Split_reason::edge_pair, q.edges[0], q.edges[1]};
    }
    return r;
  }

  [[noreturn]] void depth_limit(const Quad_node& q, const internal::Split_reason& r) const {
    std::string what;
    switch (r.kind) {
      case internal::Split_reason::vertex: what = "vertex " + domain_->source_label(std::size_t(r.a)) + " lies on it, not at a corner"; break;
      case internal::Split_reason::too_many_edges:
        what = "three edges cross it: " + describe_edge(r.a) + "; " + describe_edge(r.b) + "; " + describe_edge(r.c);
        break;
      default: {
        const auto s = internal::shared_vertex(*domain_, std::size_t(r.a), std::size_t(r.b));
        if (s.exists)
          what = "the acute angle at vertex " + domain_->target_label(s.in) + " between " + describe_edge(long(s.in)) +
                 " and " + describe_edge(long(s.out)) + " needs smaller quads";
        else
          what = "two edges whose domain sides meet cross it: " + describe_edge(r.a) + "; " + describe_edge(r.b);
      }
    }
    throw Depth_limit_error("depth limit " + std::to_string(max_depth_) + " reached at " + describe_cell(q.cell) +
                            ": " + what + " (raise --max-depth, at most " + std::to_string(max_supported_depth) + ")");
  }

  void split(std::int32_t n) {
    const std::int32_t first = std::int32_t(nodes_.size());
    for (int i = 0; i < 4; ++i) {
      Quad_node c;
      c.cell = nodes_[std::size_t(n)].cell.child(i);
      c.parent = n;
      nodes_.push_back(std::move(c));
    }
    nodes_[std::size_t(n)].first_child = first;
    for (int i = 0; i < 4; ++i) classify_child(first + i, n);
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
          for (;;) {
            const std::int32_t m = neighbour(n, s);
            if (m < 0 || !node(m).is_leaf() || node(m).cell.level >= level - 1 || !balanceable(node(m))) break;
            split(m);
            ++stats_.balance_splits;
            for (int i = 0; i < 4; ++i)
              buckets[std::size_t(node(m).cell.level + 1)].push_back(node(m).first_child + i);
          }
        }
      }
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
        split(n);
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
    for (std::size_t e = 0; e < domain_->edges.size(); ++e) r.edges.push_back(std::int32_t(e));
    std::vector<std::int32_t> proper, touching;
    for (std::int32_t e : r.edges) {
      const Grid_edge& g = domain_->edges[std::size_t(e)];
      (internal::meets_open_box(r.cell, g.source, g.target) ? proper : touching).push_back(e);
    }
    r.proper_edges = std::int32_t(proper.size());
    r.edges = proper;
    r.edges.insert(r.edges.end(), touching.begin(), touching.end());
    // The domain lies in the closed root. If no edge meets the open root the
    // domain fills it; the root's border is exterior (or on the curve).
    r.cls = r.proper_edges > 0 ? Quad_class::boundary : Quad_class::interior;
    r.border_class = Quad_class::exterior;
    set_kind(r);
    nodes_.push_back(std::move(r));

    enforce_conditions({root()});
    const auto t1 = std::chrono::steady_clock::now();

    std::vector<std::vector<std::int32_t>> buckets(std::size_t(max_depth_) + 2);
    for (std::int32_t n : leaves()) buckets[std::size_t(node(n).cell.level)].push_back(n);
    rebalance(buckets);
    const auto t2 = std::chrono::steady_clock::now();
    stats_.build_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    stats_.balance_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    compute_statistics();
  }

  void compute_statistics() {
    Quadtree_statistics& s = stats_;
    s.leaves_per_level.assign(std::size_t(max_depth_) + 1, 0);
    s.leaves = s.interior = s.exterior = s.boundary = s.one_edge = s.separate_edges = s.two_edge = 0;
    s.max_depth = 0;
    for (const Quad_node& q : nodes_) {
      if (!q.is_leaf()) continue;
      ++s.leaves;
      ++s.leaves_per_level[std::size_t(q.cell.level)];
      s.max_depth = std::max(s.max_depth, q.cell.level);
      switch (q.cls) {
        case Quad_class::interior: ++s.interior; break;
        case Quad_class::exterior: ++s.exterior; break;
        default: ++s.boundary;
      }
      s.one_edge += q.kind == Boundary_kind::one_edge;
      s.separate_edges += q.kind == Boundary_kind::separate_edges;
      s.two_edge += q.kind == Boundary_kind::two_edge_case;
    }
    s.leaves_per_level.resize(std::size_t(s.max_depth) + 1);
  }

  const Grid_domain* domain_;
  Grid_frame frame_;
  int max_depth_;
  std::vector<Quad_node> nodes_;
  Quadtree_statistics stats_;
};

}  // namespace nonobtuse

#endif
