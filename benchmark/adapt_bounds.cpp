// bench-adapt-bounds: Lemma 3 and Theorem 2 (section 6.1) and their
// undeepening counterpart (section 6.2), measured on every in-domain leaf of
// each domain given: the leaf is deepened by one level on the tree as built
// (a rolled-back transaction, internal/adapt/propagation.h), the further
// deepenings are counted by level, the longest ripple chain and the farthest
// affected quad are recorded, then the leaf is undeepened and the merges
// counted. Prints one table per domain and a summary (Markdown).
//
//   build/bin/bench-adapt-bounds [--precision B] [--random-trees T] DOMAIN...
//
// --random-trees T adds T rows "square, random tree k": the unit square
// (one interior quad at the base level) refined by 300 random leaf splits
// with the balance ripple (fixed seeds), so that the ripple meets far more
// configurations of neighbour depths than the trees of real domains.
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/adapt/propagation.h>
#include <nonobtuse/io/read_domain.h>

#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <random>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

int main(int argc, char** argv) {
  using namespace nonobtuse;
  int precision = 16, random_trees = 0;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--precision" && i + 1 < argc) precision = std::atoi(argv[++i]);
    else if (a == "--random-trees" && i + 1 < argc) random_trees = std::atoi(argv[++i]);
    else files.push_back(a);
  }
  for (int k = 0; k < random_trees; ++k) files.push_back("square:" + std::to_string(k));
  if (files.empty()) {
    std::cerr << "usage: bench-adapt-bounds [--precision B] DOMAIN...\n";
    return 1;
  }
  std::cout << "| domain | leaves tried | two-edge (excluded) | max further deepenings at one level | at level d-k, k = | "
               "max in all | max chain / (d - d') | max gap (sides of the affected quad) | max merges at one level | "
               "undeepening restored the tree |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& f : files) {
    try {
      const bool square = f.rfind("square:", 0) == 0;
      const Polygonal_domain_2<> d = [&] {
        Domain_options o;
        if (square) {
          CGAL::Polygon_2<CGAL::Epeck> sq;
          for (auto [x, y] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) sq.push_back(CGAL::Epeck::Point_2(x, y));
          o.max_depth = 14;
          return Polygonal_domain_2<>(sq, o);
        }
        const Raw_domain raw = read_domain_file(f);
        bool dyadic = true;
        for (const auto& r : raw.rings)
          for (const auto& p : r.points) dyadic &= p.x.get_den() == 1 && p.y.get_den() == 1;
        if (!dyadic) o.precision = precision;
        return Polygonal_domain_2<>(raw, o);
      }();
      Quadtree_2 qt(d);
      if (square) {
        std::mt19937_64 rng(std::uint64_t(std::atoi(f.c_str() + 7)) * 7919 + 1);
        for (int split = 0; split < 300; ++split) {
          const std::vector<std::int32_t> leaves = qt.leaves();
          const std::int32_t n = leaves[rng() % leaves.size()];
          if (qt.node(n).cell().level < 12) qt.refine_leaf(n);
        }
      }
      std::size_t tried = 0, two_edge = 0, restored = 0, worst_total = 0, worst_level = 0, worst_merges = 0;
      int worst_k = 0;
      double worst_chain_ratio = 0;
      std::int64_t worst_gap = 0;
      for (std::int32_t n : qt.leaves()) {
        const Quad_node& q = qt.node(n);
        if (!q.in_domain() || q.cell().level >= qt.max_depth_limit()) continue;
        if (q.kind == Boundary_kind::two_edge_case) {
          ++two_edge;
          continue;
        }
        const internal::Propagation p = internal::measure_propagation(qt, n);
        ++tried;
        restored += p.restored;
        worst_total = std::max(worst_total, p.further);
        for (const auto& [level, count] : p.further_by_level)
          if (count > worst_level) worst_level = count, worst_k = p.depth - level;
        for (const auto& [level, chain] : p.chain_by_level)
          if (p.depth > level) worst_chain_ratio = std::max(worst_chain_ratio, double(chain) / double(p.depth - level));
        for (const auto& [level, gap] : p.gap_by_level) worst_gap = std::max(worst_gap, gap);
        for (const auto& [level, count] : p.merges_by_level) worst_merges = std::max(worst_merges, count);
      }
      std::string name = square ? "square, random tree " + f.substr(7) : f.substr(f.find_last_of('/') + 1);
      std::cout << "| " << name << " | " << tried << " | " << two_edge << " | " << worst_level << " | " << worst_k
                << " | " << worst_total << " | " << worst_chain_ratio << " | " << worst_gap << " | " << worst_merges
                << " | " << restored << " of " << tried << " |\n";
    } catch (const std::exception& e) {
      std::cerr << f << ": " << e.what() << "\n";
    }
  }
  return 0;
}
