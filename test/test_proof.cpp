// The case prover (doc/proofs.md): its exact building blocks, and that it
// refutes constructions that fail (with exact counterexamples the concrete
// code confirms) and proves and re-checks one that holds.
#include <nonobtuse/internal/cases/case_tables.h>
#include <nonobtuse/internal/proof/families.h>
#include <nonobtuse/internal/proof/stored_certificates.h>
#include <nonobtuse/internal/proof/text_variants.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <set>
#include <stdexcept>
#include <tuple>

using namespace nonobtuse::internal::proof;

TEST_CASE("cases proof: Bernstein coefficients bound a polynomial exactly", "[cases][proof]") {
  // x (1 - x) on [0, 1]: coefficients 0, 1/2, 0 (degree 2); its zero set is the two end faces.
  const Poly x = Poly::var(0);
  const Poly p = x - x * x;
  const Box b{{Q(0)}, {Q(1)}};
  const Bernstein B = bernstein(p, b);
  REQUIRE(B.b.size() == 3);
  CHECK(B.b[0] == 0);
  CHECK(B.b[1] == q_ratio(1, 2));
  CHECK(B.b[2] == 0);
  const Sign_bound s = sign_bound(p, b);
  CHECK(s.nonneg);
  CHECK(!s.pos);
  CHECK(s.zero_faces.size() == 2);
  // On [1/4, 3/4] it is certified positive.
  CHECK(sign_bound(p, Box{{q_ratio(1, 4)}, {q_ratio(3, 4)}}).pos);
  // Exact division by one polynomial.
  CHECK(p.divided_by(x) == Poly(Q(1)) - x);
  CHECK(!p.divided_by(x + Poly(Q(2))));
}

TEST_CASE("cases proof: a construction used below its range is refuted exactly (BL-2.6b below 1/5)",
          "[cases][proof]") {
  // BL-2.6b alone on the whole obtuse region (split at 0): doc/cases_BL.md
  // shows it fails below yl = 1/5, e.g. at (2/5, 4/25).
  Checked_family f = text_BL_2_6("0", 0, 1);
  Search_limits lim;
  lim.max_level = 8;
  const Family_result r = prove_family(f.fam, lim);
  const auto it = r.cases.find("BL-2.6b [text, split 0]");
  REQUIRE(it != r.cases.end());
  REQUIRE(it->second.refuted);
  const std::vector<Q>& x = it->second.counterexample;
  INFO("counterexample xb = " << x[0] << ", yl = " << x[1]);
  CHECK(x[1] < q_ratio(1, 5));
  CHECK(!f.confirm(x).empty());  // the concrete mpq code fails there too
}

TEST_CASE("cases proof: the text's 0.2434 split of BL-2.6 is refuted and its 0.2343 split proved", "[cases][proof]") {
  Search_limits lim;
  lim.max_level = 10;
  Checked_family bad = text_BL_2_6("0.2434", 2434, 10000);
  const Family_result rb = prove_family(bad.fam, lim);
  const auto it = rb.cases.find("BL-2.6c [text, split 0.2434]");
  REQUIRE(it != rb.cases.end());
  REQUIRE(it->second.refuted);
  const std::vector<Q>& x = it->second.counterexample;
  // between y* = 0.23993... and 0.2434, where BL-2.6c is obtuse
  CHECK(x[1] > q_ratio(2399, 10000));
  CHECK(x[1] < q_ratio(2434, 10000));
  CHECK(!bad.confirm(x).empty());
  Checked_family good = text_BL_2_6("0.2343", 2343, 10000);
  const Family_result rg = prove_family(good.fam, lim);
  CHECK(rg.complete);
  for (const auto& [name, rec] : rg.cases) {
    INFO(name);
    CHECK(!rec.refuted);
    CHECK(rec.undecided == 0);
  }
}

TEST_CASE("cases proof: BR-0 read as 'acute' fails exactly on the right-angle curve", "[cases][proof]") {
  Checked_family f = text_BR_0_acute();
  Search_limits lim;
  lim.max_level = 6;  // the refutation is found early; the rest is not asserted here
  const Family_result r = prove_family(f.fam, lim);
  const auto it = r.cases.find("BR-0b [text, a iff acute]");
  REQUIRE(it != r.cases.end());
  REQUIRE(it->second.refuted);
  const std::vector<Q>& x = it->second.counterexample;
  CHECK(2 * x[1] == x[0] * (2 - x[0]));  // on 2 y = x (2 - x): zero area
  CHECK(!f.confirm(x).empty());
}

