// Side by side with CGAL's 2D meshers, on the same snapped domain and in the
// same process (benchmark code, not part of the library headers).
//
// For one domain this runs
//   nonobtuse                 Quadtree_mesher_2 (verify off while timed; the
//                             result is checked with check_mesh afterwards)
//   cgal_gabriel              make_conforming_Gabriel_2 on a CDT of the domain
//   cgal_delaunay             make_conforming_Delaunay_2 on a CDT of the domain
//   cgal_mesh_2               refine_Delaunay_mesh_2, Delaunay_mesh_size_criteria_2(0.125, 0)
//   cgal_mesh_2_sized         the same with a size bound found by bisection so
//                             that the vertex count is close to ours
// CGAL's meshers run with CGAL::Epick (exact predicates, rounded
// constructions: CGAL's usual choice for them, and what their examples use).
// The input rings are the snapped rings of Polygonal_domain_2, which are
// dyadic and convert to doubles exactly (a warning is printed otherwise).
// Mesh_2 gets one seed per hole (mark = false), so holes stay empty.
//
// Every mesh is measured the same way: only in-domain faces (for CGAL, faces
// at odd nesting depth across constrained edges); obtuse triangles counted
// EXACTLY (double coordinates converted exactly to rationals, dot-product
// signs, or CGAL's exact predicates on coordinates that are doubles);
// obtuse_rounded = triangles no longer CCW and non-obtuse with the doubles a
// floating-point file holds (ours: the writers' doubles, round_to_doubles.h;
// equal to `obtuse` for CGAL, whose coordinates are doubles); angles in degrees, rounded for display only (a
// right angle decided exactly prints as 90). Times: ours = the
// Quadtree_mesher_2 constructor (quadtree + leaf cases + assembly); CGAL =
// CDT construction with the constraints + the mesher call. Domain reading and
// snapping are outside both. ratio = our ms / this row's ms.
#ifndef NONOBTUSE_BENCHMARK_COMPARE_WITH_CGAL_H
#define NONOBTUSE_BENCHMARK_COMPARE_WITH_CGAL_H

#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/mesh/check_mesh.h>
#include <nonobtuse/internal/mesh/classify_mesh_triangle.h>
#include <nonobtuse/internal/mesh/round_to_doubles.h>
#include <nonobtuse/internal/geometry/exact_triangle.h>
#include <nonobtuse/internal/mesh/rounding.h>
#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/io/write_svg_mesh.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_conformer_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <list>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "../test/support/domain_table.h"

namespace compare_with_cgal {

using nonobtuse::Rational;
using nonobtuse::Rational_point;
using Rings = std::vector<std::vector<Rational_point>>;

// ---------------------------------------------------------------- domains

/// A shared domain and the precision it is meshed with: the tests' table
/// (test/support/domain_table.h).
struct Domain_entry {
  std::string file;  ///< relative to the domains folder
  int precision;     ///< 0 = exact, unsnapped
  bool slow;
};

inline const std::vector<Domain_entry>& domain_table() {
  static const std::vector<Domain_entry> table = [] {
    std::vector<Domain_entry> t;
    for (const auto& d : nonobtuse::test::shared_polygon_domains())
      t.push_back({d.file, d.precision, d.slow});
    return t;
  }();
  return table;
}

inline std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string b = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = b.find_last_of('.');
  return dot == std::string::npos ? b : b.substr(0, dot);
}

inline bool is_dyadic(const Rational& r) {
  const mpz_class d = r.get_den();
  return mpz_popcount(d.get_mpz_t()) == 1;
}

/// The table's precision for a file it lists (matched by file name);
/// otherwise the same logic: 0 if every coordinate is dyadic, else 16.
inline int precision_for(const std::string& path, const nonobtuse::Raw_domain& raw) {
  const std::string name = base_name(path);
  for (const Domain_entry& e : domain_table())
    if (base_name(e.file) == name) return e.precision;
  for (const auto& ring : raw.rings)
    for (const Rational_point& p : ring.points)
      if (!is_dyadic(p.x) || !is_dyadic(p.y)) return 16;
  return 0;
}

// ---------------------------------------------------------------- rows

