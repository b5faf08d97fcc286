// FEM export formats (export stage of the pipeline): VTK .vtu, gmsh .msh 4.1
// and Triangle .node/.ele. Each is written and read back on random domains
// and shared domains: same vertex count, same triangles (connectivity exact,
// counter-clockwise), coordinates equal to the nearest doubles of the exact
// vertices, case and level arrays, and the boundary (msh line elements, node
// markers) equal to the mesh boundary. The boundary itself is checked against
// an exact oracle: boundary edges chain along every input segment, in the
// segment's direction (domain on the left). Independent checks: `gmsh -check`
// loads every .msh (gmsh must be installed: scripts/setup), a structural XML
// check of the .vtu written without the reader, and meshio (Debian's
// python3-meshio, installed by scripts/setup; $NONOBTUSE_PYTHON picks another
// interpreter) reads every .vtu and .msh back through
// test/support/meshio_summary.py: the same doubles, triangles, data arrays and
// physical groups. A missing gmsh or meshio fails these tests, never skips them.
#include "support/domain_table.h"
#include "support/random_domains.h"

#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/mesh/boundary_edges.h>
#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/io/read_fem_formats.h>
#include <nonobtuse/io/write_msh.h>
#include <nonobtuse/io/write_triangle.h>
#include <nonobtuse/io/write_vtu.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace nonobtuse;
using Edge = std::array<std::uint32_t, 2>;

