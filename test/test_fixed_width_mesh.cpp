// The fixed-width paths of the mesh-wide stages against their GMP
// references, on random values: Wide_integer (wide_integer.h) against mpz,
// the vertex predicates and classify_mesh_triangle on stored forms
// (mesh_vertex_predicates.h) against rational cross and dot products of the
// world points, and fraction_to_double / vertex_double_coordinates
// (double_conversion.h) against MPFR. Values reach the limits of the
// fixed-width form (126-bit numerators, 64-bit denominators) and beyond it
// (GMP points, where the fixed-width paths must decline and the fallback
// decide), and exponents at the edge of the normal doubles. The rounding's
// candidate ranking in integers (rounding_candidates.h) against the same
// ranking by rational distances.
#include <nonobtuse/internal/input/grid_frame.h>
#include <nonobtuse/internal/mesh/classify_mesh_triangle.h>
#include <nonobtuse/internal/mesh/double_conversion.h>
#include <nonobtuse/internal/mesh/mesh_vertex_predicates.h>
#include <nonobtuse/internal/mesh/rounding_candidates.h>
#include <nonobtuse/internal/mesh/wide_integer.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace nonobtuse;
using internal::Wide_integer;

namespace fixed_width_test {
using U128 = unsigned __int128;

/// A random magnitude of 0 to `max_bits` bits, often at the top of its length.
U128 random_magnitude(std::mt19937_64& rng, int max_bits) {
  const int bits = int(rng() % std::uint64_t(max_bits + 1));
  if (bits == 0) return 0;
  U128 m = (U128(rng()) << 64) | rng();
  if (bits < 128) m &= (U128(1) << bits) - 1;
  if (rng() % 3 == 0) m |= U128(1) << (bits - 1);                  // exactly `bits` bits
  if (rng() % 5 == 0 && bits >= 3 && bits < 128) m = (U128(1) << bits) - 1 - (rng() % 3);  // near 2^bits
  return m;
}
Rational from_unsigned(U128 m) {
  Rational r;
  const std::uint64_t w[2] = {std::uint64_t(m), std::uint64_t(m >> 64)};
  mpz_import(mpq_numref(r.get_mpq_t()), 2, -1, sizeof(std::uint64_t), 0, 0, w);
  return r;
}
Rational to_rational(const Wide_integer& w) {
  Rational r = 0;
  for (std::size_t i = w.size(); i-- > 0;) r = r * internal::power_of_two(64) + from_unsigned(w.limb(i));
  return w.sign() < 0 ? Rational(-r) : r;
}
Int128 random_signed(std::mt19937_64& rng, int max_bits) {
  const Int128 m = Int128(random_magnitude(rng, max_bits));
  return rng() % 2 ? -m : m;
}
int sign_of(const Rational& r) { return r > 0 ? 1 : r < 0 ? -1 : 0; }

/// A coordinate in grid units: an integer, a fixed-width fraction (up to
/// the limits) or, now and then, one beyond them (a GMP point).
Rational random_grid_coordinate(std::mt19937_64& rng) {
  switch (rng() % 6) {
    case 0: return Rational(static_cast<long>(rng() >> 2));  // a grid coordinate below 2^62
    case 1: return Rational(long(rng() % 5) + 1) / 7 - Rational(static_cast<long>(rng() >> 3));
    case 2: {  // at the limits: numerator below 2^126, denominator below 2^64
      const Rational q = from_unsigned(random_magnitude(rng, 125) | 1) / from_unsigned(random_magnitude(rng, 64) | 1);
      return rng() % 2 ? Rational(-q) : q;
    }
    case 3: return from_unsigned(random_magnitude(rng, 80)) / from_unsigned(random_magnitude(rng, 20) + 1);
    case 4: return Rational(1) / (internal::power_of_two(64) + 1);  // denominator too large: GMP
    default: return (internal::power_of_two(130) + 1) / 3;          // numerator too large: GMP
  }
}
}  // namespace fixed_width_test
using namespace fixed_width_test;

