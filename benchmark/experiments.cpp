// experiments: the paper's section 8 experiments and section 7 bounds, and
// the mesh measured against the best known sizes and against CGAL's shapes
// (issue 12). benchmark/experiments.sh runs every part and writes
// doc/experiments.md; each part prints its markdown on stdout:
//
//   experiments section8  DATA_DIR OUT_DIR       the four domains: statistics, pictures
//   experiments precision DATA_DIR OUT_DIR [BMAX] vertices against precision, plots, fits
//   experiments bounds    DATA_DIR SHARED_DIR [--slow]   section 7 per domain
//   experiments size      SHARED_DIR             CG:SHOP 2025: Steiner points, splits, root, precision
//   experiments shape     SHARED_DIR [--slow]    angle distributions, ours against Mesh_2
//   experiments chords    SHARED_DIR [--slow]    where the chord sits in leaves with small angles
//
// Ours is always meshed with verification on and re-checked by check_mesh.
#include "compare_with_cgal.h"
#include "experiments.h"

#include <nonobtuse/io/write_svg_mesh.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace {

using namespace experiments;
namespace cwc = compare_with_cgal;
using nonobtuse::Domain_options;
using nonobtuse::Polygonal_domain_2;
using nonobtuse::Quadtree_mesher_2;
using nonobtuse::Raw_domain;

const char* const section8_names[] = {"wrench", "hammer_sickle", "almost_square", "arch"};

std::string fx(double v, int digits) { return cwc::fixed(v, digits); }

std::string sci(double v) {
  std::ostringstream os;
  os << std::setprecision(3) << v;
  return os.str();
}

std::string pct(std::size_t k, std::size_t n) { return n ? fx(100.0 * double(k) / double(n), 1) : "-"; }

std::string world(const nonobtuse::Grid_frame& f, Grid_point g) {
  return "(" + fx(f.world_x(g.x).get_d(), 4) + ", " + fx(f.world_y(g.y).get_d(), 4) + ")";
}

/// The reason of a domain error, without the file name and snapping preamble.
std::string short_error(const std::string& message) {
  std::string s = message;
  const std::size_t k = s.find("root square, ");
  if (k != std::string::npos) s = s.substr(k + 13);
  std::string t = s.substr(0, 90);
  for (char& c : t)
    if (c == '|' || c == '\n') c = ' ';
  return t + (s.size() > 90 ? "..." : "");
}

// ---------------------------------------------------------------- SVG plots

struct Series {
  std::string name, colour;
  std::vector<double> x, y;
  bool line = true;
};

/// A plain line chart with axes and ticks (hand-written SVG, no dependencies).
std::string plot(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                 const std::vector<Series>& series) {
  const double W = 640, H = 400, L = 70, R = 20, T = 40, B = 50;
  double x0 = 1e300, x1 = -1e300, y0 = 0, y1 = -1e300;
  for (const Series& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]), y1 = std::max(y1, s.y[i]);
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  const double step = std::pow(10.0, std::floor(std::log10(y1 / 2)));
  const double ystep = y1 / step > 10 ? 2 * step : step;
  y1 = std::ceil(y1 / ystep) * ystep;
  auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * (W - L - R); };
  auto Y = [&](double y) { return H - B - (y - y0) / (y1 - y0) * (H - T - B); };
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
     << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << title << "</text>\n";
  os << "<g stroke=\"#999\" stroke-width=\"1\">\n<line x1=\"" << L << "\" y1=\"" << Y(y0) << "\" x2=\"" << W - R
     << "\" y2=\"" << Y(y0) << "\"/>\n<line x1=\"" << L << "\" y1=\"" << Y(y0) << "\" x2=\"" << L << "\" y2=\"" << T
     << "\"/>\n</g>\n";
  for (double y = y0; y <= y1 + 1e-9; y += ystep)
    os << "<line x1=\"" << L << "\" x2=\"" << W - R << "\" y1=\"" << Y(y) << "\" y2=\"" << Y(y)
       << "\" stroke=\"#eee\"/><text x=\"" << L - 6 << "\" y=\"" << Y(y) + 4 << "\" text-anchor=\"end\">"
       << (long long)(y) << "</text>\n";
  const double xstep = (x1 - x0) > 12 ? 2 : 1;
  for (double x = x0; x <= x1 + 1e-9; x += xstep)
    os << "<text x=\"" << X(x) << "\" y=\"" << H - B + 16 << "\" text-anchor=\"middle\">" << x << "</text>\n";
  os << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">" << xlabel
     << "</text>\n<text x=\"16\" y=\"" << (T + H - B) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 "
     << (T + H - B) / 2 << ")\">" << ylabel << "</text>\n";
  double ly = T + 6;
  for (const Series& s : series) {
    if (s.line) {
      os << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"2\" points=\"";
      for (std::size_t i = 0; i < s.x.size(); ++i) os << X(s.x[i]) << ',' << Y(s.y[i]) << ' ';
      os << "\"/>\n";
      for (std::size_t i = 0; i < s.x.size(); ++i)
        os << "<circle cx=\"" << X(s.x[i]) << "\" cy=\"" << Y(s.y[i]) << "\" r=\"3\" fill=\"" << s.colour << "\"/>\n";
    } else {
      os << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\" points=\"";
      for (std::size_t i = 0; i < s.x.size(); ++i) os << X(s.x[i]) << ',' << Y(s.y[i]) << ' ';
      os << "\"/>\n";
    }
    os << "<line x1=\"" << L + 12 << "\" x2=\"" << L + 36 << "\" y1=\"" << ly << "\" y2=\"" << ly << "\" stroke=\""
       << s.colour << "\" stroke-width=\"2\"" << (s.line ? "" : " stroke-dasharray=\"6 4\"") << "/><text x=\""
       << L + 42 << "\" y=\"" << ly + 4 << "\">" << s.name << "</text>\n";
    ly += 18;
  }
  os << "</svg>\n";
  return os.str();
}

