// speed-table: our default run (every leaf and the whole mesh checked
// exactly) against CGAL's refine_Delaunay_mesh_2 (Epick) sized to our vertex
// count, on every shared domain that gives 100k triangles or more.
//
//   speed-table [--slow] [--runs N] [--threads N] [--min-triangles N] [--steps N] [DOMAIN...]
//
// DOMAIN: a .poly/.wkt path or a name of the shared domains folder; default:
// the shared domain table (test/support/domain_table.h) at its precisions,
// without p2t_debug2 (20M triangles, minutes) unless --slow. Domains whose
// first run gives fewer than --min-triangles triangles (default 100000) are
// dropped from the table.
//
// Every run, ours and CGAL's, is a forked child that reads the domain
// itself, so the peak resident size (VmHWM of /proc/self/status) of one run
// does not mix with another's or with the parent's. Printed values are
// medians over --runs runs (default 3). Ours: wall time of the
// Quadtree_mesher_2 constructor (measured around it: statistics and verify
// overlap on more than one thread, so the stages do not add up to it),
// split by stage (Mesher_visitor), and the wall time of statistics and
// verify together (Mesh_statistics::verify_and_statistics_ms); reading and
// snapping the domain are outside it, as for CGAL, whose time is the CDT
// with the constraints plus the mesher call (compare_with_cgal.h). The size
// bound is searched once (compare_with_cgal.h's bracketing and bisection),
// then CGAL runs --runs times with it.
#include "compare_with_cgal.h"

#include <nonobtuse/Mesher_visitor.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using compare_with_cgal::base_name;

/// Peak resident set size of this process, bytes (VmHWM).
double peak_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::atof(line.c_str() + 6);
  return 0;
}

/// Runs f in a forked child and returns what it computed (a few doubles).
std::vector<double> in_child(const std::function<std::vector<double>()>& f) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("pipe failed");
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fd[0]);
    int code = 0;
    try {
      const std::vector<double> v = f();
      const std::size_t n = v.size();
      if (write(fd[1], &n, sizeof n) != ssize_t(sizeof n) ||
          write(fd[1], v.data(), n * sizeof(double)) != ssize_t(n * sizeof(double)))
        code = 3;
    } catch (const std::exception& e) {
      std::cerr << "speed-table: " << e.what() << "\n";
      code = 2;
    }
    close(fd[1]);
    _exit(code);
  }
  close(fd[1]);
  std::size_t n = 0;
  std::vector<double> v;
  if (read(fd[0], &n, sizeof n) == ssize_t(sizeof n) && n < 1000) {
    v.resize(n);
    std::size_t got = 0;
    while (got < n * sizeof(double)) {
      const ssize_t r = read(fd[0], reinterpret_cast<char*>(v.data()) + got, n * sizeof(double) - got);
      if (r <= 0) break;
      got += std::size_t(r);
    }
    if (got != n * sizeof(double)) v.clear();
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || v.empty())
    throw std::runtime_error("a benchmark child failed (status " + std::to_string(status) + ")");
  return v;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

/// Stage wall times, from the mesher's visitor.
class Stage_times : public nonobtuse::Mesher_visitor {
 public:
  void stage_end(nonobtuse::Mesher_stage s, double ms, const std::string&) override { ms_[int(s)] += ms; }
  double operator[](nonobtuse::Mesher_stage s) const { return ms_[int(s)]; }

 private:
  double ms_[5] = {0, 0, 0, 0, 0};
};

nonobtuse::Polygonal_domain_2<> load(const std::string& path) {
  const nonobtuse::Raw_domain raw = nonobtuse::read_domain_file(path);
  nonobtuse::Domain_options o;
  const int precision = compare_with_cgal::precision_for(path, raw);
  if (precision > 0) o.precision = precision;
  return nonobtuse::Polygonal_domain_2<>(raw, o);
}

// Fields of one run of ours.
enum { q_ms, t_ms, a_ms, s_ms, v_ms, vs_ms, total_ms, triangles, vertices, peak, threads, fields };