TEST_CASE("cases proof: 5.2 with m3 (BL-1.3a/b BR-1.2 BR-1.3) is proved and its certificate re-checks but a "
          "tampered one does not",
          "[cases][proof]") {
  Checked_family f = adjacent_family(true, {{false, false, true, false}});
  const Family_result r = prove_family(f.fam, Search_limits{});
  REQUIRE(r.complete);
  for (const auto& [name, rec] : r.cases) {
    INFO(name);
    CHECK(!rec.refuted);
  }
  CHECK(check_family(f.fam, r.certificate, {}).empty());
  // (one box since the shear of certify.h: dropping it leaves a hole all the same)
  REQUIRE(r.certificate.size() >= 1);
  std::vector<std::string> missing(r.certificate.begin() + 1, r.certificate.end());
  CHECK(!check_family(f.fam, missing, {}).empty());  // a hole in the partition
  std::vector<std::string> forged = r.certificate;
  forged[0] = forged[0].substr(0, forged[0].find(" | ")) + " | BL-1.3b:TBBB";
  CHECK(!check_family(f.fam, forged, {}).empty());  // a verdict that is not reproduced
}

TEST_CASE("cases proof: blowing up an excluded corner certifies what holds near it and nothing else",
          "[cases][proof]") {
  // Box [0, 1/4]^2 with the open constraints x0 > 0, x1 > 0: the corner
  // (0, 0) is excluded.
  const Poly x0 = Poly::var(0), x1 = Poly::var(1);
  const Box box{{Q(0), Q(0)}, {q_ratio(1, 4), q_ratio(1, 4)}};
  Reduced_path rp{box, {{x0, POS}, {x1, POS}}, {}};
  REQUIRE(simplify_path(rp));
  // (x0 - x1)^2 + x0^2 x1 >= 0 vanishes only at the corner, but its Bernstein
  // coefficients on the box are not all >= 0 (the valley x0 = x1): the chart decides it.
  const Poly good = (x0 - x1) * (x0 - x1) + x0 * x0 * x1;
  CHECK(!sign_bound(good, box).nonneg);
  CHECK(certify(Sym(good, Poly(Q(1))), POS | ZERO, rp) == 'C');
  // x0 - 2 x1 also vanishes at the corner, and is negative above x1 = x0 / 2.
  const Poly bad = x0 - Q(2) * x1;
  const char v = certify(Sym(bad, Poly(Q(1))), POS | ZERO, rp);
  CHECK(v != 'C');
  CHECK(v != 'B');
  CHECK(v != 'D');
}

TEST_CASE("cases proof: BR-2.1b is proved on its polar chart, and the adjacent families delegate it there",
          "[cases][proof]") {
  for (int kind = 1; kind <= 2; ++kind) {
    INFO("chart kind " << kind);
    Checked_family chart = br21b_chart_family(kind);
    const Family_result r = prove_family(chart.fam, Search_limits{});
    REQUIRE(r.complete);
    REQUIRE(r.cases.count("BR-2.1b"));
    CHECK(r.cases.at("BR-2.1b").boxes >= 1);
    for (const auto& [name, rec] : r.cases) {
      INFO(name);
      CHECK(name == "BR-2.1b");  // every other path is outside the chart
      CHECK(!rec.refuted);
    }
    CHECK(check_family(chart.fam, r.certificate, {}).empty());
    // The adjacent family names the chart and marks its BR-2.1b paths 'W'.
    Checked_family adj = adjacent_family(true, kind == 1 ? std::array<bool, 4>{{true, true, false, false}}
                                                         : std::array<bool, 4>{{false, false, true, true}});
    REQUIRE(adj.fam.delegates_to == std::vector<std::string>{chart.fam.name});
    const Family_result ra = prove_family(adj.fam, Search_limits{});
    REQUIRE(ra.complete);
    bool delegated = false;
    for (const std::string& line : ra.certificate) delegated |= line.find("BR-2.1b:W") != std::string::npos;
    CHECK(delegated);
    // Rational chart points map into BR-2.1b, where the concrete code passes.
    for (int i = 1; i < 8; ++i)
      for (int j = 1; j < 8; ++j) {
        const std::vector<Q> p{q_ratio(i, 8), q_ratio(j, 8), Q(0), Q(0)};
        CHECK(chart.confirm(p).empty());
      }
  }
  // Not vacuous: BR-2.1a's construction (b = (x, y)) on the same chart is
  // refuted (b inside Disk(c3, c4): the angle at b of (b, c4, c3) is obtuse).
  Checked_family bad = br21b_chart_family(1);
  bad.fam.run = [] {
    const Sym r = Sym::param(0), t = Sym::param(1);
    const Sym den = 1 + t * t;
    const Sym x = 2 - r * (1 - t * t) / den, y = 1 - r * (2 * t) / den;
    Run_output out;
    if (!(y < 1 && (2 - x) * (2 - x) < y * (2 - y))) return out.outside = true, out;
    const nonobtuse::sym::Rational_point L{Sym(0), y}, B{x, Sym(0)};
    const sc::One_edge_leaf leaf{L, B, {{true, true, false, false}}};
    return sym_output(sc::construct_named(sc::BR_cases(), "BR-2.1a", sc::Adjacent_chord{L, B}),
                      sc::region_boundary(leaf));
  };
  Search_limits lim;
  lim.max_level = 4;
  const Family_result rb = prove_family(bad.fam, lim);
  REQUIRE(rb.cases.count("BR-2.1a"));
  CHECK(rb.cases.at("BR-2.1a").refuted);
}

