// VTK XML UnstructuredGrid (.vtu), ASCII, for ParaView / VTK users.
//  * Points: "x y 0", the writers' doubles of the exact value (round_to_doubles.h)
//    (17 significant digits: reads back to that very double).
//  * Cells: triangles (VTK_TRIANGLE = 5), counter-clockwise, 0-based.
//  * CellData "case_id" (Int32, index into mesh.case_names) and
//    "quadtree_level" (Int32, the level of the leaf the triangle came from).
//  * PointData "vertex_origin" (Int32, Vertex_origin::Kind) when the mesh has
//    one origin per vertex.
//  * The case names, id by id, in an XML comment before <UnstructuredGrid>:
//      <!-- case_names
//      0 name
//      1 name
//      -->
//    (names are written with "--" replaced by "- -", which XML comments forbid).
// read_vtu (read_fem_formats.h) reads it back.
#ifndef NONOBTUSE_IO_WRITE_VTU_H
#define NONOBTUSE_IO_WRITE_VTU_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/mesh/rounding.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace nonobtuse {

namespace internal {

inline std::string xml_comment_safe(std::string s) {
  for (std::size_t p = s.find("--"); p != std::string::npos; p = s.find("--", p)) s.replace(p, 2, "- -");
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace internal

inline void write_vtu(std::ostream& os, const Exact_mesh_2& m) {
  const std::size_t nv = m.vertices.size(), nt = m.triangles.size();
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  os << "<!-- case_names\n";
  for (std::size_t i = 0; i < m.case_names.size(); ++i)
    os << i << ' ' << internal::xml_comment_safe(m.case_names[i]) << '\n';
  os << "-->\n";
  os << "<UnstructuredGrid>\n"
     << "<Piece NumberOfPoints=\"" << nv << "\" NumberOfCells=\"" << nt << "\">\n";
  os << "<Points>\n<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  char buf[64];
  std::vector<std::array<double, 2>> storage;
  for (const auto& v : internal::doubles_of(m, storage)) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g 0\n", v[0], v[1]);
    os << buf;
  }
  os << "</DataArray>\n</Points>\n";
  os << "<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : m.triangles) os << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < nt; ++i) os << 3 * (i + 1) << (i + 1 == nt || i % 16 == 15 ? '\n' : ' ');
  os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < nt; ++i) os << 5 << (i + 1 == nt || i % 32 == 31 ? '\n' : ' ');
  os << "</DataArray>\n</Cells>\n";
  os << "<CellData Scalars=\"case_id\">\n<DataArray type=\"Int32\" Name=\"case_id\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < nt; ++i)
    os << (i < m.triangle_case.size() ? int(m.triangle_case[i]) : -1) << (i + 1 == nt || i % 32 == 31 ? '\n' : ' ');
  os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"quadtree_level\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < nt; ++i)
    os << (i < m.triangle_level.size() ? int(m.triangle_level[i]) : -1) << (i + 1 == nt || i % 32 == 31 ? '\n' : ' ');
  os << "</DataArray>\n</CellData>\n";
  if (nv > 0 && m.vertex_origin.size() == nv) {
    os << "<PointData>\n<DataArray type=\"Int32\" Name=\"vertex_origin\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < nv; ++i)
      os << int(m.vertex_origin[i].kind) << (i + 1 == nv || i % 32 == 31 ? '\n' : ' ');
    os << "</DataArray>\n</PointData>\n";
  }
  os << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

inline bool write_vtu_file(const std::string& path, const Exact_mesh_2& m) {
  std::ofstream os(path);
  if (!os) return false;
  write_vtu(os, m);
  return bool(os);
}

}  // namespace nonobtuse

#endif
