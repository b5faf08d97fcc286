// From a quadtree leaf to its triangles: the leaf is mapped into the paper's
// 2x2 frame, brought into the canonical position of its case family by a
// symmetry of the square, triangulated there, and mapped back exactly.
//
// Family rule for one-edge leaves (doc/cases.md): a chord with an endpoint at
// a quad corner lies on two sides at once; every such chord goes to the
// opposite-sides family (section 5.3: the corner is taken on the side facing
// the other endpoint). Otherwise the chord's endpoints are on adjacent sides
// (section 5.2) or opposite sides (section 5.3).
#ifndef NONOBTUSE_INTERNAL_CASES_LEAF_DISPATCH_H
#define NONOBTUSE_INTERNAL_CASES_LEAF_DISPATCH_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/cases/adjacent.h>
#include <nonobtuse/internal/cases/canonical_leaf.h>
#include <nonobtuse/internal/cases/interior.h>
#include <nonobtuse/internal/cases/opposite.h>
#include <nonobtuse/internal/cases/square_symmetry.h>
#include <nonobtuse/internal/cases/two_edge.h>
#include <nonobtuse/internal/geometry/scaled_point.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {

inline bool is_frame_corner(const Point& p) { return (p.x == 0 || p.x == 2) && (p.y == 0 || p.y == 2); }

/// Any one-edge leaf in the 2x2 frame (flags already restricted to its region).
inline Case_result triangulate_one_edge(const One_edge_leaf& leaf) {
  const bool corner = is_frame_corner(leaf.e1) || is_frame_corner(leaf.e2);
  const bool left_right = (leaf.e1.x == 0 && leaf.e2.x == 2) || (leaf.e1.x == 2 && leaf.e2.x == 0);
  const bool bottom_top = (leaf.e1.y == 0 && leaf.e2.y == 2) || (leaf.e1.y == 2 && leaf.e2.y == 0);
  Square_symmetry s;
  bool opposite_family = true;
  if (left_right) s = Square_symmetry::identity();
  else if (bottom_top) s = Square_symmetry::rotation(1);
  else {
    if (corner) throw Error("internal: corner chord on adjacent sides " + to_string(leaf.e1) + " " + to_string(leaf.e2));
    opposite_family = false;
    // Rotate the corner shared by the two sides onto c1.
    const Rational cx = (leaf.e1.x == 0 || leaf.e2.x == 0) ? Rational(0) : Rational(2);
    const Rational cy = (leaf.e1.y == 0 || leaf.e2.y == 0) ? Rational(0) : Rational(2);
    const Point k{cx, cy};
    int turns = 0;
    if (k == c2()) turns = 1;
    else if (k == c3()) turns = 2;
    else if (k == c4()) turns = 3;
    s = Square_symmetry::rotation(turns);
  }
  // The way back, s^-1, is applied by the family in the same pass as its own.
  return opposite_family ? triangulate_opposite(s(leaf), s.inverse()) : triangulate_adjacent(s(leaf), s.inverse());
}

/// Clears midpoint flags that coincide with e1/e2 or lie outside the closed region.
inline void restrict_midpoints(One_edge_leaf& leaf) {
#ifdef NONOBTUSE_CASES_USE_MPQ
  for (int i = 0; i < 4; ++i) {
    const Point m = midpoint(i);
    if (m == leaf.e1 || m == leaf.e2 || orientation(leaf.e1, leaf.e2, m) < 0) leaf.midpoint[std::size_t(i)] = false;
  }
#else
  // The four orientations share the chord: its endpoints are brought to
  // integers by their common denominator once (geometry/scaled_point.h, a
  // positive scaling: the same signs), not once per test; the midpoints are
  // integers. Where they do not fit, each test takes its own fast path.
  Common_denominator common;
  Scaled_point a, b;
  const bool scaled = common.add(leaf.e1) && common.add(leaf.e2) && common.scale(leaf.e1, a) && common.scale(leaf.e2, b);
  for (int i = 0; i < 4; ++i) {
    const Point m = midpoint(i);
    Scaled_point sm;
    if (m == leaf.e1 || m == leaf.e2 ||
        (scaled && common.scale(m, sm) ? orientation(a, b, sm) : orientation(leaf.e1, leaf.e2, m)) < 0)
      leaf.midpoint[std::size_t(i)] = false;
  }
#endif
}