// ---------------------------------------------------------------- section 8

int run_section8(const std::string& data, const std::string& out) {
  std::cout << "| domain | input vertices | b | leaves | max depth | two-edge leaves | two-edge corners (where) "
               "| splits vertex / edge / balance | mesh vertices | triangles | smallest angle | check_mesh |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const char* name : section8_names) {
    const Raw_domain raw = nonobtuse::read_domain_file(data + "/" + name + ".poly");
    const Polygonal_domain_2<> domain(raw);
    const Quadtree_mesher_2 mesher(domain);
    const auto& q = mesher.quadtree().statistics();
    const auto corners = two_edge_corners(mesher.quadtree());
    std::string where;
    for (const auto& c : corners) where += (where.empty() ? "" : ", ") + world(domain.frame(), c.vertex);
    const auto check = nonobtuse::check_mesh(mesher.mesh(), mesher.rings());
    std::cout << "| " << name << " | " << domain.number_of_vertices() << " | " << domain.grid().vertex_depth << " | "
              << q.leaves << " | " << q.max_depth << " | " << q.two_edge << " | " << corners.size()
              << (where.empty() ? "" : " " + where) << " | " << q.vertex_splits << " / " << q.edge_splits << " / "
              << q.balance_splits << " | " << mesher.mesh().number_of_vertices() << " | "
              << mesher.mesh().number_of_triangles() << " | " << fx(mesher.statistics().min_angle, 3) << " | "
              << (check.ok ? "ok" : check.why) << " |\n";
  }
  // Pictures like figures 28-30 and 34: the paper's own would be unreadable
  // at 24 digits (27k triangles), so the three 24-digit domains are drawn
  // snapped to 8 digits and the arch as it is (5 digits).
  std::cout << "\nThe meshes (figures 28-30 and 34), drawn at 8 digits (the arch at its 5):";
  for (const char* name : section8_names) {
    const Raw_domain raw = nonobtuse::read_domain_file(data + "/" + name + ".poly");
    Domain_options o;
    if (std::string(name) != "arch") o.precision = 8;
    try {
      const Polygonal_domain_2<> domain(raw, o);
      const Quadtree_mesher_2 mesher(domain);
      std::ofstream(out + "/" + name + ".svg") << [&] {
        std::ostringstream os;
        nonobtuse::write_svg(os, mesher.mesh(), mesher.rings(), 600);
        return os.str();
      }();
      std::cout << "\n\n![" << name << (o.precision ? ", b = 8" : ", b = 5") << "](experiments/" << name << ".svg)";
    } catch (const nonobtuse::Error& e) {
      std::cout << " " << name << ": " << short_error(e.what());
    }
  }
  std::cout << "\n";
  return 0;
}

// ---------------------------------------------------------------- precision

