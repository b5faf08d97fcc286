// Readers for the FEM exports (write_vtu.h, write_msh.h, write_triangle.h),
// used by the round-trip tests and by anyone who wants the double mesh back:
//  * read_vtu: VTK XML UnstructuredGrid, ASCII DataArrays, triangles only;
//  * read_msh: gmsh 4.1 ASCII, 2-node lines and 3-node triangles only;
//  * read_triangle: Triangle .node / .ele (0- or 1-based, as Triangle allows).
// They read what the writers write and the common variants of it, not the
// whole of each format (no binary/appended data, no other element types:
// those are reported as Parse_error naming the file and line).
#ifndef NONOBTUSE_IO_READ_FEM_FORMATS_H
#define NONOBTUSE_IO_READ_FEM_FORMATS_H

#include <nonobtuse/Errors.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace nonobtuse {

/// A mesh as a floating-point FEM code sees it. Indices are 0-based.
struct Fem_mesh_2 {
  std::vector<std::array<double, 2>> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<int> case_id, level;      ///< per triangle (vtu CellData, .ele attributes), empty if absent
  std::vector<std::string> case_names;  ///< vtu only (from the case_names comment)
  std::vector<int> vertex_origin;       ///< vtu PointData "vertex_origin", empty if absent
  std::vector<int> boundary_marker;     ///< .node markers, empty if absent
  std::vector<std::array<std::uint32_t, 2>> segments;    ///< msh line elements, in file order
  std::vector<int> segment_physical, triangle_physical;  ///< msh: physical tag of each element's entity (0 if none)
  std::map<int, std::string> physical_names;             ///< msh: (dim * 1000000 + tag) -> name
};

namespace internal {

/// Whitespace-separated tokens with their line numbers; '#' starts a comment
/// when `hash_comments`.
class Fem_tokens {
 public:
  Fem_tokens(std::istream& is, std::string source, bool hash_comments) : source_(std::move(source)) {
    std::string line;
    std::size_t ln = 0;
    while (std::getline(is, line)) {
      ++ln;
      if (hash_comments) {
        const auto h = line.find('#');
        if (h != std::string::npos) line.resize(h);
      }
      std::istringstream ls(line);
      std::string t;
      while (ls >> t) toks_.push_back({t, ln});
      last_line_ = ln;
    }
  }
  Fem_tokens(const std::string& text, std::size_t first_line, std::string source) : source_(std::move(source)) {
    std::size_t ln = first_line;
    std::string t;
    for (char c : text) {
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        if (!t.empty()) toks_.push_back({t, ln});
        t.clear();
        if (c == '\n') ++ln;
      } else {
        t += c;
      }
    }
    if (!t.empty()) toks_.push_back({t, ln});
    last_line_ = ln;
  }
  bool done() const { return k_ >= toks_.size(); }
  std::string where() const { return source_ + ":" + std::to_string(k_ < toks_.size() ? toks_[k_].line : last_line_); }
  [[noreturn]] void fail(const std::string& what) const { throw Parse_error(where() + ": " + what); }
  const std::string& peek(const std::string& what) const {
    if (done()) fail("file ends before " + what);
    return toks_[k_].text;
  }
  const std::string& next(const std::string& what) {
    const std::string& t = peek(what);
    ++k_;
    return t;
  }
  long long integer(const std::string& what) {
    const std::string t = peek(what);
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (t.empty() || *end != '\0' || errno != 0) fail(what + ": \"" + t + "\" is not an integer");
    ++k_;
    return v;
  }
  double real(const std::string& what) {
    const std::string t = peek(what);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
      fail(what + ": \"" + t + "\" is not a finite number");
    ++k_;
    return v;
  }
  /// An integer attribute written as a real (Triangle attributes): must be integral.
  int integral_real(const std::string& what) {
    const double v = real(what);
    if (v != std::floor(v) || std::fabs(v) > 2147483647.0) {
      --k_;
      fail(what + " is not an integer");
    }
    return int(v);
  }
  std::uint32_t index(const std::string& what, long long base, std::size_t count) {
    const long long v = integer(what) - base;
    if (v < 0 || std::size_t(v) >= count) {
      --k_;
      fail(what + " names vertex " + std::to_string(v + base) + ", not in [" + std::to_string(base) + ", " +
           std::to_string(base + (long long)count - 1) + "]");
    }
    return std::uint32_t(v);
  }
  void expect(const std::string& s) {
    if (next("\"" + s + "\"") != s) {
      --k_;
      fail("expected \"" + s + "\", found \"" + toks_[k_].text + "\"");
    }
  }