TEST_CASE("fixed width: Wide_integer products, sums and signs agree with GMP", "[mesh][fixed_width]") {
  std::mt19937_64 rng(9);
  for (int n = 0; n < 10000; ++n) {
    // Two products of four factors of the predicates' sizes (191, 191, 128, 128 bits at most).
    const Wide_integer a = Wide_integer(random_signed(rng, 127)) * Wide_integer(random_signed(rng, 64)) +
                           Wide_integer(random_signed(rng, 127)) * Wide_integer(random_signed(rng, 64));
    const Wide_integer b = Wide_integer(random_signed(rng, 127));
    const Wide_integer c = Wide_integer::from_unsigned(random_magnitude(rng, 128));
    const Wide_integer d = Wide_integer::from_unsigned(random_magnitude(rng, 128));
    const Wide_integer p = a * b * (c * d), q = b * a * (d * c);
    const Rational ra = to_rational(a), rb = to_rational(b), rc = to_rational(c), rd = to_rational(d);
    REQUIRE(to_rational(p) == ra * rb * rc * rd);
    REQUIRE(to_rational(a - b) == ra - rb);
    REQUIRE(sign_of_sum(p, -q) == 0);
    REQUIRE(sign_of_sum(p, q) == sign_of(Rational(2 * ra * rb * rc * rd)));
    const Wide_integer e = a * c;
    REQUIRE(sign_of_sum(e, -(b * d)) == sign_of(Rational(ra * rc - rb * rd)));
    REQUIRE(sign_of_sum(e, b) == sign_of(Rational(ra * rc + rb)));
    const unsigned k = unsigned(rng() % 300);  // a shift the candidate ranking uses (up to 248 bits)
    REQUIRE(to_rational(shifted_left(b, k)) == rb * internal::power_of_two(long(k)));
    REQUIRE(compare(a, b) == sign_of(Rational(ra - rb)));
    REQUIRE(compare(p, q) == 0);
    REQUIRE((a < b) == (ra < rb));
  }
  CHECK_THROWS_AS(shifted_left(Wide_integer(Int128(1)), 640), std::overflow_error);
}