/// A two-edge leaf in the 2x2 frame: vertex corner v, chords v -> q (outgoing
/// edge, exit q) and p -> v (incoming edge, entry p), border points given.
inline Case_result triangulate_two_edge_frame(const Point& v, const Point& q, const Point& p,
                                              const std::vector<Point>& border_points) {
  int turns = 0;
  if (v == c3()) turns = 1;
  else if (v == c4()) turns = 2;
  else if (v == c1()) turns = 3;
  Square_symmetry s = Square_symmetry::rotation(turns);
  Point e1 = s(q), e2 = s(p);
  if (e1.x == 2) {  // both edges reach the right side: reflect across the anti-diagonal through c2
    const Square_symmetry m = Square_symmetry::antidiagonal_reflection();
    s = m.after(s);
    const Point n1 = m(e2), n2 = m(e1);
    e1 = n1;
    e2 = n2;
  }
  Two_edge_leaf leaf;
  leaf.e1 = e1;
  leaf.e2 = e2;
  const Rational t1 = border_param(e1);
  Rational t2 = border_param(e2);
  if (t2 <= t1) t2 += 8;
  std::vector<std::pair<Rational, Point>> pts;
  for (const Point& b : border_points) {
    const Point t = s(b);
    if (is_frame_corner(t)) continue;
    Rational u = border_param(t);
    if (u <= t1) u += 8;
    if (u < t2) pts.push_back({u, t});
  }
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& x : pts) leaf.side_points.push_back(x.second);
  Case_result r = triangulate_two_edge(leaf);
  s.inverse().apply(r);
  return r;
}

/// Checks an interior piece in the 2x2 frame: every triangle counter-clockwise
/// and non-obtuse, and the triangles tile the whole square with every side
/// fixed (a vertex only at the corners and the present midpoints). Returns
/// why not, or "".
inline std::string check_interior_piece(const std::array<bool, 4>& mids, const Case_result& piece) {
  std::vector<Boundary_segment> b;
  std::vector<Point> present;
  for (int i = 0; i < 4; ++i)
    if (mids[std::size_t(i)]) present.push_back(midpoint(i));
  border_stretch(c1(), c1(), present, b);
  for (const auto& t : piece.triangles)
    if (check_triangle(t) != Triangle_verdict::ok) return "bad triangle";
  const Tiling_result tr = check_tiling(piece.triangles, b);
  return tr.ok ? std::string() : tr.why;
}

/// Interior leaves without rationals. An interior leaf's triangulation
/// depends only on its midpoint set (16 of them), and every vertex is a
/// corner, a midpoint or the centre: 2x2-frame coordinates 0, 1, 2. Each
/// pattern is built and checked exactly once, in the frame
/// (check_interior_piece), then placed on a leaf by the integer map
/// (x, y) -> corner + (x, y) * size / 2, a translation and a positive scaling,
/// which keeps orientation and angle classes. The mesher uses this for the
/// (usually many) interior leaves; the final mesh check covers them again in
/// world coordinates.
struct Interior_pattern {
  std::string name;
  std::vector<std::array<std::array<int, 2>, 3>> triangles;  ///< frame coordinates 0..2, counter-clockwise
  /// The same triangles on the pattern's distinct vertices, listed in order
  /// of first use by `triangles`: a leaf loop that numbers vertices as it
  /// meets them looks each one up once, not once per triangle.
  std::vector<std::array<int, 2>> vertices;
  std::vector<std::array<std::uint8_t, 3>> corners;  ///< indices into vertices
};