struct Compare_row {
  std::string domain, method;
  std::size_t vertices = 0, triangles = 0, obtuse = 0, obtuse_rounded = 0;
  double max_angle = 0, min_angle = 0, ms = 0;
  double ratio = std::numeric_limits<double>::quiet_NaN();  ///< our ms / this ms; NaN on our row
  double size_bound = 0;   ///< cgal_mesh_2_sized: the bound used
  std::string check;       ///< nonobtuse: "ok" or check_mesh's reason; empty for CGAL
};

struct Compare_options {
  bool sized = true;          ///< run cgal_mesh_2_sized
  int bisection_steps = 8;    ///< refinement runs spent on the size bound
  std::ostream* progress = nullptr;  ///< stderr for long runs
  std::string svg_dir;        ///< if set, write the SVGs of this domain's meshes there
};

/// Measures in-domain triangles: classes decided exactly, angle values from
/// doubles (display only, following the exact class), obtuse_rounded from
/// the doubles a reader of a floating-point file gets.
struct Mesh_measure {
  std::size_t triangles = 0, obtuse = 0, obtuse_rounded = 0;
  double max_angle = 0, min_angle = 180;

  /// One triangle: its exact classes, its vertices as doubles (for the angle
  /// values), and whether it is still good with the doubles written out.
  void add(const nonobtuse::internal::Triangle_classes& c, const std::array<std::array<double, 2>, 3>& p,
           bool rounded_good) {
    ++triangles;
    bool obt = false;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto &o = p[i], &a = p[(i + 1) % 3], &b = p[(i + 2) % 3];
      const int kind = c.angle[i];
      obt = obt || kind > 0;
      const double ux = a[0] - o[0], uy = a[1] - o[1], vx = b[0] - o[0], vy = b[1] - o[1];
      double ang = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI;
      if (kind == 0) ang = 90;  // the class is exact, the value follows it
      else if (kind < 0 && ang >= 90) ang = std::nextafter(90.0, 0.0);
      else if (kind > 0 && ang <= 90) ang = std::nextafter(90.0, 180.0);
      max_angle = std::max(max_angle, ang);
      min_angle = std::min(min_angle, ang);
    }
    obtuse += obt;
    obtuse_rounded += !rounded_good;
  }
  /// One triangle with exact vertices, rounded to the nearest doubles (tests, small meshes).
  void add(const Rational_point& a, const Rational_point& b, const Rational_point& c) {
    using namespace nonobtuse::internal;
    const std::vector<Rational_point> v{a, b, c};
    const Vertex_doubles d = vertex_doubles(v);
    const Triangle_classes k = classify_mesh_triangle(v, d, {0, 1, 2});
    add(k, {d.xy[0], d.xy[1], d.xy[2]}, survives_rounding(nonobtuse::Exact_triangle{{a, b, c}}));
  }
  void finish() {
    if (triangles == 0) min_angle = 0;
  }
};

/// Measures an indexed mesh: `exact` the vertices (a vector of rationals or
/// Mesh_vertices), `shown` the doubles its
/// files hold (for a mesh of doubles, the vertices themselves).
template <class Vertices, class Index>
Mesh_measure measure_mesh(const Vertices& exact, const std::vector<std::array<double, 2>>& shown,
                          const std::vector<std::array<Index, 3>>& triangles) {
  using namespace nonobtuse::internal;
  using P = CGAL::Epick::Point_2;
  const Vertex_doubles d = vertex_doubles(exact);
  Mesh_measure mm;
  for (const auto& t : triangles) {
    const std::array<std::uint32_t, 3> f{std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])};
    const Triangle_classes c = classify_mesh_triangle(exact, d, f);
    const bool good = round_to_doubles_detail::good(P(shown[f[0]][0], shown[f[0]][1]), P(shown[f[1]][0], shown[f[1]][1]),
                                                    P(shown[f[2]][0], shown[f[2]][1]));
    mm.add(c, {d.xy[f[0]], d.xy[f[1]], d.xy[f[2]]}, good);
  }
  mm.finish();
  return mm;
}

inline double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// ---------------------------------------------------------------- CGAL side

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Point = K::Point_2;

