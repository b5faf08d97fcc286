// Numbers in messages, in the user's terms.
//
// A message names a point so the user can find it in the file: "0.1" is what
// the file wrote, "3602879701896397/36028797018963968" or "0.10000000000000001"
// is not, and "inf" for a coordinate written 1e999 is wrong. So:
// Both take GMP's mpq_t, so they serve any GMP-backed rational type.
// - exact_text(r): the exact value, as a decimal when it has one of at most
//   max_exact_digits significant digits ("4", "0.1", "-2.5e-300", "1e999"),
//   else "p/q (about d)" with a 17-digit decimal beside; when p/q itself is
//   too long to read, only the decimal, marked "about".
// - approximate_text(r): 17 significant digits, correctly rounded from the
//   exact value (GMP integers only, so 1e999 and 1e-999 do not overflow a double).
// Both use the plain positional form when the leading digit's exponent lies
// in [-6, 20] and scientific notation otherwise, the way JavaScript prints
// numbers, so "1e999" comes back as the file wrote it.
#ifndef NONOBTUSE_INTERNAL_INPUT_NUMBER_TEXT_H
#define NONOBTUSE_INTERNAL_INPUT_NUMBER_TEXT_H

#include <gmp.h>

#include <cstddef>
#include <string>

namespace nonobtuse {
namespace internal {

/// Exact decimals with more significant digits than this are shown as p/q.
constexpr std::size_t max_exact_digits = 30;
/// p/q longer than this (characters) is left out, only the decimal shown.
constexpr std::size_t max_fraction_chars = 80;

/// RAII holder of one GMP integer (no mpz_class needed, so no gmpxx).
struct Mpz {
  mpz_t v;
  Mpz() { mpz_init(v); }
  ~Mpz() { mpz_clear(v); }
  Mpz(const Mpz&) = delete;
  Mpz& operator=(const Mpz&) = delete;
};

/// "digits" times 10^exponent (digits has no leading zero, is not "0") as text:
/// positional when the leading digit's exponent is in [-6, 20], else "d.ddde[-]k".
inline std::string decimal_text(std::string digits, long exponent) {
  while (digits.size() > 1 && digits.back() == '0') {  // trailing zeros belong to the exponent
    digits.pop_back();
    ++exponent;
  }
  const long lead = exponent + long(digits.size()) - 1;
  if (lead >= -6 && lead <= 20) {
    if (exponent >= 0) return digits + std::string(std::size_t(exponent), '0');
    const long int_digits = long(digits.size()) + exponent;  // may be <= 0
    if (int_digits > 0) return digits.substr(0, std::size_t(int_digits)) + "." + digits.substr(std::size_t(int_digits));
    return "0." + std::string(std::size_t(-int_digits), '0') + digits;
  }
  std::string out = digits.substr(0, 1);
  if (digits.size() > 1) out += "." + digits.substr(1);
  return out + "e" + std::to_string(lead);
}

/// 10^k as a GMP integer, k >= 0.
inline void power_of_ten(mpz_t out, long k) { mpz_ui_pow_ui(out, 10, static_cast<unsigned long>(k)); }

/// The significant digits of |n|/d (d > 0, n != 0) rounded to `digits` places (ties away
/// from zero), and the exponent of the last one: |n|/d ~ result * 10^exponent. Exact.
inline std::string rounded_digits(mpz_srcptr n, mpz_srcptr d, int digits, long& exponent) {
  Mpz a, b, t, num, den;
  mpz_abs(a.v, n);
  mpz_set(b.v, d);
  // lead = floor(log10(a / b)), from the digit counts (off by one or two), then made exact.
  long lead = long(mpz_sizeinbase(a.v, 10)) - long(mpz_sizeinbase(b.v, 10));
  auto compare = [&](long k) {  // sign of a - b * 10^k
    if (k >= 0) {
      power_of_ten(t.v, k);
      mpz_mul(t.v, t.v, b.v);
      return mpz_cmp(a.v, t.v);
    }
    power_of_ten(t.v, -k);
    mpz_mul(t.v, t.v, a.v);
    return mpz_cmp(t.v, b.v);
  };
  while (compare(lead) < 0) --lead;
  while (compare(lead + 1) >= 0) ++lead;
  exponent = lead - (digits - 1);
  // t = round(a / (b * 10^exponent)) = floor((2a + b') / 2b') with the power moved to one side.
  mpz_set(num.v, a.v);
  mpz_set(den.v, b.v);
  power_of_ten(t.v, exponent < 0 ? -exponent : exponent);
  mpz_mul(exponent < 0 ? num.v : den.v, exponent < 0 ? num.v : den.v, t.v);
  mpz_mul_2exp(num.v, num.v, 1);
  mpz_add(num.v, num.v, den.v);
  mpz_mul_2exp(den.v, den.v, 1);
  mpz_fdiv_q(t.v, num.v, den.v);
  std::string s(mpz_sizeinbase(t.v, 10) + 2, '\0');
  mpz_get_str(&s[0], 10, t.v);
  s.resize(std::char_traits<char>::length(s.c_str()));
  if (long(s.size()) > digits) {  // 9.99..95 rounded up to 10.00..0: one digit more, all zeros but the first
    s.pop_back();
    ++exponent;
  }
  return s;
}

inline std::string sign_text(mpq_srcptr q) { return mpq_sgn(q) < 0 ? "-" : ""; }

/// 17 significant digits of q (canonical), correctly rounded, e.g. "0.1", "0.33333333333333333", "1e999".
inline std::string approximate_text(mpq_srcptr q) {
  if (mpq_sgn(q) == 0) return "0";
  long e = 0;
  const std::string d = rounded_digits(mpq_numref(q), mpq_denref(q), 17, e);
  return sign_text(q) + decimal_text(d, e);
}

/// exact_text's decimal for the common case in 128-bit integers: q = n / (2^a 5^b)
/// with n and the denominator in 64 bits and |q| * 10^max(a, b) below 2^128.
/// Empty when q is not such a value or its decimal is too long: exact_text's GMP path decides then.
inline std::string small_exact_text(mpq_srcptr q) {
  if (!mpz_fits_slong_p(mpq_numref(q)) || !mpz_fits_ulong_p(mpq_denref(q))) return {};
  const long n = mpz_get_si(mpq_numref(q));
  unsigned long rest = mpz_get_ui(mpq_denref(q));
  unsigned a = 0, b = 0;
  while (rest % 2 == 0) rest /= 2, ++a;
  while (rest % 5 == 0) rest /= 5, ++b;
  if (rest != 1) return {};
  // m = |n| * 10^k / den = |n| * 2^(k - a) * 5^(k - b), k = max(a, b): one of the two factors is 1.
  using U128 = unsigned __int128;
  const U128 limit = ~U128(0);
  U128 m = n < 0 ? U128(-(n + 1)) + 1 : U128(n);
  const unsigned k = a > b ? a : b;
  for (unsigned j = a; j < k; ++j) {
    if (m > limit / 2) return {};
    m *= 2;
  }
  for (unsigned j = b; j < k; ++j) {
    if (m > limit / 5) return {};
    m *= 5;
  }
  char buffer[40];
  char* end = buffer + sizeof buffer;
  char* p = end;
  do {
    *--p = char('0' + unsigned(m % 10));
    m /= 10;
  } while (m != 0);
  long exponent = -long(k);
  while (end - p > 1 && end[-1] == '0') --end, ++exponent;
  if (std::size_t(end - p) > max_exact_digits) return {};
  return (n < 0 ? "-" : "") + decimal_text(std::string(p, end), exponent);
}

/// exact_text for any q, in GMP.
inline std::string general_exact_text(mpq_srcptr q) {
  if (mpq_sgn(q) == 0) return "0";
  // A terminating decimal iff the denominator is 2^a 5^b: then r = m / 10^k with k = max(a, b).
  Mpz rest, five, m, scale;
  mpz_set(rest.v, mpq_denref(q));
  const unsigned long a = mpz_scan1(rest.v, 0);
  mpz_fdiv_q_2exp(rest.v, rest.v, a);
  mpz_set_ui(five.v, 5);
  const unsigned long b = mpz_remove(rest.v, rest.v, five.v);
  if (mpz_cmp_ui(rest.v, 1) == 0) {
    const unsigned long k = a > b ? a : b;
    // m = |num| * 10^k / den, an integer; at most the length of the input's own digits.
    mpz_ui_pow_ui(scale.v, 10, k);
    mpz_abs(m.v, mpq_numref(q));
    mpz_mul(m.v, m.v, scale.v);
    mpz_divexact(m.v, m.v, mpq_denref(q));
    std::string digits(mpz_sizeinbase(m.v, 10) + 2, '\0');
    mpz_get_str(&digits[0], 10, m.v);
    digits.resize(std::char_traits<char>::length(digits.c_str()));
    long exponent = -long(k);
    while (digits.size() > 1 && digits.back() == '0') {
      digits.pop_back();
      ++exponent;
    }
    if (digits.size() <= max_exact_digits) return sign_text(q) + decimal_text(digits, exponent);
  }
  const std::size_t chars = mpz_sizeinbase(mpq_numref(q), 10) + mpz_sizeinbase(mpq_denref(q), 10) + 3;
  if (chars > max_fraction_chars + 2) return "about " + approximate_text(q);
  std::string fraction(chars, '\0');
  mpq_get_str(&fraction[0], 10, q);
  fraction.resize(std::char_traits<char>::length(fraction.c_str()));
  if (fraction.size() <= max_fraction_chars) return fraction + " (about " + approximate_text(q) + ")";
  return "about " + approximate_text(q);
}

/// The exact value of q (canonical), as a short decimal when it has one, else p/q with the decimal beside.
inline std::string exact_text(mpq_srcptr q) {
  if (mpq_sgn(q) == 0) return "0";
  std::string small = small_exact_text(q);
  return small.empty() ? general_exact_text(q) : small;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
