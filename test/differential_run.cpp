// The randomised differential run of issue 10: random valid domains
// (support/random_domains.h) in five families, each meshed and checked
// exactly, and compared with what other paths give for the same domain:
//   - the mesher's own checks (every leaf, the whole mesh; verify on);
//   - the independent quadtree checker (support/quadtree_checks.h: vertex,
//     edge and balance conditions by brute force, leaves tile the root);
//   - the mesh written as exact OFF, read back, and checked against the
//     domain read back from the saved .poly (writers, readers, checker);
//   - the same mesh, byte for byte, from Simple_cartesian<Gmpq> instead of
//     Epeck, and from two threads instead of one.
// Families, by seed modulo 5: default generator; acute (spikes and angles
// down to about 1 degree); fine grid (2^10..2^14: near-collinear vertices,
// vertices one grid step from an edge); many holes and islands; coarse grid
// (2^4..2^5 with denominators up to 2^10: edges through quad corners and
// midpoints). A failure is saved as DIR/seed_<seed>.poly (the domain,
// exact, with hole points) and a line in DIR/failures.txt; the run goes on.
//   test_differential --seeds N [--first S] [--out DIR]     exit 1 if any failed
#include "support/quadtree_checks.h"
#include "support/random_domains.h"

#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/mesh/check_mesh.h>
#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/io/read_eoff.h>
#include <nonobtuse/io/write_off.h>
#include <nonobtuse/io/write_poly.h>

#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

using namespace nonobtuse;

