// The statistics stage (mesh_statistics.h) against a plain loop: every
// triangle classified exactly and reported from its nearest doubles, no
// memo, no flags, one thread; and the grid-shape memo (grid_shape_memo.h)
// it and the rounding use: one entry for a shape at every power-of-two
// scale, and common shapes that do not evict each other.
#include "support/domain_table.h"
#include "support/random_domains.h"

#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/mesh/grid_shape_memo.h>
#include <nonobtuse/internal/mesh/mesh_statistics.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <string>

using namespace nonobtuse;

namespace {

bool same(const internal::Integer_triangle_classes& a, const internal::Integer_triangle_classes& b) {
  return a.orientation == b.orientation && a.angle == b.angle;
}

/// right_triangles, min_angle and max_angle the simple way.
void check_statistics(const Exact_mesh_2& m, const Mesh_statistics& s) {
  internal::Rounding_options ro;
  ro.keep_nearest = true;
  const internal::Double_rounding dr = internal::round_to_doubles(m, ro);
  const internal::Vertex_doubles none;
  std::size_t rights = 0;
  double lo = 180, hi = 0;
  for (const auto& f : m.triangles) {
    const std::array<const std::array<double, 2>*, 3> p = {&dr.nearest.xy[f[0]], &dr.nearest.xy[f[1]], &dr.nearest.xy[f[2]]};
    const internal::mesh_statistics_detail::Triangle_report r = internal::mesh_statistics_detail::report_triangle(
        m.vertices, f, internal::classify_mesh_triangle(m.vertices, none, f), p);
    rights += r.right;
    lo = std::min(lo, r.min_angle);
    hi = std::max(hi, r.max_angle);
  }
  REQUIRE(s.right_triangles == rights);
  REQUIRE(s.min_angle == lo);  // the same doubles, not close ones
  REQUIRE(s.max_angle == hi);
  REQUIRE(s.non_double_vertices == dr.non_double_vertices);
}

}  // namespace

TEST_CASE("statistics: the memoised, chunked stage equals the plain loop", "[mesh][statistics]") {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    INFO("seed " << seed);
    Mesher_options o;
    o.threads = 2;
    const Quadtree_mesher_2 mesher(Polygonal_domain_2<>(test::random_domain(seed)), o);
    check_statistics(mesher.mesh(), mesher.statistics());
  }
  // cgal_lettre_A_2 (non-double vertices, right angles at them) and
  // earcut_eberly6 (a frame whose origin is 2^64 grid units).
  std::size_t checked = 0;
  for (const auto& d : test::shared_polygon_domains())
    if (std::string(d.file) == "cgal_lettre_A_2.poly" || std::string(d.file) == "earcut_eberly6.poly") {
      INFO(d.file);
      for (unsigned threads : {1u, 2u}) {
        Mesher_options o;
        o.threads = threads;
        const Quadtree_mesher_2 mesher(Polygonal_domain_2<>(read_domain_file(test::domain_path(d.file)), test::options_for(d)), o);
        check_statistics(mesher.mesh(), mesher.statistics());
        CHECK(mesher.statistics().non_double_vertices > 0);
        ++checked;
      }
    }
  CHECK(checked == 4);
}

TEST_CASE("statistics: the grid-shape memo keys a shape at every power-of-two scale, reflections apart",
          "[mesh][statistics]") {
  internal::Grid_shape_memo<internal::Integer_triangle_classes> memo;
  std::size_t computed = 0;
  auto classes = [&](const internal::Integer_triangle& t) {
    ++computed;
    return internal::classes_of(t);
  };
  // A right triangle and its point reflection (both common in a quadtree
  // mesh), at scales 2^0 to 2^40: two computations in all.
  for (int k = 0; k <= 40; ++k)
    for (int sign : {1, -1}) {
      const std::int64_t s = sign * (std::int64_t(1) << k);
      const internal::Integer_triangle t = {0, 0, s, -s, s, s};
      REQUIRE(same(memo.get(t, classes), internal::classes_of(t)));
    }
  CHECK(computed == 2);
  // ne50_afroeurasia's four commonest shapes (two and their reflections),
  // interleaved at random scales: they keep their entries.
  std::mt19937_64 rng(47);
  computed = 0;
  const std::array<std::array<std::int64_t, 4>, 4> common = {{{1, -1, 1, 1}, {-1, 1, -1, -1}, {-1, -1, 1, -1}, {1, 1, -1, 1}}};
  for (int n = 0; n < 1000; ++n) {
    const auto& c = common[rng() % 4];
    const std::int64_t s = std::int64_t(1) << (rng() % 50);
    const internal::Integer_triangle t = {0, 0, c[0] * s, c[1] * s, c[2] * s, c[3] * s};
    REQUIRE(same(memo.get(t, classes), internal::classes_of(t)));
  }
  CHECK(computed == 2);  // (the first two are the right triangle above, still kept)
  // Random shapes at random scales: whatever hits or misses, the classes of the shape asked for.
  for (int n = 0; n < 100000; ++n) {
    const int k = int(rng() % 30);
    internal::Integer_triangle t{0, 0, 0, 0, 0, 0};
    for (int i = 2; i < 6; ++i) t[std::size_t(i)] = (std::int64_t(rng() % 3) - 1) * (std::int64_t(1) << k);
    REQUIRE(same(memo.get(t, classes), internal::classes_of(t)));
  }
}