/// The domain's rings as doubles, plus the constraint index pairs.
struct Cgal_input {
  std::vector<Point> points;
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  std::size_t not_double = 0;  ///< coordinates that did not convert exactly
  double area = 0;             ///< domain area (outer rings minus holes)
  double diagonal = 0;         ///< of the bounding box
};

inline Cgal_input cgal_input(const Rings& rings) {
  Cgal_input in;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& ring : rings) {
    const std::size_t first = in.points.size();
    for (const Rational_point& p : ring) {
      const double x = nonobtuse::internal::nearest_double(p.x), y = nonobtuse::internal::nearest_double(p.y);
      in.not_double += (Rational(x) != p.x) + (Rational(y) != p.y);
      in.points.emplace_back(x, y);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    for (std::size_t i = 0; i < ring.size(); ++i) {
      in.segments.push_back({first + i, first + (i + 1) % ring.size()});
      const Point& a = in.points[first + i];
      const Point& b = in.points[first + (i + 1) % ring.size()];
      in.area += 0.5 * (a.x() * b.y() - a.y() * b.x());  // outer CCW +, holes CW -
    }
  }
  in.diagonal = in.points.empty() ? 1 : std::hypot(x1 - x0, y1 - y0);
  return in;
}

inline void build_cdt(CDT& cdt, const Cgal_input& in) {
  cdt.insert_constraints(in.points.begin(), in.points.end(), in.segments.begin(), in.segments.end());
}

/// Nesting depth of every finite face across constrained edges (0 outside).
inline std::map<CDT::Face_handle, int> nesting_levels(const CDT& cdt) {
  std::map<CDT::Face_handle, int> level;
  std::list<CDT::Edge> border;
  auto flood = [&](CDT::Face_handle start, int index) {
    if (level.count(start)) return;
    std::list<CDT::Face_handle> queue{start};
    while (!queue.empty()) {
      CDT::Face_handle f = queue.front();
      queue.pop_front();
      if (level.count(f)) continue;
      level[f] = index;
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle n = f->neighbor(i);
        if (level.count(n)) continue;
        if (cdt.is_constrained(CDT::Edge(f, i))) border.push_back(CDT::Edge(f, i));
        else queue.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const CDT::Edge e = border.front();
    border.pop_front();
    CDT::Face_handle n = e.first->neighbor(e.second);
    if (!level.count(n)) flood(n, level[e.first] + 1);
  }
  return level;
}

/// Marks in-domain faces (odd nesting depth); returns the levels.
inline std::map<CDT::Face_handle, int> mark_domain(CDT& cdt) {
  std::map<CDT::Face_handle, int> level = nesting_levels(cdt);
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) {
    auto it = level.find(f);
    f->set_in_domain(it != level.end() && !cdt.is_infinite(f) && it->second % 2 == 1);
  }
  return level;
}

/// One point strictly inside each bounded out-of-domain region (a hole), for
/// refine_Delaunay_mesh_2's seeds: the centroid of the region's largest face,
/// checked with exact orientation predicates.
inline std::vector<Point> hole_seeds(const Cgal_input& in) {
  CDT cdt;
  build_cdt(cdt, in);
  const std::map<CDT::Face_handle, int> level = nesting_levels(cdt);
  // Regions: flood across unconstrained edges; one candidate per region.
  std::map<CDT::Face_handle, int> region;
  std::vector<std::vector<CDT::Face_handle>> faces;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (region.count(f) || level.at(f) % 2 == 1) continue;
    const int r = int(faces.size());
    faces.emplace_back();
    std::vector<CDT::Face_handle> stack{f};
    bool bounded = true;
    while (!stack.empty()) {
      CDT::Face_handle g = stack.back();
      stack.pop_back();
      if (region.count(g)) continue;
      if (cdt.is_infinite(g)) {
        bounded = false;
        continue;
      }
      region[g] = r;
      faces.back().push_back(g);
      for (int i = 0; i < 3; ++i)
        if (!cdt.is_constrained(CDT::Edge(g, i)) && !region.count(g->neighbor(i))) stack.push_back(g->neighbor(i));
    }
    if (!bounded) faces.back().clear();  // the unbounded outside: never meshed anyway
  }
  std::vector<Point> seeds;
  for (auto& fs : faces) {
    std::sort(fs.begin(), fs.end(), [&](CDT::Face_handle a, CDT::Face_handle b) {
      return cdt.triangle(a).area() > cdt.triangle(b).area();
    });
    for (CDT::Face_handle f : fs) {
      const Point c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      bool inside = true;
      for (int i = 0; i < 3; ++i)
        inside = inside && CGAL::orientation(f->vertex(i)->point(), f->vertex((i + 1) % 3)->point(), c) ==
                               CGAL::LEFT_TURN;
      if (inside) {
        seeds.push_back(c);
        break;
      }
    }
  }
  return seeds;
}

