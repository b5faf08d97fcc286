// Leaves in the paper's 2x2 frame, where its lemmas are stated.
//
// The quad is [0,2]^2. Paper labels (section 5.2, figure 5): corners c1..c4
// clockwise from the lower left, midpoints m1..m4 clockwise from the left
// side, centre a:
//
//      c2 (0,2) ---- m2 (1,2) ---- c3 (2,2)
//        |                           |
//      m1 (0,1)      a (1,1)       m3 (2,1)
//        |                           |
//      c1 (0,0) ---- m4 (1,0) ---- c4 (2,0)
//
// A leaf's triangulation may put vertices on the quad's sides only at its
// corners, at the points its neighbours put there (midpoints for balanced
// leaves, any number for two-edge leaves) and where input edges cross; it may
// add points inside the quad and on input edges. The region boundaries below
// encode exactly that for the tiling check: quad-side pieces are fixed,
// input-edge pieces free.
#ifndef NONOBTUSE_INTERNAL_CASES_CANONICAL_LEAF_H
#define NONOBTUSE_INTERNAL_CASES_CANONICAL_LEAF_H

#include <nonobtuse/internal/cases/case_number.h>
#include <nonobtuse/internal/geometry/check_tiling.h>
#include <nonobtuse/internal/geometry/exact_triangle.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {

// Rational, Point, Exact_triangle, Boundary_segment: the cases' exact number
// type (case_number.h).

inline Point pt(long x, long y) { return {Rational(x), Rational(y)}; }
inline Point pt(const Rational& x, const Rational& y) { return {x, y}; }

// Paper labels in the 2x2 frame.
inline Point c1() { return pt(0, 0); }
inline Point c2() { return pt(0, 2); }
inline Point c3() { return pt(2, 2); }
inline Point c4() { return pt(2, 0); }
inline Point m1() { return pt(0, 1); }
inline Point m2() { return pt(1, 2); }
inline Point m3() { return pt(2, 1); }
inline Point m4() { return pt(1, 0); }
inline Point center() { return pt(1, 1); }

/// Paper order of the midpoints: m1 left, m2 top, m3 right, m4 bottom.
inline Point midpoint(int i) {
  switch (i) {
    case 0: return m1();
    case 1: return m2();
    case 2: return m3();
    default: return m4();
  }
}

/// A balanced leaf crossed by one input edge (cases 1a/1b, sections 5.2-5.3).
/// The chord runs e1 -> e2 through the open square with the domain on its LEFT;
/// e1 and e2 are on the border of [0,2]^2. `midpoint[i]` says whether midpoint
/// m(i+1) is a vertex; flags of midpoints outside the closed region (or equal
/// to e1/e2) are false.
struct One_edge_leaf {
  Point e1, e2;
  std::array<bool, 4> midpoint{{false, false, false, false}};
};

/// A two-edge leaf (Definition 1, section 5.5) in canonical position: the
/// edges meet at c2 = (0,2); the domain is the wedge between c2 -> e1 and
/// c2 -> e2 (counter-clockwise: c2, e1, ..., e2). e1 lies on the bottom side;
/// e2 on the bottom side right of e1 (5.5.1) or on the right side (5.5.2,
/// c4 included). `side_points` are the required points strictly inside the
/// wedge's border stretch from e1 to e2 (bottom side, then right side), in
/// that order; any number of them, at any dyadic depth.
struct Two_edge_leaf {
  Point e1, e2;
  std::vector<Point> side_points;
};

/// What a case's construction returns: its triangles, counter-clockwise. The
/// case's name is its registry entry's (case_registry.h), written nowhere else.
using Case_triangles = std::vector<Exact_triangle>;

/// A selected case: its entry's paper name (e.g. "BL-2.6b") and the triangles
/// of its construction, counter-clockwise.
struct Case_result {
  std::string name;
  Case_triangles triangles;
};

/// Counter-clockwise border parameter of a point of the border of [0,2]^2, in
/// [0, 8): bottom [0,2], right [2,4], top [4,6], left [6,8].
inline Rational border_param(const Point& p) {
  if (p.y == 0 && p.x < 2) return p.x;
  if (p.x == 2 && p.y < 2) return 2 + p.y;
  if (p.y == 2 && p.x > 0) return 4 + (2 - p.x);
  return 6 + (2 - p.y);
}

inline bool on_border(const Point& p) {
  return ((p.x == 0 || p.x == 2) && p.y >= 0 && p.y <= 2) || ((p.y == 0 || p.y == 2) && p.x >= 0 && p.x <= 2);
}

/// The side border_param puts p on: 0 bottom, 1 right, 2 top, 3 left.
inline int border_side(const Point& p) {
  if (p.y == 0 && p.x < 2) return 0;
  if (p.x == 2 && p.y < 2) return 1;
  if (p.y == 2 && p.x > 0) return 2;
  return 3;
}

