// bench-adapt: the cost of local adaptivity (section 6) on a large mesh,
// against rebuilding the whole mesh and against CGAL's Delaunay refinement
// run again with a locally finer size criterion, in the same process.
//
//   build/bin/bench-adapt [DOMAIN] [--precision B] [--triangles N] [--operations K] [--no-cgal] [--no-rebuild] [--no-cdt]
//
// The mesh is the base mesh refined by a uniform sizing field until it has
// about N triangles (default 1,000,000). Then K times (default 1000, fixed
// seed) one in-domain leaf is refined by one level (re-triangulation and its
// exact checks included) and coarsened back; each operation's microseconds,
// leaves touched and triangles removed/added are recorded. CGAL has no
// coarsening: its row is the refinement only.
#include "compare_with_cgal.h"

#include <nonobtuse/Adaptive_quadtree_mesh_2.h>
#include <nonobtuse/Triangulation_updater_2.h>
#include <nonobtuse/io/read_domain.h>

#include <CGAL/Delaunay_mesher_2.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace nonobtuse;
using Clock = std::chrono::steady_clock;

/// Profiling only the operations: `perf record -D -1 --control fifo:CTL,ACK`
/// with NONOBTUSE_PERF_CTL=CTL in the environment; perf is enabled around
/// the refine/coarsen loop and disabled after it.
void perf_control(const char* command) {
  if (const char* fifo = std::getenv("NONOBTUSE_PERF_CTL")) {
    std::ofstream ctl(fifo);
    ctl << command << "\n";
  }
}

/// The process's peak resident set so far (VmHWM, bytes; 0 where /proc is missing).
double peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      status >> kb;
      return kb * 1024;
    }
    status.ignore(1 << 20, '\n');
  }
  return 0;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

/// Delaunay_mesh_size_criteria_2 with a finer size bound inside a disk: what
/// a CGAL user runs to refine a region of an existing mesh.
struct Local_size_criteria : compare_with_cgal::Criteria {
  using Base = compare_with_cgal::Criteria;
  using Point = compare_with_cgal::Point;
  double coarse, fine, cx, cy, r2;
  Local_size_criteria(double coarse_size, double fine_size, Point c, double r)
      : Base(0.125, fine_size), coarse(coarse_size), fine(fine_size), cx(c.x()), cy(c.y()), r2(r * r) {}
  struct Is_bad : Base::Is_bad {
    Base::Is_bad outside;
    double cx, cy, r2;
    Is_bad(double coarse_size, double fine_size, double x, double y, double rr)
        : Base::Is_bad(0.125, fine_size, compare_with_cgal::K()), outside(0.125, coarse_size, compare_with_cgal::K()), cx(x), cy(y),
          r2(rr) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality q) const { return Base::Is_bad::operator()(q); }
    CGAL::Mesh_2::Face_badness operator()(const compare_with_cgal::CDT::Face_handle& fh, Quality& q) const {
      double x = 0, y = 0;
      for (int i = 0; i < 3; ++i) x += fh->vertex(i)->point().x() / 3, y += fh->vertex(i)->point().y() / 3;
      const bool inside = (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r2;
      return inside ? Base::Is_bad::operator()(fh, q) : outside(fh, q);
    }
  };
  Is_bad is_bad_object() const { return Is_bad(coarse, fine, cx, cy, r2); }
};

}  // namespace