int run_precision(const std::string& data, const std::string& out, int bmax) {
  for (const char* name : section8_names) {
    const Raw_domain raw = nonobtuse::read_domain_file(data + "/" + name + ".poly");
    std::vector<Precision_row> rows;
    for (int b = 1; b <= bmax; ++b) {
      rows.push_back(precision_row(raw, b));
      std::cerr << "  " << name << " b=" << b << ": " << (rows.back().valid ? std::to_string(rows.back().vertices) : "invalid")
                << " (" << long(rows.back().ms) << " ms)\n";
    }
    // The claim is about growth with the digits, on one domain: fit over the
    // b from which every snapped domain is valid (below, snapping merges or
    // crosses vertices) and whose vertices really use b digits (the arch has
    // 5 and stops there; the square snapped to 5 digits or fewer is the unit
    // square, two triangles, the paper's footnote 4).
    std::vector<double> xs, ys, ds;
    Series verts{"vertices", "#1f77b4", {}, {}, true};
    for (const auto& r : rows)
      if (r.valid) verts.x.push_back(r.b), verts.y.push_back(double(r.vertices));
    int from = bmax + 1;
    for (int k = int(rows.size()) - 1; k >= 0 && rows[std::size_t(k)].valid; --k) from = rows[std::size_t(k)].b;
    for (const auto& r : rows)
      if (r.valid && r.b >= from && r.vertex_depth == r.b)
        xs.push_back(r.b), ys.push_back(double(r.vertices)), ds.push_back(r.max_depth);
    if (!xs.empty()) from = int(xs.front());
    const int to = xs.empty() ? bmax : int(xs.back());
    const Linear_fit fit = linear_fit(xs, ys);
    const Linear_fit dfit = linear_fit(ds, ys);
    Series line{"least squares over the fitted b", "#d62728", {}, {}, false};
    if (!xs.empty())
      line.x = {xs.front(), xs.back()}, line.y = {fit.intercept + fit.slope * xs.front(), fit.intercept + fit.slope * xs.back()};
    std::ofstream(out + "/precision_" + name + ".svg")
        << plot(std::string("Vertices against precision: ") + name, "binary digits of input precision b",
                "mesh vertices (input included)", {verts, line});
    std::cout << "\n### " << name << "\n\n![vertices against precision, " << name << "](experiments/precision_" << name
              << ".svg)\n\n| b | vertices | triangles | leaves | max depth | digits used | two-edge leaves | check |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      if (!r.valid) {
        std::cout << "| " << r.b << " | snapped domain invalid: " << short_error(r.why) << " | | | | | | |\n";
        continue;
      }
      std::cout << "| " << r.b << " | " << r.vertices << " | " << r.triangles << " | " << r.leaves << " | "
                << r.max_depth << " | " << r.vertex_depth << " | " << r.two_edge_leaves << " | " << (r.checked ? "ok" : "FAILED") << " |\n";
    }
    // Increments per digit: linear growth means they stay flat.
    std::vector<double> inc;
    for (std::size_t i = 1; i < ys.size(); ++i) inc.push_back(ys[i] - ys[i - 1]);
    double inc_lo = 1e300, inc_hi = -1e300, inc_first = 0, inc_last = 0;
    if (!inc.empty()) {
      for (double v : inc) inc_lo = std::min(inc_lo, v), inc_hi = std::max(inc_hi, v);
      const std::size_t h = inc.size() / 2;
      for (std::size_t i = 0; i < inc.size(); ++i) (i < h ? inc_first : inc_last) += inc[i];
      if (h) inc_first /= double(h);
      inc_last /= double(inc.size() - h);
    }
    std::cout << "\nFit over b = " << from << ".." << to << " (" << fit.n << " points): vertices = "
              << fx(fit.intercept, 1) << " + " << fx(fit.slope, 1) << " b, R^2 = " << fx(fit.r2, 4)
              << ", largest residual " << fx(100 * fit.max_residual_share, 1) << "% of the largest count; against the quadtree depth: slope "
              << fx(dfit.slope, 1) << ", R^2 = " << fx(dfit.r2, 4) << ". Vertices added per extra digit: "
              << fx(inc_lo, 0) << " .. " << fx(inc_hi, 0) << " (mean " << fx(inc_first, 1) << " in the first half, "
              << fx(inc_last, 1) << " in the second). FIT " << name << " r2=" << fx(fit.r2, 4) << "\n";
  }
  return 0;
}

// ---------------------------------------------------------------- bounds

struct Named_domain {
  std::string name, path;
  int precision = 0;
  bool slow = false;
};

std::vector<Named_domain> bounds_domains(const std::string& data, const std::string& shared) {
  std::vector<Named_domain> out;
  for (const char* n : section8_names) out.push_back({n, data + "/" + n + ".poly", 0, false});
  for (const auto& d : nonobtuse::test::shared_polygon_domains())
    out.push_back({cwc::base_name(d.file), shared + "/domains/" + d.file, d.precision, d.slow});
  return out;
}

