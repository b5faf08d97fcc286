// Small_rational (internal/input/small_rational.h), the leaf cases' exact
// number type, against GMP's mpq_class: random operands of every size class
// (small dyadics as the cases make them, values near 2^63 whose results
// overflow into GMP, values that are big from the start), every operation
// and comparison, exact equality of the results and of their printed form,
// and the canonical representation (a value that fits is stored small).
#include <nonobtuse/internal/input/small_rational.h>
#include <nonobtuse/internal/geometry/small_point.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

using nonobtuse::Rational;
using nonobtuse::internal::Small_rational;

namespace {

bool fits_small(const Rational& q) {
  const mpq_srcptr p = q.get_mpq_t();
  return mpz_fits_slong_p(mpq_numref(p)) && mpz_fits_slong_p(mpq_denref(p)) &&
         mpz_get_si(mpq_numref(p)) != std::numeric_limits<long>::min();
}

/// The exact value and the representation rule: small iff it fits.
void require_same(const Small_rational& s, const Rational& q) {
  REQUIRE(s.to_mpq() == q);
  REQUIRE(s.is_small() == fits_small(q));
  REQUIRE(s.sign() == mpq_sgn(q.get_mpq_t()));
  REQUIRE(nonobtuse::internal::to_string(s) == nonobtuse::to_string(q));
}

Rational random_rational(std::mt19937_64& g) {
  auto int_of_bits = [&](int bits) {  // a random integer below 2^bits, as mpz
    mpz_class z = 0;
    for (int b = 0; b < bits; b += 32) z = z * (mpz_class(1) << 32) + mpz_class(static_cast<unsigned long>(g() & 0xffffffffu));
    if (bits % 32) z >>= (32 - bits % 32);
    return z;
  };
  Rational q;
  switch (g() % 6) {
    case 0: {  // a dyadic of the 2x2 frame: k / 2^e
      q = Rational(static_cast<long>(g() % 4097)) / Rational(mpz_class(1) << int(g() % 40));
      break;
    }
    case 1: {  // small numerator and denominator
      q = Rational(static_cast<long>(g() % 2001) - 1000) / Rational(static_cast<long>(g() % 1000 + 1));
      break;
    }
    case 2: {  // near the 63-bit limits: products and sums overflow
      q = Rational(mpz_class(int_of_bits(63))) / Rational(mpz_class(int_of_bits(int(g() % 64))) + 1);
      break;
    }
    case 3: {  // exactly at the limits
      static const std::vector<mpz_class> edges{mpz_class("9223372036854775807"), mpz_class("9223372036854775808"),
                                                mpz_class("9223372036854775806"), mpz_class(1), mpz_class(2)};
      q = Rational(edges[g() % edges.size()]) / Rational(edges[g() % edges.size()]);
      break;
    }
    case 4: {  // big from the start
      q = Rational(mpz_class(int_of_bits(int(60 + g() % 80)))) / Rational(mpz_class(int_of_bits(int(1 + g() % 100))) + 1);
      break;
    }
    default: {  // integers of any size
      q = Rational(mpz_class(int_of_bits(int(g() % 70))));
      break;
    }
  }
  if (g() & 1) q = -q;
  return q;
}

}  // namespace

TEST_CASE("Small_rational: random arithmetic and comparisons equal GMP's, overflow paths included",
          "[cases][small_rational]") {
  std::mt19937_64 g(20261218);
  int big_results = 0, small_results = 0;
  for (int i = 0; i < 40000; ++i) {
    const Rational qa = random_rational(g), qb = random_rational(g);
    const Small_rational a(qa), b(qb);
    require_same(a, qa);
    require_same(b, qb);
    const Small_rational sum = a + b, diff = a - b, prod = a * b, neg = -a;
    require_same(sum, Rational(qa + qb));
    require_same(diff, Rational(qa - qb));
    require_same(prod, Rational(qa * qb));
    require_same(neg, Rational(-qa));
    if (qb != 0) require_same(a / b, Rational(qa / qb));
    REQUIRE((a == b) == (qa == qb));
    REQUIRE((a != b) == (qa != qb));
    REQUIRE((a < b) == (qa < qb));
    REQUIRE((a <= b) == (qa <= qb));
    REQUIRE((a > b) == (qa > qb));
    REQUIRE((a >= b) == (qa >= qb));
    REQUIRE((a == a) == true);
    // Compound assignment, copies and moves, including between representations.
    Small_rational c = a;
    c += b;
    require_same(c, Rational(qa + qb));
    c *= b;
    require_same(c, Rational((qa + qb) * qb));
    Small_rational d(std::move(c));
    require_same(d, Rational((qa + qb) * qb));
    d = a;
    require_same(d, qa);
    d = prod;
    require_same(d, Rational(qa * qb));
    // Powers of two.
    const unsigned k = unsigned(g() % 70);
    Small_rational up = a, down = a;
    up.mul_2exp(k);
    down.div_2exp(k);
    Rational qu = qa, qd = qa;
    mpq_mul_2exp(qu.get_mpq_t(), qu.get_mpq_t(), k);
    mpq_div_2exp(qd.get_mpq_t(), qd.get_mpq_t(), k);
    require_same(up, qu);
    require_same(down, qd);
    (prod.is_small() ? small_results : big_results) += 1;
  }
  // Both paths were exercised.
  CHECK(big_results > 1000);
  CHECK(small_results > 1000);
}

