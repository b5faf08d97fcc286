// The candidates of one vertex for round_to_doubles (round_to_doubles.h), in
// the order a visit tries them: by exact Euclidean distance to the vertex,
// ties by coordinate rank (the nearest double of a coordinate first, then
// as generated: down, up, the next down, ...), pairs x-major. The first is
// the nearest pair.
//
// Why integers: a vertex with a fixed-width form (mesh_vertices.h) has
// world coordinates s / d 2^e (|s| < 2^127, d < 2^64), and a candidate
// double is m 2^q (|m| <= 2^53). With F the smallest of e and the q, the
// difference times d 2^-F is the integer A = m d 2^(q - F) - s 2^(e - F),
// and dist^2 dx^2 dy^2 2^-2F = Ax^2 dy^2 + Ay^2 dx^2: the same order as the
// rational distances, in Wide_integer (shifts up to 120 bits keep A below
// 2^248 and the sum below 2^625 < 2^640), on the stack. GMP rationals only
// for vertices without that form or with exponents further apart.
// Sorted by stable insertion (at most (2w)^2 items): no allocation once the
// scratch buffers have grown.
#ifndef NONOBTUSE_INTERNAL_MESH_ROUNDING_CANDIDATES_H
#define NONOBTUSE_INTERNAL_MESH_ROUNDING_CANDIDATES_H

