// Tests of the random domain generator and of its brute-force validity oracle
// (test/support/random_domains.h). All geometry here is exact (Rational).
#include <catch2/catch.hpp>

#include "support/random_domains.h"

#include <CGAL/Fraction_traits.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using nonobtuse::Rational;
using nonobtuse::Rational_point;
using nonobtuse::Raw_domain;
using nonobtuse::Raw_ring;
using nonobtuse::test::describe;
using nonobtuse::test::is_valid_domain_bruteforce;
using nonobtuse::test::random_domain;
using nonobtuse::test::Random_domain_options;
using Role = Raw_ring::Role;

namespace {

constexpr std::uint64_t seed_count = 2000;

Rational_point P(long x, long y) { return {Rational(x), Rational(y)}; }
Rational_point Q(long xn, long xd, long yn, long yd) { return {Rational(xn) / Rational(xd), Rational(yn) / Rational(yd)}; }

Raw_ring ring(std::vector<Rational_point> pts, Role role) {
  Raw_ring r;
  r.points = std::move(pts);
  r.role = role;
  for (std::size_t i = 0; i < r.points.size(); ++i) r.labels.push_back("v" + std::to_string(i));
  return r;
}

Raw_ring square(long x0, long y0, long x1, long y1, Role role) {
  return ring({P(x0, y0), P(x1, y0), P(x1, y1), P(x0, y1)}, role);
}

Raw_domain domain(std::vector<Raw_ring> rings) {
  Raw_domain d;
  d.rings = std::move(rings);
  d.source = "<crafted>";
  return d;
}

/// The denominator of r in lowest terms (works for Gmpq and mpq_class alike).
CGAL::Fraction_traits<Rational>::Denominator_type denominator(const Rational& r) {
  using FT = CGAL::Fraction_traits<Rational>;
  FT::Numerator_type num;
  FT::Denominator_type den;
  FT::Decompose()(r, num, den);
  return den;
}

bool is_integer(const Rational& r) { return denominator(r) == 1; }

bool is_power_of_two_denominator(const Rational& r) {
  using D = CGAL::Fraction_traits<Rational>::Denominator_type;
  D den = denominator(r);
  if (den <= 0) return false;
  const D two(2);
  while (den % two == 0) den /= two;
  return den == 1;
}

Rational cross(const Rational_point& o, const Rational_point& a, const Rational_point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
Rational dot(const Rational_point& o, const Rational_point& a, const Rational_point& b) {
  return (a.x - o.x) * (b.x - o.x) + (a.y - o.y) * (b.y - o.y);
}
Rational abs_r(const Rational& r) { return r < 0 ? Rational(-r) : r; }

/// Canonical text of a domain (roles, labels, exact coordinates).
std::string canonical(const Raw_domain& d) {
  std::ostringstream os;
  for (const Raw_ring& r : d.rings) {
    os << (r.role == Role::outer ? "O" : r.role == Role::hole ? "H" : "U");
    for (std::size_t i = 0; i < r.points.size(); ++i)
      os << " " << r.points[i].x << "," << r.points[i].y << "[" << (i < r.labels.size() ? r.labels[i] : "") << "]";
    os << ";";
  }
  return os.str();
}

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ULL) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

struct Feature_counts {
  std::size_t domains_with_sharp_domain_angle = 0;  // a domain-interior angle < 10 degrees
  std::size_t sharp_domain_angles = 0;
  std::size_t domains_with_notch = 0;               // a domain-interior angle > 350 degrees
  std::size_t collinear_vertices = 0, domains_with_collinear = 0;
  std::size_t axis_edges = 0, diagonal_edges = 0, other_edges = 0;
  std::size_t domains_with_diagonal = 0, domains_with_axis = 0;
  std::size_t reflex_vertices = 0, domains_with_reflex = 0;
  std::size_t domains_with_holes = 0, holes = 0;
  std::size_t multi_polygon = 0, islands = 0;
  std::size_t outer_ccw = 0, outer_cw = 0, hole_ccw = 0, hole_cw = 0;
  std::size_t negative_coordinates = 0, fractional_coordinates = 0;
  std::size_t hole_listed_before_an_outer = 0;
  std::size_t max_vertices = 0;
};

/// tan(10 degrees) = 0.176327..., bounded above by 0.17633.
const Rational tan10 = Rational(17633) / Rational(100000);

void count_features(const Raw_domain& d, Feature_counts& c) {
  const std::vector<int> depth = nonobtuse::test::ring_depths(d);
  bool sharp = false, notch = false, collinear = false, diagonal = false, axis = false, reflex = false;
  std::size_t holes = 0, top_outers = 0, verts = 0;
  bool seen_outer = false, hole_first = false;
  for (std::size_t k = 0; k < d.rings.size(); ++k) {
    const Raw_ring& r = d.rings[k];
    const int ori = nonobtuse::test::ring_orientation(r);
    const bool outer = r.role == Role::outer;
    if (outer) seen_outer = true;
    else if (!seen_outer) hole_first = true;
    if (outer) (ori > 0 ? c.outer_ccw : c.outer_cw)++;
    else (ori > 0 ? c.hole_ccw : c.hole_cw)++;
    if (!outer) ++holes;
    if (outer && depth[k] == 0) ++top_outers;
    if (outer && depth[k] >= 2) ++c.islands;
    const std::size_t n = r.points.size();
    verts += n;
    for (std::size_t i = 0; i < n; ++i) {
      const Rational_point& u = r.points[(i + n - 1) % n];
      const Rational_point& v = r.points[i];
      const Rational_point& w = r.points[(i + 1) % n];
      const Rational cr = cross(v, u, w), dt = dot(v, u, w);
      // cross(v, u, w) > 0 <=> u -> v -> w turns right; the domain lies left of a
      // ccw outer ring and right of a ccw hole.
      const int turn = (cr < 0) - (cr > 0);  // sign of orient(u, v, w)
      const int side = turn * ori * (outer ? 1 : -1);
      const bool small = dt > 0 && abs_r(cr) < tan10 * dt;  // geometric angle < 10 degrees
      if (small && side > 0) { sharp = true; ++c.sharp_domain_angles; }
      if (small && side < 0) notch = true;
      if (cr == 0) { collinear = true; ++c.collinear_vertices; }
      if (side < 0) { reflex = true; ++c.reflex_vertices; }
      const Rational dx = w.x - v.x, dy = w.y - v.y;
      if (dx == 0 || dy == 0) { axis = true; ++c.axis_edges; }
      else if (abs_r(dx) == abs_r(dy)) { diagonal = true; ++c.diagonal_edges; }
      else ++c.other_edges;
      if (v.x < 0 || v.y < 0) ++c.negative_coordinates;
      if (!is_integer(v.x) || !is_integer(v.y)) ++c.fractional_coordinates;
    }
  }
  c.domains_with_sharp_domain_angle += sharp;
  c.domains_with_notch += notch;
  c.domains_with_collinear += collinear;
  c.domains_with_diagonal += diagonal;
  c.domains_with_axis += axis;
  c.domains_with_reflex += reflex;
  c.domains_with_holes += holes > 0;
  c.holes += holes;
  c.multi_polygon += top_outers >= 2;
  c.hole_listed_before_an_outer += hole_first;
  c.max_vertices = std::max(c.max_vertices, verts);
}

std::size_t total_vertices(const Raw_domain& d) {
  std::size_t n = 0;
  for (const Raw_ring& r : d.rings) n += r.points.size();
  return n;
}

}  // namespace

