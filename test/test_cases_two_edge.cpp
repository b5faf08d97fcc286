// Section 5.5 (two-edge leaves, Definition 1): the exhaustive exact harness of
// include/nonobtuse/internal/cases/two_edge.h. Every leaf is checked with
// cases::check_case (non-obtuse by exact dot-product signs, counter-clockwise,
// exact tiling with no vertex on the quad sides but the given ones). The
// text's constructions are checked too: where they fail the failure is kept
// as a regression, and the exact test that predicts it (Corollary 1 per
// band) is checked against the verdict in both directions.
#include <nonobtuse/internal/cases/two_edge.h>

#include <catch2/catch.hpp>

#include "support/case_tests.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace nonobtuse;
using namespace nonobtuse::internal;
using namespace nonobtuse::internal::cases;

// The cases' number type, where it hides GMP's (support/case_tests.h).
namespace case_tests {

namespace {

using Rs = std::vector<Rational>;
const std::vector<std::string> all_names = case_names(two_edge_cases());

std::map<std::string, long>& global_hits() {
  static std::map<std::string, long> h;
  return h;
}

Rational R(long n) { return Rational(n); }
Rational Q(long n, long d) { return ratio(n, d); }
Rational pow2(int k) {  // 2^k, k may be negative
  Rational r(1);
  for (int i = 0; i < (k < 0 ? -k : k); ++i) r *= 2;
  return k < 0 ? Rational(1) / r : r;
}
Point B(const Rational& x) { return pt(x, Rational(0)); }
Point Rt(const Rational& y) { return pt(Rational(2), y); }

std::string describe(const Two_edge_leaf& leaf) {
  std::string s = "Two_edge_leaf{e1 " + to_string(leaf.e1) + ", e2 " + to_string(leaf.e2) + ", " +
                  std::to_string(leaf.side_points.size()) + " side points:";
  for (const Point& p : leaf.side_points) s += " " + to_string(p);
  return s + "}";
}

/// Which name the entry must return: decided independently of the entry
/// (text test on the apex triangle of the family).
std::string expected_name(const Two_edge_leaf& leaf) {
  if (leaf.e2.y == 0) return two_edge_text_5_5_1_holds(apex_triangle_5_5_1(leaf)) ? "5.5.1" : "5.5.1*";
  return two_edge_text_5_5_1_holds(apex_triangle_5_5_2(leaf)) ? "5.5.2" : "5.5.2*";
}

struct Harness {
  std::map<std::string, long> hits;
  long checked = 0;
  /// The entry on `leaf`: ok by check_case, the expected name, true right flags.
  void run(const Two_edge_leaf& leaf) {
    const Case_result r = triangulate_two_edge(leaf);
    const Tiling_result v = check_case(leaf, r);
    if (!v.ok) FAIL(describe(leaf) << ": " << v.why);
    const std::string want = expected_name(leaf);
    if (r.name != want) FAIL(describe(leaf) << ": case " << r.name << ", expected " << want);
    if (r.triangles.size() <= 2000 && !right_flags_true(r)) FAIL(describe(leaf) << ": a triangle flagged right has no right angle");
    ++hits[r.name];
    ++global_hits()[r.name];
    ++checked;
  }
};

/// Exact floor/ceil-free helpers: smallest k with k/S > lo and largest with k/S < hi.
long k_above(const Rational& lo, const Rational& S) {
  long k = long(std::floor(to_double(lo * S)));
  while (Rational(k) / S <= lo) ++k;
  while (Rational(k - 1) / S > lo) --k;
  return k;
}
long k_below(const Rational& hi, const Rational& S) {
  long k = long(std::ceil(to_double(hi * S)));
  while (Rational(k) / S >= hi) --k;
  while (Rational(k + 1) / S < hi) ++k;
  return k;
}

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(std::uint64_t seed) : rng(seed) {}
  long uni(long a, long b) { return std::uniform_int_distribution<long>(a, b)(rng); }
  bool coin(int percent) { return uni(0, 99) < percent; }
  /// Multiple of 2^-depth strictly inside (lo, hi), or false.
  bool dyadic_in(const Rational& lo, const Rational& hi, int depth, Rational& out) {
    const Rational S = pow2(depth);
    const long a = k_above(lo, S), b = k_below(hi, S);
    if (a > b) return false;
    out = Rational(uni(a, b)) / S;
    return true;
  }
  /// p/q strictly inside (lo, hi), q up to 10^6 (usually not dyadic).
  bool fraction_in(const Rational& lo, const Rational& hi, Rational& out) {
    const Rational S(uni(3, 1000000));
    const long a = k_above(lo, S), b = k_below(hi, S);
    if (a > b) return false;
    out = Rational(uni(a, b)) / S;
    return true;
  }
  Rational any_in(const Rational& lo, const Rational& hi) {
    Rational x;
    for (int tries = 0; tries < 8; ++tries) {
      const long mode = uni(0, 9);
      if (mode < 4 && dyadic_in(lo, hi, int(uni(1, 22)), x)) return x;
      if (mode < 8 && fraction_in(lo, hi, x)) return x;
      if (dyadic_in(lo, hi, int(uni(23, 40)), x)) return x;
    }
    return (lo + hi) / 2;
  }
  /// About n distinct points strictly inside (lo, hi), sorted, in one of several
  /// distributions: uniform at depth 22, random depths, clusters, right next to
  /// the ends, p/q fractions, a mixture.
  std::vector<Rational> points_in(const Rational& lo, const Rational& hi, long n) {
    std::set<Rational> s;
    if (n <= 0 || hi <= lo) return {};
    const long mode = uni(0, 5);
    const Rational tiny = pow2(-22);
    Rational centre = any_in(lo, hi);
    for (long i = 0, tries = 0; long(s.size()) < n && tries < 20 * n + 50; ++tries, ++i) {
      const long m = mode == 5 ? uni(0, 4) : mode;
      Rational x;
      bool ok = false;
      if (m == 0) ok = dyadic_in(lo, hi, 22, x);
      else if (m == 1) ok = dyadic_in(lo, hi, int(uni(1, 22)), x);
      else if (m == 2) {
        if (uni(0, 30) == 0) centre = any_in(lo, hi);
        x = centre + Rational(uni(-3 * n - 3, 3 * n + 3)) * tiny;
        ok = x > lo && x < hi;
      } else if (m == 3) {
        const Rational off = Rational(uni(1, 2 * n + 2)) * tiny;
        x = coin(50) ? Rational(lo + off) : Rational(hi - off);
        ok = x > lo && x < hi;
      } else ok = fraction_in(lo, hi, x);
      if (ok) s.insert(x);
    }
    return {s.begin(), s.end()};
  }
  /// 0..200 side points, mostly few: the constructions emit O(n^2) triangles
  /// (2 (n+1)^2 for 5.5.1*), which the exact check pays for.
  long count(int heavy_percent) {
    const long r = uni(0, 999);
    if (r < 10 * heavy_percent) return uni(41, 200);
    if (r < 700) return uni(0, 8);
    return uni(9, 24);
  }
  Rational e1_x() {
    switch (uni(0, 7)) {
      case 0: return pow2(-int(uni(20, 40)));          // e1 very close to c1
      case 1: return Rational(1);                      // e1 at m4
      case 2: return Rational(2) - pow2(-int(uni(10, 22)));
      case 3: return Rational(uni(1, 999999)) / Rational(1000000);
      default: return any_in(Rational(0), Rational(2));
    }
  }
  Two_edge_leaf leaf_5_5_1(long n) {
    Two_edge_leaf l;
    const Rational x1 = e1_x();
    Rational x2;
    switch (uni(0, 5)) {
      case 0: x2 = 2; break;                                               // e2 = c4
      case 1: x2 = std::min(Rational(2), Rational(x1 + pow2(-int(uni(4, 12))))); break;  // small wedge
      default: x2 = coin(20) ? Rational(2) : any_in(x1, Rational(2) + pow2(-40));
    }
    if (x2 > 2) x2 = 2;
    l.e1 = B(x1);
    l.e2 = B(x2);
    for (const Rational& x : points_in(x1, x2, n)) l.side_points.push_back(B(x));
    return l;
  }
  Two_edge_leaf leaf_5_5_2(long n) {
    Two_edge_leaf l;
    const Rational x1 = e1_x();
    Rational y2;
    switch (uni(0, 6)) {
      case 0: y2 = 1; break;                                  // e2 at m3
      case 1: y2 = pow2(-int(uni(6, 22))); break;             // e2 just above c4
      case 2: y2 = Rational(2) - pow2(-int(uni(6, 40))); break;  // wedge close to 90 degrees
      default: y2 = any_in(Rational(0), Rational(2));
    }
    l.e1 = B(x1);
    l.e2 = Rt(y2);
    const long nb = uni(0, n);
    for (const Rational& x : points_in(x1, Rational(2), nb)) l.side_points.push_back(B(x));
    if (coin(15)) l.side_points.push_back(c4());  // tolerated corner
    for (const Rational& y : points_in(Rational(0), y2, n - nb)) l.side_points.push_back(Rt(y));
    return l;
  }
};

/// Wedge angle class at c2: -1 below 0.5 degrees, +1 above 89.5 degrees, 0 otherwise
/// (exact: tan 0.5 deg = 0.0087269... > 87/10000).
int wedge_class(const Two_edge_leaf& l) {
  const Rational cr = cross(c2(), l.e1, l.e2), dt = dot(c2(), l.e1, l.e2);
  if (cr * 10000 <= dt * 87) return -1;
  if (dt * 10000 <= cr * 87) return 1;
  return 0;
}

/// The foot of p on line ab (Note 1), exactly.
Point foot(const Point& p, const Point& a, const Point& b) {
  const Rational t = dot(a, p, b) / dot(a, b, b);
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

/// Intersection of line (p, p + u) with line (q, q + v).
Point meet(const Point& p, const Point& u, const Point& q, const Point& v) {
  const Rational den = u.x * v.y - u.y * v.x;
  const Rational lam = ((q.x - p.x) * v.y - (q.y - p.y) * v.x) / den;
  return {p.x + lam * u.x, p.y + lam * u.y};
}

/// The text's 5.5.1 test in plane terms, written independently of two_edge.h
/// (the base is horizontal in both uses): with f the foot of e1 on apex-e2,
/// A'_k the point of line e1 f on the parallel to apex-e2 through V_k, the
/// text works iff x(V_k+1) <= x(A'_k) for every k (V_k+1 not inside
/// Disk(A'_k, V_k)).
bool text_holds_plane(const Apex_triangle& T) {
  std::vector<Point> V{T.e2};
  for (std::size_t i = T.base.size(); i-- > 0;) V.push_back(T.base[i]);
  V.push_back(T.e1);
  const Point f = foot(T.e1, T.apex, T.e2);
  const Point d{T.e2.x - T.apex.x, T.e2.y - T.apex.y}, g{f.x - T.e1.x, f.y - T.e1.y};
  for (std::size_t k = 0; k + 2 < V.size(); ++k) {
    const Point a = k == 0 ? f : meet(V[k], d, T.e1, g);
    if (V[k + 1].x > a.x) return false;
  }
  return true;
}

Two_edge_leaf leaf(const Point& e1, const Point& e2, std::vector<Point> sp = {}) { return {e1, e2, std::move(sp)}; }

const Two_edge_leaf brief_counterexample = leaf(B(Q(1, 4)), B(Q(15, 8)), {B(Q(3, 2)), B(Q(3, 2) + Q(1, 64))});

}  // namespace

TEST_CASE("two-edge 5.5.1: the text's construction fails on the known counterexample", "[cases][two-edge]") {
  const Two_edge_leaf& l = brief_counterexample;
  const Tiling_result text = check_case(l, two_edge_case("5.5.1", l));
  INFO(text.why);
  REQUIRE_FALSE(text.ok);
  CHECK(text.why.find("obtuse") != std::string::npos);
  // Both diagonals of the failing band-0 trapezoid A' B' C' D' are obtuse.
  const Point f = foot(l.e1, c2(), l.e2);  // A'_0: the foot of e1 on c2e2
  CHECK(orientation(c2(), l.e2, f) == 0);
  CHECK(angle_kind(f, l.e1, c2()) == 0);
  const Point b = l.e2, c = l.side_points[1];
  const Point d = meet(c, {l.e2.x - c2().x, l.e2.y - c2().y}, l.e1, {f.x - l.e1.x, f.y - l.e1.y});
  CHECK(angle_kind(c, f, b) > 0);  // diagonal A'C': obtuse at C'
  CHECK(angle_kind(c, d, b) > 0);  // diagonal B'D': obtuse at C'
  // The replacement works, and the entry picks it.
  const Case_result star = two_edge_case("5.5.1*", l);
  const Tiling_result ok = check_case(l, star);
  INFO(ok.why);
  REQUIRE(ok.ok);
  CHECK(triangulate_two_edge(l).name == "5.5.1*");
  CHECK(two_edge_case("5.5.1*", l, Apex_fill::grid).triangles.size() == 2 * 3 * 3);  // the reference grid
  // ONE side point right of the foot's abscissa already breaks the text.
  const Two_edge_leaf one = leaf(B(Q(1, 4)), B(Q(15, 8)), {B(Q(3, 2))});
  CHECK(f.x == Q(165, 148));
  CHECK_FALSE(check_case(one, two_edge_case("5.5.1", one)).ok);
  CHECK(check_case(one, triangulate_two_edge(one)).ok);
}

TEST_CASE("two-edge 5.5.2: the text's construction fails on its upper triangle", "[cases][two-edge]") {
  const Two_edge_leaf l = atlas_examples(two_edge_cases())[3];
  const Tiling_result text = check_case(l, two_edge_case("5.5.2", l));
  INFO(text.why);
  REQUIRE_FALSE(text.ok);
  // Minimal: e1 = m4, e2 = m3, no side points: the vertical from e1 ends at
  // (1, 1), right of x = 4/5 (foot of b = (1/2, 1) on c2e2 is (4/5, 8/5)).
  const Two_edge_leaf mm = leaf(m4(), m3());
  CHECK(foot(pt(Q(1, 2), R(1)), c2(), m3()) == pt(Q(4, 5), Q(8, 5)));
  CHECK_FALSE(check_case(mm, two_edge_case("5.5.2", mm)).ok);
  const Case_result r = triangulate_two_edge(mm);
  CHECK(r.name == "5.5.2*");
  const Tiling_result v = check_case(mm, r);
  INFO(v.why);
  CHECK(v.ok);
  // The lower grid alone is always fine: check the star on the same leaf.
  const Tiling_result s = check_case(l, two_edge_case("5.5.2*", l));
  INFO(s.why);
  CHECK(s.ok);
}

TEST_CASE("two-edge lemmas: Lemma 1, Corollary 1 and the band test, exactly", "[cases][two-edge]") {
  // Lemma 1: rectangle w x z, a = (w, z), e2 = (x, 0); the perpendicular to
  // a e2 at e2 meets the left side at y = x (w - x) / z, maximal w^2/(4z) at x = w/2.
  for (const Rational& w : Rs{Q(1, 1), Q(2, 1), Q(3, 7), Q(1, 1024)})
    for (const Rational& z : Rs{Q(1, 1), Q(1, 3), Q(5, 2), Q(1, 1 << 20)})
      for (long i = 1; i < 64; ++i) {
        const Rational x = w * Q(i, 64);
        const Point a = pt(w, z), e2 = pt(x, Rational(0));
        const Point e1 = meet(e2, {-z, w - x}, pt(0, 0), {Rational(0), Rational(1)});
        REQUIRE(e1.x == 0);
        REQUIRE(e1.y == x * (w - x) / z);
        REQUIRE(angle_kind(e2, a, e1) == 0);
        if (i == 32) REQUIRE(e1.y == w * w / (4 * z));
        else REQUIRE(e1.y < w * w / (4 * z));
        // Corollary 1, both directions, at and next to the threshold.
        for (const Rational& dy : Rs{Rational(0), pow2(-30), -pow2(-30), z, -e1.y / 2}) {
          const Point p = pt(Rational(0), e1.y + dy);
          const int k = angle_kind(e2, a, p);  // angle a e2 p
          REQUIRE((k <= 0) == (p.y >= x * (w - x) / z));  // not obtuse <=> y >= x(w-x)/z
          REQUIRE((k >= 0) == (p.y <= x * (w - x) / z));  // not acute  <=> y <= x(w-x)/z
        }
      }
  // The band test h^2 >= c (b - c) is the angle at C' of A'=(0,0), B'=(b,0), C'=(c,h).
  Gen g(11);
  for (int i = 0; i < 2000; ++i) {
    Rational b = g.any_in(Rational(0), Rational(2)), c = g.any_in(Rational(0), b);
    const Rational h = g.any_in(Rational(0), Rational(2));
    if (i % 4 == 0) b = c + h * h / c;  // exactly on the threshold
    const Point A = pt(0, 0), Bp = pt(b, Rational(0)), C = pt(c, h);
    REQUIRE((angle_kind(C, A, Bp) <= 0) == (h * h >= c * (b - c)));
    if (i % 4 == 0) REQUIRE(angle_kind(C, A, Bp) == 0);
  }
  // At equality: b = 2, c = 1, h = 1: right angle at C'.
  CHECK(angle_kind(pt(1, 1), pt(0, 0), pt(2, 0)) == 0);
}

TEST_CASE("two-edge Definition 1 facts at the extreme configurations", "[cases][two-edge]") {
  const std::vector<Rational> xs1{pow2(-40), Q(1, 1000000), Q(1, 2), R(1), Q(3, 2), R(2) - pow2(-40)};
  for (const Rational& x1 : xs1) {
    for (const Rational& x2 : Rs{x1 + pow2(-40), (x1 + 2) / 2, R(2)}) {
      if (x2 > 2 || x2 <= x1) continue;
      const Point e1 = B(x1), e2 = B(x2);
      // 5.5.1: wedge acute at c2 (dot = x1 x2 + 4 > 0), obtuse at e1 (dot = -x1 (x2 - x1) < 0), acute at e2,
      // so the foot of e1 lies strictly inside c2e2 (0 < s(e1) < |c2e2|^2).
      REQUIRE(dot(c2(), e1, e2) == x1 * x2 + 4);
      REQUIRE(angle_kind(c2(), e1, e2) < 0);
      REQUIRE(angle_kind(e1, c2(), e2) > 0);
      REQUIRE(angle_kind(e2, c2(), e1) < 0);
      const two_edge_detail::Apex_frame fr(c2(), e2);
      REQUIRE(fr.s(e1) > 0);
      REQUIRE(fr.s(e1) < fr.dd);
      REQUIRE(fr.t(e1) > 0);
      // The altitude foot's abscissa x2 (x1 x2 + 4) / (x2^2 + 4): the one-point threshold.
      REQUIRE(foot(e1, c2(), e2).x == x2 * (x1 * x2 + 4) / (x2 * x2 + 4));
    }
    for (const Rational& y2 : Rs{pow2(-40), Q(1, 2), R(1), R(2) - pow2(-40)}) {
      const Point e1 = B(x1), e2 = Rt(y2);
      // 5.5.2: wedge acute (dot = 2 x1 + 4 - 2 y2 > 0 since y2 < 2), upper triangle obtuse at b.
      REQUIRE(dot(c2(), e1, e2) == 2 * x1 + 4 - 2 * y2);
      REQUIRE(angle_kind(c2(), e1, e2) < 0);
      const Apex_triangle up = apex_triangle_5_5_2(leaf(e1, e2));
      REQUIRE(up.e1 == pt(x1 * (2 - y2) / 2, y2));
      REQUIRE(angle_kind(up.e1, c2(), e2) > 0);
      REQUIRE(angle_kind(e2, c2(), up.e1) < 0);
    }
  }
}

TEST_CASE("two-edge 5.5.1: the one-point threshold is exact (x = foot of the altitude)", "[cases][two-edge]") {
  // e2 = c4: foot of e1 = (x1, 0) on c2c4 has x = (x1 + 2) / 2.
  Harness h;
  for (long i = 1; i < 32; ++i) {
    const Rational x1 = Q(i, 16), fx = (x1 + 2) / 2;
    for (long j = -24; j <= 24; ++j) {
      const Rational x = fx + Rational(j) / 1024;
      if (x <= x1 || x >= 2) continue;
      const Two_edge_leaf l = leaf(B(x1), c4(), {B(x)});
      const bool text_ok = check_case(l, two_edge_case("5.5.1", l)).ok;
      REQUIRE(text_ok == (j <= 0));
      h.run(l);
      if (j == 0) {  // exactly at the threshold: a right angle at the side point, text used
        const Case_result r = triangulate_two_edge(l);
        REQUIRE(r.name == "5.5.1");
        int rights = 0, at_point = 0;
        for (const auto& t : r.triangles) {
          check_triangle(t, &rights);
          for (int v = 0; v < 3; ++v)
            if (t.v[std::size_t(v)] == B(x) &&
                angle_kind(t.v[std::size_t(v)], t.v[std::size_t((v + 1) % 3)], t.v[std::size_t((v + 2) % 3)]) == 0)
              ++at_point;
        }
        REQUIRE(at_point >= 1);
      }
    }
    // 2^-22 either side of the threshold.
    for (const Rational& eps : Rs{pow2(-22), -pow2(-22)}) {
      const Two_edge_leaf l = leaf(B(x1), c4(), {B(fx + eps)});
      REQUIRE(check_case(l, two_edge_case("5.5.1", l)).ok == (eps < 0));
      h.run(l);
    }
  }
  CHECK(h.hits["5.5.1"] > 0);
  CHECK(h.hits["5.5.1*"] > 0);
}

TEST_CASE("two-edge: the text's exact test predicts the text's verdict in both directions", "[cases][two-edge]") {
  Gen g(2024);
  long holds = 0, fails = 0;
  for (int i = 0; i < 600; ++i) {
    const long n = g.uni(0, 12);
    const Two_edge_leaf l = i % 2 ? g.leaf_5_5_1(n) : g.leaf_5_5_2(n);
    const bool first = l.e2.y == 0;
    const Apex_triangle T = first ? apex_triangle_5_5_1(l) : apex_triangle_5_5_2(l);
    const bool pred = two_edge_text_5_5_1_holds(T);
    if (pred != text_holds_plane(T)) FAIL(describe(l) << ": band test and plane test disagree");
    const Tiling_result v = check_case(l, first ? two_edge_case("5.5.1", l) : two_edge_case("5.5.2", l));
    if (v.ok != pred) FAIL(describe(l) << ": text verdict " << v.ok << " (" << v.why << "), prediction " << pred);
    (pred ? holds : fails) += 1;
  }
  CHECK(holds > 50);
  CHECK(fails > 50);
}

TEST_CASE("two-edge: midpoint configurations (16 flag sets) and endpoints at midpoints/corners", "[cases][two-edge]") {
  Harness h;
  const std::vector<Rational> xs1{pow2(-22), Q(1, 4), Q(1, 2), R(1), Q(3, 2), Q(7, 4), R(2) - pow2(-22), Q(1, 3)};
  std::vector<Point> e2s;
  for (const Rational& x : Rs{Q(1, 2), R(1), Q(5, 4), Q(3, 2), Q(7, 4), R(2), Q(2, 3)}) e2s.push_back(B(x));
  for (const Rational& y : Rs{R(0), pow2(-22), Q(1, 2), R(1), Q(3, 2), R(2) - pow2(-22), Q(5, 7)}) e2s.push_back(Rt(y));
  for (const Rational& x1 : xs1)
    for (const Point& e2 : e2s) {
      if (e2.y == 0 && e2.x <= x1) continue;
      const Rational t1 = border_param(B(x1)), t2 = border_param(e2);
      for (int mask = 0; mask < 16; ++mask) {
        std::vector<std::pair<Rational, Point>> pts;
        bool meaningful = true;
        for (int i = 0; i < 4; ++i) {
          if (!(mask >> i & 1)) continue;
          const Point m = midpoint(i);
          const Rational t = border_param(m);
          if (!(t > t1 && t < t2)) meaningful = false;  // outside the stretch: not a flag of this region
          pts.push_back({t, m});
        }
        if (!meaningful) continue;
        std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        Two_edge_leaf l = leaf(B(x1), e2);
        for (const auto& p : pts) l.side_points.push_back(p.second);
        h.run(l);
        if (e2.x == 2 && e2.y > 0) {  // with c4 listed too
          Two_edge_leaf lc = l;
          auto at = std::find_if(lc.side_points.begin(), lc.side_points.end(), [](const Point& p) { return p.x == 2; });
          lc.side_points.insert(at, c4());
          h.run(lc);
        }
      }
    }
  for (const std::string& n : all_names) CHECK(h.hits[n] > 0);
}

TEST_CASE("two-edge 5.5.1: every dyadic position on the 1/16 and 1/64 grids", "[cases][two-edge]") {
  Harness h;
  for (long i = 1; i < 32; ++i)
    for (long j = i + 1; j <= 32; ++j) {
      const Rational x1 = Q(i, 16), x2 = Q(j, 16);
      std::vector<std::vector<Point>> sets(6);
      for (long k = i + 1; k < j; ++k) {
        if (k % 2 == 0) sets[0].push_back(B(Q(k, 16)));                   // every 1/8 point
        if (k % 4 == 0 || k == i + 1 || k == j - 1) sets[1].push_back(B(Q(k, 16)));  // 1/4 points and the ends
      }
      sets[2].push_back(B(x1 + pow2(-22)));
      sets[3].push_back(B(x2 - pow2(-22)));
      sets[4] = {B(x1 + pow2(-22)), B(x2 - pow2(-22))};
      if (x1 < 1 && x2 > 1) sets[5].push_back(m4());
      h.run(leaf(B(x1), B(x2)));
      for (const auto& s : sets)
        if (!s.empty()) h.run(leaf(B(x1), B(x2), s));
    }
  for (long i = 1; i < 128; ++i)
    for (long j = i + 1; j <= 128; ++j) {
      const Rational x1 = Q(i, 64), x2 = Q(j, 64);
      h.run(leaf(B(x1), B(x2)));
      if (j - i >= 2) h.run(leaf(B(x1), B(x2), {B(Q(i + 1, 64))}));
      if (j - i >= 3 && (i + j) % 3 == 0) h.run(leaf(B(x1), B(x2), {B(Q(j - 2, 64)), B(Q(j - 1, 64))}));
    }
  CHECK(h.hits["5.5.1"] > 0);
  CHECK(h.hits["5.5.1*"] > 0);
  CHECK(h.checked > 10000);
}

TEST_CASE("two-edge 5.5.2: every dyadic position on the 1/8 grid, side subsets on 1/4 and 1/8", "[cases][two-edge]") {
  Harness h;
  for (long i = 1; i < 16; ++i)
    for (long j = 1; j < 16; ++j) {
      const Rational x1 = Q(i, 8), y2 = Q(j, 8);
      std::vector<std::vector<Point>> bottoms(4), rights(4);
      for (long k = i + 1; k < 16; ++k) {
        if (k % 4 == 0) bottoms[1].push_back(B(Q(k, 8)));
        if (k % 2 == 0) bottoms[2].push_back(B(Q(k, 8)));
      }
      bottoms[3] = {B(x1 + pow2(-22)), B(R(2) - pow2(-22))};
      for (long k = 1; k < j; ++k) {
        if (k % 4 == 0) rights[1].push_back(Rt(Q(k, 8)));
        if (k % 2 == 0) rights[2].push_back(Rt(Q(k, 8)));
      }
      rights[3] = {Rt(pow2(-22)), Rt(y2 - pow2(-22))};
      for (const auto& b : bottoms)
        for (const auto& r : rights) {
          Two_edge_leaf l = leaf(B(x1), Rt(y2), b);
          l.side_points.insert(l.side_points.end(), r.begin(), r.end());
          h.run(l);
        }
    }
  CHECK(h.hits["5.5.2"] > 0);
  CHECK(h.hits["5.5.2*"] > 0);
}

TEST_CASE("two-edge: 1/1024 grid around the band thresholds", "[cases][two-edge]") {
  // Two points q (right) and p (left), e2 = c4. Band 0's threshold for q is
  // the foot's abscissa (x1 + 2)/2; band 1's threshold for p is x(A'_1), A'_1
  // on the altitude from e1 at q's level. Put q on the 1/1024 grid at or left
  // of its threshold and p exactly at, and on the 1/1024 grid around, its own.
  Harness h;
  for (const Rational& x1 : Rs{Q(1, 4), Q(1, 2), R(1), Q(3, 2)}) {
    const Rational fx = (x1 + 2) / 2;
    const Point f = foot(B(x1), c2(), c4());
    for (long b = 0; b <= 12; ++b) {
      const Rational q = fx - Rational(b) / 1024;
      const Point a1 = meet(B(q), {R(2), R(-2)}, B(x1), {f.x - x1, f.y});
      for (long a = -12; a <= 12; ++a) {
        const Rational p = a1.x + Rational(a) / 1024;
        if (p <= x1 || p >= q) continue;
        const Two_edge_leaf l = leaf(B(x1), c4(), {B(p), B(q)});
        REQUIRE(check_case(l, two_edge_case("5.5.1", l)).ok == (a <= 0));
        h.run(l);
      }
    }
  }
  // 5.5.2 without side points: the upper base point (x1, y2) against the foot of b on c2e2.
  // Exact threshold (doc/cases_two_edge.md): with u = 2 - y2 the text holds
  // iff x1 (u^2 - 2u + 4) <= 2 u^2 (equality: x1 = 2/3 at y2 = 1).
  for (const Rational& x1 : Rs{Q(1, 8), Q(1, 4), Q(1, 2), Q(2, 3), R(1), Q(3, 2)})
    for (long k = 1; k < 64; ++k) {
      const Two_edge_leaf l = leaf(B(x1), Rt(Q(k, 32)), {});
      const Rational u = 2 - l.e2.y;
      REQUIRE(check_case(l, two_edge_case("5.5.2", l)).ok == (x1 * (u * u - 2 * u + 4) <= 2 * u * u));
      h.run(l);
    }
  {  // exactly on the threshold: x1 = 2/3, y2 = 1 (u = 1): a right angle, text used
    const Two_edge_leaf l = leaf(B(Q(2, 3)), m3(), {});
    REQUIRE(triangulate_two_edge(l).name == "5.5.2");
    const Two_edge_leaf l2 = leaf(B(Q(2, 3) + pow2(-22)), m3(), {});
    REQUIRE(triangulate_two_edge(l2).name == "5.5.2*");
    h.run(l);
    h.run(l2);
  }
  CHECK(h.hits["5.5.1"] > 0);
  CHECK(h.hits["5.5.1*"] > 0);
  CHECK(h.hits["5.5.2"] > 0);
  CHECK(h.hits["5.5.2*"] > 0);
}

namespace {
void random_sweep(std::uint64_t seed, int leaves, int heavy_percent, Harness& h, int& tiny_wedges, int& wide_wedges) {
  Gen g(seed);
  for (int i = 0; i < leaves; ++i) {
    const long n = g.count(heavy_percent);
    const Two_edge_leaf l = g.coin(50) ? g.leaf_5_5_1(n) : g.leaf_5_5_2(n);
    const int w = wedge_class(l);
    tiny_wedges += w < 0;
    wide_wedges += w > 0;
    h.run(l);
  }
}
}  // namespace

TEST_CASE("two-edge: random exact positions (dyadic to 2^-22 and p/q), 0..200 side points", "[cases][two-edge]") {
  Harness h;
  int tiny = 0, wide = 0;
  random_sweep(1, 500, 0, h, tiny, wide);
  random_sweep(77, 500, 0, h, tiny, wide);
  random_sweep(5, 3, 100, h, tiny, wide);  // 41..200 side points
  for (const std::string& n : all_names) CHECK(h.hits[n] > 0);
  CHECK(tiny > 0);  // wedges below 0.5 degrees were sampled
  CHECK(wide > 0);  // and above 89.5 degrees
  CHECK(h.checked == 1003);
}

TEST_CASE("two-edge: extreme wedges and many clustered points", "[cases][two-edge]") {
  Harness h;
  const Rational t22 = pow2(-22);
  // Wedge of ~0.03 degrees: e1, e2 2^-10 apart, 200 points at 2^-22 spacing.
  {
    Two_edge_leaf l = leaf(B(Q(3, 2)), B(Q(3, 2) + pow2(-10)));
    for (long k = 1; k <= 200; ++k) l.side_points.push_back(B(Q(3, 2) + Rational(k) * t22));
    h.run(l);
    CHECK(wedge_class(l) < 0);
  }
  // Wedge just below 90 degrees: e1 = 2^-40, e2 = (2, 2 - 2^-40), points by both.
  {
    Two_edge_leaf l = leaf(B(pow2(-40)), Rt(R(2) - pow2(-40)));
    for (long k = 1; k <= 60; ++k) l.side_points.push_back(B(pow2(-40) + Rational(k) * t22));
    l.side_points.push_back(c4());
    for (long k = 60; k >= 1; --k) l.side_points.push_back(Rt(R(2) - pow2(-40) - Rational(k) * t22));
    h.run(l);
    CHECK(wedge_class(l) > 0);
  }
  // e1 very close to c1, e2 = c4, 150 points spread at depth 22.
  {
    Two_edge_leaf l = leaf(B(Q(1, 999983)), c4());
    for (long k = 1; k <= 150; ++k) l.side_points.push_back(B(Rational(k * 27961) * t22));
    h.run(l);
  }
  CHECK(h.checked == 3);
}

TEST_CASE("two-edge: atlas examples, one per case name", "[cases][two-edge]") {
  Harness h;
  std::set<std::string> names;
  for (const Two_edge_leaf& l : atlas_examples(two_edge_cases())) {
    h.run(l);
    names.insert(triangulate_two_edge(l).name);
  }
  CHECK(names == std::set<std::string>(all_names.begin(), all_names.end()));
  CHECK(atlas_examples(two_edge_cases()).size() == all_names.size());
}

TEST_CASE("two-edge: leaves outside the canonical contract are rejected", "[cases][two-edge]") {
  CHECK_THROWS_AS(triangulate_two_edge(leaf(B(R(0)), c4())), Error);                  // e1 at c1
  CHECK_THROWS_AS(triangulate_two_edge(leaf(B(R(1)), B(Q(1, 2)))), Error);            // e2 left of e1
  CHECK_THROWS_AS(triangulate_two_edge(leaf(B(R(1)), c3())), Error);                  // e2 at c3
  CHECK_THROWS_AS(triangulate_two_edge(leaf(B(R(1)), c4(), {B(Q(1, 2))})), Error);    // point outside
  CHECK_THROWS_AS(triangulate_two_edge(leaf(B(Q(1, 2)), c4(), {B(Q(3, 2)), B(R(1))})), Error);  // unsorted
  CHECK_THROWS_AS(triangulate_two_edge(leaf(B(Q(1, 2)), c4(), {pt(R(1), Q(1, 2))})), Error);    // not on border
  CHECK_NOTHROW(triangulate_two_edge(leaf(B(Q(1, 2)), Rt(R(1)), {c4()})));             // c4 tolerated
}

TEST_CASE("two-edge: heavy random sweep", "[cases][two-edge][slow]") {
  Harness h;
  int tiny = 0, wide = 0;
  for (std::uint64_t seed = 100; seed < 110; ++seed) random_sweep(seed, 2000, 3, h, tiny, wide);
  for (long i = 1; i < 32; ++i)  // 5.5.1 with every 1/64 point between 1/16 endpoints
    for (long j = i + 1; j <= 32; ++j) {
      Two_edge_leaf l = leaf(B(Q(i, 16)), B(Q(j, 16)));
      for (long k = 4 * i + 1; k < 4 * j; ++k) l.side_points.push_back(B(Q(k, 64)));
      h.run(l);
    }
  for (long i = 1; i < 16; ++i)  // 5.5.2 with every 1/8 point on both sides
    for (long j = 1; j < 16; ++j) {
      Two_edge_leaf l = leaf(B(Q(i, 8)), Rt(Q(j, 8)));
      for (long k = i + 1; k < 16; ++k) l.side_points.push_back(B(Q(k, 8)));
      for (long k = 1; k < j; ++k) l.side_points.push_back(Rt(Q(k, 8)));
      h.run(l);
    }
  for (const std::string& n : all_names) CHECK(h.hits[n] > 0);
  CHECK(tiny > 0);
  CHECK(wide > 0);
}

TEST_CASE("two-edge: every case name is hit by the harness", "[cases][two-edge]") {
  Harness h;
  for (const Two_edge_leaf& l : atlas_examples(two_edge_cases())) h.run(l);  // so this case also stands alone
  for (const std::string& n : all_names) {
    INFO(n << ": " << global_hits()[n] << " harness inputs");
    CHECK(global_hits()[n] >= 1);
  }
  std::string summary;
  for (const auto& [n, c] : global_hits()) summary += n + ": " + std::to_string(c) + "  ";
  WARN("two-edge case hits: " << summary);
}

}  // namespace case_tests
