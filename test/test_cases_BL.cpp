// Section 5.2.1 (Below Left intersections): exhaustive exact harness for
// include/nonobtuse/internal/cases/adjacent_below_left.h. Every input is
// checked with cases::check_case (exact orientation, exact non-obtuseness,
// exact tiling); the lemmas the cases rest on are checked exactly at their
// extreme configurations.
#include <catch2/catch.hpp>

#include "support/case_tests.h"

#include <nonobtuse/internal/cases/adjacent_below_left.h>

#include <cstdint>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace nonobtuse;
using namespace nonobtuse::internal;
using namespace nonobtuse::internal::cases;

// The cases' number type, where it hides GMP's (support/case_tests.h).
namespace case_tests {

namespace {

One_edge_leaf big_leaf(const Rational& xb, const Rational& yl, int mask) {
  One_edge_leaf l{pt(Rational(0), yl), pt(xb, Rational(0)), {{false, false, false, false}}};
  for (int i = 0; i < 4; ++i) l.midpoint[std::size_t(i)] = (mask >> i) & 1;
  return l;
}

One_edge_leaf corner_leaf(const Rational& xb, const Rational& yl) {
  return One_edge_leaf{pt(xb, Rational(0)), pt(Rational(0), yl), {{false, false, false, false}}};
}

std::string describe(const One_edge_leaf& l) {
  std::string s = "leaf e1=" + to_string(l.e1) + " e2=" + to_string(l.e2) + " midpoints=";
  for (int i = 0; i < 4; ++i) s += l.midpoint[std::size_t(i)] ? "1" : "0";
  return s;
}

/// Midpoint sets meaningful for the region: m1 needs yl < 1, m4 needs xb < 1.
bool mask_allowed(const Rational& xb, const Rational& yl, int mask) {
  if ((mask & 1) && yl == 1) return false;
  if ((mask & 8) && xb == 1) return false;
  return true;
}

struct Harness {
  std::map<std::string, long> hits;
  long checked = 0;

  void check(const One_edge_leaf& leaf) {
    const Case_result r = triangulate_BL(leaf);
    const Tiling_result v = check_case(leaf, r);
    ++checked;
    ++hits[r.name];
    if (!v.ok) FAIL(describe(leaf) + " -> " + v.why);
    for (const Exact_triangle& t : r.triangles) {
      int rights = 0;
      check_triangle(t, &rights);
      if (t.right_by_construction && rights == 0)
        FAIL(describe(leaf) + " -> " + r.name + ": triangle flagged right has no right angle");
    }
  }

  /// Both sides of the chord, every meaningful midpoint set.
  void position(const Rational& xb, const Rational& yl) {
    REQUIRE(yl > 0);
    REQUIRE(yl <= xb);
    REQUIRE(xb <= 1);
    for (int mask = 0; mask < 16; ++mask)
      if (mask_allowed(xb, yl, mask)) check(big_leaf(xb, yl, mask));
    check(corner_leaf(xb, yl));
  }

  void require_all_cases_hit() const {
    for (const std::string& n : case_names(BL_cases())) {
      INFO("case " << n);
      const auto it = hits.find(n);
      REQUIRE(it != hits.end());
      REQUIRE(it->second > 0);
    }
    REQUIRE(hits.size() == case_names(BL_cases()).size());
  }

