// Section 6: the live mesh. Every operation's changed region is checked
// exactly by the mesh itself (per leaf and for conformity); these tests add
// the whole-mesh check (check_mesh: counter-clockwise, no obtuse angle, the
// triangles tile the domain exactly), replay each change set against the
// previous mesh, and check transactions, coarsening and point location.
#include "support/cgal_mesh_compare.h"
#include "support/domain_table.h"
#include "support/quadtree_checks.h"
#include "support/random_domains.h"

#include <nonobtuse/Adaptive_quadtree_mesh_2.h>
#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/adapt/propagation.h>

#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>

using namespace nonobtuse;

namespace {

using Mesh = Adaptive_quadtree_mesh_2<>;

/// The mesh as id -> (world vertex triple), to replay change sets against.
struct Snapshot {
  std::map<std::uint32_t, std::array<std::uint32_t, 3>> triangles;
  std::map<std::uint32_t, Rational_point> vertices;
};

Snapshot snapshot(const Mesh& m) {
  Snapshot s;
  for (std::uint32_t t = 0; t < m.triangle_slots(); ++t)
    if (m.is_triangle(t)) s.triangles[t] = m.triangle(t);
  for (std::uint32_t v = 0; v < m.vertex_slots(); ++v)
    if (m.is_vertex(v)) s.vertices[v] = m.point(v);
  return s;
}

/// Applies a change set to the previous snapshot; with `compare`, the result
/// must be the current mesh.
void replay(Snapshot& s, const Mesh& m, const Mesh_changes& c, bool compare) {
  bool ok = true;
  for (std::uint32_t t : c.triangles_removed) ok &= s.triangles.erase(t) == 1;
  for (std::uint32_t v : c.vertices_removed) ok &= s.vertices.erase(v) == 1;
  for (std::uint32_t v : c.vertices_added) ok &= s.vertices.emplace(v, m.point(v)).second;
  for (std::uint32_t t : c.triangles_added) ok &= s.triangles.emplace(t, m.triangle(t)).second;
  REQUIRE(ok);  // every removed id was there, every added id was free
  if (!compare) return;
  const Snapshot now = snapshot(m);
  REQUIRE(s.triangles == now.triangles);
  REQUIRE(s.vertices == now.vertices);
}

void require_valid(const Mesh& m) {
  const Mesh_check_result r = m.check();
  INFO(r.why);
  REQUIRE(r.ok);
  REQUIRE(r.triangles == m.number_of_triangles());
}

/// The in-domain leaves of the mesh's quadtree.
std::vector<std::int32_t> in_domain_leaves(const Mesh& m) {
  std::vector<std::int32_t> out;
  for (std::int32_t n : m.quadtree().leaves())
    if (m.quadtree().node(n).in_domain()) out.push_back(n);
  return out;
}

Raw_domain shared(const char* file) { return read_domain_file(test::domain_path(file)); }

Domain_options precision(int b) {
  Domain_options o;
  o.precision = b;
  return o;
}

/// One random operation of the mix these tests run, near the base level:
/// refine a leaf, coarsen its parent, refine a disk or coarsen a box. False
/// (and nothing done) when the drawn leaf is already 4 levels below its base.
bool random_operation(Mesh& m, std::mt19937_64& rng, Mesh_changes& ch) {
  const std::vector<std::int32_t> leaves = in_domain_leaves(m);
  const std::int32_t n = leaves[rng() % leaves.size()];
  const int kind = int(rng() % 8);
  if (kind < 3) {
    if (m.quadtree().node(n).cell().level + 1 > m.base_level(n) + 4) return false;  // stay near the base level
    ch = m.refine_leaf(n);
    CHECK(ch.leaves_refined >= 1);
  } else if (kind < 6) {
    ch = m.coarsen_leaves({n});
  } else if (kind == 6) {
    const Cell& cell = m.quadtree().node(n).cell();
    const Rational_point p = m.frame().world(cell.center());
    const Rational r = m.frame().side() / Rational(std::int64_t(1) << std::min(cell.level + 1, 62));
    ch = m.refine(Cell_selection::disk(p.x, p.y, r), std::min(cell.level + 1, m.base_level(n) + 3));
  } else {
    const Cell& cell = m.quadtree().node(n).cell();
    const Rational_point p = m.frame().world(cell.center());
    const Rational r = m.frame().side() / Rational(std::int64_t(1) << std::max(cell.level - 2, 0));
    ch = m.coarsen(Cell_selection::box(p.x - r, p.y - r, p.x + r, p.y + r));
  }
  return true;
}

/// The live mesh against a static rebuild of its own quadtree: the static
/// mesher's leaf loop (Quadtree_mesher_2::fill_chunk: interior patterns on
/// the grid, the other leaves through the case dispatch, here its GMP entry
/// point triangulate_leaf) run on m.quadtree(). Leaf by leaf the same
/// triangles with the same vertices in the same order, exactly (the live
/// mesh keeps its vertices in fixed-width forms, the rebuild in GMP
/// rationals); and the live mesh shares vertices by exact identity: as many
/// as the rebuild has distinct points.
void require_same_as_static_rebuild(const Mesh& m) {
  const Quadtree_2& qt = m.quadtree();
  using Triple = std::array<Rational_point, 3>;
  std::set<Rational_point, internal::Point_less> points;
  std::size_t triangles = 0;
  std::vector<std::array<Grid_point, 3>> grid;
  for (std::int32_t n : qt.leaves()) {
    if (!qt.node(n).in_domain()) continue;
    std::vector<Triple> rebuilt;
    if (qt.node(n).cls == Quad_class::interior) {
      grid.clear();
      internal::cases::triangulate_interior_leaf_on_grid(qt, n, grid);
      for (const auto& t : grid) {
        Triple r;
        for (std::size_t i = 0; i < 3; ++i) r[i] = {Rational(t[i].x), Rational(t[i].y)};
        rebuilt.push_back(r);
      }
    } else {
      for (const Exact_triangle& t : internal::cases::triangulate_leaf(qt, n, /*verify=*/true).triangles)
        rebuilt.push_back(t.v);
    }
    std::vector<Triple> live;
    for (std::uint32_t t : m.triangles_of_leaf(n)) {
      const auto& f = m.triangle(t);
      live.push_back({m.grid_point(f[0]), m.grid_point(f[1]), m.grid_point(f[2])});
    }
    INFO(qt.describe_cell(qt.node(n).cell()));
    REQUIRE(live == rebuilt);
    triangles += rebuilt.size();
    for (const Triple& t : rebuilt) points.insert(t.begin(), t.end());
  }
  REQUIRE(triangles == m.number_of_triangles());
  REQUIRE(points.size() == m.number_of_vertices());
}

}  // namespace