/// Bit i of `mask` is midpoint i (paper order: m1 left, m2 top, m3 right, m4 bottom).
inline const Interior_pattern& interior_pattern(unsigned mask) {
  static const std::array<Interior_pattern, 16> table = [] {
    std::array<Interior_pattern, 16> t;
    for (unsigned m = 0; m < 16; ++m) {
      const std::array<bool, 4> mids{{(m & 1) != 0, (m & 2) != 0, (m & 4) != 0, (m & 8) != 0}};
      const Case_result r = triangulate_interior(mids);
      const std::string why = check_interior_piece(mids, r);
      if (!why.empty()) throw Error("internal: interior pattern " + r.name + " fails its check: " + why);
      t[m].name = r.name;
      for (const Exact_triangle& tr : r.triangles) {
        std::array<std::array<int, 2>, 3> f{};
        for (std::size_t i = 0; i < 3; ++i) f[i] = {int(tr.v[i].x.get_num().get_si()), int(tr.v[i].y.get_num().get_si())};
        t[m].triangles.push_back(f);
        std::array<std::uint8_t, 3> k{};
        for (std::size_t i = 0; i < 3; ++i) {
          const auto at = std::find(t[m].vertices.begin(), t[m].vertices.end(), f[i]);
          k[i] = std::uint8_t(at - t[m].vertices.begin());
          if (at == t[m].vertices.end()) t[m].vertices.push_back(f[i]);
        }
        t[m].corners.push_back(k);
      }
    }
    return t;
  }();
  return table[mask & 15u];
}

/// Is the midpoint of side s of interior leaf n a vertex? The answer of
/// Quadtree_2::side_points without its three vectors: the leaf across is a
/// leaf (no point) or a same-size node whose two children on the shared side
/// are leaves (their common corner, the midpoint, counts when one of them is
/// in the domain). Returns false when the node across is deeper than that,
/// which balance excludes: the caller then asks side_points, which reports it.
inline bool interior_side_has_midpoint(const Quadtree_2& qt, std::int32_t n, int s, bool& has) {
  has = false;
  const std::int32_t m = qt.neighbour(n, s);
  if (m < 0 || qt.node(m).is_leaf()) return true;
  // Children of m on its side facing n (m's side s + 2): bottom, right, top, left.
  static constexpr int on_side[4][2] = {{0, 1}, {1, 3}, {2, 3}, {0, 2}};
  const int opposite = (s + 2) & 3;
  const Quad_node& a = qt.node(qt.node(m).first_child + on_side[opposite][0]);
  const Quad_node& b = qt.node(qt.node(m).first_child + on_side[opposite][1]);
  if (!a.is_leaf() || !b.is_leaf()) return false;
  has = a.in_domain() || b.in_domain();
  return true;
}

/// The midpoint set of interior leaf n from its side points (grid units).
inline unsigned interior_midpoint_mask(const Quadtree_2& qt, std::int32_t n) {
  const Cell& c = qt.node(n).cell();
  const std::int64_t h = c.size() / 2, x0 = c.xmin(), y0 = c.ymin();
  // Side s (0 bottom, 1 right, 2 top, 3 left) holds midpoint m4, m3, m2, m1.
  static constexpr unsigned bit_of_side[4] = {8u, 4u, 2u, 1u};
  const Grid_point mid_of_side[4] = {{x0 + h, y0}, {x0 + 2 * h, y0 + h}, {x0 + h, y0 + 2 * h}, {x0, y0 + h}};
  unsigned mask = 0;
  for (int s = 0; s < 4; ++s) {
    bool has = false;
    if (interior_side_has_midpoint(qt, n, s, has)) {
      if (has) mask |= bit_of_side[s];
      continue;
    }
    for (Grid_point p : qt.side_points(n, s)) {
      if (p != mid_of_side[s])
        throw Error("internal: balanced " + qt.describe_cell(c) + " has a side point (" + std::to_string(p.x) + ", " +
                    std::to_string(p.y) + ") (grid) that is not a midpoint");
      mask |= bit_of_side[s];
    }
  }
  return mask;
}

/// Places interior pattern `mask` on leaf n: appends its triangles (grid
/// points, counter-clockwise) to `out` and returns the pattern.
inline const Interior_pattern& triangulate_interior_leaf_on_grid(const Quadtree_2& qt, std::int32_t n, unsigned mask,
                                                                  std::vector<std::array<Grid_point, 3>>& out) {
  const Cell& c = qt.node(n).cell();
  const std::int64_t h = c.size() / 2, x0 = c.xmin(), y0 = c.ymin();
  const Interior_pattern& pat = interior_pattern(mask);
  for (const auto& f : pat.triangles) {
    std::array<Grid_point, 3> g;
    for (std::size_t i = 0; i < 3; ++i) g[i] = {x0 + f[i][0] * h, y0 + f[i][1] * h};
    out.push_back(g);
  }
  return pat;
}