 private:
  struct Tok {
    std::string text;
    std::size_t line;
  };
  std::string source_;
  std::vector<Tok> toks_;
  std::size_t k_ = 0, last_line_ = 0;
};

inline std::size_t line_of(const std::string& s, std::size_t pos) {
  std::size_t n = 1;
  for (std::size_t i = 0; i < pos && i < s.size(); ++i) n += s[i] == '\n';
  return n;
}

/// Value of attribute `name` in the tag text `tag` ("<X a=\"1\" b='2'>"), or "" if absent.
inline std::string xml_attribute(const std::string& tag, const std::string& name) {
  for (std::size_t p = tag.find(name); p != std::string::npos; p = tag.find(name, p + 1)) {
    if (p == 0 || !(tag[p - 1] == ' ' || tag[p - 1] == '\t' || tag[p - 1] == '\n' || tag[p - 1] == '\r')) continue;
    std::size_t q = p + name.size();
    while (q < tag.size() && (tag[q] == ' ' || tag[q] == '\t')) ++q;
    if (q >= tag.size() || tag[q] != '=') continue;
    ++q;
    while (q < tag.size() && (tag[q] == ' ' || tag[q] == '\t')) ++q;
    if (q >= tag.size() || (tag[q] != '"' && tag[q] != '\'')) continue;
    const std::size_t e = tag.find(tag[q], q + 1);
    if (e == std::string::npos) return "";
    return tag.substr(q + 1, e - q - 1);
  }
  return "";
}

struct Vtu_array {
  std::string name, type;
  int components = 1;
  std::string body;
  std::size_t body_line = 1;
};

/// The DataArrays between `<section` and `</section>` (first occurrence).
inline std::vector<Vtu_array> vtu_arrays(const std::string& s, const std::string& section, const std::string& source,
                                         bool required) {
  std::vector<Vtu_array> out;
  const std::size_t open = s.find("<" + section);
  if (open == std::string::npos) {
    if (required) throw Parse_error(source + ": no <" + section + "> element");
    return out;
  }
  const std::size_t close = s.find("</" + section + ">", open);
  if (close == std::string::npos)
    throw Parse_error(source + ":" + std::to_string(line_of(s, open)) + ": <" + section + "> is not closed");
  for (std::size_t p = s.find("<DataArray", open); p != std::string::npos && p < close;
       p = s.find("<DataArray", p + 1)) {
    const std::size_t gt = s.find('>', p);
    if (gt == std::string::npos) throw Parse_error(source + ":" + std::to_string(line_of(s, p)) + ": unterminated tag");
    const std::string tag = s.substr(p, gt - p + 1);
    Vtu_array a;
    a.name = xml_attribute(tag, "Name");
    a.type = xml_attribute(tag, "type");
    const std::string nc = xml_attribute(tag, "NumberOfComponents");
    a.components = nc.empty() ? 1 : std::atoi(nc.c_str());
    const std::string fmt = xml_attribute(tag, "format");
    if (fmt != "ascii")
      throw Parse_error(source + ":" + std::to_string(line_of(s, p)) + ": DataArray \"" + a.name + "\" has format \"" +
                        fmt + "\" (only ascii is read)");
    if (tag.size() >= 2 && tag[tag.size() - 2] == '/') {  // <DataArray ... />
      out.push_back(a);
      continue;
    }
    const std::size_t end = s.find("</DataArray>", gt);
    if (end == std::string::npos || end > close)
      throw Parse_error(source + ":" + std::to_string(line_of(s, p)) + ": DataArray \"" + a.name + "\" is not closed");
    a.body = s.substr(gt + 1, end - gt - 1);
    a.body_line = line_of(s, gt);
    out.push_back(std::move(a));
  }
  return out;
}

