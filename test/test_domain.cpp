// Polygonal_domain_2 and its preparation (internal/input/prepare_domain.h,
// grid_frame.h): the root rule, exact dyadic input, the depth limit, snapping
// and its report, orientation normalisation and the edge list, every
// constructor, the named errors, and 300 random domains. Every expected value
// below is exact (Rational or integer grid units); no floating point decides
// any assertion.
#include <nonobtuse/Errors.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/internal/input/grid_frame.h>
#include <nonobtuse/internal/kernel_traits.h>
#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/io/read_poly.h>
#include <nonobtuse/io/read_wkt.h>

#include "support/random_domains.h"

#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Simple_cartesian.h>

#include <gmpxx.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using nonobtuse::Depth_limit_error;
using nonobtuse::Domain_error;
using nonobtuse::Domain_options;
using nonobtuse::Grid_domain;
using nonobtuse::Grid_frame;
using nonobtuse::Grid_point;
using nonobtuse::Grid_ring;
using nonobtuse::Rational;
using nonobtuse::Rational_point;
using nonobtuse::Raw_domain;
using nonobtuse::Raw_ring;
using nonobtuse::grid_bits;
using Role = Raw_ring::Role;
using Epeck = CGAL::Epeck;
using Domain = nonobtuse::Polygonal_domain_2<Epeck>;

// The kernel check of Polygonal_domain_2 is a static_assert (an inexact kernel
// does not compile); what it tests is checked here at compile time.
static_assert(!nonobtuse::internal::Is_exact_field<double>::value, "double is not an exact field");
static_assert(!nonobtuse::internal::Is_exact_field<float>::value, "float is not an exact field");
static_assert(!nonobtuse::internal::Is_exact_field<CGAL::Epick::FT>::value, "Epick::FT is not an exact field");
static_assert(!nonobtuse::internal::Is_exact_field<int>::value, "int is not a field");
static_assert(nonobtuse::internal::Is_exact_field<CGAL::Epeck::FT>::value, "Epeck::FT is an exact field");
static_assert(nonobtuse::internal::Is_exact_field<CGAL::Gmpq>::value, "Gmpq is an exact field");
static_assert(nonobtuse::internal::Is_exact_field<nonobtuse::Rational>::value, "mpq_class is an exact field");

namespace {

// ---------------------------------------------------------------- helpers ---

Rational R(long n, long d = 1) { return nonobtuse::ratio(n, d); }

/// 2^e, computed independently of the library (repeated doubling/halving).
Rational two_to(long e) {
  Rational r(1);
  for (long k = 0; k < e; ++k) r *= 2;
  for (long k = 0; k > e; --k) r /= 2;
  return r;
}

Rational_point P(const Rational& x, const Rational& y) { return {x, y}; }

Raw_ring make_ring(std::vector<Rational_point> pts, Role role = Role::unknown, int polygon = -1,
                   const std::string& prefix = "v") {
  Raw_ring r;
  r.points = std::move(pts);
  r.role = role;
  r.polygon = polygon;
  for (std::size_t i = 0; i < r.points.size(); ++i) r.labels.push_back(prefix + std::to_string(i));
  return r;
}

Raw_domain make_domain(std::vector<Raw_ring> rings) {
  Raw_domain d;
  d.rings = std::move(rings);
  return d;
}

std::vector<Rational_point> box(const Rational& x0, const Rational& y0, const Rational& x1, const Rational& y1,
                                bool ccw = true) {
  std::vector<Rational_point> r{P(x0, y0), P(x1, y0), P(x1, y1), P(x0, y1)};
  if (!ccw) std::reverse(r.begin(), r.end());
  return r;
}

bool is_integer(const Rational& r) { return r.get_den() == 1; }

Rational floor_of(const Rational& r) {
  mpz_class q;
  mpz_fdiv_q(q.get_mpz_t(), r.get_num_mpz_t(), r.get_den_mpz_t());
  return Rational(q);
}

Rational abs_of(const Rational& r) { return r < 0 ? Rational(-r) : r; }

Rational G(std::int64_t v) { return Rational(static_cast<long>(v)); }

/// Twice the signed area of a grid ring, exact.
Rational grid_area2(const std::vector<Grid_point>& ring) {
  Rational a(0);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Grid_point p = ring[i], q = ring[(i + 1) % ring.size()];
    a += G(p.x) * G(q.y) - G(p.y) * G(q.x);
  }
  return a;
}

template <class Point>
int kernel_ring_orientation(const std::vector<Point>& ring) {
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  CGAL::Polygon_2<K> poly(ring.begin(), ring.end());
  const CGAL::Sign s = CGAL::sign(poly.area());
  return s == CGAL::POSITIVE ? 1 : s == CGAL::NEGATIVE ? -1 : 0;
}

/// The reference root rule, written from the comment in grid_frame.h.
struct Root {
  Rational x0, y0;
  long e;
};
Root reference_root(const std::vector<Rational_point>& pts) {
  Rational xmin = pts[0].x, xmax = pts[0].x, ymin = pts[0].y, ymax = pts[0].y;
  for (const Rational_point& p : pts) {
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  const Rational w = xmax - xmin, h = ymax - ymin;
  const Rational E = w > h ? w : h;
  long j = 0;
  while (two_to(j) < E) ++j;
  while (two_to(j - 1) >= E) --j;
  const Rational s = two_to(j);
  const Rational cx = floor_of(xmin / s) * s, cy = floor_of(ymin / s) * s;
  if (cx + s >= xmax && cy + s >= ymax) return {cx, cy, j};
  return {cx, cy, j + 1};
}

/// Grid point of an exact world point in `f`; REQUIREs that it is one.
Grid_point expected_grid(const Grid_frame& f, const Rational_point& p) {
  const Rational gx = (p.x - f.x0()) / f.side() * two_to(grid_bits);
  const Rational gy = (p.y - f.y0()) / f.side() * two_to(grid_bits);
  REQUIRE(is_integer(gx));
  REQUIRE(is_integer(gy));
  return {std::int64_t(gx.get_num().get_si()), std::int64_t(gy.get_num().get_si())};
}

/// Runs f, requires it to throw exactly E (not another nonobtuse error), returns the message.
template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    FAIL("threw the wrong exception type: " << e.what());
  }
  FAIL("did not throw");
  return {};
}

Raw_domain poly_from_string(const std::string& text) {
  std::istringstream is(text);
  return nonobtuse::read_poly(is, "<string>");
}
Raw_domain wkt_from_string(const std::string& text) {
  std::istringstream is(text);
  return nonobtuse::read_wkt(is, "<string>");
}

// ---- exact point-in-domain brute force, in grid units -----------------------

bool on_grid_ring(const Rational& px, const Rational& py, const std::vector<Grid_point>& ring) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Grid_point a = ring[i], b = ring[(i + 1) % ring.size()];
    const Rational cross = (G(b.x) - G(a.x)) * (py - G(a.y)) - (G(b.y) - G(a.y)) * (px - G(a.x));
    if (cross == 0 && std::min(G(a.x), G(b.x)) <= px && px <= std::max(G(a.x), G(b.x)) &&
        std::min(G(a.y), G(b.y)) <= py && py <= std::max(G(a.y), G(b.y)))
      return true;
  }
  return false;
}

/// Crossing number with an explicit crossing abscissa (independent of the library's test).
bool inside_grid_ring(const Rational& px, const Rational& py, const std::vector<Grid_point>& ring) {
  bool in = false;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Grid_point a = ring[i], b = ring[(i + 1) % ring.size()];
    const Rational ay = G(a.y), by = G(b.y);
    if ((ay > py) != (by > py)) {
      const Rational xc = G(a.x) + (py - ay) * (G(b.x) - G(a.x)) / (by - ay);
      if (xc > px) in = !in;
    }
  }
  return in;
}

/// 1 inside the domain, 0 outside, -1 on the boundary.
int in_domain(const Rational& px, const Rational& py, const Grid_domain& g) {
  int count = 0;
  for (const Grid_ring& r : g.rings) {
    if (on_grid_ring(px, py, r.points)) return -1;
    count += inside_grid_ring(px, py, r.points);
  }
  return count % 2;
}

