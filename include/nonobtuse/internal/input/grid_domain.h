// The validated domain as the quadtree sees it: oriented rings of grid points
// and one flat list of directed edges with the domain on their LEFT (outer
// rings counter-clockwise, holes clockwise).
#ifndef NONOBTUSE_INTERNAL_INPUT_GRID_DOMAIN_H
#define NONOBTUSE_INTERNAL_INPUT_GRID_DOMAIN_H

#include <nonobtuse/internal/input/grid.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace nonobtuse {

struct Grid_ring {
  std::vector<Grid_point> points;   ///< oriented: domain on the left of points[i] -> points[i+1]
  std::vector<std::string> labels;  ///< how messages name each vertex
  bool is_hole = false;
  int polygon = 0;             ///< index of the polygon (outer ring plus its holes)
  std::size_t first_edge = 0;  ///< edges[first_edge + i] runs from points[i] to points[i+1]
};

struct Grid_edge {
  Grid_point source, target;  ///< domain on the left
  std::int32_t ring = 0;
  std::int32_t index = 0;  ///< source is rings[ring].points[index]
};

struct Grid_domain {
  std::vector<Grid_ring> rings;
  std::vector<Grid_edge> edges;
  /// Deepest level any vertex needs to sit on a quad corner.
  int vertex_depth = 0;

  const Grid_ring& ring_of(const Grid_edge& e) const { return rings[std::size_t(e.ring)]; }
  /// The edge arriving at the source of edge e (same ring).
  std::size_t previous_edge(std::size_t e) const {
    const Grid_ring& r = rings[std::size_t(edges[e].ring)];
    const std::size_t i = std::size_t(edges[e].index);
    return r.first_edge + (i == 0 ? r.points.size() - 1 : i - 1);
  }
  /// The edge leaving the target of edge e (same ring).
  std::size_t next_edge(std::size_t e) const {
    const Grid_ring& r = rings[std::size_t(edges[e].ring)];
    const std::size_t i = std::size_t(edges[e].index);
    return r.first_edge + (i + 1 == r.points.size() ? 0 : i + 1);
  }
  const std::string& source_label(std::size_t e) const {
    return rings[std::size_t(edges[e].ring)].labels[std::size_t(edges[e].index)];
  }
  const std::string& target_label(std::size_t e) const {
    const Grid_ring& r = rings[std::size_t(edges[e].ring)];
    const std::size_t i = std::size_t(edges[e].index);
    return r.labels[i + 1 == r.points.size() ? 0 : i + 1];
  }
};

}  // namespace nonobtuse

#endif
