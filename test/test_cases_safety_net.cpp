// The safety net (doc/cases.md, "Safety net"), exercised by injecting a
// failing construction through the leaf dispatcher's test seam
// (internal/cases/leaf_dispatch.h, tamper_piece_for_tests): a piece with an
// obtuse triangle, or a set of triangles that does not tile its region, must
// be caught by the exact leaf check. The mesher then deepens the leaf and
// rebuilds (a fallback, reported to the visitor); when every rebuild fails
// too it stops after max_fallbacks deepenings with an error naming the leaf
// and its case. Every mesh made here is checked exactly.
#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/cases/leaf_dispatch.h>
#include <nonobtuse/internal/mesh/check_mesh.h>

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace {

using namespace nonobtuse;
namespace cases = nonobtuse::internal::cases;

/// How the injected construction fails, and how many pieces it spoils
/// (-1: all of them).
struct Injection {
  enum Kind { obtuse_triangle, missing_triangle } kind = obtuse_triangle;
  int remaining = 1;
  std::vector<std::string> spoiled;  ///< the case names it spoiled
};
Injection injection;

/// The spoiler: moves the first triangle's third vertex towards the midpoint
/// of the opposite side until the angle there is obtuse (exactly checked),
/// or drops the last triangle (a gap in the tiling).
void spoil(cases::Case_result& r) {
  if (injection.remaining == 0 || r.triangles.empty()) return;
  if (injection.remaining > 0) --injection.remaining;
  injection.spoiled.push_back(r.name);
  if (injection.kind == Injection::missing_triangle) {
    r.triangles.pop_back();
    return;
  }
  cases::Exact_triangle& t = r.triangles.front();
  const cases::Point& a = t.v[0];
  const cases::Point& b = t.v[1];
  const cases::Point mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
  t.right_by_construction = false;
  while (check_triangle(t) != nonobtuse::internal::Triangle_verdict::obtuse)
    t.v[2] = cases::Point{mid.x + (t.v[2].x - mid.x) / 2, mid.y + (t.v[2].y - mid.y) / 2};
}

/// Installs the spoiler for one scope (the seam is process-wide).
struct Inject {
  Inject(Injection::Kind k, int pieces) {
    injection = Injection{k, pieces, {}};
    cases::tamper_piece_for_tests = spoil;
  }
  ~Inject() { cases::tamper_piece_for_tests = nullptr; }
};

struct Fallback_log : Mesher_visitor {
  std::vector<std::string> messages;
  void fallback(const std::string& why) override { messages.push_back(why); }
};

/// A triangle with an acute corner: boundary leaves of both kinds (one
/// edge, two edges), few leaves.
Polygonal_domain_2<> domain() {
  Raw_domain raw;
  raw.rings.push_back({{{Rational(0), Rational(0)}, {Rational(10), Rational(0)}, {Rational(3), Rational(7)}}, {}});
  return Polygonal_domain_2<>(raw);
}

Mesher_options options(Fallback_log& log, int max_fallbacks) {
  Mesher_options o;
  o.threads = 1;
  o.visitor = &log;
  o.max_fallbacks = max_fallbacks;
  return o;
}

}  // namespace

TEST_CASE("safety net: an injected obtuse triangle or gap is caught, the leaf deepened, the mesh still exact",
          "[cases][safety-net]") {
  const Polygonal_domain_2<> d = domain();
  for (const Injection::Kind kind : {Injection::obtuse_triangle, Injection::missing_triangle}) {
    INFO((kind == Injection::obtuse_triangle ? "obtuse triangle" : "missing triangle"));
    Fallback_log log;
    std::size_t fallbacks = 0;
    {
      const Inject inject(kind, 1);
      const Quadtree_mesher_2<> m(d, options(log, 8));
      REQUIRE(injection.spoiled.size() == 1);
      const auto r = check_mesh(m.mesh(), m.rings());
      INFO(r.why);
      REQUIRE(r.ok);
      fallbacks = m.statistics().fallbacks;
    }
    CHECK(fallbacks == 1);
    REQUIRE(log.messages.size() == 1);
    CHECK_THAT(log.messages[0], Catch::Contains("leaf triangulation failed at"));
    CHECK_THAT(log.messages[0], Catch::Contains("case " + injection.spoiled[0]));
    if (kind == Injection::obtuse_triangle)
      CHECK_THAT(log.messages[0], Catch::Contains("obtuse"));
    else  // caught by the tiling check, not the triangle check
      CHECK_THAT(log.messages[0], !Catch::Contains("obtuse") && (Catch::Contains("edge") || Catch::Contains("segment")));
  }
  // Without an injection the same domain needs no fallback: the one above was ours.
  Fallback_log log;
  const Quadtree_mesher_2<> m(d, options(log, 8));
  CHECK(m.statistics().fallbacks == 0);
  CHECK(log.messages.empty());
  CHECK(check_mesh(m.mesh(), m.rings()).ok);
}

TEST_CASE("safety net: a construction that always fails stops after max_fallbacks, naming the leaf and its case",
          "[cases][safety-net]") {
  const Polygonal_domain_2<> d = domain();
  Fallback_log log;
  const Inject inject(Injection::obtuse_triangle, -1);
  try {
    const Quadtree_mesher_2<> m(d, options(log, 2));
    FAIL("the mesher accepted a mesh with an injected obtuse triangle");
  } catch (const Error& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK_THAT(what, Catch::Contains("leaf triangulation failed at"));
    CHECK_THAT(what, Catch::Contains("(after 2 fallback deepenings)"));
    CHECK_THAT(what, Catch::Contains("case " + injection.spoiled.back()));
  }
  CHECK(log.messages.size() == 2);
}