TEST_CASE("cases proof: every registry entry says how the text relates to it, naming only existing text variants",
          "[cases][proof]") {
  namespace rc = nonobtuse::internal::cases;
  const std::vector<Checked_family> variants = text_variant_families();
  std::set<std::string> named;  // the variant families some entry names
  int entries = 0;
  rc::for_each_case_table([&](const char*, const auto& table) {
    for (const auto& e : table) {
      ++entries;
      INFO(e.name);
      REQUIRE(e.text.variants != nullptr);
      REQUIRE(e.text.note != nullptr);
      const bool runs_variants =
          e.text.relation == rc::Text_relation::variant || e.text.relation == rc::Text_relation::completed;
      const bool may_run_variants = e.text.relation == rc::Text_relation::irrational;
      if (!may_run_variants) CHECK(runs_variants == (*e.text.variants != 0));
      if (e.text.relation == rc::Text_relation::irrational) CHECK(*e.text.note != 0);  // says where it is checked
      if (*e.text.variants == 0) continue;
      int matches = 0;
      for (const Checked_family& v : variants)
        if (v.fam.name.rfind(e.text.variants, 0) == 0) {
          ++matches;
          named.insert(v.fam.name);
        }
      CHECK(matches > 0);
    }
  });
  CHECK(entries == 73);
  for (const Checked_family& v : variants) {
    INFO(v.fam.name);
    CHECK(v.text_variant);
    CHECK(named.count(v.fam.name) == 1);  // no variant that no entry reads
  }
}

TEST_CASE("cases proof: the text's 'acute' of BL-1.3 holds: BL-1.3b is valid on the right-angle curve too",
          "[cases][proof]") {
  Checked_family f = text_BL_a_iff_acute("1.3", {{false, false, true, false}});
  const Family_result r = prove_family(f.fam, Search_limits{});
  CHECK(r.complete);
  CHECK(r.cases.count("BL-1.3b [text, a iff acute]") == 1);
  for (const auto& [name, rec] : r.cases) {
    INFO(name);
    CHECK(!rec.refuted);
    CHECK(rec.undecided == 0);
  }
}