/// The same with the leaf's own midpoint set.
inline const Interior_pattern& triangulate_interior_leaf_on_grid(const Quadtree_2& qt, std::int32_t n,
                                                                  std::vector<std::array<Grid_point, 3>>& out) {
  return triangulate_interior_leaf_on_grid(qt, n, interior_midpoint_mask(qt, n), out);
}

/// The triangulation of one in-domain leaf, in grid units, with the case
/// name(s). With `verify`, every piece is checked exactly in its frame
/// (non-obtuse, counter-clockwise, exact tiling of the leaf's region); a
/// failure throws naming the leaf and its case.
template <class P>
struct Basic_leaf_triangulation {
  std::string case_name;
  std::vector<Basic_exact_triangle<P>> triangles;  ///< grid units
};
/// With GMP rationals, as the mesh stores them.
using Leaf_triangulation = Basic_leaf_triangulation<Rational_point>;

/// Grid units <-> the leaf's 2x2 frame. Half the side is a power of two,
/// 2^k, so the maps are a subtraction and a shift (Small_rational shifts
/// its numerator or denominator; mpq_div_2exp and mpq_mul_2exp keep the
/// rationals canonical without a gcd of products). The frame side is in
/// the cases' number type (case_number.h), the grid side in GMP rationals,
/// as the mesh stores them.
class Leaf_mapper {
 public:
  explicit Leaf_mapper(const Cell& c)
      : x0_(c.xmin()), y0_(c.ymin()), ix0_(c.xmin()), iy0_(c.ymin()), k_(unsigned(grid_bits - c.level - 1)) {}
  Point to_frame(const Rational_point& g) const { return {down(Rational(g.x) - x0_), down(Rational(g.y) - y0_)}; }
  Point to_frame(Grid_point g) const {
    // Grid differences inside the cell are below 2^62: exact in int64.
    return {down(Rational(static_cast<long>(g.x - ix0_))), down(Rational(static_cast<long>(g.y - iy0_)))};
  }
  /// Where the input edge p -> q enters and leaves the cell, in the frame:
  /// the points of Quadtree_2::clipped_edges() mapped by to_frame(), from
  /// the grid integers without GMP. Liang-Barsky parameters t = a / b with
  /// |a|, b <= 2^62; compared by products below 2^124. A frame coordinate is
  /// ((p - corner) b + a d) / (b 2^k): numerator below 2^125, denominator
  /// below 2^123, both exact in __int128, then canonicalised. The edge must
  /// meet the closed cell (a proper edge of the leaf does).
  std::pair<Point, Point> chord(Grid_point p, Grid_point q) const {
    using I128 = __int128;
    struct T {
      I128 a, b;  // a / b, b > 0
    };
    auto less = [](const T& u, const T& v) { return u.a * v.b < v.a * u.b; };
    T t0{0, 1}, t1{1, 1};
    const std::int64_t d[2] = {q.x - p.x, q.y - p.y};
    const std::int64_t s[2] = {p.x, p.y};
    const std::int64_t lo[2] = {ix0_, iy0_};
    const std::int64_t size = std::int64_t(2) << k_;
    for (int a = 0; a < 2; ++a) {
      if (d[a] == 0) continue;
      const I128 sg = d[a] < 0 ? -1 : 1;
      T ta{sg * (lo[a] - s[a]), sg * d[a]}, tb{sg * (lo[a] + size - s[a]), sg * d[a]};
      if (less(tb, ta)) std::swap(ta, tb);
      if (less(t0, ta)) t0 = ta;
      if (less(tb, t1)) t1 = tb;
    }
    if (less(t1, t0)) throw Error("internal: an input edge of a leaf misses its cell");
    auto at = [&](const T& t) {
      return Point{from_small(frame_coordinate(I128(p.x - ix0_) * t.b + t.a * d[0], std::uint64_t(t.b))),
                   from_small(frame_coordinate(I128(p.y - iy0_) * t.b + t.a * d[1], std::uint64_t(t.b)))};
    };
    return {at(t0), at(t1)};
  }
  /// n / (b 2^k) in lowest terms, for |n| < 2^125 and 0 < b <= 2^62 (a
  /// Liang-Barsky denominator, see chord()). With b = b' 2^e (b' odd) the
  /// common factor is gcd(n, b') 2^min(ctz n, k + e): b' is odd, so the two
  /// parts are coprime, and gcd(n, b') = gcd(n mod b', b') is a 64-bit gcd
  /// (fraction128's 128-bit one, and its two 128-bit divisions, were most of
  /// the chord's cost). The quotients are exact. When the result does not
  /// fit two int64 words, fraction128 makes the same (big) value.
  static Small_rational frame_coordinate(__int128 n, std::uint64_t b, unsigned k) {
    using I128 = __int128;
    using U128 = unsigned __int128;
    if (n == 0) return Small_rational(0);
    const unsigned e = unsigned(__builtin_ctzll(b));
    const std::uint64_t b_odd = b >> e;
    U128 m = n < 0 ? U128(0) - U128(n) : U128(n);
    std::uint64_t g = 1;
    if (b_odd != 1) {
      g = small_rational_detail::gcd64(std::uint64_t(m % b_odd), b_odd);
      if (g != 1) m /= g;  // exact: g divides n
    }
    const std::uint64_t lo = std::uint64_t(m);
    const unsigned tz = lo != 0 ? unsigned(__builtin_ctzll(lo)) : 64 + unsigned(__builtin_ctzll(std::uint64_t(m >> 64)));
    const unsigned twos = k + e, j = tz < twos ? tz : twos, shift = twos - j;
    m >>= j;  // exact: the low j bits are zero
    const std::uint64_t d_odd = b_odd / g;  // below 2^62
    const U128 limit = U128(small_rational_detail::limit);
    if (m <= limit && shift < 63 && (U128(d_odd) << shift) <= limit)
      return Small_rational::from_lowest_terms(n < 0 ? -std::int64_t(m) : std::int64_t(m),
                                               std::int64_t(d_odd << shift));
    return Small_rational::fraction128(n, I128(b) * (I128(1) << k));
  }
  Small_rational frame_coordinate(__int128 n, std::uint64_t b) const { return frame_coordinate(n, b, k_); }

