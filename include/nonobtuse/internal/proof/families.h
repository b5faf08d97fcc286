// The case families the dispatcher selects, as prover families
// (prover.h), and the paper's literal constructions as text variants.
//
// Each family enumerates one entry point of the case library over its whole
// contract: the parameters are the chord endpoints' free coordinates, the
// midpoint flags are fixed per family, and the contract the dispatcher
// guarantees (leaf_dispatch.h: endpoints on the named sides, a flag only for a
// midpoint of the closed region that is not an endpoint, restrict_midpoints)
// is applied by comparisons, so it forks like the code. The rotations the
// dispatcher applies before and after are isometries of the square: they
// keep orientation signs (reflections are undone by the code's vertex
// reversal) and dot products, so the canonical position proves every
// position.
//
// Each family also has `confirm`: the concrete (mpq) code run on an exact
// parameter point, returning the exact checker's complaint, so that every
// refutation is confirmed by the code the mesher runs.
#ifndef NONOBTUSE_INTERNAL_PROOF_FAMILIES_H
#define NONOBTUSE_INTERNAL_PROOF_FAMILIES_H

#include <nonobtuse/internal/cases/adjacent.h>
#include <nonobtuse/internal/cases/canonical_leaf.h>
#include <nonobtuse/internal/cases/interior.h>
#include <nonobtuse/internal/cases/opposite.h>
#include <nonobtuse/internal/proof/prover.h>
#include "sym/cases/adjacent.h"
#include "sym/cases/interior.h"
#include "sym/cases/opposite.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

namespace sc = nonobtuse::sym::internal::cases;
namespace rc = nonobtuse::internal::cases;

/// A prover family plus its concrete confirmation.
struct Checked_family {
  Family fam;
  std::function<std::string(const std::vector<Q>&)> confirm;  ///< "" if the concrete code passes there
  bool text_variant = false;
};

inline std::string flag_string(const std::array<bool, 4>& m) {
  std::string s;
  for (int i = 0; i < 4; ++i)
    if (m[std::size_t(i)]) s += (s.empty() ? "" : ",") + std::string("m") + char('1' + i);
  return "{" + s + "}";
}

inline Box box2(long lo0, long hi0, long lo1, long hi1) {
  return Box{{Q(lo0), Q(lo1)}, {Q(hi0), Q(hi1)}};
}

/// The dispatcher's midpoint rule (leaf_dispatch.h, restrict_midpoints): a
/// flag only for a midpoint that is not an endpoint and not right of the chord.
template <class Leaf, class Pt, class Orient, class Mid>
bool flags_in_contract(const Leaf& leaf, Orient orientation, Mid midpoint) {
  for (int i = 0; i < 4; ++i) {
    if (!leaf.midpoint[std::size_t(i)]) continue;
    const Pt m = midpoint(i);
    if (m == leaf.e1 || m == leaf.e2 || orientation(leaf.e1, leaf.e2, m) < 0) return false;
  }
  return true;
}

inline Run_output sym_output(const sc::Case_result& r, std::vector<sym::Boundary_segment> boundary) {
  Run_output o;
  o.name = r.name;
  o.triangles = r.triangles;
  o.boundary = std::move(boundary);
  return o;
}

inline std::string concrete_verdict(const rc::One_edge_leaf& leaf, const std::function<rc::Case_result()>& f) {
  try {
    const rc::Case_result r = f();
    const Tiling_result t = rc::check_case(leaf, r);
    return t.ok ? "" : t.why;
  } catch (const std::exception& e) {
    return std::string("throws: ") + e.what();
  }
}

inline Rational to_rational(const Q& q) { return Rational(q); }

/// One run of triangulate_adjacent on the chord L = (0, yl), B = (xb, 0)
/// (`big`: L -> B, else B -> L), xb and yl functions of the family's
/// parameters; the dispatcher's contract first (comparisons, so it forks).
inline Run_output adjacent_run(bool big, const std::array<bool, 4>& mids, const Sym& xb, const Sym& yl) {
  Run_output out;
  if (!(xb > 0 && xb < 2 && yl > 0 && yl < 2)) return out.outside = true, out;
  const sym::Rational_point L{Sym(0), yl}, B{xb, Sym(0)};
  sc::One_edge_leaf leaf{big ? L : B, big ? B : L, mids};
  if (!flags_in_contract<sc::One_edge_leaf, sym::Rational_point>(
          leaf, [](const auto& a, const auto& b, const auto& m) { return sym::internal::orientation(a, b, m); },
          [](int i) { return sc::midpoint(i); }))
    return out.outside = true, out;
  return sym_output(sc::triangulate_adjacent(leaf), sc::region_boundary(leaf));
}