namespace {

struct Sample {
  std::string name;
  Exact_mesh_2 mesh;
  std::vector<std::vector<Rational_point>> rings;
};

/// A few random domains (holes, islands, multi-polygons among them) and two shared domains.
const std::vector<Sample>& samples() {
  static const std::vector<Sample> s = [] {
    std::vector<Sample> out;
    for (std::uint64_t seed : {0, 1, 2, 3, 5, 8, 13, 21, 34, 55}) {
      const Raw_domain raw = test::random_domain(seed);
      const Polygonal_domain_2<> d(raw);
      const Quadtree_mesher_2 q(d);
      out.push_back({"random " + std::to_string(seed) + ": " + test::describe(raw), q.mesh(), q.rings()});
    }
    for (const char* f : {"gmsh_t1_rectangle.poly", "cgal_lettre_A_2.poly", "burkardt_double_hex.poly"}) {
      for (const auto& sd : test::shared_polygon_domains()) {
        if (std::string(sd.file) != f) continue;
        const Polygonal_domain_2<> d(read_domain_file(test::domain_path(sd.file)), test::options_for(sd));
        const Quadtree_mesher_2 q(d);
        out.push_back({f, q.mesh(), q.rings()});
      }
    }
    return out;
  }();
  return s;
}

/// A private temporary folder, removed at exit.
/// One small mesh, for the tests that need only one (cheap under ctest, which runs each case alone).
const Sample& small_sample() {
  static const Sample s = [] {
    const Raw_domain raw = test::random_domain(1);
    const Polygonal_domain_2<> d(raw);
    const Quadtree_mesher_2 q(d);
    return Sample{"random 1: " + test::describe(raw), q.mesh(), q.rings()};
  }();
  return s;
}

std::filesystem::path scratch_dir() {
  struct Dir {
    std::filesystem::path p;
    Dir() : p(std::filesystem::temp_directory_path() / ("nonobtuse_fem_" + std::to_string(::getpid()))) {
      std::filesystem::create_directories(p);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(p, ec);
    }
  };
  static const Dir d;
  return d.p;
}

/// Exact oracle (independent of boundary_edges.h): every input segment p->q is
/// covered by boundary edges lying on it, running from p to q in order, and no
/// boundary edge lies elsewhere. Fills `on_ring` (vertex lies on some ring).
bool boundary_matches_rings(const Exact_mesh_2& m, const std::vector<std::vector<Rational_point>>& rings,
                            const std::vector<Edge>& edges, std::vector<char>& on_ring, std::string& why) {
  const auto& V = m.vertices;
  on_ring.assign(V.size(), 0);
  std::vector<char> used(edges.size(), 0);
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (std::size_t i = 0; i < rings[r].size(); ++i) {
      const Rational_point& p = rings[r][i];
      const Rational_point& q = rings[r][(i + 1) % rings[r].size()];
      auto param = [&](const Rational_point& x) {  // position along p->q (x on the line)
        const Rational dx = q.x - p.x, dy = q.y - p.y;
        const Rational t = ((x.x - p.x) * dx + (x.y - p.y) * dy) / (dx * dx + dy * dy);
        return t;
      };
      auto on_seg = [&](const Rational_point& x) {
        if (internal::orientation(p, q, x) != 0) return false;
        const Rational t = param(x);
        return t >= 0 && t <= 1;
      };
      for (std::size_t v = 0; v < V.size(); ++v)
        if (on_seg(V[v])) on_ring[v] = 1;
      std::vector<std::pair<Rational, std::size_t>> chain;  // (start parameter, edge)
      for (std::size_t e = 0; e < edges.size(); ++e)
        if (on_seg(V[edges[e][0]]) && on_seg(V[edges[e][1]])) {
          const Rational t = param(V[edges[e][0]]);
          chain.push_back({t, e});
        }
      std::sort(chain.begin(), chain.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      Rational at(0);
      for (const auto& [t, e] : chain) {
        const Rational t1 = param(V[edges[e][1]]);
        if (t != at || t1 <= t) {
          why = "ring " + std::to_string(r) + " segment " + std::to_string(i) + ": boundary edge " +
                std::to_string(edges[e][0]) + "->" + std::to_string(edges[e][1]) + " is out of order or reversed";
          return false;
        }
        at = t1;
        used[e] = 1;
      }
      if (at != 1) {
        why = "ring " + std::to_string(r) + " segment " + std::to_string(i) + " is not covered up to its end";
        return false;
      }
    }
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (!used[e]) {
      why = "boundary edge " + std::to_string(edges[e][0]) + "->" + std::to_string(edges[e][1]) + " lies on no ring";
      return false;
    }
  return true;
}

std::set<Edge> as_set(const std::vector<Edge>& v) { return std::set<Edge>(v.begin(), v.end()); }

void require_same_points(const Exact_mesh_2& m, const Fem_mesh_2& f) {
  REQUIRE(f.points.size() == m.vertices.size());
  std::vector<std::array<double, 2>> storage;
  const auto& xy = internal::doubles_of(m, storage);  // what the writers output
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    INFO("vertex " << i << " " << to_decimal_string(m.vertices[i]));
    REQUIRE(f.points[i][0] == xy[i][0]);
    REQUIRE(f.points[i][1] == xy[i][1]);
  }
}

std::vector<int> as_ints(const std::vector<std::uint16_t>& v) { return std::vector<int>(v.begin(), v.end()); }
std::vector<int> as_ints(const std::vector<std::uint8_t>& v) { return std::vector<int>(v.begin(), v.end()); }

/// Runs a shell command, returns its exit status and fills `out` with stdout+stderr.
int run(const std::string& cmd, std::string& out) {
  out.clear();
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = ::pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

bool on_path(const std::string& exe) {
  std::string out;
  return run("command -v " + exe, out) == 0 && !out.empty();
}

/// The number in "Info    : <N> <what>" (first such line), or -1.
long gmsh_count(const std::string& log, const std::string& what) {
  std::smatch mm;
  if (std::regex_search(log, mm, std::regex("Info\\s*:\\s*([0-9]+) " + what + "\\b"))) return std::stol(mm[1]);
  return -1;
}

/// Structural check of a .vtu text written by write_vtu, independent of read_vtu:
/// tags balance, exactly one <Piece> with the given counts, the connectivity has
/// 3 * cells indices all < points, every type is 5, offsets are 3, 6, 9, ...
bool vtu_structure_ok(const std::string& s, std::size_t np, std::size_t nc, std::string& why) {
  std::vector<std::string> stack;
  std::size_t pieces = 0;
  for (std::size_t p = s.find('<'); p != std::string::npos; p = s.find('<', p + 1)) {
    if (s.compare(p, 4, "<!--") == 0) {
      p = s.find("-->", p);
      if (p == std::string::npos) return why = "unterminated comment", false;
      continue;
    }
    const std::size_t gt = s.find('>', p);
    if (gt == std::string::npos) return why = "unterminated tag", false;
    const std::string tag = s.substr(p + 1, gt - p - 1);
    if (tag.empty() || tag[0] == '?') continue;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return why = "mismatched </" + tag.substr(1) + ">", false;
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (name == "Piece") {
      ++pieces;
      const std::string want = "Piece NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfCells=\"" + std::to_string(nc) + "\"";
      if (tag != want) return why = "Piece tag is <" + tag + ">", false;
    }
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!stack.empty()) return why = "<" + stack.back() + "> not closed", false;
  if (pieces != 1) return why = std::to_string(pieces) + " Piece elements", false;
  auto body = [&](const std::string& name) {
    const std::size_t a = s.find("Name=\"" + name + "\"");
    const std::size_t b = s.find('>', a) + 1;
    std::istringstream is(s.substr(b, s.find("</DataArray>", b) - b));
    std::vector<long long> v;
    for (long long x; is >> x;) v.push_back(x);
    return v;
  };
  const auto conn = body("connectivity"), offs = body("offsets"), types = body("types");
  if (conn.size() != 3 * nc) return why = "connectivity has " + std::to_string(conn.size()) + " entries", false;
  for (long long x : conn)
    if (x < 0 || std::size_t(x) >= np) return why = "cell index " + std::to_string(x) + " >= " + std::to_string(np), false;
  if (offs.size() != nc || types.size() != nc) return why = "offsets/types have the wrong length", false;
  for (std::size_t k = 0; k < nc; ++k)
    if (offs[k] != 3 * (long long)(k + 1) || types[k] != 5) return why = "bad offset or type at cell " + std::to_string(k), false;
  return true;
}

/// Equal as doubles, the sign of a zero included.
bool same_double(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }

/// What meshio read from one file, as test/support/meshio_summary.py prints it
/// (see its docstring). Only integer arrays are accepted as data: a
/// floating-point case_id would be a change of type and fails the parse.
struct Meshio_file {
  std::vector<std::array<double, 3>> points;
  std::vector<std::pair<std::string, std::vector<std::vector<long long>>>> blocks;  ///< cell type, cells
  std::map<std::string, std::vector<std::vector<long long>>> cell_data;            ///< name -> values per block
  std::map<std::string, std::vector<long long>> point_data;
  std::map<std::pair<std::string, long long>, long long> tags;  ///< (cell type, physical tag) -> cells
  std::map<std::string, std::vector<long long>> field_data;
};

struct Meshio_summary {
  std::map<std::string, Meshio_file> files;    ///< file -> what meshio read
  std::map<std::string, std::string> errors;  ///< file -> message of the "error" line
};

bool parse_integer(const std::string& w, long long& x) {
  const char* end = w.data() + w.size();
  const auto r = std::from_chars(w.data(), end, x);
  return r.ec == std::errc() && r.ptr == end;
}

bool parse_double(const std::string& w, double& x) {
  char* end = nullptr;
  x = std::strtod(w.c_str(), &end);
  return !w.empty() && end == w.c_str() + w.size();
}

/// Strict parser of the summary: any line out of place, a count that does not
/// match, or a word that is not a number fails with the line in `why`.
bool parse_meshio_summary(const std::string& text, Meshio_summary& s, std::string& why) {
  std::istringstream is(text);
  std::string line, file;
  Meshio_file* f = nullptr;
  std::size_t points_left = 0, cells_left = 0, values_count = 0;
  std::vector<long long>* values = nullptr;  // the array a "v" line must fill next
  int ln = 0;
  auto fail = [&](const std::string& what) {
    why = "meshio_summary.py output line " + std::to_string(ln) + ", " + what + ": '" + line + "'";
    return false;
  };
  auto integers = [&](const std::vector<std::string>& w, std::size_t from, std::vector<long long>& out) {
    for (std::size_t i = from; i < w.size(); ++i) {
      long long x;
      if (!parse_integer(w[i], x)) return false;
      out.push_back(x);
    }
    return true;
  };
  while (std::getline(is, line)) {
    ++ln;
    std::istringstream ls(line);
    std::vector<std::string> w;
    for (std::string x; ls >> x;) w.push_back(x);
    if (w.empty()) return fail("empty line");
    const std::string& key = w[0];
    if (points_left > 0 && key != "p") return fail("a point line expected");
    if (cells_left > 0 && key != "c") return fail("a cell line expected");
    if (values && key != "v") return fail("a value line expected");
    if (key == "error") {
      const std::size_t colon = line.find(": ");
      if (f || w.size() < 2 || colon == std::string::npos) return fail("misplaced error line");
      s.errors[line.substr(6, colon - 6)] = line.substr(colon + 2);
    } else if (key == "BEGIN") {
      file = line.substr(6);
      if (f || w.size() != 2 || s.files.count(file)) return fail("misplaced BEGIN");
      f = &s.files[file];
    } else if (!f) {
      return fail("outside BEGIN/END");
    } else if (key == "END") {
      if (line.substr(4) != file) return fail("END of another file");
      f = nullptr;
    } else if (key == "points") {
      long long n;
      if (w.size() != 2 || !parse_integer(w[1], n) || n < 0 || !f->points.empty()) return fail("bad points line");
      points_left = std::size_t(n);
      f->points.reserve(points_left);
    } else if (key == "p") {
      std::array<double, 3> p;
      if (points_left == 0 || w.size() != 4) return fail("unexpected point");
      for (int i = 0; i < 3; ++i)
        if (!parse_double(w[std::size_t(i) + 1], p[std::size_t(i)])) return fail("not a double");
      f->points.push_back(p);
      --points_left;
    } else if (key == "block") {
      long long n;
      if (w.size() != 3 || !parse_integer(w[2], n) || n < 0) return fail("bad block line");
      f->blocks.push_back({w[1], {}});
      cells_left = std::size_t(n);
    } else if (key == "c") {
      std::vector<long long> c;
      if (cells_left == 0 || !integers(w, 1, c)) return fail("unexpected cell or non-integer index");
      f->blocks.back().second.push_back(c);
      --cells_left;
    } else if (key == "cell_data" || key == "point_data") {
      const bool cell = key == "cell_data";
      long long block = 0, n;
      if (w.size() != (cell ? 10u : 9u) || (cell && !parse_integer(w[2], block)) || !parse_integer(w[cell ? 3 : 2], n) ||
          n < 0)
        return fail("bad data line");
      if (cell) {
        auto& per_block = f->cell_data[w[1]];
        if (block != (long long)per_block.size()) return fail("cell data blocks out of order");
        per_block.emplace_back();
        values = &per_block.back();
      } else {
        if (f->point_data.count(w[1])) return fail("point data twice");
        values = &f->point_data[w[1]];
      }
      values_count = std::size_t(n);
    } else if (key == "v") {
      if (!values) return fail("unexpected values");
      if (w.size() - 1 != values_count || !integers(w, 1, *values)) return fail("wrong count or not integers");
      values = nullptr;
    } else if (key == "tags") {
      long long t, n;
      if (w.size() != 4 || !parse_integer(w[2], t) || !parse_integer(w[3], n)) return fail("bad tags line");
      f->tags[{w[1], t}] = n;
    } else if (key == "field_data") {
      std::vector<long long> v;
      if (w.size() < 2 || !integers(w, 2, v)) return fail("bad field_data line");
      f->field_data[w[1]] = v;
    } else {
      return fail("unknown line");
    }
  }
  if (f || points_left || cells_left || values) return fail("output ends inside a file");
  return true;
}

/// The python3 that imports meshio: $NONOBTUSE_PYTHON if set, else Debian's
/// /usr/bin/python3 (the one python3-meshio installs for), else python3 on PATH.
/// Empty if none does; `tried` lists the candidates.
std::string meshio_python(std::string& tried) {
  std::vector<std::string> candidates{"/usr/bin/python3", "python3"};
  if (const char* e = std::getenv("NONOBTUSE_PYTHON")) candidates = {e};
  tried.clear();
  for (const std::string& c : candidates) {
    tried += (tried.empty() ? "" : ", ") + c;
    std::string out;
    if (run("'" + c + "' -c 'import meshio' </dev/null", out) == 0) return c;
  }
  return {};
}

/// Runs meshio_summary.py on `files` and parses what it prints; returns its
/// exit status. FAILs (never skips) when no python3 can import meshio.
int run_meshio_summary(const std::vector<std::string>& files, Meshio_summary& s) {
  std::string tried;
  const std::string py = meshio_python(tried);
  if (py.empty())
    FAIL("no python3 imports meshio (tried " << tried
                                              << "): run scripts/setup, which installs the Debian package python3-meshio");
  const std::string script = std::string(NONOBTUSE_SOURCE_DIR) + "/test/support/meshio_summary.py";
  INFO(script);
  REQUIRE(std::filesystem::is_regular_file(script));
  std::string cmd = "'" + py + "' '" + script + "'";
  for (const std::string& f : files) cmd += " '" + f + "'";
  std::string out;
  const int rc = run(cmd + " </dev/null", out);
  std::string why;
  const bool parsed = parse_meshio_summary(out, s, why);
  INFO(why);
  REQUIRE(parsed);
  return rc;
}

/// Node tags of a .msh 4.1 ASCII text in the order the file lists them:
/// meshio stores the points in that order (node blocks one after the other)
/// and maps the element node tags to positions in it, so meshio's point k is
/// mesh vertex tags[k] - 1 (write_msh: tag = vertex index + 1). Empty if the
/// section is missing.
std::vector<long long> msh_node_tags_in_file_order(const std::string& text) {
  const std::size_t p = text.find("$Nodes\n");
  if (p == std::string::npos) return {};
  std::istringstream is(text.substr(p + 7));
  std::size_t blocks = 0, nodes = 0;
  long long lo, hi;
  is >> blocks >> nodes >> lo >> hi;
  std::vector<long long> tags;
  for (std::size_t b = 0; b < blocks && is; ++b) {
    int dim, entity, parametric;
    std::size_t count = 0;
    is >> dim >> entity >> parametric >> count;
    for (std::size_t i = 0; i < count; ++i) {
      long long t;
      is >> t;
      tags.push_back(t);
    }
    std::string coordinate;
    for (std::size_t i = 0; i < 3 * count; ++i) is >> coordinate;
  }
  return is ? tags : std::vector<long long>{};
}

}  // namespace

TEST_CASE("formats: the sample meshes exercise holes and rounding", "[formats]") {
  REQUIRE(samples().size() == 13);  // the three shared domains were found
  std::size_t with_holes = 0, non_double = 0;
  for (const Sample& s : samples()) {
    with_holes += s.rings.size() > 1;
    for (const auto& v : s.mesh.vertices) non_double += !internal::is_double(v.x) || !internal::is_double(v.y);
  }
  CHECK(with_holes >= 3);
  CHECK(non_double > 0);  // some coordinates really are rounded on export
}

TEST_CASE("formats: boundary_edges are the rings, directed with the domain on the left", "[formats]") {
  for (const Sample& s : samples()) {
    INFO(s.name);
    const std::vector<Edge> edges = boundary_edges(s.mesh);
    REQUIRE(!edges.empty());
    // Brute force: directed edges whose reverse is no triangle edge.
    std::set<Edge> directed;
    for (const auto& t : s.mesh.triangles)
      for (int i = 0; i < 3; ++i) directed.insert({t[std::size_t(i)], t[std::size_t((i + 1) % 3)]});
    std::set<Edge> brute;
    for (const Edge& e : directed)
      if (!directed.count({e[1], e[0]})) brute.insert(e);
    REQUIRE(edges.size() == brute.size());  // no edge reported twice
    REQUIRE(as_set(edges) == brute);
    std::vector<char> on_ring;
    std::string why;
    const bool ok = boundary_matches_rings(s.mesh, s.rings, edges, on_ring, why);
    INFO(why);
    REQUIRE(ok);
    // Loops: closed chains, one per ring (rings are pairwise disjoint).
    const auto loops = boundary_edge_loops(s.mesh);
    REQUIRE(loops.size() == s.rings.size());
    for (const auto& l : loops) {
      REQUIRE(l.size() >= 3);
      for (std::size_t i = 0; i < l.size(); ++i) REQUIRE(l[i][1] == l[(i + 1) % l.size()][0]);
    }
    const std::vector<std::uint8_t> flags = boundary_vertex_flags(s.mesh);
    for (std::size_t v = 0; v < flags.size(); ++v) REQUIRE(bool(flags[v]) == bool(on_ring[v]));
  }
}

TEST_CASE("formats: .vtu round-trips (points, triangles, case_id, quadtree_level, case names)", "[formats]") {
  for (const Sample& s : samples()) {
    INFO(s.name);
    const Exact_mesh_2& m = s.mesh;
    std::stringstream ss;
    write_vtu(ss, m);
    const std::string text = ss.str();
    std::string why;
    const bool structure = vtu_structure_ok(text, m.vertices.size(), m.triangles.size(), why);
    INFO(why);
    REQUIRE(structure);
    std::istringstream is(text);
    const Fem_mesh_2 f = read_vtu(is, "round-trip.vtu");
    require_same_points(m, f);
    REQUIRE(f.triangles == m.triangles);
    REQUIRE(f.case_id == as_ints(m.triangle_case));
    REQUIRE(f.level == as_ints(m.triangle_level));
    REQUIRE(f.case_names == m.case_names);
    if (m.vertex_origin.size() == m.vertices.size()) {
      REQUIRE(f.vertex_origin.size() == m.vertices.size());
      for (std::size_t i = 0; i < m.vertices.size(); ++i) REQUIRE(f.vertex_origin[i] == int(m.vertex_origin[i].kind));
    }
    // The boundary recomputed from the connectivity read back.
    Exact_mesh_2 back;
    back.vertices.resize(f.points.size());
    back.triangles = f.triangles;
    REQUIRE(boundary_edges(back) == boundary_edges(m));
  }
}

TEST_CASE("formats: .vtu passes xmllint when it is installed", "[formats]") {
  if (!on_path("xmllint")) {
    WARN("xmllint not on PATH: XML well-formedness checked by the built-in structural check only");
    return;
  }
  const Sample& s = small_sample();
  const std::string path = (scratch_dir() / "xmllint.vtu").string();
  REQUIRE(write_vtu_file(path, s.mesh));
  std::string log;
  const int rc = run("xmllint --noout '" + path + "'", log);
  INFO(log);
  REQUIRE(rc == 0);
  REQUIRE(log.empty());
}

TEST_CASE("formats: .msh 4.1 round-trips and the boundary lines are the mesh boundary", "[formats]") {
  for (const Sample& s : samples()) {
    INFO(s.name);
    const Exact_mesh_2& m = s.mesh;
    std::stringstream ss;
    write_msh(ss, m);
    const Fem_mesh_2 f = read_msh(ss, "round-trip.msh");
    require_same_points(m, f);
    REQUIRE(f.triangles == m.triangles);
    const std::vector<Edge> b = boundary_edges(m);
    REQUIRE(f.segments.size() == b.size());
    REQUIRE(as_set(f.segments) == as_set(b));
    REQUIRE(f.segment_physical == std::vector<int>(b.size(), 1));
    REQUIRE(f.triangle_physical == std::vector<int>(m.triangles.size(), 2));
    REQUIRE(f.physical_names.size() == 2);
    REQUIRE(f.physical_names.at(1 * 1000000 + 1) == "boundary");
    REQUIRE(f.physical_names.at(2 * 1000000 + 2) == "domain");
  }
}

TEST_CASE("formats: gmsh -check loads every .msh", "[formats][gmsh]") {
  if (!on_path("gmsh")) FAIL("gmsh is not on PATH: install the Debian package gmsh (scripts/setup does)");
  for (std::size_t k = 0; k < samples().size(); ++k) {
    const Sample& s = samples()[k];
    INFO(s.name);
    const std::string path = (scratch_dir() / ("mesh" + std::to_string(k) + ".msh")).string();
    REQUIRE(write_msh_file(path, s.mesh));
    std::string log;
    const int rc = run("gmsh -check '" + path + "' </dev/null", log);
    INFO(log);
    REQUIRE(rc == 0);
    REQUIRE(log.find("Error") == std::string::npos);
    REQUIRE(log.find("Warning") == std::string::npos);
    REQUIRE(log.find("Done reading") != std::string::npos);
    const long nb = long(boundary_edges(s.mesh).size()), nt = long(s.mesh.triangles.size());
    // gmsh prints the counts it read; when it does they must be ours.
    const long nodes = gmsh_count(log, "nodes"), elements = gmsh_count(log, "elements");
    if (nodes >= 0) CHECK(nodes == long(s.mesh.vertices.size()));
    if (elements >= 0) CHECK(elements == nb + nt);
    std::smatch mm;
    if (std::regex_search(log, mm, std::regex("mesh coherence \\(([0-9]+) elements\\)"))) CHECK(std::stol(mm[1]) == nb + nt);
  }
}

TEST_CASE("formats: gmsh -check rejects a broken .msh (the check can fail)", "[formats][gmsh]") {
  if (!on_path("gmsh")) FAIL("gmsh is not on PATH: install the Debian package gmsh (scripts/setup does)");
  const Sample& s = small_sample();
  std::stringstream ss;
  write_msh(ss, s.mesh);
  std::string text = ss.str();
  // Make the last triangle name a node that does not exist.
  const std::size_t end = text.rfind("\n$EndElements");
  const std::size_t sp = text.rfind(' ', end);
  text = text.substr(0, sp + 1) + std::to_string(s.mesh.vertices.size() + 7) + text.substr(end);
  const std::string path = (scratch_dir() / "broken.msh").string();
  {
    std::ofstream os(path);
    os << text;
  }
  std::string log;
  const int rc = run("gmsh -check '" + path + "' </dev/null", log);
  INFO(log);
  CHECK((rc != 0 || log.find("Error") != std::string::npos));
  std::istringstream is(text);
  CHECK_THROWS_AS(read_msh(is, "broken.msh"), Parse_error);
  std::filesystem::remove(path);
}

TEST_CASE("formats: meshio reads every .vtu back (points, triangles, case_id, quadtree_level, vertex_origin)",
          "[formats][meshio]") {
  std::vector<std::string> paths;
  for (std::size_t k = 0; k < samples().size(); ++k) {
    paths.push_back((scratch_dir() / ("meshio" + std::to_string(k) + ".vtu")).string());
    REQUIRE(write_vtu_file(paths.back(), samples()[k].mesh));
  }
  Meshio_summary s;
  const int rc = run_meshio_summary(paths, s);
  REQUIRE(s.errors.empty());
  REQUIRE(rc == 0);
  for (std::size_t k = 0; k < samples().size(); ++k) {
    const Exact_mesh_2& m = samples()[k].mesh;
    INFO(samples()[k].name << " (" << paths[k] << ")");
    REQUIRE(s.files.count(paths[k]) == 1);
    const Meshio_file& f = s.files.at(paths[k]);
    std::vector<std::array<double, 2>> storage;
    const auto& xy = internal::doubles_of(m, storage);
    REQUIRE(f.points.size() == m.vertices.size());
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      INFO("point " << i);
      REQUIRE(same_double(f.points[i][0], xy[i][0]));
      REQUIRE(same_double(f.points[i][1], xy[i][1]));
      REQUIRE(same_double(f.points[i][2], 0.0));
    }
    REQUIRE(f.blocks.size() == 1);
    REQUIRE(f.blocks[0].first == "triangle");
    const auto& cells = f.blocks[0].second;
    REQUIRE(cells.size() == m.triangles.size());
    for (std::size_t t = 0; t < cells.size(); ++t) {
      INFO("triangle " << t);
      REQUIRE(cells[t] == std::vector<long long>(m.triangles[t].begin(), m.triangles[t].end()));
    }
    REQUIRE(f.cell_data.size() == 2);
    REQUIRE(f.cell_data.count("case_id") == 1);
    REQUIRE(f.cell_data.count("quadtree_level") == 1);
    REQUIRE(f.cell_data.at("case_id") ==
            std::vector<std::vector<long long>>{std::vector<long long>(m.triangle_case.begin(), m.triangle_case.end())});
    REQUIRE(f.cell_data.at("quadtree_level") ==
            std::vector<std::vector<long long>>{std::vector<long long>(m.triangle_level.begin(), m.triangle_level.end())});
    if (m.vertex_origin.size() == m.vertices.size()) {
      std::vector<long long> origin;
      for (const auto& o : m.vertex_origin) origin.push_back(int(o.kind));
      REQUIRE(f.point_data.size() == 1);
      REQUIRE(f.point_data.count("vertex_origin") == 1);
      REQUIRE(f.point_data.at("vertex_origin") == origin);
    } else {
      REQUIRE(f.point_data.empty());
    }
    REQUIRE(f.tags.empty());
    REQUIRE(f.field_data.empty());
  }
}

