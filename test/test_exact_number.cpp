// Exact number tokens (io/exact_number.h): decimal text must become the
// rational it names, never the nearest double.
#include <catch2/catch.hpp>

#include <nonobtuse/io/exact_number.h>

#include <cfloat>
#include <random>
#include <string>
#include <vector>

using nonobtuse::Parse_error;
using nonobtuse::Rational;
using nonobtuse::parse_exact_number;
using nonobtuse::try_parse_exact_number;

namespace {

Rational parse(const std::string& token) { return parse_exact_number(token, "t.poly:23"); }

Rational ten_to(int k) {
  Rational r(1);
  for (int i = 0; i < k; ++i) r *= 10;
  return r;
}

}  // namespace

TEST_CASE("exact_number: 0.1 is exactly 1/10, not the nearest double", "[io]") {
  REQUIRE(parse("0.1") == Rational(1, 10));
  REQUIRE(parse("0.1") != Rational(0.1));
  REQUIRE(nonobtuse::to_string(parse("0.1")) == "1/10");
}

TEST_CASE("exact_number: decimal forms", "[io]") {
  CHECK(parse("-3") == Rational(-3));
  CHECK(parse("+2.5e-3") == Rational(1, 400));
  CHECK(parse("1E10") == Rational(10000000000L));
  CHECK(parse(".5") == Rational(1, 2));
  CHECK(parse("5.") == Rational(5));
  CHECK(parse("-.25") == Rational(-1, 4));
  CHECK(parse("12.5e1") == Rational(125));
  CHECK(parse("1e+2") == Rational(100));
  CHECK(parse("007") == Rational(7));
  CHECK(parse("010") == Rational(10));  // not octal, as GMP's base-0 strings would read it
  CHECK(parse("0.010") == Rational(1, 100));
  CHECK(parse("010/0012") == Rational(5, 6));
  CHECK(parse("0.000") == Rational(0));
  CHECK(parse("-0") == Rational(0));
  CHECK(parse("0.200000") == Rational(1, 5));
  CHECK(parse("-0.776400") == Rational(-1941, 2500));
  CHECK(parse("3.0e-07") == Rational(3, 10000000));
  CHECK(parse("1e007") == Rational(10000000));
}

TEST_CASE("exact_number: rationals p/q as written by the exact writers", "[io]") {
  CHECK(parse("1/3") == Rational(1, 3));
  CHECK(parse("1/3") * 3 == Rational(1));
  CHECK(parse("-7/2") == Rational(-7, 2));
  CHECK(parse("+7/2") == Rational(7, 2));
  // Stored canonical: a non-canonical GMP rational would print "2/4".
  CHECK(nonobtuse::to_string(parse("2/4")) == "1/2");
  CHECK(nonobtuse::to_string(parse("0.50")) == "1/2");
  CHECK(nonobtuse::to_string(parse("-6/3")) == "-2");
}

TEST_CASE("exact_number: values no double can hold come out exact", "[io]") {
  // Each of these would differ (or overflow) if the parser went through a double.
  CHECK(parse("9007199254740993") == Rational(9007199254740992L) + 1);
  CHECK(parse("0.30000000000000001") != parse("0.3"));
  CHECK(parse("0.30000000000000001") - parse("0.3") == Rational(1) / ten_to(17));
  CHECK(parse("1e400") == ten_to(400));
  CHECK(parse("1e400") > Rational(DBL_MAX));
  CHECK(parse("1e-400") * ten_to(400) == Rational(1));
  CHECK(parse("-1.5e-400") * ten_to(401) == Rational(-15));
  CHECK(parse("123456789012345678901234567890") ==
        Rational(123456789012345L) * ten_to(15) + Rational(678901234567890L));
}

TEST_CASE("exact_number: the exponent bound is 100000", "[io]") {
  CHECK(parse("1e100000") == parse("10e99999"));
  CHECK(parse("1e-100000") * parse("1e100000") == Rational(1));
  REQUIRE_THROWS_AS(parse("1e100001"), Parse_error);
  REQUIRE_THROWS_AS(parse("1e-100001"), Parse_error);
  // Must be refused at once, not computed (and not wrapped around).
  REQUIRE_THROWS_WITH(parse("0e99999999999999999999999"), Catch::Contains("exponent"));
  REQUIRE_THROWS_WITH(parse("1e18446744073709551617"), Catch::Contains("exponent"));
}

TEST_CASE("exact_number: garbage, NaN and infinity are refused", "[io]") {
  const std::vector<std::string> bad = {
      "",     "nan",  "NaN",  "-nan", "inf",  "-inf", "Infinity", "1.2.3", "0x1p3", "0x10", "1e",   "1e+",
      "1E-",  "e5",   ".",    "+",    "-",    "+-1",  "--1",      "1/0",   "1/000", "1/",   "/2",   "1/-3",
      "1.5/2", "1/2/3", "1/3e2", "1 ",  " 1",  "1,5",  "1e5x",     "12abc", "1_000", "1d5",  "٣",    "1.e",
      "e",    "1e1.5", "$1"};
  for (const std::string& token : bad) {
    INFO("token \"" << token << "\"");
    Rational value;
    CHECK_FALSE(try_parse_exact_number(token, value));
    CHECK_THROWS_AS(parse(token), Parse_error);
    // The message locates the token: "file:line:" first, then the token itself.
    CHECK_THROWS_WITH(parse(token), Catch::StartsWith("t.poly:23: invalid number \"" + token + "\""));
  }
}