TEST_CASE("section 6: the live mesh starts as the static mesh", "[adaptivity]") {
  const Polygonal_domain_2<> d(shared("cgal_lettre_A_2.poly"), precision(16));
  const Mesh m(d);
  const Quadtree_mesher_2 s(d);
  CHECK(m.number_of_triangles() == s.mesh().number_of_triangles());
  CHECK(m.number_of_vertices() == s.mesh().number_of_vertices());
  require_valid(m);
}

TEST_CASE("section 6: random refine/coarsen sequences checked exactly", "[adaptivity]") {
  struct Case {
    const char* name;
    Polygonal_domain_2<> domain;
  };
  test::Random_domain_options holes;
  holes.max_holes = 3;
  holes.min_angle_cot = 30;  // acute input angles down to about 2 degrees
  std::vector<Case> cases;
  cases.push_back({"random 3 (holes)", Polygonal_domain_2<>(test::random_domain(3, holes))});
  cases.push_back({"random 11 (holes, acute)", Polygonal_domain_2<>(test::random_domain(11, holes))});
  cases.push_back({"random 29 (holes, acute)", Polygonal_domain_2<>(test::random_domain(29, holes))});
  cases.push_back({"burkardt_double_hex", Polygonal_domain_2<>(shared("burkardt_double_hex.poly"), precision(12))});
  cases.push_back({"p2t_deadly_quad", Polygonal_domain_2<>(shared("p2t_deadly_quad.poly"), precision(12))});
  const int operations = 1000;
  for (Case& c : cases) {
    INFO(c.name);
    Mesh m(c.domain);
    require_valid(m);
    Snapshot before = snapshot(m);
    // A CGAL triangulation brought up to date every 250 operations from the
    // change sets combined (combine()) and compared with the mesh: is_valid()
    // with its Delaunay check, our faces, the constrained boundary pieces.
    // Combined over many operations a change set names reused vertex slots
    // as removed and added, which the in-place update refuses (its edge keys
    // are ids; a check every 50 operations found that), so these updates
    // re-export, which on these domains is what makes the comparison slow;
    // every operation's own update, in place, is compared every 10
    // operations in test_adaptivity_cgal.cpp.
    test::Cdt cdt;
    Triangulation_updater_2<test::Cdt> link(m, cdt);
    Mesh_changes pending;
    std::mt19937_64 rng(12345);
    std::size_t refined = 0, coarsened = 0, unchanged = 0;
    for (int op = 0; op < operations; ++op) {
      INFO("operation " << op);
      Mesh_changes ch;
      if (!random_operation(m, rng, ch)) continue;
      refined += ch.leaves_refined;
      coarsened += ch.leaves_coarsened;
      unchanged += ch.empty();
      replay(before, m, ch, op % 50 == 49);
      pending = combine(pending, ch);
      if (op % 250 == 249) {
        link.update(m, pending);
        pending = Mesh_changes();
        test::require_same(m, cdt);
      }
      if (op % 50 == 49) {
        require_valid(m);
        const auto tree = test::check_quadtree(m.quadtree());  // vertex, edge and balance conditions, exterior classes
        INFO(tree.why);
        REQUIRE(tree.ok);
      }
    }
    require_valid(m);
    CHECK(refined > 100);
    CHECK(coarsened > 50);
  }
}