TEST_CASE("random domains: seeds 0..1999 are valid, labelled, small and dyadic", "[random]") {
  Feature_counts c;
  for (std::uint64_t seed = 0; seed < seed_count; ++seed) {
    const Raw_domain d = random_domain(seed);
    INFO(describe(d));
    std::string why;
    const bool ok = is_valid_domain_bruteforce(d, &why);
    INFO(why);
    REQUIRE(ok);
    REQUIRE(total_vertices(d) <= 40);
    REQUIRE(d.hole_points.empty());
    REQUIRE(d.source == "random_domain(seed=" + std::to_string(seed) + ")");
    std::size_t outers = 0, holes = 0;
    for (std::size_t k = 0; k < d.rings.size(); ++k) {
      const Raw_ring& r = d.rings[k];
      REQUIRE(r.role != Role::unknown);
      outers += r.role == Role::outer;
      holes += r.role == Role::hole;
      REQUIRE(r.points.size() >= 3);
      REQUIRE(r.labels.size() == r.points.size());
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        REQUIRE(r.labels[i] == "ring " + std::to_string(k) + " vertex " + std::to_string(i));
        REQUIRE(is_power_of_two_denominator(r.points[i].x));
        REQUIRE(is_power_of_two_denominator(r.points[i].y));
      }
    }
    REQUIRE(outers >= 1);
    REQUIRE(holes <= 3);
    count_features(d, c);
  }

  // Reported with any failing CHECK below (INFO), silent otherwise.
  INFO("features over " << seed_count << " seeds: sharp(<10deg) domains " << c.domains_with_sharp_domain_angle
       << " (angles " << c.sharp_domain_angles << "), notch domains " << c.domains_with_notch
       << ", collinear domains " << c.domains_with_collinear << " (vertices " << c.collinear_vertices << ")"
       << ", edges axis/45deg/other " << c.axis_edges << "/" << c.diagonal_edges << "/" << c.other_edges
       << ", reflex domains " << c.domains_with_reflex << ", domains with holes " << c.domains_with_holes
       << " (holes " << c.holes << "), multi-polygon " << c.multi_polygon << ", islands " << c.islands
       << ", outer ccw/cw " << c.outer_ccw << "/" << c.outer_cw << ", hole ccw/cw " << c.hole_ccw << "/"
       << c.hole_cw << ", negative coords " << c.negative_coordinates << ", fractional coords "
       << c.fractional_coordinates << ", hole listed first " << c.hole_listed_before_an_outer
       << ", max vertices " << c.max_vertices);

  // Every feature must show up in a fair share of the seeds (thresholds well below the observed counts).
  CHECK(c.domains_with_sharp_domain_angle >= seed_count / 10);
  CHECK(c.domains_with_notch >= seed_count / 20);
  CHECK(c.domains_with_collinear >= seed_count / 5);
  CHECK(c.domains_with_axis >= seed_count / 2);
  CHECK(c.domains_with_diagonal >= seed_count / 5);
  CHECK(c.other_edges >= seed_count);
  CHECK(c.domains_with_reflex >= seed_count / 4);
  CHECK(c.domains_with_holes >= seed_count / 2);
  CHECK(c.multi_polygon >= seed_count / 20);
  CHECK(c.islands >= seed_count / 100);
  CHECK(c.outer_ccw >= seed_count / 4);
  CHECK(c.outer_cw >= seed_count / 4);
  CHECK(c.hole_ccw >= seed_count / 5);
  CHECK(c.hole_cw >= seed_count / 5);
  CHECK(c.negative_coordinates >= seed_count / 10);
  CHECK(c.fractional_coordinates >= seed_count);
  CHECK(c.hole_listed_before_an_outer >= seed_count / 10);
}

