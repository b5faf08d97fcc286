// Exact number tokens (io/exact_number.h): decimal text must become the
// rational it names, never the nearest double.
#include <catch2/catch.hpp>

#include <nonobtuse/io/exact_number.h>

#include <cfloat>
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