TEST_CASE(
    "cases proof: Note 1 where the angle at the midpoint is 'not acute' (AR-1.1, AR-1.2, BA-1.2) holds and "
    "splits the right angle the library keeps whole",
    "[cases][proof]") {
  using nonobtuse::Rational;
  using nonobtuse::Rational_point;
  for (const Checked_family& f :
       {text_AR_1_not_acute("AR-1.1", 1), text_AR_1_not_acute("AR-1.2", 2), text_BA_1_2_not_acute()}) {
    INFO(f.fam.name);
    const Family_result r = prove_family(f.fam, Search_limits{});
    CHECK(r.complete);
    REQUIRE(r.cases.size() == 1);
    CHECK(!r.cases.begin()->second.refuted);
    CHECK(r.cases.begin()->second.undecided == 0);
  }
  // On the right-angle curves (AR-1.1: xb + 2 yl = 5, AR-1.2: 2 xb + yl = 5; BA-1.2: (2 - yl)(2 - yr) = 1) the
  // text's split is two triangles where the library has one, and valid; off them the two agree.
  const auto split_adds_one = [](const rc::One_edge_leaf& leaf, const rc::Case_result& library, const rc::Point& m) {
    rc::Case_result text = library;
    note1_where_not_acute(text.triangles, leaf.e1, leaf.e2, m);
    CHECK(rc::check_case(leaf, text).ok);
    return text.triangles.size() - library.triangles.size();
  };
  // AR-1.2 is AR-1.1 reflected in y = x: its note 1 triangle comes rotated, (e2, m3, e1).
  for (const auto& [name, mid, xb, yl, extra] : {std::tuple{"AR-1.1", 1, q_ratio(3, 2), q_ratio(7, 4), 1u},
                                                 {"AR-1.1", 1, q_ratio(3, 2), q_ratio(3, 2), 0u},
                                                 {"AR-1.1", 1, q_ratio(7, 4), q_ratio(15, 8), 0u},
                                                 {"AR-1.2", 2, q_ratio(7, 4), q_ratio(3, 2), 1u},
                                                 {"AR-1.2", 2, q_ratio(3, 2), q_ratio(3, 2), 0u},
                                                 {"AR-1.2", 2, q_ratio(15, 8), q_ratio(7, 4), 0u}}) {
    INFO(name << " at " << xb << ", " << yl);
    const rc::Point L = Rational_point{Rational(0), Rational(yl)}, B = Rational_point{Rational(xb), Rational(0)};
    std::array<bool, 4> mids{{false, false, false, false}};
    mids[std::size_t(mid)] = true;
    const rc::One_edge_leaf leaf{L, B, mids};
    CHECK(split_adds_one(leaf, rc::construct_named(rc::AR_cases(), name, rc::Adjacent_chord{L, B}),
                         rc::midpoint(mid)) == extra);
    CHECK(text_AR_1_not_acute(name, mid).confirm({xb, yl}).empty());
  }
  for (const auto& [yl, yr, extra] : {std::tuple{q_ratio(1, 2), q_ratio(4, 3), 1u},
                                      {q_ratio(1, 2), q_ratio(3, 2), 0u},
                                      {q_ratio(0, 1), q_ratio(3, 2), 1u}}) {
    rc::Opposite_normal_form f{Rational(yl), Rational(yr)};
    f.m2 = true;
    const rc::One_edge_leaf leaf{f.L(), f.R(), {{false, true, false, false}}};
    CHECK(split_adds_one(leaf, rc::construct_named(rc::opposite_cases(), "BA-1.2", f), rc::m2()) == extra);
    CHECK(text_BA_1_2_not_acute().confirm({yl, yr}).empty());
  }
}

TEST_CASE("cases proof: BR-2.1b with e1 on the circle, which the text assigns to no case, holds on the polar chart",
          "[cases][proof]") {
  using nonobtuse::Rational;
  using nonobtuse::Rational_point;
  const Checked_family f = text_BR_2_1_circle_to_b();
  const Family_result r = prove_family(f.fam, Search_limits{});
  CHECK(r.complete);
  REQUIRE(r.cases.count("BR-2.1b [text, circle to b]") == 1);
  CHECK(!r.cases.at("BR-2.1b [text, circle to b]").refuted);
  CHECK(r.cases.at("BR-2.1b [text, circle to b]").undecided == 0);
  // The chart's face r = 1 is the circle: (r, t) = (1, 1/2) is (x, y) = (7/5, 1/5), where (2 - x)^2 = y (2 - y).
  // There the library takes BR-2.1a, and BR-2.1b (the variant's reading) is valid too.
  const Rational x(q_ratio(7, 5)), y(q_ratio(1, 5));
  CHECK((2 - x) * (2 - x) == y * (2 - y));
  const rc::Point L = Rational_point{Rational(0), y}, B = Rational_point{x, Rational(0)};
  const rc::One_edge_leaf leaf{L, B, {{true, true, false, false}}};
  CHECK(rc::triangulate_adjacent(leaf).name == "BR-2.1a");
  CHECK(rc::check_case(leaf, rc::construct_named(rc::BR_cases(), "BR-2.1b", rc::Adjacent_chord{L, B})).ok);
  CHECK(f.confirm({Q(1), q_ratio(1, 2)}).empty());
}

