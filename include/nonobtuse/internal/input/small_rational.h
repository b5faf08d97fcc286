// An exact rational that lives in two machine words while it fits, and in
// GMP when it does not: the number type of the leaf cases (case_number.h).
//
// Why: the case constructions work in the paper's [0,2]^2 frame on points
// whose coordinates are small dyadics or quotients of a few of them, so
// nearly every value fits a 64-bit numerator over a 64-bit denominator. With
// mpq_class every temporary is two heap blocks and a gcd; here it is 16
// bytes on the stack. Nothing is ever rounded:
//  * a small value is num / den with den > 0, gcd(|num|, den) = 1 and both
//    of magnitude at most 2^63 - 1 (INT64_MIN is excluded so that negation
//    cannot overflow);
//  * every operation on two small values is done in __int128, where its
//    intermediate products (below 2^126) and sums (below 2^127) cannot
//    overflow, and the canonical result is kept small when it fits;
//  * otherwise the value is a canonical mpq_class on the heap ("big"),
//    shared by the copies of the value (a reference count; a big value is
//    never changed while shared, an operation makes a new one). A chord
//    endpoint of a boundary leaf is usually big (its denominator is an input
//    edge's direction, up to 2^62, times the cell's power of two) and is
//    copied into every triangle, boundary segment and table of the leaf:
//    with a deep copy each was a heap block, two GMP limb blocks and a copy.
//    Operations on big values read the small operand through a read-only
//    GMP view of its two words (mpz_roinit_n) and write the result straight
//    into its new shared block: no temporary mpq_class.
// A value that fits is always stored small (results are demoted), so the
// representation is canonical: two values are equal iff their
// representations are. The result of every operation is the exact rational
// mpq_class would compute; test_cases checks it against GMP on random
// operands, the overflow paths included.
#ifndef NONOBTUSE_INTERNAL_INPUT_SMALL_RATIONAL_H
#define NONOBTUSE_INTERNAL_INPUT_SMALL_RATIONAL_H

#include <nonobtuse/internal/input/rational.h>

#include <gmpxx.h>

