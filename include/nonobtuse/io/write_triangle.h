// Shewchuk's Triangle output files (.node / .ele), 1-based as Triangle writes
// them, for users of Triangle-based tool chains (and `showme`).
//  * .node: "<#vertices> 2 0 1", then "<i> <x> <y> <marker>" with x, y the
//    writers' doubles (round_to_doubles.h; 17 significant digits) and marker 1 if the vertex is on
//    the domain boundary (an endpoint of a boundary edge, boundary_edges.h),
//    else 0.
//  * .ele: "<#triangles> 3 2", then "<t> <a> <b> <c> <case_id> <level>":
//    counter-clockwise corners and two triangle attributes, the case id
//    (index into mesh.case_names) and the quadtree level.
// read_triangle (read_fem_formats.h) reads them back.
#ifndef NONOBTUSE_IO_WRITE_TRIANGLE_H
#define NONOBTUSE_IO_WRITE_TRIANGLE_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/mesh/boundary_edges.h>
#include <nonobtuse/internal/mesh/rounding.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace nonobtuse {

inline void write_triangle_node(std::ostream& os, const Exact_mesh_2& m) {
  const std::vector<std::uint8_t> marker = boundary_vertex_flags(m);
  os << m.vertices.size() << " 2 0 1\n";
  char buf[96];
  std::vector<std::array<double, 2>> storage;
  const std::vector<std::array<double, 2>>& xy = internal::doubles_of(m, storage);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%zu %.17g %.17g %d\n", i + 1, xy[i][0], xy[i][1], int(marker[i]));
    os << buf;
  }
  os << "# written by nonobtuse\n";
}

inline void write_triangle_ele(std::ostream& os, const Exact_mesh_2& m) {
  os << m.triangles.size() << " 3 2\n";
  for (std::size_t k = 0; k < m.triangles.size(); ++k) {
    const auto& t = m.triangles[k];
    os << k + 1 << ' ' << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << ' '
       << (k < m.triangle_case.size() ? int(m.triangle_case[k]) : -1) << ' '
       << (k < m.triangle_level.size() ? int(m.triangle_level[k]) : -1) << '\n';
  }
  os << "# attributes: case_id quadtree_level\n";
}

/// Writes `base.node` and `base.ele`.
inline bool write_triangle_files(const std::string& base, const Exact_mesh_2& m) {
  std::ofstream node(base + ".node"), ele(base + ".ele");
  if (!node || !ele) return false;
  write_triangle_node(node, m);
  write_triangle_ele(ele, m);
  return bool(node) && bool(ele);
}

}  // namespace nonobtuse

#endif