std::vector<double> run_ours(const std::string& path, int nthreads) {
  using namespace nonobtuse;
  const Polygonal_domain_2<> domain = load(path);
  Stage_times times;
  Mesher_options mo;  // verify on: the default run, every leaf and the whole mesh checked exactly
  mo.threads = nthreads;
  mo.keep_quadtree = false;  // as nonobtuse-mesh without --svg: the tree is freed before the check
  mo.visitor = &times;
  const auto t0 = std::chrono::steady_clock::now();
  const Quadtree_mesher_2<> mesher(domain, mo);
  const double ms = compare_with_cgal::ms_since(t0);
  std::vector<double> v(fields);
  v[q_ms] = times[Mesher_stage::quadtree];
  v[t_ms] = times[Mesher_stage::triangulate];
  v[a_ms] = times[Mesher_stage::assemble];
  v[s_ms] = times[Mesher_stage::statistics];
  v[v_ms] = times[Mesher_stage::verify];
  v[vs_ms] = mesher.statistics().verify_and_statistics_ms;  // (the two overlap on more than one thread)
  v[total_ms] = ms;
  v[triangles] = double(mesher.mesh().number_of_triangles());
  v[vertices] = double(mesher.mesh().number_of_vertices());
  v[peak] = peak_bytes();
  v[threads] = mesher.statistics().threads;
  return v;
}

/// CGAL sized to `target` vertices: {size bound, ms, vertices, peak bytes}.
std::vector<double> run_cgal(const std::string& path, std::size_t target, double size, int steps) {
  using namespace compare_with_cgal;
  const nonobtuse::Polygonal_domain_2<> domain = load(path);
  const Cgal_input in = cgal_input(domain.rational_rings());
  const std::vector<Point> seeds = hole_seeds(in);
  if (size > 0) {
    double ms = 0;
    const Cgal_mesh m = compare_with_cgal::run_cgal(in, Cgal_method::mesh_2, seeds, size, ms);
    return {size, ms, double(m.vertices.size()), peak_bytes()};
  }
  const Sized_run r = sized_mesh_2(in, seeds, target, steps, [&](const std::string& s) {
    std::cerr << "  " << base_name(path) << ": cgal " << s << std::endl;
  });
  return {r.size, r.ms, double(r.m.vertices.size()), peak_bytes()};
}

