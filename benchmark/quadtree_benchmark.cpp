// bench-quadtree: the balanced quadtree's build rate (paper sections 3 and
// 4), beside p4est's 1.5-3 M quadrants per second per core.
//
//   build/bin/bench-quadtree [--runs N] [--max-depth D] [--threads T] DOMAIN[:PRECISION]...
//
// --threads T builds on T threads (default 1; 0: one per hardware thread);
// the tree, and so its fingerprint, is the same for every T.
//
// For each domain (a .poly or WKT file, optionally ":B" to snap to 2^-B of
// the root side) the quadtree is built N times (default 3) from the
// validated domain; the run of median CPU time is printed: leaves, nodes, ms for the
// vertex/edge conditions (with the exterior classification of every new
// child), the balance ripple, and the exterior classification alone
// (re-run as the build does it on every non-boundary child of a boundary
// quad, timed apart; `walks` counts the children whose class the build
// took from Theorem 1's border walk),
// the constructor's CPU time (the process's clock, all its threads: the wall
// times count other processes on a loaded machine), leaves per second of build plus
// balance by wall and by CPU time, bytes per leaf (node array plus the
// nodes' edge lists), and the tree's fingerprint (internal/quadtree/
// tree_fingerprint.h: equal before and after a change of the build means the
// same nodes with the same classes).
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/quadtree/tree_fingerprint.h>
#include <nonobtuse/io/read_domain.h>

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace nonobtuse;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct Run {
  double build_ms = 0, balance_ms = 0, exterior_ms = 0, cpu_ms = 0;
};

/// The process's CPU time, ms (all threads, the build's helpers included):
/// on a loaded machine the wall time also counts the time other processes
/// had the cores.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

/// Time of the exterior classification alone, as the build decides it for
/// every child of a boundary quad that no edge enters
/// (internal::untouched_child_class: an edge touching it, a non-boundary
/// sibling across a side, its anchor's class read from the tree, Theorem 1's
/// walk; on the finished tree, which may know more corners than the build
/// did). Returns a checksum too, so the work is not optimised away.
double exterior_ms(const Quadtree_2& qt, std::size_t& checksum, std::size_t& walks) {
  const Clock::time_point t = Clock::now();
  const auto node_of = [&qt](std::int32_t id) -> const Quad_node& { return qt.node(id); };
  for (std::size_t i = 1; i < qt.number_of_nodes(); ++i) {
    const Quad_node& q = qt.node(std::int32_t(i));
    if (q.freed || q.parent < 0) continue;
    const Quad_node& p = qt.node(q.parent);
    if (p.cls != Quad_class::boundary || q.cls == Quad_class::boundary) continue;
    const std::int32_t touching = q.edges.empty() ? -1 : q.edges[0];
    checksum += std::size_t(internal::untouched_child_class(qt.domain(), node_of, q.parent, q.cell(), touching, walks));
  }
  return ms_since(t);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3, max_depth = -1, threads = 1;
  std::vector<std::string> specs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--max-depth" && i + 1 < argc) max_depth = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (a == "--help") {
      std::cout << "usage: bench-quadtree [--runs N] [--max-depth D] [--threads T] DOMAIN[:PRECISION]...\n";
      return 0;
    } else specs.push_back(a);
  }
  if (specs.empty()) {
    std::cerr << "bench-quadtree: no domain given (try --help)\n";
    return 2;
  }
  std::printf("run of median CPU time of %d, %d thread(s) (0: one per hardware thread); p4est 2.2: 1.5-3 M "
              "quadrants/s/core\n",
              runs, threads);
  std::printf("%-26s %9s %9s %8s %10s %8s %8s %8s %10s %10s %7s %8s %16s\n", "domain", "leaves", "nodes", "cond_ms",
              "balance_ms", "exter_ms", "total_ms", "cpu_ms", "leaves/s", "leaves/cpu-s", "B/leaf", "walks",
              "fingerprint");
  for (const std::string& spec : specs) {
    std::string file = spec;
    Domain_options opt;
    const std::size_t colon = spec.rfind(':');
    if (colon != std::string::npos && colon + 1 < spec.size() &&
        spec.find_first_not_of("0123456789", colon + 1) == std::string::npos) {
      file = spec.substr(0, colon);
      opt.precision = std::atoi(spec.c_str() + colon + 1);
    }
    if (max_depth >= 0) opt.max_depth = max_depth;
    try {
      const Polygonal_domain_2<> domain(read_domain_file(file), opt);
      std::vector<Run> r;
      std::size_t leaves = 0, nodes = 0, bytes = 0, checksum = 0, walks = 0;
      std::uint64_t fingerprint = 0;
      for (int k = 0; k < runs; ++k) {
        const double c0 = process_cpu_ms();
        const Quadtree_2 qt(domain, Resource_limits{}, threads);
        Run x;
        x.cpu_ms = process_cpu_ms() - c0;
        x.build_ms = qt.statistics().build_ms;
        x.balance_ms = qt.statistics().balance_ms;
        std::size_t rerun_walks = 0;
        x.exterior_ms = exterior_ms(qt, checksum, rerun_walks);
        walks = qt.statistics().border_walks;
        r.push_back(x);
        leaves = qt.statistics().leaves;
        nodes = qt.number_of_nodes();
        bytes = qt.memory_bytes();
        fingerprint = internal::tree_fingerprint(qt);
      }
      std::sort(r.begin(), r.end(), [](const Run& a, const Run& b) { return a.cpu_ms < b.cpu_ms; });
      const Run& m = r[r.size() / 2];
      const double total = m.build_ms + m.balance_ms;
      std::string name = spec.substr(spec.find_last_of('/') + 1);
      std::printf("%-26s %9zu %9zu %8.1f %10.1f %8.1f %8.1f %8.1f %10.0f %10.0f %7.1f %8zu %016" PRIx64 "\n",
                  name.c_str(), leaves, nodes, m.build_ms, m.balance_ms, m.exterior_ms, total, m.cpu_ms,
                  total > 0 ? double(leaves) / total * 1000 : 0, m.cpu_ms > 0 ? double(leaves) / m.cpu_ms * 1000 : 0,
                  double(bytes) / double(leaves), walks, fingerprint);
      if (checksum == std::size_t(-1)) std::printf("\n");
    } catch (const std::exception& e) { std::printf("%-28s error: %s\n", spec.c_str(), e.what()); }
  }
}