TEST_CASE("section 6: after random refine/coarsen sequences the live mesh is a static rebuild of its quadtree",
          "[adaptivity][rebuild]") {
  struct Case {
    const char* name;
    Polygonal_domain_2<> domain;
  };
  test::Random_domain_options holes;
  holes.max_holes = 3;
  holes.min_angle_cot = 30;
  std::vector<Case> cases;
  // Boundary-heavy: most leaves are boundary leaves, their vertices mostly
  // edge crossings in the fixed-width form.
  cases.push_back({"cgshop_simple_polygon_250", Polygonal_domain_2<>(shared("cgshop_simple_polygon_250.poly"))});
  cases.push_back({"naca0012", Polygonal_domain_2<>(shared("naca0012.poly"), precision(16))});
  cases.push_back({"random 11 (holes, acute)", Polygonal_domain_2<>(test::random_domain(11, holes))});
  for (Case& c : cases) {
    INFO(c.name);
    Mesh m(c.domain);
    require_same_as_static_rebuild(m);
    const Exact_mesh_2 base = m.exact_mesh();
    CHECK(base.vertices.number_of_compact_points() > 0);  // the fixed-width forms are exercised
    std::mt19937_64 rng(777);
    std::size_t refined = 0, coarsened = 0;
    for (int op = 0; op < 200; ++op) {
      INFO("operation " << op);
      Mesh_changes ch;
      if (!random_operation(m, rng, ch)) continue;
      refined += ch.leaves_refined;
      coarsened += ch.leaves_coarsened;
      if (op == 99) {
        require_same_as_static_rebuild(m);
        require_valid(m);
      }
    }
    require_same_as_static_rebuild(m);
    require_valid(m);
    CHECK(refined > 20);
    CHECK(coarsened > 10);
  }
}