TEST_CASE("cases proof: BA-2a where 'the domain contains the center' read closed fails on the chord through it",
          "[cases][proof]") {
  Checked_family f = text_BA_2_closed();
  const Family_result r = prove_family(f.fam, Search_limits{});
  const auto it = r.cases.find("BA-2a [text, a iff the closed domain holds a]");
  REQUIRE(it != r.cases.end());
  REQUIRE(it->second.refuted);
  const std::vector<Q>& x = it->second.counterexample;
  CHECK(x[0] + x[1] == 2);  // a on the chord: a zero-area triangle
  CHECK(!f.confirm(x).empty());
  CHECK(!r.cases.at("BA-2b [text, a iff the closed domain holds a]").refuted);
}

TEST_CASE("cases proof: the text's 5.5.1, completed, fails with one bottom point where the library does not use it",
          "[cases][proof]") {
  Checked_family f = two_edge_family(true, 1, 0, Two_edge_target::text_everywhere);
  CHECK(f.text_variant);
  const Family_result r = prove_family(f.fam, Search_limits{});
  const auto it = r.cases.find("5.5.1 [text, everywhere]");
  REQUIRE(it != r.cases.end());
  REQUIRE(it->second.refuted);
  const std::vector<Q>& x = it->second.counterexample;
  CHECK(!f.confirm(x).empty());
  // the library does not select the text's 5.5.1 there
  const auto zero = to_rational(Q(0));
  nonobtuse::internal::cases::Two_edge_leaf leaf{{to_rational(x[0]), zero}, {to_rational(x[2]), zero},
                                                 {{to_rational(x[1]), zero}}};
  CHECK(nonobtuse::internal::cases::triangulate_two_edge(leaf).name == "5.5.1*");
}

TEST_CASE("cases proof: a stored certificate's verdicts are read per case, names with spaces included",
          "[cases][proof]") {
  const std::string path = "test_proof_stored_certificate.cert";
  {
    std::ofstream os(path);
    os << "# prove-cases certificate: text X\n# box: level index... | per path case:codes\n"
          "refuted 9/16 62/256 | C [text, split 1]\n"
          "1 0 0 | A [text, split 1]:TBBZ B:X C [text, split 1]:refuted\n"
          "1 1 0 | A [text, split 1]:TB?B D:U\n"
          "1 0 1 | \n";
  }
  std::map<std::string, Stored_case> cases;
  REQUIRE(read_stored_cases(path, 2, cases));
  std::remove(path.c_str());
  CHECK(cases.size() == 4);
  CHECK(cases["A [text, split 1]"].open);  // its '?' in the second box
  CHECK(!cases["A [text, split 1]"].refuted);
  CHECK(!cases["B"].open);
  CHECK(cases["D"].open);
  REQUIRE(cases["C [text, split 1]"].refuted);
  CHECK(cases["C [text, split 1]"].counterexample == std::vector<Q>{q_ratio(9, 16), q_ratio(31, 128)});
  CHECK(!read_stored_cases("no such certificate.cert", 2, cases));
  CHECK(certificate_file_name("text BL-2.6 split yl >= 0.2343") == "text_BL-2.6_split_yl____0.2343.cert");
}