inline std::string adjacent_family_name(bool big, const std::array<bool, 4>& mids) {
  return std::string("5.2 adjacent ") + (big ? "L->B " : "B->L ") + flag_string(mids);
}

/// The adjacent families whose BR-2.1b paths are proved in a chart family
/// (br21b_chart_family below): L->B {m1, m2} (BR directly) and L->B
/// {m3, m4} (BR after the diagonal reflection, which swaps xb and yl).
/// 0: none, 1: direct, 2: reflected.
inline int br21b_chart_kind(bool big, const std::array<bool, 4>& mids) {
  if (big && mids[0] && mids[1] && !mids[2] && !mids[3]) return 1;
  if (big && !mids[0] && !mids[1] && mids[2] && mids[3]) return 2;
  return 0;
}

inline std::string br21b_chart_name(int kind) {
  return adjacent_family_name(true, kind == 1 ? std::array<bool, 4>{{true, true, false, false}}
                                              : std::array<bool, 4>{{false, false, true, true}}) +
         " BR-2.1b chart";
}

/// Section 5.2 (triangulate_adjacent): L = (0, yl), B = (xb, 0), 0 < xb, yl < 2;
/// `big`: chord L -> B (the domain away from c1), else B -> L (corner side).
/// BR-2.1b's paths are delegated to its chart family (verdict 'W').
inline Checked_family adjacent_family(bool big, const std::array<bool, 4>& mids) {
  Checked_family c;
  c.fam.name = adjacent_family_name(big, mids);
  c.fam.params = {"xb", "yl"};
  c.fam.root = box2(0, 2, 0, 2);
  const int chart = br21b_chart_kind(big, mids);
  if (chart) c.fam.delegates_to = {br21b_chart_name(chart)};
  c.fam.run = [big, mids, chart]() {
    Run_output out = adjacent_run(big, mids, Sym::param(0), Sym::param(1));
    if (chart && !out.outside && out.name == "BR-2.1b") out.delegated = br21b_chart_name(chart);
    return out;
  };
  c.confirm = [big, mids](const std::vector<Q>& x) {
    const Rational_point L{Rational(0), to_rational(x[1])}, B{to_rational(x[0]), Rational(0)};
    const rc::One_edge_leaf leaf{big ? L : B, big ? B : L, mids};
    return concrete_verdict(leaf, [&] { return rc::triangulate_adjacent(leaf); });
  };
  return c;
}

/// BR-2.1b's chart (kind 1: L->B {m1, m2}; kind 2: L->B {m3, m4}, the
/// diagonal reflection of it). BR-2.1b is selected for e1 = (0, y),
/// e2 = (x, 0) with 1 < x < 2, 0 < y < 1 and b = (x, y) strictly inside
/// Disk(c3, c4): (2 - x)^2 + (1 - y)^2 < 1. Polar coordinates about the
/// disk's centre (2, 1), rationally parametrised,
///   x = 2 - r c,  y = 1 - r s,  c = (1 - t^2)/(1 + t^2),  s = 2t/(1 + t^2),
/// map the box (r, t) in [0, 1]^2 onto the closed quarter disk {x <= 2,
/// y <= 1}: for every real (x, y) of the case, r = |(x, y) - (2, 1)| in
/// (0, 1) and t = tan(theta/2) in (0, 1) for the angle theta in (0, pi/2)
/// with (2 - x, 1 - y) = r (cos theta, sin theta). The circle is the face
/// r = 1 and its tangency point (2, 0) with the bottom side (where
/// yb = (2 - x)^2 / 2 and the circle meet) the corner (1, 1), so the
/// split becomes a box face. The same code runs on (x, y) (kind 2: on
/// xb = y, yl = x); the paths that are not BR-2.1b are outside here (the
/// adjacent family proves them), and the family's BR-2.1b paths (verdict
/// 'W') are proved here: every point of theirs is the image of a point of
/// the box, where the same code takes the same path.
inline Checked_family br21b_chart_family(int kind) {
  const std::array<bool, 4> mids = kind == 1 ? std::array<bool, 4>{{true, true, false, false}}
                                             : std::array<bool, 4>{{false, false, true, true}};
  Checked_family c;
  c.fam.name = br21b_chart_name(kind);
  c.fam.params = {"r", "t"};
  c.fam.root = box2(0, 1, 0, 1);
  c.fam.run = [kind, mids]() {
    const Sym r = Sym::param(0), t = Sym::param(1);
    const Sym den = 1 + t * t;
    const Sym x = 2 - r * (1 - t * t) / den, y = 1 - r * (2 * t) / den;
    Run_output out = kind == 1 ? adjacent_run(true, mids, x, y) : adjacent_run(true, mids, y, x);
    if (out.name != "BR-2.1b") out.outside = true;
    return out;
  };
  c.confirm = [kind, mids](const std::vector<Q>& p) {
    const Q den = 1 + p[1] * p[1];
    const Q x = 2 - p[0] * (1 - p[1] * p[1]) / den, y = 1 - p[0] * (2 * p[1]) / den;
    const Rational_point L{Rational(0), to_rational(kind == 1 ? y : x)}, B{to_rational(kind == 1 ? x : y), Rational(0)};
    const rc::One_edge_leaf leaf{L, B, mids};
    return concrete_verdict(leaf, [&] { return rc::triangulate_adjacent(leaf); });
  };
  return c;
}