TEST_CASE("formats: meshio reads every .msh back (nodes by tag, triangles, boundary lines, physical groups)",
          "[formats][meshio]") {
  std::vector<std::string> paths;
  std::vector<std::vector<long long>> node_tags;
  for (std::size_t k = 0; k < samples().size(); ++k) {
    paths.push_back((scratch_dir() / ("meshio" + std::to_string(k) + ".msh")).string());
    std::stringstream ss;
    write_msh(ss, samples()[k].mesh);
    std::ofstream os(paths.back());
    os << ss.str();
    os.close();
    REQUIRE(bool(os));
    node_tags.push_back(msh_node_tags_in_file_order(ss.str()));
  }
  Meshio_summary s;
  const int rc = run_meshio_summary(paths, s);
  REQUIRE(s.errors.empty());
  REQUIRE(rc == 0);
  for (std::size_t k = 0; k < samples().size(); ++k) {
    const Exact_mesh_2& m = samples()[k].mesh;
    const std::size_t nv = m.vertices.size();
    INFO(samples()[k].name << " (" << paths[k] << ")");
    REQUIRE(s.files.count(paths[k]) == 1);
    const Meshio_file& f = s.files.at(paths[k]);
    // meshio's point j is the node listed j-th in the file: vertex tags[j] - 1.
    const std::vector<long long>& tags = node_tags[k];
    REQUIRE(tags.size() == nv);
    std::vector<std::uint32_t> vertex(nv);
    std::vector<char> seen(nv, 0);
    for (std::size_t j = 0; j < nv; ++j) {
      REQUIRE(tags[j] >= 1);
      REQUIRE(tags[j] <= (long long)nv);
      vertex[j] = std::uint32_t(tags[j] - 1);
      REQUIRE(!seen[vertex[j]]);  // a permutation of 1..n
      seen[vertex[j]] = 1;
    }
    std::vector<std::array<double, 2>> storage;
    const auto& xy = internal::doubles_of(m, storage);
    REQUIRE(f.points.size() == nv);
    for (std::size_t j = 0; j < nv; ++j) {
      INFO("point " << j << " = vertex " << vertex[j]);
      REQUIRE(same_double(f.points[j][0], xy[vertex[j]][0]));
      REQUIRE(same_double(f.points[j][1], xy[vertex[j]][1]));
      REQUIRE(same_double(f.points[j][2], 0.0));
    }
    auto to_vertices = [&](const std::vector<long long>& c) {
      std::vector<long long> v;
      for (long long j : c) {
        REQUIRE(j >= 0);
        REQUIRE(j < (long long)nv);
        v.push_back(vertex[std::size_t(j)]);
      }
      return v;
    };
    // Blocks: one line block per boundary loop, then the triangles.
    const auto loops = boundary_edge_loops(m);
    REQUIRE(f.blocks.size() == loops.size() + 1);
    std::vector<Edge> lines;
    for (std::size_t b = 0; b + 1 < f.blocks.size(); ++b) {
      REQUIRE(f.blocks[b].first == "line");
      REQUIRE(f.blocks[b].second.size() == loops[b].size());
      for (const auto& c : f.blocks[b].second) {
        const std::vector<long long> v = to_vertices(c);
        REQUIRE(v.size() == 2);
        lines.push_back({std::uint32_t(v[0]), std::uint32_t(v[1])});
      }
    }
    REQUIRE(lines == boundary_edges(m));  // same edges, directions and order
    REQUIRE(f.blocks.back().first == "triangle");
    const auto& cells = f.blocks.back().second;
    REQUIRE(cells.size() == m.triangles.size());
    for (std::size_t t = 0; t < cells.size(); ++t) {
      INFO("triangle " << t);
      REQUIRE(to_vertices(cells[t]) == std::vector<long long>(m.triangles[t].begin(), m.triangles[t].end()));
    }
    // Physical groups: lines 1 "boundary", triangles 2 "domain"; curve c + 1 per loop, surface 1.
    const std::size_t nb = lines.size(), nt = m.triangles.size();
    REQUIRE(f.cell_data.size() == 2);
    REQUIRE(f.cell_data.count("gmsh:physical") == 1);
    REQUIRE(f.cell_data.count("gmsh:geometrical") == 1);
    const auto& physical = f.cell_data.at("gmsh:physical");
    const auto& geometrical = f.cell_data.at("gmsh:geometrical");
    REQUIRE(physical.size() == f.blocks.size());
    REQUIRE(geometrical.size() == f.blocks.size());
    for (std::size_t b = 0; b < f.blocks.size(); ++b) {
      const bool tri = b + 1 == f.blocks.size();
      const std::size_t n = f.blocks[b].second.size();
      REQUIRE(physical[b] == std::vector<long long>(n, tri ? 2 : 1));
      REQUIRE(geometrical[b] == std::vector<long long>(n, tri ? 1 : (long long)b + 1));
    }
    using Key = std::pair<std::string, long long>;
    REQUIRE(f.tags == std::map<Key, long long>{{{"line", 1}, (long long)nb}, {{"triangle", 2}, (long long)nt}});
    REQUIRE(f.field_data ==
            std::map<std::string, std::vector<long long>>{{"boundary", {1, 1}}, {"domain", {2, 2}}});  // tag, dim
    REQUIRE(f.point_data.empty());  // (gmsh:dim_tags is left out by the script)
  }
}

