// Section 5.3 (Case 1b, opposing intersections): exhaustive exact harness for
// BA-0 .. BA-2b, BB-0 .. BB-3, BB'-0, BB'-1 (include/nonobtuse/internal/cases/opposite.h).
//
// Every input is a chord (0, yl) <-> (2, yr) in both directions with every
// meaningful midpoint set; the verdict is cases::check_case (exact). The
// claims of the text each case rests on are checked exactly at their extreme
// configurations in separate test cases.
#include <nonobtuse/internal/cases/opposite.h>

#include <catch2/catch.hpp>

#include "support/case_tests.h"

#include <algorithm>
#include <iostream>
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

Rational q(long n, long d) { return ratio(n, d); }

const std::vector<std::string> opposite_case_names = case_names(opposite_cases());

std::string describe(const One_edge_leaf& leaf) {
  std::string s = "leaf e1 = " + to_string(leaf.e1) + ", e2 = " + to_string(leaf.e2) + ", midpoints {";
  for (int i = 0; i < 4; ++i)
    if (leaf.midpoint[std::size_t(i)]) s += " m" + std::to_string(i + 1);
  return s + " }";
}

/// Is midpoint i strictly inside the region's border stretch e2 -> e1 (the
/// framework's own parametrisation, independent of opposite.h's routing)?
bool meaningful(const One_edge_leaf& leaf, int i) {
  const Rational t2 = border_param(leaf.e2);
  Rational t1 = border_param(leaf.e1);
  if (t1 <= t2) t1 += 8;
  Rational tm = border_param(midpoint(i));
  if (tm <= t2) tm += 8;
  return t2 < tm && tm < t1;
}

/// The distinct contract-conforming flag sets among the 16 combinations.
std::vector<One_edge_leaf> with_all_midpoint_sets(const Point& e1, const Point& e2) {
  std::set<unsigned> seen;
  std::vector<One_edge_leaf> out;
  for (unsigned mask = 0; mask < 16; ++mask) {
    One_edge_leaf leaf{e1, e2, {{false, false, false, false}}};
    unsigned used = 0;
    for (int i = 0; i < 4; ++i)
      if ((mask >> i & 1u) && meaningful(leaf, i)) {
        leaf.midpoint[std::size_t(i)] = true;
        used |= 1u << i;
      }
    if (seen.insert(used).second) out.push_back(leaf);
  }
  return out;
}

bool in_contract(const Rational& yl, const Rational& yr) {
  return yl >= 0 && yl <= 2 && yr >= 0 && yr <= 2 && !(yl == yr && (yl == 0 || yl == 2));
}

/// Runs and checks leaves; counts inputs per case name and per variant
/// (name, triangle count, corner entry of the normal form).
struct Harness {
  std::map<std::string, long> hits;
  std::map<std::string, long> variants;
  long inputs = 0;

  void run(const One_edge_leaf& leaf) {
    Case_result r;
    try {
      r = triangulate_opposite(leaf);
    } catch (const std::exception& e) {
      INFO(describe(leaf) << ": " << e.what());
      REQUIRE(false);
    }
    const Tiling_result v = check_case(leaf, r);
    if (!v.ok) {
      INFO(describe(leaf) << "\n  " << v.why);
      REQUIRE(v.ok);
    }
    // The flag right_by_construction must be honest.
    for (const Exact_triangle& t : r.triangles)
      if (t.right_by_construction) {
        int rights = 0;
        check_triangle(t, &rights);
        if (rights == 0) {
          INFO(describe(leaf) << ": " << r.name << " flags a non-right triangle " << to_string(t.v[0])
                              << to_string(t.v[1]) << to_string(t.v[2]));
          REQUIRE(rights > 0);
        }
      }
    ++inputs;
    ++hits[r.name];
    const Opposite_normal_form f = opposite_normal_form(leaf).first;
    std::string key = r.name + " n=" + std::to_string(r.triangles.size());
    if (f.yl == 0) key += " L=c1";
    if (f.upper && f.yr == 2) key += " R=c3";
    ++variants[key];
  }

