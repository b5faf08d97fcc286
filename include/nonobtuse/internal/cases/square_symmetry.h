// The eight symmetries of the square [0,2]^2 (rotations and reflections about
// its centre), exact, used to bring a leaf into the canonical position of its
// case family and its triangles back: the dispatcher's rotations, the
// adjacent families' diagonal reflection and the opposite family's normal
// form (x -> 2 - x and the half turn) are all this one type. A reflection
// reverses orientation: chords are reversed to keep the domain on their left,
// and triangles get their vertex order reversed to stay counter-clockwise.
#ifndef NONOBTUSE_INTERNAL_CASES_SQUARE_SYMMETRY_H
#define NONOBTUSE_INTERNAL_CASES_SQUARE_SYMMETRY_H

#include <nonobtuse/internal/cases/canonical_leaf.h>

#include <array>
#include <utility>

namespace nonobtuse {
namespace internal {
namespace cases {

/// p -> centre + M (p - centre) with M an integer matrix in {-1, 0, 1}.
struct Square_symmetry {
  int a = 1, b = 0, c = 0, d = 1;  // M = [[a, b], [c, d]]

  static Square_symmetry identity() { return {}; }
  /// Counter-clockwise rotation by k quarter turns.
  static Square_symmetry rotation(int k) {
    Square_symmetry s;
    for (int i = 0; i < ((k % 4) + 4) % 4; ++i) s = Square_symmetry{0, -1, 1, 0}.after(s);
    return s;
  }
  /// Reflection across the diagonal y = x (the paper's "vertical reflection
  /// followed by a counter-clockwise rotation by pi/2").
  static Square_symmetry diagonal_reflection() { return {0, 1, 1, 0}; }
  /// Reflection across the anti-diagonal x + y = 2 (through c2 and c4).
  static Square_symmetry antidiagonal_reflection() { return {0, -1, -1, 0}; }
  /// Reflection across the vertical bisector x = 1 (x -> 2 - x).
  static Square_symmetry horizontal_flip() { return {-1, 0, 0, 1}; }

  bool reverses_orientation() const { return a * d - b * c < 0; }
  /// This symmetry applied after s.
  Square_symmetry after(const Square_symmetry& s) const {
    return {a * s.a + b * s.c, a * s.b + b * s.d, c * s.a + d * s.c, c * s.b + d * s.d};
  }
  /// Inverse (M is orthogonal: its transpose).
  Square_symmetry inverse() const { return {a, c, b, d}; }

  /// p -> centre + M (p - centre) with one rational operation a coordinate
  /// at most: each row of M has a single entry +-1, so a coordinate maps to
  /// x, y, 2 - x or 2 - y (no products, no multiplication by +-1).
  Point operator()(const Point& p) const { return {coordinate(a, b, p), coordinate(c, d, p)}; }

  /// Midpoint flags (paper order m1..m4) moved by this symmetry.
  std::array<bool, 4> operator()(const std::array<bool, 4>& m) const {
    std::array<bool, 4> out{{false, false, false, false}};
    for (int i = 0; i < 4; ++i) {
      if (!m[std::size_t(i)]) continue;
      const Point q = (*this)(midpoint(i));
      for (int j = 0; j < 4; ++j)
        if (midpoint(j) == q) out[std::size_t(j)] = true;
    }
    return out;
  }

  One_edge_leaf operator()(const One_edge_leaf& l) const {
    One_edge_leaf out;
    out.e1 = (*this)(reverses_orientation() ? l.e2 : l.e1);
    out.e2 = (*this)(reverses_orientation() ? l.e1 : l.e2);
    out.midpoint = (*this)(l.midpoint);
    return out;
  }

  Exact_triangle operator()(const Exact_triangle& t) const {
    Exact_triangle out = t;
    for (int i = 0; i < 3; ++i) out.v[std::size_t(i)] = (*this)(t.v[std::size_t(i)]);
    if (reverses_orientation()) std::swap(out.v[1], out.v[2]);
    return out;
  }

  /// Maps a case's triangles in place (counter-clockwise kept).
  void apply(Case_triangles& triangles) const {
    if (a == 1 && d == 1) return;  // the identity (b = c = 0): nothing moves, nothing to copy
    const bool reverse = reverses_orientation();
    for (Exact_triangle& t : triangles) {
      for (Point& p : t.v) p = (*this)(p);
      if (reverse) std::swap(t.v[1], t.v[2]);
    }
  }
  void apply(Case_result& r) const { apply(r.triangles); }

 private:
  /// The coordinate of M p for the matrix row (u, v), in the square's frame.
  static Rational coordinate(int u, int v, const Point& p) {
    if (u == 1) return p.x;
    if (u == -1) return 2 - p.x;
    if (v == 1) return p.y;
    return 2 - p.y;
  }
};

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