/// In-domain faces of a CGAL triangulation, as a plain mesh (coordinates
/// converted exactly).
struct Cgal_mesh {
  std::vector<Point> vertices;
  std::vector<std::array<std::size_t, 3>> triangles;
};

inline Cgal_mesh extract(CDT& cdt) {
  mark_domain(cdt);
  Cgal_mesh m;
  std::map<CDT::Vertex_handle, std::size_t> index;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<std::size_t, 3> t{};
    for (int i = 0; i < 3; ++i) {
      auto it = index.find(f->vertex(i));
      if (it == index.end()) {
        it = index.emplace(f->vertex(i), m.vertices.size()).first;
        m.vertices.push_back(f->vertex(i)->point());
      }
      t[std::size_t(i)] = it->second;
    }
    m.triangles.push_back(t);
  }
  return m;
}

inline Compare_row measure(const std::string& domain, const std::string& method, const Cgal_mesh& m, double ms) {
  Compare_row row;
  row.domain = domain;
  row.method = method;
  row.vertices = m.vertices.size();
  row.ms = ms;
  std::vector<Rational_point> v;
  std::vector<std::array<double, 2>> xy;
  v.reserve(m.vertices.size());
  xy.reserve(m.vertices.size());
  for (const Point& p : m.vertices) {
    v.push_back({Rational(p.x()), Rational(p.y())});  // exact
    xy.push_back({p.x(), p.y()});
  }
  const Mesh_measure mm = measure_mesh(v, xy, m.triangles);
  row.triangles = mm.triangles;
  row.obtuse = mm.obtuse;
  row.obtuse_rounded = mm.obtuse_rounded;
  row.max_angle = mm.max_angle;
  row.min_angle = mm.min_angle;
  return row;
}

enum class Cgal_method { gabriel, delaunay, mesh_2 };

/// Builds the CDT and runs one CGAL mesher; `ms` gets the time of both.
inline Cgal_mesh run_cgal(const Cgal_input& in, Cgal_method method, const std::vector<Point>& seeds, double size,
                          double& ms) {
  const auto t0 = std::chrono::steady_clock::now();
  CDT cdt;
  build_cdt(cdt, in);
  switch (method) {
    case Cgal_method::gabriel: CGAL::make_conforming_Gabriel_2(cdt); break;
    case Cgal_method::delaunay: CGAL::make_conforming_Delaunay_2(cdt); break;
    case Cgal_method::mesh_2:
      CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(0.125, size), false);
      break;
  }
  ms = ms_since(t0);
  return extract(cdt);
}

// ---------------------------------------------------------------- SVG