  /// Both directions, every meaningful midpoint set.
  void chord(const Rational& yl, const Rational& yr) {
    if (!in_contract(yl, yr)) return;
    const Point l = pt(Rational(0), yl), r = pt(Rational(2), yr);
    for (const One_edge_leaf& leaf : with_all_midpoint_sets(l, r)) run(leaf);
    for (const One_edge_leaf& leaf : with_all_midpoint_sets(r, l)) run(leaf);
  }

  void require_all_names_hit() const {
    for (const std::string& n : opposite_case_names) {
      INFO("case " << n << " is never hit");
      REQUIRE(hits.count(n) == 1);
    }
    for (const auto& [n, c] : hits) {
      INFO("unexpected case name " << n);
      REQUIRE(std::find(opposite_case_names.begin(), opposite_case_names.end(), n) != opposite_case_names.end());
    }
  }

  void print(const char* title) const {
    std::cout << "[opposite] " << title << ": " << inputs << " inputs\n";
    for (const std::string& n : opposite_case_names) {
      auto it = hits.find(n);
      std::cout << "  " << n << ": " << (it == hits.end() ? 0 : it->second) << "\n";
    }
  }
};

/// Points of [0, 2] near the thresholds of this family: 0, 1, 2 (corners,
/// midpoints) at steps of 1/1024, plus the grid multiples of 1/step.
std::vector<Rational> sweep_values(long step) {
  std::set<std::pair<long, long>> keys;  // dedup by value via a canonical fraction
  std::vector<Rational> v;
  auto add = [&](const Rational& x) {
    if (x < 0 || x > 2) return;
    const std::pair<long, long> k{x.get_num().get_si(), x.get_den().get_si()};
    if (keys.insert(k).second) v.push_back(x);
  };
  for (long i = 0; i <= 2 * step; ++i) add(q(i, step));
  for (long k = 0; k <= 8; ++k)
    for (long c : {0L, 1L, 2L}) {
      add(Rational(c) + q(k, 1024));
      add(Rational(c) - q(k, 1024));
    }
  return v;
}

}  // namespace

// ---------------------------------------------------------------------------