int run_bounds(const std::string& data, const std::string& shared, bool slow) {
  std::cout << "| domain | precision | b | f' (root = 1) | f | acute angles (straddling) | theta (vertices) | d' | d "
               "| Lemma 4 level | Lemma 5 level as stated | Lemma 5, d capped at 0 | deepest leaf | verdict |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Named_domain& nd : bounds_domains(data, shared)) {
    if (nd.slow && !slow) {
      std::cout << "| " << nd.name << " | " << nd.precision << " | not run (slow; `--slow`) | | | | | | | | | | | |\n";
      continue;
    }
    Domain_options o;
    if (nd.precision) o.precision = nd.precision;
    const Polygonal_domain_2<> domain(nonobtuse::read_domain_file(nd.path), o);
    const Section7_bounds s = section7_bounds(domain.grid());
    const Quadtree_2 qt(domain);
    const long deepest = qt.statistics().max_depth;
    std::string verdict = deepest <= s.allowed_level() ? "within" : "**deeper than allowed** by " + std::to_string(deepest - s.allowed_level());
    if (s.theta_vertices && deepest > s.lemma5_level)
      verdict += "; as stated, Lemma 5 broken by " + std::to_string(deepest - s.lemma5_level) + " levels (d > 0)";
    std::cout << "| " << nd.name << " | " << (nd.precision ? std::to_string(nd.precision) : "exact") << " | " << s.b
              << " | " << sci(s.feature) << " (" << s.feature_what << ") | " << s.f << " | " << s.acute << " ("
              << s.acute_straddling << ") | "
              << (s.theta_vertices ? fx(s.theta_deg, 2) + " deg (" + std::to_string(s.theta_vertices) + ")" : "none")
              << " | " << (s.theta_vertices ? sci(s.cone_width_d) : "-") << " | "
              << (s.theta_vertices ? std::to_string(s.d) : "-") << " | " << s.lemma4_level << " | "
              << (s.theta_vertices ? std::to_string(s.lemma5_level) : "-") << " | "
              << (s.theta_vertices ? std::to_string(s.lemma5_capped_level) : "-") << " | " << deepest << " | "
              << verdict << " |\n";
    std::cerr << "  bounds " << nd.name << ": deepest " << deepest << ", allowed " << s.allowed_level() << "\n";
  }
  return 0;
}

// ---------------------------------------------------------------- size

struct Best_known {
  std::string cls;
  std::size_t points = 0, steiner = 0;
};

std::map<std::string, Best_known> read_best_known(const std::string& path) {
  std::map<std::string, Best_known> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("instance", 0) == 0) continue;
    std::istringstream ls(line);
    std::string name, cls;
    std::size_t points = 0, constraints = 0, steiner = 0;
    ls >> name >> cls >> points >> constraints >> steiner;
    out[name] = {cls, points, steiner};
  }
  return out;
}

Raw_domain translated(const Raw_domain& raw, const Rational& dx, const Rational& dy) {
  Raw_domain r = raw;
  for (auto& ring : r.rings)
    for (auto& p : ring.points) p.x += dx, p.y += dy;
  return r;
}

struct Ours {
  bool ok = false;
  std::size_t vertices = 0, vertex_splits = 0, edge_splits = 0, balance_splits = 0, two_edge = 0;
  int depth = 0, side_exponent = 0;
  std::string why;
};

Ours mesh_ours(const Raw_domain& raw, std::optional<int> precision) {
  Ours o;
  Domain_options opt;
  opt.precision = precision;
  try {
    const Polygonal_domain_2<> domain(raw, opt);
    const Quadtree_mesher_2 mesher(domain);
    const auto& q = mesher.quadtree().statistics();
    o.ok = nonobtuse::check_mesh(mesher.mesh(), mesher.rings()).ok;
    o.vertices = mesher.mesh().number_of_vertices();
    o.vertex_splits = q.vertex_splits, o.edge_splits = q.edge_splits, o.balance_splits = q.balance_splits;
    o.two_edge = q.two_edge;
    o.depth = q.max_depth;
    o.side_exponent = int(domain.frame().side_exponent());
    if (!o.ok) o.why = "check_mesh failed";
  } catch (const nonobtuse::Error& e) {
    o.why = e.what();
  }
  return o;
}

