// A signed integer of up to 640 bits on the stack: the arithmetic of the
// mesh-wide exact predicates on vertices in their stored form
// (mesh_vertex_predicates.h).
//
// Why: a mesh vertex that is not a grid point is stored as n / d per
// coordinate with |n| < 2^126 and d < 2^64 (mesh_vertices.h). A coordinate
// difference of two of them is (n1 d2 - n2 d1) / (d1 d2): below 2^191 over
// below 2^128; a sign of a cross or dot product of two differences, with the
// denominators multiplied out, is the sign of a sum of two products of four
// such factors: below 2^(2 * 191 + 2 * 128) = 2^638. So ten 64-bit limbs hold
// every intermediate value exactly, and the predicates need no GMP, no heap
// and no gcd. Only what they use is here: products, sums, shifts, signs and
// order (round_to_doubles ranks its candidates' exact distances with them).
//
// Sign and magnitude; the magnitude is `size` little-endian limbs with a
// nonzero top limb (size 0: zero). Exceeding the capacity is a programming
// error (the bounds above exclude it) and throws rather than wraps.
#ifndef NONOBTUSE_INTERNAL_MESH_WIDE_INTEGER_H
#define NONOBTUSE_INTERNAL_MESH_WIDE_INTEGER_H

#include <nonobtuse/internal/input/grid.h>

#include <array>
#include <cstdint>
#include <stdexcept>

namespace nonobtuse {
namespace internal {

class Wide_integer {
 public:
  static constexpr std::size_t capacity = 10;  ///< limbs: 640 bits

  Wide_integer() = default;
  Wide_integer(Int128 v) {  // NOLINT: implicit, like the built-in integers it extends
    const unsigned __int128 m = v < 0 ? -static_cast<unsigned __int128>(v) : static_cast<unsigned __int128>(v);
    negative_ = v < 0;
    limb_[0] = std::uint64_t(m), limb_[1] = std::uint64_t(m >> 64);
    size_ = limb_[1] != 0 ? 2 : limb_[0] != 0 ? 1 : 0;
  }
  static Wide_integer from_unsigned(unsigned __int128 m) {
    Wide_integer w;
    w.limb_[0] = std::uint64_t(m), w.limb_[1] = std::uint64_t(m >> 64);
    w.size_ = w.limb_[1] != 0 ? 2 : w.limb_[0] != 0 ? 1 : 0;
    return w;
  }

  int sign() const { return size_ == 0 ? 0 : negative_ ? -1 : 1; }
  std::size_t size() const { return size_; }
  std::uint64_t limb(std::size_t i) const { return limb_[i]; }

  friend Wide_integer operator-(Wide_integer a) {
    a.negative_ = !a.negative_ && a.size_ != 0;
    return a;
  }

  friend Wide_integer operator*(const Wide_integer& a, const Wide_integer& b) {
    Wide_integer r;
    if (a.size_ == 0 || b.size_ == 0) return r;
    if (a.size_ + b.size_ > capacity) throw std::overflow_error("Wide_integer: product beyond 640 bits");
    for (std::size_t i = 0; i < a.size_; ++i) {
      std::uint64_t carry = 0;
      for (std::size_t j = 0; j < b.size_; ++j) {
        const unsigned __int128 t =
            static_cast<unsigned __int128>(a.limb_[i]) * b.limb_[j] + r.limb_[i + j] + carry;
        r.limb_[i + j] = std::uint64_t(t);
        carry = std::uint64_t(t >> 64);
      }
      r.limb_[i + b.size_] = carry;
    }
    r.size_ = a.size_ + b.size_;
    r.trim();
    r.negative_ = a.negative_ != b.negative_;
    return r;
  }

  friend Wide_integer operator+(const Wide_integer& a, const Wide_integer& b) {
    if (a.negative_ == b.negative_) {
      Wide_integer r = add_magnitudes(a, b);
      r.negative_ = a.negative_ && r.size_ != 0;
      return r;
    }
    const int c = compare_magnitudes(a, b);
    if (c == 0) return Wide_integer();
    Wide_integer r = c > 0 ? subtract_magnitudes(a, b) : subtract_magnitudes(b, a);
    r.negative_ = c > 0 ? a.negative_ : b.negative_;
    return r;
  }
  friend Wide_integer operator-(const Wide_integer& a, const Wide_integer& b) { return a + -b; }