TEST_CASE("random domains: angle and clearance bounds hold exactly", "[random]") {
  // Angle: every geometric angle between consecutive edges has tan >= 1/12 (about 4.76 degrees),
  // i.e. never dot > 0 with 12 |cross| < dot. Clearance: the distance from a vertex to an edge not
  // incident to it or to its neighbours is >= 1 grid unit = 2^-d in world units. The domain spans at
  // most 2^k <= 2^8 grid units, so 1 grid unit >= extent / 2^8 (extent = max(width, height)), which
  // is the bound checked here.
  bool some_angle_below_6deg = false;
  for (std::uint64_t seed = 0; seed < seed_count; seed += 3) {
    const Raw_domain d = random_domain(seed);
    INFO(describe(d));
    Rational x0 = d.rings[0].points[0].x, x1 = x0, y0 = d.rings[0].points[0].y, y1 = y0;
    for (const Raw_ring& r : d.rings)
      for (const Rational_point& p : r.points) {
        x0 = std::min(x0, p.x); x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y); y1 = std::max(y1, p.y);
      }
    const Rational ext = std::max(x1 - x0, y1 - y0);
    const Rational c2 = ext * ext / Rational(1 << 16);
    for (std::size_t k = 0; k < d.rings.size(); ++k) {
      const auto& R = d.rings[k].points;
      const std::size_t n = R.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Rational cr = cross(R[i], R[(i + n - 1) % n], R[(i + 1) % n]);
        const Rational dt = dot(R[i], R[(i + n - 1) % n], R[(i + 1) % n]);
        INFO("ring " << k << " vertex " << i);
        REQUIRE_FALSE((dt > 0 && Rational(12) * abs_r(cr) < dt));
        // tan(6 degrees) < 0.10511
        if (dt > 0 && abs_r(cr) < Rational(10511) / Rational(100000) * dt) some_angle_below_6deg = true;
        for (std::size_t s = 0; s < d.rings.size(); ++s) {
          const auto& S = d.rings[s].points;
          const std::size_t m = S.size();
          for (std::size_t j = 0; j < m; ++j) {
            const std::size_t j1 = (j + 1) % m;
            auto near = [&](std::size_t v) { return v == i || v == (i + 1) % n || v == (i + n - 1) % n; };
            if (s == k && (near(j) || near(j1))) continue;
            const Rational_point &a = S[j], &b = S[j1], &p = R[i];
            const Rational t = dot(a, b, p), len2 = dot(a, b, b);
            Rational dist2;
            if (t <= 0) dist2 = dot(a, p, p);
            else if (t >= len2) dist2 = dot(b, p, p);
            else { const Rational c = cross(a, b, p); dist2 = c * c / len2; }
            INFO("edge: ring " << s << " edge " << j);
            REQUIRE(dist2 >= c2);
          }
        }
      }
    }
  }
  CHECK(some_angle_below_6deg);
}

