// Sections 5.2.2 (Below Right, BR) and 5.2.3 (Above Right, AR): the exact
// exhaustive harness. Every input is checked with cases::check_case (CCW,
// non-obtuse by exact dot signs, exact tiling of the region); the case name
// is checked against an independent classification written here from the
// derivations in doc/cases_BR_AR.md; triangles flagged right_by_construction
// must have a right angle; note-1 splits must happen exactly when the
// thresholds say so. Every case name and every sub-branch (note 1 or not,
// exact thresholds) must be hit.
#include <nonobtuse/internal/cases/adjacent_above_right.h>
#include <nonobtuse/internal/cases/adjacent_below_right.h>

#include <algorithm>
#include <catch2/catch.hpp>

#include "support/case_tests.h"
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

Rational Q(long n, long d = 1) { return ratio(n, d); }

Rational pow2(int k) {
  Rational r(1);
  for (int i = 0; i < k; ++i) r *= 2;
  return r;
}

/// a + b sqrt(k) in Q(sqrt(k)), k a positive non-square integer: just enough
/// exact arithmetic to evaluate the paper's irrational points.
struct Surd {
  Rational a, b;
  long k;
  Surd(const Rational& a_, const Rational& b_, long k_) : a(a_), b(b_), k(k_) {}
  Surd(const Rational& a_, long k_) : a(a_), b(0), k(k_) {}
  friend Surd operator+(const Surd& u, const Surd& v) { return {u.a + v.a, u.b + v.b, u.k}; }
  friend Surd operator-(const Surd& u, const Surd& v) { return {u.a - v.a, u.b - v.b, u.k}; }
  friend Surd operator*(const Surd& u, const Surd& v) {
    return {u.a * v.a + u.b * v.b * u.k, u.a * v.b + u.b * v.a, u.k};
  }
  friend Surd operator/(const Surd& u, const Surd& v) {
    const Rational n = v.a * v.a - v.b * v.b * v.k;  // != 0: sqrt(k) irrational
    return Surd{u.a, u.b, u.k} * Surd{v.a / n, -v.b / n, v.k};
  }
  int sign() const {
    const int sa = ::nonobtuse::internal::sign(a), sb = ::nonobtuse::internal::sign(b);
    if (sa == 0 || sa == sb) return sb == 0 ? sa : (sa == 0 ? sb : sa);
    if (sb == 0) return sa;
    const Rational d = a * a - b * b * k;  // |a| vs |b| sqrt(k)
    return ::nonobtuse::internal::sign(d) * sa;
  }
};

struct Surd_point {
  Surd x, y;
};

/// Exact verdict for a triangle with coordinates in Q(sqrt(k)): CCW and non-obtuse.
bool surd_triangle_ok(const Surd_point& p, const Surd_point& q, const Surd_point& r) {
  auto cross = [](const Surd_point& o, const Surd_point& u, const Surd_point& v) {
    return (u.x - o.x) * (v.y - o.y) - (u.y - o.y) * (v.x - o.x);
  };
  auto dotp = [](const Surd_point& o, const Surd_point& u, const Surd_point& v) {
    return (u.x - o.x) * (v.x - o.x) + (u.y - o.y) * (v.y - o.y);
  };
  return cross(p, q, r).sign() > 0 && dotp(p, q, r).sign() >= 0 && dotp(q, r, p).sign() >= 0 &&
         dotp(r, p, q).sign() >= 0;
}

std::string describe(const One_edge_leaf& l) {
  std::string s = "leaf e1=" + to_string(l.e1) + " e2=" + to_string(l.e2) + " midpoints m1..m4=";
  for (bool b : l.midpoint) s += b ? '1' : '0';
  return s;
}

/// Is midpoint i strictly inside the region's fixed border stretch e2 -> e1
/// (counter-clockwise)? Written from border_param, independently of the
/// library's restrict_midpoints.
bool meaningful_midpoint(const One_edge_leaf& l, int i) {
  const Point m = midpoint(i);
  if (m == l.e1 || m == l.e2) return false;
  const Rational t2 = border_param(l.e2);
  Rational t1 = border_param(l.e1), tm = border_param(m);
  if (t1 <= t2) t1 += 8;
  if (tm <= t2) tm += 8;
  return tm < t1;
}

bool meaningful(const One_edge_leaf& l) {
  for (int i = 0; i < 4; ++i)
    if (l.midpoint[std::size_t(i)] && !meaningful_midpoint(l, i)) return false;
  return true;
}

One_edge_leaf leaf_of(const Rational& y, const Rational& x, bool big, int flags) {
  One_edge_leaf l;
  const Point L{Rational(0), y}, B{x, Rational(0)};
  l.e1 = big ? L : B;
  l.e2 = big ? B : L;
  for (int i = 0; i < 4; ++i) l.midpoint[std::size_t(i)] = (flags >> i) & 1;
  return l;
}

// ----- independent classification (the exact thresholds of doc/cases_BR_AR.md)

struct Expect {
  std::string name;
  std::size_t triangles = 0;
  std::vector<std::string> keys;  // name plus sub-branch keys, for hit counts
};