TEST_CASE("opposite: grid, thresholds, corners and midpoints (5.3 all subcases)", "[cases][opposite][BA][BB]") {
  Harness h;
  // Dyadic grid 1/32 plus 1/1024 steps at 0, 1 and 2, all pairs.
  const std::vector<Rational> vals = sweep_values(32);
  for (const Rational& yl : vals)
    for (const Rational& yr : vals) h.chord(yl, yr);
  // Chords through the centre (yl + yr = 2): BA-2a / BA-2b boundary, p = a.
  for (long i = 0; i <= 256; ++i) h.chord(q(i, 128), 2 - q(i, 128));
  // Horizontal chords (slope 0: right angles at L in BB, at c4 in BB').
  for (long i = 0; i <= 256; ++i) h.chord(q(i, 128), q(i, 128));
  // BA-1.2 split threshold: angle e1 m2 e2 right iff (2 - yl)(2 - yr) = 1;
  // yl = 2 - s, yr = 2 - 1/s with 1 < s <= 2.
  for (long n = 65; n <= 128; ++n) {
    const Rational s = q(n, 64);
    h.chord(2 - s, 2 - 1 / s);
    h.chord(2 - s, 2 - 1 / s + q(1, 4096));
    h.chord(2 - s, 2 - 1 / s - q(1, 4096));
  }
  // BA-2b split threshold: angle p m2 e2 right iff p.x + 1 = yr, i.e.
  // yl = (2 + yr - yr^2) / (3 - yr), 1 < yr <= 2.
  for (long n = 65; n <= 128; ++n) {
    const Rational yr = q(n, 64);
    const Rational yl = (2 + yr - yr * yr) / (3 - yr);
    h.chord(yl, yr);
    h.chord(yl + q(1, 4096), yr);
    h.chord(yl - q(1, 4096), yr);
  }
  h.print("deterministic sweep");
  h.require_all_names_hit();
  // Every variant that can exist must have been produced, and nothing else:
  // corner entries (normal form L = c1, R = c3) and note 1 split or not. Not
  // reachable by geometry: BA-2a with R = c3 (a would be below L c3), BA-2b
  // with L = c1 other than the diagonal (a would be above c1 R), BB with
  // R = c3 (yr <= 1), and the BA-1.2 split/no-split distinction when R = c3
  // (the angle at m2 is then always obtuse).
  const std::set<std::string> expected{
      "BA-0 n=2",         "BA-0 n=2 L=c1",     "BA-0 n=1 R=c3",       "BA-0 n=1 L=c1 R=c3",   "BA-1.1 n=4",
      "BA-1.1 n=4 L=c1",  "BA-1.1 n=3 R=c3",   "BA-1.1 n=3 L=c1 R=c3", "BA-1.2 n=3",          "BA-1.2 n=4",
      "BA-1.2 n=3 L=c1",  "BA-1.2 n=4 L=c1",   "BA-1.2 n=3 R=c3",     "BA-1.2 n=3 L=c1 R=c3", "BA-2a n=7",
      "BA-2a n=7 L=c1",   "BA-2b n=5",         "BA-2b n=6",           "BA-2b n=5 R=c3",       "BA-2b n=4 L=c1 R=c3",
      "BB-0 n=2",         "BB-0 n=2 L=c1",     "BB-1.1 n=3",          "BB-1.1 n=3 L=c1",      "BB-1.2 n=3",
      "BB-1.2 n=3 L=c1",  "BB-1.3 n=6",        "BB-1.3 n=6 L=c1",     "BB-2.1 n=4",           "BB-2.1 n=4 L=c1",
      "BB-2.2 n=4",       "BB-2.2 n=4 L=c1",   "BB-2.3 n=7",          "BB-2.3 n=7 L=c1",      "BB-3 n=5",
      "BB-3 n=5 L=c1",    "BB'-0 n=2",         "BB'-0 n=1 L=c1",      "BB'-1 n=4",            "BB'-1 n=3 L=c1"};
  for (const std::string& k : expected) {
    INFO("variant never produced: " << k);
    CHECK(h.variants.count(k) == 1);
  }
  for (const auto& [k, n] : h.variants) {
    INFO("unexpected variant: " << k << " (" << n << " inputs)");
    CHECK(expected.count(k) == 1);
  }
}

TEST_CASE("opposite: every midpoint value on every side, both directions, named leaves", "[cases][opposite][BA][BB]") {
  Harness h;
  // The special chords of the contract: diagonals, corner entries, midpoint
  // entries, the bisector.
  const std::vector<std::pair<Rational, Rational>> special{
      {0, 2}, {2, 0}, {0, 1}, {1, 0}, {2, 1}, {1, 2}, {1, 1}, {0, q(3, 10)}, {q(3, 10), 0}, {2, q(3, 10)},
      {q(3, 10), 2}, {1, q(1, 3)}, {q(1, 3), 1}, {1, q(5, 3)}, {q(5, 3), 1}, {0, q(17, 10)}, {q(17, 10), 0}};
  for (const auto& [yl, yr] : special) h.chord(yl, yr);
  REQUIRE(h.inputs > 0);
  // The bisector chord is BB (domain side) in both directions; a midpoint
  // endpoint takes the class of the other endpoint.
  CHECK(triangulate_opposite(One_edge_leaf{m1(), m3(), {{false, true, false, false}}}).name == "BB-1.2");
  CHECK(triangulate_opposite(One_edge_leaf{m3(), m1(), {{false, false, false, true}}}).name == "BB-1.2");
  CHECK(triangulate_opposite(One_edge_leaf{m1(), m3(), {{false, false, false, false}}}).name == "BB-0");
  CHECK(triangulate_opposite(One_edge_leaf{pt(Rational(0), q(1, 2)), m3(), {{true, false, false, false}}}).name ==
        "BB-1.1");  // yl < 1 = yr: below-below
  CHECK(triangulate_opposite(One_edge_leaf{m1(), pt(Rational(2), q(3, 2)), {{false, true, false, false}}}).name ==
        "BB'-1");  // yl = 1 < yr: above-above; its upper side (m2) is BB' (m4) after the pi-rotation
  // Lower side of that chord (m3 and m4 on its border): the pi-rotation makes
  // it the upper side of (0, 1/2) -> (2, 1) with m1 (from m3) and m2 (from m4).
  CHECK(triangulate_opposite(One_edge_leaf{pt(Rational(2), q(3, 2)), m1(), {{false, false, true, true}}}).name ==
        "BB-2.1");
  // Diagonals.
  CHECK(triangulate_opposite(One_edge_leaf{c1(), c3(), {{true, true, false, false}}}).name == "BA-2b");
  CHECK(triangulate_opposite(One_edge_leaf{c2(), c4(), {{false, true, true, false}}}).name == "BA-2b");
  CHECK(triangulate_opposite(One_edge_leaf{c4(), c2(), {{true, false, false, true}}}).name == "BA-2b");
}