TEST_CASE("formats: meshio_summary.py reports broken .vtu and .msh files (the meshio checks can fail)",
          "[formats][meshio]") {
  const Exact_mesh_2& m = small_sample().mesh;
  const std::string n = std::to_string(m.vertices.size());
  std::stringstream vtu, msh;
  write_vtu(vtu, m);
  write_msh(msh, m);
  const std::string v = vtu.str(), g = msh.str();
  std::map<std::string, std::string> broken;  // file -> text
  broken["truncated.vtu"] = v.substr(0, v.size() / 2);
  {  // the first connectivity index names the point past the end (meshio itself does not check this)
    const std::size_t b = v.find('\n', v.find("Name=\"connectivity\"")) + 1;
    broken["index.vtu"] = v.substr(0, b) + n + v.substr(v.find(' ', b));
  }
  broken["truncated.msh"] = g.substr(0, g.size() / 2);
  {  // the last triangle names a node tag that does not exist
    const std::size_t end = g.rfind("\n$EndElements");
    broken["node.msh"] = g.substr(0, g.rfind(' ', end) + 1) + std::to_string(m.vertices.size() + 7) + g.substr(end);
  }
  std::vector<std::string> paths;
  for (const auto& [name, text] : broken) {
    paths.push_back((scratch_dir() / ("broken_" + name)).string());
    std::ofstream os(paths.back());
    os << text;
    os.close();
    REQUIRE(bool(os));
  }
  const std::string good = (scratch_dir() / "good.vtu").string();
  REQUIRE(write_vtu_file(good, m));
  paths.push_back(good);  // read after the broken ones: an error does not stop the script
  Meshio_summary s;
  const int rc = run_meshio_summary(paths, s);
  REQUIRE(rc == 1);
  REQUIRE(s.errors.size() == broken.size());
  for (std::size_t i = 0; i + 1 < paths.size(); ++i) {
    INFO(paths[i]);
    REQUIRE(s.errors.count(paths[i]) == 1);
  }
  REQUIRE(s.files.size() == 1);
  REQUIRE(s.files.count(good) == 1);
  REQUIRE(s.files.at(good).points.size() == m.vertices.size());
  for (const std::string& p : paths) std::filesystem::remove(p);
}

