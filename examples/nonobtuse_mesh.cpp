// nonobtuse-mesh: read a polygonal domain (.poly or WKT), build the balanced
// quadtree of Verbrugge, Panangaden and Pucella, triangulate every leaf with
// no angle above 90 degrees, check the mesh exactly, print statistics and
// write the outputs chosen by the extensions of -o.
#include "command_line.h"

#include <nonobtuse/Errors.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/io/exact_number.h>
#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/io/write_msh.h>
#include <nonobtuse/io/write_off.h>
#include <nonobtuse/io/write_triangle.h>
#include <nonobtuse/io/write_vtu.h>
#include <nonobtuse/io/write_svg_mesh.h>
#include <nonobtuse/io/write_poly.h>
#include <nonobtuse/io/write_svg_quadtree.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

namespace {

const char* usage =
    "usage: nonobtuse-mesh DOMAIN [options]\n"
    "  DOMAIN                 Triangle .poly or WKT (.wkt) polygon(s) with holes; numbers read exactly\n"
    "  --precision B          snap every vertex to the 2^-B grid of the root square\n"
    "                         (needed for non-dyadic input such as decimal 0.1)\n"
    "  --max-depth D          quadtree depth limit (default 48, at most 61)\n"
    "  --max-size H           on top of the base level, split every in-domain quad until its side is\n"
    "                         at most H (domain units; exact decimal or p/q)\n"
    "  --max-leaves N         refuse a domain whose quadtree would have more than N leaves: before\n"
    "                         building (from an estimate) or when the build reaches N\n"
    "  --memory-budget MB     the same limit from memory: MB / 320 bytes a leaf (default: half of\n"
    "                         physical memory; --max-leaves wins when both are given)\n"
    "  -o FILE                write the mesh; the extension chooses the format: .eoff (exact OFF,\n"
    "                         p/q coordinates), .off (doubles), .vtu (ParaView, case and level per\n"
    "                         cell), .msh (gmsh 4.1, boundary as physical group 1), .node (Triangle\n"
    "                         .node + .ele), .svg (picture); may be repeated\n"
    "  --no-verify            skip the exact per-leaf and whole-mesh checks (on by default)\n"
    "  --threads N            threads for the leaves (default 0: all cores; same mesh for any N)\n"
    "  --quadtree-only        build the quadtree (statistics, --svg), do not triangulate\n"
    "  --svg FILE.svg         picture of the domain over the quadtree (none unless asked for)\n"
    "  --stats FILE.json      statistics as JSON\n"
    "  --write-domain F.poly  the domain actually used (after snapping), exact, with its root square\n"
    "  --quiet                no statistics on stdout\n"
    "  --help                 this text\n";

/// Two-edge leaves (section 5.5, any number of side points): the most side
/// points one has (points deeper neighbours put on its sides) and the
/// triangles of that leaf, and the most triangles of any (for --stats).
struct Two_edge_summary {
  std::size_t max_points = 0, triangles_at_max = 0, max_triangles = 0;
};

Two_edge_summary two_edge_summary(const nonobtuse::Quadtree_2& qt) {
  using namespace nonobtuse;
  Two_edge_summary r;
  for (const std::int32_t n : qt.leaves()) {
    const Quad_node& q = qt.node(n);
    if (!q.in_domain() || q.kind != Boundary_kind::two_edge_case) continue;
    std::size_t points = 0;
    for (int side = 0; side < 4; ++side) points += qt.side_points(n, side).size();
    const std::size_t t = internal::cases::triangulate_leaf(qt, n, false).triangles.size();
    if (points > r.max_points || (points == r.max_points && t > r.triangles_at_max))
      r.max_points = points, r.triangles_at_max = t;
    r.max_triangles = std::max(r.max_triangles, t);
  }
  return r;
}

std::size_t parse_count(const std::string& flag, const char* v) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long x = std::strtoull(v, &end, 10);
  if (end == v || *end != '\0' || v[0] == '-' || errno == ERANGE || x == 0)
    throw nonobtuse::Error(flag + " expects a positive integer, got '" + v + "'");
  return std::size_t(x);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace nonobtuse;
  // Nothing is written unless an option names it: no default picture in the working folder.
  std::string input, svg, stats_file, domain_out;
  Domain_options opt;
  Mesher_options mopt;
  std::vector<std::string> outputs;
  bool quiet = false, quadtree_only = false;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() { return nonobtuse_cli::option_value(argc, argv, i); };
      if (a == "--help" || a == "-h") {
        std::cout << usage;
        return 0;
      } else if (a == "--precision") opt.precision = nonobtuse_cli::parse_int(a, value());
      else if (a == "--max-depth") opt.max_depth = nonobtuse_cli::parse_int(a, value());
      else if (a == "--max-size") {
        const char* v = value();
        if (!try_parse_exact_number(v, mopt.max_size) || mopt.max_size <= 0)
          throw Error(std::string("--max-size expects a positive number, got '") + v + "'");
      } else if (a == "--max-leaves") mopt.limits.max_leaves = parse_count(a, value());
      else if (a == "--memory-budget") mopt.limits.memory_budget_mb = parse_count(a, value());
      else if (a == "--svg") svg = value();
      else if (a == "-o") outputs.push_back(value());
      else if (a == "--no-verify") mopt.verify = false;
      else if (a == "--threads") mopt.threads = nonobtuse_cli::parse_int(a, value());
      else if (a == "--verify") mopt.verify = true;
      else if (a == "--quadtree-only") quadtree_only = true;
      else if (a == "--stats") stats_file = value();
      else if (a == "--write-domain") domain_out = value();
      else if (a == "--quiet") quiet = true;
      else if (!a.empty() && a[0] == '-') throw Error("unknown option " + a + "\n" + usage);
      else if (input.empty()) input = a;
      else throw Error("more than one DOMAIN given: " + input + " and " + a);
    }
    if (input.empty()) throw Error(std::string("no DOMAIN given\n") + usage);
    // Refuse bad output requests before any work, so a failed run leaves no partial set of files.
    for (const std::string& out : outputs) {
      if (quadtree_only) throw Error("-o needs a mesh: drop --quadtree-only");
      const auto dot = out.rfind('.');
      const std::string ext = dot == std::string::npos ? "" : out.substr(dot);
      if (ext != ".eoff" && ext != ".off" && ext != ".svg" && ext != ".vtu" && ext != ".msh" && ext != ".node")
        throw Error("unknown output format '" + ext + "' for " + out +
                    " (use .eoff, .off, .vtu, .msh, .node or .svg)");
    }
    if (!quiet) mopt.progress = &std::cerr;  // long runs say what they do (stages of a second or more)

    const auto t0 = std::chrono::steady_clock::now();
    const Raw_domain raw = read_domain_file(input);
    const auto t1 = std::chrono::steady_clock::now();
    const Polygonal_domain_2<> domain(raw, opt);
    const auto t2 = std::chrono::steady_clock::now();
    std::unique_ptr<Quadtree_2> own_qt;
    std::unique_ptr<Quadtree_mesher_2<>> mesher;
    // Only the leaves' picture reads the mesher's tree after meshing; the
    // two-edge summary is read before the tree is freed, so the check and
    // the statistics peak without it.
    Two_edge_summary two_edge;
    mopt.keep_quadtree = !svg.empty();
    if (!stats_file.empty()) mopt.quadtree_done = [&](const Quadtree_2& t) { two_edge = two_edge_summary(t); };
    if (quadtree_only) own_qt = std::make_unique<Quadtree_2>(domain, mopt.limits);
    else mesher = std::make_unique<Quadtree_mesher_2<>>(domain, mopt);
    const auto t3 = std::chrono::steady_clock::now();
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };

    const Grid_frame& f = domain.frame();
    const Quadtree_statistics& s = quadtree_only ? own_qt->statistics() : mesher->quadtree_statistics();
    const Snap_report& snap = domain.snap_report();
    if (!quiet) {
      std::cout << "domain        " << input << ": " << domain.polygons().size() << " polygon(s), "
                << domain.grid().rings.size() << " ring(s), " << domain.number_of_vertices() << " vertices\n";
      std::cout << "root square   corner (" << f.x0() << ", " << f.y0() << "), side 2^" << f.side_exponent() << "\n";
      if (snap.snapped)
        std::cout << "snapped       to 2^-" << snap.precision << " of the root side: " << snap.moved_vertices
                  << " vertices moved, largest displacement " << to_decimal_string(snap.max_displacement) << " ("
                  << snap.worst_vertex << ")\n";
      std::cout << "vertex depth  " << domain.grid().vertex_depth << "\n";
      const Quadtree_size_estimate& est = mesher ? mesher->size_estimate() : own_qt->size_estimate();
      std::cout << "quadtree      " << s.leaves << " leaves, max depth " << s.max_depth
                << " (estimated before building: " << internal::leaves_in_words(est.total()) << "; limit "
                << mopt.limits.leaf_limit() << ")\n";
      std::cout << "  interior " << s.interior << ", exterior " << s.exterior << ", boundary " << s.boundary
                << " (one-edge " << s.one_edge << ", separate-edges " << s.separate_edges << ", two-edge "
                << s.two_edge << ")\n";
      std::cout << "  splits: vertex " << s.vertex_splits << ", edge " << s.edge_splits << ", balance "
                << s.balance_splits << "\n";
      std::cout << "  leaves per level:";
      for (std::size_t l = 0; l < s.leaves_per_level.size(); ++l)
        if (s.leaves_per_level[l]) std::cout << ' ' << l << ':' << s.leaves_per_level[l];
      std::cout << "\n";
      if (mesher) {
        const Mesh_statistics& m = mesher->statistics();
        std::cout << "mesh          " << m.vertices << " vertices, " << m.triangles << " triangles (" << m.right_triangles
                  << " right), angles " << m.min_angle << " .. " << m.max_angle << " degrees"
                  << (mopt.verify ? ", checked exactly: no angle above 90" : ", NOT verified") << "\n";
        std::cout << "  fallbacks " << m.fallbacks << ", non-double vertices " << m.non_double_vertices
                  << ", obtuse after rounding to doubles " << m.obtuse_after_rounding << " (nearest rounding: "
                  << m.obtuse_after_nearest_rounding << ")\n";
        std::cout << "  leaves per case:";
        for (const auto& [name, count] : m.cases) std::cout << ' ' << name << ':' << count;
        std::cout << "\n";
      }
      std::cout << "time          read " << ms(t0, t1) << " ms, validate " << ms(t1, t2) << " ms, "
                << (mesher ? "quadtree + mesh " : "quadtree ") << ms(t2, t3) << " ms (quadtree conditions "
                << s.build_ms << ", balance " << s.balance_ms;
      if (mesher)
        std::cout << "; triangulate " << mesher->statistics().triangulate_ms << ", assemble "
                  << mesher->statistics().assemble_ms << ", verify " << mesher->statistics().verify_ms;
      std::cout << ")\n";
    }
    for (const std::string& out : outputs) {
      if (!mesher) throw Error("-o needs a mesh: drop --quadtree-only");
      const auto dot = out.rfind('.');
      const std::string ext = dot == std::string::npos ? "" : out.substr(dot);
      if (ext == ".node") {
        write_triangle_files(out.substr(0, dot), mesher->mesh());
        if (!quiet) std::cout << "wrote         " << out << " and " << out.substr(0, dot) << ".ele\n";
        continue;
      }
      if (ext != ".eoff" && ext != ".off" && ext != ".svg" && ext != ".vtu" && ext != ".msh")
        throw Error("unknown output format '" + ext + "' for " + out + " (use .eoff, .off, .vtu, .msh, .node or .svg)");
      std::ofstream os(out);
      if (!os) throw Error("cannot write " + out);
      if (ext == ".eoff") write_eoff(os, mesher->mesh());
      else if (ext == ".off") write_off(os, mesher->mesh());
      else if (ext == ".vtu") write_vtu(os, mesher->mesh());
      else if (ext == ".msh") write_msh(os, mesher->mesh());
      else write_svg(os, mesher->mesh(), mesher->rings());
      if (!quiet) std::cout << "wrote         " << out << "\n";
    }
    if (!svg.empty()) {
      std::ofstream os(svg);
      if (!os) throw Error("cannot write " + svg);
      write_svg(os, quadtree_only ? *own_qt : mesher->quadtree());
      if (!quiet) std::cout << "wrote         " << svg << "\n";
    }
    if (!domain_out.empty()) {
      std::ofstream os(domain_out);
      if (!os) throw Error("cannot write " + domain_out);
      std::vector<std::string> comments = {
          "domain used by nonobtuse-mesh for " + input,
          "root square: corner (" + to_string(f.x0()) + ", " + to_string(f.y0()) + "), side 2^" +
              std::to_string(f.side_exponent()),
          "rings oriented: outer counter-clockwise, holes clockwise"};
      if (snap.snapped) comments.push_back("snapped to 2^-" + std::to_string(snap.precision) + " of the root side");
      write_poly(os, domain.rational_rings(), raw.hole_points, comments);
      if (!quiet) std::cout << "wrote         " << domain_out << "\n";
    }
    if (!stats_file.empty()) {
      std::ofstream os(stats_file);
      if (!os) throw Error("cannot write " + stats_file);
      os << "{\n  \"domain\": \"" << input << "\",\n  \"domain_vertices\": " << domain.number_of_vertices()
         << ",\n  \"rings\": " << domain.grid().rings.size() << ",\n  \"root_corner\": [\"" << f.x0() << "\", \""
         << f.y0() << "\"],\n  \"root_side_exponent\": " << f.side_exponent()
         << ",\n  \"precision\": " << (snap.snapped ? std::to_string(snap.precision) : std::string("null"))
         << ",\n  \"max_displacement\": \"" << snap.max_displacement << "\",\n  \"leaves\": " << s.leaves
         << ",\n  \"estimated_leaves\": "
         << std::llround((mesher ? mesher->size_estimate() : own_qt->size_estimate()).total())
         << ",\n  \"leaf_limit\": " << mopt.limits.leaf_limit() << ",\n  \"max_depth\": " << s.max_depth
         << ",\n  \"interior\": " << s.interior << ",\n  \"exterior\": " << s.exterior
         << ",\n  \"boundary\": " << s.boundary << ",\n  \"one_edge\": " << s.one_edge
         << ",\n  \"separate_edges\": " << s.separate_edges << ",\n  \"two_edge\": " << s.two_edge << ",\n";
      if (mesher) {
        const Mesh_statistics& m = mesher->statistics();
        os << "  \"vertices\": " << m.vertices << ",\n  \"triangles\": " << m.triangles
           << ",\n  \"right_triangles\": " << m.right_triangles << ",\n  \"min_angle\": " << m.min_angle
           << ",\n  \"max_angle\": " << m.max_angle << ",\n  \"fallbacks\": " << m.fallbacks
           << ",\n  \"non_double_vertices\": " << m.non_double_vertices
           << ",\n  \"obtuse_after_rounding\": " << m.obtuse_after_rounding
           << ",\n  \"obtuse_after_nearest_rounding\": " << m.obtuse_after_nearest_rounding << ",\n  \"verified\": "
           << (mopt.verify ? "true" : "false") << ",\n  \"cases\": {";
        bool first = true;
        for (const auto& [name, count] : m.cases) {
          os << (first ? "" : ", ") << "\"" << name << "\": " << count;
          first = false;
        }
        // (Read from the tree while the mesher still had it: two_edge_summary.)
        os << "},\n  \"two_edge_leaves\": {\"max_side_points\": " << two_edge.max_points
           << ", \"triangles_at_max_side_points\": " << two_edge.triangles_at_max
           << ", \"max_triangles\": " << two_edge.max_triangles;
        os << "},\n  \"time_ms_mesh\": {\"triangulate\": " << m.triangulate_ms << ", \"assemble\": " << m.assemble_ms
           << ", \"statistics\": " << m.statistics_ms << ", \"verify\": " << m.verify_ms
           << ", \"verify_and_statistics\": " << m.verify_and_statistics_ms << "},\n";
      }
      os << "  \"leaves_per_level\": [";
      for (std::size_t l = 0; l < s.leaves_per_level.size(); ++l) os << (l ? ", " : "") << s.leaves_per_level[l];
      os << "],\n  \"time_ms\": {\"read\": " << ms(t0, t1) << ", \"validate\": " << ms(t1, t2)
         << ", \"quadtree\": " << ms(t2, t3) << "}\n}\n";
    }
  } catch (const Error& e) {
    std::cerr << "nonobtuse-mesh: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "nonobtuse-mesh: internal error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