  void print(const char* title) const {
    std::cout << title << ": " << checked << " inputs\n";
    for (const auto& [n, c] : hits) std::cout << "  " << n << ": " << c << "\n";
  }
};

/// Random rational in (0, 1]: dyadic u / 2^k or p / q with q <= 10^6.
Rational random_unit(std::mt19937_64& g, bool dyadic) {
  if (dyadic) {
    const int k = std::uniform_int_distribution<int>(1, 40)(g);
    const std::uint64_t den = std::uint64_t(1) << k;
    const std::uint64_t num = std::uniform_int_distribution<std::uint64_t>(1, den)(g);
    Rational r(static_cast<unsigned long>(num));
    r /= Rational(static_cast<unsigned long>(den));
    return r;
  }
  const long q = std::uniform_int_distribution<long>(1, 1000000)(g);
  const long p = std::uniform_int_distribution<long>(1, q)(g);
  return ratio(p, q);
}

void random_positions(Harness& h, std::uint64_t seed, int n) {
  std::mt19937_64 g(seed);
  for (int i = 0; i < n; ++i) {
    const bool dyadic = i % 2 == 0;
    Rational a = random_unit(g, dyadic), b = random_unit(g, dyadic);
    if (a > b) std::swap(a, b);
    // Bias half of them into the obtuse region of Corollary 1 (yl < xb (1 - xb)),
    // where the b-subcases live.
    if (i % 4 < 2) {
      const Rational t = b * (1 - b);
      if (t > 0) a = t * a;
      if (a == 0 || a > b) continue;
    }
    h.position(b, a);
  }
}

Rational pow2(int k) {
  Rational r(1);
  for (int i = 0; i < k; ++i) r /= 2;
  return r;
}

}  // namespace

TEST_CASE("BL: every subcase and midpoint set on the 1/64 grid, thresholds, degenerate and random positions",
          "[cases][BL]") {
  Harness h;
  // All multiples of 1/64 (includes e1/e2 at midpoints, xb = 1/2, yl = xb).
  for (long xn = 1; xn <= 64; ++xn)
    for (long yn = 1; yn <= xn; ++yn) h.position(ratio(xn, 64), ratio(yn, 64));
  // Corollary 1 threshold yl = xb (1 - xb) exactly, and the BL-1.2b threshold
  // 2 yl = xb (1 - xb), with neighbours at 1/1024 and 2^-30.
  for (long xn = 1; xn < 64; ++xn) {
    const Rational xb = ratio(xn, 64);
    const Rational t = xb * (1 - xb);
    for (const Rational& base : {t, Rational(t / 2)})
      for (long k = -4; k <= 4; ++k)
        for (const Rational& step : {ratio(1, 1024), pow2(30)}) {
          const Rational yl = base + Rational(k) * step;
          if (yl > 0 && yl <= xb) h.position(xb, yl);
        }
  }
  // BL-2.6 b/c switch: xb near 1/2, yl in [0.19, 0.25] by 1/1024.
  for (long xn = 26; xn <= 38; ++xn)
    for (long yn = 194; yn <= 256; ++yn) {
      const Rational xb = ratio(xn, 64), yl = ratio(yn, 1024);
      if (yl <= xb) h.position(xb, yl);
    }
  // Degenerate: e2 at m4 (xb = 1), e1 at m1, chord along the anti-diagonal
  // direction (yl = xb), tiny chords and nearly flat chords.
  for (int k = 1; k <= 40; ++k) {
    const Rational e = pow2(k);
    h.position(Rational(1), e);
    h.position(e, e);
    h.position(Rational(1) - e, e);
    h.position(ratio(1, 2), e);
    if (k >= 3) {
      h.position(ratio(1, 2) + e / 4, ratio(1, 4) - e);
      h.position(ratio(1, 2) - e / 4, ratio(1, 4) - e);
    }
  }
  h.position(Rational(1), Rational(1));
  h.position(ratio(1, 2), ratio(1, 4));
  h.position(ratio(2, 5), ratio(4, 25));  // the text's BL-2.6b fails here (handled by BL-2.6c)
  // Random exact positions (fixed seeds): dyadic and non-dyadic.
  random_positions(h, 20240611, 3000);
  random_positions(h, 7, 3000);
  h.require_all_cases_hit();
  REQUIRE(h.checked > 100000);
  h.print("BL harness");
}

TEST_CASE("BL: heavier random sweep", "[cases][BL][slow]") {
  Harness h;
  random_positions(h, 12345, 30000);
  random_positions(h, 999, 30000);
  for (long xn = 1; xn <= 256; ++xn)
    for (long yn = 1; yn <= xn; yn += 3) h.position(ratio(xn, 256), ratio(yn, 256));
  h.require_all_cases_hit();
  h.print("BL slow harness");
}

TEST_CASE("BL: one atlas example per case name, each checked", "[cases][BL]") {
  const std::vector<One_edge_leaf> atlas = atlas_examples(BL_cases());
  const std::vector<std::string> names = case_names(BL_cases());
  REQUIRE(atlas.size() == names.size());
  for (std::size_t i = 0; i < atlas.size(); ++i) {
    const Case_result r = triangulate_BL(atlas[i]);
    INFO(describe(atlas[i]));
    REQUIRE(r.name == names[i]);
    const Tiling_result v = check_case(atlas[i], r);
    INFO(v.why);
    REQUIRE(v.ok);
  }
}

TEST_CASE("BL: contract violations are rejected", "[cases][BL]") {
  REQUIRE_THROWS_AS(triangulate_BL(big_leaf(ratio(1, 4), ratio(1, 2), 0)), Error);   // yl > xb
  REQUIRE_THROWS_AS(triangulate_BL(big_leaf(ratio(3, 2), ratio(1, 2), 0)), Error);   // xb > 1
  REQUIRE_THROWS_AS(triangulate_BL(big_leaf(Rational(1), ratio(1, 2), 8)), Error);   // m4 == e2
  REQUIRE_THROWS_AS(triangulate_BL(big_leaf(Rational(1), Rational(1), 1)), Error);   // m1 == e1
  One_edge_leaf c = corner_leaf(ratio(1, 2), ratio(1, 4));
  c.midpoint[1] = true;
  REQUIRE_THROWS_AS(triangulate_BL(c), Error);
}

// ------------------------------------------------------------------ lemmas, exactly

TEST_CASE("BL: Lemma 1 and Corollary 1 hold exactly", "[cases][BL]") {
  // Lemma 1, rectangle w x z, a = (w, z), e2 = (x, 0): the perpendicular to a e2
  // at e2 meets the left side at height y = x (w - x)/z, maximal at x = w/2.
  for (const auto& [w, z] : std::vector<std::pair<Rational, Rational>>{
           {Rational(1), Rational(1)}, {Rational(2), Rational(1)}, {ratio(3, 7), ratio(5, 3)}}) {
    const Point a = pt(w, z);
    for (long k = 0; k <= 64; ++k) {
      const Rational x = w * ratio(k, 64);
      const Rational y = x * (w - x) / z;
      const Point e2 = pt(x, Rational(0)), e1 = pt(Rational(0), y);
      REQUIRE(dot(e2, a, e1) == 0);  // right angle a e2 e1
      const Rational ymax = w * w / (4 * z);
      REQUIRE(y <= ymax);
      REQUIRE(ymax - y == (x - w / 2) * (x - w / 2) / z);
    }
  }
  // Corollary 1 in the 2x2 frame (a = centre): angle a e2 e1 not acute <=> y <= x(1-x).
  for (long xn = 1; xn < 64; ++xn)
    for (long yn = 1; yn <= 64 * 64; yn += 7) {
      const Rational x = ratio(xn, 64), y = ratio(yn, 64 * 64);
      const int s = sign(dot(pt(x, Rational(0)), center(), pt(Rational(0), y)));
      const Rational t = x * (1 - x);
      REQUIRE(s == sign(y - t));
    }
}

TEST_CASE("BL: Lemma 2 and the BL-1.3b choice p = (7/4, 1)", "[cases][BL]") {
  // Disk(b, c2) meets the horizontal bisector at x = (xb + sqrt(xb^2 + 4 (1 - yl)))/2,
  // at most (1 + sqrt 5)/2 (extreme b = m4): (1 + sqrt 5)/2 < 7/4 <=> 5 < (5/2)^2.
  REQUIRE(Rational(5) < ratio(25, 4));
  // At the extreme b = m4 both m3 = (2, 1) and p = (7/4, 1) are strictly outside Disk(b, c2).
  REQUIRE(dot(m3(), m4(), c2()) > 0);
  REQUIRE(dot(pt(ratio(7, 4), Rational(1)), m4(), c2()) > 0);
  // Over the whole obtuse region (yl < xb(1 - xb)), p is outside Disk(b, c2),
  // in the right angle at b, and b is in acute position to p c4.
  const Point p = pt(ratio(7, 4), Rational(1));
  for (long xn = 1; xn < 256; ++xn)
    for (long yn = 1; yn < 256; ++yn) {
      const Rational xb = ratio(xn, 256), yl = ratio(yn, 1024);
      if (!(yl < xb * (1 - xb))) continue;
      const Point b = pt(xb, yl);
      REQUIRE(dot(p, b, c2()) >= 0);
      REQUIRE(dot(b, p, c2()) >= 0);
      REQUIRE(check_triangle(Exact_triangle{{{b, c4(), p}}, false}) == Triangle_verdict::ok);
    }
}

TEST_CASE("BL: BL-2.1b bound b outside Disk(a, c4) and BL-1.2 bounds", "[cases][BL]") {
  // b outside Disk(a, c4) <=> (1 - xb)(2 - xb) >= yl (1 - yl); equality only at
  // the excluded limit b = m4.
  REQUIRE((1 - Rational(1)) * (2 - Rational(1)) == 0);
  for (long xn = 1; xn < 512; ++xn) {
    const Rational xb = ratio(xn, 512);
    const Rational t = xb * (1 - xb);  // supremum of yl (Corollary 1)
    const Rational lhs = (1 - xb) * (2 - xb), rhs = t * (1 - t);
    REQUIRE(lhs > rhs);
    // BL-1.2b: for xb >= 1/2 and yl in (t/2, t), angle at e1 of (e1, e2, m2) is acute.
    if (xb >= ratio(1, 2)) {
      for (const Rational& yl : {Rational(t / 2), t}) {
        const Rational e1_angle = xb - 2 * yl + yl * yl;
        REQUIRE(e1_angle > 0);
      }
    }
    // BL-1.2c: b outside Disk(m2, c4) when 2 yl <= t: (1-xb)(2-xb) + yl^2 - 2 yl >= 0.
    const Rational yl = t / 2;
    const Rational d = (1 - xb) * (2 - xb) + yl * yl - 2 * yl;
    REQUIRE(d > 0);
  }
  // The text's threshold "xb >= 1/2" is needed: at xb = 1/4, yl just below
  // t = 3/16 the triangle (e1, e2, m2) of BL-1.2b is obtuse at e1.
  const Rational xb = ratio(1, 4), yl = ratio(3, 16) - ratio(1, 1024);
  REQUIRE(check_triangle(Exact_triangle{{{pt(Rational(0), yl), pt(xb, Rational(0)), m2()}}, false}) ==
          Triangle_verdict::obtuse);
}

TEST_CASE("BL: BL-2.6 thresholds, exactly", "[cases][BL]") {
  // BL-2.6c holds iff z^2 - 3 z + 1 >= 0 for z = yl + xb (1 - xb)/(2 - yl); z is
  // largest at xb = 1/2: z = yl + 1/(4 (2 - yl)), increasing in yl, and
  // g(z) = z^2 - 3z + 1 decreases for z < 3/2. So BL-2.6c holds for all xb iff
  // yl <= y*, 4 y*^2 - (8 + 4 c0) y* + 8 c0 - 1 = 0, c0 = (3 - sqrt 5)/2, y* = 0.23993...
  auto g_worst = [](const Rational& yl) -> Rational {
    const Rational z = yl + 1 / (4 * (2 - yl));
    return z * z - 3 * z + 1;
  };
  REQUIRE(g_worst(ratio(2399, 10000)) > 0);
  REQUIRE(g_worst(ratio(2400, 10000)) < 0);
  REQUIRE(g_worst(ratio(2343, 10000)) > 0);  // the paper's threshold is inside
  REQUIRE(g_worst(ratio(15, 64)) > 0);
  // BL-2.6b holds iff p.x^2 >= 1 - yl, p.x = xb + yl/xb; p.x^2 - 4 yl = (xb - yl/xb)^2,
  // so it holds for all xb once 4 yl >= 1 - yl, i.e. yl >= 1/5, and fails at
  // xb = sqrt(yl) for yl < 1/5: exact counterexample (xb, yl) = (2/5, 4/25).
  for (long xn = 1; xn < 1024; ++xn) {
    const Rational xb = ratio(xn, 1024);
    for (const Rational& yl : {ratio(1, 5), ratio(2343, 10000), Rational(xb * (1 - xb))}) {
      if (!(yl <= xb * (1 - xb))) continue;
      const Rational px = xb + yl / xb;
      REQUIRE(px * px - 4 * yl == (xb - yl / xb) * (xb - yl / xb));
      REQUIRE(px * px >= 1 - yl);
    }
  }
  {
    BL_frame f{ratio(2, 5), ratio(4, 25), pt(Rational(0), ratio(4, 25)), pt(ratio(2, 5), Rational(0)),
               pt(ratio(2, 5), ratio(4, 25)), {{false, false, true, true}}};
    const One_edge_leaf leaf = big_leaf(f.xb, f.yl, 12);
    REQUIRE_FALSE(
        check_case(leaf, construct_named(BL_cases(), "BL-2.6b", f)).ok);  // regression: the text's b below 1/5
    REQUIRE(check_case(leaf, construct_named(BL_cases(), "BL-2.6c", f)).ok);
    REQUIRE(triangulate_BL(leaf).name == "BL-2.6c");
  }
  // The paper's own split (c iff yl < 0.2343, exactly 2343/10000) holds too.
  const Rational y0 = ratio(2343, 10000);
  long n = 0;
  for (long xn = 1; xn < 128; ++xn)
    for (long yn = 1; yn < 512; ++yn) {
      const Rational xb = ratio(xn, 128), yl = ratio(yn, 2048);
      if (!(yl < xb * (1 - xb))) continue;
      BL_frame f{xb, yl, pt(Rational(0), yl), pt(xb, Rational(0)), pt(xb, yl), {{false, false, true, true}}};
      const One_edge_leaf leaf = big_leaf(xb, yl, 12);
      const Case_result r =
          yl < y0 ? construct_named(BL_cases(), "BL-2.6c", f) : construct_named(BL_cases(), "BL-2.6b", f);
      const Tiling_result v = check_case(leaf, r);
      if (!v.ok) FAIL(describe(leaf) + " -> " + v.why);
      ++n;
    }
  REQUIRE(n > 1000);
}

TEST_CASE("BL: the text's edge list for BL-2.4 cannot belong to {m3, m4}", "[cases][BL]") {
  // "b must be in acute position to m3 m4": false for b in the lower-left
  // quadrant below x + y = 1, e.g. b = (1/2, 1/8) (obtuse at m4). Hence BL-2.4
  // is {m2, m3} (lexicographic numbering), with edges m3 c4, m2 m3, c2 m2.
  const Point b = pt(ratio(1, 2), ratio(1, 8));
  REQUIRE(check_triangle(Exact_triangle{{{b, m4(), m3()}}, false}) == Triangle_verdict::obtuse);
}

TEST_CASE("BL: BL-2.3 and BL-1.4b Steiner points stay where the proofs need them", "[cases][BL]") {
  for (long xn = 1; xn < 256; ++xn)
    for (long yn = 1; yn < 256; ++yn) {
      const Rational xb = ratio(xn, 256), yl = ratio(yn, 1024);
      if (!(yl < xb * (1 - xb))) continue;
      BL_frame f{xb, yl, pt(Rational(0), yl), pt(xb, Rational(0)), pt(xb, yl), {{false, false, false, false}}};
      const Point p = bl::p_perpendicular_chord_at_e2(f);
      REQUIRE(p.x < 1);                        // Corollary 1
      REQUIRE(dot(f.B, f.L, p) == 0);          // right angle e1 e2 p
      const Point q = bl::p_perpendicular_c2b_at_b(f);
      REQUIRE(q.y < 1);
      REQUIRE(dot(f.b, c2(), q) == 0);         // right angle c2 b q
      // BL-2.3d*: the identities of its proof, exactly.
      const Rational eps = 1 - xb, s = yl * (1 - yl) / eps;
      const Point P = BL_2_3d_P(f), a = center();
      REQUIRE(P.x > 0);
      REQUIRE(P.x < xb);
      REQUIRE(P.y == yl);
      REQUIRE(dot(f.B, a, P) == yl * yl);      // acute at e2
      REQUIRE(dot(P, f.B, a) == s * s);        // acute at P
      REQUIRE(dot(a, f.B, P) > 0);
      REQUIRE(dot(P, a, m1()) > 0);            // (P, a, m1) acute at P
      REQUIRE(dot(f.L, f.B, P) == P.x * xb);   // foot Q strictly inside the chord
      REQUIRE(dot(f.B, f.L, P) == s * xb + yl * yl);
      REQUIRE(cross(f.L, f.B, P) == yl * P.x); // P strictly above the chord
      REQUIRE(cross(f.B, a, P) == eps * yl + s);  // P left of e2 -> a
      const Point Q = BL_foot(P, f.L, f.B);
      REQUIRE(dot(Q, f.L, P) == 0);
      REQUIRE(dot(Q, f.B, P) == 0);
    }
}

TEST_CASE("BL: BL-2.3 former open gap, regression (7/8, 1/32)", "[cases][BL]") {
  // Exact counterexample for both BL-2.3b* and BL-2.3c*: (xb, yl) = (7/8, 1/32).
  // BL-2.3d* closes it.
  const Rational xb = ratio(7, 8), yl = ratio(1, 32);
  const One_edge_leaf leaf = big_leaf(xb, yl, 9);
  const BL_frame f{xb, yl, leaf.e1, leaf.e2, pt(xb, yl), leaf.midpoint};
  REQUIRE(yl < xb * (1 - xb));
  REQUIRE_FALSE(BL_2_3_b_outside_disk_m4_a(f));
  REQUIRE_FALSE(BL_2_3c_q_p_c3_not_obtuse(f));
  REQUIRE_FALSE(check_case(leaf, construct_named(BL_cases(), "BL-2.3b*", f)).ok);
  REQUIRE_FALSE(check_case(leaf, construct_named(BL_cases(), "BL-2.3c*", f)).ok);
  const Case_result r = triangulate_BL(leaf);
  REQUIRE(r.name == "BL-2.3d*");
  const Tiling_result v = check_case(leaf, r);
  INFO(v.why);
  REQUIRE(v.ok);
  // P = (xb - yl (1 - yl)/(1 - xb), yl): 7/8 - (31/1024)/(1/8) = 7/8 - 31/128 = 81/128.
  REQUIRE(BL_2_3d_P(f) == pt(ratio(81, 128), yl));
}

namespace {
/// The former open gap: obtuse, b inside Disk(m4, a) and (q, p, c3) of BL-2.3c* obtuse.
bool former_gap(const BL_frame& f) {
  return bl::angle_a_e2_e1_obtuse(f) && !BL_2_3_b_outside_disk_m4_a(f) && !BL_2_3c_q_p_c3_not_obtuse(f);
}

BL_frame frame_2_3(const Rational& xb, const Rational& yl) {
  return BL_frame{xb, yl, pt(Rational(0), yl), pt(xb, Rational(0)), pt(xb, yl), {{true, false, false, true}}};
}

/// triangulate_BL on {m1, m4} (through the harness) and BL-2.3d* on its own,
/// both exact; BL-2.3d* must be chosen exactly on the former gap.
void check_2_3(Harness& h, const Rational& xb, const Rational& yl, long& gap) {
  const BL_frame f = frame_2_3(xb, yl);
  const One_edge_leaf leaf = big_leaf(xb, yl, 9);
  h.check(leaf);
  const bool in_gap = former_gap(f);
  gap += in_gap;
  if ((triangulate_BL(leaf).name == "BL-2.3d*") != in_gap) FAIL(describe(leaf) + ": BL-2.3d* not used exactly on the former gap");
  if (bl::angle_a_e2_e1_obtuse(f)) {
    const Tiling_result v = check_case(leaf, construct_named(BL_cases(), "BL-2.3d*", f));
    if (!v.ok) FAIL(describe(leaf) + " -> BL-2.3d* on its own: " + v.why);
  }
}
}  // namespace

TEST_CASE("BL: BL-2.3 former gap, every 1/1024 position with xb >= 3/4, extremes and random rationals",
          "[cases][BL]") {
  Harness h;
  long gap = 0;
  // Every multiple of 1/1024 with xb in [3/4, 1) and yl up to just above the Corollary 1 threshold.
  for (long xn = 768; xn < 1024; ++xn) {
    const Rational xb = ratio(xn, 1024);
    for (long yn = 1; yn <= xn; ++yn) {
      const Rational yl = ratio(yn, 1024);
      if (yl > xb * (1 - xb) + ratio(4, 1024)) break;
      check_2_3(h, xb, yl, gap);
    }
  }
  const long grid_gap = gap;
  // Extremes: e2 close to m4 (eps = 2^-k), yl tiny, on the Disk(m4, a) boundary
  // region (yl ~ eps^2, eps^(3/2)) and just below the Corollary 1 threshold.
  for (int k = 2; k <= 40; ++k) {
    const Rational eps = pow2(k), xb = 1 - eps;
    const Rational t = xb * eps;
    std::vector<Rational> yls{Rational(eps * eps), Rational(eps * eps * 2), Rational(eps * eps / 2),
                              Rational(eps * eps * eps), pow2(k + k / 2), Rational(t / 2), Rational(t - pow2(60)),
                              Rational(t - eps * eps * eps), Rational(t * ratio(3, 4))};
    for (const Rational& yl : yls)
      if (yl > 0 && yl <= xb) check_2_3(h, xb, yl, gap);
  }
  // Random rationals in the band xb in (3/4, 1), yl = u xb (1 - xb): dyadic and p/q.
  std::mt19937_64 g(20250101);
  for (int i = 0; i < 4000; ++i) {
    const bool dyadic = i % 2 == 0;
    const Rational u = random_unit(g, dyadic), v = random_unit(g, dyadic);
    const Rational xb = ratio(3, 4) + v / 4;
    if (xb >= 1) continue;
    const Rational yl = u * xb * (1 - xb);
    if (yl > 0 && yl <= xb) check_2_3(h, xb, yl, gap);
  }
  std::cout << "BL-2.3 former gap sweep: " << h.checked << " inputs, " << gap << " in the former gap (" << grid_gap
            << " on the 1/1024 grid), BL-2.3d* hits " << h.hits["BL-2.3d*"] << "\n";
  REQUIRE(grid_gap > 8000);
  REQUIRE(h.hits["BL-2.3d*"] == gap);
}

TEST_CASE("BL: BL-2.3d* holds on the whole obtuse region (1/1024 grid)", "[cases][BL][slow]") {
  long n = 0;
  for (long xn = 1; xn < 1024; ++xn) {
    const Rational xb = ratio(xn, 1024);
    for (long yn = 1; yn <= xn; ++yn) {
      const Rational yl = ratio(yn, 1024);
      const BL_frame f = frame_2_3(xb, yl);
      if (!bl::angle_a_e2_e1_obtuse(f)) break;
      const Tiling_result v = check_case(big_leaf(xb, yl, 9), construct_named(BL_cases(), "BL-2.3d*", f));
      if (!v.ok) FAIL(describe(big_leaf(xb, yl, 9)) + " -> " + v.why);
      ++n;
    }
  }
  REQUIRE(n > 170000);
}

}  // namespace case_tests
