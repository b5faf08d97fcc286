// Exact_mesh_2: the output of the mesher as a plain indexed triangle set with
// exact rational vertices in world coordinates, and what each triangle came
// from (its leaf's case and quadtree level). Exporters (io/) and the CGAL
// triangulation builder read this.
#ifndef NONOBTUSE_EXACT_MESH_2_H
#define NONOBTUSE_EXACT_MESH_2_H

#include <nonobtuse/internal/input/rational.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace nonobtuse {

struct Exact_mesh_2 {
  std::vector<Rational_point> vertices;                  ///< exact world coordinates, pairwise distinct
  std::vector<std::array<std::uint32_t, 3>> triangles;   ///< counter-clockwise
  std::vector<std::uint16_t> triangle_case;              ///< index into case_names
  std::vector<std::uint8_t> triangle_level;              ///< quadtree level of the leaf
  std::vector<std::string> case_names;

  std::size_t number_of_vertices() const { return vertices.size(); }
  std::size_t number_of_triangles() const { return triangles.size(); }
};

/// Statistics of a mesh (printed for people, written as JSON with --stats).
struct Mesh_statistics {
  std::size_t vertices = 0, triangles = 0, right_triangles = 0;
  double min_angle = 0, max_angle = 0;  ///< degrees; max_angle <= 90 is decided exactly, the value is rounded
  int max_depth = 0;
  std::size_t fallbacks = 0;
  std::size_t non_double_vertices = 0;    ///< vertices with a coordinate that is not exactly a double
  std::size_t obtuse_after_rounding = 0;  ///< triangles obtuse (or flat) once coordinates are rounded to doubles
  std::map<std::string, std::size_t> cases;  ///< case name -> number of leaves
  double quadtree_ms = 0, triangulate_ms = 0, assemble_ms = 0, verify_ms = 0;
};

}  // namespace nonobtuse

#endif