TEST_CASE("cases proof: a fifth parameter is a variable (two-edge leaves with three side points)", "[cases][proof]") {
  // Poly::max_vars was 4 while the three-point 5.5.1 families have five
  // parameters: x_4 was written outside the exponent array and read back as
  // the constant 1, so those runs never saw x2.
  const Poly x4 = Poly::var(4);
  CHECK(!x4.is_constant());
  CHECK(x4.degree(4) == 1);
  CHECK(x4.eval({Q(0), Q(0), Q(0), Q(0), Q(3)}) == 3);
  // x0 - x4 on [0, 1] x .. x [2, 3]: negative, certified by Bernstein bounds on five dimensions.
  const Poly d = Poly::var(0) - x4;
  const Box b{{Q(0), Q(0), Q(0), Q(0), Q(2)}, {Q(1), Q(1), Q(1), Q(1), Q(3)}};
  CHECK(sign_bound(d, b).neg);
  CHECK(!sign_bound(d, Box{{Q(0), Q(0), Q(0), Q(0), Q(0)}, {Q(1), Q(1), Q(1), Q(1), Q(3)}}).neg);
  // Exact division in five parameters: (x0 - x4)(x1 x3 + 2 x2^2 - 1/3) / (x0 - x4), and not by x0 - x3.
  const Poly q = Poly::var(1) * Poly::var(3) + Q(2) * Poly::var(2) * Poly::var(2) - Poly(q_ratio(1, 3));
  REQUIRE(bool((d * q).divided_by(d)));
  CHECK(*(d * q).divided_by(d) == q);
  CHECK(!(d * q + Poly(Q(1))).divided_by(d));
  CHECK(!(d * q).divided_by(Poly::var(0) - Poly::var(3)));
  CHECK(!(d * q).divided_by(d * d));
  // Beyond max_vars a parameter is refused, not silently constant.
  CHECK_THROWS_AS(Poly::var(Poly::max_vars), std::out_of_range);
  // The merged three-point family's x2 reaches the code: its parameter list and a run at one point.
  const Checked_family f = merged_two_edge_family(3);
  REQUIRE(f.fam.params.size() == 5);
  CHECK(f.fam.params.back() == "x2");
  const std::vector<Q> x{q_ratio(1, 4), q_ratio(1, 2), q_ratio(3, 4), Q(1), q_ratio(3, 2)};
  CHECK(f.confirm(x).empty());
  // On the point box the symbolic run takes one path, and e2 = (x2, 0) = (3/2, 0) is a vertex of it.
  const std::vector<Path> paths = explore(f.fam, Box{x, x}, 8);
  REQUIRE(paths.size() == 1);
  bool e2_seen = false;
  for (const auto& t : paths[0].out.triangles)
    for (const auto& v : t.v) e2_seen |= v.x.eval(x) == q_ratio(3, 2) && v.y.eval(x) == 0;
  CHECK(e2_seen);
}

TEST_CASE("cases proof: a path whose constraint is a monomial multiple of another plus a positive rest is empty",
          "[cases][proof]") {
  // The band of the merged fill keeps b1 on its top row iff b1 > x1 b3 / x2:
  // the other branch, b1 x2 - x1 b3 <= 0, is empty under x1 > 0, b1 > x1,
  // x2 > b3 (b1 x2 - x1 b3 = x2 (b1 - x1) + x1 (x2 - b3)), on the whole box.
  const Poly x1 = Poly::var(0), b1 = Poly::var(1), b3 = Poly::var(3), x2 = Poly::var(4);
  const Box box{std::vector<Q>(5, Q(0)), std::vector<Q>(5, Q(2))};
  std::vector<Constraint> cs{{x1, POS}, {b1 - x1, POS}, {x2 - b3, POS}, {(b1 * x2 - x1 * b3).sign_key(), NEG | ZERO}};
  CHECK(path_empty_by_multiples(Reduced_path{box, cs, {}}));
  // The branch taken, b1 x2 - x1 b3 > 0, is not empty; nor is the other one without b1 > x1.
  cs.back().mask = POS;
  CHECK(!path_empty_by_multiples(Reduced_path{box, cs, {}}));
  cs.back().mask = NEG | ZERO;
  cs.erase(cs.begin() + 1);
  CHECK(!path_empty_by_multiples(Reduced_path{box, cs, {}}));
}