TEST_CASE("opposite: random exact positions (dyadic and non-dyadic)", "[cases][opposite][BA][BB]") {
  Harness h;
  std::mt19937_64 rng(20240531);
  auto dyadic = [&]() -> Rational {
    const int k = int(rng() % 21);  // denominators 2^0 .. 2^20
    const long den = 1L << k;
    return q(long(rng() % std::uint64_t(2 * den + 1)), den);
  };
  auto general = [&]() -> Rational {
    const long den = 1 + long(rng() % 1000000);
    return q(long(rng() % std::uint64_t(2 * den + 1)), den);
  };
  const std::vector<Rational> fixed{0, 1, 2};
  for (int i = 0; i < 1500; ++i) {
    h.chord(dyadic(), dyadic());
    h.chord(general(), general());
    // One endpoint at a corner or a midpoint.
    h.chord(fixed[rng() % 3], general());
    h.chord(general(), fixed[rng() % 3]);
    // Through the centre, horizontal.
    const Rational t = general();
    h.chord(t, 2 - t);
    h.chord(t, t);
  }
  h.print("random");
  h.require_all_names_hit();
}

TEST_CASE("opposite: heavy random sweep", "[cases][opposite][BA][BB][slow]") {
  Harness h;
  std::mt19937_64 rng(77);
  auto general = [&]() -> Rational {
    const long den = 1 + long(rng() % 1000000);
    return q(long(rng() % std::uint64_t(2 * den + 1)), den);
  };
  for (int i = 0; i < 30000; ++i) {
    h.chord(general(), general());
    const Rational t = general();
    h.chord(t, 2 - t);
  }
  const std::vector<Rational> vals = sweep_values(64);
  for (const Rational& yl : vals)
    for (const Rational& yr : vals) h.chord(yl, yr);
  h.print("heavy");
  h.require_all_names_hit();
}

// ---------------------------------------------------------------------------
// The claims of the text, exactly, at their extreme configurations.