Expect expect_BR(const One_edge_leaf& l) {
  const bool big = l.e1.x == 0;
  const Rational y = big ? l.e1.y : l.e2.y;
  const Rational x = big ? l.e2.x : l.e1.x;
  const auto& m = l.midpoint;
  Expect e;
  if (!big) {
    e.name = m[3] ? "BR'-1" : "BR'-0";
    e.triangles = m[3] ? 3 : 1;
    e.keys = {e.name};
    return e;
  }
  const Rational t0 = 2 * y - x * (2 - x);               // BR-0: dot at e2 of angle c3 e2 e1
  const Rational t21 = (2 - x) * (2 - x) - y * (2 - y);  // BR-2.1: b = (x, y) vs Disk(c3, c4)
  const Rational t23 = 2 - x - y;                        // BR-2.3/3: dot at a of angle e1 a e2
  const int set = (m[0] ? 1 : 0) | (m[1] ? 2 : 0) | (m[2] ? 4 : 0);
  switch (set) {
    case 0:
      e.name = t0 >= 0 ? "BR-0a" : "BR-0b";
      e.triangles = t0 >= 0 ? 3 : 6;
      e.keys = {e.name};
      if (t0 == 0) e.keys.push_back("BR-0a/right angle at e2 (threshold)");
      if (y == 1) e.keys.push_back("BR-0a/e1 = m1");
      break;
    case 1:
      e = {"BR-1.1", 6, {"BR-1.1"}};
      if (y * 2 == 1) e.keys.push_back("BR-1.1/Lemma 1 maximum y = 1/2");
      break;
    case 2:
      e = {"BR-1.2", 4, {"BR-1.2"}};
      if (y == 1) e.keys.push_back("BR-1.2/e1 = m1");
      break;
    case 4:
      e = {"BR-1.3", 6, {"BR-1.3"}};
      if (y == 1) e.keys.push_back("BR-1.3/e1 = m1");
      break;
    case 3:
      e.name = t21 >= 0 ? "BR-2.1a" : "BR-2.1b";
      e.triangles = t21 >= 0 ? 7 : 10;
      e.keys = {e.name};
      if (t21 == 0) e.keys.push_back("BR-2.1a/b on the circle of Disk(c3, c4) (threshold)");
      break;
    case 5:
      e = {"BR-2.2", 7, {"BR-2.2"}};
      break;
    case 6:
    case 7: {
      e.name = set == 6 ? "BR-2.3" : "BR-3";
      e.triangles = (set == 6 ? 7 : 8) + (t23 < 0 ? 1 : 0);
      e.keys = {e.name, e.name + (t23 < 0 ? "/note 1 at a" : t23 == 0 ? "/right angle at a" : "/acute at a")};
      if (y == 1) e.keys.push_back(e.name + "/e1 = m1");
      break;
    }
  }
  return e;
}

Expect expect_AR(const One_edge_leaf& l) {
  const bool big = l.e1.x == 0;
  const Rational y = big ? l.e1.y : l.e2.y;
  const Rational x = big ? l.e2.x : l.e1.x;
  const auto& m = l.midpoint;
  Expect e;
  if (!big) {
    if (m[0] && m[3])
      e = {"AR'-2", 5, {"AR'-2"}};
    else if (m[0])
      e = {"AR'-1.1", 3, {"AR'-1.1"}};
    else if (m[3])
      e = {"AR'-1.2", 3, {"AR'-1.2"}};
    else
      e = {"AR'-0", 1, {"AR'-0"}};
    return e;
  }
  if (m[1] && m[2]) {
    e = {"AR-2",
         7,
         {"AR-2", y > x   ? "AR-2/diagonal m2 p (y > x)"
                  : y < x ? "AR-2/diagonal b m3 (y < x)"
                          : "AR-2/rectangle (y = x)"}};
  } else if (m[1] || m[2]) {
    // AR-1.1: dot at m2 = 5 - x - 2y; AR-1.2 (mirror): 5 - 2x - y.
    const Rational t = m[1] ? Rational(5 - x - 2 * y) : Rational(5 - 2 * x - y);
    e.name = m[1] ? "AR-1.1" : "AR-1.2";
    e.triangles = t < 0 ? 5 : 4;
    e.keys = {e.name, e.name + (t < 0 ? "/note 1" : t == 0 ? "/right angle (threshold)" : "/acute")};
  } else {
    e = {"AR-0", 3, {"AR-0"}};
  }
  return e;
}

// ----- the per-input check

struct Tally {
  std::map<std::string, long> hits;
  long inputs = 0;
  long contract_throws = 0;
};

template <class Triangulate, class Classify>
void check_leaf(const One_edge_leaf& l, Triangulate triangulate, Classify classify, Tally& tally, bool check_refusals) {
  if (!meaningful(l)) {
    if (!check_refusals) return;
    // Flags outside the region violate the leaf contract: the entry must refuse them.
    bool threw = false;
    try {
      (void)triangulate(l);
    } catch (const Error&) {
      threw = true;
    }
    if (!threw) FAIL("flags outside the region were accepted: " << describe(l));
    ++tally.contract_throws;
    return;
  }
  ++tally.inputs;
  const Case_result r = triangulate(l);
  const Expect e = classify(l);
  if (r.name != e.name) FAIL(describe(l) << ": case " << r.name << ", expected " << e.name);
  const Tiling_result v = check_case(l, r);
  if (!v.ok) FAIL(describe(l) << ": " << v.why);
  if (r.triangles.size() != e.triangles)
    FAIL(describe(l) << ": " << r.name << " has " << r.triangles.size() << " triangles, expected " << e.triangles);
  for (const auto& t : r.triangles) {
    int rights = 0;
    check_triangle(t, &rights);
    if (t.right_by_construction && rights == 0)
      FAIL(describe(l) << ": " << r.name << " flags triangle " << to_string(t.v[0]) << " " << to_string(t.v[1]) << " "
                       << to_string(t.v[2]) << " right by construction but it has no right angle");
  }
  for (const auto& k : e.keys) ++tally.hits[k];
}