  /// In the cases' number type: grid points stay small integers.
  Point to_grid(const Point& f) const { return Point{Rational(up(f.x) + x0_), Rational(up(f.y) + y0_)}; }
  /// to_grid(f) in the mesh's fixed-width form (each coordinate n / d in
  /// lowest terms, |n| < 2^126, 0 < d < 2^63), without GMP; false when a
  /// coordinate does not fit that way (the caller then takes to_grid). A
  /// coordinate that is not a grid integer has a numerator beyond 64 bits
  /// (a grid coordinate up to 2^62 times its denominator), so to_grid makes
  /// a GMP value for nearly every vertex that is not a grid point.
  bool to_grid_fixed_width(const Point& f, Int128& nx, std::uint64_t& dx, Int128& ny, std::uint64_t& dy) const {
    return to_grid_fixed_width(f.x, ix0_, nx, dx) && to_grid_fixed_width(f.y, iy0_, ny, dy);
  }

 private:
  using U128 = unsigned __int128;
  /// The frame value N / D (lowest terms, D > 0) at grid offset o: N 2^k / D
  /// + o. With s = min(k, ctz D) and D' = D / 2^s it is (N 2^(k-s) + o D') / D',
  /// in lowest terms: if s = ctz D, D' is odd and prime to N; otherwise
  /// k - s = 0 and D' divides D, prime to N. Bounds: |N| 2^(k-s) < 2^125 is
  /// checked, D' < 2^63 is checked and |o| < 2^62 (a cell corner), so
  /// |o D'| < 2^125 and the sum is below 2^126, exact in __int128.
  bool fixed_width_of(Int128 num, U128 den, std::int64_t o, Int128& n, std::uint64_t& d) const {
    const std::uint64_t lo = std::uint64_t(den);
    const unsigned tz = lo != 0 ? unsigned(__builtin_ctzll(lo)) : 64 + unsigned(__builtin_ctzll(std::uint64_t(den >> 64)));
    const unsigned s = k_ < tz ? k_ : tz, up = k_ - s;
    den >>= s;
    if ((den >> 63) != 0) return false;
    const U128 m = num < 0 ? U128(0) - U128(num) : U128(num);
    if ((m >> (125 - up)) != 0) return false;  // up <= 61 (k < grid_bits)
    n = num * (Int128(1) << up) + Int128(o) * Int128(den);
    d = std::uint64_t(den);
    return true;
  }
  bool to_grid_fixed_width(const Small_rational& v, std::int64_t o, Int128& n, std::uint64_t& d) const {
    if (v.is_small()) return fixed_width_of(v.small_num(), U128(v.small_den()), o, n, d);
    return to_grid_fixed_width(v.big(), o, n, d);
  }
  /// A GMP value: its one or two limbs read in place (mp_limb_t is 64 bits).
  bool to_grid_fixed_width(const nonobtuse::Rational& v, std::int64_t o, Int128& n, std::uint64_t& d) const {
    const mpz_srcptr num = mpq_numref(v.get_mpq_t()), den = mpq_denref(v.get_mpq_t());
    const int ns = num->_mp_size < 0 ? -num->_mp_size : num->_mp_size;
    if (ns > 2 || den->_mp_size > 2) return false;
    auto read = [](mpz_srcptr z, int size) {
      U128 m = 0;
      for (int i = size - 1; i >= 0; --i) m = (m << 64) | z->_mp_d[i];
      return m;
    };
    const U128 m = read(num, ns);
    if ((m >> 126) != 0) return false;
    return fixed_width_of(num->_mp_size < 0 ? -Int128(m) : Int128(m), read(den, den->_mp_size), o, n, d);
  }
  static void shift_down(Small_rational& v, unsigned k) { v.div_2exp(k); }
  static void shift_up(Small_rational& v, unsigned k) { v.mul_2exp(k); }
  static void shift_down(nonobtuse::Rational& v, unsigned k) { mpq_div_2exp(v.get_mpq_t(), v.get_mpq_t(), k); }
  static void shift_up(nonobtuse::Rational& v, unsigned k) { mpq_mul_2exp(v.get_mpq_t(), v.get_mpq_t(), k); }
  Rational down(Rational v) const {
    shift_down(v, k_);
    return v;
  }
  Rational up(Rational v) const {
    shift_up(v, k_);
    return v;
  }
  Rational x0_, y0_;
  std::int64_t ix0_, iy0_;
  unsigned k_;
};

