// Exact number tokens: every coordinate read from text goes through here.
//
// A decimal token such as "0.1" names a rational number exactly (1/10), and
// the mesher's guarantees are stated for the input as written, so the value is
// built from the integer mantissa and the power of ten in GMP, never through
// strtod (which would give the nearest double, 3602879701896397/2^55).
// Accepted forms, a superset of what Triangle's strtod reads minus hex, NaN
// and infinity:
//   [+-] digits [. [digits]] [(e|E) [+-] digits]      e.g. "-3", "5.", "1E10"
//   [+-] . digits [(e|E) [+-] digits]                 e.g. ".5", "+2.5e-3"
//   [+-] digits / digits                              e.g. "1/3" (exact OFF, write_poly)
// No white space, no hex, no digit separators, nothing after the number.
#ifndef NONOBTUSE_IO_EXACT_NUMBER_H
#define NONOBTUSE_IO_EXACT_NUMBER_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/input/rational.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace nonobtuse {

/// Largest |exponent| accepted after 'e'. 10^100000 has 332,000 bits and
/// takes milliseconds; without a bound "1e999999999" would stall the reader
/// for minutes and exhaust memory, and no real coordinate needs more.
constexpr long max_decimal_exponent = 100000;

namespace internal {

inline bool is_ascii_digit(char c) { return c >= '0' && c <= '9'; }

/// 10^k for k >= 0, by repeated squaring in exact arithmetic.
inline Rational power_of_ten(long k) {
  Rational result(1), base(10);
  while (k > 0) {
    if (k & 1) result *= base;
    k >>= 1;
    if (k > 0) base *= base;
  }
  return result;
}

/// An integer from a string of decimal digits. Leading zeros are stripped
/// because some string constructors read a leading '0' as an octal prefix.
inline Rational integer_from_digits(const std::string& digits) {
  std::size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return Rational(0);
  return Rational(digits.substr(first));
}

inline std::string unexpected_character(std::string_view s, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  std::string shown = (c >= 0x21 && c < 0x7f) ? std::string(1, s[i])
                      : c == ' '              ? std::string("space")
                                              : "byte " + std::to_string(unsigned(c));
  return "unexpected character '" + shown + "' at position " + std::to_string(i + 1);
}

/// The common case in 64-bit integers: a decimal "[+-]digits[.digits]" (no
/// exponent, no '/') whose mantissa fits 64 bits and whose value, reduced,
/// has a numerator and a denominator 2^a 5^b below 2^64. Sets `value` to the
/// same canonical rational the GMP path gives and returns true; returns false
/// (value untouched) for anything else, which the GMP path then reads or refuses.
inline bool parse_small_decimal(std::string_view s, Rational& value) {
  const std::size_t n = s.size();
  std::size_t i = 0;
  bool negative = false;
  if (i < n && (s[i] == '+' || s[i] == '-')) negative = (s[i++] == '-');
  std::uint64_t mantissa = 0;
  std::size_t digits = 0, frac_digits = 0;
  bool seen_point = false;
  for (; i < n; ++i) {
    const char c = s[i];
    if (c == '.' && !seen_point) {
      seen_point = true;
      continue;
    }
    if (!is_ascii_digit(c)) return false;
    const unsigned d = unsigned(c - '0');
    if (mantissa > (UINT64_MAX - d) / 10) return false;
    mantissa = mantissa * 10 + d;
    ++digits;
    if (seen_point) ++frac_digits;
  }
  if (digits == 0) return false;
  // mantissa / 10^frac_digits, reduced: only the factors 2 and 5 can be common.
  std::size_t twos = frac_digits, fives = frac_digits;
  if (mantissa == 0) twos = fives = 0;
  while (twos > 0 && mantissa % 2 == 0) mantissa /= 2, --twos;
  while (fives > 0 && mantissa % 5 == 0) mantissa /= 5, --fives;
  unsigned __int128 den = 1;
  for (std::size_t k = 0; k < twos; ++k) {
    den *= 2;
    if (den > UINT64_MAX) return false;
  }
  for (std::size_t k = 0; k < fives; ++k) {
    den *= 5;
    if (den > UINT64_MAX) return false;
  }
  static_assert(sizeof(unsigned long) == 8, "mpq_set_ui needs a 64-bit unsigned long");
  mpq_set_ui(value.get_mpq_t(), static_cast<unsigned long>(mantissa), static_cast<unsigned long>(den));
  if (negative) mpq_neg(value.get_mpq_t(), value.get_mpq_t());
  return true;
}

/// Every accepted form, in GMP: returns an empty string on success, else why not.
inline std::string parse_exact_number_general(std::string_view s, Rational& value) {
  const std::size_t n = s.size();
  if (n == 0) return "empty token";
  std::size_t i = 0;
  bool negative = false;
  if (s[i] == '+' || s[i] == '-') negative = (s[i++] == '-');

  std::string digits;  // integer and fraction digits: the mantissa
  std::size_t int_digits = 0, frac_digits = 0;
  while (i < n && is_ascii_digit(s[i])) {
    digits += s[i++];
    ++int_digits;
  }

  if (i < n && s[i] == '/') {
    if (int_digits == 0) return "no digits before '/'";
    const std::size_t den_begin = ++i;
    while (i < n && is_ascii_digit(s[i])) ++i;
    if (i == den_begin) return "no digits after '/'";
    if (i != n) return unexpected_character(s, i);
    const Rational den = integer_from_digits(std::string(s.substr(den_begin)));
    if (den == 0) return "zero denominator";
    // Division canonicalizes; a string "p/q" constructor may not.
    value = integer_from_digits(digits) / den;
    if (negative) value = -value;
    return {};
  }

  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && is_ascii_digit(s[i])) {
      digits += s[i++];
      ++frac_digits;
    }
  }
  if (int_digits + frac_digits == 0) {
    std::string word(s.substr(i, 3));
    for (char& c : word) c = static_cast<char>(c | 0x20);  // ASCII lower case
    if (word == "nan" || word == "inf") return "NaN and infinity are not coordinates";
    return i < n ? unexpected_character(s, i) : std::string("no digits");
  }

  long exponent = 0;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exponent_negative = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) exponent_negative = (s[i++] == '-');
    const std::size_t exp_begin = i;
    bool too_large = false;
    for (; i < n && is_ascii_digit(s[i]); ++i) {
      // Stop accumulating once past the bound, so a long digit run cannot overflow.
      if (!too_large) exponent = exponent * 10 + (s[i] - '0');
      if (exponent > max_decimal_exponent) too_large = true;
    }
    if (i == exp_begin) return "exponent has no digits";
    if (i != n) return unexpected_character(s, i);
    if (too_large)
      return "exponent beyond +-" + std::to_string(max_decimal_exponent) + " (refused to avoid a huge computation)";
    if (exponent_negative) exponent = -exponent;
  }
  if (i != n) return unexpected_character(s, i);

  // value = mantissa * 10^(exponent - frac_digits), built from integers only.
  const long e10 = exponent - static_cast<long>(frac_digits);
  value = integer_from_digits(digits);
  if (value != 0) {
    if (e10 > 0) value *= power_of_ten(e10);
    else if (e10 < 0) value /= power_of_ten(-e10);
  }
  if (negative) value = -value;
  return {};
}