inline const Vtu_array* find_array(const std::vector<Vtu_array>& v, const std::string& name) {
  for (const auto& a : v)
    if (a.name == name) return &a;
  return nullptr;
}

inline std::vector<long long> vtu_integers(const Vtu_array& a, const std::string& source) {
  Fem_tokens t(a.body, a.body_line, source);
  std::vector<long long> out;
  while (!t.done()) out.push_back(t.integer("DataArray \"" + a.name + "\""));
  return out;
}

}  // namespace internal

// ---------------------------------------------------------------- VTU
inline Fem_mesh_2 read_vtu(std::istream& is, const std::string& source) {
  const std::string s((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  Fem_mesh_2 m;
  const std::size_t vf = s.find("<VTKFile");
  if (vf == std::string::npos) throw Parse_error(source + ":1: no <VTKFile> element");
  {
    const std::string tag = s.substr(vf, s.find('>', vf) - vf + 1);
    if (internal::xml_attribute(tag, "type") != "UnstructuredGrid")
      throw Parse_error(source + ":" + std::to_string(internal::line_of(s, vf)) + ": not an UnstructuredGrid file");
  }
  const std::size_t piece = s.find("<Piece");
  if (piece == std::string::npos) throw Parse_error(source + ": no <Piece> element");
  if (s.find("<Piece", piece + 1) != std::string::npos)
    throw Parse_error(source + ": more than one <Piece> (not read)");
  const std::string ptag = s.substr(piece, s.find('>', piece) - piece + 1);
  const long long np = std::atoll(internal::xml_attribute(ptag, "NumberOfPoints").c_str());
  const long long nc = std::atoll(internal::xml_attribute(ptag, "NumberOfCells").c_str());
  const std::string where = source + ":" + std::to_string(internal::line_of(s, piece));
  if (np < 0 || nc < 0 || internal::xml_attribute(ptag, "NumberOfPoints").empty() ||
      internal::xml_attribute(ptag, "NumberOfCells").empty())
    throw Parse_error(where + ": <Piece> without valid NumberOfPoints / NumberOfCells");

  // Case names from the comment written by write_vtu.
  const std::size_t cn = s.find("<!-- case_names");
  if (cn != std::string::npos) {
    const std::size_t end = s.find("-->", cn);
    if (end == std::string::npos) throw Parse_error(source + ": unterminated case_names comment");
    std::istringstream cs(s.substr(cn, end - cn));
    std::string line;
    std::getline(cs, line);
    while (std::getline(cs, line)) {
      if (line.empty()) continue;
      const std::size_t sp = line.find(' ');
      const long id = std::atol(line.substr(0, sp).c_str());
      if (id != long(m.case_names.size())) throw Parse_error(source + ": case_names comment out of order");
      m.case_names.push_back(sp == std::string::npos ? std::string() : line.substr(sp + 1));
    }
  }

  const auto points = internal::vtu_arrays(s, "Points", source, true);
  if (points.size() != 1 || points[0].components != 3)
    throw Parse_error(source + ": <Points> must hold one 3-component DataArray");
  {
    internal::Fem_tokens t(points[0].body, points[0].body_line, source);
    for (long long i = 0; i < np; ++i) {
      const std::string what = "point " + std::to_string(i);
      const double x = t.real(what), y = t.real(what), z = t.real(what);
      if (z != 0) t.fail(what + " has z != 0: not a planar mesh");
      m.points.push_back({x, y});
    }
    if (!t.done()) t.fail("more than NumberOfPoints points");
  }
  const auto cells = internal::vtu_arrays(s, "Cells", source, true);
  const internal::Vtu_array* conn = internal::find_array(cells, "connectivity");
  const internal::Vtu_array* offs = internal::find_array(cells, "offsets");
  const internal::Vtu_array* types = internal::find_array(cells, "types");
  if (!conn || !offs || !types) throw Parse_error(source + ": <Cells> needs connectivity, offsets and types");
  const std::vector<long long> c = internal::vtu_integers(*conn, source), o = internal::vtu_integers(*offs, source),
                               ty = internal::vtu_integers(*types, source);
  if (o.size() != std::size_t(nc) || ty.size() != std::size_t(nc))
    throw Parse_error(where + ": offsets / types do not have NumberOfCells entries");
  long long prev = 0;
  for (long long k = 0; k < nc; ++k) {
    if (ty[std::size_t(k)] != 5)
      throw Parse_error(where + ": cell " + std::to_string(k) + " is not a VTK_TRIANGLE (5)");
    if (o[std::size_t(k)] != prev + 3 || std::size_t(o[std::size_t(k)]) > c.size())
      throw Parse_error(where + ": offset of cell " + std::to_string(k) + " is not that of a triangle");
    std::array<std::uint32_t, 3> tri{};
    for (int j = 0; j < 3; ++j) {
      const long long v = c[std::size_t(prev + j)];
      if (v < 0 || v >= np)
        throw Parse_error(where + ": cell " + std::to_string(k) + " names point " + std::to_string(v) + " of " +
                          std::to_string(np));
      tri[std::size_t(j)] = std::uint32_t(v);
    }
    m.triangles.push_back(tri);
    prev += 3;
  }
  if (c.size() != std::size_t(prev)) throw Parse_error(where + ": connectivity longer than the cells");
  auto int_array = [&](const std::vector<internal::Vtu_array>& arrays, const std::string& name, long long n) {
    std::vector<int> out;
    const internal::Vtu_array* a = internal::find_array(arrays, name);
    if (!a) return out;
    for (long long v : internal::vtu_integers(*a, source)) out.push_back(int(v));
    if (out.size() != std::size_t(n))
      throw Parse_error(where + ": DataArray \"" + name + "\" has " + std::to_string(out.size()) +
                        " values, expected " + std::to_string(n));
    return out;
  };
  const auto cell_data = internal::vtu_arrays(s, "CellData", source, false);
  m.case_id = int_array(cell_data, "case_id", nc);
  m.level = int_array(cell_data, "quadtree_level", nc);
  const auto point_data = internal::vtu_arrays(s, "PointData", source, false);
  m.vertex_origin = int_array(point_data, "vertex_origin", np);
  return m;
}

// ---------------------------------------------------------------- gmsh 4.1
inline Fem_mesh_2 read_msh(std::istream& is, const std::string& source) {
  Fem_mesh_2 m;
  std::map<int, std::vector<int>> curve_phys, surface_phys;  // entity tag -> physical tags
  std::vector<std::string> lines;
  for (std::string l; std::getline(is, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  bool have_format = false, have_nodes = false, have_elements = false;
  std::vector<char> seen;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty() || lines[i][0] != '$') continue;
    const std::string name = lines[i].substr(1);
    std::size_t j = i + 1;
    while (j < lines.size() && lines[j] != "$End" + name) ++j;
    if (j == lines.size())
      throw Parse_error(source + ":" + std::to_string(i + 1) + ": section $" + name + " is not closed");
    if (name == "PhysicalNames") {
      std::istringstream hs(i + 1 < j ? lines[i + 1] : std::string());
      long n = -1;
      hs >> n;
      if (n < 0 || std::size_t(n) != j - i - 2)
        throw Parse_error(source + ":" + std::to_string(i + 2) + ": bad $PhysicalNames count");
      for (std::size_t k = i + 2; k < j; ++k) {
        std::istringstream ls(lines[k]);
        int dim = -1, tag = -1;
        ls >> dim >> tag;
        const std::size_t q0 = lines[k].find('"'), q1 = lines[k].rfind('"');
        if (!ls || q0 == std::string::npos || q1 == q0)
          throw Parse_error(source + ":" + std::to_string(k + 1) + ": bad physical name");
        m.physical_names[dim * 1000000 + tag] = lines[k].substr(q0 + 1, q1 - q0 - 1);
      }
      i = j;
      continue;
    }
    std::string body;
    for (std::size_t k = i + 1; k < j; ++k) body += lines[k] + '\n';
    internal::Fem_tokens t(body, i + 2, source);
    if (name == "MeshFormat") {
      if (t.next("the version") != "4.1") t.fail("only gmsh format 4.1 is read");
      if (t.integer("the file type") != 0) t.fail("only ASCII .msh is read");
      t.integer("the data size");
      have_format = true;
    } else if (name == "Entities") {
      const long long np = t.integer("#points"), nc = t.integer("#curves"), ns = t.integer("#surfaces"),
                      nvol = t.integer("#volumes");
      if (nvol != 0) t.fail("volume entities in a 2D mesh");
      for (long long k = 0; k < np; ++k) {
        t.integer("point tag");
        for (int c = 0; c < 3; ++c) t.real("point coordinate");
        const long long nph = t.integer("#physical tags");
        for (long long p = 0; p < nph; ++p) t.integer("physical tag");
      }
      auto entity = [&](std::map<int, std::vector<int>>& phys, const char* what) {
        const int tag = int(t.integer(std::string(what) + " tag"));
        for (int c = 0; c < 6; ++c) t.real("bounding box");
        const long long nph = t.integer("#physical tags");
        for (long long p = 0; p < nph; ++p) phys[tag].push_back(int(t.integer("physical tag")));
        phys[tag];
        const long long nb = t.integer("#bounding entities");
        for (long long b = 0; b < nb; ++b) t.integer("bounding entity");
      };
      for (long long k = 0; k < nc; ++k) entity(curve_phys, "curve");
      for (long long k = 0; k < ns; ++k) entity(surface_phys, "surface");
    } else if (name == "Nodes") {
      const long long nblocks = t.integer("#entity blocks"), nn = t.integer("#nodes");
      t.integer("min node tag");
      t.integer("max node tag");
      m.points.assign(std::size_t(nn), {0, 0});
      seen.assign(std::size_t(nn), 0);
      for (long long b = 0; b < nblocks; ++b) {
        t.integer("entity dim");
        t.integer("entity tag");
        if (t.integer("parametric") != 0) t.fail("parametric nodes are not read");
        const long long n = t.integer("#nodes in block");
        std::vector<std::uint32_t> tags;
        for (long long k = 0; k < n; ++k) {
          const std::uint32_t v = t.index("node tag", 1, std::size_t(nn));
          if (seen[v]) t.fail("node tag " + std::to_string(v + 1) + " appears twice");
          seen[v] = 1;
          tags.push_back(v);
        }
        for (std::uint32_t v : tags) {
          const double x = t.real("x"), y = t.real("y"), z = t.real("z");
          if (z != 0) t.fail("node " + std::to_string(v + 1) + " has z != 0");
          m.points[v] = {x, y};
        }
      }
      for (std::size_t v = 0; v < seen.size(); ++v)
        if (!seen[v]) t.fail("node tag " + std::to_string(v + 1) + " is missing (tags must be 1..#nodes)");
      have_nodes = true;
    } else if (name == "Elements") {
      if (!have_nodes) t.fail("$Elements before $Nodes");
      const long long nblocks = t.integer("#entity blocks");
      t.integer("#elements");
      t.integer("min element tag");
      t.integer("max element tag");
      for (long long b = 0; b < nblocks; ++b) {
        const long long dim = t.integer("entity dim"), tag = t.integer("entity tag"), type = t.integer("element type");
        const long long n = t.integer("#elements in block");
        const auto& phys = dim == 1 ? curve_phys : surface_phys;
        const auto it = phys.find(int(tag));
        const int ph = it != phys.end() && !it->second.empty() ? it->second.front() : 0;
        if (!((dim == 1 && type == 1) || (dim == 2 && type == 2)))
          t.fail("element block of type " + std::to_string(type) + " on dim " + std::to_string(dim) +
                 " (only lines on curves and triangles on surfaces are read)");
        for (long long k = 0; k < n; ++k) {
          t.integer("element tag");
          if (type == 1) {
            const std::uint32_t a = t.index("line node", 1, m.points.size());
            const std::uint32_t c = t.index("line node", 1, m.points.size());
            m.segments.push_back({a, c});
            m.segment_physical.push_back(ph);
          } else {
            std::array<std::uint32_t, 3> tri{};
            for (auto& v : tri) v = t.index("triangle node", 1, m.points.size());
            m.triangles.push_back(tri);
            m.triangle_physical.push_back(ph);
          }
        }
      }
      have_elements = true;
    }
    if (name != "PhysicalNames" && name != "Entities" && name != "MeshFormat" && name != "Nodes" &&
        name != "Elements") {
      // unknown sections are skipped, as gmsh does
    } else if (!t.done()) {
      t.fail("unexpected data at the end of $" + name);
    }
    i = j;
  }
  if (!have_format) throw Parse_error(source + ": no $MeshFormat section");
  if (!have_elements) throw Parse_error(source + ": no $Elements section");
  return m;
}

// ---------------------------------------------------------------- Triangle
inline Fem_mesh_2 read_triangle(std::istream& node, std::istream& ele, const std::string& base) {
  Fem_mesh_2 m;
  internal::Fem_tokens n(node, base + ".node", true);
  const long long nv = n.integer("the vertex count");
  if (n.integer("the dimension") != 2) n.fail("dimension must be 2");
  const long long nattr = n.integer("the attribute count");
  const long long nmark = n.integer("the boundary marker count");
  if (nmark != 0 && nmark != 1) n.fail("boundary marker count must be 0 or 1");
  long long base_index = 1;
  for (long long i = 0; i < nv; ++i) {
    const std::string what = "vertex " + std::to_string(i);
    const long long id = n.integer(what + " number");
    if (i == 0 && (id == 0 || id == 1)) base_index = id;
    if (id != i + base_index) n.fail(what + " is numbered " + std::to_string(id));
    const double x = n.real(what), y = n.real(what);
    m.points.push_back({x, y});
    for (long long a = 0; a < nattr; ++a) n.real(what + " attribute");
    if (nmark) m.boundary_marker.push_back(int(n.integer(what + " boundary marker")));
  }
  if (!n.done()) n.fail("more vertices than announced");
  internal::Fem_tokens e(ele, base + ".ele", true);
  const long long nt = e.integer("the triangle count");
  if (e.integer("nodes per triangle") != 3) e.fail("only 3-node triangles are read");
  const long long tattr = e.integer("the attribute count");
  for (long long k = 0; k < nt; ++k) {
    const std::string what = "triangle " + std::to_string(k);
    if (e.integer(what + " number") != k + base_index) e.fail(what + " is misnumbered");
    std::array<std::uint32_t, 3> tri{};
    for (auto& v : tri) v = e.index(what, base_index, m.points.size());
    m.triangles.push_back(tri);
    for (long long a = 0; a < tattr; ++a) {
      if (a == 0) m.case_id.push_back(e.integral_real(what + " case_id"));
      else if (a == 1) m.level.push_back(e.integral_real(what + " quadtree_level"));
      else e.real(what + " attribute");
    }
  }
  if (!e.done()) e.fail("more triangles than announced");
  return m;
}

inline Fem_mesh_2 read_vtu_file(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw Parse_error("cannot open " + path);
  return read_vtu(is, path);
}

inline Fem_mesh_2 read_msh_file(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw Parse_error("cannot open " + path);
  return read_msh(is, path);
}

/// Reads `base.node` and `base.ele`.
inline Fem_mesh_2 read_triangle_files(const std::string& base) {
  std::ifstream node(base + ".node"), ele(base + ".ele");
  if (!node) throw Parse_error("cannot open " + base + ".node");
  if (!ele) throw Parse_error("cannot open " + base + ".ele");
  return read_triangle(node, ele, base);
}

}  // namespace nonobtuse

#endif