void check_pair(const Rational& y, const Rational& x, bool br, Tally& tally, bool check_refusals) {
  for (int big = 0; big < 2; ++big)
    for (int flags = 0; flags < 16; ++flags) {
      const One_edge_leaf l = leaf_of(y, x, big == 1, flags);
      if (br)
        check_leaf(
            l, [](const One_edge_leaf& q) { return triangulate_BR(q); }, expect_BR, tally, check_refusals);
      else
        check_leaf(
            l, [](const One_edge_leaf& q) { return triangulate_AR(q); }, expect_AR, tally, check_refusals);
    }
}

// ----- input generators (all exact)

/// A random rational strictly inside (lo, lo + 1): dyadic k / 2^n (n <= 40) or
/// p / q with q <= 10^6.
Rational random_unit(std::mt19937_64& rng, bool dyadic) {
  if (dyadic) {
    const int n = int(rng() % 40) + 1;
    const std::uint64_t den = std::uint64_t(1) << n;
    const std::uint64_t k = 1 + rng() % (den - 1 == 0 ? 1 : den - 1);
    return Rational(mpz_class(std::to_string(k))) / Rational(mpz_class(std::to_string(den)));
  }
  const long q = 2 + long(rng() % 999999);
  const long p = 1 + long(rng() % std::uint64_t(q - 1));
  return Q(p, q);
}

std::vector<Rational> extremes_in_unit() {  // points of (0, 1) near 0, 1/2 and 1
  std::vector<Rational> v;
  for (int k : {1, 2, 3, 4, 5, 6, 8, 10, 16, 20, 30, 40, 50, 60}) {
    v.push_back(1 / pow2(k));
    v.push_back(1 - 1 / pow2(k));
  }
  for (long d : {3L, 7L, 1000000L, 999983L}) {
    v.push_back(Q(1, d));
    v.push_back(1 - Q(1, d));
  }
  v.push_back(Q(1, 2) + 1 / pow2(30));
  v.push_back(Q(1, 2) - 1 / pow2(30));
  return v;
}

/// All multiples of 1/1024 in (lo, hi) within 8 steps of a sign change of f.
template <class F>
std::vector<Rational> near_sign_change(const Rational& lo, const Rational& hi, F f) {
  std::vector<Rational> v;
  const long n = 1024;
  int prev = 0;
  for (long k = 1;; ++k) {
    const Rational t = lo + (hi - lo) * Q(k, n);
    if (t >= hi) break;
    const int s = sign(f(t));
    if (prev != 0 && s != prev)
      for (long j = k - 8; j <= k + 8; ++j) {
        const Rational u = lo + (hi - lo) * Q(j, n);
        if (u > lo && u < hi) v.push_back(u);
      }
    if (s != 0) prev = s;
  }
  return v;
}

void add(std::vector<std::pair<Rational, Rational>>& v, const Rational& y, const Rational& x) { v.push_back({y, x}); }

/// BR inputs (y, x): 0 < y <= 1 < x < 2.
std::vector<std::pair<Rational, Rational>> BR_inputs(int random_pairs, std::uint64_t seed) {
  std::vector<std::pair<Rational, Rational>> v;
  // Dyadic grid, step 1/64 (y = 1 included: e1 = m1).
  for (long i = 1; i <= 64; ++i)
    for (long j = 1; j <= 63; ++j) add(v, Q(i, 64), 1 + Q(j, 64));
  // Extreme positions: near c1, m1, m4 and c4, dyadic and not.
  std::vector<Rational> ys = extremes_in_unit(), xs;
  ys.push_back(Rational(1));
  for (const Rational& t : extremes_in_unit()) xs.push_back(1 + t);
  for (const auto& y : ys)
    for (const auto& x : xs) add(v, y, x);
  for (long j = 1; j <= 63; ++j) {
    const Rational x = 1 + Q(j, 64);
    const Rational d = (2 - x) * (2 - x);
    // BR-0 threshold y = x(2 - x)/2 exactly, tiny offsets, and 1/1024 steps around it.
    const Rational y0 = x * (2 - x) / 2;
    for (const Rational& off : std::vector<Rational>{Rational(0), Rational(1 / pow2(40)), Rational(-1 / pow2(40))})
      add(v, y0 + off, x);
    for (const Rational& y :
         near_sign_change(Rational(0), Rational(1), [&](const Rational& t) -> Rational { return 2 * t - x * (2 - x); }))
      add(v, y, x);
    // BR-2.1 threshold y(2 - y) = (2 - x)^2 in 1/1024 steps.
    for (const Rational& y :
         near_sign_change(Rational(0), Rational(1), [&](const Rational& t) -> Rational { return d - t * (2 - t); }))
      add(v, y, x);
    // BR-2.3 threshold x + y = 2 exactly and around it.
    add(v, 2 - x, x);
    for (long k = 1; k <= 8; ++k) {
      add(v, 2 - x + Q(k, 1024), x);
      if (2 - x - Q(k, 1024) > 0) add(v, 2 - x - Q(k, 1024), x);
    }
  }
  // Rational points exactly on the circle of Disk(c3, c4): (2 - c, 1 - s) with
  // c = (1 - t^2)/(1 + t^2), s = 2t/(1 + t^2), t = p/q in (0, 1).
  for (long q = 2; q <= 24; ++q)
    for (long p = 1; p < q; ++p) {
      const Rational t = Q(p, q);
      const Rational c = (1 - t * t) / (1 + t * t), s = 2 * t / (1 + t * t);
      if (c > 0 && c < 1 && s < 1) add(v, 1 - s, 2 - c);
    }
  // Random exact positions: dyadic and non-dyadic.
  std::mt19937_64 rng(seed);
  for (int i = 0; i < random_pairs; ++i) {
    const bool dy = i % 2 == 0;
    add(v, random_unit(rng, dy), 1 + random_unit(rng, dy));
  }
  return v;
}

