// Polygonal_domain_2: the input of the mesher. One or more disjoint polygons,
// each an outer ring with any number of holes, in any orientation on input;
// stored validated, on the dyadic grid of its root square, and normalised
// (outer rings counter-clockwise, holes clockwise).
#ifndef NONOBTUSE_POLYGONAL_DOMAIN_2_H
#define NONOBTUSE_POLYGONAL_DOMAIN_2_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/input/prepare_domain.h>
#include <nonobtuse/internal/input/raw_domain.h>
#include <nonobtuse/internal/kernel_traits.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <string>
#include <utility>
#include <vector>

namespace nonobtuse {

template <class Kernel_ = CGAL::Epeck>
class Polygonal_domain_2 {
 public:
  using Kernel = Kernel_;
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  using Ring = std::vector<Point_2>;
  struct Polygon {
    Ring outer;               ///< counter-clockwise
    std::vector<Ring> holes;  ///< clockwise
  };

  /// From raw rings (readers, or your own code): the main constructor.
  explicit Polygonal_domain_2(const Raw_domain& raw, const Domain_options& opt = {}) { init(raw, opt); }

  explicit Polygonal_domain_2(const CGAL::Polygon_with_holes_2<Kernel>& pwh, const Domain_options& opt = {}) {
    Raw_domain raw;
    add(raw, pwh, 0);
    init(raw, opt);
  }

  explicit Polygonal_domain_2(const CGAL::Polygon_2<Kernel>& poly, const Domain_options& opt = {}) {
    Raw_domain raw;
    add_ring(raw, poly.vertices_begin(), poly.vertices_end(), Raw_ring::Role::outer, "polygon 0 outer ring");
    init(raw, opt);
  }

  /// A range of CGAL::Polygon_with_holes_2 or CGAL::Polygon_2 (disjoint polygons).
  template <class PolygonRange>
  static Polygonal_domain_2 from_polygons(const PolygonRange& polygons, const Domain_options& opt = {}) {
    Raw_domain raw;
    std::size_t k = 0;
    for (const auto& p : polygons) add(raw, p, k++);
    return Polygonal_domain_2(raw, opt);
  }

  /// A range of point rings (ranges of Point_2); nesting decides which are holes.
  template <class RingRange>
  static Polygonal_domain_2 from_rings(const RingRange& rings, const Domain_options& opt = {}) {
    Raw_domain raw;
    std::size_t k = 0;
    for (const auto& r : rings) {
      add_ring(raw, std::begin(r), std::end(r), Raw_ring::Role::unknown, "ring " + std::to_string(k));
      ++k;
    }
    return Polygonal_domain_2(raw, opt);
  }

  const std::vector<Polygon>& polygons() const { return polygons_; }
  std::size_t number_of_vertices() const {
    std::size_t n = 0;
    for (const auto& r : prepared_.grid.rings) n += r.points.size();
    return n;
  }
  /// The root square and the world <-> grid maps.
  const Grid_frame& frame() const { return prepared_.frame; }
  /// The oriented rings and edges on the integer grid (what the quadtree reads).
  const Grid_domain& grid() const { return prepared_.grid; }
  const Snap_report& snap_report() const { return prepared_.snap; }
  const Domain_options& options() const { return options_; }
  /// Rings in exact world coordinates, oriented (what --write-domain writes).
  std::vector<std::vector<Rational_point>> rational_rings() const {
    std::vector<std::vector<Rational_point>> out;
    for (const auto& r : prepared_.grid.rings) {
      out.emplace_back();
      for (const auto& g : r.points) out.back().push_back(prepared_.frame.world(g));
    }
    return out;
  }
  /// Kernel point of a grid point (exact).
  Point_2 to_point(Grid_point g) const {
    return Point_2(internal::from_rational<FT>(prepared_.frame.world_x(g.x)),
                   internal::from_rational<FT>(prepared_.frame.world_y(g.y)));
  }

 private:
  static Rational_point rational(const Point_2& p) {
    return {internal::to_rational(p.x()), internal::to_rational(p.y())};
  }

  template <class It>
  static void add_ring(Raw_domain& raw, It begin, It end, Raw_ring::Role role, const std::string& name,
                       int polygon = -1) {
    Raw_ring ring;
    ring.role = role;
    ring.polygon = polygon;
    std::size_t i = 0;
    for (It it = begin; it != end; ++it, ++i) {
      ring.points.push_back(rational(*it));
      ring.labels.push_back(name + " vertex " + std::to_string(i));
    }
    raw.rings.push_back(std::move(ring));
  }

  static void add(Raw_domain& raw, const CGAL::Polygon_with_holes_2<Kernel>& pwh, std::size_t k) {
    const std::string name = "polygon " + std::to_string(k);
    add_ring(raw, pwh.outer_boundary().vertices_begin(), pwh.outer_boundary().vertices_end(), Raw_ring::Role::outer,
             name + " outer ring", int(k));
    std::size_t h = 0;
    for (auto it = pwh.holes_begin(); it != pwh.holes_end(); ++it, ++h)
      add_ring(raw, it->vertices_begin(), it->vertices_end(), Raw_ring::Role::hole, name + " hole " + std::to_string(h),
               int(k));
  }

  static void add(Raw_domain& raw, const CGAL::Polygon_2<Kernel>& poly, std::size_t k) {
    add_ring(raw, poly.vertices_begin(), poly.vertices_end(), Raw_ring::Role::outer,
             "polygon " + std::to_string(k) + " outer ring", int(k));
  }

  void init(const Raw_domain& raw, const Domain_options& opt) {
    internal::assert_exact_kernel<Kernel>();
    options_ = opt;
    prepared_ = internal::prepare_domain(raw, opt);
    for (const auto& rings : prepared_.polygons) {
      Polygon p;
      for (std::size_t k = 0; k < rings.size(); ++k) {
        Ring ring;
        for (const auto& g : prepared_.grid.rings[rings[k]].points) ring.push_back(to_point(g));
        if (k == 0) p.outer = std::move(ring);
        else p.holes.push_back(std::move(ring));
      }
      polygons_.push_back(std::move(p));
    }
  }

  Domain_options options_;
  Prepared_domain prepared_;
  std::vector<Polygon> polygons_;
};

}  // namespace nonobtuse

#endif