namespace {

const char* const family_names[] = {"default", "acute", "fine-grid", "many-holes", "coarse-grid"};

test::Random_domain_options family_options(std::uint64_t seed) {
  test::Random_domain_options o;
  switch (seed % 5) {
    case 1:  // acute angles: tangent down to 1/60 (about 0.95 degrees), spikes on most rings
      o.min_angle_cot = 60;
      o.spike_percent = 90;
      break;
    case 2:  // fine grid: clearance of one step on 2^10..2^14
      o.min_grid_bits = 10;
      o.max_grid_bits = 14;
      o.collinear_percent = 80;
      break;
    case 3:  // holes and islands
      o.max_holes = 8;
      o.max_vertices = 80;
      o.island_percent = 50;
      o.multi_polygon_percent = 40;
      break;
    case 4:  // coarse grid, fine denominators: vertices on quad corners and midpoints of big quads
      o.min_grid_bits = 4;
      o.max_grid_bits = 5;
      o.max_denominator_bits = 10;
      break;
    default:
      break;
  }
  return o;
}

/// A point strictly inside ring r's region (outside every ring nested in it):
/// the lowest vertex v of the ring is convex; if no other vertex lies in the
/// closed triangle (a, v, b) of its neighbours, that triangle's centroid,
/// else the midpoint of v and the vertex in it closest to v across ab (a
/// diagonal, which no edge crosses).
Rational_point point_inside(const std::vector<std::vector<Rational_point>>& rings, std::size_t r) {
  const std::vector<Rational_point>& ring = rings[r];
  const std::size_t n = ring.size();
  std::size_t i = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (ring[k].y < ring[i].y || (ring[k].y == ring[i].y && ring[k].x < ring[i].x)) i = k;
  const Rational_point &a = ring[(i + n - 1) % n], &v = ring[i], &b = ring[(i + 1) % n];
  // -> Rational: gmpxx expression templates would dangle once the lambda returns.
  auto cross = [](const Rational_point& p, const Rational_point& q, const Rational_point& s) -> Rational {
    return (q.x - p.x) * (s.y - p.y) - (q.y - p.y) * (s.x - p.x);
  };
  const int turn = cross(a, v, b) > 0 ? 1 : -1;  // the triangle's orientation
  const Rational_point* best = nullptr;
  Rational best_depth;
  for (const auto& other : rings)
    for (const Rational_point& q : other) {
      if (&q == &a || &q == &v || &q == &b) continue;
      const bool in = cross(a, v, q) * turn >= 0 && cross(v, b, q) * turn >= 0 && cross(b, a, q) * turn >= 0;
      if (!in) continue;
      const Rational depth = cross(b, a, q) * turn;  // distance from ab, scaled: largest is closest to v
      if (!best || depth > best_depth) best = &q, best_depth = depth;
    }
  if (!best) return {(a.x + v.x + b.x) / 3, (a.y + v.y + b.y) / 3};
  return {(v.x + best->x) / 2, (v.y + best->y) / 2};
}

void save_domain(const Polygonal_domain_2<>& d, const std::string& path, const std::string& comment) {
  std::vector<Rational_point> holes;
  const auto rings = d.rational_rings();
  for (std::size_t r = 0; r < rings.size(); ++r)
    if (d.grid().rings[r].is_hole) holes.push_back(point_inside(rings, r));
  std::ofstream os(path);
  write_poly(os, rings, holes, {comment});
}

/// Everything for one seed; returns "" or what failed.
std::string run_one(std::uint64_t seed, const std::string& dir, std::size_t& triangles) {
  const Raw_domain raw = test::random_domain(seed, family_options(seed));
  const Polygonal_domain_2<> domain(raw);
  const std::string saved = dir + "/current.poly";
  save_domain(domain, saved, "differential run seed " + std::to_string(seed));

  Mesher_options one;
  one.threads = 1;
  const Quadtree_mesher_2<> mesher(domain, one);
  const Exact_mesh_2& mesh = mesher.mesh();
  triangles += mesh.triangles.size();
  if (mesher.statistics().fallbacks != 0)
    return std::to_string(mesher.statistics().fallbacks) + " fallback deepening(s)";

  const test::Quadtree_check_result q = test::check_quadtree(Quadtree_2(domain));
  if (!q.ok) return "quadtree check: " + q.why;

  // Written, read back, checked against the saved domain read back.
  std::stringstream eoff;
  write_eoff(eoff, mesh);
  const Exact_mesh_2 back = read_eoff(eoff, "mesh");
  const Polygonal_domain_2<> reread(read_domain_file(saved));
  if (reread.rational_rings() != domain.rational_rings()) return "the saved .poly reads back as another domain";
  const Mesh_check_result c = check_mesh(back, reread.rational_rings());
  if (!c.ok) return "exact check of the mesh read back: " + c.why;
  if (back.vertices != mesh.vertices || back.triangles != mesh.triangles)
    return "exact OFF round trip changed the mesh";

  Mesher_options two;
  two.threads = 2;
  const Quadtree_mesher_2<> parallel(domain, two);
  if (parallel.mesh().vertices != mesh.vertices || parallel.mesh().triangles != mesh.triangles)
    return "two threads give another mesh";
  using SC = CGAL::Simple_cartesian<CGAL::Gmpq>;
  const Polygonal_domain_2<SC> other_kernel(raw);
  const Quadtree_mesher_2<SC> sc(other_kernel, one);
  if (sc.mesh().vertices != mesh.vertices || sc.mesh().triangles != mesh.triangles)
    return "Simple_cartesian<Gmpq> gives another mesh";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t first = 0, seeds = 100;
  std::string dir = "differential";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seeds") seeds = std::strtoull(argv[i + 1], nullptr, 10);
    else if (a == "--first") first = std::strtoull(argv[i + 1], nullptr, 10);
    else if (a == "--out") dir = argv[i + 1];
    else {
      std::cerr << "usage: test_differential --seeds N [--first S] [--out DIR]\n";
      return 2;
    }
  }
  if (std::system(("mkdir -p '" + dir + "'").c_str()) != 0) return 2;
  std::ofstream failures(dir + "/failures.txt");
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t failed = 0, triangles = 0, per_family[5] = {0, 0, 0, 0, 0};
  for (std::uint64_t seed = first; seed < first + seeds; ++seed) {
    std::string why;
    try {
      why = run_one(seed, dir, triangles);
    } catch (const std::exception& e) { why = std::string("threw: ") + e.what(); }
    ++per_family[seed % 5];
    if (!why.empty()) {
      ++failed;
      const std::string line = "seed " + std::to_string(seed) + " (" + family_names[seed % 5] + "): " + why;
      failures << line << "\n" << std::flush;
      std::cout << "FAIL " << line << "\n" << std::flush;
      try {
        save_domain(Polygonal_domain_2<>(test::random_domain(seed, family_options(seed))),
                    dir + "/seed_" + std::to_string(seed) + ".poly", line);
      } catch (const std::exception& e) {  // not even a valid domain: keep the generator's description
        std::ofstream(dir + "/seed_" + std::to_string(seed) + ".txt")
            << test::describe(test::random_domain(seed, family_options(seed))) << "\n"
            << e.what() << "\n";
      }
    }
    if ((seed - first + 1) % 500 == 0)
      std::cout << "  " << seed - first + 1 << " domains, " << failed << " failed, " << triangles << " triangles, "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n"
                << std::flush;
  }
  std::remove((dir + "/current.poly").c_str());
  std::cout << "differential run: seeds " << first << ".." << first + seeds - 1 << ", " << seeds << " domains (";
  for (int f = 0; f < 5; ++f) std::cout << (f ? ", " : "") << family_names[f] << " " << per_family[f];
  std::cout << "), " << triangles << " triangles checked exactly, " << failed << " failed ("
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s)\n";
  return failed == 0 ? 0 : 1;
}