/// The edge list matches the rings, and every edge has the domain on its left:
/// the midpoint moved by a tiny left normal is inside, by a right normal outside.
void check_edges(const Grid_domain& g) {
  std::size_t total = 0;
  for (const Grid_ring& r : g.rings) total += r.points.size();
  REQUIRE(g.edges.size() == total);
  const Rational eps = two_to(-30);
  for (std::size_t k = 0; k < g.rings.size(); ++k) {
    const Grid_ring& r = g.rings[k];
    const std::size_t n = r.points.size();
    REQUIRE(r.labels.size() == n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t e = r.first_edge + i;
      REQUIRE(e < g.edges.size());
      const nonobtuse::Grid_edge& E = g.edges[e];
      CHECK(E.source == r.points[i]);
      CHECK(E.target == r.points[(i + 1) % n]);
      CHECK(std::size_t(E.ring) == k);
      CHECK(std::size_t(E.index) == i);
      CHECK(g.edges[g.next_edge(e)].source == E.target);
      CHECK(g.edges[g.previous_edge(e)].target == E.source);
      CHECK(g.source_label(e) == r.labels[i]);
      CHECK(g.target_label(e) == r.labels[(i + 1) % n]);
      const Rational mx = (G(E.source.x) + G(E.target.x)) / 2, my = (G(E.source.y) + G(E.target.y)) / 2;
      const Rational dx = G(E.target.x) - G(E.source.x), dy = G(E.target.y) - G(E.source.y);
      const Rational lx = mx - dy * eps, ly = my + dx * eps;
      const Rational rx = mx + dy * eps, ry = my - dx * eps;
      INFO("ring " << k << " edge " << i << " from " << r.labels[i]);
      CHECK(in_domain(lx, ly, g) == 1);
      CHECK(in_domain(rx, ry, g) == 0);
    }
  }
}

/// Outer rings CCW, holes CW, in grid() and in polygons(); polygons() matches grid().
template <class D>
void check_orientation(const D& d) {
  const Grid_domain& g = d.grid();
  for (const Grid_ring& r : g.rings) {
    INFO("ring starting at " << r.labels[0] << (r.is_hole ? " (hole)" : " (outer)"));
    if (r.is_hole) CHECK(grid_area2(r.points) < 0);
    else CHECK(grid_area2(r.points) > 0);
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      const std::size_t n = r.points.size();
      CHECK(nonobtuse::orientation(r.points[i], r.points[(i + 1) % n], r.points[(i + 2) % n]) >= -1);
    }
  }
  std::size_t holes = 0;
  for (const auto& p : d.polygons()) {
    CHECK(kernel_ring_orientation(p.outer) == 1);
    for (const auto& h : p.holes) CHECK(kernel_ring_orientation(h) == -1);
    holes += p.holes.size();
  }
  std::size_t grid_holes = 0;
  for (const Grid_ring& r : g.rings) grid_holes += r.is_hole;
  CHECK(holes == grid_holes);
  CHECK(d.polygons().size() == g.rings.size() - grid_holes);
  // polygons()[p] holds grid ring points: the outer ring, then the holes in ring order.
  std::vector<std::size_t> next_hole(d.polygons().size(), 0);
  for (const Grid_ring& r : g.rings) {
    REQUIRE(r.polygon >= 0);
    REQUIRE(std::size_t(r.polygon) < d.polygons().size());
    const auto& poly = d.polygons()[std::size_t(r.polygon)];
    std::size_t h = 0;
    if (r.is_hole) {
      h = next_hole[std::size_t(r.polygon)]++;
      REQUIRE(h < poly.holes.size());
    }
    const auto& ring = r.is_hole ? poly.holes[h] : poly.outer;
    REQUIRE(ring.size() == r.points.size());
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Rational_point kpt{nonobtuse::internal::to_rational(ring[i].x()), nonobtuse::internal::to_rational(ring[i].y())};
      CHECK(kpt == d.frame().world(r.points[i]));
    }
  }
}

/// b is a as a cyclic sequence, in the same or the reversed direction.
template <class T>
bool same_cycle_any_direction(const std::vector<T>& a, std::vector<T> b) {
  if (a.size() != b.size()) return false;
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t s = 0; s < b.size(); ++s) {
      bool ok = true;
      for (std::size_t i = 0; i < a.size() && ok; ++i) ok = a[i] == b[(s + i) % b.size()];
      if (ok) return true;
    }
    std::reverse(b.begin(), b.end());
  }
  return false;
}

template <class D>
std::vector<std::vector<Rational_point>> world_rings(const D& d) {
  return d.rational_rings();
}

bool same_grid(const Grid_domain& a, const Grid_domain& b) {
  if (a.rings.size() != b.rings.size() || a.edges.size() != b.edges.size() || a.vertex_depth != b.vertex_depth)
    return false;
  for (std::size_t k = 0; k < a.rings.size(); ++k)
    if (a.rings[k].points != b.rings[k].points || a.rings[k].is_hole != b.rings[k].is_hole ||
        a.rings[k].polygon != b.rings[k].polygon || a.rings[k].first_edge != b.rings[k].first_edge)
      return false;
  for (std::size_t e = 0; e < a.edges.size(); ++e)
    if (a.edges[e].source != b.edges[e].source || a.edges[e].target != b.edges[e].target ||
        a.edges[e].ring != b.edges[e].ring || a.edges[e].index != b.edges[e].index)
      return false;
  return true;
}

// Kernel points from exact rationals / doubles.
template <class K>
typename K::Point_2 kp(const Rational& x, const Rational& y) {
  return typename K::Point_2(nonobtuse::internal::from_rational<typename K::FT>(x), nonobtuse::internal::from_rational<typename K::FT>(y));
}
template <class K>
CGAL::Polygon_2<K> kpoly(const std::vector<Rational_point>& pts) {
  CGAL::Polygon_2<K> p;
  for (const Rational_point& q : pts) p.push_back(kp<K>(q.x, q.y));
  return p;
}
template <class K>
std::vector<typename K::Point_2> kring(const std::vector<Rational_point>& pts) {
  std::vector<typename K::Point_2> r;
  for (const Rational_point& q : pts) r.push_back(kp<K>(q.x, q.y));
  return r;
}

Rational_point rational_of(const Epeck::Point_2& p) {
  return {nonobtuse::internal::to_rational(p.x()), nonobtuse::internal::to_rational(p.y())};
}

std::size_t raw_vertex_count(const Raw_domain& d) {
  std::size_t n = 0;
  for (const Raw_ring& r : d.rings) n += r.points.size();
  return n;
}

}  // namespace

// =============================================================== root rule ===

TEST_CASE("domain: root rule gives the documented corner and side exponent", "[domain]") {
  struct Case {
    const char* name;
    std::vector<Rational_point> pts;
    Rational x0, y0;
    long e;
  };
  const Rational u = two_to(-20), H = two_to(40);
  const std::vector<Case> cases = {
      {"unit square", box(0, 0, 1, 1), 0, 0, 0},
      {"[1/4,3/4]^2 (2^-1 square at 0 misses 3/4)", box(R(1, 4), R(1, 4), R(3, 4), R(3, 4)), 0, 0, 0},
      {"[1/4,1/2]^2 (fits its own 2^-2 square)", box(R(1, 4), R(1, 4), R(1, 2), R(1, 2)), R(1, 4), R(1, 4), -2},
      {"[-1,1]x[-3,2] straddles 0", box(-1, -3, 1, 2), -8, -8, 4},
      {"[0,3]x[0,1]", box(0, 0, 3, 1), 0, 0, 2},
      {"[0,1]x[0,5] (height decides)", box(0, 0, 1, 5), 0, 0, 3},
      {"tiny [0,2^-20]^2", box(0, 0, u, u), 0, 0, -20},
      {"tiny offset box", box(3 * u, 5 * u, 4 * u, 6 * u), 3 * u, 5 * u, -20},
      {"tiny box straddling 0", box(-u / 2, 0, u / 2, u / 2), -u, 0, -19},
      {"huge [0,2^40]^2", box(0, 0, H, H), 0, 0, 40},
      {"huge [2^40,2^41]x[0,1]", box(H, 0, 2 * H, 1), H, 0, 40},
      {"huge straddling [-2^40,2^40]x[-1,1]", box(-H, -1, H, 1), -2 * H, -2 * H, 42},
      {"negative [-3,-2]x[-5,-9/2]", box(-3, -5, -2, R(-9, 2)), -3, -5, 0},
      {"negative [-7/2,-1/2]x[-1,0]", box(R(-7, 2), -1, R(-1, 2), 0), -4, -4, 2},
      {"non-dyadic [1/3,2/3]^2", box(R(1, 3), R(1, 3), R(2, 3), R(2, 3)), 0, 0, 0},
      {"non-dyadic [-1/10, 1/10]x[0,1/7]", box(R(-1, 10), 0, R(1, 10), R(1, 7)), R(-1, 4), 0, -1},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const Grid_frame f = Grid_frame::containing(c.pts);
    CHECK(f.x0() == c.x0);
    CHECK(f.y0() == c.y0);
    CHECK(f.side_exponent() == c.e);
    CHECK(f.side() == two_to(c.e));
    const Root ref = reference_root(c.pts);
    CHECK(ref.x0 == c.x0);
    CHECK(ref.y0 == c.y0);
    CHECK(ref.e == c.e);
  }
}

