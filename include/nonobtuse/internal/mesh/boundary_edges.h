// The boundary of an indexed triangle mesh: the directed triangle edges left
// after cancelling each edge against its reverse. With counter-clockwise
// triangles they run with the mesh on their LEFT (outer rings counter-
// clockwise, holes clockwise). For a mesher output they lie on the input
// rings and cover them exactly (check_mesh.h checks it); the exporters use
// them for gmsh line elements and Triangle's node boundary markers.
#ifndef NONOBTUSE_INTERNAL_MESH_BOUNDARY_EDGES_H
#define NONOBTUSE_INTERNAL_MESH_BOUNDARY_EDGES_H

#include <nonobtuse/Exact_mesh_2.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace nonobtuse {

namespace internal {

inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; }

}  // namespace internal

/// The boundary edges, grouped into closed loops: within a loop each edge
/// starts where the previous one ends. Loops start at their smallest vertex
/// index and come in increasing order of it (a deterministic order). If a
/// vertex has several outgoing boundary edges (a pinched boundary, never the
/// case for a mesher output, whose rings are disjoint), the walk takes them in
/// increasing target order; every boundary edge is still reported once.
inline std::vector<std::vector<std::uint32_t>> boundary_loops(const Exact_mesh_2& m) {
  std::vector<std::uint64_t> directed;
  directed.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) directed.push_back(internal::edge_key(t[i], t[(i + 1) % 3]));
  std::sort(directed.begin(), directed.end());
  std::vector<std::uint64_t> out;  // source << 32 | target, sorted
  for (std::size_t i = 0; i < directed.size(); ++i) {
    const std::uint64_t e = directed[i];
    const std::uint64_t r = internal::edge_key(std::uint32_t(e & 0xffffffffu), std::uint32_t(e >> 32));
    if (!std::binary_search(directed.begin(), directed.end(), r)) out.push_back(e);
  }
  out.erase(std::unique(out.begin(), out.end()), out.end());
  std::vector<char> used(out.size(), 0);
  auto first_unused_from = [&](std::uint32_t v) -> std::size_t {
    auto it = std::lower_bound(out.begin(), out.end(), internal::edge_key(v, 0));
    for (; it != out.end() && std::uint32_t(*it >> 32) == v; ++it)
      if (!used[std::size_t(it - out.begin())]) return std::size_t(it - out.begin());
    return out.size();
  };
  std::vector<std::vector<std::uint32_t>> loops;
  for (std::size_t s = 0; s < out.size(); ++s) {
    if (used[s]) continue;
    std::vector<std::uint32_t> loop;
    const std::uint32_t start = std::uint32_t(out[s] >> 32);
    std::size_t e = s;
    while (e < out.size()) {
      used[e] = 1;
      loop.push_back(std::uint32_t(out[e] >> 32));
      const std::uint32_t next = std::uint32_t(out[e] & 0xffffffffu);
      if (next == start) break;
      e = first_unused_from(next);
      if (e == out.size()) loop.push_back(next);  // open chain: only for a non-manifold input
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

/// The boundary edges of each loop of boundary_loops, in walking order,
/// directed with the mesh on their left.
inline std::vector<std::vector<std::array<std::uint32_t, 2>>> boundary_edge_loops(const Exact_mesh_2& m) {
  std::vector<std::uint64_t> directed;
  directed.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) directed.push_back(internal::edge_key(t[i], t[(i + 1) % 3]));
  std::sort(directed.begin(), directed.end());
  auto is_boundary = [&](std::uint32_t a, std::uint32_t b) {
    return std::binary_search(directed.begin(), directed.end(), internal::edge_key(a, b)) &&
           !std::binary_search(directed.begin(), directed.end(), internal::edge_key(b, a));
  };
  std::vector<std::vector<std::array<std::uint32_t, 2>>> out;
  for (const auto& loop : boundary_loops(m)) {
    out.emplace_back();
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
      if (is_boundary(a, b)) out.back().push_back({a, b});  // false only for the wrap of an open chain
    }
  }
  return out;
}

/// Every boundary edge once, directed with the mesh on its left, loop after
/// loop (boundary_edge_loops), each loop in walking order.
inline std::vector<std::array<std::uint32_t, 2>> boundary_edges(const Exact_mesh_2& m) {
  std::vector<std::array<std::uint32_t, 2>> edges;
  for (const auto& loop : boundary_edge_loops(m)) edges.insert(edges.end(), loop.begin(), loop.end());
  return edges;
}

/// One flag per vertex: 1 if it is an endpoint of a boundary edge, else 0.
inline std::vector<std::uint8_t> boundary_vertex_flags(const Exact_mesh_2& m) {
  std::vector<std::uint8_t> flag(m.vertices.size(), 0);
  for (const auto& e : boundary_edges(m)) flag[e[0]] = flag[e[1]] = 1;
  return flag;
}

}  // namespace nonobtuse

#endif