/// CGAL's in-domain faces in the style of nonobtuse::write_svg (obtuse
/// triangles in red, exact test).
inline void write_svg(std::ostream& os, const Cgal_mesh& m, const Rings& rings, const std::string& title,
                      double width = 1000) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Point& p : m.vertices)
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  if (m.vertices.empty()) x0 = y0 = 0, x1 = y1 = 1;
  const double ext = std::max(x1 - x0, y1 - y0) > 0 ? std::max(x1 - x0, y1 - y0) : 1;
  const double s = width / ext, mg = 10, h = (y1 - y0) * s;
  auto X = [&](double x) { return mg + (x - x0) * s; };
  auto Y = [&](double y) { return mg + h - (y - y0) * s; };
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width + 2 * mg << "\" height=\"" << h + 2 * mg + 30
     << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g stroke=\"#555\" stroke-width=\"0.4\" "
        "stroke-linejoin=\"round\">\n";
  std::size_t obtuse = 0;
  for (const auto& t : m.triangles) {
    nonobtuse::Exact_triangle e;
    for (int i = 0; i < 3; ++i) {
      const Point& p = m.vertices[t[std::size_t(i)]];
      e.v[std::size_t(i)] = {Rational(p.x()), Rational(p.y())};
    }
    const bool obt = nonobtuse::internal::check_triangle(e) == nonobtuse::internal::Triangle_verdict::obtuse;
    obtuse += obt;
    os << "<polygon points=\"";
    for (std::size_t i : t) os << X(m.vertices[i].x()) << ',' << Y(m.vertices[i].y()) << ' ';
    os << "\" fill=\"" << (obt ? "#f5b7b1" : "#f3f7fb") << "\"/>\n";
  }
  os << "</g>\n<g stroke=\"#c0392b\" stroke-width=\"1.6\" fill=\"none\">\n";
  for (const auto& ring : rings) {
    os << "<polygon points=\"";
    for (const auto& v : ring) os << X(CGAL::to_double(v.x)) << ',' << Y(CGAL::to_double(v.y)) << ' ';
    os << "\"/>\n";
  }
  os << "</g>\n<text x=\"" << mg << "\" y=\"" << h + 2 * mg + 20 << "\" font-family=\"sans-serif\" font-size=\"14\">"
     << title << ": " << m.vertices.size() << " vertices, " << m.triangles.size() << " triangles, " << obtuse
     << " obtuse (red)</text>\n</svg>\n";
}

/// Two complete SVG documents placed side by side in one (nested <svg>).
inline std::string side_by_side(const std::string& left, const std::string& right, double left_width) {
  auto shifted = [](std::string s, double x) {
    const std::size_t k = s.find("<svg ");
    if (k != std::string::npos) s.insert(k + 5, "x=\"" + std::to_string(x) + "\" ");
    return s;
  };
  auto attr = [](const std::string& s, const std::string& name) {
    const std::size_t k = s.find(name + "=\"");
    return k == std::string::npos ? 0.0 : std::atof(s.c_str() + k + name.size() + 2);
  };
  const double w = attr(left, "width") + attr(right, "width");
  const double h = std::max(attr(left, "height"), attr(right, "height"));
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\">\n"
     << shifted(left, 0) << shifted(right, left_width) << "</svg>\n";
  return os.str();
}

/// refine_Delaunay_mesh_2 with the size bound whose vertex count is closest
/// to `target` among the probes: bracketed from the equilateral estimate,
/// then `steps` bisections. `say` gets a line per probe.
struct Sized_run {
  double size, ms;
  Cgal_mesh m;
};

template <class Say>
Sized_run sized_mesh_2(const Cgal_input& in, const std::vector<Point>& seeds, std::size_t target, int steps,
                       Say&& say) {
  auto run = [&](double size) {
    Sized_run r{size, 0, {}};
    r.m = run_cgal(in, Cgal_method::mesh_2, seeds, size, r.ms);
    return r;
  };
  auto gap = [&](const Sized_run& r) {
    const double n = double(r.m.vertices.size());
    return std::abs(n - double(target));
  };
  // Start from the edge length that equilateral triangles would need for
  // `target` vertices, and bracket the target stepping the size by 1.5
  // (about 2.25x in vertices): no probe lies far above the target, which
  // matters on p2t_debug2 (14M vertices: a 16x probe would not fit in 24 GB).
  // Then bisect (geometric mean) between lo (>= target) and hi (< target).
  const double step = 1.5;
  const double s0 = std::sqrt(2 * std::abs(in.area) / (std::sqrt(3.0) * double(target)));
  auto probe = [&](double size) {
    Sized_run r = run(size);
    say("size bound " + std::to_string(size) + ": " + std::to_string(r.m.vertices.size()) + " vertices, " +
        std::to_string(long(r.ms)) + " ms");
    return r;
  };
  Sized_run best = probe(s0);
  double lo = s0, hi = s0;
  bool bracketed = false;
  if (best.m.vertices.size() < target) {
    for (int k = 0; k < 8 && !bracketed; ++k) {
      hi = lo;
      lo /= step;
      Sized_run r = probe(lo);
      bracketed = r.m.vertices.size() >= target;
      if (gap(r) < gap(best)) best = std::move(r);
    }
  } else {
    for (int k = 0; k < 8 && !bracketed; ++k) {
      lo = hi;
      hi *= step;
      Sized_run r = probe(hi);
      bracketed = r.m.vertices.size() < target;
      if (gap(r) < gap(best)) best = std::move(r);
    }
  }
  for (int k = 0; bracketed && k < steps; ++k) {
    const double mid = std::sqrt(lo * hi);
    Sized_run r = probe(mid);
    if (r.m.vertices.size() >= target) lo = mid;
    else hi = mid;
    if (gap(r) < gap(best)) best = std::move(r);
  }
  return best;
}