/// Parses `s` into `value`. Returns an empty string on success, else why not
/// (the reason ends up in the Parse_error message).
inline std::string parse_exact_number_impl(std::string_view s, Rational& value) {
  if (parse_small_decimal(s, value)) return {};
  return parse_exact_number_general(s, value);
}

/// The token as shown in messages: long tokens are cut, since the point is
/// to let the user find it, not to echo a megabyte.
inline std::string quote_token(std::string_view token) {
  constexpr std::size_t max_shown = 40;
  if (token.size() <= max_shown) return "\"" + std::string(token) + "\"";
  return "\"" + std::string(token.substr(0, max_shown)) + "...\" (" + std::to_string(token.size()) + " characters)";
}

}  // namespace internal

/// Parses `token` exactly; returns false (and leaves `value` unspecified) if it is not a number.
inline bool try_parse_exact_number(std::string_view token, Rational& value) {
  return internal::parse_exact_number_impl(token, value).empty();
}

/// Parses `token` exactly or throws Parse_error
/// "`where`: invalid number "tok" for `what`: reason".
/// `where` is the location as "file:line"; `what` (optional) names the field,
/// e.g. "x of vertex 5".
inline Rational parse_exact_number(std::string_view token, const std::string& where,
                                   const std::string& what = std::string()) {
  Rational value;
  const std::string reason = internal::parse_exact_number_impl(token, value);
  if (!reason.empty())
    throw Parse_error(where + ": invalid number " + internal::quote_token(token) +
                      (what.empty() ? std::string() : " for " + what) + ": " + reason);
  return value;
}

}  // namespace nonobtuse

#endif