/// AR inputs (y, x): 1 < y < 2, 1 < x < 2.
std::vector<std::pair<Rational, Rational>> AR_inputs(int random_pairs, std::uint64_t seed) {
  std::vector<std::pair<Rational, Rational>> v;
  for (long i = 1; i <= 63; ++i)
    for (long j = 1; j <= 63; ++j) add(v, 1 + Q(i, 64), 1 + Q(j, 64));
  std::vector<Rational> ts;
  for (const Rational& t : extremes_in_unit()) ts.push_back(1 + t);
  for (const auto& y : ts)
    for (const auto& x : ts) add(v, y, x);
  for (long j = 1; j <= 63; ++j) {
    const Rational x = 1 + Q(j, 64);
    // AR-1.1 threshold x + 2y = 5 (y in (3/2, 2)); AR-1.2 threshold 2x + y = 5; AR-2 switch y = x.
    const Rational y11 = (5 - x) / 2, y12 = 5 - 2 * x;
    for (long k = -8; k <= 8; ++k) {
      for (const Rational& y : std::vector<Rational>{y11 + Q(k, 1024), y12 + Q(k, 1024), x + Q(k, 1024)})
        if (y > 1 && y < 2) add(v, y, x);
    }
    for (const Rational& off : std::vector<Rational>{Rational(1 / pow2(40)), Rational(-1 / pow2(40))})
      for (const Rational& y : std::vector<Rational>{y11 + off, y12 + off, x + off})
        if (y > 1 && y < 2) add(v, y, x);
  }
  std::mt19937_64 rng(seed);
  for (int i = 0; i < random_pairs; ++i) {
    const bool dy = i % 2 == 0;
    add(v, 1 + random_unit(rng, dy), 1 + random_unit(rng, dy));
  }
  return v;
}

void run_sweep(bool br, int random_pairs, std::uint64_t seed, bool print) {
  Tally tally;
  const auto inputs = br ? BR_inputs(random_pairs, seed) : AR_inputs(random_pairs, seed);
  // The refusal of flag sets outside the region (an exception each) is
  // checked on every 16th pair only: it is the same code path for all.
  for (std::size_t i = 0; i < inputs.size(); ++i) check_pair(inputs[i].first, inputs[i].second, br, tally, i % 16 == 0);
  const std::vector<std::string> required =
      br ? std::vector<std::string>{"BR-0a",
                                    "BR-0b",
                                    "BR-1.1",
                                    "BR-1.2",
                                    "BR-1.3",
                                    "BR-2.1a",
                                    "BR-2.1b",
                                    "BR-2.2",
                                    "BR-2.3",
                                    "BR-3",
                                    "BR'-0",
                                    "BR'-1",
                                    "BR-0a/right angle at e2 (threshold)",
                                    "BR-0a/e1 = m1",
                                    "BR-1.1/Lemma 1 maximum y = 1/2",
                                    "BR-1.2/e1 = m1",
                                    "BR-1.3/e1 = m1",
                                    "BR-2.1a/b on the circle of Disk(c3, c4) (threshold)",
                                    "BR-2.3/note 1 at a",
                                    "BR-2.3/right angle at a",
                                    "BR-2.3/acute at a",
                                    "BR-2.3/e1 = m1",
                                    "BR-3/note 1 at a",
                                    "BR-3/right angle at a",
                                    "BR-3/acute at a"}
         : std::vector<std::string>{"AR-0",
                                    "AR-1.1",
                                    "AR-1.2",
                                    "AR-2",
                                    "AR'-0",
                                    "AR'-1.1",
                                    "AR'-1.2",
                                    "AR'-2",
                                    "AR-1.1/note 1",
                                    "AR-1.1/right angle (threshold)",
                                    "AR-1.1/acute",
                                    "AR-1.2/note 1",
                                    "AR-1.2/right angle (threshold)",
                                    "AR-1.2/acute",
                                    "AR-2/diagonal m2 p (y > x)",
                                    "AR-2/diagonal b m3 (y < x)",
                                    "AR-2/rectangle (y = x)"};
  for (const auto& k : required) {
    INFO("case or sub-branch never hit: " << k);
    CHECK(tally.hits[k] > 0);
  }
  // No key outside the required list (every produced name is a documented one).
  for (const auto& [k, n] : tally.hits) {
    INFO("unexpected key " << k);
    CHECK(std::find(required.begin(), required.end(), k) != required.end());
  }
  CHECK(tally.contract_throws > 0);
  if (print) {
    std::cout << (br ? "[BR]" : "[AR]") << " " << inputs.size() << " (y, x) pairs, " << tally.inputs
              << " leaves checked, " << tally.contract_throws << " flag sets refused by contract\n";
    for (const auto& [k, n] : tally.hits) std::cout << "  " << k << ": " << n << "\n";
  }
}

}  // namespace