int run_size(const std::string& shared) {
  const auto best = read_best_known(shared + "/domains/cgshop2025/BEST_KNOWN.tsv");
  struct Totals {
    std::size_t n = 0, points = 0, best = 0, ours = 0, mesh2 = 0, delaunay = 0, delaunay_obtuse_meshes = 0;
    std::size_t vs = 0, es = 0, bs = 0, te = 0;
    // Root / precision variants over the instances where the variant meshes:
    // its Steiner points, ours as given on the same instances, their input points.
    std::map<std::string, std::array<std::size_t, 3>> variant;
    std::map<std::string, std::size_t> variant_failed;
    double ratio_sum = 0;
  };
  std::map<std::string, Totals> by_class;
  std::ostringstream rows;
  rows << "| instance | points | best known | ours | ours / best | Mesh_2 | conforming Delaunay (obtuse left) "
          "| depth | splits vertex / edge / balance | two-edge leaves |\n|---|---|---|---|---|---|---|---|---|---|\n";
  const std::vector<std::pair<std::string, int>> variants = {{"box corner at the root corner", 0}, {"b = 16", 16}, {"b = 12", 12}};
  for (const std::string& name : nonobtuse::test::cgshop2025_names()) {
    const std::string path = shared + "/domains/cgshop2025/" + name + ".poly";
    const Raw_domain raw = nonobtuse::read_domain_file(path);
    const Best_known& bk = best.at(name);
    Totals& t = by_class[bk.cls];
    const std::size_t n = bk.points;
    const Ours o = mesh_ours(raw, std::nullopt);
    if (!o.ok) {
      rows << "| " << name << " | " << n << " | " << bk.steiner << " | failed: " << short_error(o.why) << " | | | | | | |\n";
      continue;
    }
    // CGAL on the same rings (integers: exact doubles).
    const Polygonal_domain_2<> domain(raw);
    const cwc::Cgal_input in = cwc::cgal_input(domain.rational_rings());
    const auto seeds = cwc::hole_seeds(in);
    double ms = 0;
    const cwc::Cgal_mesh m2 = cwc::run_cgal(in, cwc::Cgal_method::mesh_2, seeds, 0, ms);
    const cwc::Cgal_mesh cd = cwc::run_cgal(in, cwc::Cgal_method::delaunay, seeds, 0, ms);
    const cwc::Compare_row cdr = cwc::measure(name, "cgal_delaunay", cd, ms);
    const std::size_t ours = o.vertices - n, mesh2 = m2.vertices.size() - n, del = cd.vertices.size() - n;
    ++t.n, t.points += n, t.best += bk.steiner, t.ours += ours, t.mesh2 += mesh2, t.delaunay += del;
    t.delaunay_obtuse_meshes += cdr.obtuse > 0;
    t.vs += o.vertex_splits, t.es += o.edge_splits, t.bs += o.balance_splits, t.te += o.two_edge;
    t.ratio_sum += double(ours) / double(std::max<std::size_t>(bk.steiner, 1));
    rows << "| " << name << " | " << n << " | " << bk.steiner << " | " << ours << " | "
         << fx(double(ours) / double(std::max<std::size_t>(bk.steiner, 1)), 0) << " | " << mesh2 << " | " << del << " ("
         << cdr.obtuse << ") | " << o.depth << " | " << o.vertex_splits << " / " << o.edge_splits << " / "
         << o.balance_splits << " | " << o.two_edge << " |\n";
    // Variants: the root square (translate the box's lower left corner onto
    // the root's corner: the same domain, other binary expansions) and the
    // precision (snapping moves vertices: another, nearby domain).
    for (const auto& [label, prec] : variants) {
      Ours v;
      if (prec == 0) {
        Rational xmin = raw.rings[0].points[0].x, ymin = raw.rings[0].points[0].y;
        for (const auto& r : raw.rings)
          for (const auto& p : r.points) xmin = std::min(xmin, p.x), ymin = std::min(ymin, p.y);
        v = mesh_ours(translated(raw, -xmin, -ymin), std::nullopt);
      } else {
        v = mesh_ours(raw, prec);
      }
      if (v.ok) {
        auto& e = t.variant[label];
        e[0] += v.vertices - n, e[1] += ours, e[2] += n;
      } else {
        ++t.variant_failed[label];
      }
    }
    std::cerr << "  size " << name << ": ours " << ours << ", best " << bk.steiner << "\n";
  }
  std::cout << "| class | instances | input points | best known per point | ours per point | ours / best (sum) "
               "| mean of ours / best | Mesh_2 per point | conforming Delaunay per point (meshes with obtuse) |\n"
               "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [cls, t] : by_class) {
    const double p = double(t.points);
    std::cout << "| " << cls << " | " << t.n << " | " << t.points << " | " << fx(double(t.best) / p, 2) << " | "
              << fx(double(t.ours) / p, 1) << " | " << fx(double(t.ours) / double(t.best), 0) << " | "
              << fx(t.ratio_sum / double(t.n), 0) << " | " << fx(double(t.mesh2) / p, 2) << " | "
              << fx(double(t.delaunay) / p, 2) << " (" << t.delaunay_obtuse_meshes << " of " << t.n << ") |\n";
  }
  std::cout << "\nWhere the size comes from (sums over the class): quadtree splits by the condition that caused "
               "them, and two-edge leaves.\n\n| class | vertex-condition splits | edge-condition splits | balance splits "
               "| two-edge leaves | balance share |\n|---|---|---|---|---|---|\n";
  for (const auto& [cls, t] : by_class)
    std::cout << "| " << cls << " | " << t.vs << " | " << t.es << " | " << t.bs << " | " << t.te << " | "
              << pct(t.bs, t.vs + t.es + t.bs) << "% |\n";
  std::cout << "\nRoot square and precision: Steiner points per input point, each variant beside ours as given on "
               "the instances where the variant meshes (a snapped domain can be invalid: vertices merged or edges "
               "crossing).\n\n| class | as given | ";
  for (const auto& v : variants) std::cout << v.first << " (as given on the same; failed) | ";
  std::cout << "\n|---|---|";
  for (std::size_t i = 0; i < variants.size(); ++i) std::cout << "---|";
  std::cout << "\n";
  for (const auto& [cls, t] : by_class) {
    std::cout << "| " << cls << " | " << fx(double(t.ours) / double(t.points), 1) << " | ";
    for (const auto& v : variants) {
      const auto it = t.variant.find(v.first);
      const std::size_t failed = t.variant_failed.count(v.first) ? t.variant_failed.at(v.first) : 0;
      if (it == t.variant.end()) std::cout << "- (" << failed << " failed) | ";
      else
        std::cout << fx(double(it->second[0]) / double(it->second[2]), 1) << " ("
                  << fx(double(it->second[1]) / double(it->second[2]), 1) << "; " << failed << ") | ";
    }
    std::cout << "\n";
  }
  std::cout << "\nPer instance:\n\n" << rows.str();
  return 0;
}