TEST_CASE("domain: the root contains the box, follows the rule and is deterministic (random boxes)", "[domain]") {
  std::mt19937_64 rng(20240611);
  auto draw = [&](long lo, long hi) { return lo + long(rng() % std::uint64_t(hi - lo + 1)); };
  for (int t = 0; t < 3000; ++t) {
    const long scale = draw(-45, 45);
    const long den = (t % 3 == 0) ? draw(1, 12) : 1;  // some non-dyadic boxes
    std::vector<Rational_point> pts;
    const long n = draw(1, 6);
    for (long k = 0; k < n; ++k)
      pts.push_back(P(R(draw(-1000, 1000), den) * two_to(scale), R(draw(-1000, 1000), den) * two_to(scale)));
    pts.push_back(P(pts[0].x + two_to(scale), pts[0].y));  // positive extent
    Rational xmin = pts[0].x, xmax = xmin, ymin = pts[0].y, ymax = ymin;
    for (const Rational_point& p : pts) {
      xmin = std::min(xmin, p.x);
      xmax = std::max(xmax, p.x);
      ymin = std::min(ymin, p.y);
      ymax = std::max(ymax, p.y);
    }
    const Rational E = std::max(Rational(xmax - xmin), Rational(ymax - ymin));
    const Grid_frame f = Grid_frame::containing(pts);
    const Rational s = f.side();
    INFO("trial " << t << " box [" << xmin << ", " << xmax << "] x [" << ymin << ", " << ymax << "]");
    REQUIRE(s == two_to(f.side_exponent()));
    // Contains the box.
    CHECK(f.x0() <= xmin);
    CHECK(f.y0() <= ymin);
    CHECK(xmax <= f.x0() + s);
    CHECK(ymax <= f.y0() + s);
    // Tight: side >= E, and side < 4E (at most one doubling past 2^ceil(log2 E)).
    CHECK(s >= E);
    CHECK(s < 4 * E);
    // Corner on the lattice of side/2 at least (the 2^j lattice of the rule).
    CHECK(is_integer(f.x0() / (s / 2)));
    CHECK(is_integer(f.y0() / (s / 2)));
    // The rule itself.
    const Root ref = reference_root(pts);
    CHECK(f.x0() == ref.x0);
    CHECK(f.y0() == ref.y0);
    CHECK(f.side_exponent() == ref.e);
    // Deterministic: same result again, and for any order of the points.
    std::vector<Rational_point> shuffled = pts;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    const Grid_frame g = Grid_frame::containing(shuffled);
    CHECK(g.x0() == f.x0());
    CHECK(g.y0() == f.y0());
    CHECK(g.side_exponent() == f.side_exponent());
    const Grid_frame h = Grid_frame::containing(pts);
    CHECK(h.x0() == f.x0());
    CHECK(h.side_exponent() == f.side_exponent());
  }
}

TEST_CASE("domain: the domain's frame is the root of all its vertices, holes included", "[domain]") {
  // The hole does not change the bbox; a second polygon does.
  const Domain one(
      make_domain({make_ring(box(0, 0, 1, 1), Role::outer), make_ring(box(R(1, 4), R(1, 4), R(1, 2), R(1, 2)), Role::hole)}));
  CHECK(one.frame().x0() == 0);
  CHECK(one.frame().y0() == 0);
  CHECK(one.frame().side_exponent() == 0);
  const Domain two(make_domain({make_ring(box(0, 0, 1, 1)), make_ring(box(-3, -1, -2, 0))}));
  // bbox [-3,1]x[-1,1]: E = 4, j = 2, corner (-4,-4); the 4-square ends at x = 0 < 1: side 8.
  CHECK(two.frame().x0() == -4);
  CHECK(two.frame().y0() == -4);
  CHECK(two.frame().side_exponent() == 3);
}

// ============================================================ dyadic input ===

TEST_CASE("domain: dyadic rationals are accepted as is, with exact grid coordinates and depth", "[domain]") {
  // bbox [-5/16, 1] x [0, 1]: E = 21/16, j = 1, corner (-2, 0); the 2-square misses x = 1, so side 4.
  const std::vector<Rational_point> pts{P(R(-5, 16), 0), P(1, 0), P(1, 1), P(R(3, 8), 1)};
  const Domain d(make_domain({make_ring(pts)}));
  const Grid_frame& f = d.frame();
  CHECK(f.x0() == -2);
  CHECK(f.y0() == 0);
  CHECK(f.side_exponent() == 2);
  // Relative x: -5/16 -> 27/64 (depth 6), 1 -> 3/4, 3/8 -> 19/32 (depth 5); y: 0 -> 0, 1 -> 1/4.
  CHECK(d.grid().vertex_depth == 6);
  const std::int64_t one = std::int64_t(1);
  const std::vector<Grid_point> expected{
      {27 * (one << 56), 0}, {3 * (one << 60), 0}, {3 * (one << 60), one << 60}, {19 * (one << 57), one << 60}};
  REQUIRE(d.grid().rings.size() == 1);
  const Grid_ring& r = d.grid().rings[0];
  CHECK(!r.is_hole);
  CHECK(r.points == expected);  // already counter-clockwise: unchanged, same start
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    CHECK(f.world(r.points[i]) == pts[i]);
    CHECK(expected_grid(f, pts[i]) == r.points[i]);
    CHECK(rational_of(d.to_point(r.points[i])) == pts[i]);
    CHECK(rational_of(d.polygons()[0].outer[i]) == pts[i]);
  }
  CHECK(d.rational_rings()[0] == pts);
  CHECK(d.number_of_vertices() == 4);
  CHECK(!d.snap_report().snapped);
  CHECK(d.snap_report().moved_vertices == 0);

  // Depth from y alone: 7/64 needs depth 6, x values need at most 1.
  const Domain e(make_domain({make_ring({P(0, 0), P(1, 0), P(R(1, 2), R(7, 64))})}));
  CHECK(e.frame().side_exponent() == 0);
  CHECK(e.grid().vertex_depth == 6);
  // Integer-only unit square: depth 0.
  const Domain z(make_domain({make_ring(box(0, 0, 1, 1))}));
  CHECK(z.grid().vertex_depth == 0);
  CHECK(z.grid().rings[0].points[2] == (Grid_point{nonobtuse::grid_size, nonobtuse::grid_size}));
}