TEST_CASE("fixed width: vertex predicates and triangle classes agree with rationals", "[mesh][fixed_width]") {
  std::mt19937_64 rng(19);
  // The mesher's kind of frame (origin integral in grid units) and the default one.
  for (const Mesh_vertices& frame : {Mesh_vertices(Rational(-256), Rational(5) / 8, 9 - grid_bits), Mesh_vertices()}) {
    Mesh_vertices v = frame.empty_copy();
    std::vector<Rational_point> grid_units;  // the reference: the same points in grid units
    auto add = [&](const Rational_point& q) {
      v.push_grid_units(q);
      grid_units.push_back(q);
    };
    for (int i = 0; i < 300; ++i) add({random_grid_coordinate(rng), random_grid_coordinate(rng)});
    // Degenerate triples, in the fixed-width form: collinear points and
    // right angles at fractions (the signs a filter cannot decide), small
    // enough for the 128-bit tier or, scaled by 2^56, only for the wide one.
    for (int i = 0; i < 200; ++i) {
      const Rational scale = i % 2 ? Rational(1) : internal::power_of_two(56);
      const Rational_point a{Rational(long(rng() >> 4)) * scale / 3, Rational(long(rng() >> 4)) * scale / 5};
      const Rational dx = Rational(long(rng() >> 20)) * scale / 7, dy = Rational(long(rng() >> 20)) * scale / 11;
      const Rational t = Rational(long(rng() % 1000) - 300) / 13;
      add(a);
      add({a.x + dx, a.y + dy});
      add({a.x + t * dx, a.y + t * dy});          // on the line through the last two
      add({a.x + dx - t * dy, a.y + dy + t * dx});  // a right angle at a + (dx, dy)
    }
    // Axis-parallel legs (a crossing and a vertex on one grid line, a quad
    // side): differences with a zero part, whose signs Vertex_difference
    // takes from the numerators alone; right angles at a, collinear
    // triples, both orientations.
    const std::uint32_t axis_begin = std::uint32_t(v.size());
    for (int i = 0; i < 200; ++i) {
      const Rational x = Rational(long(rng() >> 8)) / (i % 3 ? 1 : 7), y = Rational(long(rng() >> 8)) / (i % 2 ? 3 : 1);
      const Rational dx = Rational(long(rng() % 2001) - 1000) / 5, dy = Rational(long(rng() % 2001) - 1000) / 9;
      add({x, y});
      add({x, y + dy});      // the same x
      add({x + dx, y});      // the same y
      add({x, y - dy / 2});  // on the line of the first two, beyond the first
    }
    const std::uint32_t axis_end = std::uint32_t(v.size());
    std::size_t fixed = 0, fallback = 0;
    auto reference_classes = [&](const std::array<std::uint32_t, 3>& f) {
      const Rational_point &a = grid_units[f[0]], &b = grid_units[f[1]], &c = grid_units[f[2]];
      internal::Triangle_classes r;
      r.orientation = sign_of(internal::cross(a, b, c));
      r.angle = {-sign_of(internal::dot(a, b, c)), -sign_of(internal::dot(b, c, a)), -sign_of(internal::dot(c, a, b))};
      return r;
    };
    auto has_form = [&](std::uint32_t i) {
      Int128 n;
      std::uint64_t d;
      return v.fixed_coordinate(i, 0, n, d) && v.fixed_coordinate(i, 1, n, d);
    };
    auto check = [&](const std::array<std::uint32_t, 3>& f) {
      const internal::Triangle_classes r = reference_classes(f);
      // In world coordinates, by the rational path, too: the frame keeps the classes.
      const internal::Triangle_classes w = internal::classify_mesh_triangle(v, internal::Vertex_doubles(), f);
      REQUIRE(w.orientation == r.orientation);
      REQUIRE(w.angle == r.angle);
      int o = 9;
      std::array<int, 3> angle{};
      const bool all_fixed = has_form(f[0]) && has_form(f[1]) && has_form(f[2]);
      REQUIRE(internal::vertex_triangle_classes(v, f, o, angle) == all_fixed);
      int s = 9, t = 9;
      REQUIRE(internal::vertex_orientation(v, f[0], f[1], f[2], s) == all_fixed);
      REQUIRE(internal::vertex_dot_sign(v, f[0], f[1], f[2], t) == all_fixed);
      if (!all_fixed) {
        ++fallback;
        return;
      }
      ++fixed;
      REQUIRE(o == r.orientation);
      REQUIRE(angle == r.angle);
      REQUIRE(s == r.orientation);
      REQUIRE(t == -r.angle[0]);
    };
    for (std::uint32_t i = 300; i + 3 < v.size(); i += 4) {
      check({i, i + 1, i + 2});  // collinear
      check({i, i + 1, i + 3});  // right at i + 1
      check({i + 3, i, i + 1});
    }
    for (std::uint32_t i = axis_begin; i + 3 < axis_end; i += 4)
      for (const std::array<std::uint32_t, 3>& f : {std::array<std::uint32_t, 3>{i, i + 2, i + 1},
                                                    {i, i + 1, i + 2}, {i + 1, i + 2, i}, {i + 3, i + 2, i + 1},
                                                    {i + 3, i, i + 1}, {i, i + 3, i + 2}})
        check(f);
    for (int n = 0; n < 10000; ++n) {
      const std::uint32_t a = std::uint32_t(rng() % v.size()), b = std::uint32_t(rng() % v.size()),
                          c = std::uint32_t(rng() % v.size());
      check({a, b, c});
    }
    CHECK(fixed > 5000);
    CHECK(fallback > 1000);
    // Coordinates of two vertices (check_mesh's vertex order), ties included.
    for (int n = 0; n < 20000; ++n) {
      const std::size_t i = rng() % v.size(), j = n % 4 == 0 ? i ^ 1 : rng() % v.size();
      if (j >= v.size()) continue;
      for (int k = 0; k < 2; ++k)
        REQUIRE(v.compare_coordinate(i, j, k) ==
                sign_of(Rational(k == 0 ? grid_units[i].x - grid_units[j].x : grid_units[i].y - grid_units[j].y)));
    }
    // Coordinates against grid coordinates (check_mesh's ring lookup), ties included.
    for (std::size_t i = 0; i < v.size(); ++i)
      for (int k = 0; k < 2; ++k) {
        const Rational& q = k == 0 ? grid_units[i].x : grid_units[i].y;
        const mpz_class whole = q.get_num() / q.get_den();  // truncated: equal for integers
        if (abs(whole) >= mpz_class(1) << 62) continue;  // (so that whole +- 1 is a long)
        for (long g : {whole.get_si(), whole.get_si() - 1, whole.get_si() + 1, long(rng() >> 2)})
          REQUIRE(v.compare_coordinate_to_grid(i, k, g) == sign_of(Rational(q - g)));
      }
  }
}