// ---------------------------------------------------------------------------
// Sweeps.

TEST_CASE("5.2.2 BR: exhaustive exact sweep (grid 1/64, thresholds, extremes, random)", "[cases][BR]") {
  run_sweep(true, 4000, 20240522, true);
}

TEST_CASE("5.2.3 AR: exhaustive exact sweep (grid 1/64, thresholds, extremes, random)", "[cases][AR]") {
  run_sweep(false, 4000, 20240523, true);
}

TEST_CASE("5.2.2 BR: heavy random sweep", "[cases][BR][slow]") { run_sweep(true, 40000, 77, false); }

TEST_CASE("5.2.3 AR: heavy random sweep", "[cases][AR][slow]") { run_sweep(false, 40000, 78, false); }

// ---------------------------------------------------------------------------
// Contracts and atlas.

TEST_CASE("5.2.2/5.2.3: chords outside the BR/AR contracts are refused", "[cases][BR][AR]") {
  auto big = [](const Rational& y, const Rational& x) { return leaf_of(y, x, true, 0); };
  CHECK_THROWS_AS(triangulate_BR(big(Q(3, 2), Q(3, 2))), Error);      // above: AR
  CHECK_THROWS_AS(triangulate_BR(big(Q(1, 2), Rational(1))), Error);  // xb = 1: BL
  CHECK_THROWS_AS(triangulate_BR(big(Rational(0), Q(3, 2))), Error);  // corner
  CHECK_THROWS_AS(triangulate_BR(big(Q(1, 2), Rational(2))), Error);  // corner c4
  CHECK_THROWS_AS(triangulate_AR(big(Rational(1), Q(3, 2))), Error);  // yl = 1: BR
  CHECK_THROWS_AS(triangulate_AR(big(Q(3, 2), Rational(1))), Error);
  CHECK_THROWS_AS(triangulate_AR(big(Rational(2), Q(3, 2))), Error);
  One_edge_leaf lr;  // left-right chord
  lr.e1 = pt(Rational(0), Q(1, 2));
  lr.e2 = pt(Rational(2), Q(1, 2));
  CHECK_THROWS_AS(triangulate_BR(lr), Error);
  CHECK_THROWS_AS(triangulate_AR(lr), Error);
  CHECK_NOTHROW(triangulate_BR(big(Rational(1), Q(3, 2))));
}

TEST_CASE("5.2.2/5.2.3: atlas examples, one per case name, all valid", "[cases][BR][AR]") {
  const std::vector<std::string> br = case_names(BR_cases());
  const std::vector<std::string> ar = case_names(AR_cases());
  const auto lb = atlas_examples(BR_cases());
  const auto la = atlas_examples(AR_cases());
  REQUIRE(lb.size() == br.size());
  REQUIRE(la.size() == ar.size());
  for (std::size_t i = 0; i < lb.size(); ++i) {
    INFO(describe(lb[i]));
    const Case_result r = triangulate_BR(lb[i]);
    CHECK(r.name == br[i]);
    CHECK(check_case(lb[i], r).ok);
  }
  for (std::size_t i = 0; i < la.size(); ++i) {
    INFO(describe(la[i]));
    const Case_result r = triangulate_AR(la[i]);
    CHECK(r.name == ar[i]);
    CHECK(check_case(la[i], r).ok);
  }
  // The atlas shows the note-1 branches.
  CHECK(triangulate_BR(lb[8]).triangles.size() == 8);
  CHECK(triangulate_AR(la[1]).triangles.size() == 5);
}

// ---------------------------------------------------------------------------
// The lemmas and the text's bounds, exactly, at their extreme configurations.

