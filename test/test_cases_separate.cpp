// Section 5.4: a leaf crossed by two input edges whose domain sides do not
// meet inside it. The dispatcher (internal/cases/leaf_dispatch.h,
// triangulate_leaf) triangulates each chord's closed side as a one-edge leaf,
// with the required midpoints restricted to that side. Exhaustively, over
// every pair of chords with endpoints at the half-unit points of the 2x2
// frame's border (corners and midpoints included) whose domain sides are
// disjoint, and every set of required midpoints: each piece is an exact
// non-obtuse tiling of its side, the two pieces together tile the domain in
// the leaf (their boundary chains are exactly the two sides' borders, so the
// union has neither gap nor overlap), and every required midpoint on the
// domain's border is a vertex of the union.
#include <nonobtuse/internal/cases/leaf_dispatch.h>

#include <catch2/catch.hpp>

#include "support/case_tests.h"

#include <map>
#include <set>

using namespace nonobtuse;
using namespace nonobtuse::internal::cases;

// The cases' number type, where it hides GMP's (support/case_tests.h).
namespace case_tests {

namespace {

/// A chord crosses the open square: its midpoint is strictly inside.
bool proper_chord(const Point& a, const Point& b) {
  const Rational mx = (a.x + b.x) / 2, my = (a.y + b.y) / 2;
  return mx > 0 && mx < 2 && my > 0 && my < 2;
}

/// The square's corners and the chord's endpoints that bound its closed left side.
std::vector<Point> side_vertices(const Point& e1, const Point& e2) {
  std::vector<Point> v{e1, e2};
  for (const Point& c : {c1(), c2(), c3(), c4()})
    if (internal::orientation(e1, e2, c) > 0) v.push_back(c);
  return v;
}

/// The closed left sides of two chords have disjoint interiors (both convex:
/// one lies in the other chord's closed right half-plane).
bool separate(const Point& a1, const Point& a2, const Point& b1, const Point& b2) {
  for (const Point& v : side_vertices(a1, a2))
    if (internal::orientation(b1, b2, v) > 0) return false;
  return true;
}

}  // namespace

TEST_CASE("5.4 two edges with separate domain sides: exhaustive over half-unit chords and all midpoint sets",
          "[cases][5.4]") {
  std::vector<Point> border;
  for (int i = 0; i < 16; ++i) border.push_back(border_point(ratio(i, 2)));
  std::vector<std::pair<Point, Point>> chords;
  for (const Point& a : border)
    for (const Point& b : border)
      if (!(a == b) && proper_chord(a, b)) chords.push_back({a, b});
  std::size_t pairs = 0, leaves = 0, failures = 0, midpoints_checked = 0;
  std::map<std::string, std::size_t> names;
  std::string first_failure;
  for (std::size_t i = 0; i < chords.size(); ++i)
    for (std::size_t j = i + 1; j < chords.size(); ++j) {
      const auto& [a1, a2] = chords[i];
      const auto& [b1, b2] = chords[j];
      // One segment in both directions is not two input edges.
      if ((a1 == b2 && a2 == b1) || !separate(a1, a2, b1, b2)) continue;
      ++pairs;
      for (int mask = 0; mask < 16; ++mask) {
        ++leaves;
        std::vector<Exact_triangle> all;
        std::vector<Boundary_segment> border_of_domain;
        std::string name, why;
        for (const auto& [e1, e2] : {chords[i], chords[j]}) {
          const One_edge_leaf leaf = one_edge_leaf(e1, e2, mask);
          const Case_result r = triangulate_one_edge(leaf);
          const Tiling_result v = check_case(leaf, r);
          if (!v.ok && why.empty()) why = v.why;
          name += (name.empty() ? "" : "+") + r.name;
          all.insert(all.end(), r.triangles.begin(), r.triangles.end());
          const auto b = region_boundary(leaf);
          border_of_domain.insert(border_of_domain.end(), b.begin(), b.end());
        }
        if (why.empty()) {
          const Tiling_result u = internal::check_tiling(all, border_of_domain);
          if (!u.ok) why = "the union: " + u.why;
        }
        // A required midpoint on the domain's border (on either closed side) is a vertex.
        std::set<std::pair<Rational, Rational>> vertices;
        for (const auto& t : all)
          for (const auto& p : t.v) vertices.insert({p.x, p.y});
        for (int m = 0; m < 4 && why.empty(); ++m) {
          if (!((mask >> m) & 1)) continue;
          const Point q = midpoint(m);
          if (internal::orientation(a1, a2, q) < 0 && internal::orientation(b1, b2, q) < 0) continue;  // outside the domain
          ++midpoints_checked;
          if (!vertices.count({q.x, q.y})) why = "required midpoint " + to_string(q) + " is not a vertex";
        }
        ++names[name];
        if (!why.empty() && failures++ == 0)
          first_failure = "chords " + to_string(a1) + "->" + to_string(a2) + ", " + to_string(b1) + "->" +
                          to_string(b2) + ", midpoints " + std::to_string(mask) + ": " + why;
      }
    }
  INFO(first_failure);
  CHECK(failures == 0);
  // The sweep is not empty and reaches the families in pairs: both sides of
  // separate corners, strips across opposite sides, a corner beside a strip.
  CHECK(pairs > 100);
  CHECK(midpoints_checked > 1000);
  bool adjacent_pair = false, opposite_pair = false;
  for (const auto& [n, count] : names) {
    adjacent_pair |= n.rfind("BL", 0) == 0 && n.find("+BL") != std::string::npos;
    opposite_pair |= (n.rfind("BA", 0) == 0 || n.rfind("BB", 0) == 0) &&
                     (n.find("+BA") != std::string::npos || n.find("+BB") != std::string::npos);
  }
  CHECK(adjacent_pair);
  CHECK(opposite_pair);
  WARN(pairs << " separate chord pairs, " << leaves << " leaves, " << names.size() << " case pairs, "
             << midpoints_checked << " required midpoints on the domain's border checked");
}

}  // namespace case_tests