// ---------------------------------------------------------------- shape

struct Angles {
  std::size_t triangles = 0, obtuse = 0, right = 0;
  std::size_t below[4] = {0, 0, 0, 0};  // smallest angle below 1, 5, 10, 20 degrees
  std::size_t largest[5] = {0, 0, 0, 0, 0};  // largest angle < 70, [70, 80), [80, 90), = 90, > 90
  std::map<std::string, std::array<std::size_t, 2>> small_by_case;  // case -> below 1, below 5
  double min_angle = 180;
};

/// Angle classes exact (classify_mesh_triangle); degrees from doubles, for the bins.
template <class Vertices, class Index>
Angles measure_angles(const Vertices& exact, const std::vector<std::array<Index, 3>>& triangles,
                      const nonobtuse::Exact_mesh_2* ours = nullptr) {
  using namespace nonobtuse::internal;
  const Vertex_doubles d = vertex_doubles(exact);
  static const double limits[4] = {1, 5, 10, 20};
  Angles a;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const std::array<std::uint32_t, 3> f{std::uint32_t(triangles[t][0]), std::uint32_t(triangles[t][1]),
                                         std::uint32_t(triangles[t][2])};
    const Triangle_classes c = classify_mesh_triangle(exact, d, f);
    double lo = 180, hi = 0;
    int cls = -1;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto &o = d.xy[f[i]], &p = d.xy[f[(i + 1) % 3]], &q = d.xy[f[(i + 2) % 3]];
      const double ux = p[0] - o[0], uy = p[1] - o[1], vx = q[0] - o[0], vy = q[1] - o[1];
      const double ang = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI;
      lo = std::min(lo, ang), hi = std::max(hi, ang);
      cls = std::max(cls, c.angle[i]);  // > 0 obtuse, 0 right, < 0 acute: exact
    }
    ++a.triangles;
    a.min_angle = std::min(a.min_angle, lo);
    for (int k = 0; k < 4; ++k) a.below[k] += lo < limits[k];
    if (cls > 0) ++a.largest[4], ++a.obtuse;
    else if (cls == 0) ++a.largest[3], ++a.right;
    else ++a.largest[hi < 70 ? 0 : hi < 80 ? 1 : 2];
    if (ours && lo < 5) {
      auto& e = a.small_by_case[ours->case_names[ours->triangle_case[t]]];
      e[0] += lo < 1;
      e[1] += 1;
    }
  }
  return a;
}

/// Mesh_2 with a size bound chosen so that the vertex count is close to
/// `target` (geometric bisection from the equilateral estimate, as
/// compare_with_cgal.h does), angle bound B = 0.125 (20.7 degrees).
cwc::Cgal_mesh mesh_2_sized(const cwc::Cgal_input& in, const std::vector<cwc::Point>& seeds, std::size_t target) {
  double ms = 0;
  cwc::Cgal_mesh best = cwc::run_cgal(in, cwc::Cgal_method::mesh_2, seeds, 0, ms);
  if (best.vertices.size() >= target) return best;
  auto gap = [&](const cwc::Cgal_mesh& m) { return std::abs(double(m.vertices.size()) - double(target)); };
  double lo = std::sqrt(2 * std::abs(in.area) / (std::sqrt(3.0) * double(target))), hi = lo;
  cwc::Cgal_mesh m = cwc::run_cgal(in, cwc::Cgal_method::mesh_2, seeds, lo, ms);
  const bool many = m.vertices.size() >= target;
  if (gap(m) < gap(best)) best = std::move(m);
  bool bracketed = false;
  for (int k = 0; k < 8 && !bracketed; ++k) {
    if (many) lo = hi, hi *= 1.5;
    else hi = lo, lo /= 1.5;
    cwc::Cgal_mesh r = cwc::run_cgal(in, cwc::Cgal_method::mesh_2, seeds, many ? hi : lo, ms);
    bracketed = many ? r.vertices.size() < target : r.vertices.size() >= target;
    if (gap(r) < gap(best)) best = std::move(r);
  }
  for (int k = 0; bracketed && k < 6; ++k) {
    const double mid = std::sqrt(lo * hi);
    cwc::Cgal_mesh r = cwc::run_cgal(in, cwc::Cgal_method::mesh_2, seeds, mid, ms);
    (r.vertices.size() >= target ? lo : hi) = mid;
    if (gap(r) < gap(best)) best = std::move(r);
  }
  return best;
}