TEST_CASE("random domains: deterministic and reproducible", "[random]") {
  for (std::uint64_t seed : {0ULL, 1ULL, 17ULL, 999ULL, 123456789ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    const Raw_domain a = random_domain(seed), b = random_domain(seed);
    REQUIRE(canonical(a) == canonical(b));
    REQUIRE(describe(a) == describe(b));
  }
  // Different seeds give different domains (almost always).
  std::set<std::string> distinct;
  for (std::uint64_t seed = 0; seed < 200; ++seed) distinct.insert(canonical(random_domain(seed)));
  CHECK(distinct.size() >= 195);

  // Golden fingerprint of seeds 0..99: the generator uses only mt19937_64's raw output and integer
  // arithmetic, so this value is the same with every compiler and standard library. It changes only
  // when the generator is changed on purpose; then update it (and say so in the change).
  std::uint64_t h = 1469598103934665603ULL;
  for (std::uint64_t seed = 0; seed < 100; ++seed) h = fnv1a(canonical(random_domain(seed)), h);
  CHECK(h == 0x122e297846d50107ULL);
}

TEST_CASE("random domains: options are honoured", "[random]") {
  SECTION("no holes") {
    Random_domain_options opt;
    opt.max_holes = 0;
    opt.island_percent = 100;
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
      const Raw_domain d = random_domain(seed, opt);
      std::string why;
      INFO(describe(d));
      REQUIRE(is_valid_domain_bruteforce(d, &why));
      for (const Raw_ring& r : d.rings) REQUIRE(r.role == Role::outer);
    }
  }
  SECTION("few vertices, many features") {
    Random_domain_options opt;
    opt.max_vertices = 12;
    opt.spike_percent = 100;
    opt.collinear_percent = 100;
    opt.multi_polygon_percent = 50;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      const Raw_domain d = random_domain(seed, opt);
      std::string why;
      INFO(describe(d) << " " << why);
      REQUIRE(is_valid_domain_bruteforce(d, &why));
      REQUIRE(total_vertices(d) <= 12);
    }
  }
  SECTION("integer, untranslated coordinates on a fixed grid") {
    Random_domain_options opt;
    opt.min_grid_bits = opt.max_grid_bits = 5;
    opt.max_denominator_bits = 0;
    opt.translate = false;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      const Raw_domain d = random_domain(seed, opt);
      std::string why;
      INFO(describe(d) << " " << why);
      REQUIRE(is_valid_domain_bruteforce(d, &why));
      for (const Raw_ring& r : d.rings)
        for (const Rational_point& p : r.points) {
          REQUIRE(is_integer(p.x));
          REQUIRE(is_integer(p.y));
          REQUIRE(p.x >= 0);
          REQUIRE(p.y >= 0);
          REQUIRE(p.x <= 32);
          REQUIRE(p.y <= 32);
        }
    }
  }
  SECTION("big grid, many holes") {
    Random_domain_options opt;
    opt.min_grid_bits = opt.max_grid_bits = 12;
    opt.max_holes = 8;
    opt.max_vertices = 80;
    std::size_t max_holes_seen = 0;
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
      const Raw_domain d = random_domain(seed, opt);
      std::string why;
      INFO(describe(d) << " " << why);
      REQUIRE(is_valid_domain_bruteforce(d, &why));
      REQUIRE(total_vertices(d) <= 80);
      std::size_t holes = 0;
      for (const Raw_ring& r : d.rings) holes += r.role == Role::hole;
      REQUIRE(holes <= 8);
      max_holes_seen = std::max(max_holes_seen, holes);
    }
    CHECK(max_holes_seen >= 5);
  }
}

