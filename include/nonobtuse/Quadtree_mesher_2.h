// Quadtree_mesher_2: the whole pipeline of the paper on a Polygonal_domain_2:
// balanced quadtree (sections 3-4), case-by-case triangulation of every
// in-domain leaf (section 5), assembly into one conforming mesh with shared
// exact vertices, and the exact check of the result.
#ifndef NONOBTUSE_QUADTREE_MESHER_2_H
#define NONOBTUSE_QUADTREE_MESHER_2_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/adapt/refine_to_size.h>
#include <nonobtuse/internal/cases/leaf_dispatch.h>
#include <nonobtuse/internal/mesh/check_mesh.h>
#include <nonobtuse/internal/mesh/classify_mesh_triangle.h>
#include <nonobtuse/internal/mesh/round_to_doubles.h>
#include <nonobtuse/internal/mesh/rounding.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace nonobtuse {

struct Mesher_options {
  /// Check every leaf's triangles as they are emitted and the whole mesh at the end.
  bool verify = true;
  /// Safety net: a leaf whose construction fails the check is deepened and the
  /// mesh rebuilt, at most this many times; then the run fails naming the leaf.
  int max_fallbacks = 8;
  /// Size bound on top of the base level (nonobtuse-mesh --max-size): when
  /// positive, every in-domain leaf is split until its side is at most this
  /// (world units), balance restored (internal/adapt/refine_to_size.h).
  Rational max_size = 0;
  /// Progress of long runs: when set, a line per stage that took a second or
  /// more, and the leaves triangulated every few seconds (nothing for small
  /// domains). nonobtuse-mesh passes std::cerr.
  std::ostream* progress = nullptr;
};

/// `Traits` is a model of QuadtreeMeshTraits_2 (doc/concepts.md): any CGAL
/// kernel with exact constructions. The algorithm itself works on the integer
/// grid and exact rationals; the traits give the point type of the domain it
/// reads and of the triangulations it fills.
template <class Traits = CGAL::Epeck>
class Quadtree_mesher_2 {
 public:
  using Geom_traits = Traits;

  /// The domain must outlive the mesher.
  explicit Quadtree_mesher_2(const Polygonal_domain_2<Traits>& domain, const Mesher_options& opt = {})
      : frame_(domain.frame()), rings_(domain.rational_rings()), opt_(opt) {
    internal::assert_exact_kernel<Traits>();
    const auto t0 = std::chrono::steady_clock::now();
    qt_ = std::make_unique<Quadtree_2>(domain);
    if (opt_.max_size > 0) internal::refine_tree_to_level(*qt_, internal::level_for_size(frame_, opt_.max_size));
    stats_.quadtree_ms = ms_since(t0);
    if (stats_.quadtree_ms >= 1000)
      say("quadtree: " + std::to_string(qt_->statistics().leaves) + " leaves in " + seconds(stats_.quadtree_ms));
    run();
  }

  const Quadtree_2& quadtree() const { return *qt_; }
  const Exact_mesh_2& mesh() const { return mesh_; }
  const Mesh_statistics& statistics() const { return stats_; }
  /// The domain's rings in exact world coordinates (outer CCW, holes CW).
  const std::vector<std::vector<Rational_point>>& rings() const { return rings_; }