int run_shape(const std::string& shared, bool slow) {
  std::cout << "| domain | mesher | vertices | triangles | smallest angle | < 1 deg | < 5 deg | < 10 deg | < 20 deg "
               "| largest < 70 | 70-80 | 80-90 | = 90 | > 90 (obtuse) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::map<std::string, std::array<std::size_t, 2>> cases;
  std::size_t below1 = 0, below5 = 0, all = 0;
  Angles total_ours, total_cgal;
  auto line = [](const std::string& dom, const std::string& who, std::size_t nv, const Angles& a) {
    std::cout << "| " << dom << " | " << who << " | " << nv << " | " << a.triangles << " | " << fx(a.min_angle, 3);
    for (std::size_t k : a.below) std::cout << " | " << pct(k, a.triangles) << "%";
    for (std::size_t k : a.largest) std::cout << " | " << pct(k, a.triangles) << "%";
    std::cout << " |\n";
  };
  auto add = [](Angles& t, const Angles& a) {
    t.triangles += a.triangles;
    for (int k = 0; k < 4; ++k) t.below[k] += a.below[k];
    for (int k = 0; k < 5; ++k) t.largest[k] += a.largest[k];
    t.min_angle = std::min(t.min_angle, a.min_angle);
  };
  for (const auto& d : nonobtuse::test::shared_polygon_domains()) {
    if (d.slow && !slow) continue;
    const std::string name = cwc::base_name(d.file);
    const Polygonal_domain_2<> domain(nonobtuse::read_domain_file(shared + "/domains/" + d.file),
                                      nonobtuse::test::options_for(d));
    const Quadtree_mesher_2 mesher(domain);
    const nonobtuse::Exact_mesh_2& mesh = mesher.mesh();
    const Angles ours = measure_angles(mesh.vertices, mesh.triangles, &mesh);
    const cwc::Cgal_input in = cwc::cgal_input(mesher.rings());
    const cwc::Cgal_mesh m = mesh_2_sized(in, cwc::hole_seeds(in), mesh.number_of_vertices());
    std::vector<Rational_point> cv;
    for (const auto& p : m.vertices) cv.push_back({Rational(p.x()), Rational(p.y())});
    const Angles cgal = measure_angles(cv, m.triangles);
    line(name, "nonobtuse", mesh.number_of_vertices(), ours);
    line(name, "Mesh_2 (same size)", m.vertices.size(), cgal);
    add(total_ours, ours), add(total_cgal, cgal);
    for (const auto& [c, k] : ours.small_by_case) cases[c][0] += k[0], cases[c][1] += k[1];
    below1 += ours.below[0], below5 += ours.below[1], all += ours.triangles;
    std::cerr << "  shape " << name << ": " << mesh.number_of_vertices() << " vs " << m.vertices.size() << "\n";
  }
  line("**all**", "nonobtuse", 0, total_ours);
  line("**all**", "Mesh_2 (same size)", 0, total_cgal);
  // Which leaf cases make the small angles: the case name says which sides
  // the chord crosses and where (doc/cases.md).
  std::vector<std::pair<std::string, std::array<std::size_t, 2>>> v(cases.begin(), cases.end());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second[1] > b.second[1]; });
  std::cout << "\nOur triangles with a smallest angle below 5 degrees, by the leaf case that made them (" << below5
            << " of " << all << " triangles below 5 degrees, " << below1 << " below 1 degree; the 15 largest "
            << "contributors):\n\n| case | below 5 deg | share of all below 5 | below 1 deg | share of all below 1 |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < v.size() && i < 15; ++i)
    std::cout << "| " << v[i].first << " | " << v[i].second[1] << " | " << pct(v[i].second[1], below5) << "% | "
              << v[i].second[0] << " | " << pct(v[i].second[0], below1) << "% |\n";
  return 0;
}

// ---------------------------------------------------------------- chords