TEST_CASE("domain: doubles through CGAL::Epeck points are exact dyadic input", "[domain]") {
  SECTION("Polygon_2<Epeck> of doubles") {
    CGAL::Polygon_2<Epeck> poly;
    const double xs[] = {0.375, 1.5, 1.5, 0.375}, ys[] = {-0.3125, -0.3125, 0.75, 0.75};
    for (int i = 0; i < 4; ++i) poly.push_back(Epeck::Point_2(xs[i], ys[i]));
    const Domain d(poly);
    // bbox [3/8, 3/2] x [-5/16, 3/4]: E = 9/8, j = 1, corner (0, -2); 2-square misses y = 3/4: side 4.
    CHECK(d.frame().x0() == 0);
    CHECK(d.frame().y0() == -2);
    CHECK(d.frame().side_exponent() == 2);
    CHECK(d.grid().vertex_depth == 6);  // (-5/16 + 2) / 4 = 27/64
    const Grid_ring& r = d.grid().rings[0];
    for (int i = 0; i < 4; ++i) {
      const Rational_point w{Rational(xs[i]), Rational(ys[i])};
      CHECK(d.frame().world(r.points[std::size_t(i)]) == w);
    }
    CHECK(r.points[0] == (Grid_point{3 * (std::int64_t(1) << 57), 27 * (std::int64_t(1) << 56)}));
  }
  SECTION("Polygon_with_holes_2<Epeck> of doubles") {
    CGAL::Polygon_2<Epeck> outer, hole;
    for (auto q : {std::pair<double, double>{0, 0}, {1, 0}, {1, 1}, {0, 1}}) outer.push_back(Epeck::Point_2(q.first, q.second));
    for (auto q : {std::pair<double, double>{0.25, 0.25}, {0.25, 0.625}, {0.75, 0.625}, {0.75, 0.25}})
      hole.push_back(Epeck::Point_2(q.first, q.second));
    CGAL::Polygon_with_holes_2<Epeck> pwh(outer);
    pwh.add_hole(hole);
    const Domain d(pwh);
    CHECK(d.frame().side_exponent() == 0);
    CHECK(d.grid().vertex_depth == 3);  // 5/8
    REQUIRE(d.grid().rings.size() == 2);
    CHECK(d.grid().rings[1].is_hole);
    CHECK(d.frame().world(d.grid().rings[1].points[0]) == P(R(1, 4), R(1, 4)));
    CHECK(same_cycle_any_direction(d.rational_rings()[1],
                                   {P(R(1, 4), R(1, 4)), P(R(1, 4), R(5, 8)), P(R(3, 4), R(5, 8)), P(R(3, 4), R(1, 4))}));
  }
  SECTION("0.1 as a double is dyadic of depth 55: exact with max depth 61, a depth error at 48") {
    CGAL::Polygon_2<Epeck> poly;
    poly.push_back(Epeck::Point_2(0.0, 0.0));
    poly.push_back(Epeck::Point_2(1.0, 0.0));
    poly.push_back(Epeck::Point_2(1.0, 1.0));
    poly.push_back(Epeck::Point_2(0.1, 1.0));
    Domain_options deep;
    deep.max_depth = 61;
    const Domain d(poly, deep);
    CHECK(d.grid().vertex_depth == 55);
    const Rational tenth(0.1);
    CHECK(tenth != R(1, 10));
    CHECK(d.frame().world(d.grid().rings[0].points[3]).x == tenth);
    CHECK(d.grid().rings[0].points[3].x == std::int64_t(3602879701896397) * 128);  // 0.1 = 3602879701896397 / 2^55

    const std::string m = message_of<Depth_limit_error>([&] { Domain bad(poly); });
    CHECK_THAT(m, Catch::Contains("polygon 0 outer ring vertex 3"));
    CHECK_THAT(m, Catch::Contains("needs quadtree depth 55"));
    CHECK_THAT(m, Catch::Contains("depth limit 48"));
  }
}

// =========================================================== non-dyadic input ===

TEST_CASE("domain: non-dyadic text input is a Domain_error naming the vertex and --precision", "[domain]") {
  const std::string poly =
      "4 2 0 0\n"
      "1 0 0\n"
      "2 1 0\n"
      "3 1 1\n"
      "4 0.1 1\n"
      "4 0\n"
      "1 1 2\n"
      "2 2 3\n"
      "3 3 4\n"
      "4 4 1\n"
      "0\n";
  SECTION("read_poly") {
    const Raw_domain raw = poly_from_string(poly);
    REQUIRE(raw.rings.size() == 1);
    CHECK(raw.rings[0].points[3].x == R(1, 10));
    const std::string m = message_of<Domain_error>([&] { Domain d(raw); });
    CHECK_THAT(m, Catch::Contains("vertex 4 (line 5)"));
    CHECK_THAT(m, Catch::Contains("--precision"));
    CHECK_THAT(m, Catch::Contains("not dyadic"));
    CHECK_THAT(m, Catch::StartsWith("<string>: "));
    // The advice works: with a precision the same input builds.
    Domain_options opt;
    opt.precision = 10;
    const Domain d(raw, opt);
    CHECK(d.snap_report().moved_vertices == 1);
  }
  SECTION("read_wkt") {
    const Raw_domain raw = wkt_from_string("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0),\n (0.25 0.25, 0.5 0.25, 0.5 0.3, 0.25 0.5, 0.25 0.25))");
    const std::string m = message_of<Domain_error>([&] { Domain d(raw); });
    CHECK_THAT(m, Catch::Contains("polygon 1 ring 2 point 3 (line 2)"));
    CHECK_THAT(m, Catch::Contains("--precision"));
  }
  SECTION("a kernel point of 1/3") {
    CGAL::Polygon_2<Epeck> p = kpoly<Epeck>({P(0, 0), P(1, 0), P(R(1, 3), 1)});
    const std::string m = message_of<Domain_error>([&] { Domain d(p); });
    CHECK_THAT(m, Catch::Contains("polygon 0 outer ring vertex 2"));
    CHECK_THAT(m, Catch::Contains("--precision"));
  }
}

// ============================================================== depth limit ===

TEST_CASE("domain: a vertex deeper than max_depth is a Depth_limit_error naming it and its depth", "[domain]") {
  const Raw_domain raw = make_domain({make_ring({P(0, 0), P(1, 0), P(1, 1), P(R(3, 8), 1)})});
  Domain_options opt;
  opt.max_depth = 2;
  const std::string m = message_of<Depth_limit_error>([&] { Domain d(raw, opt); });
  CHECK_THAT(m, Catch::Contains("v3"));
  CHECK_THAT(m, Catch::Contains("needs quadtree depth 3"));
  CHECK_THAT(m, Catch::Contains("depth limit 2"));
  opt.max_depth = 3;
  const Domain ok(raw, opt);
  CHECK(ok.grid().vertex_depth == 3);

  // y decides: 7/64 needs depth 6.
  const Raw_domain rawy = make_domain({make_ring({P(0, 0), P(1, 0), P(R(1, 2), R(7, 64))})});
  opt.max_depth = 5;
  const std::string my = message_of<Depth_limit_error>([&] { Domain d(rawy, opt); });
  CHECK_THAT(my, Catch::Contains("v2"));
  CHECK_THAT(my, Catch::Contains("needs quadtree depth 6"));

  // Options out of range.
  Domain_options bad;
  bad.max_depth = 63;
  CHECK_THROWS_AS(Domain(raw, bad), Domain_error);
  bad.max_depth = 0;
  CHECK_THROWS_AS(Domain(raw, bad), Domain_error);
  Domain_options badp;
  badp.precision = 0;
  CHECK_THROWS_AS(Domain(raw, badp), Domain_error);
  badp.precision = 49;  // above the default max depth 48
  CHECK_THAT(message_of<Domain_error>([&] { Domain d(raw, badp); }), Catch::Contains("precision 49"));
}

// ================================================================= snapping ===