TEST_CASE("Lemma 1 and Corollary 1: y = x(w - x)/z, maximal w^2/(4z) at x = w/2", "[cases][BR][AR]") {
  for (const auto& [w, z] :
       std::vector<std::pair<Rational, Rational>>{{Q(2), Q(2)}, {Q(1), Q(2)}, {Q(3, 4), Q(5, 3)}, {Q(1), Q(1)}}) {
    const Point a{w, z};
    for (long k = 1; k < 16; ++k) {
      const Rational x = w * Q(k, 16);
      const Point e2{x, Rational(0)};
      const Rational y = x * (w - x) / z;
      // The perpendicular to a e2 at e2 meets the left side at height x(w - x)/z ...
      CHECK(angle_kind(e2, a, Point{Rational(0), y}) == 0);
      // ... Corollary 1: higher e1 makes the angle a e2 e1 acute, lower makes it obtuse.
      CHECK(angle_kind(e2, a, Point{Rational(0), y + Q(1, 1 << 20)}) < 0);
      CHECK(angle_kind(e2, a, Point{Rational(0), y - Q(1, 1 << 20)}) > 0);
      // ... and its maximum: w^2/(4z) - y = (x - w/2)^2 / z >= 0, zero at x = w/2.
      CHECK(w * w / (4 * z) - y == (x - w / 2) * (x - w / 2) / z);
    }
    CHECK(w * (w - w / 2) / (2 * z) == w * w / (4 * z));
  }
}

TEST_CASE("BR-0: the exact split 2y = x(2 - x), and the text's literal rule fails at it", "[cases][BR]") {
  // At the threshold the angle c3 e2 e1 is exactly right.
  const Rational x = Q(3, 2), y = x * (2 - x) / 2;  // y = 3/8
  const Point e1{Rational(0), y}, e2{x, Rational(0)};
  CHECK(angle_kind(e2, c3(), e1) == 0);
  CHECK(BR_0_angle_c3_e2_e1_not_obtuse(y, x));
  CHECK_FALSE(BR_0_angle_c3_e2_e1_not_obtuse(y - Q(1, 1 << 30), x));
  // Regression: the text uses BR-0a only if the angle is ACUTE, so here it
  // builds BR-0b, whose b = (x - 2y/(2 - x), y) falls on e1: zero-area triangles.
  const One_edge_leaf leaf = leaf_of(y, x, true, 0);
  const Case_result literal = construct_named(BR_cases(), "BR-0b", Adjacent_chord{e1, e2});
  CHECK(Point{x - 2 * y / (2 - x), y} == e1);
  const Tiling_result v = check_case(leaf, literal);
  CHECK_FALSE(v.ok);
  CHECK(v.why.find("not counter-clockwise with positive area") != std::string::npos);
  // Our rule (not obtuse -> BR-0a) is valid there.
  const Case_result ours = triangulate_BR(leaf);
  CHECK(ours.name == "BR-0a");
  CHECK(check_case(leaf, ours).ok);
}

TEST_CASE("BR-1.1: |m1 b| <= 1/(4x) <= 1/4 (Lemma 1) and (e2, b, c3) acute at the closure extreme", "[cases][BR]") {
  for (long k = 1; k < 64; ++k) {
    const Rational x = 1 + Q(k, 64);
    for (long j = 1; j < 64; ++j) {
      const Rational y = Q(j, 64);
      CHECK((1 - y) * y / x <= 1 / (4 * x));
    }
    CHECK((1 - Q(1, 2)) * Q(1, 2) / x == 1 / (4 * x));
  }
  // Extreme of the text's argument: b maximally right (1/4, 1), e2 maximally left (1, 0).
  const Exact_triangle t{{{pt(1, 0), pt(2, 2), Point{Q(1, 4), Rational(1)}}}, false};
  int rights = -1;
  CHECK(check_triangle(t, &rights) == Triangle_verdict::ok);
  CHECK(rights == 0);
  // Disk(c3, e2) with e2 = (1, 0) meets y = 1 at 3/2 - sqrt(5)/2 > 1/4:
  // 3/2 - 1/4 = 5/4 > sqrt(5)/2 <=> 25/16 > 5/4.
  CHECK(Q(25, 16) > Q(5, 4));
}