TEST_CASE("formats: Triangle .node/.ele round-trip, 1-based, boundary markers on nodes", "[formats]") {
  for (const Sample& s : samples()) {
    INFO(s.name);
    const Exact_mesh_2& m = s.mesh;
    std::stringstream node, ele;
    write_triangle_node(node, m);
    write_triangle_ele(ele, m);
    {
      // 1-based as Triangle writes it: the first vertex and triangle are number 1.
      std::string l;
      std::istringstream n(node.str()), e(ele.str());
      std::getline(n, l);
      std::getline(n, l);
      REQUIRE(l.rfind("1 ", 0) == 0);
      std::getline(e, l);
      std::getline(e, l);
      REQUIRE(l.rfind("1 ", 0) == 0);
    }
    const Fem_mesh_2 f = read_triangle(node, ele, "round-trip");
    require_same_points(m, f);
    REQUIRE(f.triangles == m.triangles);
    REQUIRE(f.case_id == as_ints(m.triangle_case));
    REQUIRE(f.level == as_ints(m.triangle_level));
    std::vector<char> on_ring;
    std::string why;
    REQUIRE(boundary_matches_rings(m, s.rings, boundary_edges(m), on_ring, why));
    REQUIRE(f.boundary_marker.size() == m.vertices.size());
    std::size_t marked = 0;
    for (std::size_t v = 0; v < m.vertices.size(); ++v) {
      REQUIRE(f.boundary_marker[v] == int(on_ring[v]));
      marked += on_ring[v] != 0;
    }
    REQUIRE(marked == boundary_edges(m).size());  // closed loops: as many boundary vertices as edges
  }
}