/// An input edge through a leaf, in its frame: Quadtree_2::clipped_edges()
/// mapped by Leaf_mapper (the same exact points).
struct Frame_chord {
  std::int32_t edge = -1;
  Point entry, exit;
};

/// Into `out` (cleared first; its storage is reused).
inline void frame_chords(const Quadtree_2& qt, std::int32_t n, const Leaf_mapper& map, std::vector<Frame_chord>& out) {
  out.clear();
  const Quad_node& q = qt.node(n);
  for (std::int32_t k = 0; k < q.proper_edges; ++k) {
    const Grid_edge& g = qt.domain().edges[std::size_t(q.edges[std::size_t(k)])];
    auto [entry, exit] = map.chord(g.source, g.target);
    out.push_back({q.edges[std::size_t(k)], std::move(entry), std::move(exit)});
  }
}
inline std::vector<Frame_chord> frame_chords(const Quadtree_2& qt, std::int32_t n, const Leaf_mapper& map) {
  std::vector<Frame_chord> out;
  frame_chords(qt, n, map, out);
  return out;
}

/// check_case's verdict on the leaf's points brought to integers by their
/// common denominator (geometry/scaled_point.h: a positive scaling, the same
/// tiling and the same angle classes, every predicate in 128-bit integers)
/// when they fit; check_case itself otherwise, and on a failure, so that the
/// message is its own. Every triangle is still checked exactly.
template <class Leaf>
Tiling_result check_case_in_integers(const Leaf& leaf, const Case_result& r) {
#ifdef NONOBTUSE_CASES_USE_MPQ
  return check_case(leaf, r);
#else
  // Storage each thread keeps from one leaf to the next.
  static thread_local std::vector<Boundary_segment> boundary;
  static thread_local std::vector<Basic_exact_triangle<Scaled_point>> triangles;
  static thread_local std::vector<Basic_boundary_segment<Scaled_point>> scaled_boundary;
  region_boundary(leaf, boundary);
  Common_denominator common;
  for (const auto& t : r.triangles)
    for (const Point& p : t.v)
      if (!common.add(p)) return check_case(leaf, r);
  for (const auto& b : boundary)
    if (!common.add(b.a) || !common.add(b.b)) return check_case(leaf, r);
  triangles.resize(r.triangles.size());
  for (std::size_t i = 0; i < r.triangles.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k)
      if (!common.scale(r.triangles[i].v[k], triangles[i].v[k])) return check_case(leaf, r);
  scaled_boundary.resize(boundary.size());
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    if (!common.scale(boundary[i].a, scaled_boundary[i].a) || !common.scale(boundary[i].b, scaled_boundary[i].b))
      return check_case(leaf, r);
    scaled_boundary[i].may_subdivide = boundary[i].may_subdivide;
  }
  for (const auto& t : triangles)
    if (check_triangle(t) != Triangle_verdict::ok) return check_case(leaf, r);
  if (!check_tiling(triangles, scaled_boundary).ok) return check_case(leaf, r);
  return Tiling_result{};