TEST_CASE("section 6: an operation that cannot complete changes nothing", "[adaptivity]") {
  Domain_options o = precision(10);
  o.max_depth = 12;
  const Polygonal_domain_2<> d(shared("burkardt_double_hex.poly"), o);
  Mesh m(d);
  const Exact_mesh_2 before = m.exact_mesh();
  const std::size_t nodes = m.quadtree().number_of_nodes(), leaves = m.quadtree().statistics().leaves;
  const Rational_point c = m.frame().world(m.quadtree().node(in_domain_leaves(m)[0]).cell().center());
  // Down to level 13 near a point: some leaf must go below the limit 12.
  bool threw = false;
  try {
    m.refine(Cell_selection::disk(c.x, c.y, m.frame().side() / 8), 13);
  } catch (const Depth_limit_error& e) {
    threw = true;
    CHECK(std::string(e.what()).find("depth limit 12") != std::string::npos);
    CHECK(std::string(e.what()).find("quad [") != std::string::npos);
  }
  CHECK(threw);
  CHECK(m.quadtree().number_of_nodes() == nodes);
  CHECK(m.quadtree().statistics().leaves == leaves);
  const Exact_mesh_2 after = m.exact_mesh();
  CHECK(after.vertices == before.vertices);
  CHECK(after.triangles == before.triangles);
  // And the mesh still adapts afterwards.
  const Mesh_changes ch = m.refine(Cell_selection::disk(c.x, c.y, m.frame().side() / 64), 12);
  CHECK(ch.leaves_refined > 0);
  require_valid(m);
}

TEST_CASE("section 6.2: refining a region and coarsening it again", "[adaptivity]") {
  const Polygonal_domain_2<> d(shared("cgal_lettre_A_2.poly"), precision(16));
  Mesh m(d);
  const Exact_mesh_2 base = m.exact_mesh();
  const std::size_t nodes = m.quadtree().statistics().leaves;
  const auto& box = d.frame();
  const Rational x = box.x0() + box.side() / 3, y = box.y0() + box.side() / 2, r = box.side() / 10;
  const Mesh_changes up = m.refine_below_base(Cell_selection::disk(x, y, r), 2);
  CHECK(up.leaves_refined > 0);
  CHECK(m.number_of_triangles() > base.number_of_triangles());
  require_valid(m);
  const Mesh_changes down = m.coarsen(Cell_selection::all());
  CHECK(down.leaves_coarsened > 0);
  require_valid(m);
  CHECK(m.number_of_triangles() <= base.number_of_triangles());
  // The paper says the operations are complementary, not inverse; here the
  // tree returns to the base tree exactly, so the mesh does too.
  CHECK(m.quadtree().statistics().leaves == nodes);
  CHECK(m.number_of_triangles() == base.number_of_triangles());
  std::multiset<Rational_point, internal::Point_less> a(base.vertices.begin(), base.vertices.end());
  const Exact_mesh_2 again = m.exact_mesh();
  std::multiset<Rational_point, internal::Point_less> b(again.vertices.begin(), again.vertices.end());
  CHECK(a == b);
}

TEST_CASE("section 6: locate answers points in faces and on edges and vertices exactly", "[adaptivity]") {
  const Polygonal_domain_2<> d(shared("burkardt_double_hex.poly"), precision(12));
  Mesh m(d);
  m.refine_below_base(Cell_selection::all(), 1);
  std::size_t faces = 0, edges = 0, vertices = 0;
  for (std::uint32_t t = 0; t < m.triangle_slots(); t += 7) {
    if (!m.is_triangle(t)) continue;
    const auto& f = m.triangle(t);
    const Rational_point a = m.point(f[0]), b = m.point(f[1]), c = m.point(f[2]);
    const Rational_point centroid{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3};
    Mesh_location l = m.locate(centroid);
    REQUIRE(l.kind == Mesh_location::in_face);
    REQUIRE(l.triangle == t);
    ++faces;
    l = m.locate(Rational_point{(a.x + b.x) / 2, (a.y + b.y) / 2});
    REQUIRE((l.kind == Mesh_location::on_edge));
    const auto& g = m.triangle(l.triangle);
    // The edge found has the midpoint's two endpoints.
    const std::set<std::uint32_t> want{f[0], f[1]};
    REQUIRE(std::set<std::uint32_t>{g[(l.index + 1) % 3], g[(l.index + 2) % 3]} == want);
    ++edges;
    l = m.locate(a);
    REQUIRE(l.kind == Mesh_location::on_vertex);
    REQUIRE(m.triangle(l.triangle)[std::size_t(l.index)] == f[0]);
    ++vertices;
  }
  CHECK(faces > 100);
  // Outside the domain: beyond the root, and the root's corner (the domain does not reach it).
  CHECK(m.locate(Rational_point{d.frame().x0() - 1, d.frame().y0()}).kind == Mesh_location::outside);
}

