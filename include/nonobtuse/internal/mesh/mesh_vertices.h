// Mesh_vertices: the exact vertices of an Exact_mesh_2 in a compact layout.
//
// Most vertices of a quadtree mesh are points of the 62-bit dyadic grid
// (quad corners, midpoints, centres, most constructed points), and the frame
// maps a grid point g to world coordinates exactly: origin + g * 2^e. So a
// grid vertex is stored as its two int64 grid coordinates (16 bytes). The
// others (edge crossings, Steiner points) are rationals in grid units; those
// whose numerators fit 126 bits and denominators 64 bits (on the shared
// domains, all of them: crossings of an input edge with a grid line have
// the edge's small grid direction as denominator) are stored without a heap
// block: the 16-byte slot of such a vertex holds a tag with the index of its
// entry and one more number (the integer coordinate of a crossing, a
// denominator otherwise), and the entry the rest: for a point with one
// integer coordinate (such a crossing, most of them) 16 bytes when the other
// coordinate's denominator is below 2^27 (it then sits in the tag; on a
// domain snapped to 2^-b of the root side it is below 2^(b+1)) and 24
// otherwise, for the others 40; the rest are GMP rationals in world
// coordinates. Two
// GMP rationals with their four limb blocks take about 190 bytes in glibc's
// malloc, and they scatter small blocks over the heap.
//
// Nothing is rounded: operator[] rebuilds the exact Rational_point (by
// value; `const Rational_point& p = v[i]` extends the temporary's life), and
// push_back stores a world point as a grid point only when it is one
// exactly, and in the fixed-width form only when it fits. Readers that can
// work in integers ask is_grid / grid_point; the frame is the same for every
// grid vertex, so orientation and angle classes of three grid vertices are
// those of their grid coordinates (the map is a translation and a scaling by
// a power of two).
#ifndef NONOBTUSE_INTERNAL_MESH_MESH_VERTICES_H
#define NONOBTUSE_INTERNAL_MESH_MESH_VERTICES_H

#include <nonobtuse/internal/input/grid.h>
#include <nonobtuse/internal/input/rational.h>
#include <nonobtuse/internal/mesh/fixed_width_point.h>
#include <nonobtuse/internal/quadtree/wide_product.h>

#include <gmpxx.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <vector>

namespace nonobtuse {

class Mesh_vertices {
 public:
  /// Grid unit 1 at the world origin: integer points are grid points.
  Mesh_vertices() = default;
  /// world = (x0, y0) + g * 2^unit_exponent for a grid point g.
  Mesh_vertices(Rational x0, Rational y0, long unit_exponent)
      : x0_(std::move(x0)), y0_(std::move(y0)), e_(unit_exponent) {
    std::uint64_t dx = 0, dy = 0;
    integral_origin_ = fixed_width(grid_units(x0_, 0), ox_, dx) && dx == 1 && fixed_width(grid_units(y0_, 0), oy_, dy) && dy == 1;
  }
  Mesh_vertices(std::initializer_list<Rational_point> points) { assign(points.begin(), points.end()); }
  Mesh_vertices(const std::vector<Rational_point>& points) { assign(points.begin(), points.end()); }

  /// An empty store with the same frame.
  Mesh_vertices empty_copy() const { return Mesh_vertices(x0_, y0_, e_); }

  std::size_t size() const { return grid_.size(); }
  bool empty() const { return grid_.empty(); }
  void reserve(std::size_t n) { grid_.reserve(n); }
  std::size_t capacity() const { return grid_.capacity(); }
  /// The grid array only: the deques waste at most a block each.
  void shrink_to_fit() { grid_.shrink_to_fit(); }
  void clear() {
    grid_.clear();
    compact_.clear();
    crossing_.clear();
    small_crossing_.clear();
    rational_.clear();
  }
  /// New vertices are the grid point (0, 0) (for filling in afterwards).
  void resize(std::size_t n) {
    while (size() > n) pop_back();
    grid_.resize(n, Grid_point{0, 0});
  }