/// Where the chord sits in the leaves whose triangles have small angles:
/// every one-edge leaf is triangulated again (leaf_dispatch.h, the mesher's
/// own cases) and its in-domain share of the quad (exact area ratio) is
/// binned, for its triangles below 1 and 5 degrees and for all its triangles.
int run_chords(const std::string& shared, bool slow) {
  static const double edges[] = {1.0 / 16, 1.0 / 4, 3.0 / 4, 15.0 / 16};
  static const char* labels[] = {"< 1/16", "1/16 - 1/4", "1/4 - 3/4", "3/4 - 15/16", ">= 15/16"};
  std::array<std::array<std::size_t, 5>, 3> bins{};  // all, below 5, below 1
  std::map<std::string, std::array<std::size_t, 3>> by_kind;  // leaf kind -> all, below 5, below 1
  for (const auto& d : nonobtuse::test::shared_polygon_domains()) {
    if (d.slow && !slow) continue;
    const Polygonal_domain_2<> domain(nonobtuse::read_domain_file(shared + "/domains/" + d.file),
                                      nonobtuse::test::options_for(d));
    const Quadtree_mesher_2 mesher(domain);
    const Quadtree_2& qt = mesher.quadtree();
    for (std::int32_t n : qt.leaves()) {
      const nonobtuse::Quad_node& q = qt.node(n);
      if (!q.in_domain()) continue;
      const char* kind = q.cls == nonobtuse::Quad_class::interior ? "interior"
                         : q.kind == nonobtuse::Boundary_kind::one_edge ? "one edge"
                         : q.kind == nonobtuse::Boundary_kind::two_edge_case ? "two-edge case"
                                                                            : "two separate edges";
      if (q.cls == nonobtuse::Quad_class::interior) continue;  // interior patterns: no angle below 45 degrees
      const auto lt = nonobtuse::internal::cases::triangulate_leaf(qt, n, false);
      const double side = double(q.cell().size());
      Rational area = 0;
      for (const auto& t : lt.triangles) {
        const auto &A = t.v[0], &B = t.v[1], &C = t.v[2];
        area += ((B.x - A.x) * (C.y - A.y) - (B.y - A.y) * (C.x - A.x)) / 2;
      }
      const double share = Rational(area / (Rational(q.cell().size()) * Rational(q.cell().size()))).get_d();
      int bin = 0;
      while (bin < 4 && share >= edges[bin]) ++bin;
      for (const auto& t : lt.triangles) {
        double lo = 180;
        for (std::size_t i = 0; i < 3; ++i) {
          const auto &o = t.v[i], &p = t.v[(i + 1) % 3], &r = t.v[(i + 2) % 3];
          const double ux = Rational(p.x - o.x).get_d() / side, uy = Rational(p.y - o.y).get_d() / side;
          const double vx = Rational(r.x - o.x).get_d() / side, vy = Rational(r.y - o.y).get_d() / side;
          lo = std::min(lo, std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI);
        }
        auto& k = by_kind[kind];
        ++k[0], k[1] += lo < 5, k[2] += lo < 1;
        if (q.kind != nonobtuse::Boundary_kind::one_edge) continue;
        ++bins[0][std::size_t(bin)];
        if (lo < 5) ++bins[1][std::size_t(bin)];
        if (lo < 1) ++bins[2][std::size_t(bin)];
      }
    }
    std::cerr << "  chords " << cwc::base_name(d.file) << "\n";
  }
  std::cout << "| leaf kind | triangles | below 5 deg | below 1 deg |\n|---|---|---|---|\n";
  for (const auto& [k, v] : by_kind) std::cout << "| " << k << " | " << v[0] << " | " << v[1] << " | " << v[2] << " |\n";
  std::cout << "\nOne-edge leaves by the share of the quad that is in the domain (the chord's position):\n\n"
               "| in-domain share of the quad | all triangles | below 5 deg | below 1 deg |\n|---|---|---|---|\n";
  std::size_t tot[3] = {0, 0, 0};
  for (int r = 0; r < 3; ++r)
    for (std::size_t b = 0; b < 5; ++b) tot[r] += bins[std::size_t(r)][b];
  for (std::size_t b = 0; b < 5; ++b)
    std::cout << "| " << labels[b] << " | " << pct(bins[0][b], tot[0]) << "% | " << pct(bins[1][b], tot[1]) << "% | "
              << pct(bins[2][b], tot[2]) << "% |\n";
  return 0;
}

int usage() {
  std::cerr << "usage: experiments section8 DATA OUT | precision DATA OUT [BMAX] | bounds DATA SHARED [--slow] | "
               "size SHARED | shape SHARED [--slow] | chords SHARED [--slow]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string what = argv[1];
  const bool slow = std::string(argv[argc - 1]) == "--slow";
  try {
    if (what == "section8" && argc >= 4) return run_section8(argv[2], argv[3]);
    if (what == "precision" && argc >= 4) return run_precision(argv[2], argv[3], argc >= 5 ? std::atoi(argv[4]) : 24);
    if (what == "bounds" && argc >= 4) return run_bounds(argv[2], argv[3], slow);
    if (what == "size") return run_size(argv[2]);
    if (what == "shape") return run_shape(argv[2], slow);
    if (what == "chords") return run_chords(argv[2], slow);
  } catch (const std::exception& e) {
    std::cerr << "experiments: " << e.what() << "\n";
    return 1;
  }
  return usage();
}
