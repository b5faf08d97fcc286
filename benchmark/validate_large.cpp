// Time of validate_rings on large valid input: a star (short sweep status) and
// a comb with horizontal teeth (every sweep line crosses all teeth), 100k and
// 1M vertices, and 10^4 small holes (the nesting must not be O(n * rings)).
// CGAL::is_simple_2 (also a sweep, Epick, exact here since the coordinates are
// integers below 2^53) on the single rings is printed as a reference.
#include <nonobtuse/internal/input/validate_rings.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

using nonobtuse::Grid_point;
using Rings = std::vector<std::vector<Grid_point>>;

namespace {

std::vector<Grid_point> star(std::int64_t n) {
  const double c = std::ldexp(1.0, 40), r = std::ldexp(1.0, 39), pi = std::acos(-1.0);
  std::vector<Grid_point> p;
  for (std::int64_t k = 0; k < n; ++k) {
    const double rad = k % 2 == 0 ? r : r / 2, a = 2 * pi * double(k) / double(n);
    p.push_back({std::llround(c + rad * std::cos(a)), std::llround(c + rad * std::sin(a))});
  }
  return p;
}

std::vector<Grid_point> horizontal_comb(std::int64_t n) {
  std::vector<Grid_point> p;
  const std::int64_t teeth = n / 4;
  for (std::int64_t k = 0; k < teeth; ++k) {
    p.push_back({k == 0 ? 0 : 1, 2 * k});
    p.push_back({1000000, 2 * k});
    p.push_back({1000000, 2 * k + 1});
    p.push_back({k + 1 == teeth ? 0 : 1, 2 * k + 1});
  }
  return p;
}

Rings square_holes(int k) {
  Rings r;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      r.push_back({{3 * i + 1, 3 * j + 1}, {3 * i + 1, 3 * j + 2}, {3 * i + 2, 3 * j + 2}, {3 * i + 2, 3 * j + 1}});
  r.push_back({{0, 0}, {3 * k, 0}, {3 * k, 3 * k}, {0, 3 * k}});
  return r;
}

template <class F>
double milliseconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string describe(std::size_t r, std::size_t v) { return "vertex " + std::to_string(v) + " of ring " + std::to_string(r); }

void run(const char* name, const Rings& rings) {
  std::size_t n = 0;
  for (const auto& ring : rings) n += ring.size();
  nonobtuse::internal::Ring_nesting nesting;
  const double ms = milliseconds([&] { nesting = nonobtuse::internal::validate_rings(rings, describe); });
  std::printf("%-22s %8zu vertices %6zu rings  validate_rings %9.1f ms", name, n, rings.size(), ms);
  if (rings.size() == 1) {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    std::vector<K::Point_2> pts;
    pts.reserve(n);
    for (const Grid_point p : rings[0]) pts.emplace_back(double(p.x), double(p.y));
    bool simple = false;
    const double cgal = milliseconds([&] { simple = CGAL::is_simple_2(pts.begin(), pts.end(), K()); });
    std::printf("   CGAL::is_simple_2 %9.1f ms (%s, ratio %.2f)", cgal, simple ? "simple" : "NOT simple", ms / cgal);
  }
  std::printf("\n");
}

}  // namespace

int main() {
  for (std::int64_t n : {100000, 1000000}) {
    const std::string k = n == 100000 ? "100k" : "1M";
    run(("star " + k).c_str(), Rings{star(n)});
    run(("horizontal comb " + k).c_str(), Rings{horizontal_comb(n)});
  }
  run("10^4 square holes", square_holes(100));
  run("10^6 square holes", square_holes(1000));
  return 0;
}