// ---------------------------------------------------------------- driver

/// All rows for one prepared domain: ours first, then CGAL's.
template <class Kernel>
std::vector<Compare_row> compare_domain(const std::string& name, const nonobtuse::Polygonal_domain_2<Kernel>& domain,
                                        const Compare_options& opt = {}) {
  std::vector<Compare_row> rows;
  auto say = [&](const std::string& s) {
    if (opt.progress) *opt.progress << "  " << name << ": " << s << std::endl;
  };
  // Ours, timed without verification, then checked.
  nonobtuse::Mesher_options mo;
  mo.verify = false;
  const auto t0 = std::chrono::steady_clock::now();
  nonobtuse::Quadtree_mesher_2 mesher(domain, mo);
  const double our_ms = ms_since(t0);
  const nonobtuse::Exact_mesh_2& mesh = mesher.mesh();
  const Rings& rings = mesher.rings();
  {
    Compare_row row;
    row.domain = name;
    row.method = "nonobtuse";
    row.vertices = mesh.vertices.size();
    row.ms = our_ms;
    // obtuse_rounded with the doubles our floating-point writers output.
    std::vector<std::array<double, 2>> storage;
    const Mesh_measure mm = measure_mesh(mesh.vertices, nonobtuse::internal::doubles_of(mesh, storage), mesh.triangles);
    row.triangles = mm.triangles;
    row.obtuse = mm.obtuse;
    row.obtuse_rounded = mm.obtuse_rounded;
    row.max_angle = mm.max_angle;
    row.min_angle = mm.min_angle;
    const nonobtuse::Mesh_check_result r = nonobtuse::check_mesh(mesh, rings);
    row.check = r.ok ? "ok" : r.why;
    rows.push_back(row);
    say("nonobtuse " + std::to_string(row.vertices) + " vertices, " + std::to_string(long(our_ms)) +
        " ms, check " + row.check);
  }
  const Cgal_input in = cgal_input(rings);
  if (in.not_double && opt.progress)
    *opt.progress << "  warning: " << name << ": " << in.not_double
                  << " input coordinates are not doubles; CGAL meshes their nearest doubles\n";
  const std::vector<Point> seeds = hole_seeds(in);
  std::map<std::string, Cgal_mesh> meshes;
  auto add = [&](const std::string& method, Cgal_mesh m, double ms, double size) {
    Compare_row row = measure(name, method, m, ms);
    row.ratio = our_ms / std::max(ms, 1e-9);
    row.size_bound = size;
    rows.push_back(row);
    say(method + " " + std::to_string(row.vertices) + " vertices, " + std::to_string(long(ms)) + " ms");
    if (!opt.svg_dir.empty()) meshes[method] = std::move(m);
  };
  double ms = 0;
  {
    Cgal_mesh m = run_cgal(in, Cgal_method::gabriel, seeds, 0, ms);
    add("cgal_gabriel", std::move(m), ms, 0);
  }
  {
    Cgal_mesh m = run_cgal(in, Cgal_method::delaunay, seeds, 0, ms);
    add("cgal_delaunay", std::move(m), ms, 0);
  }
  Cgal_mesh unbounded = run_cgal(in, Cgal_method::mesh_2, seeds, 0, ms);
  const std::size_t n0 = unbounded.vertices.size();
  add("cgal_mesh_2", std::move(unbounded), ms, 0);

  const std::size_t target = mesh.vertices.size();
  if (opt.sized && n0 < target) {
    Sized_run best = sized_mesh_2(in, seeds, target, opt.bisection_steps, say);
    add("cgal_mesh_2_sized", std::move(best.m), best.ms, best.size);
  } else if (opt.sized) {
    say("cgal_mesh_2 already has " + std::to_string(n0) + " >= " + std::to_string(target) +
        " vertices: no size bound needed, no sized row");
  }

  if (!opt.svg_dir.empty()) {
    const std::string stem = opt.svg_dir + "/" + name;
    std::ostringstream ours;
    nonobtuse::write_svg(ours, mesh, rings);
    std::ofstream(stem + "_nonobtuse.svg") << ours.str();
    std::string cgal_side;
    for (const auto& [method, m] : meshes) {
      std::ostringstream os;
      write_svg(os, m, rings, method);
      std::ofstream(stem + "_" + method + ".svg") << os.str();
      if (method == "cgal_mesh_2_sized" || (cgal_side.empty() && method == "cgal_mesh_2")) cgal_side = os.str();
    }
    std::ofstream(stem + "_side_by_side.svg") << side_by_side(ours.str(), cgal_side, 1000 + 2 * 10);
    say("SVGs written to " + stem + "_*.svg");
  }
  return rows;
}