TEST_CASE("BR-2.1b: rational b below the circle, the angle at p, and the text's bounds", "[cases][BR]") {
  // Our b height: yb = d/2, d = (2 - x)^2, below h, the circle (doc/cases_BR_AR.md).
  std::vector<Rational> xs{1 + 1 / pow2(50), 2 - 1 / pow2(50), 1 + Q(1, 1000000), 2 - Q(1, 1000000), Q(3, 2), Q(7, 4)};
  for (long k = 1; k < 64; ++k) xs.push_back(1 + Q(k, 64));
  for (const Rational& x : xs) {
    const Rational d = (2 - x) * (2 - x);
    const Rational yb = BR_2_1b_height(x);
    INFO("x = " << x << ", yb = " << yb);
    CHECK(yb >= d / 2);
    CHECK(yb > 0);
    CHECK(yb * (2 - yb) <= d);  // on or outside Disk(c3, c4)
    CHECK(yb == d / 2);
    CHECK(d - yb * (2 - yb) == d * d / 4);  // strictly outside for x < 2
    // The bound that keeps (b, m2, p) acute at p, for every e1 above b:
    // (x - w)(1 - w) - (1 - yb) >= g(x) = (x - 1/4)(3/4) - 1 + (2 - x)^2/2 >= 1/32.
    const Rational g = (x - Q(1, 4)) * Q(3, 4) - 1 + d / 2;
    CHECK(g - Q(1, 32) == (x - Q(5, 4)) * (x - Q(5, 4)) / 2);
    // Lemma 1 maximum of w over e1: y = (1 + yb)/2 gives w = (1 - yb)^2/(4x) < 1/4.
    const Rational ymid = (1 + yb) / 2;
    const Rational wmax = (1 - ymid) * (ymid - yb) / x;
    CHECK(wmax == (1 - yb) * (1 - yb) / (4 * x));
    CHECK(wmax < Q(1, 4));
    CHECK((x - wmax) * (1 - wmax) - (1 - yb) >= g);
  }
  const Rational g_min = (Q(5, 4) - Q(1, 4)) * Q(3, 4) - 1 + (2 - Q(5, 4)) * (2 - Q(5, 4)) / 2;
  CHECK(g_min == Q(1, 32));
  // The text's w bound (-x^2 + 4x - 3)/(4x) <= 1 - sqrt(3)/2, i.e. (1 - f)^2 >= 3/4,
  // with equality only at x = sqrt(3) (irrational): strict at rationals near it.
  for (const Rational& x : {Q(17, 10), Q(173, 100), Q(1732, 1000), Q(17321, 10000), Q(3, 2), Q(2)}) {
    const Rational f = (-x * x + 4 * x - 3) / (4 * x);
    CHECK(1 - f > 0);
    CHECK((1 - f) * (1 - f) > Q(3, 4));
  }
  // In Q(sqrt 3): the text's maximum w_max = f(sqrt 3) = 1 - sqrt(3)/2, and
  // u_max = 1/(1 - w_max) + w_max = 1 + 1/(2 sqrt 3).
  const Surd r3(Rational(0), Rational(1), 3), one(Rational(1), 3);
  const Surd fw =
      (Surd(Rational(-3), 3) + Surd(Rational(4), 3) * r3 - Surd(Rational(3), 3)) / (Surd(Rational(4), 3) * r3);
  const Surd w_max = one - Surd(Q(1, 2), 3) * r3;
  CHECK((fw - w_max).sign() == 0);
  const Surd u_max = one / (one - w_max) + w_max;
  CHECK((u_max - (one + one / (Surd(Rational(2), 3) * r3))).sign() == 0);
  // The text says the distance of (2, 1) from the line p r is sqrt(7)/2 there.
  // Exactly, dist^2 = ((2 - w)(1 - w))^2 / (1 + (1 - w)^2) = 3/4 + 3 sqrt(3)/7
  // (dist ~ 1.2216): sqrt(7)/2 is the length of the direction vector (1, w - 1),
  // not the distance. The conclusion (dist > radius 1) still holds.
  const Surd two(Rational(2), 3);
  const Surd dist2 =
      ((two - w_max) * (one - w_max)) * ((two - w_max) * (one - w_max)) / (one + (one - w_max) * (one - w_max));
  CHECK((dist2 - Surd(Q(3, 4), Q(3, 7), 3)).sign() == 0);
  CHECK((dist2 - Surd(Q(7, 4), 3)).sign() != 0);  // the text's value is wrong ...
  CHECK((dist2 - one).sign() > 0);                // ... its conclusion right
}

TEST_CASE("BR-2.1b: the text's own construction (b on the circle, irrational) checked in Q(sqrt k)", "[cases][BR]") {
  // For rational x, h = 1 - sqrt((x - 1)(3 - x)); with (x - 1)(3 - x) = s^2 k
  // (k square-free) every point of the text's construction lies in Q(sqrt k).
  // This checks every triangle of the text's BR-2.1b (our triangles, with the
  // text's b and its p) exactly, on a grid of e1 heights above the circle.
  struct Sample {
    Rational x, s;
    long k;
  };
  const std::vector<Sample> samples{{Q(3, 2), Q(1, 2), 3},       {Q(5, 4), Q(1, 4), 7},  {Q(7, 4), Q(1, 4), 15},
                                    {Q(9, 8), Q(1, 8), 15},      {Q(15, 8), Q(3, 8), 7}, {Q(33, 32), Q(3, 32), 7},
                                    {Q(63, 32), Q(1, 32), 1023}, {Q(11, 8), Q(1, 8), 39}};
  long checked = 0;
  for (const auto& smp : samples) {
    const long k = smp.k;
    REQUIRE((smp.x - 1) * (3 - smp.x) == smp.s * smp.s * k);
    const Surd X(smp.x, k), h(Rational(1), -smp.s, k), one(Rational(1), k);
    auto P = [&](const Rational& px, const Rational& py) { return Surd_point{Surd(px, k), Surd(py, k)}; };
    const Surd_point e2 = P(smp.x, Rational(0)), b{X, h}, C4 = P(Q(2), Q(0)), C3 = P(Q(2), Q(2)), M2 = P(Q(1), Q(2)),
                     M1 = P(Q(0), Q(1)), C2 = P(Q(0), Q(2));
    // b is on the circle: the angle c4 b c3 is right.
    CHECK(((C4.x - b.x) * (C3.x - b.x) + (C4.y - b.y) * (C3.y - b.y)).sign() == 0);
    for (long j = 1; j < 256; ++j) {
      const Rational y = Q(j, 256);
      if ((Surd(y, k) - h).sign() <= 0) continue;  // BR-2.1b: e1 above the circle point
      const Surd_point e1 = P(Rational(0), y);
      const Surd w = (one - Surd(y, k)) * (Surd(y, k) - h) / X;  // the text's p = (w, 1)
      const Surd_point p{w, one};
      // Note 1 foot q of b on the chord.
      const Surd dx = e2.x - e1.x, dy = e2.y - e1.y;
      const Surd t = ((b.x - e1.x) * dx + (b.y - e1.y) * dy) / (dx * dx + dy * dy);
      const Surd_point q{e1.x + t * dx, e1.y + t * dy};
      INFO("x = " << smp.x << ", y = " << y);
      CHECK(surd_triangle_ok(e1, q, b));
      CHECK(surd_triangle_ok(q, e2, b));
      CHECK(surd_triangle_ok(e2, C4, b));
      CHECK(surd_triangle_ok(b, C4, C3));
      CHECK(surd_triangle_ok(b, C3, M2));
      CHECK(surd_triangle_ok(b, M2, p));
      CHECK(surd_triangle_ok(e1, b, p));
      CHECK(surd_triangle_ok(e1, p, M1));
      CHECK(surd_triangle_ok(M1, p, C2));
      CHECK(surd_triangle_ok(p, M2, C2));
      ++checked;
    }
  }
  CHECK(checked > 500);
}