int main(int argc, char** argv) {
  std::string file = std::string(NONOBTUSE_SOURCE_DIR) + "/../shared/domains/ne50_greenland.poly";
  int precision = 16, operations = 1000;
  double target = 1e6;
  bool cgal = true, rebuild = true, cdt = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "bench-adapt: " << a << " needs a value\n";
        std::exit(1);
      }
      return argv[++i];
    };
    if (a == "--precision") precision = std::atoi(value().c_str());
    else if (a == "--triangles") target = std::atof(value().c_str());
    else if (a == "--operations") operations = std::atoi(value().c_str());
    else if (a == "--no-cgal") cgal = false;
    else if (a == "--no-rebuild") rebuild = false;
    else if (a == "--no-cdt") cdt = false;
    else if (a == "--help" || a == "-h") {
      std::cout << "usage: bench-adapt [DOMAIN] [--precision B] [--triangles N] [--operations K] [--no-cgal] [--no-rebuild] [--no-cdt]\n";
      return 0;
    } else file = a;
  }
  try {
    Domain_options o;
    if (precision > 0) o.precision = precision;
    const Polygonal_domain_2<> domain(read_domain_file(file), o);

    // The mesh: base level, then a uniform size until about `target` triangles.
    auto t0 = Clock::now();
    Adaptive_quadtree_mesh_2<> mesh(domain);
    const double base_ms = compare_with_cgal::ms_since(t0);
    Rational h = domain.frame().side();
    while (double(mesh.number_of_triangles()) < target / 2.5) {  // one more halving at most doubles-to-quadruples it
      h /= 2;
      mesh.refine_to_size([&](const Rational_point&) { return h; });
    }
    const double build_ms = compare_with_cgal::ms_since(t0);
    std::cerr << "bench-adapt: " << mesh.number_of_triangles() << " triangles, " << mesh.quadtree().statistics().leaves
              << " leaves, built in " << build_ms << " ms (base level " << base_ms << " ms)\n";

    // Rebuild: what every change would cost without adaptivity.
    t0 = Clock::now();
    if (rebuild) {
      Adaptive_quadtree_mesh_2<> again(domain);
      again.refine_to_size([&](const Rational_point&) { return h; });
    }
    const double rebuild_ms = compare_with_cgal::ms_since(t0);

    std::mt19937_64 rng(2026);
    std::vector<double> refine_us, coarsen_us;
    std::vector<double> touched, removed, added;
    std::vector<std::int32_t> leaves;
    for (std::int32_t n : mesh.quadtree().leaves())
      if (mesh.quadtree().node(n).in_domain() && mesh.quadtree().node(n).cell().level < domain.options().max_depth)
        leaves.push_back(n);
    perf_control("enable");
    for (int k = 0; k < operations; ++k) {
      std::int32_t n = leaves[rng() % leaves.size()];
      if (!mesh.quadtree().node(n).is_leaf() || mesh.quadtree().node(n).freed) continue;
      const Mesh_changes up = mesh.refine_leaf(n);
      refine_us.push_back(up.microseconds);
      touched.push_back(double(up.leaves_retriangulated));
      removed.push_back(double(up.triangles_removed.size()));
      added.push_back(double(up.triangles_added.size()));
      const Mesh_changes down = mesh.coarsen_leaves({mesh.quadtree().node(n).first_child});
      coarsen_us.push_back(down.microseconds);
    }
    perf_control("disable");
    // Before the whole-mesh check (an Exact_mesh_2 copy and its checker):
    // the live mesh's own peak, its build and the operations.
    const double peak_rss = peak_rss_bytes();
    const Mesh_check_result check = mesh.check();
    std::cout << std::fixed << std::setprecision(1);
    std::cout << "domain                 " << compare_with_cgal::base_name(file) << " (precision " << precision << ")\n"
              << "mesh                   " << mesh.number_of_triangles() << " triangles, " << mesh.number_of_vertices()
              << " vertices, " << mesh.quadtree().statistics().leaves << " leaves, "
              << double(mesh.bytes()) / double(mesh.number_of_triangles()) << " bytes/triangle (store + tree)\n"
              << "peak RSS               " << peak_rss / double(mesh.number_of_triangles())
              << " bytes/triangle before the whole-mesh check" << (rebuild ? " (a rebuild included)" : "") << "\n"
              << "whole-mesh check       " << (check.ok ? "ok" : "FAILED: " + check.why) << " after " << refine_us.size()
              << " refine + coarsen pairs\n"
              << "rebuild (base + size)  " << rebuild_ms << " ms\n"
              << "refine one leaf        median " << median(refine_us) << " us, p90 " << quantile(refine_us, 0.9)
              << " us; leaves re-triangulated median " << median(touched) << ", triangles removed median "
              << median(removed) << ", added median " << median(added) << "\n"
              << "coarsen it back        median " << median(coarsen_us) << " us, p90 " << quantile(coarsen_us, 0.9)
              << " us\n"
              << "rebuild / refine       " << rebuild_ms * 1000 / std::max(median(refine_us), 1e-9) << "x\n";

    // Our CGAL triangulation kept in step: update from each change set, against a full re-export.
    if (cdt) {
      using Exact_cdt = CGAL::Constrained_Delaunay_triangulation_2<
          CGAL::Epeck, CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<CGAL::Epeck>,
                                                            CGAL::Delaunay_mesh_face_base_2<CGAL::Epeck>>,
          CGAL::Exact_predicates_tag>;
      Exact_cdt ct;
      t0 = Clock::now();
      Triangulation_updater_2<Exact_cdt> link(mesh, ct);
      const double export_ms = compare_with_cgal::ms_since(t0);
      std::vector<double> update_us;
      std::size_t in_place = 0, updates = 0;
      // The same random in-domain leaves as above, boundary leaves included:
      // their changes split and join boundary pieces, which the update
      // handles in place too (fill faces replaced and flipped Delaunay).
      const std::vector<std::int32_t>& inner = leaves;
      std::vector<double> split_us;
      std::size_t splits_or_joins = 0;
      for (int k = 0; k < std::min(operations, 300) && !inner.empty(); ++k) {
        std::int32_t n = inner[rng() % inner.size()];
        if (!mesh.quadtree().node(n).is_leaf() || mesh.quadtree().node(n).freed) continue;
        for (int half = 0; half < 2; ++half) {  // refine, then coarsen back; each change applied before the next
          const Mesh_changes c =
              half == 0 ? mesh.refine_leaf(n) : mesh.coarsen_leaves({mesh.quadtree().node(n).first_child});
          const Triangulation_update_report r = link.update(mesh, c);
          ++updates;
          in_place += r.in_place;
          if (r.in_place) update_us.push_back(r.microseconds);
          if (r.in_place && r.pieces_split + r.pieces_joined > 0) {
            ++splits_or_joins;
            split_us.push_back(r.microseconds);
          }
        }
      }
      std::cout << "CGAL triangulation     full export " << export_ms << " ms; update from a change set: "
                << in_place << " of " << updates << " in place, median " << median(update_us) << " us; "
                << splits_or_joins << " of them split or joined boundary pieces, median " << median(split_us)
                << " us; is_valid " << (ct.is_valid() ? "true" : "FALSE") << "\n";
    }
    if (!cgal) return check.ok ? 0 : 1;

    // CGAL: Mesh_2 sized to about our vertex count, then refined again with
    // a finer size in a disk the size of one of our leaves.
    using namespace compare_with_cgal;
    const Cgal_input in = cgal_input(domain.rational_rings());
    const std::vector<Point> seeds = hole_seeds(in);
    const double size = std::sqrt(4 * in.area / (std::sqrt(3.0) * double(mesh.number_of_vertices()) * 2)) * 1.5;
    CDT cdt;
    build_cdt(cdt, in);
    t0 = Clock::now();
    CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(0.125, size), false);
    const double cgal_ms = ms_since(t0);
    std::vector<double> cgal_us;
    std::vector<CDT::Face_handle> faces;
    for (auto f : cdt.finite_face_handles())
      if (f->is_in_domain()) faces.push_back(f);
    const int cgal_ops = std::min(operations, 20);  // each re-run scans the whole mesh
    for (int k = 0; k < cgal_ops; ++k) {
      const CDT::Face_handle f = faces[rng() % faces.size()];
      const Point c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      t0 = Clock::now();
      CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Local_size_criteria(size, size / 2, c, size), false);
      cgal_us.push_back(ms_since(t0) * 1000);
      faces.clear();
      for (auto g : cdt.finite_face_handles())
        if (g->is_in_domain()) faces.push_back(g);
    }
    std::cout << "CGAL Mesh_2            " << cdt.number_of_vertices() << " vertices after the re-runs, first run "
              << cgal_ms << " ms\n"
              << "CGAL local re-run      median " << median(cgal_us) << " us over " << cgal_ops
              << " re-runs (finer size in a disk); no coarsening in CGAL\n"
              << "CGAL re-run / ours     " << median(cgal_us) / std::max(median(refine_us), 1e-9) << "x\n";
    return check.ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "bench-adapt: " << e.what() << "\n";
    return 1;
  }
}
