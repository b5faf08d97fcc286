// The mesh checker (library side of --verify and nonobtuse-check): vertices
// pairwise distinct; every triangle counter-clockwise with positive area and
// no obtuse angle (exact dot-product signs); after cancelling each directed
// edge against its reverse, the remaining edges lie on the input segments, run
// with the domain on their LEFT (outer rings counter-clockwise, holes
// clockwise) and cover each segment exactly once. The orientation matters:
// without it a mesh that fills a hole twice would pass.
#ifndef NONOBTUSE_INTERNAL_MESH_CHECK_MESH_H
#define NONOBTUSE_INTERNAL_MESH_CHECK_MESH_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/mesh/check_tiling.h>
#include <nonobtuse/internal/mesh/exact_triangle.h>

#include <algorithm>
#include <string>
#include <vector>

namespace nonobtuse {

struct Mesh_check_result {
  bool ok = true;
  std::string why;
  std::size_t triangles = 0, right_angles = 0;
  explicit operator bool() const { return ok; }
};

/// `rings`: the domain's rings in exact world coordinates, oriented (outer CCW, holes CW).
inline Mesh_check_result check_mesh(const Exact_mesh_2& mesh, const std::vector<std::vector<Rational_point>>& rings) {
  Mesh_check_result r;
  {
    std::vector<std::uint32_t> order(mesh.vertices.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    internal::Point_less less;
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return less(mesh.vertices[a], mesh.vertices[b]); });
    for (std::size_t i = 1; i < order.size(); ++i)
      if (mesh.vertices[order[i]] == mesh.vertices[order[i - 1]]) {
        r.ok = false;
        r.why = "vertices " + std::to_string(order[i - 1]) + " and " + std::to_string(order[i]) + " coincide at " +
                to_string(mesh.vertices[order[i]]);
        return r;
      }
  }
  std::vector<Exact_triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto& f = mesh.triangles[k];
    for (std::uint32_t i : f)
      if (i >= mesh.vertices.size()) {
        r.ok = false;
        r.why = "triangle " + std::to_string(k) + " names vertex " + std::to_string(i) + " that does not exist";
        return r;
      }
    Exact_triangle t{{mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]}};
    int rights = 0;
    const internal::Triangle_verdict v = internal::check_triangle(t, &rights);
    if (v != internal::Triangle_verdict::ok) {
      r.ok = false;
      r.why = "triangle " + std::to_string(k) + " (" + to_decimal_string(t.v[0]) + ", " + to_decimal_string(t.v[1]) +
              ", " + to_decimal_string(t.v[2]) + ") " +
              (v == internal::Triangle_verdict::obtuse ? "has an obtuse angle"
                                                       : "is not counter-clockwise with positive area");
      return r;
    }
    r.right_angles += std::size_t(rights);
    tris.push_back(std::move(t));
  }
  r.triangles = tris.size();
  std::vector<Boundary_segment> boundary;
  for (const auto& ring : rings)
    for (std::size_t i = 0; i < ring.size(); ++i) boundary.push_back({ring[i], ring[(i + 1) % ring.size()], true});
  const Tiling_result t = internal::check_tiling(tris, boundary);
  if (!t.ok) {
    r.ok = false;
    r.why = "the triangles do not tile the domain: " + t.why;
  }
  return r;
}

}  // namespace nonobtuse

#endif