#endif
}

/// Test seam for the safety net (test/test_cases_safety_net.cpp): when set,
/// called on every piece a boundary leaf's construction returns, before the
/// leaf check, so that a test can inject a failing construction. Null in
/// every program; set only while no mesher runs on another thread.
inline void (*tamper_piece_for_tests)(Case_result&) = nullptr;

/// The triangulation of leaf n in its 2x2 frame (Leaf_mapper(cell) maps it
/// to grid units), into `out`, whose storage is reused from one leaf to the
/// next: what the mesher's leaf loop reads. It maps each vertex itself, in
/// fixed-width integers where they fit (Leaf_mapper::to_grid_fixed_width).
inline void triangulate_leaf_in_frame(const Quadtree_2& qt, std::int32_t n, bool verify,
                                      Basic_leaf_triangulation<Point>& out) {
  const Quad_node& q = qt.node(n);
  const Leaf_mapper map(q.cell());
  // The side points in grid units, in the storage each thread keeps from one
  // leaf to the next (no allocation per side), then in the frame.
  static thread_local std::vector<Grid_point> side_points;
  static thread_local std::vector<std::int32_t> across;
  side_points.clear();
  for (int s = 0; s < 4; ++s) qt.append_side_points(n, s, side_points, across);
  static thread_local std::vector<Point> border;  // side points in the frame
  border.clear();
  for (Grid_point p : side_points) border.push_back(map.to_frame(p));
  auto midpoint_flags = [&]() {
    std::array<bool, 4> m{{false, false, false, false}};
    for (const Point& p : border) {
      bool found = false;
      for (int i = 0; i < 4; ++i)
        if (p == midpoint(i)) m[std::size_t(i)] = found = true;
      if (!found)
        throw Error("internal: balanced " + qt.describe_cell(q.cell()) + " has a side point " + to_string(p) +
                    " (2x2 frame) that is not a midpoint");
    }
    return m;
  };
  auto fail = [&](const std::string& name, const std::string& why) {
    throw Error("leaf triangulation failed at " + qt.describe_cell(q.cell()) + ", case " + name + ": " + why);
  };
  static thread_local std::vector<Case_result> pieces;
  pieces.clear();
  static thread_local std::vector<Frame_chord> chords;  // the leaf's input edges in the frame

  if (q.cls == Quad_class::interior) {
    const std::array<bool, 4> mids = midpoint_flags();
    pieces.push_back(triangulate_interior(mids));
    if (verify) {
      const std::string why = check_interior_piece(mids, pieces[0]);
      if (!why.empty()) fail(pieces[0].name, why);
    }
  } else if (q.kind == Boundary_kind::two_edge_case) {
    frame_chords(qt, n, map, chords);
    // The shared corner: the incoming edge ends there, the outgoing one starts there.
    const Shared_vertex sv = shared_vertex(qt.domain(), std::size_t(chords[0].edge), std::size_t(chords[1].edge));
    const Frame_chord& in = chords[0].edge == std::int32_t(sv.in) ? chords[0] : chords[1];
    const Frame_chord& out = chords[0].edge == std::int32_t(sv.in) ? chords[1] : chords[0];
    const Point v = map.to_frame(sv.v);
    pieces.push_back(triangulate_two_edge_frame(v, out.exit, in.entry, border));
    if (tamper_piece_for_tests) tamper_piece_for_tests(pieces[0]);
    if (verify) {
      // The wedge in the leaf's own frame: edges free, border stretch fixed.
      std::vector<Boundary_segment> b;
      b.push_back({v, out.exit, true});
      border_stretch(out.exit, in.entry, border, b);
      b.push_back({in.entry, v, true});
      for (const auto& t : pieces[0].triangles)
        if (check_triangle(t) != Triangle_verdict::ok) fail(pieces[0].name, "obtuse or clockwise triangle " + to_string(t.v[0]) + " " + to_string(t.v[1]) + " " + to_string(t.v[2]));
      const Tiling_result tr = check_tiling(pieces[0].triangles, b);
      if (!tr.ok) fail(pieces[0].name, tr.why);
    }
  } else {
    // One edge (case 1) or two edges with separate domain sides (case 2a,
    // section 5.4): each chord's side is triangulated on its own.
    const std::array<bool, 4> mids = midpoint_flags();
    frame_chords(qt, n, map, chords);
    for (const Frame_chord& c : chords) {
      One_edge_leaf leaf;
      leaf.e1 = c.entry;
      leaf.e2 = c.exit;
      leaf.midpoint = mids;
      restrict_midpoints(leaf);
      pieces.push_back(triangulate_one_edge(leaf));
      if (tamper_piece_for_tests) tamper_piece_for_tests(pieces.back());
      if (verify) {
        const Tiling_result tr = check_case_in_integers(leaf, pieces.back());
        if (!tr.ok) fail(pieces.back().name, tr.why);
      }
    }
  }
  out.case_name.clear();
  out.triangles.clear();
  for (auto& p : pieces) {
    if (!out.case_name.empty()) out.case_name += '+';
    out.case_name += p.name;
    for (auto& t : p.triangles) out.triangles.push_back(std::move(t));  // the pieces are not needed afterwards
  }
}

