// Exact_mesh_2: the output of the mesher as a plain indexed triangle set with
// exact vertices in world coordinates, and what each triangle came from (its
// leaf's case and quadtree level). Exporters (io/) and the CGAL
// triangulation builder read this. The vertices are a Mesh_vertices
// (internal/mesh/mesh_vertices.h): grid points as two integers, the rest as
// rationals; `vertices[i]` is the exact Rational_point, by value.
#ifndef NONOBTUSE_EXACT_MESH_2_H
#define NONOBTUSE_EXACT_MESH_2_H

#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/mesh/mesh_vertices.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace nonobtuse {

/// Where a mesh vertex came from (for research use), by priority: an input
/// vertex, a corner of a quadtree leaf, a point a deeper neighbour put on a
/// leaf's side, the crossing of an input edge with a leaf's border, or a
/// Steiner point a leaf case added (inside the leaf or on an input edge).
/// Where a vertex came from. When leaves sharing a vertex say different
/// things, the most specific (the lowest) kind wins; so a side point of one
/// leaf, which is a corner of the deeper neighbour that put it there, ends up
/// a quad corner. side_point is what a leaf alone reports (the live mesh's
/// per-leaf rule), not a kind left in a merged mesh.
struct Vertex_origin {
  enum Kind : std::uint8_t { input_vertex, quad_corner, side_point, edge_crossing, steiner } kind = steiner;
  std::uint16_t case_index = 0;  ///< the leaf case that first emitted the vertex (index into case_names)
};

inline const char* to_string(Vertex_origin::Kind k) {
  switch (k) {
    case Vertex_origin::input_vertex: return "input vertex";
    case Vertex_origin::quad_corner: return "quad corner";
    case Vertex_origin::side_point: return "side point";
    case Vertex_origin::edge_crossing: return "edge crossing";
    default: return "steiner";
  }
}

struct Exact_mesh_2 {
  Mesh_vertices vertices;                                ///< exact world coordinates, pairwise distinct
  std::vector<std::array<std::uint32_t, 3>> triangles;   ///< counter-clockwise
  std::vector<std::uint16_t> triangle_case;              ///< index into case_names
  std::vector<std::uint8_t> triangle_level;              ///< quadtree level of the leaf
  std::vector<std::string> case_names;
  std::vector<Vertex_origin> vertex_origin;              ///< one per vertex
  /// What floating-point formats write, one pair per vertex when set
  /// (internal::round_to_doubles; Quadtree_mesher_2 fills it). Empty: the
  /// writers compute it. Whoever changes `vertices` must clear it.
  std::vector<std::array<double, 2>> rounded_vertices;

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
  std::size_t obtuse_after_rounding = 0;  ///< triangles obtuse, flat or flipped with the doubles the writers output (round_to_doubles.h)
  std::size_t obtuse_after_nearest_rounding = 0;  ///< the same with every coordinate rounded to the nearest double
  std::map<std::string, std::size_t> cases;  ///< case name -> number of leaves
  /// Wall times of the stages (Mesher_visitor.h names them).
  double quadtree_ms = 0, triangulate_ms = 0, assemble_ms = 0, verify_ms = 0, statistics_ms = 0;
  /// Wall time of verify and statistics together: with verify on and more
  /// than one thread they run at the same time, and this is less than
  /// their sum (the stages' times then overlap; do not add them).
  double verify_and_statistics_ms = 0;
  unsigned threads = 1;  ///< threads the leaves were triangulated on
};

}  // namespace nonobtuse

#endif