TEST_CASE("exact_number: the message names the field and the reason", "[io]") {
  REQUIRE_THROWS_WITH(parse_exact_number("nan", "a.poly:7", "x of vertex 5"),
                      Catch::StartsWith("a.poly:7: invalid number \"nan\" for x of vertex 5: ") &&
                          Catch::Contains("NaN"));
  REQUIRE_THROWS_WITH(parse_exact_number("1.2.3", "a.poly:7"), Catch::Contains("'.' at position 4"));
  REQUIRE_THROWS_WITH(parse_exact_number("1/0", "a.poly:7"), Catch::Contains("zero denominator"));
  // A huge token is cut in the message, not echoed whole.
  const std::string huge = std::string(5000, '1') + "x";
  REQUIRE_THROWS_WITH(parse_exact_number(huge, "a.poly:7"), Catch::Contains("(5001 characters)"));
}

TEST_CASE("exact_number: try_parse accepts and sets what parse accepts", "[io]") {
  Rational value(42);
  REQUIRE(try_parse_exact_number("-2.5", value));
  REQUIRE(value == Rational(-5, 2));
  REQUIRE(try_parse_exact_number("1/3", value));
  REQUIRE(value == Rational(1, 3));
}

namespace {

/// A random decimal token "[+-]digits[.digits]", long enough to overflow 64
/// bits sometimes, with runs of 9s, 0s and 5s so that the limits of the
/// 64-bit path (mantissa 2^64 - 1, denominator 2^a 5^b < 2^64) are reached
/// from both sides.
std::string random_decimal(std::mt19937_64& rng) {
  static const char* pool[] = {"0123456789", "9", "0", "5", "1"};
  std::string t;
  const int sign = int(rng() % 3);
  if (sign == 1) t += '-';
  if (sign == 2) t += '+';
  const int len = 1 + int(rng() % 24);
  const char* digits = pool[rng() % 5];
  const std::size_t nd = std::char_traits<char>::length(digits);
  for (int i = 0; i < len; ++i) t += digits[rng() % nd];
  if (rng() % 4 != 0) t.insert(t.size() - std::size_t(rng() % (std::size_t(len) + 1)), ".");
  return t;
}

}  // namespace

TEST_CASE("exact_number: the 64-bit decimal path equals the GMP path, and refuses what it cannot hold", "[io]") {
  using nonobtuse::internal::parse_exact_number_general;
  using nonobtuse::internal::parse_small_decimal;
  std::mt19937_64 rng(20261224);
  std::size_t fast = 0, fallback = 0;
  for (int k = 0; k < 200000; ++k) {
    const std::string t = random_decimal(rng);
    INFO(t);
    Rational general, small;
    REQUIRE(parse_exact_number_general(t, general).empty());
    if (parse_small_decimal(t, small)) {
      ++fast;
      REQUIRE(small == general);
      // Canonical as GMP keeps it: same numerator and denominator.
      REQUIRE(mpz_cmp(small.get_num_mpz_t(), general.get_num_mpz_t()) == 0);
      REQUIRE(mpz_cmp(small.get_den_mpz_t(), general.get_den_mpz_t()) == 0);
    } else {
      ++fallback;
    }
    REQUIRE(parse(t) == general);
  }
  CHECK(fast > 50000);
  CHECK(fallback > 10000);

  Rational v;
  // The largest mantissa and the first beyond it.
  CHECK(parse_small_decimal("18446744073709551615", v));
  CHECK(v == Rational("18446744073709551615"));
  CHECK(!parse_small_decimal("18446744073709551616", v));
  CHECK(parse("18446744073709551616") == Rational("18446744073709551616"));
  CHECK(parse_small_decimal("-1844674407370955161.5", v));
  CHECK(v == Rational("-3689348814741910323/2"));
  // Denominators: 5^27 < 2^64 < 5^28; factors of 2 and 5 cancel first.
  CHECK(parse_small_decimal("0.000000000000000000134217728", v));  // 2^27 / 10^27 = 1 / 5^27
  CHECK(v == Rational(1) / Rational("7450580596923828125"));
  CHECK(!parse_small_decimal("0.0000000000000000000268435456", v));  // 1 / 5^28
  CHECK(parse("0.0000000000000000000268435456") == Rational(1) / Rational("37252902984619140625"));
  CHECK(parse("0.0000000000000000000000000001") == Rational(1) / ten_to(28));
  CHECK(!parse_small_decimal("1e3", v));
  CHECK(!parse_small_decimal("1/3", v));
  CHECK(!parse_small_decimal(".", v));
  CHECK(!parse_small_decimal("-", v));
  CHECK(!parse_small_decimal("1.2.3", v));
  CHECK(!parse_small_decimal("", v));
  CHECK(parse_small_decimal("-0.000", v));
  CHECK(v == 0);
  // What the fast path refuses still gets the general path's message.
  CHECK_THROWS_WITH(parse("1.2.3"), "t.poly:23: invalid number \"1.2.3\": unexpected character '.' at position 4");
}