namespace {
/// Definition 8: c is in acute position w.r.t. ab (between the perpendiculars
/// at a and b, and on or outside Disk(a, b)).
bool acute_position(const Point& c, const Point& a, const Point& b) {
  return dot(a, c, b) >= 0 && dot(b, c, a) >= 0 && dot(c, a, b) >= 0;
}
Point L(const Rational& y) { return pt(Rational(0), y); }
Point R(const Rational& y) { return pt(Rational(2), y); }

/// Below-below positions (0 <= yl <= yr <= 1, not both 0), extremes first.
std::vector<std::pair<Rational, Rational>> bb_positions() {
  std::vector<std::pair<Rational, Rational>> v{{0, q(1, 1 << 20)}, {0, 1}, {1, 1}, {q(1, 2), q(1, 2)},
                                               {q(1, 1 << 20), q(1, 1 << 20)}, {0, q(1, 2)}, {q(1, 2), 1}};
  for (long i = 0; i <= 64; ++i)
    for (long j = i; j <= 64; ++j)
      if (j > 0) v.push_back({q(i, 64), q(j, 64)});
  return v;
}
/// Below-above positions (0 <= yl < 1 < yr <= 2), extremes first.
std::vector<std::pair<Rational, Rational>> ba_positions() {
  const Rational e = q(1, 1 << 20);
  std::vector<std::pair<Rational, Rational>> v{{0, 2}, {0, 1 + e}, {1 - e, 2}, {1 - e, 1 + e}, {0, q(3, 2)}};
  for (long i = 0; i < 64; ++i)
    for (long j = 65; j <= 128; ++j) v.push_back({q(i, 64), q(j, 64)});
  return v;
}
}  // namespace

TEST_CASE("opposite: Definition 8 and Note 1 are exact", "[cases][opposite]") {
  // Definition 8 is the non-obtuse test: acute_position(c, a, b) iff triangle (a, b, c) is not obtuse.
  std::mt19937_64 rng(5);
  for (int i = 0; i < 2000; ++i) {
    auto r = [&]() { return q(long(rng() % 33), 16); };
    const Point a = pt(r(), r()), b = pt(r(), r()), c = pt(r(), r());
    if (orientation(a, b, c) == 0) continue;
    const Exact_triangle t{{{a, b, c}}, false};
    const Exact_triangle tt = orientation(a, b, c) > 0 ? t : Exact_triangle{{{a, c, b}}, false};
    REQUIRE(acute_position(c, a, b) == (check_triangle(tt) == Triangle_verdict::ok));
    // Note 1: an obtuse angle at c splits at the foot, strictly inside ab,
    // into two triangles right at the foot.
    if (dot(c, a, b) < 0) {
      const Point f = opposite_detail::foot(c, a, b);
      REQUIRE(cross(a, b, f) == 0);
      REQUIRE(dot(f, a, b) < 0);  // strictly between a and b
      REQUIRE(dot(f, a, c) == 0);
      REQUIRE(dot(f, b, c) == 0);
    }
  }
}

TEST_CASE("opposite: BA claims (5.3.1) at their extremes", "[cases][opposite][BA]") {
  for (const auto& [yl, yr] : ba_positions()) {
    INFO("yl = " << yl << ", yr = " << yr);
    // BA-0: e2 in acute position relative to c2 e1.
    REQUIRE(acute_position(R(yr), c2(), L(yl)));
    // BA-1.1: e2 in acute position to c2 m1; angle e1 m1 e2 obtuse.
    REQUIRE(acute_position(R(yr), c2(), m1()));
    REQUIRE(dot(m1(), L(yl), R(yr)) < 0);
    // BA-1.2: angles e2 e1 m2 and m2 e2 e1 acute (strictly).
    REQUIRE(dot(L(yl), R(yr), m2()) > 0);
    REQUIRE(dot(R(yr), L(yl), m2()) > 0);
    // BA-2a: e2 in acute position to a m2; angle e1 a e2 obtuse.
    REQUIRE(acute_position(R(yr), center(), m2()));
    REQUIRE(dot(center(), L(yl), R(yr)) < 0);
    // BA-2b: if a is not strictly in the domain, p (chord at y = 1) has
    // 0 < p.x <= 1, is in acute position to c2 m2, and angle e2 p m2 is acute;
    // angle m2 p m1 is not acute (right exactly when p = a).
    if (orientation(L(yl), R(yr), center()) <= 0) {
      const Point p = pt(Rational(2 * (1 - yl) / (yr - yl)), Rational(1));
      REQUIRE(p.x > 0);
      REQUIRE(p.x <= 1);
      REQUIRE(acute_position(p, c2(), m2()));
      REQUIRE(dot(p, R(yr), m2()) > 0);
      REQUIRE(dot(p, m2(), m1()) <= 0);
      REQUIRE((dot(p, m2(), m1()) == 0) == (p == center()));
    }
  }
  // Extremes where the claims become tight:
  // angle e1 m1 e2 is right when e1 reaches m1 (yl = 1): why yl = 1 < yr is
  // routed to above-above, not BA-1.1.
  CHECK(dot(m1(), m1(), R(q(3, 2))) == 0);
  // BA-1.2: angle e1 m2 e2 is exactly right on (2 - yl)(2 - yr) = 1.
  CHECK(dot(m2(), L(0), R(q(3, 2))) == 0);
  CHECK(dot(m2(), L(q(1, 2)), R(q(4, 3))) == 0);
  CHECK(dot(m2(), L(0), R(q(3, 2) + q(1, 1024))) < 0);  // obtuse: note 1 splits
  CHECK(dot(m2(), L(0), R(q(3, 2) - q(1, 1024))) > 0);
  // The text's "angle m2 p m1 is certainly obtuse" is only "not acute": p = a.
  CHECK(dot(center(), m2(), m1()) == 0);
  CHECK(triangulate_opposite(One_edge_leaf{L(q(1, 2)), R(q(3, 2)), {{true, true, false, false}}}).name == "BA-2b");
}