  /// The exact world coordinates of vertex i.
  Rational_point operator[](std::size_t i) const {
    const Grid_point g = grid_[i];
    if (!is_tag(g.x)) return {world(g.x, x0_), world(g.y, y0_)};
    if (form_of(g.x) == gmp_form) return rational_[index_of(g.x)];
    Fixed_width_point f{0, 0, 1, 1};
    fixed_point(i, f);
    return {world(f.nx, f.dx, x0_), world(f.ny, f.dy, y0_)};
  }
  Rational_point at(std::size_t i) const {
    if (i >= size()) throw std::out_of_range("Mesh_vertices::at");
    return (*this)[i];
  }
  Rational_point front() const { return (*this)[0]; }
  Rational_point back() const { return (*this)[size() - 1]; }

  /// Whether vertex i is a grid point of the frame (then grid_point(i) names it).
  bool is_grid(std::size_t i) const { return !is_tag(grid_[i].x); }
  Grid_point grid_point(std::size_t i) const { return grid_[i]; }
  /// Vertices that are not grid points: in the fixed-width form, as GMP rationals.
  std::size_t number_of_compact_points() const { return compact_.size() + crossing_.size() + small_crossing_.size(); }
  std::size_t number_of_gmp_points() const { return rational_.size(); }

  /// Coordinate k of vertex i in grid units as n / d (lowest terms, |n| <
  /// 2^126, 0 < d < 2^64; d = 1 for a grid point), unless it is a GMP point:
  /// what the fixed-width predicates and conversions read
  /// (mesh_vertex_predicates.h, double_conversion.h).
  bool fixed_coordinate(std::size_t i, int k, Int128& n, std::uint64_t& d) const {
    const Grid_point g = grid_[i];
    if (!is_tag(g.x)) {
      n = k == 0 ? g.x : g.y, d = 1;
      return true;
    }
    const std::uint64_t form = form_of(g.x);
    if (form == gmp_form) return false;
    const std::size_t j = index_of(g.x);
    if (form == compact_form) {
      const Compact_entry& c = compact_[j];
      if (k == 0) n = c.nx.value(), d = c.dx;
      else n = c.ny.value(), d = std::uint64_t(g.y);
    } else {
      if (k == ((form & 3) == crossing_x_form ? 0 : 1)) return n = g.y, d = 1, true;
      if (form & small_bit) {
        n = small_crossing_[j].value(), d = small_denominator_of(g.x);
      } else {
        const Crossing& c = crossing_[j];
        n = c.n.value(), d = c.d;
      }
    }
    return true;
  }
  /// Both coordinates of vertex i in that form (Fixed_width_point), unless it is a GMP point.
  bool fixed_point(std::size_t i, internal::Fixed_width_point& p) const {
    return fixed_coordinate(i, 0, p.nx, p.dx) && fixed_coordinate(i, 1, p.ny, p.dy);
  }
  /// The origin's coordinate k in grid units (world = (o + g) * 2^e), when
  /// it is an int64: then every fixed-width vertex has exact world
  /// coordinates (o d + n) / d * 2^e without GMP. A mesher's frame has its
  /// origin at the root corner, an integer in grid units: an int64 unless
  /// the root square is far from the world origin (then the 128-bit form).
  bool integral_origin(int k, std::int64_t& o) const {
    const Int128 w = k == 0 ? ox_ : oy_;
    o = std::int64_t(w);
    return integral_origin_ && w == Int128(o);
  }
  /// The same as a 128-bit integer (|o| < 2^126): a root square far from
  /// the world origin (a corner at 128 with side 32: 2^64 grid units) has
  /// no int64 origin but still this one.
  bool integral_origin(int k, Int128& o) const {
    o = k == 0 ? ox_ : oy_;
    return integral_origin_;
  }

  void push_grid(Grid_point g) { grid_.push_back(grid_slot(g)); }
  /// Any world point; stored as a grid point when it is one exactly.
  void push_back(const Rational_point& w) { grid_.push_back(slot_of(grid_units(w.x, x0_), grid_units(w.y, y0_), &w)); }
  /// A point given in grid units (the frame's integer coordinates, here any rationals).
  void push_grid_units(const Rational_point& q) { grid_.push_back(slot_of(q.x, q.y, nullptr)); }
  /// Replaces vertex i (the slot of a replaced non-grid point stays unused).
  void set(std::size_t i, const Rational_point& w) { grid_[i] = slot_of(grid_units(w.x, x0_), grid_units(w.y, y0_), &w); }