TEST_CASE("Small_rational: copies of a big value share it, and changing one leaves the others", "[cases][small_rational]") {
  const Rational q = Rational(mpz_class("123456789012345678901234567")) / Rational(mpz_class("98765432109876543210987"));
  const Small_rational a(q);
  REQUIRE(!a.is_small());
  Small_rational b = a, c = a, d = a, e = a, f;
  f = a;
  REQUIRE(&b.big() == &a.big());  // one block, no copy
  REQUIRE(&f.big() == &a.big());
  b.mul_2exp(3);
  c.div_2exp(5);
  d += Small_rational(1);
  e = -e;
  f = f * f;
  Rational q8 = q, q32 = q;
  mpq_mul_2exp(q8.get_mpq_t(), q8.get_mpq_t(), 3);
  mpq_div_2exp(q32.get_mpq_t(), q32.get_mpq_t(), 5);
  require_same(a, q);
  require_same(b, q8);
  require_same(c, q32);
  require_same(d, Rational(q + 1));
  require_same(e, Rational(-q));
  require_same(f, Rational(q * q));
  // Self-assignment and assignment between copies of one block keep it alive.
  Small_rational g = a;
  g = g;
  g = Small_rational(a);
  require_same(g, q);
  {
    Small_rational h = a;
    g = std::move(h);
  }
  require_same(g, q);
  require_same(a, q);
  // A big result that fits is stored small, whoever shared the operand.
  Small_rational z = a - g;
  REQUIRE(z.is_small());
  require_same(z, Rational(0));
}

TEST_CASE("Small_rational: construction from integers and fractions is exact and canonical",
          "[cases][small_rational]") {
  const long lmin = std::numeric_limits<long>::min(), lmax = std::numeric_limits<long>::max();
  require_same(Small_rational(0), Rational(0));
  require_same(Small_rational(lmax), Rational(lmax));
  require_same(Small_rational(lmin), Rational(lmin));  // -2^63 does not fit the small form
  require_same(Small_rational(std::numeric_limits<unsigned long>::max()),
               Rational(std::numeric_limits<unsigned long>::max()));
  require_same(Small_rational::fraction(2, 4), nonobtuse::ratio(1, 2));
  require_same(Small_rational::fraction(-1, -2), nonobtuse::ratio(1, 2));
  require_same(Small_rational::fraction(3, -6), nonobtuse::ratio(-1, 2));
  require_same(Small_rational::fraction(lmin, -1), -Rational(lmin));
  require_same(Small_rational::fraction(0, -7), Rational(0));
  require_same(Small_rational(mpz_class(12)), Rational(12));
  require_same(Small_rational(Rational(1) / 3 + Rational(1) / 6), nonobtuse::ratio(1, 2));
  REQUIRE_THROWS(Small_rational(1) / Small_rational(0));
  REQUIRE_THROWS(Small_rational::fraction(1, 0));
  // A big intermediate whose result fits comes back small.
  const Small_rational big = Small_rational(lmax) * Small_rational(lmax);
  REQUIRE_FALSE(big.is_small());
  const Small_rational back = big / Small_rational(lmax);
  REQUIRE(back.is_small());
  REQUIRE(back == Small_rational(lmax));
}

TEST_CASE("Small_point: orientation and angle classes equal the GMP predicates", "[cases][small_rational]") {
  using nonobtuse::Rational_point;
  using nonobtuse::internal::Small_point;
  std::mt19937_64 g(7);
  for (int i = 0; i < 20000; ++i) {
    std::vector<Rational_point> p;
    for (int j = 0; j < 3; ++j) p.push_back({random_rational(g), random_rational(g)});
    if (g() % 4 == 0) p[2] = {p[0].x + (p[1].x - p[0].x) * 3, p[0].y + (p[1].y - p[0].y) * 3};  // collinear
    if (g() % 4 == 0) p[2] = {p[0].x - (p[1].y - p[0].y), p[0].y + (p[1].x - p[0].x)};          // right at p0
    const Small_point a(p[0]), b(p[1]), c(p[2]);
    REQUIRE(nonobtuse::internal::orientation(a, b, c) == nonobtuse::internal::orientation(p[0], p[1], p[2]));
    REQUIRE(nonobtuse::internal::angle_kind(a, b, c) == nonobtuse::internal::angle_kind(p[0], p[1], p[2]));
    REQUIRE(nonobtuse::internal::cross(a, b, c).to_mpq() == nonobtuse::internal::cross(p[0], p[1], p[2]));
    REQUIRE(nonobtuse::internal::dot(a, b, c).to_mpq() == nonobtuse::internal::dot(p[0], p[1], p[2]));
  }
}