TEST_CASE("opposite: BB and BB' claims (5.3.2) at their extremes", "[cases][opposite][BB]") {
  for (const auto& [yl, yr] : bb_positions()) {
    INFO("yl = " << yl << ", yr = " << yr);
    // BB-0: slope >= 0 puts e2 in acute position to c2 e1.
    REQUIRE(acute_position(R(yr), c2(), L(yl)));
    // BB-1.1: m1 in acute position to c3 e2; e2 in acute position to m1 e1.
    REQUIRE(acute_position(m1(), c3(), R(yr)));
    if (yl < 1) REQUIRE(acute_position(R(yr), m1(), L(yl)));
    // BB-1.2: m2 in acute position to e1 e2 (right only for the bisector chord).
    REQUIRE(acute_position(m2(), L(yl), R(yr)));
    REQUIRE((dot(m2(), L(yl), R(yr)) == 0) == (yl == 1 && yr == 1));
    // BB-1.3: a in acute position to c2 e1; angle e1 a e2 obtuse (its bound
    // -1 + (1-yl)(1-yr) reaches 0 only at the excluded yl = yr = 0).
    REQUIRE(acute_position(center(), c2(), L(yl)));
    if (yr < 1) REQUIRE(dot(center(), L(yl), R(yr)) < 0);
    // BB-2.1: e2 in acute position to m1 m2 (angle m1 m2 e2 right iff yr = 1).
    REQUIRE(acute_position(R(yr), m1(), m2()));
    REQUIRE((dot(m2(), m1(), R(yr)) == 0) == (yr == 1));
    // BB'-0: e1 in acute position to e2 c4 (right angle at e2 iff slope 0).
    REQUIRE(acute_position(L(yl), R(yr), c4()));
    REQUIRE((dot(R(yr), L(yl), c4()) == 0) == (yl == yr));
    // BB'-1: angle e2 m4 e1 obtuse unless the chord is the bisector.
    if (yl < 1) REQUIRE(dot(m4(), L(yl), R(yr)) < 0);
  }
  CHECK(dot(m4(), L(1), R(1)) == 0);               // bisector: BB'-1 would not need b, routed to BB
  CHECK(dot(center(), L(0), R(0)) == 0);           // BB-1.3's bound is tight at the excluded bottom side
}

