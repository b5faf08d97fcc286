// Limits of big inputs (Resource_limits): the quadtree's size estimated from
// the input before building (internal/quadtree/size_estimate.h, after the
// paper's section 7: vertex depth as in Lemma 4, acute angles as in Lemma 5),
// the leaf count every split checks, and the adaptive mesh's refinements
// stopping at the limit as transactions that change nothing.
// (In the test_adaptivity executable: it links the adaptive mesh already.)
#include "support/domain_table.h"

#include <nonobtuse/Adaptive_quadtree_mesh_2.h>
#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/io/read_domain.h>

#include <catch2/catch.hpp>

#include <string>

using namespace nonobtuse;

namespace {

Raw_domain data_domain(const char* file) { return read_domain_file(test::domain_path(file)); }

Domain_options at_precision(int b) {
  Domain_options o;
  o.precision = b;
  return o;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Resource_limits leaves_at_most(std::size_t n) {
  Resource_limits l;
  l.max_leaves = n;
  return l;
}

}  // namespace

TEST_CASE("limits: the estimate before building is within a factor of two of the tree built", "[limits]") {
  // Shared domains of 300 to 26k leaves (larger ones in doc/quadtree.md). Not earcut_hilbert: its 3.3x over
  // (a curve on grid lines whose vertex chains are dense but need little balancing).
  for (const char* name :
       {"gmsh_t1_rectangle.poly", "cgal_lettre_A_2.poly", "triangle_A.poly", "burkardt_double_hex.poly",
        "naca0012.poly", "p2t_bird.poly", "burkardt_p08_pie_notch.poly"}) {
    const Polygonal_domain_2<> d(data_domain(name), at_precision(16));
    const Quadtree_2 qt(d);
    const double estimate = qt.size_estimate().total(), actual = double(qt.statistics().leaves);
    INFO(name << ": estimate " << estimate << ", built " << actual);
    CHECK(estimate >= actual / 2);
    CHECK(estimate <= actual * 2);
  }
}

TEST_CASE("limits: a tree estimated above the limit is refused before building, naming the estimate", "[limits]") {
  const Polygonal_domain_2<> d(data_domain("triangle_A.poly"), at_precision(16));  // about 3200 leaves estimated
  try {
    Quadtree_2 qt(d, leaves_at_most(1000));
    FAIL("not refused");
  } catch (const Leaf_limit_error& e) {
    const std::string w = e.what();
    INFO(w);
    CHECK(contains(w, "the quadtree would have about "));
    CHECK(contains(w, "from vertex depth"));
    CHECK(contains(w, "above the leaf limit 1000 (--max-leaves)"));
    CHECK(contains(w, "raise it with --max-leaves N or --memory-budget MB"));
  }
}

TEST_CASE("limits: the build stops before a split would pass the leaf limit", "[limits]") {
  // 4018 leaves built, about 3200 estimated: a limit between the two passes the
  // estimate and is met during the build.
  const Polygonal_domain_2<> d(data_domain("triangle_A.poly"), at_precision(16));
  try {
    Quadtree_2 qt(d, leaves_at_most(3500));
    FAIL("not stopped");
  } catch (const Leaf_limit_error& e) {
    const std::string w = e.what();
    INFO(w);
    CHECK(contains(w, "leaf limit reached: the quadtree has 3"));
    CHECK(contains(w, "(level "));
    CHECK(contains(w, "would pass the leaf limit 3500 (--max-leaves)"));
  }
  const Quadtree_2 enough(d, leaves_at_most(4018));
  CHECK(enough.statistics().leaves == 4018);
}

TEST_CASE("limits: a size bound's leaves enter the estimate", "[limits]") {
  const Polygonal_domain_2<> d(data_domain("cgal_lettre_A_2.poly"), at_precision(16));
  Mesher_options o;
  o.max_size = Rational(1, 20);  // about 5.8e7 leaves: refused at once, nothing allocated
  o.limits.max_leaves = 1000000;
  try {
    Quadtree_mesher_2<> m(d, o);
    FAIL("not refused");
  } catch (const Leaf_limit_error& e) {
    const std::string w = e.what();
    INFO(w);
    CHECK(contains(
        w, "from the size bound; mostly the size bound (every in-domain quad down to level 16)"));  // root side 2^11
  }
}

TEST_CASE("limits: the memory budget gives the leaf limit", "[limits]") {
  Resource_limits l;
  l.memory_budget_mb = 1;
  CHECK(l.leaf_limit() == (std::size_t(1) << 20) / bytes_per_leaf);
  l.max_leaves = 7;  // explicit leaves win
  CHECK(l.leaf_limit() == 7);
  // An adaptive mesh costs more a leaf than a static run: its default limit is lower,
  // and a cost the caller set is kept.
  Resource_limits a;
  a.memory_budget_mb = 64;
  CHECK(a.for_adaptive_mesh().leaf_limit() == 64 * ((std::size_t(1) << 20) / adaptive_bytes_per_leaf));
  CHECK(a.for_adaptive_mesh().leaf_limit() < a.leaf_limit());
  a.leaf_bytes = 100;
  CHECK(a.for_adaptive_mesh().leaf_limit() == 64 * ((std::size_t(1) << 20) / 100));
  CHECK(contains(a.describe(), "at 100 bytes a leaf"));
  const Resource_limits defaults;
  if (physical_memory_bytes() > 0) CHECK(defaults.budget_mb() == physical_memory_bytes() / 2 / (std::size_t(1) << 20));
  CHECK(contains(defaults.describe(), "half of physical memory"));
}

TEST_CASE("limits: refine_to_size stops at the leaf limit and changes nothing (section 6)", "[limits][adaptivity]") {
  const Polygonal_domain_2<> d(data_domain("burkardt_double_hex.poly"), at_precision(10));
  Adaptive_quadtree_mesh_2<> m(d);
  // Its tree counts a leaf at the adaptive mesh's cost.
  CHECK(m.quadtree().limits().bytes_of_a_leaf() == adaptive_bytes_per_leaf);
  CHECK(m.quadtree().limits().leaf_limit() == Resource_limits{}.for_adaptive_mesh().leaf_limit());
  const Exact_mesh_2 before = m.exact_mesh();
  const std::size_t nodes = m.quadtree().number_of_nodes(), leaves = m.quadtree().statistics().leaves;
  m.set_limits(leaves_at_most(leaves + 200));
  const Rational h = m.frame().side() / 256;
  try {
    m.refine_to_size([&](const Rational_point&) { return h; });
    FAIL("not stopped");
  } catch (const Leaf_limit_error& e) {
    INFO(e.what());
    CHECK(contains(e.what(), "would pass the leaf limit " + std::to_string(leaves + 200) + " (--max-leaves)"));
  }
  CHECK(m.quadtree().number_of_nodes() == nodes);
  CHECK(m.quadtree().statistics().leaves == leaves);
  const Exact_mesh_2 after = m.exact_mesh();
  CHECK(after.vertices == before.vertices);
  CHECK(after.triangles == before.triangles);
  // With room, the same refinement completes and the mesh checks exactly.
  m.set_limits(leaves_at_most(leaves * 100));
  const Mesh_changes ch = m.refine_to_size([&](const Rational_point&) { return h; });
  CHECK(ch.leaves_refined > 0);
  CHECK(m.quadtree().statistics().leaves > leaves + 200);
  const Mesh_check_result r = m.check();
  INFO(r.why);
  CHECK(r.ok);
}