TEST_CASE("fixed width: doubles of fractions and of mesh vertices agree with MPFR", "[mesh][fixed_width][rounding]") {
  std::mt19937_64 rng(29);
  internal::Double_converter mpfr;
  auto same = [](const internal::Double_coordinate& a, const internal::Double_coordinate& b) {
    return a.exact == b.exact && a.nearest == b.nearest && a.down == b.down &&
           std::signbit(a.nearest) == std::signbit(b.nearest);
  };
  std::size_t declined = 0;
  for (int n = 0; n < 30000; ++n) {
    const bool negative = rng() % 2;
    const U128 m = random_magnitude(rng, 128);
    std::uint64_t d = std::uint64_t(random_magnitude(rng, 64));
    if (d == 0) d = 1;
    // Mostly mesh-like exponents, some at the ends of the normal range.
    const long e = rng() % 4 ? long(rng() % 200) - 100 : long(rng() % 2300) - 1150;
    internal::Double_coordinate c;
    const Rational r = (negative ? -1 : 1) * from_unsigned(m) / from_unsigned(d) * internal::power_of_two(e);
    if (!internal::fraction_to_double(negative, m, d, e, c)) {
      ++declined;
      continue;
    }
    REQUIRE(same(c, mpfr(r)));
  }
  CHECK(declined > 100);   // the range ends were reached
  CHECK(declined < 10000);

  // Vertices of a mesher's frame, the default one, one whose origin is not
  // integral in grid units, one whose origin o makes o d + n overflow
  // 128 bits, earcut_eberly6's (root corner (128, -16), side 32: the
  // origin is 2^64 grid units, an integer only in 128 bits) and one whose
  // origin does not fit 126 bits: the stored form, or MPFR on the rational
  // for GMP points.
  const Rational far = -(internal::power_of_two(63) - 1);
  const Mesh_vertices eberly6(Rational(128), Rational(-16), 5 - grid_bits);
  {
    std::int64_t o64 = 0;
    Int128 o128 = 0;
    REQUIRE(!eberly6.integral_origin(0, o64));
    REQUIRE(eberly6.integral_origin(0, o128));
    REQUIRE(o128 == Int128(1) << 64);
  }
  for (const Mesh_vertices& frame : {Mesh_vertices(Rational(-256), Rational(5) / 8, 9 - grid_bits), Mesh_vertices(),
                                     Mesh_vertices(Rational(1) / 3, Rational(0), -20), Mesh_vertices(far, far, 0), eberly6,
                                     Mesh_vertices(internal::power_of_two(127), Rational(0), 0)}) {
    Mesh_vertices v = frame.empty_copy();
    for (int i = 0; i < 3000; ++i) v.push_grid_units({random_grid_coordinate(rng), random_grid_coordinate(rng)});
    if (frame.unit_exponent() == 5 - grid_bits) {  // eberly6's: every grid vertex in integers, no GMP
      Int128 s;
      std::uint64_t d;
      for (std::size_t i = 0; i < v.size(); ++i)
        if (v.is_grid(i)) REQUIRE((internal::exact_world_fraction(v, i, 0, s, d) && internal::exact_world_fraction(v, i, 1, s, d)));
    }
    const internal::Vertex_doubles all = internal::vertex_doubles(v);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Rational_point p = v[i];
      const auto c = internal::vertex_double_coordinates(v, i, mpfr);
      REQUIRE(same(c[0], mpfr(p.x)));
      REQUIRE(same(c[1], mpfr(p.y)));
      REQUIRE(all.xy[i] == std::array<double, 2>{c[0].nearest, c[1].nearest});
      REQUIRE(bool(all.exact[i]) == (c[0].exact && c[1].exact));
    }
  }
}