/// Section 5.3 (triangulate_opposite): the chord joins (0, yl) and (2, yr),
/// 0 <= yl, yr <= 2 (corners included: every corner chord is routed here);
/// `left_to_right` gives its direction.
inline Checked_family opposite_family(bool left_to_right, const std::array<bool, 4>& mids) {
  Checked_family c;
  c.fam.name = std::string("5.3 opposite ") + (left_to_right ? "left->right " : "right->left ") + flag_string(mids);
  c.fam.params = {"yl", "yr"};
  c.fam.root = box2(0, 2, 0, 2);
  c.fam.run = [left_to_right, mids]() {
    const Sym yl = Sym::param(0), yr = Sym::param(1);
    Run_output out;
    const sym::Rational_point l{Sym(0), yl}, r{Sym(2), yr};
    sc::One_edge_leaf leaf{left_to_right ? l : r, left_to_right ? r : l, mids};
    // A chord along the bottom or top side is no chord (opposite.h throws).
    if (yl == yr && (yl == 0 || yl == 2)) return out.outside = true, out;
    if (!flags_in_contract<sc::One_edge_leaf, sym::Rational_point>(
            leaf, [](const auto& a, const auto& b, const auto& m) { return sym::internal::orientation(a, b, m); },
            [](int i) { return sc::midpoint(i); }))
      return out.outside = true, out;
    return sym_output(sc::triangulate_opposite(leaf), sc::region_boundary(leaf));
  };
  c.confirm = [left_to_right, mids](const std::vector<Q>& x) {
    const Rational_point l{Rational(0), to_rational(x[0])}, r{Rational(2), to_rational(x[1])};
    const rc::One_edge_leaf leaf{left_to_right ? l : r, left_to_right ? r : l, mids};
    return concrete_verdict(leaf, [&] { return rc::triangulate_opposite(leaf); });
  };
  return c;
}

/// Section 5.1 (triangulate_interior): no parameter; the region is the square
/// with its sides split at the present midpoints.
inline Checked_family interior_family(const std::array<bool, 4>& mids) {
  Checked_family c;
  c.fam.name = "5.1 interior " + flag_string(mids);
  c.fam.root = Box{};
  c.fam.run = [mids]() {
    std::vector<sym::Rational_point> m;
    for (int i = 0; i < 4; ++i)
      if (mids[std::size_t(i)]) m.push_back(sc::midpoint(i));
    std::vector<sym::Boundary_segment> b;
    sc::border_stretch(sc::c1(), sc::c1(), m, b);
    return sym_output(sc::triangulate_interior(mids), b);
  };
  c.confirm = [](const std::vector<Q>&) { return std::string("(no parameters)"); };
  return c;
}

/// Every family the dispatcher can select (one-edge leaves and interior
/// leaves; two-edge leaves are not covered yet, see doc/proofs.md).
inline std::vector<Checked_family> dispatcher_families() {
  std::vector<Checked_family> out;
  for (unsigned m = 0; m < 16; ++m) {
    const std::array<bool, 4> mids{{bool(m & 1), bool(m & 2), bool(m & 4), bool(m & 8)}};
    out.push_back(interior_family(mids));
  }
  for (int dir = 0; dir < 2; ++dir)
    for (unsigned m = 0; m < 16; ++m) {
      const std::array<bool, 4> mids{{bool(m & 1), bool(m & 2), bool(m & 4), bool(m & 8)}};
      out.push_back(adjacent_family(dir == 0, mids));
    }
  out.push_back(br21b_chart_family(1));
  out.push_back(br21b_chart_family(2));
  for (int dir = 0; dir < 2; ++dir)
    for (unsigned m = 0; m < 16; ++m) {
      const std::array<bool, 4> mids{{bool(m & 1), bool(m & 2), bool(m & 4), bool(m & 8)}};
      out.push_back(opposite_family(dir == 0, mids));
    }
  return out;
}

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