TEST_CASE("domain: snapped coordinates are the rounded multiples of side * 2^-b", "[domain]") {
  const std::vector<Rational_point> pts{P(0, 0), P(1, 0), P(1, 1), P(R(1, 3), 1), P(0, R(7, 10))};
  const Raw_domain raw = make_domain({make_ring(pts)});
  for (int b = 1; b <= 48; ++b) {
    INFO("precision " << b);
    Domain_options opt;
    opt.precision = b;
    const Domain d(raw, opt);
    const Grid_frame& f = d.frame();
    REQUIRE(f.side_exponent() == 0);
    const Grid_ring& r = d.grid().rings[0];
    REQUIRE(r.points.size() == pts.size());
    const std::int64_t step = std::int64_t(1) << (grid_bits - b);
    Rational worst(0);
    std::size_t moved = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Grid_point gp = r.points[i];
      CHECK(gp.x % step == 0);
      CHECK(gp.y % step == 0);
      const Rational_point w = f.world(gp);
      CHECK(is_integer((w.x - f.x0()) / f.side() * two_to(b)));
      CHECK(is_integer((w.y - f.y0()) / f.side() * two_to(b)));
      // Round half up: floor(relative * 2^b + 1/2) / 2^b.
      CHECK(w.x == f.x0() + floor_of((pts[i].x - f.x0()) / f.side() * two_to(b) + R(1, 2)) * f.side() / two_to(b));
      CHECK(w.y == f.y0() + floor_of((pts[i].y - f.y0()) / f.side() * two_to(b) + R(1, 2)) * f.side() / two_to(b));
      const Rational dx = abs_of(w.x - pts[i].x), dy = abs_of(w.y - pts[i].y);
      CHECK(dx <= f.side() / two_to(b + 1));
      CHECK(dy <= f.side() / two_to(b + 1));
      const Rational dmax = std::max(dx, dy);
      if (dmax > 0) ++moved;
      worst = std::max(worst, dmax);
    }
    const nonobtuse::Snap_report& s = d.snap_report();
    CHECK(s.snapped);
    CHECK(s.precision == b);
    CHECK(s.max_displacement == worst);
    CHECK(s.moved_vertices == moved);
    CHECK(d.grid().vertex_depth == b);
  }
}

TEST_CASE("domain: the snap report at precision 4", "[domain]") {
  // 1/3 -> 5/16 (moves 1/48); 7/10 -> 11/16 (moves 1/80); others stay.
  const Raw_domain raw = make_domain({make_ring({P(0, 0), P(1, 0), P(1, 1), P(R(1, 3), 1), P(0, R(7, 10))})});
  Domain_options opt;
  opt.precision = 4;
  const Domain d(raw, opt);
  const nonobtuse::Snap_report& s = d.snap_report();
  CHECK(s.snapped);
  CHECK(s.precision == 4);
  CHECK(s.max_displacement == R(1, 48));
  CHECK(s.moved_vertices == 2);
  CHECK_THAT(s.worst_vertex, Catch::StartsWith("v3"));
  CHECK(d.rational_rings()[0] ==
        (std::vector<Rational_point>{P(0, 0), P(1, 0), P(1, 1), P(R(5, 16), 1), P(0, R(11, 16))}));

  // Dyadic input at a precision at least its depth does not move.
  const Raw_domain dy = make_domain({make_ring({P(0, 0), P(1, 0), P(1, 1), P(R(3, 8), 1)})});
  const Domain still(dy, opt);
  CHECK(still.snap_report().snapped);
  CHECK(still.snap_report().moved_vertices == 0);
  CHECK(still.snap_report().max_displacement == 0);
  CHECK(still.rational_rings()[0] == dy.rings[0].points);

  // Without a precision nothing is reported.
  const Domain plain(dy);
  CHECK(!plain.snap_report().snapped);
  CHECK(plain.snap_report().moved_vertices == 0);
  CHECK(plain.snap_report().max_displacement == 0);
}

TEST_CASE("domain: exact ties round half up on the grid (towards +infinity)", "[domain]") {
  // Precision 3 (grid 1/8 of the unit root): every coordinate is an odd multiple of 1/16.
  // 1/16 -> 1/8, 15/16 -> 1, 3/16 -> 1/4, 13/16 -> 7/8, 5/16 -> 3/8, 11/16 -> 3/4.
  // Half-even would send 1/16 to 0 and 5/16 to 1/4; half-down would send every one down.
  for (long shift : {0L, -3L, 5L}) {
    INFO("shifted by " << shift);
    const Rational t(shift);
    auto S = [&](long xn, long yn) { return P(t + R(xn, 16), t + R(yn, 16)); };
    const Raw_domain raw = make_domain({make_ring({S(1, 1), S(15, 3), S(13, 16), S(5, 11)})});
    Domain_options opt;
    opt.precision = 3;
    const Domain d(raw, opt);
    REQUIRE(d.frame().side_exponent() == 0);
    CHECK(d.frame().x0() == t);
    CHECK(d.frame().y0() == t);
    auto E = [&](long xn, long yn) { return P(t + R(xn, 8), t + R(yn, 8)); };
    const std::vector<Rational_point> expected{E(1, 1), E(8, 2), E(7, 8), E(3, 6)};
    CHECK(d.rational_rings()[0] == expected);
    CHECK(d.snap_report().max_displacement == R(1, 16));
    CHECK(d.snap_report().moved_vertices == 4);
    CHECK_THAT(d.snap_report().worst_vertex, Catch::StartsWith("v0"));
  }
  // The static rule itself on relative values.
  CHECK(Grid_frame::snap_relative(R(1, 16), 3) == std::int64_t(1) << (grid_bits - 3));
  CHECK(Grid_frame::snap_relative(R(5, 16), 3) == 3 * (std::int64_t(1) << (grid_bits - 3)));
  CHECK(Grid_frame::snap_relative(R(1, 17), 3) == 0);
  CHECK(Grid_frame::snap_relative(R(1, 15), 3) == std::int64_t(1) << (grid_bits - 3));
}

TEST_CASE("domain: a snap that breaks the domain is a Domain_error mentioning snapping", "[domain]") {
  Domain_options opt;
  opt.precision = 2;
  SECTION("an edge collapses") {
    // 1/3 and 3/10 both round to 1/4 at precision 2.
    const Raw_domain raw = make_domain({make_ring({P(0, 0), P(1, 0), P(1, 1), P(R(1, 3), 1), P(R(3, 10), 1)})});
    REQUIRE(nonobtuse::test::is_valid_domain_bruteforce(raw));
    const std::string m = message_of<Domain_error>([&] { Domain d(raw, opt); });
    CHECK_THAT(m, Catch::Contains("snapping"));
    CHECK_THAT(m, Catch::Contains("2^-2"));
    CHECK_THAT(m, Catch::Contains("zero-length edge"));
    CHECK_THAT(m, Catch::Contains("v3"));
    CHECK_THAT(m, Catch::Contains("v4"));
    opt.precision = 8;  // fine enough: no collapse
    CHECK_NOTHROW(Domain(raw, opt));
  }
  SECTION("a hole comes to touch the outer ring") {
    const Raw_domain raw = make_domain(
        {make_ring(box(0, 0, 1, 1), Role::outer),
         make_ring({P(R(1, 100), R(1, 3)), P(R(1, 2), R(1, 3)), P(R(1, 2), R(2, 3)), P(R(1, 100), R(2, 3))}, Role::hole)});
    REQUIRE(nonobtuse::test::is_valid_domain_bruteforce(raw));
    const std::string m = message_of<Domain_error>([&] { Domain d(raw, opt); });
    CHECK_THAT(m, Catch::Contains("snapping"));
    CHECK_THAT(m, Catch::Contains("rings 0 and 1 touch"));
    opt.precision = 10;
    CHECK_NOTHROW(Domain(raw, opt));
  }
}

// ================================================ orientation and edge list ===