 private:
  static double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  }

  static std::string seconds(double ms) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(1) << ms / 1000 << " s";
    return os.str();
  }
  void say(const std::string& line) const {
    if (opt_.progress) *opt_.progress << "nonobtuse: " << line << std::endl;
  }

  void run() {
    for (int attempt = 0;; ++attempt) {
      try {
        triangulate();
        break;
      } catch (const Leaf_failure& f) {
        if (attempt >= opt_.max_fallbacks)
          throw Error(std::string(f.what()) + " (after " + std::to_string(attempt) + " fallback deepenings)");
        ++stats_.fallbacks;
        qt_->refine_leaf(f.leaf);
      }
    }
    {
      const auto t = std::chrono::steady_clock::now();
      compute_statistics();
      if (ms_since(t) >= 1000) say("statistics and doubles for the writers: " + seconds(ms_since(t)));
    }
    if (opt_.verify) {
      const auto t = std::chrono::steady_clock::now();
      const Mesh_check_result r = check_mesh(mesh_, rings_);
      stats_.verify_ms += ms_since(t);
      if (stats_.verify_ms >= 1000) say("mesh checked exactly: " + seconds(stats_.verify_ms));
      if (!r.ok) throw Error("mesh check failed: " + r.why);
    }
  }

  struct Leaf_failure : Error {
    Leaf_failure(const std::string& w, std::int32_t n) : Error(w), leaf(n) {}
    std::int32_t leaf;
  };

  /// Assembly: leaves are triangulated in grid units and their vertices are
  /// shared by exact identity. Integer grid points (every corner, midpoint,
  /// centre, and most constructed points) are keyed by a hash of two int64;
  /// only genuinely rational points go through an ordered map of rationals.
  /// World coordinates are computed once per distinct vertex.
  class Vertex_table {
   public:
    Vertex_table(const Grid_frame& frame, Exact_mesh_2& mesh) : frame_(frame), mesh_(mesh) {}

    std::uint32_t of(Grid_point g, Vertex_origin::Kind kind, std::uint16_t case_index) {
      auto [it, fresh] = grid_.try_emplace(g, std::uint32_t(mesh_.vertices.size()));
      if (fresh) add(frame_.world(g), kind, case_index);
      else refine_origin(it->second, kind);
      return it->second;
    }

    std::uint32_t of(const Rational_point& g, Vertex_origin::Kind kind, std::uint16_t case_index) {
      if (g.x.get_den() == 1 && g.y.get_den() == 1)  // grid points fit in int64 (62-bit grid)
        return of(Grid_point{g.x.get_num().get_si(), g.y.get_num().get_si()}, kind, case_index);
      auto [it, fresh] = rational_.try_emplace(g, std::uint32_t(mesh_.vertices.size()));
      if (fresh) add({frame_.world_x(g.x), frame_.world_y(g.y)}, kind, case_index);
      else refine_origin(it->second, kind);
      return it->second;
    }

   private:
    void add(Rational_point w, Vertex_origin::Kind kind, std::uint16_t case_index) {
      mesh_.vertices.push_back(std::move(w));
      mesh_.vertex_origin.push_back({kind, case_index});
    }
    void refine_origin(std::uint32_t v, Vertex_origin::Kind kind) {
      if (kind < mesh_.vertex_origin[v].kind) mesh_.vertex_origin[v].kind = kind;  // the most specific origin wins
    }

    const Grid_frame& frame_;
    Exact_mesh_2& mesh_;
    std::unordered_map<Grid_point, std::uint32_t, Grid_point_hash> grid_;
    std::map<Rational_point, std::uint32_t, internal::Point_less> rational_;
  };

  void triangulate() {
    mesh_ = Exact_mesh_2();
    stats_.cases.clear();
    if (input_vertices_.empty())
      for (const Grid_ring& r : qt_->domain().rings) input_vertices_.insert(r.points.begin(), r.points.end());
    Vertex_table vertices(frame_, mesh_);
    std::map<std::string, std::uint16_t> case_index;
    auto index_of_case = [&](const std::string& name) {
      auto ci = case_index.find(name);
      if (ci == case_index.end()) {
        ci = case_index.emplace(name, std::uint16_t(mesh_.case_names.size())).first;
        mesh_.case_names.push_back(name);
      }
      return ci->second;
    };
    auto add_triangle = [&](const std::array<std::uint32_t, 3>& f, std::uint16_t ci, const Quad_node& q) {
      mesh_.triangles.push_back(f);
      mesh_.triangle_case.push_back(ci);
      mesh_.triangle_level.push_back(std::uint8_t(q.cell.level));
    };
    double tri_ms = 0, asm_ms = 0;
    std::vector<std::array<Grid_point, 3>> grid_triangles;
    const auto start = std::chrono::steady_clock::now();
    auto last_said = start;
    std::size_t done = 0;
    const std::vector<std::int32_t> leaf_list = qt_->leaves();
    const std::size_t leaves = leaf_list.size();
    for (std::int32_t n : leaf_list) {
      if ((++done & 0xffff) == 0 && opt_.progress &&
          std::chrono::steady_clock::now() - last_said >= std::chrono::seconds(5)) {
        last_said = std::chrono::steady_clock::now();
        say("triangulated " + std::to_string(done) + " of " + std::to_string(leaves) + " leaves (" +
            std::to_string(mesh_.triangles.size()) + " triangles), " + seconds(ms_since(start)));
      }
      const Quad_node& q = qt_->node(n);
      if (!q.in_domain()) continue;
      const auto t0 = std::chrono::steady_clock::now();
      if (q.cls == Quad_class::interior) {
        // Integer path (leaf_dispatch.h): the pattern was checked once in its frame.
        grid_triangles.clear();
        const internal::cases::Interior_pattern* pat = nullptr;
        try {
          pat = &internal::cases::triangulate_interior_leaf_on_grid(*qt_, n, grid_triangles);
        } catch (const Error& e) {
          throw Leaf_failure(e.what(), n);
        }
        const auto t1 = std::chrono::steady_clock::now();
        tri_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
        ++stats_.cases[pat->name];
        const std::uint16_t ci = index_of_case(pat->name);
        for (const auto& t : grid_triangles) {
          std::array<std::uint32_t, 3> f{};
          for (std::size_t i = 0; i < 3; ++i) f[i] = vertices.of(t[i], origin_in_leaf(q, t[i]), ci);
          add_triangle(f, ci, q);
        }
        asm_ms += ms_since(t1);
        continue;
      }
      internal::cases::Leaf_triangulation lt;
      try {
        lt = internal::cases::triangulate_leaf(*qt_, n, opt_.verify);
      } catch (const Error& e) {
        throw Leaf_failure(e.what(), n);
      }
      const auto t1 = std::chrono::steady_clock::now();
      tri_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
      ++stats_.cases[lt.case_name];
      const std::uint16_t ci = index_of_case(lt.case_name);
      for (const Exact_triangle& t : lt.triangles) {
        std::array<std::uint32_t, 3> f{};
        for (std::size_t i = 0; i < 3; ++i) f[i] = vertices.of(t.v[i], origin_in_leaf(q, t.v[i]), ci);
        add_triangle(f, ci, q);
      }
      asm_ms += ms_since(t1);
    }
    stats_.triangulate_ms = tri_ms;
    stats_.assemble_ms = asm_ms;
  }

  void compute_statistics() {
    Mesh_statistics& s = stats_;
    s.vertices = mesh_.vertices.size();
    s.triangles = mesh_.triangles.size();
    s.max_depth = qt_->statistics().max_depth;
    s.right_triangles = 0;
    s.min_angle = 180;
    s.max_angle = 0;
    // The doubles every floating-point writer outputs, chosen once (round_to_doubles.h).
    internal::Double_rounding dr = internal::round_to_doubles(mesh_);
    s.non_double_vertices = dr.non_double_vertices;
    s.obtuse_after_rounding = dr.bad;
    s.obtuse_after_nearest_rounding = dr.bad_nearest;
    mesh_.rounded_vertices = std::move(dr.xy);
    // Angle classes exactly (classify_mesh_triangle.h: double predicates when
    // the vertices are doubles, rationals otherwise); angle values from the
    // nearest doubles, for reporting only.
    const internal::Vertex_doubles& d = dr.nearest;
    for (const auto& f : mesh_.triangles) {
      const internal::Triangle_classes c = internal::classify_mesh_triangle(mesh_.vertices, d, f);
      int rights = 0;
      c.verdict(&rights);
      s.right_triangles += rights > 0;
      for (std::size_t i = 0; i < 3; ++i) {
        const auto& o = d.xy[f[i]];
        const auto& a = d.xy[f[(i + 1) % 3]];
        const auto& b = d.xy[f[(i + 2) % 3]];
        const double ux = a[0] - o[0], uy = a[1] - o[1], vx = b[0] - o[0], vy = b[1] - o[1];
        double ang = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI;
        if (c.angle[i] == 0) ang = 90;
        else if (c.angle[i] < 0 && ang >= 90) ang = std::nextafter(90.0, 0.0);  // acute, decided exactly
        else if (c.angle[i] > 0 && ang <= 90) ang = std::nextafter(90.0, 180.0);  // obtuse, decided exactly
        s.min_angle = std::min(s.min_angle, ang);
        s.max_angle = std::max(s.max_angle, ang);
      }
    }
    if (s.triangles == 0) s.min_angle = 0;
  }

  /// Origin of an integer grid vertex emitted by leaf q, before priorities.
  Vertex_origin::Kind origin_in_leaf(const Quad_node& q, Grid_point p) const {
    if (input_vertices_.count(p)) return Vertex_origin::input_vertex;
    if (q.cell.is_corner(p)) return Vertex_origin::quad_corner;
    const Cell& c = q.cell;
    if (p.x != c.xmin() && p.x != c.xmax() && p.y != c.ymin() && p.y != c.ymax()) return Vertex_origin::steiner;
    for (std::int32_t k = 0; k < q.proper_edges; ++k) {
      const Grid_edge& e = qt_->domain().edges[std::size_t(q.edges[std::size_t(k)])];
      if (orientation(e.source, e.target, p) == 0) return Vertex_origin::edge_crossing;
    }
    return Vertex_origin::side_point;
  }

  /// Origin of a vertex emitted by leaf q (grid units), before priorities.
  Vertex_origin::Kind origin_in_leaf(const Quad_node& q, const Rational_point& g) const {
    const Cell& c = q.cell;
    const bool integral = g.x.get_den() == 1 && g.y.get_den() == 1;
    if (integral) {
      const Grid_point p{g.x.get_num().get_si(), g.y.get_num().get_si()};
      if (input_vertices_.count(p)) return Vertex_origin::input_vertex;
      if (c.is_corner(p)) return Vertex_origin::quad_corner;
    }
    const bool on_border = (g.x == Rational(c.xmin()) || g.x == Rational(c.xmax()) || g.y == Rational(c.ymin()) ||
                            g.y == Rational(c.ymax()));
    if (on_border) {
      for (std::int32_t k = 0; k < q.proper_edges; ++k) {
        const Grid_edge& e = qt_->domain().edges[std::size_t(q.edges[std::size_t(k)])];
        const Rational cr = Rational(e.target.x - e.source.x) * (g.y - Rational(e.source.y)) -
                            Rational(e.target.y - e.source.y) * (g.x - Rational(e.source.x));
        if (cr == 0) return Vertex_origin::edge_crossing;
      }
      return Vertex_origin::side_point;
    }
    return Vertex_origin::steiner;
  }

  Grid_frame frame_;
  std::vector<std::vector<Rational_point>> rings_;
  std::unordered_set<Grid_point, Grid_point_hash> input_vertices_;
  Mesher_options opt_;
  std::unique_ptr<Quadtree_2> qt_;
  Exact_mesh_2 mesh_;
  Mesh_statistics stats_;
};

/// Class template argument deduction: Quadtree_mesher_2 m(domain).
template <class K>
Quadtree_mesher_2(const Polygonal_domain_2<K>&, const Mesher_options& = {}) -> Quadtree_mesher_2<K>;

}  // namespace nonobtuse

#endif