TEST_CASE("BR'-1 and AR'-2: the point on the vertical bisector", "[cases][BR][AR]") {
  // q.y (y - q.y) <= y^2/4 keeps the angle at q of (c1, q, L) acute (BR'-1),
  // and 0 < p.y < 1 keeps p in acute position to m1 c1 (AR'-2), including at
  // the closures of the parameter ranges.
  for (long i = 0; i <= 64; ++i)
    for (long j = 0; j <= 64; ++j) {
      const Rational y = Q(i, 32), x = 1 + Q(j, 64);  // y in [0, 2], x in [1, 2]
      const Rational qy = y * (x - 1) / x;
      CHECK(qy * (y - qy) <= y * y / 4);
      CHECK(qy <= y / 2);
      if (y < 2 || x < 2) CHECK(qy < 1);
    }
  const Point L{Rational(0), Rational(1)}, B{Q(2), Rational(0)};  // BR'-1 closure extreme
  const Point q = br_ar::on_line_at_x(L, B, Rational(1));
  CHECK(q == Point{Rational(1), Q(1, 2)});
  CHECK(check_triangle(Exact_triangle{{{c1(), q, L}}, false}) == Triangle_verdict::ok);
}

TEST_CASE("AR-2: feet of m2 and m3 on the chord, and the quadrilateral split, at the extreme slopes", "[cases][AR]") {
  for (long i = 0; i <= 32; ++i)
    for (long j = 0; j <= 32; ++j) {
      const Rational y = 1 + Q(i, 32), x = 1 + Q(j, 32);  // closure [1, 2]^2
      const Point e1{Rational(0), y}, e2{x, Rational(0)};
      const Rational n2 = x * x + y * y;
      const Point b = br_ar::foot(m2(), e1, e2), p = br_ar::foot(m3(), e1, e2);
      const Rational tb = (b.x - e1.x) / x, tp = (p.x - e1.x) / x;
      CHECK(tb == (x - 1 + (y - 1) * (y - 1)) / n2);
      CHECK(tp == 1 - ((x - 1) * (x - 1) + y - 1) / n2);
      CHECK(tp - tb == (x + y) / n2);
      CHECK(tb >= 0);
      CHECK(tp <= 1);
      CHECK(tp > tb);
      INFO("x = " << x << ", y = " << y);
      if (y > x) {
        CHECK(angle_kind(m2(), p, m3()) <= 0);
        CHECK(check_triangle(Exact_triangle{{{p, m3(), m2()}}, false}) == Triangle_verdict::ok);
      } else {
        CHECK(angle_kind(m3(), m2(), b) <= 0);
        CHECK(check_triangle(Exact_triangle{{{b, m3(), m2()}}, false}) == Triangle_verdict::ok);
      }
    }
}

TEST_CASE("AR-0, AR-1.1 and AR'-1.1: the acute-position claims on the closed parameter square", "[cases][AR]") {
  for (long i = 0; i <= 32; ++i)
    for (long j = 0; j <= 32; ++j) {
      const Rational y = 1 + Q(i, 32), x = 1 + Q(j, 32);
      const Point e1{Rational(0), y}, e2{x, Rational(0)};
      INFO("x = " << x << ", y = " << y);
      const bool open = i > 0 && i < 32 && j > 0 && j < 32;
      const int strict = open ? -1 : 0;  // acute inside, at worst right on the closure
      // AR-0: c3 in acute position to e1 e2 (all three angles non-obtuse).
      CHECK(angle_kind(c3(), e1, e2) <= strict);
      CHECK(angle_kind(e1, e2, c3()) < 0);
      CHECK(angle_kind(e2, c3(), e1) < 0);
      // AR-1.1: the angles at e1 and e2 of (e1, e2, m2) are acute; at m2 the dot is 5 - x - 2y.
      CHECK(angle_kind(e1, e2, m2()) <= strict);
      CHECK(angle_kind(e2, m2(), e1) < 0);
      CHECK(dot(m2(), e1, e2) == 5 - x - 2 * y);
      // AR'-1.1: (B, L, m1) obtuse at m1 whenever y > 1.
      if (y > 1) CHECK(angle_kind(m1(), e2, e1) > 0);
    }
}

}  // namespace case_tests