TEST_CASE("domain: outer rings come out CCW and holes CW whatever the input orientation", "[domain]") {
  for (int outer_ccw = 0; outer_ccw < 2; ++outer_ccw)
    for (int hole_ccw = 0; hole_ccw < 2; ++hole_ccw)
      for (int declared = 0; declared < 2; ++declared) {
        INFO("outer " << (outer_ccw ? "ccw" : "cw") << ", hole " << (hole_ccw ? "ccw" : "cw")
                      << (declared ? ", declared roles" : ", roles by nesting"));
        const std::vector<Rational_point> outer = box(0, 0, 4, 4, outer_ccw), hole = box(1, 1, 3, 3, hole_ccw);
        Raw_domain raw = make_domain({make_ring(outer, declared ? Role::outer : Role::unknown, -1, "o"),
                                      make_ring(hole, declared ? Role::hole : Role::unknown, -1, "h")});
        if (!declared) raw.hole_points.push_back(P(2, 2));  // Triangle semantics: a hole point marks the hole
        const Domain d(raw);
        const Grid_domain& g = d.grid();
        REQUIRE(g.rings.size() == 2);
        CHECK(!g.rings[0].is_hole);
        CHECK(g.rings[1].is_hole);
        CHECK(g.rings[0].polygon == 0);
        CHECK(g.rings[1].polygon == 0);
        CHECK(grid_area2(g.rings[0].points) > 0);
        CHECK(grid_area2(g.rings[1].points) < 0);
        REQUIRE(d.polygons().size() == 1);
        REQUIRE(d.polygons()[0].holes.size() == 1);
        CHECK(CGAL::Polygon_2<Epeck>(d.polygons()[0].outer.begin(), d.polygons()[0].outer.end()).orientation() ==
              CGAL::COUNTERCLOCKWISE);
        CHECK(CGAL::Polygon_2<Epeck>(d.polygons()[0].holes[0].begin(), d.polygons()[0].holes[0].end()).orientation() ==
              CGAL::CLOCKWISE);
        check_orientation(d);
        check_edges(g);
        // The vertices are the input ones (same cycle, maybe reversed), and labels follow them.
        const auto w = d.rational_rings();
        CHECK(same_cycle_any_direction(outer, w[0]));
        CHECK(same_cycle_any_direction(hole, w[1]));
        for (std::size_t k = 0; k < 2; ++k)
          for (std::size_t i = 0; i < 4; ++i) {
            const std::string& l = g.rings[k].labels[i];
            const std::size_t idx = std::size_t(l[1] - '0');
            CHECK(w[k][i] == raw.rings[k].points[idx]);
          }
        // Kept reversed exactly when the input had the wrong orientation; the first vertex stays first.
        CHECK((g.rings[0].labels[1] == "o1 at (4, 0)") == bool(outer_ccw));
        CHECK_THAT(g.rings[0].labels[0], Catch::StartsWith("o0 "));
      }
}

TEST_CASE("domain: non-convex rings and a reflex smallest-neighbour are oriented correctly", "[domain]") {
  // An L-shaped outer ring (CW) and a triangular hole (CCW), a notch in the outer ring.
  const std::vector<Rational_point> L{P(0, 0), P(0, 4), P(2, 4), P(2, 2), P(4, 2), P(4, 0)};       // CW
  const std::vector<Rational_point> tri{P(R(1, 2), R(1, 2)), P(R(3, 2), R(1, 2)), P(R(1, 2), R(3, 2))};  // CCW
  const std::vector<Rational_point> comb{P(6, 0), P(8, 0), P(8, 3), P(7, 1), P(6, 3)};            // CCW, reflex at (7,1)
  const Domain d(make_domain({make_ring(L, Role::outer), make_ring(tri, Role::hole), make_ring(comb, Role::outer)}));
  REQUIRE(d.polygons().size() == 2);
  check_orientation(d);
  check_edges(d.grid());
}

// ============================================================= constructors ===

TEST_CASE("domain: every constructor gives the same grid, for Epeck and an exact Simple_cartesian", "[domain]") {
  using SC = CGAL::Simple_cartesian<nonobtuse::Rational>;
  const std::vector<Rational_point> outer = box(0, 0, 8, 8, false), hole = box(1, 1, 7, 7, true),
                                    island = box(2, 2, 6, 6, false), island_hole = box(3, 3, 5, 5, true),
                                    other = box(10, 0, 12, R(5, 2), true);

  SECTION("Polygon_with_holes_2 and Polygon_2") {
    CGAL::Polygon_with_holes_2<Epeck> pwh(kpoly<Epeck>(outer));
    pwh.add_hole(kpoly<Epeck>(hole));
    const Domain a(pwh);
    const Domain ref(make_domain({make_ring(outer, Role::outer, 0), make_ring(hole, Role::hole, 0)}));
    CHECK(same_grid(a.grid(), ref.grid()));
    REQUIRE(a.polygons().size() == 1);
    CHECK(a.polygons()[0].holes.size() == 1);
    CHECK_THAT(a.grid().rings[0].labels[0], Catch::StartsWith("polygon 0 outer ring vertex 0 "));
    CHECK_THAT(a.grid().rings[1].labels[0], Catch::StartsWith("polygon 0 hole 0 vertex 0 "));
    check_orientation(a);
    check_edges(a.grid());

    CGAL::Polygon_with_holes_2<SC> pwh_sc(kpoly<SC>(outer));
    pwh_sc.add_hole(kpoly<SC>(hole));
    const nonobtuse::Polygonal_domain_2<SC> b(pwh_sc);
    CHECK(same_grid(a.grid(), b.grid()));
    check_orientation(b);

    const Domain c(kpoly<Epeck>(outer));
    const nonobtuse::Polygonal_domain_2<SC> c_sc(kpoly<SC>(outer));
    CHECK(same_grid(c.grid(), c_sc.grid()));
    CHECK(c.grid().rings.size() == 1);
    CHECK(grid_area2(c.grid().rings[0].points) > 0);
  }

  SECTION("from_polygons") {
    std::vector<CGAL::Polygon_with_holes_2<Epeck>> pwhs(2);
    pwhs[0] = CGAL::Polygon_with_holes_2<Epeck>(kpoly<Epeck>(outer));
    pwhs[0].add_hole(kpoly<Epeck>(hole));
    pwhs[1] = CGAL::Polygon_with_holes_2<Epeck>(kpoly<Epeck>(other));
    const Domain a = Domain::from_polygons(pwhs);
    REQUIRE(a.polygons().size() == 2);
    CHECK(a.polygons()[0].holes.size() == 1);
    CHECK(a.polygons()[1].holes.empty());
    CHECK_THAT(a.grid().rings[2].labels[0], Catch::StartsWith("polygon 1 outer ring vertex 0 "));
    const Domain ref(
        make_domain({make_ring(outer, Role::outer, 0), make_ring(hole, Role::hole, 0), make_ring(other, Role::outer, 1)}));
    CHECK(same_grid(a.grid(), ref.grid()));
    check_orientation(a);
    check_edges(a.grid());

    std::vector<CGAL::Polygon_2<Epeck>> polys{kpoly<Epeck>(outer), kpoly<Epeck>(other)};
    const Domain p = Domain::from_polygons(polys);
    CHECK(p.polygons().size() == 2);
    CHECK(p.number_of_vertices() == 8);

    std::vector<CGAL::Polygon_with_holes_2<SC>> pwhs_sc(2);
    pwhs_sc[0] = CGAL::Polygon_with_holes_2<SC>(kpoly<SC>(outer));
    pwhs_sc[0].add_hole(kpoly<SC>(hole));
    pwhs_sc[1] = CGAL::Polygon_with_holes_2<SC>(kpoly<SC>(other));
    CHECK(same_grid(a.grid(), nonobtuse::Polygonal_domain_2<SC>::from_polygons(pwhs_sc).grid()));
  }

  SECTION("from_rings of disjoint rings (no nesting)") {
    const std::vector<std::vector<Epeck::Point_2>> rings{kring<Epeck>(other), kring<Epeck>(outer)};
    const Domain a = Domain::from_rings(rings);
    REQUIRE(a.polygons().size() == 2);
    CHECK(a.polygons()[0].holes.empty());
    CHECK_THAT(a.grid().rings[1].labels[0], Catch::StartsWith("ring 1 vertex 0 "));
    const Domain ref(make_domain({make_ring(other, Role::outer, 0), make_ring(outer, Role::outer, 1)}));
    CHECK(same_grid(a.grid(), ref.grid()));
    check_orientation(a);
    check_edges(a.grid());
    const std::vector<std::vector<SC::Point_2>> rings_sc{kring<SC>(other), kring<SC>(outer)};
    CHECK(same_grid(a.grid(), nonobtuse::Polygonal_domain_2<SC>::from_rings(rings_sc).grid()));
  }

  // CGAL::Simple_cartesian<CGAL::Gmpq>, the kernel CGAL's own tests use.
  SECTION("Simple_cartesian<CGAL::Gmpq>") {
    using SG = CGAL::Simple_cartesian<CGAL::Gmpq>;
    CGAL::Polygon_with_holes_2<SG> pwh(kpoly<SG>(outer));
    pwh.add_hole(kpoly<SG>(hole));
    const nonobtuse::Polygonal_domain_2<SG> g(pwh);
    CGAL::Polygon_with_holes_2<Epeck> pe(kpoly<Epeck>(outer));
    pe.add_hole(kpoly<Epeck>(hole));
    CHECK(same_grid(g.grid(), Domain(pe).grid()));
  }
}