TEST_CASE("brute-force oracle accepts crafted valid domains", "[random]") {
  std::string why;
  SECTION("square, either orientation") {
    Raw_domain d = domain({square(0, 0, 4, 4, Role::outer)});
    CHECK(is_valid_domain_bruteforce(d, &why));
    std::reverse(d.rings[0].points.begin(), d.rings[0].points.end());
    CHECK(is_valid_domain_bruteforce(d, &why));
  }
  SECTION("collinear vertices, hole, island, second polygon, unknown roles, non-dyadic") {
    Raw_domain d = domain({
        ring({P(0, 0), P(5, 0), P(10, 0), P(10, 10), P(0, 10), P(0, 5)}, Role::outer),
        square(2, 2, 8, 8, Role::hole),
        square(4, 4, 6, 6, Role::outer),
        ring({Q(34, 3, 0, 1), Q(40, 3, 0, 1), P(13, 5)}, Role::unknown),
    });
    std::reverse(d.rings[1].points.begin(), d.rings[1].points.end());
    INFO(why);
    CHECK(is_valid_domain_bruteforce(d, &why));
    d.rings[1].role = Role::unknown;  // nesting decides
    CHECK(is_valid_domain_bruteforce(d, &why));
  }
  SECTION("hole point inside a hole") {
    Raw_domain d = domain({square(0, 0, 10, 10, Role::unknown), square(2, 2, 8, 8, Role::unknown)});
    d.hole_points.push_back(Q(1, 2, 1, 1) /* (1/2, 1) is in the domain */);
    CHECK_FALSE(is_valid_domain_bruteforce(d, &why));
    d.hole_points = {P(3, 3)};
    CHECK(is_valid_domain_bruteforce(d, &why));
  }
}