TEST_CASE("fixed width: exact grid vertices to doubles without division equal the general path and MPFR", "[mesh][fixed_width][rounding]") {
  std::mt19937_64 rng(41);
  internal::Double_converter mpfr;
  std::size_t fast = 0, declined = 0;
  // Grid units from 2^-1100 (subnormal and below) to 2^1000 (overflow
  // beyond 2^1024), integral origins at 0, at 2^64 grid units (a 128-bit
  // one) and negative: the fast path must agree with fraction_to_double
  // and MPFR wherever it answers, and decline where the value is not an
  // exact normal double.
  for (long e : {-1100L, -1074L, -1060L, -1022L, -100L, -57L, 0L, 900L, 960L, 970L}) {
    for (const Rational& origin : {Rational(0), Rational(internal::power_of_two(64 + e)), Rational(-internal::power_of_two(62 + e) * 3)}) {
      Mesh_vertices v(origin, -origin, e);
      for (int n = 0; n < 3000; ++n) {
        // Grid coordinates of up to 62 bits, some with many trailing zeros
        // (few significant bits), some just past 53 significant bits.
        auto coordinate = [&]() -> std::int64_t {
          std::int64_t g = std::int64_t(random_magnitude(rng, 62));
          if (rng() % 3 == 0) g &= ~((std::int64_t(1) << (rng() % 62)) - 1);
          if (rng() % 7 == 0) g = (std::int64_t(1) << 53) + std::int64_t(rng() % 3) - 1;
          return g;
        };
        v.push_grid({coordinate(), coordinate()});
      }
      for (std::size_t i = 0; i < v.size(); ++i) {
        std::array<internal::Double_coordinate, 2> c;
        if (!internal::exact_grid_vertex_coordinates(v, i, c)) {
          ++declined;
          continue;
        }
        ++fast;
        const Rational_point p = v[i];
        for (int k = 0; k < 2; ++k) {
          const internal::Double_coordinate& x = c[std::size_t(k)];
          const internal::Double_coordinate ref = mpfr(k == 0 ? p.x : p.y);
          REQUIRE(x.exact);
          REQUIRE(Rational(x.nearest) == (k == 0 ? p.x : p.y));  // the exact coordinate
          REQUIRE((ref.exact && ref.nearest == x.nearest && ref.down == x.down));
          REQUIRE(std::signbit(x.nearest) == std::signbit(ref.nearest));
          Int128 num = 0;
          std::uint64_t d = 1;
          internal::Double_coordinate general{0.0, 0.0, false};
          REQUIRE(internal::exact_world_fraction(v, i, k, num, d));
          REQUIRE(internal::fraction_to_double(num < 0, num < 0 ? -static_cast<U128>(num) : static_cast<U128>(num), d,
                                               e, general));
          REQUIRE((general.exact && general.nearest == x.nearest && general.down == x.down));
        }
      }
    }
  }
  CHECK(fast > 15000);
  CHECK(declined > 1000);  // over 53 bits, subnormal, overflowing
}

TEST_CASE("fixed width: doubles to integer triangles from their bits equal the frexp decomposition", "[mesh][fixed_width]") {
  // The reference decomposition: d = f 2^k by frexp, the 53-bit integer
  // f 2^53 by ldexp, trailing zeros stripped.
  auto reference = [](double x, std::int64_t& m, int& e) {
    int k = 0;
    const double f = std::frexp(x, &k);
    m = std::int64_t(std::ldexp(f, 53));
    e = k - 53;
    const int tz = __builtin_ctzll(std::uint64_t(m < 0 ? -m : m));
    m >>= tz, e += tz;
  };
  std::mt19937_64 rng(43);
  std::size_t agreed = 0, refused = 0;
  for (int n = 0; n < 200000; ++n) {
    std::array<double, 6> d;
    // Around a random binade (normal, subnormal, zero, infinities), so that
    // most triangles fit 61 bits and some do not.
    const int base = int(rng() % 2200) - 1100;
    for (double& x : d) {
      switch (rng() % 9) {
        case 0: x = 0.0; break;
        case 1: x = -0.0; break;
        case 2: x = std::numeric_limits<double>::denorm_min() * double(rng() % 1000); break;
        case 3: x = rng() % 50 == 0 ? std::numeric_limits<double>::infinity() : 1.0; break;
        default: x = std::ldexp(double(std::int64_t(rng() >> 11)) * (rng() % 2 ? 1 : -1), base + int(rng() % 8) - 53);
      }
    }
    // What the triangle must be, from the reference decomposition: every
    // value over 2^(smallest exponent), refused when one is not finite or
    // needs more than 60 bits there.
    bool fits = true;
    int emin = 1 << 20;
    std::array<std::int64_t, 6> m{};
    std::array<int, 6> e{};
    for (std::size_t i = 0; i < 6; ++i) {
      if (!std::isfinite(d[i])) fits = false;
      if (d[i] == 0 || !std::isfinite(d[i])) continue;
      reference(d[i], m[i], e[i]);
      std::int64_t bm = 0;
      int be = 0;
      internal::odd_significand_and_exponent(d[i], bm, be);
      REQUIRE(bm == m[i]);
      REQUIRE(be == e[i]);
      emin = std::min(emin, e[i]);
    }
    for (std::size_t i = 0; i < 6; ++i)
      if (m[i] != 0 && 64 - __builtin_clzll(std::uint64_t(m[i] < 0 ? -m[i] : m[i])) + (e[i] - emin) > 60) fits = false;
    internal::Integer_triangle a{};
    const bool fa = internal::to_integer_triangle(d, a);
    REQUIRE(fa == fits);
    if (fa)  // a[i] is m[i] shifted, at most 53 significant bits: exact as a double
      for (std::size_t i = 0; i < 6; ++i) REQUIRE(std::ldexp(double(a[i]), emin) == d[i]);
    fa ? ++agreed : ++refused;
  }
  CHECK(agreed > 20000);
  CHECK(refused > 20000);
}