  /// Exact order of coordinate k (0: x, 1: y) of vertices i and j: -1, 0
  /// or +1. In grid units (the frame's map keeps the order): grid and
  /// fixed-width points by 256-bit cross products, no GMP; a GMP point by
  /// its rationals.
  int compare_coordinate(std::size_t i, std::size_t j, int k) const {
    const Grid_point gi = grid_[i], gj = grid_[j];
    if (!is_tag(gi.x) && !is_tag(gj.x)) {  // two grid points: int64
      const std::int64_t u = k == 0 ? gi.x : gi.y, w = k == 0 ? gj.x : gj.y;
      return (u > w) - (u < w);
    }
    Int128 ni, nj;
    std::uint64_t di, dj;
    if (fixed_coordinate(i, k, ni, di) && fixed_coordinate(j, k, nj, dj)) return internal::compare_fractions(ni, di, nj, dj);
    const Rational_point a = (*this)[i], b = (*this)[j];
    const int c = cmp(k == 0 ? a.x : a.y, k == 0 ? b.x : b.y);
    return (c > 0) - (c < 0);
  }

  /// The grid point at world point w, if w is one of this frame.
  bool grid_point_at(const Rational_point& w, Grid_point& g) const {
    return integer_of(grid_units(w.x, x0_), g.x) && integer_of(grid_units(w.y, y0_), g.y);
  }
  /// Exact order of coordinate k of vertex i and the grid coordinate g
  /// (-1, 0 or +1): in integers unless vertex i is a GMP point.
  int compare_coordinate_to_grid(std::size_t i, int k, std::int64_t g) const {
    Int128 n;
    std::uint64_t d;
    if (fixed_coordinate(i, k, n, d))
      return d == 1 ? (n > g) - (n < g) : internal::sign_of_product_difference(n, 1, g, Int128(d));
    const Rational_point a = (*this)[i];
    const int c = cmp(grid_units(k == 0 ? a.x : a.y, k == 0 ? x0_ : y0_), Rational(static_cast<long>(g)));
    return (c > 0) - (c < 0);
  }

  /// Every point has one stored form (a grid point when it is one, else
  /// the fixed-width form when it fits, else GMP; all in lowest terms), so
  /// two vertices are the same point exactly when their forms are equal:
  /// vertex sharing can hash and compare the forms.
  bool same_point(std::size_t i, std::size_t j) const {
    const Grid_point a = grid_[i], b = grid_[j];
    if (!is_tag(a.x) || !is_tag(b.x)) return a == b;  // a grid slot never equals a tagged one
    if (form_of(a.x) != form_of(b.x)) return false;  // the form is a function of the point
    if (form_of(a.x) == gmp_form) return rational_[index_of(a.x)] == rational_[index_of(b.x)];
    Fixed_width_point p{0, 0, 1, 1}, q{0, 0, 1, 1};
    fixed_point(i, p), fixed_point(j, q);
    return p == q;
  }
  std::uint64_t stored_hash(std::size_t i) const {
    const Grid_point g = grid_[i];
    if (!is_tag(g.x)) return mix(mix(std::uint64_t(g.x)) ^ std::uint64_t(g.y));
    if (form_of(g.x) == gmp_form) {
      const Rational_point& r = rational_[index_of(g.x)];
      return mix(mpz_get_ui(mpq_numref(r.x.get_mpq_t())) ^ mix(mpz_get_ui(mpq_denref(r.x.get_mpq_t())) ^
                 mix(mpz_get_ui(mpq_numref(r.y.get_mpq_t())) ^ mix(mpz_get_ui(mpq_denref(r.y.get_mpq_t()))))));
    }
    Fixed_width_point f{0, 0, 1, 1};
    fixed_point(i, f);
    const auto ux = static_cast<unsigned __int128>(f.nx), uy = static_cast<unsigned __int128>(f.ny);
    return mix(std::uint64_t(ux) ^ mix(std::uint64_t(ux >> 64) ^ mix(std::uint64_t(uy) ^
               mix(std::uint64_t(uy >> 64) ^ mix(f.dx ^ mix(f.dy))))));
  }
  void pop_back() {
    drop_entry(grid_.back());
    grid_.pop_back();
  }

