// Towards a proved O(n) count for 5.5.1* (issue 11; doc/cases_two_edge.md,
// "Towards a proved count (branch issue11linear3)"): the projection lemma,
// which every non-obtuse triangulation of a two-edge wedge obeys whatever fill
// made it, its sharpness (the two-triangle strip between single-edge columns
// of the frame of c2e2 exists exactly where the lemma allows it), and the
// smallest leaf on which the block reduction of the earlier attempts needs a
// vertex on a block column. Every mesh is checked exactly (check_case) before
// the lemma is asserted on it. Default run, about a second.
#include <nonobtuse/internal/cases/two_edge.h>

#include <catch2/catch.hpp>

#include "support/case_tests.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

using namespace nonobtuse;
using namespace nonobtuse::internal;
using namespace nonobtuse::internal::cases;

namespace case_tests {
namespace {

/// Z projects onto the line V A (from V) no further than A: (Z - V).(A - V) <= |A - V|^2.
bool projects_within(const Point& V, const Point& A, const Point& Z) {
  const Rational ax = A.x - V.x, ay = A.y - V.y;
  return (Z.x - V.x) * ax + (Z.y - V.y) * ay <= ax * ax + ay * ay;
}

/// A 5.5.1 leaf whose bottom points lie at distances `d` (each in (0, x2 - x1),
/// distinct) from e2 (`from_e2`) or from e1.
Two_edge_leaf leaf_at_distances(const Rational& x1, const Rational& x2, const std::vector<Rational>& d, bool from_e2) {
  Two_edge_leaf leaf;
  leaf.e1 = pt(x1, Rational(0));
  leaf.e2 = pt(x2, Rational(0));
  for (const Rational& di : d) leaf.side_points.push_back(pt(from_e2 ? x2 - di : x1 + di, Rational(0)));
  std::sort(leaf.side_points.begin(), leaf.side_points.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
  return leaf;
}

/// Adversarial distances from one end, for n points on a bottom stretch of
/// length L: nested clusters (the base-8 digits of i, each 0 or 1: clusters
/// inside clusters at every scale, i = 1..n), geometric with ratio 3/2 (one
/// chain: every ratio below 1 + tau^2) and with ratio 9 (jumps), and
/// clustered as (i/(n+1))^2.
enum class Distances { nested, geometric_slow, geometric_jumps, squares };

std::vector<Rational> distances(Distances kind, std::size_t n, const Rational& L) {
  std::vector<Rational> d;
  for (std::size_t i = 1; i <= n; ++i) {
    Rational x(0);
    if (kind == Distances::nested) {
      Rational scale = L / 2;
      for (std::size_t b = i; b > 0; b /= 2) {
        if (b % 2) x += scale;
        scale /= 8;
      }
    } else if (kind == Distances::squares) {
      const Rational f = ratio(long(i), long(n + 1));
      x = L * f * f;
    } else {
      x = L;
      for (std::size_t k = 0; k < i; ++k) x = kind == Distances::geometric_slow ? x * ratio(2, 3) : x / 9;
    }
    d.push_back(x);
  }
  return d;
}

/// The projection lemma on `leaf`'s mesh `r` (5.5.1), after the exact check:
/// every mesh neighbour Z of a bottom vertex x_j (e1 = x_0 < .. < x_n+1 = e2)
/// has x_j-1 <= Z.x <= x_j+1 (at e1 and e2 only the bound on the wedge's
/// side). Returns the number of (bottom vertex, neighbour) pairs checked.
std::size_t require_projection_lemma(const Two_edge_leaf& leaf, const Case_result& r) {
  std::string where = "e1 " + to_string(leaf.e1) + " e2 " + to_string(leaf.e2) + " points";
  for (const Point& p : leaf.side_points) where += " " + to_string(p);
  INFO(where << " (" << r.name << ")");
  const Tiling_result v = check_case(leaf, r);
  INFO(v.why);
  REQUIRE(v.ok);
  std::vector<Rational> xs{leaf.e1.x};
  for (const Point& p : leaf.side_points) xs.push_back(p.x);
  xs.push_back(leaf.e2.x);
  std::size_t pairs = 0;
  std::string violation;
  for (const auto& t : r.triangles)
    for (std::size_t k = 0; k < 3 && violation.empty(); ++k) {
      const Point& V = t.v[k];
      if (V.y != 0) continue;
      const auto it = std::lower_bound(xs.begin(), xs.end(), V.x);
      if (it == xs.end() || *it != V.x) {
        violation = "bottom vertex " + to_string(V) + " is not a given point";
        break;
      }
      const std::size_t j = std::size_t(it - xs.begin());
      for (std::size_t q = 1; q <= 2; ++q) {
        const Point& Z = t.v[(k + q) % 3];
        if ((j > 0 && Z.x < xs[j - 1]) || (j + 1 < xs.size() && Z.x > xs[j + 1]))
          violation = "neighbour " + to_string(Z) + " of " + to_string(V) + " projects outside its base edges";
        ++pairs;
      }
    }
  INFO(violation);
  REQUIRE(violation.empty());
  return pairs;
}

}  // namespace

TEST_CASE("projection lemma: every vertex of a non-obtuse fan at a fixed side's vertex projects within the side's edge",
          "[cases][two-edge][linear]") {
  // V = (0, 0) on a fixed side along the x axis, its edge V A, A = (1, 0);
  // Z_1, Z_2, .. counter-clockwise from A with every triangle (V, Z_i, Z_i+1)
  // non-obtuse (exact), Z_0 = A. Proof (doc): the angle at Z_i is not obtuse,
  // so |V Z_i+1| cos(phi_i) <= |V Z_i|, and cos(psi + phi) <= cos(psi) cos(phi)
  // for psi, phi in [0, 90 degrees]: the projections on V A never grow while
  // they are positive. Random exact fans, candidates beyond A drawn often.
  std::mt19937_64 rng(11);
  const Point V = pt(0, 0), A = pt(1, 0);
  long accepted = 0, near_bound = 0, on_bound = 0, beyond_drawn = 0;
  for (int fan = 0; fan < 3000; ++fan) {
    Point last = A;
    for (int step = 0; step < 6; ++step) {
      bool extended = false;
      for (int tries = 0; tries < 40 && !extended; ++tries) {
        const Point Z = pt(ratio(long(rng() % 321) - 128, 64), ratio(long(rng() % 192) + 1, 64));
        beyond_drawn += Z.x > 1;
        if (check_triangle(Exact_triangle{{V, last, Z}, false}) != Triangle_verdict::ok) continue;
        INFO("fan " << fan << " step " << step << ": " << to_string(last) << " -> " << to_string(Z));
        REQUIRE(projects_within(V, A, Z));
        ++accepted;
        near_bound += Z.x >= ratio(7, 8);
        on_bound += Z.x == 1;
        last = Z;
        extended = true;
      }
      if (!extended) break;
    }
  }
  CHECK(accepted > 5000);
  CHECK(near_bound > 100);  // the bound is approached ..
  CHECK(on_bound > 10);     // .. and reached (right angle at A or at a later Z_i)
  CHECK(beyond_drawn > 10000);
}

TEST_CASE("projection lemma: the two-triangle strip between single-edge columns of the c2e2 frame is exactly where it allows",
          "[cases][two-edge][linear]") {
  // Frame of c2e2: the column of a bottom point (x, 0) is its perpendicular to
  // c2e2, foot F(x). Between the columns of V_a = (x2 - d_a, 0) and V_b =
  // (x2 - d_b, 0), d_a < d_b, with no vertex inside either column, the strip
  // is (V_a, F_a, F_b) and (V_b, V_a, F_b) (the diagonal from V_a): non-obtuse
  // iff d_b >= (1 + tau^2) d_a, tau = 2/x2, right at V_a at equality. The lemma
  // says the single edge V_b F_b needs F_b.x <= V_a.x: the same condition, so
  // it is necessary for every fill, not only for this one. The other diagonal
  // is obtuse at V_a for every position.
  int both = 0, neither = 0, equal = 0;
  for (const Rational& x2 : {Rational(2), ratio(15, 8), ratio(3, 2), Rational(1), ratio(1, 2), ratio(1, 8)}) {
    const Rational k = 4 + x2 * x2;  // F(x) = (x + 4 (x2 - x)/k, 2 x2 (x2 - x)/k)
    auto foot = [&](const Rational& x) { return pt(x + 4 * (x2 - x) / k, 2 * x2 * (x2 - x) / k); };
    const Rational one_plus_tau2 = k / (x2 * x2);
    for (long a = 1; a <= 8; ++a)
      for (long num = 1; num <= 48; ++num) {
        const Rational da = x2 * ratio(a, 64), db = da * (1 + ratio(num, 8));
        if (db >= x2) continue;
        const Point Va = pt(x2 - da, Rational(0)), Vb = pt(x2 - db, Rational(0));
        const Point Fa = foot(Va.x), Fb = foot(Vb.x);
        const Exact_triangle t1{{Va, Fa, Fb}, false}, t2{{Vb, Va, Fb}, false}, other{{Vb, Va, Fa}, false};
        int rights = 0;
        const bool strip_ok = check_triangle(t1) == Triangle_verdict::ok && check_triangle(t2, &rights) == Triangle_verdict::ok;
        const bool lemma_allows = Fb.x <= Va.x;
        INFO("x2 " << to_string(pt(x2, Rational(0))) << " d_a " << a << "/64 x2, d_b/d_a = 1 + " << num << "/8");
        REQUIRE(strip_ok == lemma_allows);
        REQUIRE(strip_ok == (db >= one_plus_tau2 * da));
        REQUIRE(check_triangle(other) == Triangle_verdict::obtuse);
        if (db == one_plus_tau2 * da) {
          REQUIRE(rights >= 1);
          ++equal;
        }
        (strip_ok ? both : neither) += 1;
      }
  }
  CHECK(both > 100);
  CHECK(neither > 100);
  CHECK(equal >= 4);
}

TEST_CASE("projection lemma: every fill's mesh obeys it, nested clusters and geometric chains at both ends, n = 0..40",
          "[cases][two-edge][linear]") {
  const std::vector<std::pair<Rational, Rational>> ends{{ratio(1, 4), Rational(2)},
                                                        {ratio(1, 64), ratio(129, 128)},
                                                        {ratio(63, 32), ratio(127, 64)},
                                                        {Rational(1), ratio(3, 2)},
                                                        {ratio(1, 1024), Rational(2)}};
  std::size_t pairs = 0, meshes = 0;
  for (std::size_t n : {0u, 1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 10u, 13u, 20u, 29u, 40u})
    for (const auto& e : ends)
      for (Distances kind : {Distances::nested, Distances::geometric_slow, Distances::geometric_jumps, Distances::squares})
        for (bool from_e2 : {true, false}) {
          const Two_edge_leaf leaf = leaf_at_distances(e.first, e.second, distances(kind, n, e.second - e.first), from_e2);
          for (Apex_fill fill : {Apex_fill::grid, Apex_fill::graded, Apex_fill::banded, Apex_fill::merged}) {
            if (fill == Apex_fill::grid && n > 20) continue;  // 2 (n+1)^2 triangles
            pairs += require_projection_lemma(leaf, two_edge_case("5.5.1*", leaf, fill));
            ++meshes;
          }
          pairs += require_projection_lemma(leaf, triangulate_two_edge(leaf));  // the text's 5.5.1 where it holds
          ++meshes;
        }
  // The creep placement of the merged fill's count (clustered at e2 near c4).
  for (std::size_t n : {100u, 400u}) {
    const Two_edge_leaf leaf = leaf_at_distances(ratio(63, 32), ratio(127, 64), distances(Distances::squares, n, ratio(1, 64)), true);
    pairs += require_projection_lemma(leaf, triangulate_two_edge(leaf));
    ++meshes;
  }
  CHECK(meshes > 2000);
  CHECK(pairs > 100000);
}

TEST_CASE("projection lemma: the smallest leaf whose block column must carry a vertex (n = 3)", "[cases][two-edge][linear]") {
  // doc/cases_two_edge.md: e1 = (1/4, 0), e2 = c4 (tau = 1, rho = 1 + tau^2 =
  // 2); distances to e2 along the bottom 1/8, 15/64, 1/4. Block points
  // Delta_1 = 15/8 (the point next to e2) and Delta_2 = 7/4 (the first at
  // distance >= 2 * 1/8); 113/64 is Delta_1's cluster. The column of V =
  // (7/4, 0) ends at F = (15/8, 1/8) on c2e2, beyond 113/64: no non-obtuse
  // triangulation has the edge V F, and both diagonals of the strip between the
  // columns of 113/64 and 7/4 are obtuse at (113/64, 0).
  const Two_edge_leaf leaf{pt(ratio(1, 4), Rational(0)), c4(),
                           {pt(ratio(7, 4), Rational(0)), pt(ratio(113, 64), Rational(0)), pt(ratio(15, 8), Rational(0))}};
  const Point V = pt(ratio(7, 4), Rational(0)), Vc = pt(ratio(113, 64), Rational(0)), F = pt(ratio(15, 8), ratio(1, 8));
  const Point Fc = pt(ratio(241, 128), ratio(15, 128));  // the column foot of 113/64
  REQUIRE(F.x + F.y == 2);                                // on c2e2: x + y = 2
  REQUIRE(Fc.x + Fc.y == 2);
  REQUIRE((F.x - V.x == F.y && Fc.x - Vc.x == Fc.y));     // perpendicular to c2e2 (direction (1, 1))
  REQUIRE((2 - V.x >= 2 * (2 - ratio(15, 8)) && 2 - Vc.x < 2 * (2 - ratio(15, 8))));  // Delta_2 and the cluster
  REQUIRE(!projects_within(V, Vc, F));
  REQUIRE(check_triangle(Exact_triangle{{V, Vc, F}, false}) == Triangle_verdict::obtuse);
  REQUIRE(check_triangle(Exact_triangle{{V, Vc, Fc}, false}) == Triangle_verdict::obtuse);
  // A fill drawing that column puts a vertex inside it, at most 1/64 along
  // the bottom from V (the lemma: 113/64 - 7/4). The grid and the graded fill
  // draw every column; the merged fill cuts a band off the bottom here and
  // draws none from V (if it ever does, the same bound holds).
  for (Apex_fill fill : {Apex_fill::grid, Apex_fill::graded, Apex_fill::merged}) {
    const Case_result r = two_edge_case("5.5.1*", leaf, fill);
    require_projection_lemma(leaf, r);
    bool edge_VF = false;
    Rational lowest(1);  // the column vertex nearest V, by its height above the bottom
    for (const auto& t : r.triangles)
      for (const Point& p : t.v) {
        if (p == F) edge_VF |= std::find(t.v.begin(), t.v.end(), V) != t.v.end();
        if (p.x - V.x == p.y && p.y > 0 && p.y < F.y) lowest = std::min(lowest, p.y);
      }
    INFO("fill " << int(fill));
    REQUIRE(!edge_VF);
    if (fill == Apex_fill::merged) REQUIRE((lowest == 1 || lowest <= ratio(1, 64)));
    else REQUIRE(lowest <= ratio(1, 64));
  }
}

}  // namespace case_tests