TEST_CASE("opposite: regression - the text's constructions outside their normal form", "[cases][opposite][BA][BB]") {
  // BB-0 needs the positive slope the text asks for: with yl > yr the
  // triangle (e1, e2, c2) is obtuse at e1. Counterexample kept: (0, 1/2) -> (2, 1/4).
  {
    const Point l = L(q(1, 2)), r = R(q(1, 4));
    const std::vector<Exact_triangle> t{{{{l, r, c2()}}, false}, {{{r, c3(), c2()}}, true}};
    const One_edge_leaf leaf{l, r, {{false, false, false, false}}};
    const Case_result raw{"BB-0 unreflected", t};
    CHECK_FALSE(check_case(leaf, raw).ok);
    CHECK(check_case(leaf, triangulate_opposite(leaf)).ok);  // routed through x -> 2 - x
  }
  // BB'-0 likewise: e1 is not in acute position to e2 c4 for slope < 0.
  CHECK_FALSE(acute_position(L(q(1, 2)), R(q(1, 4)), c4()));
  // "above-below is a rotation of below-above": the pi-rotation maps the
  // above-below chord (0, 3/2) -> (2, 1/2) onto (0, 3/2) <- (2, 1/2), again
  // above-below; the reflection x -> 2 - x gives below-above.
  {
    const Square_symmetry rot = Square_symmetry::rotation(2);
    const Point a = rot(L(q(3, 2))), b = rot(R(q(1, 2)));
    CHECK(b == L(q(3, 2)));
    CHECK(a == R(q(1, 2)));
    const Square_symmetry rx = Square_symmetry::horizontal_flip();
    CHECK(rx(L(q(3, 2))) == R(q(3, 2)));
    CHECK(rx(R(q(1, 2))) == L(q(1, 2)));
  }
  // Corner entry (diagonal c1 -> c3): BA-0's triangle (e2, c3, c2) collapses;
  // the output must not contain it (zero area is rejected by the check).
  {
    const One_edge_leaf leaf{c1(), c3(), {{false, false, false, false}}};
    const Case_result r = triangulate_opposite(leaf);
    CHECK(r.name == "BA-0");
    CHECK(r.triangles.size() == 1);
    CHECK(check_case(leaf, r).ok);
    const Case_result with_collapsed{"BA-0 literal", {{{{c1(), c3(), c2()}}, false}, {{{c3(), c3(), c2()}}, false}}};
    CHECK_FALSE(check_case(leaf, with_collapsed).ok);
  }
}

TEST_CASE("opposite: atlas examples hit their cases", "[cases][opposite][BA][BB]") {
  const std::vector<One_edge_leaf> atlas = atlas_examples(opposite_cases());
  REQUIRE(atlas.size() == opposite_case_names.size());
  for (std::size_t i = 0; i < atlas.size(); ++i) {
    INFO(describe(atlas[i]));
    const Case_result r = triangulate_opposite(atlas[i]);
    CHECK(r.name == opposite_case_names[i]);
    CHECK(check_case(atlas[i], r).ok);
  }
  // The BA-1.2 example is one where note 1 splits at m2.
  CHECK(triangulate_opposite(atlas[10]).triangles.size() == 4);
}

TEST_CASE("opposite: contract violations throw", "[cases][opposite]") {
  CHECK_THROWS_AS(triangulate_opposite(One_edge_leaf{c1(), c4(), {}}), std::invalid_argument);
  CHECK_THROWS_AS(triangulate_opposite(One_edge_leaf{c3(), c2(), {}}), std::invalid_argument);
  CHECK_THROWS_AS(triangulate_opposite(One_edge_leaf{L(q(1, 2)), m2(), {}}), std::invalid_argument);
  CHECK_THROWS_AS(triangulate_opposite(One_edge_leaf{L(q(1, 2)), L(q(3, 2)), {}}), std::invalid_argument);
  CHECK_THROWS_AS(triangulate_opposite(One_edge_leaf{L(q(-1, 2)), R(1), {}}), std::invalid_argument);
  CHECK_NOTHROW(triangulate_opposite(One_edge_leaf{c1(), c3(), {}}));
}

}  // namespace case_tests
