// Messages speak the user's coordinates (internal/input/number_text.h,
// prepare_domain.h): the place of a crossing, a touch, a duplicate vertex or
// a zero-length edge is given in the file's coordinates, exactly ("4", "0.1",
// "2/3 (about 0.66666666666666667)"), never as internal grid integers, and a
// coordinate written 1e999 is printed 1e999, not inf.
#include <nonobtuse/Errors.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/io/read_poly.h>

#include <catch2/catch.hpp>

#include <climits>
#include <random>
#include <sstream>
#include <string>

using nonobtuse::Domain_error;
using nonobtuse::ratio;
using nonobtuse::Rational;
using nonobtuse::internal::approximate_text;
using nonobtuse::internal::exact_text;

namespace {

std::string exact(const Rational& r) { return exact_text(r.get_mpq_t()); }
std::string approx(const Rational& r) { return approximate_text(r.get_mpq_t()); }

/// The error text of a .poly given as a string (empty if it is accepted).
std::string refusal(const std::string& poly, nonobtuse::Domain_options opt = {}) {
  std::istringstream is(poly);
  try {
    const nonobtuse::Polygonal_domain_2<> d(nonobtuse::read_poly(is, "t.poly"), opt);
  } catch (const nonobtuse::Error& e) { return e.what(); }
  return {};
}

Rational power_of_ten(int k) {
  Rational r(1);
  for (int i = 0; i < (k < 0 ? -k : k); ++i) r *= 10;
  return k < 0 ? Rational(1) / r : r;
}

}  // namespace

TEST_CASE("number text: exact values as the file would write them", "[io][messages]") {
  CHECK(exact(0) == "0");
  CHECK(exact(4) == "4");
  CHECK(exact(-17) == "-17");
  CHECK(exact(ratio(1, 10)) == "0.1");
  CHECK(exact(ratio(-5, 2)) == "-2.5");
  CHECK(exact(ratio(1, 1024)) == "0.0009765625");
  CHECK(exact(power_of_ten(999)) == "1e999");
  CHECK(exact(-ratio(25, 10) * power_of_ten(-300)) == "-2.5e-300");
  CHECK(exact(power_of_ten(20)) == "100000000000000000000");  // positional up to 10^20, like JavaScript
  CHECK(exact(power_of_ten(21)) == "1e21");
  CHECK(exact(ratio(1, 1000000)) == "0.000001");
  CHECK(exact(ratio(1, 10000000)) == "1e-7");
  // Not a short decimal: p/q, with a correctly rounded 17-digit decimal beside it.
  CHECK(exact(ratio(1, 3)) == "1/3 (about 0.33333333333333333)");
  CHECK(exact(ratio(-2, 3)) == "-2/3 (about -0.66666666666666667)");
  CHECK(exact(Rational(1) / power_of_ten(40) / 3) ==
        "1/30000000000000000000000000000000000000000 (about 3.3333333333333333e-41)");
  // 2^-100 has 100 decimal places: exact as p/q, since 31+ significant digits are not "short".
  Rational tiny(1);
  for (int i = 0; i < 100; ++i) tiny /= 2;
  CHECK(exact(tiny) == "1/1267650600228229401496703205376 (about 7.8886090522101181e-31)");
  // A fraction too long to read: only the decimal, marked as approximate.
  CHECK(exact(power_of_ten(90) / 7) == "about 1.4285714285714286e89");
}

TEST_CASE("number text: approximations round correctly and never overflow", "[io][messages]") {
  CHECK(approx(ratio(1, 10)) == "0.1");  // not 0.10000000000000001: the exact value rounds to 0.1
  CHECK(approx(power_of_ten(999)) == "1e999");
  CHECK(approx(-power_of_ten(-999)) == "-1e-999");
  CHECK(approx(ratio(2, 3)) == "0.66666666666666667");
  CHECK(approx(Rational(99999999999999999) / 10) == "9999999999999999.9");
  CHECK(approx(Rational(999999999999999999)) == "1000000000000000000");      // the carry makes a new digit
  CHECK(approx(Rational(999999999999999995) / 10000) == "100000000000000");  // a tie rounds away from zero
  CHECK(approx(Rational(999999999999999994) / 10000) == "99999999999999.999");
  CHECK(nonobtuse::to_decimal_string(power_of_ten(999)) == "1e999");
}

TEST_CASE("messages: a bow-tie's crossing in file coordinates, no grid integers", "[domain][messages]") {
  // Side 8: the two diagonals cross at (4, 4); the grid point is (2^61, 2^61).
  const std::string m = refusal("4 2 0 0\n1 0 0\n2 8 8\n3 8 0\n4 0 8\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  CHECK(m ==
        "t.poly: ring 0 crosses itself: segment from vertex 1 (line 2) at (0, 0) to vertex 2 (line 3) at (8, 8) "
        "and segment from vertex 3 (line 4) at (8, 0) to vertex 4 (line 5) at (0, 8) cross at (4, 4)");
  CHECK(m.find("grid") == std::string::npos);
  CHECK(m.find("2305843009213693952") == std::string::npos);
}