TEST_CASE("cases proof: the order chart decides a product of gaps at the corner where ordered points meet, and "
          "nothing that fails there",
          "[cases][proof]") {
  // 5.5.2 with two bottom points (doc/proofs.md, "The order chart"): x0 = x1
  // (e1), x1 = b1, x2 = b2, x3 = y2, u = 2 - y2. The angle at A' of the
  // Corollary 1 triangle of the band (b1, b2) is 4 (b1 - L)(b2 - L)/(4 + u^2),
  // L = x1 u / 2: zero where e1, b1, b2 run together onto the corner c1 and
  // non-negative only because x1 < b1 < b2, which Bernstein bounds do not see.
  const Poly x0 = Poly::var(0), x1 = Poly::var(1), x2 = Poly::var(2), x3 = Poly::var(3);
  const Poly u = Poly(Q(2)) - x3;
  const Box box{{Q(0), Q(0), Q(0), q_ratio(15, 8)}, {q_ratio(1, 4), q_ratio(1, 4), q_ratio(1, 4), Q(2)}};
  const std::vector<Constraint> cs{{x0, POS}, {x1 - x0, POS}, {x2 - x1, POS}, {(x3 - Poly(Q(2))).sign_key(), NEG}};
  Reduced_path rp{box, cs, {}};
  REQUIRE(simplify_path(rp));
  const Poly good = (u * x0 - Q(2) * x1) * (u * x0 - Q(2) * x2);
  CHECK(!sign_bound(good, box).nonneg);
  CHECK(certify(Sym(good, u * u + Poly(Q(4))), POS | ZERO, rp) == 'O');
  // The chart itself: b1 = x1 + k1, b2 = x1 + k1 + k2, each gap's range from the box.
  Order_chart chart;
  REQUIRE(order_chart(rp, chart));
  CHECK(chart.apply(x2) == x0 + x1 + x2);
  CHECK(chart.box.lo[2] == 0);
  CHECK(chart.box.hi[2] == q_ratio(1, 4));
  // Without the order it is not decided: the same condition with b2 > b1 dropped.
  Reduced_path unordered{box, {cs[0], cs[1], cs[3]}, {}};
  REQUIRE(simplify_path(unordered));
  CHECK(certify(Sym(good, Poly(Q(1))), POS | ZERO, unordered) == '?');
  // A wrong condition vanishing at the same corner, (b1 - e1) - (b2 - b1) >= 0
  // (gaps growing towards e1): not certified, and refuted by an exact
  // feasible point of the box.
  const Poly bad = Q(2) * x1 - x0 - x2;
  CHECK(certify(Sym(bad, Poly(Q(1))), POS | ZERO, rp) == '?');
  Path p;
  p.box = box;
  p.constraints = cs;
  p.conditions.push_back({"gaps", Sym(bad, Poly(Q(1))), POS | ZERO});
  std::vector<Q> x;
  std::string why;
  REQUIRE(find_counterexample(p, false, x, why));
  CHECK(why == "gaps");
  CHECK(x[0] > 0);
  CHECK(x[1] > x[0]);
  CHECK(x[2] > x[1]);
  CHECK(bad.eval(x) < 0);
}

TEST_CASE("cases proof: 5.5.2 with two bottom points is proved on one box through the order chart, and its "
          "certificate with one verdict changed is refused",
          "[cases][proof]") {
  const Checked_family f = two_edge_family(false, 2, 0);
  const Family_result r = prove_family(f.fam, Search_limits{});
  REQUIRE(r.complete);
  for (const auto& [name, rec] : r.cases) {
    INFO(name);
    CHECK(!rec.refuted);
  }
  REQUIRE(r.certificate.size() == 1);
  const std::size_t o = r.certificate[0].find('O', r.certificate[0].find(" | "));
  REQUIRE(o != std::string::npos);  // the angle at A' of the band (b1, b2): 'O'
  CHECK(check_family(f.fam, r.certificate, {}).empty());
  std::vector<std::string> forged = r.certificate;
  forged[0][o] = 'B';
  CHECK(!check_family(f.fam, forged, {}).empty());
}

TEST_CASE("cases proof: a family's own path limit replaces the search's default, and --max-paths overrides it",
          "[cases][proof]") {
  // 5.5.1 with two bottom points through the entry: the root box has 49
  // paths, one more than the default limit, at every scale towards the
  // corner where every parameter approaches 2.
  const Checked_family f = two_edge_family(true, 2, 0);
  CHECK(f.fam.max_paths == 1000);
  CHECK(two_edge_family(true, 1, 0).fam.max_paths == 0);
  Search_limits lim;
  lim.max_level = 0;  // the root box only
  const Family_result own = prove_family(f.fam, lim);
  CHECK(own.complete);
  CHECK(own.certificate.size() == 1);
  lim.family_max_paths = false;  // prove-cases --max-paths 48
  const Family_result fixed = prove_family(f.fam, lim);
  CHECK(!fixed.complete);
  REQUIRE(fixed.certificate.size() == 1);
  CHECK(fixed.certificate[0].find("UNDECIDED") != std::string::npos);
}
