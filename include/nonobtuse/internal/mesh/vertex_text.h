// The exact text of a mesh vertex's world coordinate, "p" or "p/q" in lowest
// terms as GMP prints a rational (what write_eoff writes), made from the
// stored form (mesh_vertices.h) in integers: no GMP rational is built and
// none is printed. On a 1M-triangle mesh, building the two world rationals
// of every vertex and printing them through operator<< was most of the
// writer's time.
//
// The value: a grid or fixed-width coordinate is n / d in grid units (lowest
// terms, d = 1 for a grid point), the frame's origin o an integer in grid
// units (a mesher's frame), so the world coordinate is (o d + n) 2^e / d.
// gcd(o d + n, d) = gcd(n, d) = 1, so only powers of two can cancel, between
// 2^e and d (e >= 0) or between o d + n and 2^-e (e < 0): what is left is in
// lowest terms, the form GMP keeps and prints. A GMP vertex, or a frame
// whose origin is not integral, is printed through its rational.
#ifndef NONOBTUSE_INTERNAL_MESH_VERTEX_TEXT_H
#define NONOBTUSE_INTERNAL_MESH_VERTEX_TEXT_H

#include <nonobtuse/internal/mesh/mesh_vertices.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace vertex_text_detail {

/// A non-negative integer as little-endian 64-bit limbs (no top zero limb).
using Limbs = std::vector<std::uint64_t>;

/// Appends the decimal digits of x, `pad` digits at least (leading zeros).
inline void append_digits(std::string& s, std::uint64_t x, std::size_t pad = 0) {
  char buf[24];
  const std::size_t n = std::size_t(std::to_chars(buf, buf + sizeof buf, x).ptr - buf);
  if (n < pad) s.append(pad - n, '0');
  s.append(buf, n);
}

/// m 2^shift.
inline void shifted(unsigned __int128 m, long shift, Limbs& out) {
  out.assign(std::size_t(shift / 64), 0);
  const int bits = int(shift % 64);
  const std::uint64_t lo = std::uint64_t(m), hi = std::uint64_t(m >> 64);
  if (bits == 0) {
    out.push_back(lo), out.push_back(hi), out.push_back(0);
  } else {
    out.push_back(lo << bits);
    out.push_back((hi << bits) | (lo >> (64 - bits)));
    out.push_back(hi >> (64 - bits));
  }
  while (!out.empty() && out.back() == 0) out.pop_back();
}

/// Appends the decimal digits of x (destroyed) to s: chunks of 19 digits by
/// 128 / 64-bit division of the limbs, the lowest chunk first.
inline void append_decimal(Limbs& x, std::string& s) {
  constexpr std::uint64_t chunk = 10000000000000000000ull;  // 10^19
  if (x.size() <= 1) {
    append_digits(s, x.empty() ? 0 : x[0]);
    return;
  }
  std::vector<std::uint64_t> chunks;  // 19 digits each, lowest first
  while (x.size() > 1) {
    unsigned __int128 rest = 0;
    for (std::size_t i = x.size(); i-- > 0;) {
      const unsigned __int128 cur = (rest << 64) | x[i];
      x[i] = std::uint64_t(cur / chunk);
      rest = cur % chunk;
    }
    chunks.push_back(std::uint64_t(rest));
    while (!x.empty() && x.back() == 0) x.pop_back();
  }
  const bool leading = !x.empty() && x[0] != 0;  // (the loop leaves a nonzero quotient: x was at least 2^64)
  if (leading) append_digits(s, x[0]);
  for (std::size_t i = chunks.size(); i-- > 0;)
    append_digits(s, chunks[i], i + 1 < chunks.size() || leading ? 19 : 0);  // (the leading chunk unpadded)
}

inline int trailing_zeros(unsigned __int128 m) {
  const std::uint64_t lo = std::uint64_t(m);
  return lo != 0 ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(std::uint64_t(m >> 64));
}

}  // namespace vertex_text_detail

/// Appends coordinate k of vertex i, exactly as `os << v[i].x` (k = 0) or
/// `os << v[i].y` prints it on a stream in its default format. `scratch`
/// is reused between calls (no allocation per vertex once grown).
inline void append_coordinate_text(const Mesh_vertices& v, std::size_t i, int k, std::string& s,
                                   vertex_text_detail::Limbs& scratch) {
  using namespace vertex_text_detail;
  using U128 = unsigned __int128;
  Int128 n, num;
  std::uint64_t d;
  Int128 o;  // 128 bits: earcut_eberly6's origin is 2^64 grid units
  if (!v.integral_origin(k, o) || !v.fixed_coordinate(i, k, n, d) ||
      __builtin_mul_overflow(o, Int128(d), &num) || __builtin_add_overflow(num, n, &num)) {
    const Rational_point p = v[i];
    std::ostringstream os;
    os << (k == 0 ? p.x : p.y);
    s += os.str();
    return;
  }
  if (num == 0) {
    s += '0';
    return;
  }
  if (num < 0) s += '-';
  U128 m = num < 0 ? -static_cast<U128>(num) : static_cast<U128>(num);
  const long e = v.unit_exponent();
  if (e >= 0) {  // m 2^e / d: cancel the twos of d
    const long t = std::min<long>(__builtin_ctzll(d), e);
    shifted(m, e - t, scratch);
    append_decimal(scratch, s);
    d >>= t;
    if (d != 1) {
      s += '/';
      append_digits(s, d);
    }
  } else {  // m / (d 2^-e): cancel the twos of m
    const long t = std::min<long>(trailing_zeros(m), -e);
    m >>= t;
    if (std::uint64_t(m >> 64) == 0) {
      append_digits(s, std::uint64_t(m));
    } else {
      shifted(m, 0, scratch);
      append_decimal(scratch, s);
    }
    if (d != 1 || -e - t != 0) {
      s += '/';
      shifted(d, -e - t, scratch);
      append_decimal(scratch, s);
    }
  }
}

}  // namespace internal
}  // namespace nonobtuse

#endif