  // Writing vertices in place, for the chunk merge (leaf_chunk.h): after
  // resize(n), set_* stores vertex i as push_* would, a non-grid point's
  // entry at the end of its store (so the set_* calls come in vertex order),
  // and a grid point stored as itself (stored_as_itself) may instead be
  // written into grid_slots()[i] by any thread, while no call grows the
  // store past capacity().
  void set_grid(std::size_t i, Grid_point g) { grid_[i] = grid_slot(g); }
  void set_fixed_width(std::size_t i, const internal::Fixed_width_point& c) { grid_[i] = fixed_width_slot(c); }
  void set_grid_units(std::size_t i, const Rational_point& q) { grid_[i] = slot_of(q.x, q.y, nullptr); }
  /// Undoes the last set_* (of vertex i): its entry goes, it is (0, 0) again.
  void unset(std::size_t i) {
    drop_entry(grid_[i]);
    grid_[i] = Grid_point{0, 0};
  }
  static bool stored_as_itself(Grid_point g) { return !is_tag(g.x) && !is_tag(g.y); }
  Grid_point* grid_slots() { return grid_.data(); }

 private:
  /// Removes the entry of slot g when it is the last one of its store.
  void drop_entry(Grid_point g) {
    if (is_tag(g.x)) {  // its entry goes too when it is the last one of its store
      const std::size_t j = index_of(g.x) + 1;
      const std::uint64_t form = form_of(g.x);
      if (form == compact_form && j == compact_.size()) compact_.pop_back();
      if ((form == crossing_x_form || form == crossing_y_form) && j == crossing_.size()) crossing_.pop_back();
      if ((form & small_bit) && j == small_crossing_.size()) small_crossing_.pop_back();
      if (form == gmp_form && j == rational_.size()) rational_.pop_back();
    }
  }
  /// The slot of grid point g: itself, or for tag values the form push_back gives them.
  Grid_point grid_slot(Grid_point g) {
    if (!is_tag(g.x) && !is_tag(g.y)) return g;
    const Rational_point w = world_of(g);
    return slot_of(grid_units(w.x, x0_), grid_units(w.y, y0_), &w);
  }

 public:

  const Rational& origin_x() const { return x0_; }
  const Rational& origin_y() const { return y0_; }
  long unit_exponent() const { return e_; }

  /// The same exact points in the same order (the frames may differ).
  friend bool operator==(const Mesh_vertices& a, const Mesh_vertices& b) {
    if (a.size() != b.size()) return false;
    const bool same_frame = a.e_ == b.e_ && a.x0_ == b.x0_ && a.y0_ == b.y0_;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (same_frame && a.is_grid(i) && b.is_grid(i)) {
        if (a.grid_[i] != b.grid_[i]) return false;
      } else if (a[i] != b[i]) {
        return false;
      }
    }
    return true;
  }
  friend bool operator!=(const Mesh_vertices& a, const Mesh_vertices& b) { return !(a == b); }

  /// Read-only iteration; dereferencing yields the exact point by value.
  class const_iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = Rational_point;
    using difference_type = std::ptrdiff_t;
    using reference = Rational_point;
    using pointer = void;
    const_iterator() = default;
    const_iterator(const Mesh_vertices* v, std::size_t i) : v_(v), i_(i) {}
    Rational_point operator*() const { return (*v_)[i_]; }
    Rational_point operator[](difference_type k) const { return (*v_)[std::size_t(difference_type(i_) + k)]; }
    const_iterator& operator++() { return ++i_, *this; }
    const_iterator operator++(int) { const_iterator t = *this; ++i_; return t; }
    const_iterator& operator--() { return --i_, *this; }
    const_iterator operator--(int) { const_iterator t = *this; --i_; return t; }
    const_iterator& operator+=(difference_type k) { i_ = std::size_t(difference_type(i_) + k); return *this; }
    const_iterator& operator-=(difference_type k) { return *this += -k; }
    friend const_iterator operator+(const_iterator a, difference_type k) { return a += k; }
    friend const_iterator operator+(difference_type k, const_iterator a) { return a += k; }
    friend const_iterator operator-(const_iterator a, difference_type k) { return a -= k; }
    friend difference_type operator-(const_iterator a, const_iterator b) { return difference_type(a.i_) - difference_type(b.i_); }
    friend bool operator==(const_iterator a, const_iterator b) { return a.i_ == b.i_; }
    friend bool operator!=(const_iterator a, const_iterator b) { return a.i_ != b.i_; }
    friend bool operator<(const_iterator a, const_iterator b) { return a.i_ < b.i_; }
    friend bool operator>(const_iterator a, const_iterator b) { return a.i_ > b.i_; }
    friend bool operator<=(const_iterator a, const_iterator b) { return a.i_ <= b.i_; }
    friend bool operator>=(const_iterator a, const_iterator b) { return a.i_ >= b.i_; }

