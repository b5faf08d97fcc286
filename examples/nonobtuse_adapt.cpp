// nonobtuse-adapt: the moving-front example of section 6. A circle of radius
// a tenth of the domain's extent crosses the domain's bounding box
// diagonally in N steps; at each step the leaves its boundary meets are
// refined to two levels below their base level, and what the front has left
// is coarsened again. Every step re-triangulates only what changed, checked
// exactly; the whole mesh is checked again after every step (--no-verify to
// skip that). Writes DIR/domain.poly, DIR/step_NNN.eoff, DIR/step_NNN.svg and
// DIR/steps.json.
#include "command_line.h"

#include <nonobtuse/Adaptive_quadtree_mesh_2.h>
#include <nonobtuse/Errors.h>
#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/io/write_off.h>
#include <nonobtuse/io/write_poly.h>
#include <nonobtuse/io/write_svg_mesh.h>

#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

const char* usage =
    "usage: nonobtuse-adapt DOMAIN --steps N --out DIR [options]\n"
    "  DOMAIN              Triangle .poly or WKT polygon(s) with holes\n"
    "  --precision B       snap every vertex to the 2^-B grid of the root square\n"
    "  --max-depth D       quadtree depth limit (default 48)\n"
    "  --steps N           positions of the front (at least 1)\n"
    "  --levels L          levels below the base the front refines to (default 2)\n"
    "  --out DIR           where domain.poly, step_NNN.eoff, step_NNN.svg and steps.json go\n"
    "  --no-verify         skip the whole-mesh exact check after each step (each step's\n"
    "                      changed leaves are always checked exactly)\n"
    "  --no-files          write only steps.json and domain.poly (for timing)\n"
    "  --quiet             no line per step\n";

std::string step_name(int k) {
  char b[16];
  std::snprintf(b, sizeof b, "step_%03d", k);
  return b;
}