TEST_CASE("messages: a crossing that is not a short decimal is given as p/q with a decimal", "[domain][messages]") {
  // (0,0)-(2,1) meets (0,1)-(1,0) at (2/3, 1/3).
  const std::string m = refusal("4 2 0 0\n1 0 0\n2 2 1\n3 0 1\n4 1 0\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  CHECK_THAT(m, Catch::EndsWith(" cross at (2/3 (about 0.66666666666666667), 1/3 (about 0.33333333333333333))"));
  CHECK(m.find("grid") == std::string::npos);
}

TEST_CASE("messages: touching rings, duplicate vertices, zero-length and folded edges name file points",
          "[domain][messages]") {
  // A hole whose vertex (2, 0.5) lies on the outer square's edge x = 2 (dyadic: exact without snapping).
  const std::string touch = refusal(
      "7 2 0 0\n1 0 0\n2 2 0\n3 2 2\n4 0 2\n5 2 0.5\n6 1 1\n7 1 0.25\n"
      "7 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 5\n1\n1 1.25 0.75\n");
  CHECK_THAT(touch,
             Catch::Contains("rings 0 and 1 touch: ") &&
                 Catch::Contains("touch at vertex 5 (line 6) at (2, 0.5), which lies inside the first segment") &&
                 !Catch::Contains("grid"));
  const std::string duplicate = refusal("4 2 0 0\n1 0 0\n2 1 0\n3 0 0\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  CHECK_THAT(duplicate, Catch::Contains("are at the same point, (0, 0)") && !Catch::Contains("grid"));
  // With a precision, the place is where snapping put the vertices, and the message says it was snapped.
  nonobtuse::Domain_options snap;
  snap.precision = 4;
  const std::string zero = refusal("3 2 0 0\n1 0 0\n2 0.001 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n", snap);
  CHECK_THAT(zero,
             Catch::Contains("after snapping to the 2^-4 grid of the root square, ring 0 has a zero-length edge "
                             "from vertex 1 (line 2) at (0, 0) to vertex 2 (line 3) at (0.001, 0) (both at (0, 0))"));
  // A spike: the ring runs out along y = 0 and back over itself.
  const std::string fold = refusal("4 2 0 0\n1 0 0\n2 4 0\n3 2 0\n4 0 2\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  CHECK_THAT(fold, Catch::Contains("folds back on itself") && Catch::Contains("overlap (collinear) from ") &&
                       Catch::Contains("(2, 0)") && !Catch::Contains("grid"));
}

TEST_CASE("messages: a coordinate written 1e999 is printed 1e999, not inf", "[domain][messages]") {
  const std::string m = refusal("3 2 0 0\n1 0 0\n2 1e999 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n");
  CHECK(m ==
        "t.poly: vertex 2 (line 3) at (1e999, 0) needs quadtree depth 2320 to sit on a quad corner, above the "
        "depth limit 48; raise --max-depth (at most 61) or snap with --precision");
}

TEST_CASE("number text: the 128-bit decimal path equals the GMP path, and leaves what it cannot hold to GMP",
          "[io][messages]") {
  using nonobtuse::internal::general_exact_text;
  using nonobtuse::internal::small_exact_text;
  std::mt19937_64 rng(9);
  std::size_t fast = 0, fallback = 0;
  auto check = [&](const Rational& q) {
    INFO(nonobtuse::to_string(q));
    const std::string general = general_exact_text(q.get_mpq_t());
    const std::string small = small_exact_text(q.get_mpq_t());
    if (small.empty()) ++fallback;
    else {
      ++fast;
      REQUIRE(small == general);
    }
    REQUIRE(exact(q) == general);
  };
  const long extremes[] = {1, -1, 7, 10, -100, LONG_MAX, LONG_MIN, LONG_MAX - 1, LONG_MIN + 1, 999999999999999999L};
  for (int k = 0; k < 100000; ++k) {
    // n / (2^a 5^b [* 3]), with 64-bit numerators (extremes included) and exponents that
    // cross both the 64-bit denominator and the 128-bit |q| 10^k limits.
    const long n = (k % 7 == 0) ? extremes[std::size_t(k / 7) % 10] : long(rng() >> (rng() % 64));
    if (n == 0) continue;
    Rational den = power_of_ten(0);
    const unsigned a = unsigned(rng() % 70), b = unsigned(rng() % 32);
    for (unsigned j = 0; j < a; ++j) den *= 2;
    for (unsigned j = 0; j < b; ++j) den *= 5;
    if (rng() % 10 == 0) den *= 3;
    Rational q(n);
    q /= den;
    check(q);
    if (rng() % 4 == 0) check(q * power_of_ten(int(rng() % 25)));  // numerators beyond 64 bits
  }
  CHECK(fast > 30000);
  CHECK(fallback > 10000);
  // The limits: 2^63 - 1 over 2^63 needs 5^63 (beyond 2^128); over 5^27 it fits, over 5^28 (> 2^64) not.
  CHECK(small_exact_text(Rational(Rational(LONG_MAX) / power_of_ten(0) / Rational("9223372036854775808")).get_mpq_t())
            .empty());
  CHECK(small_exact_text(Rational(Rational(1) / Rational("7450580596923828125")).get_mpq_t()) ==
        "1.34217728e-19");
  CHECK(small_exact_text(Rational(Rational(1) / Rational("37252902984619140625")).get_mpq_t()).empty());
  CHECK(exact(Rational(1) / Rational("37252902984619140625")) == "2.68435456e-20");
}