TEST_CASE("brute-force oracle rejects crafted invalid domains", "[random]") {
  std::string why;
  auto rejects = [&why](const Raw_domain& d, const std::string& reason) {
    why.clear();
    const bool ok = is_valid_domain_bruteforce(d, &why);
    INFO("expected: " << reason << "; got: " << why);
    CHECK_FALSE(ok);
    CHECK(why.find(reason) != std::string::npos);
  };
  rejects(domain({}), "no rings");
  rejects(domain({ring({P(0, 0), P(1, 0)}, Role::outer)}), "vertices (< 3)");
  rejects(domain({ring({P(0, 0), P(4, 0), P(0, 4), P(4, 4)}, Role::outer)}), "not simple");  // bow tie
  rejects(domain({ring({P(0, 0), P(4, 0), P(2, 0), P(2, 3)}, Role::outer)}), "fold back");
  rejects(domain({ring({P(0, 0), P(4, 0), P(4, 4), P(0, 4), P(0, 0)}, Role::outer)}), "duplicate vertex");
  // Figure eight: the ring passes twice through (2, 2).
  rejects(domain({ring({P(0, 0), P(2, 2), P(4, 0), P(4, 4), P(2, 2), P(0, 4)}, Role::outer)}), "duplicate vertex");
  // A notch whose tip touches the opposite (non-adjacent) edge.
  rejects(domain({ring({P(0, 0), P(8, 0), P(8, 8), P(5, 8), P(4, 0), P(3, 8), P(0, 8)}, Role::outer)}),
          "not simple");
  // Two edges of one ring overlap along y = 0 (non-adjacent, collinear).
  rejects(domain({ring({P(0, 0), P(6, 0), P(6, 4), P(5, 4), P(5, -2), P(3, -2), P(3, 0), P(4, 0), P(4, 3),
                        P(1, 3), P(1, 4), P(0, 4)},
                       Role::outer)}),
          "not simple");
  // Rings crossing each other.
  rejects(domain({square(0, 0, 4, 4, Role::outer), square(2, 2, 6, 6, Role::outer)}), "touch or cross");
  // Rings touching: a vertex of one on an edge of the other.
  rejects(domain({square(0, 0, 2, 2, Role::outer), ring({P(2, 1), P(4, 0), P(4, 2)}, Role::outer)}),
          "touch or cross");
  // Rings sharing a vertex.
  rejects(domain({square(0, 0, 2, 2, Role::outer), square(2, 2, 4, 4, Role::outer)}), "duplicate vertex");
  // A hole touching its outer ring from inside.
  rejects(domain({square(0, 0, 8, 8, Role::outer), ring({P(0, 4), P(3, 3), P(3, 5)}, Role::hole)}),
          "touch or cross");
  // Hole sharing a collinear piece of boundary with its outer ring.
  rejects(domain({square(0, 0, 8, 8, Role::outer), square(2, 0, 4, 2, Role::hole)}), "touch or cross");
  // A hole outside its outer ring.
  rejects(domain({square(0, 0, 4, 4, Role::outer), square(6, 6, 8, 8, Role::hole)}), "declared hole");
  // A hole alone.
  rejects(domain({square(6, 6, 8, 8, Role::hole)}), "declared hole");
  // An outer ring directly inside an outer ring.
  rejects(domain({square(0, 0, 8, 8, Role::outer), square(2, 2, 4, 4, Role::outer)}), "declared outer");
  // A hole inside a hole.
  rejects(domain({square(0, 0, 10, 10, Role::outer), square(2, 2, 8, 8, Role::hole), square(4, 4, 6, 6, Role::hole)}),
          "declared hole");
  // Hole points: on a ring, in the domain, outside everything.
  {
    Raw_domain d = domain({square(0, 0, 10, 10, Role::outer), square(2, 2, 8, 8, Role::hole)});
    d.hole_points = {P(2, 5)};
    rejects(d, "lies on ring");
    d.hole_points = {P(1, 1)};
    rejects(d, "not inside a hole");
    d.hole_points = {P(20, 1)};
    rejects(d, "not inside a hole");
  }
  // Exactness: a hole vertex 2^-60 away from the outer ring is fine, on it is not.
  {
    const Rational eps(std::ldexp(1.0, -60));  // exactly 2^-60
    Raw_domain d = domain({square(0, 0, 8, 8, Role::outer),
                           ring({{Rational(eps), Rational(4)}, P(3, 3), P(3, 5)}, Role::hole)});
    CHECK(is_valid_domain_bruteforce(d, &why));
    d.rings[1].points[0].x = 0;
    rejects(d, "touch or cross");
    d.rings[1].points[0].x = -eps;
    rejects(d, "touch or cross");
  }
}