// from_rings is documented "nesting decides which are holes". It passes Role::unknown
// rings and no hole points to prepare_domain, which then applies Triangle .poly
// semantics (a nested ring must be marked by a hole point) and throws: see the report.
TEST_CASE("domain: from_rings lets nesting decide the holes: an island in a hole is a second polygon", "[domain]") {
  using SC = CGAL::Simple_cartesian<nonobtuse::Rational>;
  const std::vector<Rational_point> outer = box(0, 0, 8, 8, false), hole = box(1, 1, 7, 7, true),
                                    island = box(2, 2, 6, 6, false), island_hole = box(3, 3, 5, 5, true);

  // Given in a scrambled order: island hole, outer, island, hole.
  const std::vector<std::vector<Epeck::Point_2>> rings{kring<Epeck>(island_hole), kring<Epeck>(outer),
                                                       kring<Epeck>(island), kring<Epeck>(hole)};
  const Domain a = Domain::from_rings(rings);
  const Grid_domain& g = a.grid();
  REQUIRE(g.rings.size() == 4);
  CHECK(g.rings[0].is_hole);
  CHECK(!g.rings[1].is_hole);
  CHECK(!g.rings[2].is_hole);
  CHECK(g.rings[3].is_hole);
  REQUIRE(a.polygons().size() == 2);
  CHECK(a.polygons()[0].holes.size() == 1);
  CHECK(a.polygons()[1].holes.size() == 1);
  // The island (ring 2) and its hole (ring 0) form one polygon; the outer ring (1) and hole (3) the other.
  CHECK(g.rings[0].polygon == g.rings[2].polygon);
  CHECK(g.rings[1].polygon == g.rings[3].polygon);
  CHECK(g.rings[1].polygon != g.rings[2].polygon);
  CHECK_THAT(g.rings[0].labels[0], Catch::StartsWith("ring 0 vertex 0 "));
  CHECK(a.number_of_vertices() == 16);
  check_orientation(a);
  check_edges(g);

  const std::vector<std::vector<SC::Point_2>> rings_sc{kring<SC>(island_hole), kring<SC>(outer), kring<SC>(island),
                                                       kring<SC>(hole)};
  const auto b = nonobtuse::Polygonal_domain_2<SC>::from_rings(rings_sc);
  CHECK(same_grid(g, b.grid()));
  check_orientation(b);

  // Without the island's hole, the island is a polygon with no holes.
  const std::vector<std::vector<Epeck::Point_2>> three{kring<Epeck>(outer), kring<Epeck>(hole), kring<Epeck>(island)};
  const Domain c = Domain::from_rings(three);
  REQUIRE(c.polygons().size() == 2);
  CHECK(c.polygons()[0].holes.size() + c.polygons()[1].holes.size() == 1);
}

// =================================================================== errors ===

TEST_CASE("domain: errors name what is wrong", "[domain]") {
  SECTION("a ring with fewer than 3 vertices") {
    const Raw_domain raw = make_domain({make_ring(box(0, 0, 4, 4)), make_ring({P(1, 1), P(2, 2)})});
    const std::string m = message_of<Domain_error>([&] { Domain d(raw); });
    CHECK_THAT(m, Catch::Contains("ring 1 has 2 vertices"));
    CHECK_THAT(m, Catch::Contains("at least 3"));
    CGAL::Polygon_2<Epeck> two;
    two.push_back(Epeck::Point_2(0, 0));
    two.push_back(Epeck::Point_2(1, 0));
    CHECK_THAT(message_of<Domain_error>([&] { Domain d(two); }), Catch::Contains("ring 0 has 2 vertices"));
  }
  SECTION("no rings") {
    CHECK_THAT(message_of<Domain_error>([&] { Domain d(Raw_domain{}); }), Catch::Contains("no rings"));
  }
  SECTION("a declared hole outside its outer ring (WKT)") {
    const Raw_domain raw = wkt_from_string("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (5 5, 6 5, 6 6, 5 6, 5 5))");
    const std::string m = message_of<Domain_error>([&] { Domain d(raw); });
    CHECK_THAT(m, Catch::Contains("not inside its outer ring"));
    CHECK_THAT(m, Catch::Contains("hole ring 1"));
    CHECK_THAT(m, Catch::Contains("polygon 1 ring 2 point 1"));
  }
  SECTION("a declared hole inside another polygon's outer ring (WKT, CGAL)") {
    const Raw_domain raw = wkt_from_string(
        "MULTIPOLYGON (((0 0, 4 0, 4 4, 0 4, 0 0)), ((10 0, 14 0, 14 4, 10 4, 10 0), (1 1, 2 1, 2 2, 1 2, 1 1)))");
    const std::string m = message_of<Domain_error>([&] { Domain d(raw); });
    CHECK_THAT(m, Catch::Contains("hole ring 2"));
    CHECK_THAT(m, Catch::Contains("not inside its outer ring 1"));

    std::vector<CGAL::Polygon_with_holes_2<Epeck>> pwhs(2);
    pwhs[0] = CGAL::Polygon_with_holes_2<Epeck>(kpoly<Epeck>(box(0, 0, 4, 4)));
    pwhs[1] = CGAL::Polygon_with_holes_2<Epeck>(kpoly<Epeck>(box(10, 0, 14, 4)));
    pwhs[1].add_hole(kpoly<Epeck>(box(1, 1, 2, 2)));
    const std::string mc = message_of<Domain_error>([&] { Domain::from_polygons(pwhs); });
    CHECK_THAT(mc, Catch::Contains("not inside its outer ring 1"));
    CHECK_THAT(mc, Catch::Contains("polygon 1 hole 0 vertex 0"));
  }
  SECTION("WKT polygons that overlap (one inside the other's outer ring)") {
    for (const char* text : {"MULTIPOLYGON (((0 0, 8 0, 8 8, 0 8, 0 0)), ((1 1, 2 1, 2 2, 1 2, 1 1)))",
                             "MULTIPOLYGON (((1 1, 2 1, 2 2, 1 2, 1 1)), ((0 0, 8 0, 8 8, 0 8, 0 0)))"}) {
      INFO(text);
      const std::string m = message_of<Domain_error>([&] { Domain d(wkt_from_string(text)); });
      CHECK_THAT(m, Catch::Contains("polygons must be disjoint"));
    }
    // Positive control: the small polygon in a hole of the big one is fine.
    const Domain ok(wkt_from_string(
        "MULTIPOLYGON (((0 0, 8 0, 8 8, 0 8, 0 0), (1 1, 7 1, 7 7, 1 7, 1 1)), ((2 2, 6 2, 6 6, 2 6, 2 2)))"));
    CHECK(ok.polygons().size() == 2);
    check_orientation(ok);
  }
  SECTION(".poly hole points") {
    auto poly = [](const std::string& holes) {
      return poly_from_string(
          "8 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n5 1 1\n6 3 1\n7 3 3\n8 1 3\n"
          "8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n" +
          holes);
    };
    const std::string none = message_of<Domain_error>([&] { Domain d(poly("0\n")); });
    CHECK_THAT(none, Catch::Contains("hole point"));
    CHECK_THAT(none, Catch::Contains("ring 1"));
    CHECK_THAT(none, Catch::Contains("vertex 5 (line 6)"));
    const std::string in = message_of<Domain_error>([&] { Domain d(poly("1\n1 0.5 0.5\n")); });
    CHECK_THAT(in, Catch::Contains("hole point (0.5, 0.5)"));
    CHECK_THAT(in, Catch::Contains("inside the domain"));
    CHECK_THAT(message_of<Domain_error>([&] { Domain d(poly("1\n1 5 5\n")); }), Catch::Contains("outside every ring"));
    CHECK_THAT(message_of<Domain_error>([&] { Domain d(poly("1\n1 1 2\n")); }), Catch::Contains("lies on ring 1"));
    const Domain ok(poly("1\n1 2 2\n"));
    REQUIRE(ok.polygons().size() == 1);
    CHECK(ok.polygons()[0].holes.size() == 1);
    check_orientation(ok);
    check_edges(ok.grid());
  }
  SECTION("self-intersection names both segments") {
    const Raw_domain raw = make_domain({make_ring({P(0, 0), P(2, 0), P(0, 2), P(2, 2)})});  // bow tie
    const std::string m = message_of<Domain_error>([&] { Domain d(raw); });
    CHECK_THAT(m, Catch::Contains("ring 0 crosses itself"));
    CHECK_THAT(m, Catch::Contains("segment from v1 at (2, 0) to v2 at (0, 2)"));
    CHECK_THAT(m, Catch::Contains("segment from v3 at (2, 2) to v0 at (0, 0)"));
    CHECK_THAT(m, Catch::Contains("cross at"));
  }
  SECTION("touching rings and a duplicated vertex") {
    const Raw_domain touch = make_domain({make_ring(box(0, 0, 4, 4)), make_ring({P(0, 2), P(2, 1), P(2, 3)})});
    CHECK_THAT(message_of<Domain_error>([&] { Domain d(touch); }), Catch::Contains("rings 0 and 1 touch"));
    const Raw_domain dup = make_domain({make_ring({P(0, 0), P(4, 0), P(4, 4), P(0, 0), P(0, 4)})});
    CHECK_THAT(message_of<Domain_error>([&] { Domain d(dup); }), Catch::Contains("v0"));
  }
}