/// The triangulation of leaf n in grid units in the cases' number type (no
/// GMP where the values fit).
inline Basic_leaf_triangulation<Point> triangulate_leaf_in_case_numbers(const Quadtree_2& qt, std::int32_t n,
                                                                        bool verify) {
  Basic_leaf_triangulation<Point> out;
  triangulate_leaf_in_frame(qt, n, verify, out);
  const Leaf_mapper map(qt.node(n).cell());
  for (auto& t : out.triangles)
    for (auto& v : t.v) v = map.to_grid(v);
  return out;
}

/// The same with GMP rationals (Exact_triangle), as the mesh stores them.
inline Leaf_triangulation triangulate_leaf(const Quadtree_2& qt, std::int32_t n, bool verify) {
  Basic_leaf_triangulation<Point> in = triangulate_leaf_in_case_numbers(qt, n, verify);
  Leaf_triangulation out;
  out.case_name = std::move(in.case_name);
  out.triangles.reserve(in.triangles.size());
  for (const auto& t : in.triangles) {
    nonobtuse::Exact_triangle g;
    for (std::size_t i = 0; i < 3; ++i) g.v[i] = to_rational_point(t.v[i]);
    g.right_by_construction = t.right_by_construction;
    out.triangles.push_back(std::move(g));
  }
  return out;
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