TEST_CASE("brute-force oracle rejects mutated random domains", "[random]") {
  std::size_t moved_holes = 0, snapped = 0;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const Raw_domain d = random_domain(seed);
    INFO(describe(d));
    REQUIRE(is_valid_domain_bruteforce(d));
    // A copy of a ring duplicates all of its vertices.
    Raw_domain twice = d;
    twice.rings.push_back(d.rings.back());
    CHECK_FALSE(is_valid_domain_bruteforce(twice));
    // A copy shifted by half the extent to the far right (beyond every ring) as a hole: outside everything.
    Rational xmax = d.rings[0].points[0].x, xmin = xmax;
    for (const Raw_ring& r : d.rings)
      for (const Rational_point& p : r.points) { xmax = std::max(xmax, p.x); xmin = std::min(xmin, p.x); }
    for (std::size_t k = 0; k < d.rings.size(); ++k) {
      if (d.rings[k].role != Role::hole) continue;
      Raw_domain m = d;
      for (Rational_point& p : m.rings[k].points) p.x += xmax - xmin + 1;
      CHECK_FALSE(is_valid_domain_bruteforce(m));
      ++moved_holes;
      // Put the hole's first vertex onto a vertex of another ring: shared vertex.
      Raw_domain s = d;
      s.rings[k].points[0] = d.rings[(k + 1) % d.rings.size()].points[0];
      CHECK_FALSE(is_valid_domain_bruteforce(s));
      ++snapped;
      break;
    }
    // Reversing a ring or rotating its first vertex keeps it valid.
    Raw_domain rev = d;
    std::reverse(rev.rings[0].points.begin(), rev.rings[0].points.end());
    std::rotate(rev.rings[0].points.begin(), rev.rings[0].points.begin() + 1, rev.rings[0].points.end());
    CHECK(is_valid_domain_bruteforce(rev));
    // Flipping roles makes it invalid.
    Raw_domain flip = d;
    flip.rings[0].role = flip.rings[0].role == Role::outer ? Role::hole : Role::outer;
    CHECK_FALSE(is_valid_domain_bruteforce(flip));
  }
  CHECK(moved_holes >= 200);
  CHECK(snapped == moved_holes);
}

TEST_CASE("random domains: describe and write_svg", "[random]") {
  const Raw_domain d = random_domain(7);
  const std::string line = describe(d);
  CHECK(line.find("random_domain(seed=7)") == 0);
  CHECK(line.find('\n') == std::string::npos);
  CHECK(line.find(std::to_string(d.rings.size()) + " ring(s)") != std::string::npos);
  std::ostringstream os;
  nonobtuse::test::write_svg(d, os);
  const std::string svg = os.str();
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  std::size_t polygons = 0;
  for (std::size_t pos = 0; (pos = svg.find("<polygon", pos)) != std::string::npos; ++pos) ++polygons;
  CHECK(polygons == d.rings.size());
}

// Not run by default: ./test_domain "[.svg]" writes /tmp/rnd_<seed>.svg for seeds 0..5.
TEST_CASE("random domains: dump SVGs of seeds 0..5 to /tmp", "[.svg]") {
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    std::ofstream f("/tmp/rnd_" + std::to_string(seed) + ".svg");
    REQUIRE(f.good());
    nonobtuse::test::write_svg(random_domain(seed), f);
  }
}