#include <atomic>
#include <cstdint>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace nonobtuse {
namespace internal {

static_assert(sizeof(long) == 8, "Small_rational passes int64 values to GMP's long functions");
static_assert(sizeof(mp_limb_t) == 8, "Small_rational views a 63-bit magnitude as one GMP limb");

namespace small_rational_detail {

using I128 = __int128;
using U128 = unsigned __int128;

constexpr std::int64_t limit = std::numeric_limits<std::int64_t>::max();  // |num|, den <= limit

inline std::uint64_t gcd64(std::uint64_t u, std::uint64_t v) {  // binary gcd; gcd(0, v) = v
  if (u == 0) return v;
  if (v == 0) return u;
  const int shift = __builtin_ctzll(u | v);
  u >>= __builtin_ctzll(u);
  do {
    v >>= __builtin_ctzll(v);
    if (u > v) std::swap(u, v);
    v -= u;
  } while (v != 0);
  return u << shift;
}

inline U128 gcd128(U128 u, U128 v) {
  auto ctz = [](U128 x) {
    const std::uint64_t lo = std::uint64_t(x);
    return lo != 0 ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(std::uint64_t(x >> 64));
  };
  if (u == 0) return v;
  if (v == 0) return u;
  // One Euclid step brings a 128-bit operand below a 64-bit one: gcd(u, v) = gcd(u mod v, v).
  if ((v >> 64) == 0 && (u >> 64) != 0) u %= v;
  else if ((u >> 64) == 0 && (v >> 64) != 0) v %= u;
  if ((u >> 64) == 0 && (v >> 64) == 0) return gcd64(std::uint64_t(u), std::uint64_t(v));
  const int shift = ctz(u | v);
  u >>= ctz(u);
  do {
    v >>= ctz(v);
    if (u > v) std::swap(u, v);
    v -= u;
  } while (v != 0);
  return u << shift;
}

inline U128 magnitude(I128 v) { return v < 0 ? U128(0) - U128(v) : U128(v); }

inline bool is_power_of_two(std::uint64_t g) { return (g & (g - 1)) == 0; }

/// gcd(|t|, g) for 0 < g < 2^64; without a division when g is a power of two
/// (the frame's dyadic denominators): then it is the lowest set bit of t, at
/// most g (two's complement: t and |t| have the same low zero bits).
inline std::uint64_t gcd_with(I128 t, std::uint64_t g) {
  if (is_power_of_two(g)) {
    const std::uint64_t lo = std::uint64_t(U128(t));
    if (lo == 0) return g;  // 2^64 divides t (or t = 0)
    const std::uint64_t low_bit = lo & (0 - lo);
    return low_bit < g ? low_bit : g;
  }
  return std::uint64_t(gcd128(magnitude(t) % g, g));
}

/// t / g for a divisor g of t: a shift when g is a power of two (exact: the
/// low bits are zero; the arithmetic shift keeps the sign), nothing when 1.
inline I128 exact_quotient(I128 t, std::uint64_t g) {
  if (g == 1) return t;
  if (is_power_of_two(g)) return t >> __builtin_ctzll(g);
  return t / I128(g);
}

/// z = v exactly (any 128-bit value): its magnitude written as two limbs
/// (mp_limb_t is 64 bits, asserted above), the sign in the size.
inline void set_mpz(mpz_ptr z, I128 v) {
  const U128 m = magnitude(v);
  const mp_size_t n = (m >> 64) != 0 ? 2 : (m != 0 ? 1 : 0);
  mp_limb_t* w = mpz_limbs_write(z, 2);
  w[0] = mp_limb_t(m), w[1] = mp_limb_t(m >> 64);
  mpz_limbs_finish(z, v < 0 ? -n : n);
}

/// A big value's heap block, shared by the copies of one Small_rational.
/// The count is atomic because copies may be made on several threads (the
/// mesher's leaf loop); the value itself is immutable once shared.
struct Shared_big {
  Rational q;
  std::atomic<std::uint32_t> refs{1};
};

/// One more copy of b. (GCC 12 warns of a write to "a region of size 0"
/// where it inlines this on a path it cannot tell is never taken: a small
/// value, whose union holds the numerator, not a block.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#endif
inline void share(Shared_big* b) { b->refs.fetch_add(1, std::memory_order_relaxed); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace small_rational_detail

class Small_rational {
  using I128 = small_rational_detail::I128;
  using Big = small_rational_detail::Shared_big;

 public:
  Small_rational() noexcept : num_(0), den_(1) {}
  template <class I, std::enable_if_t<std::is_integral<I>::value && !std::is_same<I, bool>::value && sizeof(I) <= 8,
                                      int> = 0>
  Small_rational(I v) {  // NOLINT: implicit, as mpq_class is from integers
    if constexpr (std::is_signed<I>::value && sizeof(I) <= 8) {
      if (std::int64_t(v) != std::numeric_limits<std::int64_t>::min()) {
        num_ = std::int64_t(v), den_ = 1;
        return;
      }
    } else {
      if (static_cast<unsigned long long>(v) <= static_cast<unsigned long long>(small_rational_detail::limit)) {
        num_ = std::int64_t(v), den_ = 1;
        return;
      }
    }
    init_from_int128(I128(v), 1);
  }
  Small_rational(const Rational& q) { init_from_mpq(q.get_mpq_t()); }  // NOLINT: implicit, exact
  template <class T, class U>
  Small_rational(const __gmp_expr<T, U>& e) {  // NOLINT: an mpq/mpz expression, evaluated exactly
    const Rational q(e);
    init_from_mpq(q.get_mpq_t());
  }
  Small_rational(const Small_rational& o) : num_(o.num_), den_(o.den_) {
    if (o.den_ == 0) small_rational_detail::share(big_);
  }
  Small_rational(Small_rational&& o) noexcept : num_(o.num_), den_(o.den_) { o.den_ = 1, o.num_ = 0; }
  Small_rational& operator=(const Small_rational& o) {
    if (this != &o) {
      if (o.den_ == 0) small_rational_detail::share(o.big_);  // before release: o may share ours
      release();
      num_ = o.num_, den_ = o.den_;
    }
    return *this;
  }
  Small_rational& operator=(Small_rational&& o) noexcept {
    if (this != &o) {
      release();
      num_ = o.num_, den_ = o.den_;
      o.den_ = 1, o.num_ = 0;
    }
    return *this;
  }
  ~Small_rational() { release(); }

  /// num / den, both int64, den != 0, canonicalised (as nonobtuse::ratio does).
  static Small_rational fraction(std::int64_t n, std::int64_t d) {
    if (d == 0) throw std::domain_error("Small_rational: zero denominator");
    Small_rational r;
    r.init_from_int128(I128(n), I128(d));
    return r;
  }

  /// n / d for 128-bit n and d != 0, canonicalised (small when it fits).
  static Small_rational fraction128(__int128 n, __int128 d) {
    if (d == 0) throw std::domain_error("Small_rational: zero denominator");
    Small_rational r;
    r.init_from_int128(n, d);
    return r;
  }

  /// n / d already in lowest terms: 0 < d, gcd(|n|, d) = 1 (d = 1 when n = 0)
  /// and both of magnitude at most 2^63 - 1. For a caller that has
  /// cancelled the common factors itself (Leaf_mapper::chord), which costs
  /// less than the gcd of fraction().
  static Small_rational from_lowest_terms(std::int64_t n, std::int64_t d) {
    Small_rational r;
    r.num_ = n, r.den_ = d;
    return r;
  }

  bool is_small() const { return den_ != 0; }
  /// The numerator and denominator of a small value.
  std::int64_t small_num() const { return num_; }
  std::int64_t small_den() const { return den_; }
  /// The value as mpq_class (exact; canonical).
  Rational to_mpq() const {
    if (den_ == 0) return big_->q;
    Rational q;
    mpq_set_si(q.get_mpq_t(), num_, static_cast<unsigned long>(den_));  // already canonical
    return q;
  }
  mpz_class get_num() const { return den_ == 0 ? mpz_class(big_->q.get_num()) : mpz_class(static_cast<long>(num_)); }
  mpz_class get_den() const { return den_ == 0 ? mpz_class(big_->q.get_den()) : mpz_class(static_cast<long>(den_)); }
  int sign() const {
    if (den_ == 0) return mpq_sgn(big_->q.get_mpq_t());
    return (num_ > 0) - (num_ < 0);
  }
  /// The big value (only when !is_small()).
  const Rational& big() const { return big_->q; }

  /// this * 2^k (k >= 0), exact: the trailing zeros of the denominator go first.
  Small_rational& mul_2exp(unsigned k) {
    if (den_ == 0) {
      const Big* old = big_;
      Big* r = new Big;
      mpq_mul_2exp(r->q.get_mpq_t(), old->q.get_mpq_t(), k);
      return *this = adopt(r);
    }
    if (num_ == 0) return *this;
    const unsigned t = unsigned(__builtin_ctzll(std::uint64_t(den_)));
    const unsigned s = k < t ? k : t;
    den_ >>= s;
    k -= s;
    if (k == 0) return *this;
    if (k < 63) {
      const I128 n = I128(num_) * (I128(1) << k);
      if (n <= small_rational_detail::limit && n >= -small_rational_detail::limit) return num_ = std::int64_t(n), *this;
    }
    Big* r = new Big;
    mpq_mul_2exp(r->q.get_mpq_t(), Mpq_view(*this).get(), k);
    return *this = adopt(r);
  }
  /// this / 2^k (k >= 0), exact: the trailing zeros of the numerator go first.
  Small_rational& div_2exp(unsigned k) {
    if (den_ == 0) {
      const Big* old = big_;
      Big* r = new Big;
      mpq_div_2exp(r->q.get_mpq_t(), old->q.get_mpq_t(), k);
      return *this = adopt(r);
    }
    if (num_ == 0) return *this;
    const unsigned t = unsigned(__builtin_ctzll(std::uint64_t(num_)));
    const unsigned s = k < t ? k : t;
    num_ >>= s;  // exact: the low s bits are zero (arithmetic shift keeps the sign)
    k -= s;
    if (k == 0) return *this;
    if (k < 63) {
      const I128 d = I128(den_) * (I128(1) << k);
      if (d <= small_rational_detail::limit) return den_ = std::int64_t(d), *this;
    }
    Big* r = new Big;
    mpq_div_2exp(r->q.get_mpq_t(), Mpq_view(*this).get(), k);
    return *this = adopt(r);
  }

  friend Small_rational operator+(const Small_rational& a, const Small_rational& b) { return add(a, b, false); }
  friend Small_rational operator-(const Small_rational& a, const Small_rational& b) { return add(a, b, true); }
  friend Small_rational operator*(const Small_rational& a, const Small_rational& b) {
    if (a.den_ != 0 && b.den_ != 0) {
      Small_rational r;
      if (a.num_ == 0 || b.num_ == 0) return r;
      const std::uint64_t g1 = small_rational_detail::gcd64(magnitude64(a.num_), std::uint64_t(b.den_));
      const std::uint64_t g2 = small_rational_detail::gcd64(magnitude64(b.num_), std::uint64_t(a.den_));
      const I128 n = I128(a.num_ / std::int64_t(g1)) * I128(b.num_ / std::int64_t(g2));
      const I128 d = I128(a.den_ / std::int64_t(g2)) * I128(b.den_ / std::int64_t(g1));
      r.set_canonical(n, d);  // coprime by construction (Knuth 4.5.1)
      return r;
    }
    return big_operation(mpq_mul, a, b);
  }
  friend Small_rational operator/(const Small_rational& a, const Small_rational& b) {
    if (b.sign() == 0) throw std::domain_error("Small_rational: division by zero");
    if (a.den_ != 0 && b.den_ != 0) {
      Small_rational r;
      if (a.num_ == 0) return r;
      // a / b = (a.num / a.den) * (b.den / b.num), the sign moved to the numerator.
      const std::uint64_t bn = magnitude64(b.num_);
      const std::uint64_t g1 = small_rational_detail::gcd64(magnitude64(a.num_), bn);
      const std::uint64_t g2 = small_rational_detail::gcd64(std::uint64_t(b.den_), std::uint64_t(a.den_));
      I128 n = I128(a.num_ / std::int64_t(g1)) * I128(b.den_ / std::int64_t(g2));
      const I128 d = I128(a.den_ / std::int64_t(g2)) * I128(bn / g1);
      if (b.num_ < 0) n = -n;
      r.set_canonical(n, d);
      return r;
    }
    return big_operation(mpq_div, a, b);
  }
  friend Small_rational operator-(const Small_rational& a) {
    if (a.den_ != 0) {
      Small_rational r;
      r.num_ = -a.num_, r.den_ = a.den_;
      return r;
    }
    Big* r = new Big;
    mpq_neg(r->q.get_mpq_t(), a.big_->q.get_mpq_t());
    return adopt(r);
  }
  friend Small_rational operator+(const Small_rational& a) { return a; }
  Small_rational& operator+=(const Small_rational& b) { return *this = *this + b; }
  Small_rational& operator-=(const Small_rational& b) { return *this = *this - b; }
  Small_rational& operator*=(const Small_rational& b) { return *this = *this * b; }
  Small_rational& operator/=(const Small_rational& b) { return *this = *this / b; }

  /// -1, 0, +1: the sign of a - b, exact.
  friend int compare(const Small_rational& a, const Small_rational& b) {
    if (a.den_ != 0 && b.den_ != 0) {
      if (a.den_ == b.den_) return (a.num_ > b.num_) - (a.num_ < b.num_);
      const I128 l = I128(a.num_) * b.den_, r = I128(b.num_) * a.den_;  // below 2^126: no overflow
      return (l > r) - (l < r);
    }
    const int c = mpq_cmp(Mpq_view(a).get(), Mpq_view(b).get());
    return (c > 0) - (c < 0);
  }
  friend bool operator==(const Small_rational& a, const Small_rational& b) {
    if (a.den_ != 0 || b.den_ != 0) return a.den_ == b.den_ && a.num_ == b.num_;  // canonical: small != big
    return a.big_ == b.big_ || mpq_equal(a.big_->q.get_mpq_t(), b.big_->q.get_mpq_t()) != 0;
  }
  friend bool operator!=(const Small_rational& a, const Small_rational& b) { return !(a == b); }
  friend bool operator<(const Small_rational& a, const Small_rational& b) { return compare(a, b) < 0; }
  friend bool operator>(const Small_rational& a, const Small_rational& b) { return compare(a, b) > 0; }
  friend bool operator<=(const Small_rational& a, const Small_rational& b) { return compare(a, b) <= 0; }
  friend bool operator>=(const Small_rational& a, const Small_rational& b) { return compare(a, b) >= 0; }

  /// As GMP prints: "p/q", or "p" for an integer.
  friend std::ostream& operator<<(std::ostream& os, const Small_rational& r) {
    if (r.den_ == 0) return os << r.big_->q;
    os << r.num_;
    if (r.den_ != 1) os << '/' << r.den_;
    return os;
  }

 private:
  static std::uint64_t magnitude64(std::int64_t v) { return v < 0 ? std::uint64_t(0) - std::uint64_t(v) : std::uint64_t(v); }
  static bool fits(I128 v) { return v <= small_rational_detail::limit && v >= -small_rational_detail::limit; }

  /// The value as a read-only mpq, without allocation: a big value's own, or
  /// a small one's two words seen as one-limb integers (exact: both are
  /// below 2^63, and a small value is canonical, as GMP requires).
  class Mpq_view {
   public:
    explicit Mpq_view(const Small_rational& r) {
      if (r.den_ == 0) {
        p_ = r.big_->q.get_mpq_t();
        return;
      }
      n_ = magnitude64(r.num_), d_ = std::uint64_t(r.den_);
      mpz_roinit_n(&q_._mp_num, &n_, r.num_ < 0 ? -1 : (r.num_ > 0 ? 1 : 0));
      mpz_roinit_n(&q_._mp_den, &d_, 1);
      p_ = &q_;
    }
    Mpq_view(const Mpq_view&) = delete;
    Mpq_view& operator=(const Mpq_view&) = delete;
    mpq_srcptr get() const { return p_; }

   private:
    mp_limb_t n_ = 0, d_ = 1;
    __mpq_struct q_;
    mpq_srcptr p_;
  };

  /// f(result, a, b) in GMP, at least one operand big; the result demoted if it fits.
  static Small_rational big_operation(void (*f)(mpq_ptr, mpq_srcptr, mpq_srcptr), const Small_rational& a,
                                      const Small_rational& b) {
    Big* r = new Big;
    f(r->q.get_mpq_t(), Mpq_view(a).get(), Mpq_view(b).get());
    return adopt(r);
  }
  /// The value of a new, unshared block (canonical): small if it fits.
  static Small_rational adopt(Big* b) {
    Small_rational r;
    r.big_ = b, r.den_ = 0;
    r.demote();
    return r;
  }

  static Small_rational add(const Small_rational& a, const Small_rational& b, bool subtract) {
    if (a.den_ != 0 && b.den_ != 0) {
      Small_rational r;
      const I128 bn = subtract ? -I128(b.num_) : I128(b.num_);
      using small_rational_detail::exact_quotient;
      using small_rational_detail::gcd_with;
      if (a.den_ == b.den_) {
        const I128 n = I128(a.num_) + bn;
        if (a.den_ == 1) {
          r.set_canonical(n, 1);
          return r;
        }
        const std::uint64_t g = gcd_with(n, std::uint64_t(a.den_));
        r.set_canonical(exact_quotient(n, g), exact_quotient(I128(a.den_), g));
        return r;
      }
      // An integer and a fraction: (n1 d + n2) / d is in lowest terms, as a
      // common factor of it and d would divide n2, and gcd(n2, d) = 1.
      if (a.den_ == 1) {
        r.set_canonical(I128(a.num_) * b.den_ + bn, b.den_);
        return r;
      }
      if (b.den_ == 1) {
        r.set_canonical(I128(a.num_) + bn * a.den_, a.den_);
        return r;
      }
      // Knuth 4.5.1: g = gcd(a.den, b.den); t = a.num (b.den/g) + b.num (a.den/g);
      // the result is (t/g2) / ((a.den/g) (b.den/g2)) with g2 = gcd(t, g).
      const std::uint64_t g = small_rational_detail::gcd64(std::uint64_t(a.den_), std::uint64_t(b.den_));
      const std::int64_t ad = a.den_ / std::int64_t(g), bd = b.den_ / std::int64_t(g);
      const I128 t = I128(a.num_) * bd + bn * ad;  // each product below 2^126
      const std::uint64_t g2 = g == 1 ? 1 : gcd_with(t, g);
      r.set_canonical(exact_quotient(t, g2), I128(ad) * I128(b.den_ / std::int64_t(g2)));
      return r;
    }
    return big_operation(subtract ? mpq_sub : mpq_add, a, b);
  }

  /// n / d with d > 0 and gcd(|n|, d) = 1.
  void set_canonical(I128 n, I128 d) {
    if (n == 0) d = 1;
    if (fits(n) && d <= small_rational_detail::limit) {
      num_ = std::int64_t(n), den_ = std::int64_t(d);
      return;
    }
    Big* b = new Big;
    small_rational_detail::set_mpz(mpq_numref(b->q.get_mpq_t()), n);
    small_rational_detail::set_mpz(mpq_denref(b->q.get_mpq_t()), d);
    big_ = b;
    den_ = 0;
  }
  /// n / d, any d != 0, canonicalised.
  void init_from_int128(I128 n, I128 d) {
    if (d < 0) n = -n, d = -d;
    const small_rational_detail::U128 g = small_rational_detail::gcd128(small_rational_detail::magnitude(n), small_rational_detail::U128(d));
    if (g > 1) n /= I128(g), d /= I128(g);
    if (n == 0) d = 1;
    set_canonical(n, d);
  }
  void init_from_mpq(mpq_srcptr q) {
    if (mpz_fits_slong_p(mpq_numref(q)) && mpz_fits_slong_p(mpq_denref(q))) {
      const long n = mpz_get_si(mpq_numref(q));
      if (n != std::numeric_limits<long>::min()) {
        num_ = n, den_ = mpz_get_si(mpq_denref(q));
        return;
      }
    }
    big_ = new Big;
    mpq_set(big_->q.get_mpq_t(), q);
    den_ = 0;
  }
  /// A new (unshared) big value that fits becomes small (keeps the representation canonical).
  void demote() {
    const mpq_srcptr q = big_->q.get_mpq_t();
    if (!mpz_fits_slong_p(mpq_numref(q)) || !mpz_fits_slong_p(mpq_denref(q))) return;
    const long n = mpz_get_si(mpq_numref(q));
    if (n == std::numeric_limits<long>::min()) return;
    const long d = mpz_get_si(mpq_denref(q));
    delete big_;
    num_ = n, den_ = d;
  }
  void release() {
    if (den_ == 0) {
      if (big_->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) delete big_;
      den_ = 1, num_ = 0;
    }
  }

  union {
    std::int64_t num_;
    Big* big_;
  };
  std::int64_t den_;  ///< 0: the value is big_->q, shared
};

inline int sign(const Small_rational& r) { return r.sign(); }

/// Exact conversions to and from GMP.
inline Rational to_rational(const Small_rational& r) { return r.to_mpq(); }

inline std::string to_string(const Small_rational& r) {
  std::ostringstream os;
  os << r;
  return os.str();
}

}  // namespace internal
}  // namespace nonobtuse

#endif