   private:
    const Mesh_vertices* v_ = nullptr;
    std::size_t i_ = 0;
  };
  using iterator = const_iterator;
  using value_type = Rational_point;
  using size_type = std::size_t;
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size()}; }

  /// All points as plain rationals (for code that wants a vector).
  std::vector<Rational_point> to_vector() const { return std::vector<Rational_point>(begin(), end()); }

  /// The world point of grid point g in this frame.
  Rational_point world_of(Grid_point g) const { return {world(g.x, x0_), world(g.y, y0_)}; }

 private:
  /// A slot whose x is below tag_end (-2^62) is not a grid point: x -
  /// tag_begin holds its form (bits 0-2), the index of its entry (bits
  /// 3-34) and for a small crossing its denominator (bits 35-61). An int64
  /// coordinate in [tag_begin, tag_end) never makes a grid point
  /// (integer_of), so a slot is read one way only; the mesher's grid
  /// coordinates lie in [0, 2^62].
  static constexpr std::int64_t tag_begin = std::numeric_limits<std::int64_t>::min();
  static constexpr std::int64_t tag_end = tag_begin + (std::int64_t(1) << 62);
  /// Which store a tagged slot's entry is in, and what its y holds:
  /// compact_ (y: the y denominator), crossing_ with x (crossing_x_form) or
  /// y the int64 coordinate (y: that coordinate), small_crossing_ the same
  /// with small_bit set, rational_ (y unused).
  static constexpr std::uint64_t compact_form = 0, crossing_x_form = 1, crossing_y_form = 2, gmp_form = 3,
                                 small_bit = 4;
  static constexpr std::uint64_t small_denominator_limit = std::uint64_t(1) << 27;
  static bool is_tag(std::int64_t x) { return x < tag_end; }
  static std::uint64_t payload(std::int64_t x) { return std::uint64_t(x) - std::uint64_t(tag_begin); }
  static std::uint64_t form_of(std::int64_t x) { return payload(x) & 7; }
  static std::size_t index_of(std::int64_t x) { return std::size_t((payload(x) >> 3) & 0xffffffffu); }
  static std::uint64_t small_denominator_of(std::int64_t x) { return payload(x) >> 35; }
  static Grid_point tagged(std::size_t index, std::uint64_t form, std::int64_t y, std::uint64_t small_d = 0) {
    if (index > 0xffffffffu) throw std::length_error("Mesh_vertices: more than 2^32 points in one store");
    return {std::int64_t(std::uint64_t(tag_begin) + (small_d << 35 | std::uint64_t(index) << 3 | form)), y};
  }

  /// A point in grid units, each coordinate n / d in lowest terms, |n| < 2^126, 0 < d < 2^64.
  using Compact = internal::Fixed_width_point;

  /// A 128-bit numerator in two words: 8-byte aligned, so an entry packs
  /// without the padding an Int128 member's 16-byte alignment adds.
  struct Packed_int128 {
    std::uint64_t lo, hi;
    Packed_int128() = default;
    explicit Packed_int128(Int128 v)
        : lo(std::uint64_t(static_cast<unsigned __int128>(v))), hi(std::uint64_t(static_cast<unsigned __int128>(v) >> 64)) {}
    Int128 value() const { return Int128((static_cast<unsigned __int128>(hi) << 64) | lo); }
  };
  /// A fixed-width point with one coordinate an int64 (an input edge's
  /// crossing with a grid line, the most common non-grid vertex): the
  /// other coordinate n / d here, the int64 in the slot; 24 bytes, or only
  /// n (16 bytes, small_crossing_) when d is below small_denominator_limit.
  /// A point has this form exactly when it qualifies, so the stored forms
  /// stay one per point (same_point).
  struct Crossing {
    Packed_int128 n;
    std::uint64_t d;
  };
  /// The other fixed-width points: both numerators and the x denominator
  /// (the y denominator is in the slot); 40 bytes.
  struct Compact_entry {
    Packed_int128 nx, ny;
    std::uint64_t dx;
  };

  template <class It>
  void assign(It b, It e) {
    clear();
    for (; b != e; ++b) push_back(*b);
  }

  /// The slot for the point (gx, gy) in grid units (world point *w if the
  /// caller has it): a grid point, else a new compact or GMP entry.
  Grid_point slot_of(const Rational& gx, const Rational& gy, const Rational_point* w) {
    Grid_point g;
    if (integer_of(gx, g.x) && integer_of(gy, g.y)) return g;
    Compact c;
    if (fixed_width(gx, c.nx, c.dx) && fixed_width(gy, c.ny, c.dy)) return slot_of_fixed(c);
    if (w) {
      rational_.push_back(*w);
    } else {
      Rational x = gx, y = gy;
      to_world(x, x0_);
      to_world(y, y0_);
      rational_.push_back({std::move(x), std::move(y)});
    }
    return tagged(rational_.size() - 1, gmp_form, 0);
  }
  /// The slot of a fixed-width point that is not a grid point (or whose
  /// integer coordinates do not both make one): a new crossing or compact entry.
  Grid_point slot_of_fixed(const Compact& c) {
    auto int64 = [](Int128 n, std::uint64_t d) {
      return d == 1 && n >= std::numeric_limits<std::int64_t>::min() && n <= std::numeric_limits<std::int64_t>::max();
    };
    if (int64(c.nx, c.dx)) return crossing_slot(c.ny, c.dy, crossing_x_form, std::int64_t(c.nx));
    if (int64(c.ny, c.dy)) return crossing_slot(c.nx, c.dx, crossing_y_form, std::int64_t(c.ny));
    compact_.push_back({Packed_int128(c.nx), Packed_int128(c.ny), c.dx});
    return tagged(compact_.size() - 1, compact_form, std::int64_t(c.dy));
  }
  /// A crossing's slot: the fractional coordinate n / d, the form, the integer coordinate g.
  Grid_point crossing_slot(Int128 n, std::uint64_t d, std::uint64_t form, std::int64_t g) {
    if (d < small_denominator_limit) {
      small_crossing_.push_back(Packed_int128(n));
      return tagged(small_crossing_.size() - 1, form | small_bit, g, d);
    }
    crossing_.push_back({Packed_int128(n), d});
    return tagged(crossing_.size() - 1, form, g);
  }
  static std::uint64_t mix(std::uint64_t h) {  // splitmix64's finaliser
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebULL;
    return h ^ (h >> 31);
  }

  /// origin + g * 2^e, exactly (a power-of-two shift keeps the rational canonical).
  Rational world(std::int64_t g, const Rational& origin) const {
    Rational v(static_cast<long>(g));
    to_world(v, origin);
    return v;
  }
  /// n / d, in lowest terms already (so no canonicalize is needed).
  static Rational fraction(Int128 n, std::uint64_t d) {
    Rational v;
    const bool negative = n < 0;
    const unsigned __int128 m = negative ? -static_cast<unsigned __int128>(n) : static_cast<unsigned __int128>(n);
    const std::uint64_t words[2] = {std::uint64_t(m), std::uint64_t(m >> 64)};
    mpz_import(mpq_numref(v.get_mpq_t()), 2, -1, sizeof(std::uint64_t), 0, 0, words);
    if (negative) mpz_neg(mpq_numref(v.get_mpq_t()), mpq_numref(v.get_mpq_t()));
    mpz_import(mpq_denref(v.get_mpq_t()), 1, -1, sizeof(std::uint64_t), 0, 0, &d);
    return v;
  }
  /// origin + (n / d) * 2^e.
  Rational world(Int128 n, std::uint64_t d, const Rational& origin) const {
    Rational v = fraction(n, d);
    to_world(v, origin);
    return v;
  }
  void to_world(Rational& v, const Rational& origin) const {
    if (e_ >= 0) mpq_mul_2exp(v.get_mpq_t(), v.get_mpq_t(), mp_bitcnt_t(e_));
    else mpq_div_2exp(v.get_mpq_t(), v.get_mpq_t(), mp_bitcnt_t(-e_));
    v += origin;
  }
  /// (w - origin) / 2^e, exactly.
  Rational grid_units(const Rational& w, const Rational& origin) const {
    Rational v = w - origin;
    if (e_ >= 0) mpq_div_2exp(v.get_mpq_t(), v.get_mpq_t(), mp_bitcnt_t(e_));
    else mpq_mul_2exp(v.get_mpq_t(), v.get_mpq_t(), mp_bitcnt_t(-e_));
    return v;
  }
  /// v as an int64 outside the tag range, if it is one.
  static bool integer_of(const Rational& v, std::int64_t& g) {
    if (mpz_cmp_ui(mpq_denref(v.get_mpq_t()), 1) != 0 || !mpz_fits_slong_p(mpq_numref(v.get_mpq_t()))) return false;
    g = std::int64_t(mpz_get_si(mpq_numref(v.get_mpq_t())));
    return !is_tag(g);
  }
  /// v (canonical) as n / d with |n| < 2^126 and d < 2^64, if it fits.
  static bool fixed_width(const Rational& v, Int128& n, std::uint64_t& d) {
    const mpz_srcptr num = mpq_numref(v.get_mpq_t()), den = mpq_denref(v.get_mpq_t());
    if (mpz_sizeinbase(num, 2) > 126 || mpz_sizeinbase(den, 2) > 64) return false;
    std::uint64_t words[2] = {0, 0};
    std::size_t count = 0;
    mpz_export(words, &count, -1, sizeof(std::uint64_t), 0, 0, num);
    n = Int128((static_cast<unsigned __int128>(words[1]) << 64) | words[0]);
    if (mpz_sgn(num) < 0) n = -n;
    d = 0;
    mpz_export(&d, &count, -1, sizeof(std::uint64_t), 0, 0, den);
    return true;
  }

  std::vector<Grid_point> grid_;
  // Deques: growing them never copies what is stored (for the fixed-width
  // form, no transient second copy; mpq_class's move is not noexcept).
  std::deque<Compact_entry> compact_;
  std::deque<Crossing> crossing_;
  std::deque<Packed_int128> small_crossing_;
  std::deque<Rational_point> rational_;
  Rational x0_ = 0, y0_ = 0;
  long e_ = 0;
  Int128 ox_ = 0, oy_ = 0;  // the origin in grid units, if integral_origin_
  bool integral_origin_ = true;

 public:
  // The fixed-width form and its conversions, for the live mesh's store,
  // which keeps its vertices in the same forms (adapt/mesh_store.h).
  using Fixed_width_point = Compact;
  static bool to_fixed_width(const Rational& v, Int128& n, std::uint64_t& d) { return fixed_width(v, n, d); }
  static Rational from_fixed_width(Int128 n, std::uint64_t d) { return fraction(n, d); }
  /// A point in grid units given in the fixed-width form (each coordinate
  /// n / d in lowest terms, |n| < 2^126, 0 < d < 2^64): stored as push_grid_units
  /// would store it, without GMP.
  void push_fixed_width(const Fixed_width_point& c) { grid_.push_back(fixed_width_slot(c)); }

 private:
  Grid_point fixed_width_slot(const Fixed_width_point& c) {
    auto int64 = [](Int128 n) {
      return n >= std::numeric_limits<std::int64_t>::min() && n <= std::numeric_limits<std::int64_t>::max();
    };
    if (c.dx == 1 && c.dy == 1 && int64(c.nx) && int64(c.ny) && !is_tag(std::int64_t(c.nx)) &&
        !is_tag(std::int64_t(c.ny)))
      return {std::int64_t(c.nx), std::int64_t(c.ny)};
    return slot_of_fixed(c);
  }
};

}  // namespace nonobtuse

#endif