/// Reads, snaps (precision 0 = as is) and compares one domain file.
inline std::vector<Compare_row> compare_file(const std::string& path, int precision, const Compare_options& opt = {}) {
  nonobtuse::Domain_options o;
  if (precision > 0) o.precision = precision;
  const nonobtuse::Polygonal_domain_2<> domain(nonobtuse::read_domain_file(path), o);
  return compare_domain(base_name(path), domain, opt);
}

inline std::vector<Compare_row> compare_file(const std::string& path, const Compare_options& opt = {}) {
  const nonobtuse::Raw_domain raw = nonobtuse::read_domain_file(path);
  nonobtuse::Domain_options o;
  const int precision = precision_for(path, raw);
  if (precision > 0) o.precision = precision;
  const nonobtuse::Polygonal_domain_2<> domain(raw, o);
  return compare_domain(base_name(path), domain, opt);
}

// ---------------------------------------------------------------- output

inline std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

inline void print_table(std::ostream& os, const std::vector<Compare_row>& rows) {
  const std::vector<std::string> head = {"domain",    "method",    "vertices", "triangles", "obtuse",
                                         "obtuse_rounded", "max_angle", "min_angle", "ms",        "ratio"};
  std::vector<std::vector<std::string>> cells{head};
  for (const Compare_row& r : rows)
    cells.push_back({r.domain, r.method, std::to_string(r.vertices), std::to_string(r.triangles),
                     std::to_string(r.obtuse), std::to_string(r.obtuse_rounded), fixed(r.max_angle, 3),
                     fixed(r.min_angle, 3), fixed(r.ms, 1), fixed(r.ratio, 3)});
  std::vector<std::size_t> w(head.size(), 0);
  for (const auto& line : cells)
    for (std::size_t i = 0; i < line.size(); ++i) w[i] = std::max(w[i], line[i].size());
  for (const auto& line : cells) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (i < 2) os << std::left << std::setw(int(w[i])) << line[i];
      else os << std::right << std::setw(int(w[i])) << line[i];
      os << (i + 1 < line.size() ? "  " : "\n");
    }
  }
  os << std::right;
}

/// Footer: our check results and the size bounds used.
inline void print_notes(std::ostream& os, const std::vector<Compare_row>& rows) {
  for (const Compare_row& r : rows) {
    if (r.method == "nonobtuse") os << "check_mesh " << r.domain << ": " << r.check << "\n";
    if (r.method == "cgal_mesh_2_sized") os << "size bound " << r.domain << ": " << r.size_bound << "\n";
  }
}

inline std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

inline void print_json(std::ostream& os, const std::vector<Compare_row>& rows) {
  for (const Compare_row& r : rows) {
    std::ostringstream line;
    line << std::setprecision(17) << "{\"domain\": " << json_string(r.domain) << ", \"method\": "
         << json_string(r.method) << ", \"vertices\": " << r.vertices << ", \"triangles\": " << r.triangles
         << ", \"obtuse\": " << r.obtuse << ", \"max_angle\": " << r.max_angle << ", \"min_angle\": " << r.min_angle
         << ", \"ms\": " << r.ms << "}";
    os << line.str() << "\n";
  }
}

}  // namespace compare_with_cgal

#endif