TEST_CASE("Lemma 3 and Theorem 2 on every leaf (deepening and undeepening)", "[adaptivity][lemma3]") {
  std::vector<Polygonal_domain_2<>> domains;
  domains.emplace_back(shared("cgal_lettre_A_2.poly"), precision(16));
  domains.emplace_back(shared("p2t_deadly_quad.poly"), precision(16));
  test::Random_domain_options holes;
  holes.max_holes = 3;
  domains.emplace_back(test::random_domain(5, holes));
  std::size_t tried = 0;
  for (const auto& d : domains) {
    Quadtree_2 qt(d);
    const std::size_t nodes = qt.number_of_nodes(), leaves = qt.statistics().leaves;
    for (std::int32_t n : qt.leaves()) {
      const Quad_node& q = qt.node(n);
      if (!q.in_domain() || q.kind == Boundary_kind::two_edge_case || q.cell().level >= qt.max_depth_limit()) continue;
      const Cell cell = q.cell();  // copied: the measurement's splits may move the node array
      const internal::Propagation p = internal::measure_propagation(qt, n);
      ++tried;
      INFO("leaf " << qt.describe_cell(cell));
      // Lemma 3: a constant per level ("at most 7"), so O(d) in all.
      for (const auto& [level, count] : p.further_by_level) {
        CHECK(level < p.depth);
        CHECK(count <= 7);
      }
      CHECK(p.further <= std::size_t(7 * p.depth));
      // Theorem 2 with c = 1: the ripple climbs one level per split, and an
      // affected quad is at most one of its own sides away.
      for (const auto& [level, chain] : p.chain_by_level) CHECK(chain <= p.depth - level);
      for (const auto& [level, gap] : p.gap_by_level) CHECK(gap <= 1);
      // Section 6.2: undeepening right after deepening undoes every split.
      CHECK(p.restored);
    }
    // Every measurement was rolled back exactly.
    CHECK(qt.number_of_nodes() == nodes);
    CHECK(qt.statistics().leaves == leaves);
    const auto r = test::check_quadtree(qt);
    INFO(r.why);
    CHECK(r.ok);
  }
  CHECK(tried > 1000);
}

TEST_CASE("the live mesh's grid point index agrees with std::map under inserts and erasures", "[adaptivity][index]") {
  // Backward-shift deletion must keep every other key reachable: a small key
  // range on a table that starts at 64 slots gives long probe runs, wrap-around
  // at the end of the array, and many deletions inside runs.
  internal::Grid_point_index index;
  std::map<std::pair<std::int64_t, std::int64_t>, std::uint32_t> model;
  std::mt19937_64 rng(7);
  for (int step = 0; step < 200000; ++step) {
    const Grid_point p{std::int64_t(rng() % 40) << 20, std::int64_t(rng() % 40) << 20};
    const auto key = std::make_pair(p.x, p.y);
    switch (rng() % 3) {
      case 0: {
        const auto r = index.insert(p, std::uint32_t(step));
        const auto m = model.emplace(key, std::uint32_t(step));
        REQUIRE(r.second == m.second);
        REQUIRE(r.first == m.first->second);
        break;
      }
      case 1:
        index.erase(p);
        model.erase(key);
        break;
      default: {
        const auto it = model.find(key);
        REQUIRE(index.find(p) == (it == model.end() ? internal::Grid_point_index::none : it->second));
      }
    }
    REQUIRE(index.size() == model.size());
  }
  for (const auto& [k, v] : model) REQUIRE(index.find(Grid_point{k.first, k.second}) == v);
}