// =========================================================== random domains ===

TEST_CASE("domain: 300 random domains build, keep every vertex and are oriented", "[domain]") {
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const Raw_domain raw = nonobtuse::test::random_domain(seed);
    INFO(nonobtuse::test::describe(raw));
    std::size_t outers = 0;
    for (const Raw_ring& r : raw.rings) outers += r.role == Role::outer;
    const Domain d(raw);
    const Grid_domain& g = d.grid();
    REQUIRE(d.number_of_vertices() == raw_vertex_count(raw));
    REQUIRE(g.rings.size() == raw.rings.size());
    CHECK(d.polygons().size() == outers);
    const auto w = d.rational_rings();
    int depth = 0;
    for (std::size_t k = 0; k < raw.rings.size(); ++k) {
      CHECK(g.rings[k].is_hole == (raw.rings[k].role == Role::hole));
      // Same vertices, exactly (dyadic input is not moved), same cycle.
      CHECK(same_cycle_any_direction(raw.rings[k].points, w[k]));
      for (const Rational_point& p : raw.rings[k].points) {
        const Rational rx = (p.x - d.frame().x0()) / d.frame().side(), ry = (p.y - d.frame().y0()) / d.frame().side();
        REQUIRE(rx >= 0);
        REQUIRE(rx <= 1);
        REQUIRE(ry >= 0);
        REQUIRE(ry <= 1);
        for (const Rational* v : {&rx, &ry}) {
          long e = 0;
          while (!is_integer(*v * two_to(e))) ++e;
          depth = std::max(depth, int(e));
        }
      }
    }
    CHECK(g.vertex_depth == depth);
    check_orientation(d);
    check_edges(g);
    // The same rings in Triangle semantics (roles unknown, one hole point per hole, just
    // inside the hole next to the midpoint of its first edge) give the same grid.
    Raw_domain unknown = raw;
    for (Raw_ring& r : unknown.rings) {
      r.role = Role::unknown;
      if (raw.rings[std::size_t(&r - &unknown.rings[0])].role != Role::hole) continue;
      const int o = nonobtuse::test::ring_orientation(r);  // the hole's inside is on the left iff CCW
      const Rational_point a = r.points[0], b = r.points[1];
      const Rational eps = two_to(-30) * o;
      unknown.hole_points.push_back(
          P((a.x + b.x) / 2 - (b.y - a.y) * eps, (a.y + b.y) / 2 + (b.x - a.x) * eps));
    }
    std::string why;
    CHECK(nonobtuse::test::is_valid_domain_bruteforce(unknown, &why));
    INFO(why);
    CHECK(same_grid(g, Domain(unknown).grid()));
  }
}

TEST_CASE("hole points: the int64 y filter of the point-in-ring test equals testing every edge in rationals",
          "[domain]") {
  using nonobtuse::internal::rational_point_in_ring;
  std::mt19937_64 rng(77);
  std::size_t on_ring = 0, inside = 0, outside = 0;
  for (int k = 0; k < 3000; ++k) {
    // Rings on a coarse lattice (so points hit vertex heights, edges and vertices), at the grid's top end
    // half of the time; any ring, simple or not: both tests count the same crossings.
    const std::int64_t step = (k % 2 == 0) ? 1 : (std::int64_t(1) << 58);
    const std::int64_t origin = (k % 4 < 2) ? nonobtuse::grid_size - 16 * step : 0;
    const std::size_t n = 3 + std::size_t(rng() % 8);
    std::vector<Grid_point> ring;
    for (std::size_t i = 0; i < n; ++i)
      ring.push_back({origin + std::int64_t(rng() % 17) * step, origin + std::int64_t(rng() % 17) * step});
    for (int t = 0; t < 20; ++t) {
      // Half-lattice and third-lattice points, and some far outside int64 (the filter is then off).
      const long den = 1 + long(rng() % 3);
      auto coordinate = [&] {
        Rational c = Rational(long(rng() % (17 * std::uint64_t(den) + 1))) / Rational(den) * Rational(step) +
                     Rational(origin);
        if (rng() % 16 == 0) c *= nonobtuse::internal::power_of_two(70);
        if (rng() % 16 == 0) c = -c;
        return c;
      };
      const Rational px = coordinate(), py = coordinate();
      const int filtered = rational_point_in_ring(px, py, ring);
      REQUIRE(filtered == rational_point_in_ring(px, py, ring, false));
      (filtered < 0 ? on_ring : filtered > 0 ? inside : outside)++;
    }
  }
  CHECK(on_ring > 100);
  CHECK(inside > 1000);
  CHECK(outside > 1000);
}

TEST_CASE("grid frame: snapping and the world map by shifts equal the rational formulas", "[domain]") {
  using nonobtuse::internal::floor_rational;
  using nonobtuse::internal::power_of_two;
  std::mt19937_64 rng(5);
  for (int k = 0; k < 20000; ++k) {
    // relative in [0, 1]: p / q with decimal, dyadic and odd denominators, the ends included.
    const long q = long(1 + rng() % 1000000) * ((k % 3 == 0) ? 1024 : 1);
    const long p = (k % 50 == 0) ? 0 : (k % 50 == 1) ? q : long(rng() % std::uint64_t(q + 1));
    Rational relative(p);
    relative /= Rational(q);
    const int bits = 1 + int(rng() % 61);
    const Rational formula =
        floor_rational(relative * power_of_two(bits) + nonobtuse::ratio(1, 2)) * power_of_two(grid_bits - bits);
    REQUIRE(Rational(long(Grid_frame::snap_relative(relative, bits))) == formula);

    const Grid_frame f(Rational(long(rng() % 2001) - 1000) / Rational(8), Rational(-3), long(rng() % 41) - 20);
    const std::int64_t g = std::int64_t(rng() % std::uint64_t(nonobtuse::grid_size + 1));
    REQUIRE(f.world_x(g) == f.x0() + Rational(long(g)) * power_of_two(f.side_exponent() - grid_bits));
    REQUIRE(f.relative_x(f.world_x(g)) == Rational(long(g)) * power_of_two(-grid_bits));
  }
}
