// The dispatcher (internal/cases/leaf_dispatch.h): any one-edge leaf in any of
// the eight positions of the square, and any two-edge wedge at any corner,
// reaches its family through exact symmetries and comes back as an exact,
// non-obtuse tiling of the leaf's own region. Degenerate positions first:
// endpoints at corners and midpoints, chords through the centre and along the
// diagonals.
#include <nonobtuse/internal/cases/leaf_dispatch.h>
#include <nonobtuse/internal/mesh/mesh_vertices.h>

#include <catch2/catch.hpp>

#include "support/case_tests.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace nonobtuse;
using namespace nonobtuse::internal::cases;

// The cases' number type, where it hides GMP's (support/case_tests.h).
namespace case_tests {

namespace {


bool on_one_side_line(const Point& a, const Point& b) {
  return (a.x == b.x && (a.x == 0 || a.x == 2)) || (a.y == b.y && (a.y == 0 || a.y == 2));
}

std::map<std::string, std::size_t> names;

void check_one_edge(const Point& e1, const Point& e2, int mask) {
  if (e1 == e2 || on_one_side_line(e1, e2)) return;  // not a proper chord
  const One_edge_leaf leaf = one_edge_leaf(e1, e2, mask);
  const Case_result r = triangulate_one_edge(leaf);
  const auto t = check_case(leaf, r);
  INFO("chord " << to_string(e1) << " -> " << to_string(e2) << " mask " << mask << ": " << t.why);
  REQUIRE(t.ok);
  ++names[r.name];
}

}  // namespace

TEST_CASE("dispatch: one-edge chords between all special border points, all midpoint sets, both directions",
          "[cases][dispatch]") {
  // Corners, midpoints, quarter and eighth points, thresholds near them.
  std::vector<Rational> params;
  for (int k = 0; k < 32; ++k) params.push_back(ratio(k, 4));
  for (int k = 0; k < 8; ++k) {
    params.push_back(Rational(k) + ratio(1, 1024));
    params.push_back(Rational(k) + 1 - ratio(1, 1024));
    params.push_back(Rational(k) + ratio(1, 3));
  }
  names.clear();
  for (const Rational& a : params)
    for (const Rational& b : params)
      for (int mask = 0; mask < 16; ++mask) check_one_edge(border_point(a), border_point(b), mask);
  CHECK(names.size() > 40);
}

TEST_CASE("dispatch: random one-edge chords in every position", "[cases][dispatch]") {
  std::mt19937_64 rng(2026);
  auto rnd = [&]() -> Rational {
    if (rng() % 2) return ratio(long(rng() % 8192), 1024);              // dyadic
    const long q = long(rng() % 999983) + 1;
    return Rational(long(rng() % (8 * q))) / Rational(q);               // any rational in [0, 8)
  };
  for (int i = 0; i < 20000; ++i) check_one_edge(border_point(rnd()), border_point(rnd()), int(rng() % 16));
}

TEST_CASE("check_case_in_integers: check_case's verdict and message, in integers where the points allow",
          "[cases][dispatch]") {
  // Chords with dyadic, small odd and large odd denominators (the leaf's
  // common denominator then fits 2^60 or not, both counted), every midpoint
  // set; each case's own triangles (a tiling) and three broken versions: a
  // triangle missing (a gap), one turned clockwise, one vertex moved off
  // its place (a T-junction or overlap). The integer check must say what
  // check_case says, with the same message.
  std::mt19937_64 rng(404);
  auto rnd = [&]() -> Rational {
    switch (rng() % 3) {
      case 0: return ratio(long(rng() % 8192), 1024);  // dyadic
      case 1: {
        const long q = long(rng() % 999) + 1;
        return Rational(long(rng() % (8 * q))) / Rational(q);
      }
      default: {
        const long q = long(rng() % (long(1) << 40)) | 1;  // odd, up to 2^40: the multiple may pass 2^60
        return Rational(long(rng() % std::uint64_t(8 * q))) / Rational(q);
      }
    }
  };
  int integers = 0, rationals = 0, failures = 0;
  auto same = [&](const One_edge_leaf& leaf, const Case_result& r) {
    const Tiling_result want = check_case(leaf, r);
    const Tiling_result got = check_case_in_integers(leaf, r);
    INFO(r.name << ": " << want.why);
    REQUIRE(got.ok == want.ok);
    REQUIRE(got.why == want.why);
    failures += !want.ok;
  };
  for (int i = 0; i < 20000; ++i) {
    const Point e1 = border_point(rnd()), e2 = border_point(rnd());
    if (e1 == e2 || on_one_side_line(e1, e2)) continue;
    const One_edge_leaf leaf = one_edge_leaf(e1, e2, int(rng() % 16));
    Case_result r = triangulate_one_edge(leaf);
#ifndef NONOBTUSE_CASES_USE_MPQ
    nonobtuse::internal::Common_denominator common;
    bool fits = true;
    for (const auto& t : r.triangles)
      for (const Point& p : t.v) fits = common.add(p) && fits;
    for (const auto& b : region_boundary(leaf)) fits = common.add(b.a) && common.add(b.b) && fits;
    (fits ? integers : rationals) += 1;
#endif
    same(leaf, r);
    if (r.triangles.size() > 1) {
      Case_result gap = r;
      gap.triangles.erase(gap.triangles.begin() + long(rng() % gap.triangles.size()));
      same(leaf, gap);
    }
    Case_result turned = r;
    std::swap(turned.triangles[0].v[1], turned.triangles[0].v[2]);
    same(leaf, turned);
    Case_result moved = r;
    Point& v = moved.triangles[rng() % moved.triangles.size()].v[rng() % 3];
    v = Point{v.x + ratio(1, 1 << 20), v.y};
    same(leaf, moved);
  }
#ifndef NONOBTUSE_CASES_USE_MPQ
  CHECK(integers > 10000);
  CHECK(rationals > 500);  // the rational check is taken where the multiple does not fit
#endif
  CHECK(failures > 20000);
}

TEST_CASE("restrict_midpoints: the chord scaled to integers once gives each midpoint's own orientation test",
          "[cases][dispatch]") {
  // The reference is the test restrict_midpoints made before: orientation on
  // the frame points for each midpoint. Chords with dyadic, odd and large
  // odd denominators (the common one then passes 2^60: the per-test path),
  // through midpoints and corners too, every mask.
  std::mt19937_64 rng(12);
  auto rnd = [&]() -> Rational {
    switch (rng() % 4) {
      case 0: return ratio(long(rng() % 32), 4);  // corners, midpoints, quarters
      case 1: return ratio(long(rng() % 8192), 1024);
      case 2: {
        const long q = long(rng() % 999) + 1;
        return Rational(long(rng() % (8 * q))) / Rational(q);
      }
      default: {
        const long q = long(rng() % (long(1) << 40)) | 1;
        return Rational(long(rng() % std::uint64_t(8 * q))) / Rational(q);
      }
    }
  };
  int cleared = 0, kept = 0;
  for (int i = 0; i < 100000; ++i) {
    One_edge_leaf leaf;
    leaf.e1 = border_point(rnd());
    leaf.e2 = border_point(rnd());
    if (leaf.e1 == leaf.e2) continue;
    const int mask = int(rng() % 16);
    for (int k = 0; k < 4; ++k) leaf.midpoint[std::size_t(k)] = (mask >> k) & 1;
    std::array<bool, 4> want = leaf.midpoint;
    for (int k = 0; k < 4; ++k) {
      const Point m = midpoint(k);
      if (m == leaf.e1 || m == leaf.e2 || internal::orientation(leaf.e1, leaf.e2, m) < 0) want[std::size_t(k)] = false;
    }
    const std::array<bool, 4> given = leaf.midpoint;
    restrict_midpoints(leaf);
    INFO("chord " << to_string(leaf.e1) << " -> " << to_string(leaf.e2) << " mask " << mask);
    REQUIRE(leaf.midpoint == want);
    for (int k = 0; k < 4; ++k)
      if (given[std::size_t(k)]) (want[std::size_t(k)] ? kept : cleared) += 1;
  }
  CHECK(cleared > 20000);
  CHECK(kept > 20000);
}

TEST_CASE("Common_denominator: scaled points give the rational points' orientations and angle classes",
          "[cases][dispatch]") {
  // Triples of points whose coordinates have denominators up to the bound
  // (products of powers of two and odd factors whose multiple stays below
  // 2^60, and some beyond it), values in [-2, 2].
#ifndef NONOBTUSE_CASES_USE_MPQ
  using nonobtuse::internal::Common_denominator;
  using nonobtuse::internal::Scaled_point;
  std::mt19937_64 rng(61);
  int scaled = 0, declined = 0;
  for (int i = 0; i < 100000; ++i) {
    const std::int64_t dens[3] = {std::int64_t(1) << (rng() % 59), std::int64_t(rng() % (std::uint64_t(1) << 30)) | 1,
                                  (std::int64_t(rng() % 1000) | 1) << (rng() % 20)};
    auto coordinate = [&]() {
      const std::int64_t d = dens[rng() % 3];
      // |n| <= 2 d: the value lies in [-2, 2]
      const std::int64_t n = std::int64_t(rng() % (2 * std::uint64_t(d) + 1)) * ((rng() & 1) ? 1 : -1);
      return Rational::fraction(n, d);
    };
    std::array<Point, 3> p;
    for (Point& q : p) q = Point{coordinate(), coordinate()};
    if (i % 4 == 0) p[2] = Point{p[0].x + (p[1].y - p[0].y), p[0].y - (p[1].x - p[0].x)};  // a right angle at p0
    if (i % 7 == 0) p[2] = p[1];                                                        // degenerate
    Common_denominator common;
    bool fits = true;
    for (const Point& q : p) fits = common.add(q) && fits;
    std::array<Scaled_point, 3> s;
    if (fits) fits = common.scale(p[0], s[0]) && common.scale(p[1], s[1]) && common.scale(p[2], s[2]);
    if (!fits) {
      ++declined;
      continue;
    }
    ++scaled;
    REQUIRE(nonobtuse::internal::orientation(s[0], s[1], s[2]) == internal::orientation(p[0], p[1], p[2]));
    for (int k = 0; k < 3; ++k)
      REQUIRE(nonobtuse::internal::angle_kind(s[std::size_t(k)], s[std::size_t((k + 1) % 3)], s[std::size_t((k + 2) % 3)]) ==
              internal::angle_kind(p[std::size_t(k)], p[std::size_t((k + 1) % 3)], p[std::size_t((k + 2) % 3)]));
    REQUIRE((s[1] == s[2]) == (p[1] == p[2]));
  }
  CHECK(scaled > 30000);
  CHECK(declined > 10000);
#endif
}

TEST_CASE("dispatch: two-edge wedges at every corner, with many side points", "[cases][dispatch][two-edge]") {
  std::mt19937_64 rng(7);
  std::size_t checked = 0;
  const Point corners[4] = {c1(), c4(), c3(), c2()};
  for (int i = 0; i < 3000; ++i) {
    const Point v = corners[rng() % 4];
    // Two exit points on the sides not through v, forming an acute wedge.
    auto exit_point = [&]() {
      for (;;) {
        const Point p = border_point(ratio(long(rng() % 8192), 1024));
        if (!on_one_side_line(v, p) && p != v) return p;
      }
    };
    Point p = exit_point(), q = exit_point();
    if (p == q) continue;
    // Domain = counter-clockwise wedge from v->q to v->p; must be acute.
    if (internal::orientation(v, q, p) <= 0) std::swap(p, q);
    if (internal::orientation(v, q, p) <= 0) continue;
    if (internal::dot(v, q, p) <= 0) continue;
    // Required side points strictly inside the border stretch from q to p.
    std::vector<Point> border;
    const int count = int(rng() % 12);
    for (int k = 0; k < count; ++k) {
      const Point b = border_point(ratio(long(rng() % (8 << 12)), 1 << 12));
      if (b != p && b != q && internal::orientation(v, q, b) >= 0 && internal::orientation(v, b, p) >= 0 && !is_frame_corner(b))
        border.push_back(b);
    }
    std::sort(border.begin(), border.end(), internal::Point_less());
    border.erase(std::unique(border.begin(), border.end()), border.end());
    const Case_result r = triangulate_two_edge_frame(v, q, p, border);
    std::vector<Boundary_segment> b;
    b.push_back({v, q, true});
    border_stretch(q, p, border, b);
    b.push_back({p, v, true});
    for (const auto& t : r.triangles) REQUIRE(internal::check_triangle(t) == internal::Triangle_verdict::ok);
    const auto t = internal::check_tiling(r.triangles, b);
    INFO("wedge at " << to_string(v) << " to " << to_string(q) << ", " << to_string(p) << " with " << border.size()
                     << " side points: " << t.why);
    REQUIRE(t.ok);
    ++checked;
  }
  CHECK(checked > 500);
}

namespace {

/// A cell at a random level up to the deepest, anywhere on the 62-bit grid.
Cell random_cell(std::mt19937_64& g) {
  Cell c;
  c.level = int(g() % std::uint64_t(nonobtuse::grid_bits));
  const std::uint64_t cells = std::uint64_t(1) << c.level;
  c.ix = std::int64_t(g() % cells);
  c.iy = std::int64_t(g() % cells);
  return c;
}

}  // namespace

TEST_CASE("Leaf_mapper::chord: Quadtree_2's clipped edge mapped into the frame, the same exact points",
          "[cases][dispatch]") {
  // The chord is computed from the grid integers in 128 bits; the reference
  // is the GMP route (clip_parameters, point_at, to_frame). Cells at every
  // level up to the deepest, edges from inside the cell (corners and sides
  // included) to anywhere on the 62-bit grid, axis-parallel ones included.
  using nonobtuse::grid_bits;
  std::mt19937_64 g(91);
  const std::int64_t top = std::int64_t(1) << grid_bits;
  int tested = 0;
  for (int i = 0; i < 20000; ++i) {
    const Cell c = random_cell(g);
    const std::uint64_t span = std::uint64_t(c.size()) + 1;
    Grid_point p{c.xmin() + std::int64_t(g() % span), c.ymin() + std::int64_t(g() % span)};
    if (i % 7 == 0) p = c.corner(i % 4);
    Grid_point q{std::int64_t(g() % std::uint64_t(top + 1)), std::int64_t(g() % std::uint64_t(top + 1))};
    if (i % 13 == 0) q = {p.x + (c.xmax() - p.x) / 3, p.y + (c.ymax() - p.y) / 5};  // short, inside
    if (i % 5 == 0) q.x = p.x;
    if (i % 11 == 0) q.y = p.y;
    if (p == q) continue;
    if (g() & 1) std::swap(p, q);
    nonobtuse::Rational t0, t1;
    REQUIRE(nonobtuse::internal::clip_parameters(c, p, q, t0, t1));
    const Leaf_mapper map(c);
    const auto chord = map.chord(p, q);
    REQUIRE(chord.first == map.to_frame(nonobtuse::internal::point_at(p, q, t0)));
    REQUIRE(chord.second == map.to_frame(nonobtuse::internal::point_at(p, q, t1)));
    ++tested;
  }
  CHECK(tested > 19000);
}

TEST_CASE("Leaf_mapper::frame_coordinate: n / (b 2^k) in lowest terms without a 128-bit gcd, as fraction128",
          "[cases][dispatch]") {
  // Every bound of its comment is reached: |n| up to 2^125 - 1, b up to
  // 2^62, k up to 61; b odd, a power of two, or with both parts; n sharing
  // odd factors and powers of two with b (so that the cancellation is
  // exercised), and n = 0. The fast path gives a small value exactly when
  // the lowest terms fit two int64 words; otherwise fraction128 makes it
  // (big): both are counted.
  using nonobtuse::internal::Small_rational;
  using I128 = __int128;
  std::mt19937_64 g(23);
  auto bits = [&](unsigned n) {  // a random value below 2^n (n <= 125)
    unsigned __int128 v = (static_cast<unsigned __int128>(g()) << 64) | g();
    return n == 0 ? I128(0) : I128(v >> (128 - n));
  };
  int small = 0, big = 0, cancelled = 0;
  for (int i = 0; i < 200000; ++i) {
    const unsigned k = unsigned(g() % 62);
    std::uint64_t b = 1;
    switch (g() % 5) {
      case 0: b = std::uint64_t(1) << (g() % 63); break;                      // a power of two, up to 2^62
      case 1: b = (std::uint64_t(bits(62)) | 1); break;                        // odd
      case 2: b = std::uint64_t(1) + std::uint64_t(bits(unsigned(1 + g() % 62))); break;  // any size
      case 3: b = std::uint64_t(1) << 62; break;                              // the largest
      default: b = std::uint64_t(3 + 2 * (g() % 50)) << (g() % 20); break;    // small odd part, shifted
    }
    I128 n = bits(unsigned(g() % 126));
    if (i % 3 == 0) n = (n >> 64) * I128(b >> __builtin_ctzll(b));  // shares b's odd part
    if (i % 5 == 0) {  // trailing zeros (n >= 0 here, so the shifts stay in range)
      const unsigned s = unsigned(g() % 70);
      n = n >> s << s;
    }
    if (i % 17 == 0) n = (I128(1) << 125) - 1;                       // the largest
    if (i % 19 == 0) n = 0;
    if (g() & 1) n = -n;
    const Small_rational got = Leaf_mapper::frame_coordinate(n, b, k);
    const Small_rational want = Small_rational::fraction128(n, I128(b) * (I128(1) << k));
    INFO("n / (b 2^k) with b = " << b << ", k = " << k);
    REQUIRE(got == want);
    REQUIRE(got.to_mpq() == want.to_mpq());
    REQUIRE(got.is_small() == want.is_small());  // the representation is canonical: small iff it fits
    if (got.is_small()) {
      ++small;
      cancelled += I128(got.small_den()) != (I128(b) << k) || I128(got.small_num()) != n;
    } else {
      ++big;
    }
  }
  CHECK(small > 50000);
  CHECK(big > 20000);      // the fallback is taken
  CHECK(cancelled > 20000);  // and common factors are cancelled on the fast path
}

TEST_CASE("Leaf_mapper::to_grid_fixed_width: to_grid's point in the mesh's fixed-width form, without GMP",
          "[cases][dispatch]") {
  // The reference is the GMP route the mesher took before: to_grid, then
  // Mesh_vertices::to_fixed_width. Frame values: small ones with dyadic,
  // odd and mixed denominators up to 2^63 - 1, numerators up to 2^63 - 1,
  // chord endpoints (big: denominators up to 2^125), at every cell level.
  using nonobtuse::grid_bits;
  std::mt19937_64 g(17);
  const std::int64_t top = std::int64_t(1) << grid_bits;
  const std::int64_t max64 = std::numeric_limits<std::int64_t>::max();
  int fast = 0, big_fast = 0, fallback = 0;
  auto same_as_reference = [&](const Leaf_mapper& map, const Point& f, bool must_fit) {
    Int128 nx = 0, ny = 0;
    std::uint64_t dx = 0, dy = 0;
    const bool ok = map.to_grid_fixed_width(f, nx, dx, ny, dy);
    const Point r = map.to_grid(f);
    Int128 rnx = 0, rny = 0;
    std::uint64_t rdx = 0, rdy = 0;
    const bool rx = Mesh_vertices::to_fixed_width(r.x.to_mpq(), rnx, rdx);
    const bool ry = Mesh_vertices::to_fixed_width(r.y.to_mpq(), rny, rdy);
    INFO("frame point " << to_string(f) << ", grid point " << to_string(r));
    if (ok) {
      REQUIRE((rx && ry));
      REQUIRE((nx == rnx && dx == rdx && ny == rny && dy == rdy));
      ++fast;
      big_fast += !f.x.is_small() || !f.y.is_small();
    } else {
      // Declined only past the bounds of its comment: never for a small value.
      REQUIRE(!must_fit);
      ++fallback;
    }
  };
  auto random_small = [&]() {
    std::int64_t d = 1;
    switch (g() % 4) {
      case 0: d = std::int64_t(1) << (g() % 63); break;                                  // dyadic
      case 1: d = std::int64_t(g() % std::uint64_t(max64)) | 1; break;                    // odd
      case 2: d = std::int64_t(1 + g() % std::uint64_t(max64)); break;                    // any
      default: d = max64; break;
    }
    std::int64_t n = std::int64_t(g() % std::uint64_t(max64));
    if (g() % 3 == 0) n = max64;
    if (g() % 8 == 0) n = std::int64_t(g() % 5);
    if (g() & 1) n = -n;
    return Rational::fraction(n, d);
  };
  for (int i = 0; i < 20000; ++i) {
    const Cell c = random_cell(g);
    const Leaf_mapper map(c);
    same_as_reference(map, Point{random_small(), random_small()}, true);
    // A denominator beyond 64 bits that no power of two cancels: declined.
    same_as_reference(map, Point{random_small(), Rational::fraction128(1, (__int128(1) << 100) + 7)}, false);
    // A chord endpoint: the frame values of an input edge through the cell.
    const std::uint64_t span = std::uint64_t(c.size()) + 1;
    const Grid_point p{c.xmin() + std::int64_t(g() % span), c.ymin() + std::int64_t(g() % span)};
    const Grid_point q{std::int64_t(g() % std::uint64_t(top + 1)), std::int64_t(g() % std::uint64_t(top + 1))};
    if (p == q) continue;
    const auto chord = map.chord(p, q);
    same_as_reference(map, chord.first, false);
    same_as_reference(map, chord.second, false);
  }
  CHECK(fast > 30000);
  CHECK(big_fast > 1000);  // the two-limb path is exercised
  CHECK(fallback > 0);     // and so is the way back to GMP
}

TEST_CASE("interior patterns: their distinct vertices, in order of first use, give back their triangles",
          "[cases][interior]") {
  for (unsigned m = 0; m < 16; ++m) {
    const Interior_pattern& pat = interior_pattern(m);
    INFO("pattern " << m << " " << pat.name);
    REQUIRE(pat.corners.size() == pat.triangles.size());
    REQUIRE(pat.vertices.size() <= 9);
    std::vector<std::array<int, 2>> met;  // first use, as a leaf loop numbers them
    for (std::size_t t = 0; t < pat.triangles.size(); ++t)
      for (std::size_t i = 0; i < 3; ++i) {
        REQUIRE(pat.corners[t][i] < pat.vertices.size());
        REQUIRE(pat.vertices[pat.corners[t][i]] == pat.triangles[t][i]);
        if (std::find(met.begin(), met.end(), pat.triangles[t][i]) == met.end()) met.push_back(pat.triangles[t][i]);
      }
    REQUIRE(met == pat.vertices);
    // 4 corners, the pattern's midpoints, and the centre when it is used.
    const std::size_t mids = std::size_t(__builtin_popcount(m));
    const bool centre = std::find(met.begin(), met.end(), std::array<int, 2>{{1, 1}}) != met.end();
    CHECK(pat.vertices.size() == 4 + mids + (centre ? 1 : 0));
  }
}

TEST_CASE("border_stretch: the segments of the order of border_param, from sides and coordinates",
          "[cases][canonical]") {
  // The reference sorts by border_param sums, as border_stretch did; points
  // are corners, midpoints, dyadics and large rationals on every side.
  auto reference = [](const Point& a, const Point& b, const std::vector<Point>& extra) {
    const Rational ta = border_param(a);
    Rational tb = border_param(b);
    if (tb <= ta) tb += 8;
    std::vector<std::pair<Rational, Point>> pts;
    auto add = [&](const Point& p) {
      Rational t = border_param(p);
      if (t <= ta) t += 8;
      if (t < tb) pts.push_back({t, p});
    };
    for (const Point& c : {c1(), c4(), c3(), c2()}) add(c);
    for (const Point& p : extra) add(p);
    std::sort(pts.begin(), pts.end(), [](const auto& u, const auto& v) { return u.first < v.first; });
    pts.erase(std::unique(pts.begin(), pts.end(), [](const auto& u, const auto& v) { return u.first == v.first; }),
              pts.end());
    std::vector<Boundary_segment> out;
    Point at = a;
    for (const auto& tp : pts) {
      out.push_back({at, tp.second, false});
      at = tp.second;
    }
    out.push_back({at, b, false});
    return out;
  };
  std::mt19937_64 g(5);
  auto random_place = [&]() {
    switch (g() % 4) {
      case 0: return Rational(std::int64_t(g() % 8));                   // corners and midpoints
      case 1: return Rational::fraction(std::int64_t(g() % 64), 8);     // dyadic
      case 2: return ratio(long(g() % 8000), 1000);                       // odd denominators
      default:  // a large rational in [0, 8)
        return Rational::fraction128(__int128(g() % 8) * ((__int128(1) << 100) + 7) + __int128(g()),
                                     (__int128(1) << 100) + 7);
    }
  };
  for (int i = 0; i < 5000; ++i) {
    const Point a = border_point(random_place()), b = i % 9 == 0 ? a : border_point(random_place());
    std::vector<Point> extra;
    for (int k = int(g() % 6); k > 0; --k) extra.push_back(border_point(random_place()));
    if (i % 4 == 0 && !extra.empty()) extra.push_back(extra.front());  // a repeated point
    std::vector<Boundary_segment> got;
    border_stretch(a, b, extra, got);
    const std::vector<Boundary_segment> want = reference(a, b, extra);
    INFO("from " << to_string(a) << " to " << to_string(b));
    REQUIRE(got.size() == want.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      REQUIRE(got[k].a == want[k].a);
      REQUIRE(got[k].b == want[k].b);
      REQUIRE(got[k].may_subdivide == want[k].may_subdivide);
    }
  }
}

namespace {

/// The eight symmetries of the square.
std::vector<Square_symmetry> all_symmetries() {
  std::vector<Square_symmetry> out;
  for (int k = 0; k < 4; ++k) {
    out.push_back(Square_symmetry::rotation(k));
    out.push_back(Square_symmetry::diagonal_reflection().after(Square_symmetry::rotation(k)));
  }
  return out;
}

/// How many of the eight positions of `leaf` the dispatcher sends to case
/// `name`; every position must pass the exact check.
int positions_reaching(const One_edge_leaf& leaf, const std::string& name) {
  int reached = 0;
  for (const Square_symmetry& s : all_symmetries()) {
    const One_edge_leaf l = s(leaf);
    INFO("chord " << to_string(l.e1) << " -> " << to_string(l.e2));
    const Case_result r = triangulate_one_edge(l);
    reached += r.name == name;
    const auto t = check_case(l, r);
    INFO(t.why);
    CHECK(t.ok);
  }
  return reached;
}

/// An adjacent-sides example with the chord's coordinates exchanged
/// ((0, y) -> (x, 0) becomes (0, x) -> (y, 0)) and the same midpoints: the
/// same case on the other side of the diagonal.
One_edge_leaf exchanged(const One_edge_leaf& l) {
  return One_edge_leaf{pt(l.e2.y, l.e2.x), pt(l.e1.y, l.e1.x), l.midpoint};
}

/// Every entry of a one-edge table is selected by its family's entry
/// function on its example, and reached by the dispatcher under its own name
/// in the four rotations (eight for a case symmetric in the diagonal) of its
/// example. The dispatcher's reflection makes |c1 e1| <= |c1 e2|, so an
/// example the family takes with |c1 e1| > |c1 e2| (AR-1.1, AR'-1.1,
/// AR'-1.2) reaches the case with its coordinates exchanged.
template <class Table>
void require_every_entry_reached(const Table& table, Case_result (*family)(const One_edge_leaf&),
                                 std::set<std::string>& all) {
  for (const auto& e : table) {
    INFO("case " << e.name);
    CHECK(all.insert(e.name).second);  // names are unique over all families
    CHECK(std::string(e.lemma).size() > 0);
    CHECK(family(e.example()).name == e.name);
    int reached = positions_reaching(e.example(), e.name);
    if (reached == 0) reached = positions_reaching(exchanged(e.example()), e.name);
    CHECK((reached == 4 || reached == 8));
  }
}

}  // namespace

TEST_CASE("registry: every case of every table is reached by its example, in every position, under its own name",
          "[cases][dispatch][registry]") {
  std::set<std::string> all;
  for (const auto& e : interior_cases()) {
    INFO("case " << e.name);
    CHECK(all.insert(e.name).second);
    for (const Square_symmetry& s : all_symmetries()) {  // names up to symmetry: all eight
      const std::array<bool, 4> m = s(e.example());
      const Case_result r = triangulate_interior(m);
      CHECK(r.name == e.name);
      CHECK(check_interior_piece(m, r).empty());
    }
  }
  require_every_entry_reached(BL_cases(), triangulate_BL, all);
  require_every_entry_reached(BR_cases(), triangulate_BR, all);
  require_every_entry_reached(AR_cases(), triangulate_AR, all);
  require_every_entry_reached(opposite_cases(), triangulate_opposite, all);
  // Two edges: the wedge at each corner of the square, through the frame map.
  for (const auto& e : two_edge_cases()) {
    INFO("case " << e.name);
    CHECK(all.insert(e.name).second);
    const Two_edge_leaf l = e.example();
    for (int k = 0; k < 4; ++k) {
      const Square_symmetry s = Square_symmetry::rotation(k);
      std::vector<Point> border;
      for (const Point& p : l.side_points) border.push_back(s(p));
      const Case_result r = triangulate_two_edge_frame(s(c2()), s(l.e1), s(l.e2), border);
      CHECK(r.name == e.name);
    }
    CHECK(check_case(l, triangulate_two_edge(l)).ok);
  }
  CHECK(all.size() == 73);  // 6 + 28 + 12 + 8 + 15 + 4: the count doc/cases.md gives
}

TEST_CASE("registry: a midpoint key no entry takes is an internal error, not a wrong case", "[cases][registry]") {
  // The two-edge table has no entry for the other-side key.
  const Two_edge_leaf l = two_edge_cases()[0].example();
  CHECK_THROWS_AS(select_case(two_edge_cases(), other_side, two_edge_frame(l, false, Apex_fill::graded), "two-edge"),
                  nonobtuse::Error);
  // Nor can a case run on a leaf of the other key, or under a name no entry has.
  CHECK_THROWS_AS(two_edge_case("5.5.2*", l), nonobtuse::Error);
  CHECK_THROWS_AS(construct_named(BR_cases(), "BR-9", Adjacent_chord{l.e1, l.e2}), nonobtuse::Error);
  CHECK(key_text(key_m1 | key_m4) == "{m1, m4}");
  CHECK(key_text(other_side | key_m4) == "' {m4}");
}

}  // namespace case_tests