#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/mesh/double_conversion.h>
#include <nonobtuse/internal/mesh/mesh_vertices.h>
#include <nonobtuse/internal/mesh/wide_integer.h>

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {

using Double_pair = std::array<double, 2>;

/// Buffers reused from vertex to vertex (one per thread).
struct Candidate_scratch {
  std::array<std::vector<double>, 2> doubles;
  std::array<std::vector<std::pair<Wide_integer, double>>, 2> wide;
  std::vector<std::pair<Wide_integer, Double_pair>> wide_pairs;
  std::array<std::vector<std::pair<Rational, double>>, 2> rational;
  std::vector<std::pair<Rational, Double_pair>> rational_pairs;
};

namespace rounding_candidates_detail {

/// Largest shift of the integer form (see the top of this file).
constexpr int max_shift = 120;

/// Candidates of coordinate k before ranking: the nearest alone when the
/// coordinate is a double (bit k of free_mask clear), else the `width`
/// doubles on each side, the nearest moved to the front.
inline void coordinate_doubles(const Double_coordinate& c, bool free, int width, std::vector<double>& out) {
  out.clear();
  if (!free) {
    out.push_back(c.nearest);
    return;
  }
  const double inf = std::numeric_limits<double>::infinity();
  double lo = c.down, hi = std::nextafter(c.down, inf);
  for (int k = 0; k < width; ++k) {
    out.push_back(lo);
    out.push_back(hi);
    lo = std::nextafter(lo, -inf);
    hi = std::nextafter(hi, inf);
  }
  // The nearest first, so that a tie (r halfway) keeps it in front.
  std::stable_partition(out.begin(), out.end(), [&](double d) { return d == c.nearest; });
}

/// Stable (equal keys keep their order), in place, for a handful of items.
template <class Item>
void stable_insertion_sort(std::vector<Item>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    for (std::size_t j = i; j > 0 && v[j].first < v[j - 1].first; --j) std::swap(v[j], v[j - 1]);
}

/// Ranks each coordinate's candidates by their keys, then the pairs by the
/// sum of their coordinates' keys, into out.
template <class Key>
void rank_pairs(std::array<std::vector<std::pair<Key, double>>, 2>& coordinate,
                std::vector<std::pair<Key, Double_pair>>& pairs, std::vector<Double_pair>& out) {
  stable_insertion_sort(coordinate[0]);
  stable_insertion_sort(coordinate[1]);
  pairs.clear();
  for (const auto& x : coordinate[0])
    for (const auto& y : coordinate[1]) pairs.emplace_back(Key(x.first + y.first), Double_pair{x.second, y.second});
  stable_insertion_sort(pairs);
  out.clear();
  for (const auto& p : pairs) out.push_back(p.second);
}

/// x = m 2^q for a finite x (m = 0 for zero).
inline bool dyadic_of(double x, std::int64_t& m, int& q) {
  if (!std::isfinite(x)) return false;
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  const int field = int((b >> 52) & 0x7ff);
  const std::int64_t fraction = std::int64_t(b & ((std::uint64_t(1) << 52) - 1));
  m = field == 0 ? fraction : fraction | (std::int64_t(1) << 52);
  q = field == 0 ? -1074 : field - 1075;
  if (b >> 63) m = -m;
  return true;
}

}  // namespace rounding_candidates_detail

/// The ranked candidates of vertex i (coordinates k, bit j of free_mask set
/// when coordinate j is not a double) in integers; false, with nothing
/// decided, when the vertex has no fixed-width world form or the exponents
/// are too far apart (see the top of this file).
inline bool rank_candidates_in_integers(const Mesh_vertices& v, std::size_t i, const std::array<Double_coordinate, 2>& k,
                                        std::uint8_t free_mask, int width, Candidate_scratch& s,
                                        std::vector<Double_pair>& out) {
  using namespace rounding_candidates_detail;
  std::array<Int128, 2> num{0, 0};
  std::array<std::uint64_t, 2> den{1, 1};  // (a coordinate that is a double only weighs the other's terms)
  const long e = v.unit_exponent();
  long f = e;
  for (int c = 0; c < 2; ++c) {
    coordinate_doubles(k[std::size_t(c)], (free_mask >> c) & 1, width, s.doubles[std::size_t(c)]);
    if (!((free_mask >> c) & 1)) continue;
    if (!exact_world_fraction(v, i, c, num[std::size_t(c)], den[std::size_t(c)])) return false;
    for (double x : s.doubles[std::size_t(c)]) {
      std::int64_t m = 0;
      int q = 0;
      if (!dyadic_of(x, m, q)) return false;
      if (m != 0) f = std::min(f, long(q));
    }
  }
  if (e - f > max_shift) return false;
  // Each coordinate's key A^2 times the other's d^2 (see the top of this file).
  const std::array<Wide_integer, 2> weight = {
      Wide_integer::from_unsigned(static_cast<unsigned __int128>(den[1]) * den[1]),
      Wide_integer::from_unsigned(static_cast<unsigned __int128>(den[0]) * den[0])};
  for (std::size_t c = 0; c < 2; ++c) {
    auto& keyed = s.wide[c];
    keyed.clear();
    const bool free = (free_mask >> c) & 1;
    const Wide_integer r = free ? shifted_left(Wide_integer(num[c]), unsigned(e - f)) : Wide_integer();
    for (double x : s.doubles[c]) {
      if (!free) {
        keyed.emplace_back(Wide_integer(), x);
        continue;
      }
      std::int64_t m = 0;
      int q = 0;
      dyadic_of(x, m, q);  // (finite: checked above)
      if (m != 0 && q - f > max_shift) return false;
      const Wide_integer a =
          (m == 0 ? Wide_integer() : shifted_left(Wide_integer(Int128(m) * Int128(den[c])), unsigned(q - f))) - r;
      keyed.emplace_back(a * a * weight[c], x);
    }
  }
  rank_pairs(s.wide, s.wide_pairs, out);
  return true;
}

/// The same in rationals, for any vertex p.
inline void rank_candidates_in_rationals(const Rational_point& p, const std::array<Double_coordinate, 2>& k,
                                         std::uint8_t free_mask, int width, Candidate_scratch& s,
                                         std::vector<Double_pair>& out) {
  using namespace rounding_candidates_detail;
  for (std::size_t c = 0; c < 2; ++c) {
    const bool free = (free_mask >> c) & 1;
    coordinate_doubles(k[c], free, width, s.doubles[c]);
    auto& keyed = s.rational[c];
    keyed.clear();
    const Rational& r = c == 0 ? p.x : p.y;
    for (double x : s.doubles[c]) {
      if (!free) {
        keyed.emplace_back(Rational(0), x);
        continue;
      }
      const Rational d = Rational(x) - r;
      keyed.emplace_back(Rational(d * d), x);
    }
  }
  rank_pairs(s.rational, s.rational_pairs, out);
}

/// Integers when the vertex's form allows, else rationals: the same order.
inline void rank_candidates(const Mesh_vertices& v, std::size_t i, const std::array<Double_coordinate, 2>& k,
                            std::uint8_t free_mask, int width, Candidate_scratch& s, std::vector<Double_pair>& out) {
  if (!rank_candidates_in_integers(v, i, k, free_mask, width, s, out))
    rank_candidates_in_rationals(v[i], k, free_mask, width, s, out);
}

}  // namespace internal
}  // namespace nonobtuse

#endif
