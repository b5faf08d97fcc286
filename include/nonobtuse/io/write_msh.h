// gmsh .msh, format 4.1 ASCII, for gmsh / FEniCS (meshio) / deal.II users.
//  * $PhysicalNames: dim 1 tag 1 "boundary", dim 2 tag 2 "domain".
//  * $Entities: one curve entity per boundary loop (tags 1..L, physical 1,
//    closed, so no bounding points) and one surface entity (tag 1,
//    physical 2) bounded by all of them. A loop is a closed chain of boundary
//    edges (boundary_edges.h): one per ring of the domain.
//  * $Nodes: node tag = vertex index + 1; "x y 0" as the writers' doubles
//    (round_to_doubles.h; 17 significant digits). Boundary vertices are
//    classified on their loop's curve, the others on the surface. Nodes are
//    listed per entity (the curves first), so a reader that numbers points in
//    file order (meshio) sees them permuted: map through the node tags.
//  * $Elements: first the boundary edges as 2-node lines (type 1) on their
//    curve, directed with the domain on their left (tags 1..B), then the
//    triangles (type 2, counter-clockwise) on the surface (tags B+1..B+T, in
//    mesh order).
// read_msh (read_fem_formats.h) reads it back; `gmsh -check` accepts it.
#ifndef NONOBTUSE_IO_WRITE_MSH_H
#define NONOBTUSE_IO_WRITE_MSH_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/mesh/boundary_edges.h>
#include <nonobtuse/internal/mesh/rounding.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace nonobtuse {

inline void write_msh(std::ostream& os, const Exact_mesh_2& m) {
  const std::size_t nv = m.vertices.size(), nt = m.triangles.size();
  std::vector<std::array<double, 2>> storage;
  const std::vector<std::array<double, 2>>& xy = internal::doubles_of(m, storage);
  char buf[128];
  auto bbox = [&](const std::vector<std::uint32_t>& ids) {
    std::array<double, 4> b{0, 0, 0, 0};
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const auto& p = xy[ids[k]];
      if (k == 0) b = {p[0], p[1], p[0], p[1]};
      b = {std::min(b[0], p[0]), std::min(b[1], p[1]), std::max(b[2], p[0]), std::max(b[3], p[1])};
    }
    std::snprintf(buf, sizeof buf, "%.17g %.17g 0 %.17g %.17g 0", b[0], b[1], b[2], b[3]);
    return std::string(buf);
  };

  // Loops -> curve entities; vertex classification (0 = surface, c = curve c).
  const std::vector<std::vector<std::uint32_t>> loops = boundary_loops(m);
  const std::vector<std::vector<std::array<std::uint32_t, 2>>> loop_edges = boundary_edge_loops(m);
  std::vector<std::size_t> curve_of(nv, 0);
  for (std::size_t c = 0; c < loops.size(); ++c)
    for (std::uint32_t v : loops[c])
      if (curve_of[v] == 0) curve_of[v] = c + 1;
  std::size_t nb = 0;
  for (const auto& l : loop_edges) nb += l.size();

  os << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  os << "$PhysicalNames\n2\n1 1 \"boundary\"\n2 2 \"domain\"\n$EndPhysicalNames\n";
  os << "$Entities\n0 " << loops.size() << " 1 0\n";
  for (std::size_t c = 0; c < loops.size(); ++c) os << c + 1 << ' ' << bbox(loops[c]) << " 1 1 0\n";
  {
    std::vector<std::uint32_t> all(nv);
    for (std::uint32_t i = 0; i < nv; ++i) all[i] = i;
    os << "1 " << bbox(all) << " 1 2 " << loops.size();
    for (std::size_t c = 0; c < loops.size(); ++c) os << ' ' << c + 1;
    os << '\n';
  }
  os << "$EndEntities\n";

  // Node blocks: one per curve, then the surface; empty blocks are left out.
  std::vector<std::vector<std::uint32_t>> block(loops.size() + 1);
  for (std::uint32_t i = 0; i < nv; ++i) block[curve_of[i]].push_back(i);
  std::size_t nblocks = 0;
  for (const auto& b : block) nblocks += !b.empty();
  os << "$Nodes\n" << nblocks << ' ' << nv << ' ' << (nv ? 1 : 0) << ' ' << nv << '\n';
  auto write_block = [&](int dim, std::size_t tag, const std::vector<std::uint32_t>& ids) {
    if (ids.empty()) return;
    os << dim << ' ' << tag << " 0 " << ids.size() << '\n';
    for (std::uint32_t i : ids) os << i + 1 << '\n';
    for (std::uint32_t i : ids) {
      std::snprintf(buf, sizeof buf, "%.17g %.17g 0\n", xy[i][0], xy[i][1]);
      os << buf;
    }
  };
  for (std::size_t c = 1; c < block.size(); ++c) write_block(1, c, block[c]);
  write_block(2, 1, block[0]);
  os << "$EndNodes\n";

  std::size_t eblocks = nt > 0;
  for (const auto& l : loop_edges) eblocks += !l.empty();
  const std::size_t ne = nb + nt;
  os << "$Elements\n" << eblocks << ' ' << ne << ' ' << (ne ? 1 : 0) << ' ' << ne << '\n';
  std::size_t tag = 0;
  for (std::size_t c = 0; c < loop_edges.size(); ++c) {
    if (loop_edges[c].empty()) continue;
    os << "1 " << c + 1 << " 1 " << loop_edges[c].size() << '\n';
    for (const auto& e : loop_edges[c]) os << ++tag << ' ' << e[0] + 1 << ' ' << e[1] + 1 << '\n';
  }
  if (nt > 0) {
    os << "2 1 2 " << nt << '\n';
    for (const auto& t : m.triangles) os << ++tag << ' ' << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }
  os << "$EndElements\n";
}

inline bool write_msh_file(const std::string& path, const Exact_mesh_2& m) {
  std::ofstream os(path);
  if (!os) return false;
  write_msh(os, m);
  return bool(os);
}

}  // namespace nonobtuse

#endif