  /// a 2^bits. Throws, as a product does, past the capacity.
  friend Wide_integer shifted_left(const Wide_integer& a, unsigned bits) {
    if (a.size_ == 0) return a;
    const std::size_t limbs = bits / 64, rest = bits % 64;
    if (a.size_ + limbs + (rest != 0 ? 1 : 0) > capacity) throw std::overflow_error("Wide_integer: shift beyond 640 bits");
    Wide_integer r;
    for (std::size_t i = 0; i < a.size_; ++i) {
      r.limb_[i + limbs] |= rest == 0 ? a.limb_[i] : a.limb_[i] << rest;
      if (rest != 0) r.limb_[i + limbs + 1] = a.limb_[i] >> (64 - rest);
    }
    r.size_ = a.size_ + limbs + (rest != 0 ? 1 : 0);
    r.trim();
    r.negative_ = a.negative_;
    return r;
  }

  /// Order of a and b: -1, 0 or +1.
  friend int compare(const Wide_integer& a, const Wide_integer& b) { return sign_of_sum(a, -b); }
  friend bool operator<(const Wide_integer& a, const Wide_integer& b) { return compare(a, b) < 0; }

  /// Sign of a + b, without forming it.
  friend int sign_of_sum(const Wide_integer& a, const Wide_integer& b) {
    if (a.sign() == 0) return b.sign();
    if (b.sign() == 0 || a.negative_ == b.negative_) return a.sign();
    const int c = compare_magnitudes(a, b);
    return c == 0 ? 0 : c > 0 ? a.sign() : b.sign();
  }

 private:
  void trim() {
    while (size_ > 0 && limb_[size_ - 1] == 0) --size_;
  }
  static int compare_magnitudes(const Wide_integer& a, const Wide_integer& b) {
    if (a.size_ != b.size_) return a.size_ > b.size_ ? 1 : -1;
    for (std::size_t i = a.size_; i-- > 0;)
      if (a.limb_[i] != b.limb_[i]) return a.limb_[i] > b.limb_[i] ? 1 : -1;
    return 0;
  }
  static Wide_integer add_magnitudes(const Wide_integer& a, const Wide_integer& b) {
    const Wide_integer& l = a.size_ >= b.size_ ? a : b;
    const Wide_integer& s = a.size_ >= b.size_ ? b : a;
    Wide_integer r;
    std::uint64_t carry = 0;
    for (std::size_t i = 0; i < l.size_; ++i) {
      const unsigned __int128 t = static_cast<unsigned __int128>(l.limb_[i]) + (i < s.size_ ? s.limb_[i] : 0) + carry;
      r.limb_[i] = std::uint64_t(t);
      carry = std::uint64_t(t >> 64);
    }
    r.size_ = l.size_;
    if (carry != 0) {
      if (r.size_ == capacity) throw std::overflow_error("Wide_integer: sum beyond 640 bits");
      r.limb_[r.size_++] = carry;
    }
    return r;
  }
  /// |a| - |b| for |a| > |b|.
  static Wide_integer subtract_magnitudes(const Wide_integer& a, const Wide_integer& b) {
    Wide_integer r;
    std::uint64_t borrow = 0;
    for (std::size_t i = 0; i < a.size_; ++i) {
      const std::uint64_t x = a.limb_[i], y = i < b.size_ ? b.limb_[i] : 0;
      const std::uint64_t d = x - y - borrow;
      borrow = (x < y || (x == y && borrow)) ? 1 : 0;
      r.limb_[i] = d;
    }
    r.size_ = a.size_;
    r.trim();
    return r;
  }

  std::array<std::uint64_t, capacity> limb_{};
  std::size_t size_ = 0;
  bool negative_ = false;
};

}  // namespace internal
}  // namespace nonobtuse

#endif