/// The sign of border_param(p) - border_param(q), for p on side sp and q on
/// side sq (border_side): the sides, then the one coordinate that moves
/// along the side, compared. No sum is formed: a chord endpoint is often a
/// large rational, and border_stretch compares each point several times.
inline int compare_border_params(const Point& p, int sp, const Point& q, int sq) {
  if (sp != sq) return sp < sq ? -1 : 1;
  auto cmp = [](const Rational& u, const Rational& v) { return u == v ? 0 : (u < v ? -1 : 1); };
  switch (sp) {
    case 0: return cmp(p.x, q.x);
    case 1: return cmp(p.y, q.y);
    case 2: return cmp(q.x, p.x);  // 4 + (2 - x): x decreasing
    default: return cmp(q.y, p.y);
  }
}

/// The fixed border stretch from a to b (counter-clockwise), split at the
/// corners and at the given extra points that lie strictly inside it. A
/// point's place is border_param(p), plus 8 when it is at most a's (the
/// stretch wraps past c1), compared as (wrapped, border_param) without
/// computing it.
inline void border_stretch(const Point& a, const Point& b, const std::vector<Point>& extra,
                           std::vector<Boundary_segment>& out) {
  struct Place {
    const Point* p;
    int side;
    bool wrapped;
  };
  const int sa = border_side(a);
  auto place = [&](const Point& p) {
    const int s = border_side(p);
    return Place{&p, s, compare_border_params(p, s, a, sa) <= 0};
  };
  auto order = [](const Place& u, const Place& v) {
    if (u.wrapped != v.wrapped) return v.wrapped ? -1 : 1;
    return compare_border_params(*u.p, u.side, *v.p, v.side);
  };
  const Place end = place(b);
  const Point corners[4] = {c1(), c4(), c3(), c2()};
  // Kept by each thread from one call to the next (every boundary leaf's
  // check takes one): no allocation per leaf. Not reentrant, and nothing
  // below calls border_stretch.
  static thread_local std::vector<Place> pts;
  pts.clear();
  auto add = [&](const Point& p) {
    const Place t = place(p);
    if (order(t, end) < 0) pts.push_back(t);
  };
  for (const Point& c : corners) add(c);
  for (const Point& p : extra) add(p);
  std::sort(pts.begin(), pts.end(), [&](const Place& u, const Place& v) { return order(u, v) < 0; });
  pts.erase(std::unique(pts.begin(), pts.end(), [&](const Place& u, const Place& v) { return order(u, v) == 0; }),
            pts.end());
  const Point* at = &a;
  for (const Place& t : pts) {
    out.push_back({*at, *t.p, false});
    at = t.p;
  }
  out.push_back({*at, b, false});
}

/// Region of a one-edge leaf: the chord (free) and the border from e2 back
/// to e1 (fixed), into `out` (cleared first; its storage is reused).
inline void region_boundary(const One_edge_leaf& leaf, std::vector<Boundary_segment>& out) {
  out.clear();
  out.push_back({leaf.e1, leaf.e2, true});
  static thread_local std::vector<Point> mids;  // storage kept from leaf to leaf
  mids.clear();
  for (int i = 0; i < 4; ++i)
    if (leaf.midpoint[std::size_t(i)]) mids.push_back(midpoint(i));
  border_stretch(leaf.e2, leaf.e1, mids, out);
}
inline std::vector<Boundary_segment> region_boundary(const One_edge_leaf& leaf) {
  std::vector<Boundary_segment> out;
  out.reserve(10);  // the chord, up to 4 corners and 4 midpoints, the last piece
  region_boundary(leaf, out);
  return out;
}

/// Region of a two-edge leaf: edges c2 -> e1 and e2 -> c2 (free), border from e1 to e2 (fixed).
inline void region_boundary(const Two_edge_leaf& leaf, std::vector<Boundary_segment>& out) {
  out.clear();
  out.push_back({c2(), leaf.e1, true});
  border_stretch(leaf.e1, leaf.e2, leaf.side_points, out);
  out.push_back({leaf.e2, c2(), true});
}
inline std::vector<Boundary_segment> region_boundary(const Two_edge_leaf& leaf) {
  std::vector<Boundary_segment> out;
  region_boundary(leaf, out);
  return out;
}

/// The exact verdict on a case's output: every triangle counter-clockwise and
/// non-obtuse, and the triangles tile the region exactly.
template <class Leaf>
Tiling_result check_case(const Leaf& leaf, const Case_result& r) {
  Tiling_result out;
  for (const auto& t : r.triangles) {
    const Triangle_verdict v = check_triangle(t);
    if (v != Triangle_verdict::ok) {
      out.ok = false;
      out.why = r.name + ": triangle " + to_string(t.v[0]) + " " + to_string(t.v[1]) + " " + to_string(t.v[2]) +
                (v == Triangle_verdict::obtuse ? " is obtuse" : " is not counter-clockwise with positive area");
      return out;
    }
  }
  static thread_local std::vector<Boundary_segment> boundary;  // storage kept from leaf to leaf
  region_boundary(leaf, boundary);
  out = check_tiling(r.triangles, boundary);
  if (!out.ok) out.why = r.name + ": " + out.why;
  return out;
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