TEST_CASE("formats: file writers and readers agree on disk", "[formats]") {
  const Sample& s = small_sample();
  const std::string base = (scratch_dir() / "disk").string();
  REQUIRE(write_vtu_file(base + ".vtu", s.mesh));
  REQUIRE(write_msh_file(base + ".msh", s.mesh));
  REQUIRE(write_triangle_files(base, s.mesh));
  REQUIRE(read_vtu_file(base + ".vtu").triangles == s.mesh.triangles);
  REQUIRE(read_msh_file(base + ".msh").triangles == s.mesh.triangles);
  REQUIRE(read_triangle_files(base).triangles == s.mesh.triangles);
  for (const char* ext : {".vtu", ".msh", ".node", ".ele"}) std::filesystem::remove(base + ext);
  CHECK_THROWS_AS(read_vtu_file(base + ".vtu"), Parse_error);
}

TEST_CASE("formats: the readers reject broken files, naming the line", "[formats]") {
  const Exact_mesh_2& m = small_sample().mesh;
  const std::string n = std::to_string(m.vertices.size());
  SECTION("vtu: cell index out of range") {
    std::stringstream ss;
    write_vtu(ss, m);
    std::string t = ss.str();
    const std::size_t p = t.find("Name=\"connectivity\"");
    const std::size_t b = t.find('\n', p) + 1;
    t = t.substr(0, b) + n + t.substr(t.find(' ', b));
    std::istringstream is(t);
    CHECK_THROWS_WITH(read_vtu(is, "bad.vtu"), Catch::Contains("names point " + n));
    std::string why;
    CHECK_FALSE(vtu_structure_ok(t, m.vertices.size(), m.triangles.size(), why));
  }
  SECTION("vtu: a non-triangle cell") {
    std::stringstream ss;
    write_vtu(ss, m);
    std::string t = ss.str();
    const std::size_t p = t.find("Name=\"types\"");
    const std::size_t b = t.find('\n', p) + 1;
    t[b] = '9';
    std::istringstream is(t);
    CHECK_THROWS_WITH(read_vtu(is, "bad.vtu"), Catch::Contains("VTK_TRIANGLE"));
  }
  SECTION("msh: a missing node") {
    std::stringstream ss;
    write_msh(ss, m);
    std::string t = ss.str();
    const std::size_t p = t.find("$Nodes\n") + 7;
    t.replace(p, t.find(' ', p) - p, "1");  // one block announced: the others become garbage
    std::istringstream is(t);
    CHECK_THROWS_AS(read_msh(is, "bad.msh"), Parse_error);
  }
  SECTION("msh: wrong version") {
    std::stringstream ss;
    write_msh(ss, m);
    std::string t = ss.str();
    t.replace(t.find("4.1 0 8"), 7, "2.2 0 8");
    std::istringstream is(t);
    CHECK_THROWS_WITH(read_msh(is, "bad.msh"), Catch::Contains("bad.msh:2:") && Catch::Contains("4.1"));
  }
  SECTION("triangle: misnumbered vertex") {
    std::stringstream node, ele;
    write_triangle_node(node, m);
    write_triangle_ele(ele, m);
    std::string t = node.str();
    const std::size_t b = t.find('\n') + 1;
    t.replace(t.find('\n', b) + 1, 1, "7");
    std::istringstream ni(t), ei(ele.str());
    CHECK_THROWS_WITH(read_triangle(ni, ei, "bad"), Catch::Contains("bad.node:3:"));
  }
}