TEST_CASE("fixed width: rounding candidates ranked in integers in the rationals' order", "[mesh][fixed_width][rounding]") {
  std::mt19937_64 rng(39);
  internal::Double_converter mpfr;
  internal::Candidate_scratch scratch;
  std::vector<internal::Double_pair> in_integers, in_rationals;
  std::size_t ranked = 0, declined = 0, ties = 0;
  // A mesher's frame, the default one, one at 2^-1100 (subnormal
  // candidates) and earcut_eberly6's (a 128-bit origin).
  for (const Mesh_vertices& frame : {Mesh_vertices(Rational(-256), Rational(5) / 8, 9 - grid_bits), Mesh_vertices(),
                                     Mesh_vertices(Rational(0), Rational(0), -1100),
                                     Mesh_vertices(Rational(128), Rational(-16), 5 - grid_bits)}) {
    Mesh_vertices v = frame.empty_copy();
    const bool default_frame = frame.unit_exponent() == 0;
    for (int i = 0; i < 2000; ++i) v.push_grid_units({random_grid_coordinate(rng), random_grid_coordinate(rng)});
    // Halfway between two doubles (world = (2^53 + 1) 2^j in the default
    // frame): equal distances, the nearest (even) double first; with both
    // coordinates so, the two mixed pairs tie too.
    const Rational half = internal::power_of_two(53) + 1;
    for (long j : {-3L, 0L, 7L}) {
      v.push_grid_units({half * internal::power_of_two(j), Rational(1) / 3});
      v.push_grid_units({half * internal::power_of_two(j), half * internal::power_of_two(j + 60)});
      v.push_grid_units({-half, Rational(2) / 5});
    }
    // Fixed-width, but (in the default frame: world = grid units) the two
    // coordinates' ulps 2^184 apart: the rationals decide.
    const std::size_t far_apart = default_frame ? v.size() : v.size() + 1;
    if (default_frame) v.push_grid_units({internal::power_of_two(120) / 3, Rational(1) / (3 * internal::power_of_two(60))});
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto k = internal::vertex_double_coordinates(v, i, mpfr);
      const std::uint8_t free_mask = std::uint8_t((k[0].exact ? 0 : 1) | (k[1].exact ? 0 : 2));
      for (int width = 1; width <= 3; ++width) {
        internal::rank_candidates_in_rationals(v[i], k, free_mask, width, scratch, in_rationals);
        // (Not at 2^-1100: MPFR's nearest there is rounded twice, 53 bits then subnormal.)
        if (frame.unit_exponent() > -1000) REQUIRE(in_rationals.front() == internal::Double_pair{k[0].nearest, k[1].nearest});
        const bool fits = internal::rank_candidates_in_integers(v, i, k, free_mask, width, scratch, in_integers);
        if (i == far_apart) REQUIRE(!fits);
        if (!fits) {
          ++declined;
          continue;
        }
        ++ranked;
        REQUIRE(in_integers == in_rationals);
        // A tie kept in generation order: two candidates at the same exact distance.
        for (std::size_t c = 1; c < in_rationals.size(); ++c) {
          const Rational_point p = v[i];
          auto dist2 = [&](const internal::Double_pair& d) {
            const Rational x = Rational(d[0]) - p.x, y = Rational(d[1]) - p.y;
            return Rational(x * x + y * y);
          };
          const Rational a = dist2(in_rationals[c - 1]), b = dist2(in_rationals[c]);
          REQUIRE(a <= b);
          ties += a == b;
        }
      }
    }
  }
  CHECK(ranked > 5000);
  CHECK(declined > 500);  // GMP points, and the one too far apart
  CHECK(ties > 0);
}