/// The mesh picture with the front drawn on it (the same placement as write_svg).
void write_front_svg(const std::string& file, const nonobtuse::Exact_mesh_2& m,
                     const std::vector<std::vector<nonobtuse::Rational_point>>& rings, double cx, double cy, double r) {
  std::ostringstream svg;
  nonobtuse::write_svg(svg, m, rings);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& v : m.vertices) {
    const double x = CGAL::to_double(v.x), y = CGAL::to_double(v.y);
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  const double ext = std::max(x1 - x0, y1 - y0) > 0 ? std::max(x1 - x0, y1 - y0) : 1;
  const double s = 1000 / ext, mg = 10, h = (y1 - y0) * s;
  std::ostringstream circle;
  circle << "<circle cx=\"" << mg + (cx - x0) * s << "\" cy=\"" << mg + h - (cy - y0) * s << "\" r=\"" << r * s
         << "\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\"/>\n";
  std::string text = svg.str();
  const std::size_t end = text.rfind("</svg>");
  if (end != std::string::npos) text.insert(end, circle.str());
  std::ofstream os(file);
  if (!os) throw nonobtuse::Error("cannot write " + file);
  os << text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace nonobtuse;
  std::string input, out;
  Domain_options opt;
  int steps = -1, levels = 2;
  bool verify = true, files = true, quiet = false;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() { return nonobtuse_cli::option_value(argc, argv, i); };
      if (a == "--help" || a == "-h") {
        std::cout << usage;
        return 0;
      } else if (a == "--precision") opt.precision = nonobtuse_cli::parse_int(a, value(), 0);
      else if (a == "--max-depth") opt.max_depth = nonobtuse_cli::parse_int(a, value(), 0);
      else if (a == "--steps") steps = nonobtuse_cli::parse_int(a, value(), 0);
      else if (a == "--levels") levels = nonobtuse_cli::parse_int(a, value(), 0);
      else if (a == "--out") out = value();
      else if (a == "--no-verify") verify = false;
      else if (a == "--no-files") files = false;
      else if (a == "--quiet") quiet = true;
      else if (!a.empty() && a[0] == '-') throw Error("unknown option " + a + "\n" + usage);
      else if (input.empty()) input = a;
      else throw Error("more than one DOMAIN given: " + input + " and " + a);
    }
    if (input.empty()) throw Error(std::string("no DOMAIN given\n") + usage);
    if (steps < 1) throw Error(std::string("--steps N (N >= 1) is required\n") + usage);
    if (out.empty()) throw Error(std::string("--out DIR is required\n") + usage);
    ::mkdir(out.c_str(), 0777);  // an existing folder is fine; a failure shows when writing

    const Raw_domain raw = read_domain_file(input);
    const Polygonal_domain_2<> domain(raw, opt);
    const auto rings = domain.rational_rings();
    {
      std::ofstream os(out + "/domain.poly");
      if (!os) throw Error("cannot write " + out + "/domain.poly");
      write_poly(os, rings, raw.hole_points, {"domain used by nonobtuse-adapt (exact, after snapping)"});
    }
    const auto t0 = std::chrono::steady_clock::now();
    Adaptive_quadtree_mesh_2<> mesh(domain);
    const double base_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet)
      std::cout << "base mesh     " << mesh.number_of_triangles() << " triangles, " << mesh.quadtree().statistics().leaves
                << " leaves, " << base_ms << " ms\n";

    // The front: centre from the box's lower-left to its upper-right corner.
    Rational xmin = rings[0][0].x, xmax = xmin, ymin = rings[0][0].y, ymax = ymin;
    for (const auto& r : rings)
      for (const auto& p : r) {
        xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
      }
    const Rational extent = std::max(xmax - xmin, ymax - ymin), radius = extent / 10;

    std::ofstream json(out + "/steps.json");
    if (!json) throw Error("cannot write " + out + "/steps.json");
    json << "[\n";
    bool have_previous = false;
    Rational px, py;
    for (int k = 0; k < steps; ++k) {
      const Rational t = steps == 1 ? Rational(0) : Rational(k) / Rational(steps - 1);
      const Rational cx = xmin + t * (xmax - xmin), cy = ymin + t * (ymax - ymin);
      const Cell_selection front = Cell_selection::circle(cx, cy, radius);
      const auto s0 = std::chrono::steady_clock::now();
      const Mesh_changes up = mesh.refine_below_base(front, levels);
      // What the front has left: around its previous position, off its current circle.
      Mesh_changes down;
      if (have_previous) {
        const Rational m = radius * 2;
        down = mesh.coarsen(Cell_selection::box(px - m, py - m, px + m, py + m).minus(front));
      }
      const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - s0).count();
      std::string verdict = "not checked";
      if (verify) {
        const Mesh_check_result r = mesh.check();
        if (!r.ok) throw Error("step " + std::to_string(k) + ": mesh check failed: " + r.why);
        verdict = "checked exactly";
      }
      if (files) {
        const Exact_mesh_2 em = mesh.exact_mesh();
        std::ofstream eo(out + "/" + step_name(k) + ".eoff");
        if (!eo) throw Error("cannot write " + out + "/" + step_name(k) + ".eoff");
        write_eoff(eo, em);
        write_front_svg(out + "/" + step_name(k) + ".svg", em, rings, CGAL::to_double(cx), CGAL::to_double(cy),
                        CGAL::to_double(radius));
      }
      const std::size_t removed = up.triangles_removed.size() + down.triangles_removed.size();
      const std::size_t added = up.triangles_added.size() + down.triangles_added.size();
      json << "  {\"step\": " << k << ", \"leaves_refined\": " << up.leaves_refined
           << ", \"leaves_coarsened\": " << down.leaves_coarsened << ", \"balance_splits\": " << up.balance_splits
           << ", \"leaves_retriangulated\": " << up.leaves_retriangulated + down.leaves_retriangulated
           << ", \"triangles_removed\": " << removed << ", \"triangles_added\": " << added
           << ", \"triangles\": " << mesh.number_of_triangles() << ", \"vertices\": " << mesh.number_of_vertices()
           << ", \"leaves\": " << mesh.quadtree().statistics().leaves << ", \"microseconds\": " << us
           << ", \"checked\": " << (verify ? "true" : "false") << "}" << (k + 1 < steps ? "," : "") << "\n";
      if (!quiet)
        std::cout << step_name(k) << "  refined " << up.leaves_refined << ", coarsened " << down.leaves_coarsened
                  << ", triangles -" << removed << " +" << added << " = " << mesh.number_of_triangles() << ", "
                  << us << " us, " << verdict << "\n";
      px = cx, py = cy, have_previous = true;
    }
    json << "]\n";
    if (!quiet) std::cout << "wrote         " << out << "/steps.json, " << out << "/domain.poly"
                          << (files ? ", step_NNN.eoff and .svg" : "") << "\n";
    return 0;
  } catch (const Error& e) {
    std::cerr << "nonobtuse-adapt: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "nonobtuse-adapt: internal error: " << e.what() << "\n";
    return 2;
  }
}
