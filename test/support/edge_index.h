// Test oracle: a uniform bucket grid over the root square holding the input
// edges, for exact brute-force queries (which edges meet a quad, is a point
// inside the domain) that do not use the quadtree under test.
#ifndef NONOBTUSE_TEST_SUPPORT_EDGE_INDEX_H
#define NONOBTUSE_TEST_SUPPORT_EDGE_INDEX_H

#include <nonobtuse/internal/input/grid_domain.h>
#include <nonobtuse/internal/quadtree/cell.h>
#include <nonobtuse/internal/quadtree/segment_box.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace nonobtuse {
namespace test {

class Edge_index {
 public:
  explicit Edge_index(const Grid_domain& d, int bits = 7) : d_(d), bits_(bits), n_(1 << bits), buckets_(std::size_t(n_) * n_) {
    for (std::size_t e = 0; e < d.edges.size(); ++e) {
      const Grid_edge& g = d.edges[e];
      const int x0 = bucket(std::min(g.source.x, g.target.x)), x1 = bucket(std::max(g.source.x, g.target.x));
      const int y0 = bucket(std::min(g.source.y, g.target.y)), y1 = bucket(std::max(g.source.y, g.target.y));
      for (int by = y0; by <= y1; ++by)
        for (int bx = x0; bx <= x1; ++bx) {
          const Cell b{bits_, bx, by};
          if (internal::meets_closed_box(b, g.source, g.target)) buckets_[std::size_t(by) * n_ + bx].push_back(std::int32_t(e));
        }
    }
  }

  /// Every edge meeting the closed cell c (sorted, exact).
  std::vector<std::int32_t> edges_meeting_closed(const Cell& c) const {
    std::vector<std::int32_t> out;
    const int x0 = bucket(c.xmin()), x1 = bucket(c.xmax()), y0 = bucket(c.ymin()), y1 = bucket(c.ymax());
    for (int by = y0; by <= y1; ++by)
      for (int bx = x0; bx <= x1; ++bx)
        for (std::int32_t e : buckets_[std::size_t(by) * n_ + bx]) {
          const Grid_edge& g = d_.edges[std::size_t(e)];
          if (internal::meets_closed_box(c, g.source, g.target)) out.push_back(e);
        }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  /// Exact even-odd test: +1 inside the domain, 0 outside, -1 on the boundary.
  /// Casts a ray to +x through the buckets of p's row (half-open in y).
  int classify(Grid_point p) const {
    const int by = bucket(p.y);
    bool inside = false;
    std::vector<std::int32_t> seen;
    for (int bx = bucket(p.x); bx < n_; ++bx)
      for (std::int32_t e : buckets_[std::size_t(by) * n_ + bx]) seen.push_back(e);
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    for (std::int32_t e : seen) {
      const Grid_edge& g = d_.edges[std::size_t(e)];
      if (on_segment(g.source, g.target, p)) return -1;
      const Grid_point a = g.source, b = g.target;
      if ((a.y > p.y) != (b.y > p.y)) {
        const int o = orientation(a, b, p);
        // Crossing strictly right of p: p is left of the upward edge, right of the downward one.
        if ((b.y > a.y) ? o > 0 : o < 0) inside = !inside;
      }
    }
    return inside ? 1 : 0;
  }

 private:
  int bucket(std::int64_t v) const {
    const std::int64_t b = v >> (grid_bits - bits_);
    return int(std::min<std::int64_t>(std::max<std::int64_t>(b, 0), n_ - 1));
  }
  const Grid_domain& d_;
  int bits_, n_;
  std::vector<std::vector<std::int32_t>> buckets_;
};

}  // namespace test
}  // namespace nonobtuse

#endif