bool exists(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

int usage(const char* argv0) {
  std::cerr << "usage: " << argv0
            << " [--slow] [--runs N] [--threads N] [--min-triangles N] [--steps N] [DOMAIN...]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  bool slow = false;
  int runs = 3, nthreads = 0, steps = 6;
  double min_triangles = 100000;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--slow") slow = true;
    else if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--threads" && i + 1 < argc) nthreads = std::atoi(argv[++i]);
    else if (a == "--min-triangles" && i + 1 < argc) min_triangles = std::atof(argv[++i]);
    else if (a == "--steps" && i + 1 < argc) steps = std::atoi(argv[++i]);
    else if (a == "-h" || a == "--help") return usage(argv[0]), 0;
    else if (!a.empty() && a[0] == '-') return usage(argv[0]);
    else args.push_back(a);
  }
  const std::string dir = nonobtuse::test::shared_dir() + "/domains";
  std::vector<std::string> paths;
  if (args.empty()) {
    for (const auto& e : compare_with_cgal::domain_table())
      if (slow || base_name(e.file) != "p2t_debug2") paths.push_back(dir + "/" + e.file);
  }
  for (const std::string& a : args) paths.push_back(exists(a) ? a : dir + "/" + a + ".poly");

  struct Row {
    std::string name;
    std::vector<double> ours;  // medians
    double cgal_ms = 0, cgal_vertices = 0, cgal_peak = 0, size = 0;
  };
  std::vector<Row> rows;
  try {
    for (const std::string& path : paths) {
      const std::string name = base_name(path);
      std::vector<std::vector<double>> ours{in_child([&] { return run_ours(path, nthreads); })};
      if (ours[0][triangles] < min_triangles) {
        std::cerr << "  " << name << ": " << std::size_t(ours[0][triangles]) << " triangles, below "
                  << std::size_t(min_triangles) << ": not in the table\n";
        continue;
      }
      for (int r = 1; r < runs; ++r) ours.push_back(in_child([&] { return run_ours(path, nthreads); }));
      Row row;
      row.name = name;
      for (int f = 0; f < fields; ++f) {
        std::vector<double> col;
        for (const auto& o : ours) col.push_back(o[std::size_t(f)]);
        row.ours.push_back(median(col));
      }
      std::cerr << "  " << name << ": ours " << std::size_t(row.ours[triangles]) << " triangles, "
                << long(row.ours[total_ms]) << " ms (median of " << runs << ")" << std::endl;
      const std::size_t target = std::size_t(row.ours[vertices]);
      const std::vector<double> first = in_child([&] { return run_cgal(path, target, 0, steps); });
      std::vector<double> ms{first[1]}, peaks{first[3]};
      for (int r = 1; r < runs; ++r) {
        const std::vector<double> c = in_child([&] { return run_cgal(path, target, first[0], steps); });
        ms.push_back(c[1]);
        peaks.push_back(c[3]);
      }
      row.size = first[0];
      row.cgal_ms = median(ms);
      row.cgal_vertices = first[2];
      row.cgal_peak = median(peaks);
      std::cerr << "  " << name << ": cgal " << std::size_t(row.cgal_vertices) << " vertices, " << long(row.cgal_ms)
                << " ms" << std::endl;
      rows.push_back(row);
    }
  } catch (const std::exception& e) {
    std::cerr << "speed-table: " << e.what() << "\n";
    return 1;
  }

  const std::vector<std::string> head = {"domain",      "triangles", "threads", "quadtree", "triangulate",
                                         "assemble",    "statistics", "verify", "stats+verify", "ours_ms", "cgal_ms",
                                         "cgal/ours",   "peak_MB",   "B/tri",   "cgal_vertices", "cgal_peak_MB"};
  std::vector<std::vector<std::string>> cells{head};
  for (const Row& r : rows) {
    const auto& o = r.ours;
    cells.push_back({r.name, std::to_string(std::size_t(o[triangles])), std::to_string(int(o[threads])),
                     fixed(o[q_ms], 0), fixed(o[t_ms], 0), fixed(o[a_ms], 0), fixed(o[s_ms], 0), fixed(o[v_ms], 0),
                     fixed(o[vs_ms], 0), fixed(o[total_ms], 0), fixed(r.cgal_ms, 0), fixed(r.cgal_ms / std::max(o[total_ms], 1e-9), 2),
                     fixed(o[peak] / 1048576.0, 0), fixed(o[peak] / std::max(o[triangles], 1.0), 0),
                     std::to_string(std::size_t(r.cgal_vertices)), fixed(r.cgal_peak / 1048576.0, 0)});
  }
  std::vector<std::size_t> w(head.size(), 0);
  for (const auto& line : cells)
    for (std::size_t i = 0; i < line.size(); ++i) w[i] = std::max(w[i], line[i].size());
  std::cout << "median of " << runs << " run(s); ms are wall times; ours = verify on (every leaf and the whole mesh "
               "checked exactly); statistics and verify run at the same time on 2+ threads: stats+verify is their wall "
               "time together, ours_ms the whole constructor's (not a sum of stages); cgal = refine_Delaunay_mesh_2 "
               "(Epick) sized to our vertex count; cgal/ours > 1: we are faster\n";
  for (const auto& line : cells) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (i == 0) std::cout << std::left << std::setw(int(w[i])) << line[i];
      else std::cout << std::right << std::setw(int(w[i])) << line[i];
      std::cout << (i + 1 < line.size() ? "  " : "\n");
    }
  }
  return 0;
}
