// Certifying one sign condition of one path on one box (doc/proofs.md).
//
// A condition is "f > 0" (a triangle's orientation, a divisor that must not
// vanish: "f != 0") or "f >= 0" (the dot product at a vertex: not obtuse), f
// a rational function of the parameters. It holds on the path's part of the
// box if the possible signs of f there are all wanted. The possible signs come
// from, in this order:
//  'B' the Bernstein bounds on the box, with zero faces that the path's
//      constraints exclude removed (bernstein.h, symbolic.h);
//  'D' factoring out a path constraint: if the constraint polynomial g divides
//      f = g q, the signs of f are products of g's recorded signs and q's
//      possible signs (this decides conditions that are zero exactly on a
//      selector's boundary, e.g. a right angle on the threshold curve);
//  'Z' f identically zero (a right angle by construction);
//  'C' a zero at an excluded box corner, decided in its blow-up charts;
//  'S' f with a denominator of certified sign dropped, or after a shear
//      along a path constraint (settled_after_shear below);
//  'O' f in the path's order chart: ordered parameters replaced by their
//      gaps (order_chart below).
// 'V' means the possible signs are all unwanted: violated wherever the path
// is feasible; '?' undecided (the driver subdivides).
#ifndef NONOBTUSE_INTERNAL_PROOF_CERTIFY_H
#define NONOBTUSE_INTERNAL_PROOF_CERTIFY_H

#include <nonobtuse/internal/proof/symbolic.h>

#include <array>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

inline int mask_product(int a, int b) {
  int r = 0;
  for (int s = -1; s <= 1; ++s)
    for (int t = -1; t <= 1; ++t)
      if ((a & mask_of(s)) && (b & mask_of(t))) r |= mask_of(s * t);
  return r;
}

/// Possible signs of p, using Bernstein bounds and factors that are path constraints.
inline int possible_signs_factored(const Poly& p, const Box& box, const std::vector<Constraint>& cs, int depth,
                                   bool* used_factor) {
  int m = possible_signs(p, box, cs);
  if (depth == 0 || m == POS || m == NEG || m == ZERO || m == 0) return m;
  for (const Constraint& c : cs) {
    if (c.key.is_constant()) continue;
    auto q = p.divided_by(c.key);
    if (!q) continue;
    bool dummy = false;
    const int mq = possible_signs_factored(*q, box, cs, depth - 1, &dummy);
    const int mm = m & mask_product(c.mask, mq);
    if (mm != m) {
      m = mm;
      if (used_factor) *used_factor = true;
    }
    if (m == POS || m == NEG || m == ZERO) break;
  }
  // p = lambda K + r with K >= 0 a constraint, lambda > 0 a constant chosen to
  // cancel one monomial of K in p, and r >= 0 on the box: then p >= 0 (and
  // p > 0 if K > 0 or r > 0). Symmetrically for p <= 0.
  for (const Constraint& c : cs) {
    if (m == POS || m == NEG || m == ZERO) break;
    if (c.key.is_constant()) continue;
    const bool nonneg = (c.mask & NEG) == 0, nonpos = (c.mask & POS) == 0;
    if (!nonneg && !nonpos) continue;
    const Poly K = nonneg ? c.key : -c.key;
    const bool strict = (c.mask & ZERO) == 0;
    for (const auto& t : K.terms()) {
      Q coeff(0);
      for (const auto& u : p.terms())
        if (u.e == t.e) coeff = u.c;
      if (coeff == 0) continue;
      const Q lambda = coeff / t.c;
      const int mr = possible_signs(p - lambda * K, box, cs);
      int derived = ANY;
      if (lambda > 0 && (mr & NEG) == 0) derived = (strict || mr == POS) ? POS : (POS | ZERO);
      if (lambda < 0 && (mr & POS) == 0) derived = (strict || mr == NEG) ? NEG : (NEG | ZERO);
      if ((m & derived) != m) {
        m &= derived;
        if (used_factor) *used_factor = true;
      }
    }
  }
  return m;
}

/// p with the parameters of degenerate box dimensions (lo == hi) replaced by their value.
inline Poly substitute_fixed(const Poly& p, const Box& box) {
  bool any = false;
  for (std::size_t i = 0; i < box.dim(); ++i) any |= box.lo[i] == box.hi[i] && p.degree(int(i)) > 0;
  if (!any) return p;
  Poly r;
  for (const auto& t : p.terms()) {
    Q c = t.c;
    Poly m(Q(1));
    for (int i = 0; i < Poly::max_vars; ++i) {
      const bool fixed = std::size_t(i) < box.dim() && box.lo[std::size_t(i)] == box.hi[std::size_t(i)];
      for (int k = 0; k < t.e[std::size_t(i)]; ++k) {
        if (fixed) c *= box.lo[std::size_t(i)];
        else m = m * Poly::var(i);
      }
    }
    r = r + c * m;
  }
  return r;
}

/// p with x_v replaced by the polynomial L.
inline Poly compose(const Poly& p, int v, const Poly& L) {
  if (p.degree(v) == 0) return p;
  std::vector<Poly> pw{Poly(Q(1))};
  Poly r;
  for (const auto& t : p.terms()) {
    const int k = t.e[std::size_t(v)];
    while (int(pw.size()) <= k) pw.push_back(pw.back() * L);
    Poly m(t.c);
    for (int i = 0; i < Poly::max_vars; ++i)
      if (i != v)
        for (int j = 0; j < t.e[std::size_t(i)]; ++j) m = m * Poly::var(i);
    r = r + m * pw[std::size_t(k)];
  }
  return r;
}

/// A path's box and constraints simplified for certification.
struct Reduced_path {
  Box box;
  std::vector<Constraint> cs;
  std::vector<std::pair<int, Poly>> subs;  ///< x_v := L, in order (linear equalities eliminated)
  Poly reduce(const Poly& p) const {
    Poly r = p;
    for (const auto& [v, L] : subs) r = compose(r, v, L);
    return substitute_fixed(r, box);
  }
};

/// Does x_v occur in p only as a * x_v, with a constant coefficient a and in
/// no term with another variable? Then p = a * x_v + (p without x_v), and
/// x_v can be solved for (eliminated, or sheared along).
inline bool isolated_linear(const Poly& p, int v, Q& a) {
  if (p.degree(v) != 1) return false;
  for (const auto& t : p.terms())
    if (t.e[std::size_t(v)]) {
      for (int i = 0; i < Poly::max_vars; ++i)
        if (i != v && t.e[std::size_t(i)]) return false;
      a = t.c;
    }
  return true;
}

/// Simplifies a path: fixed parameters substituted; an equality linear in a
/// parameter with a constant coefficient (x1 = x0, ...) eliminates that
/// parameter (its box bounds become constraints); every constraint linear in
/// a single parameter (x_i <= r, ...) shrinks that parameter's interval (the
/// closed hull: strict constraints stay in the list, so their boundary is
/// still excluded). Returns false if the path is empty on the box.
inline bool simplify_path(Reduced_path& rp) {
  Box& box = rp.box;
  std::vector<Constraint>& cs = rp.cs;
  for (int round = 0; round < 4; ++round) {
    bool changed = false;
    for (std::size_t ci = 0; ci < cs.size(); ++ci) {
      Constraint& c = cs[ci];
      c.key = rp.reduce(c.key).sign_key();
      if (c.key.is_constant()) {
        if (!(c.mask & mask_of(sgn(c.key.constant())))) return false;
        continue;
      }
      int var = -1;
      bool linear = true;
      for (const auto& t : c.key.terms()) {
        int deg = 0, v = -1;
        for (int i = 0; i < Poly::max_vars; ++i)
          if (t.e[std::size_t(i)]) deg += t.e[std::size_t(i)], v = i;
        if (deg > 1 || (deg == 1 && var >= 0 && var != v)) linear = false;
        if (deg == 1) var = v;
      }
      if (!linear && c.mask == ZERO) {
        // x_v with a constant coefficient, x_v in no other term: eliminate it.
        for (int v = 0; v < int(box.dim()); ++v) {
          Q a(0);
          if (!isolated_linear(c.key, v, a)) continue;
          const Poly L = Q(-1 / a) * (c.key - a * Poly::var(v));
          const Q lo = box.lo[std::size_t(v)], hi = box.hi[std::size_t(v)];
          rp.subs.push_back({v, L});
          box.lo[std::size_t(v)] = box.hi[std::size_t(v)] = lo;  // no polynomial uses x_v any more
          cs.push_back({(L - Poly(lo)).sign_key(), POS | ZERO});
          cs.push_back({(Poly(hi) - L).sign_key(), POS | ZERO});
          changed = true;
          break;
        }
        continue;
      }
      if (!linear || var < 0) continue;
      Q a(0), b(0);
      for (const auto& t : c.key.terms()) (t.e[std::size_t(var)] ? a : b) = t.c;
      const Q r = -b / a;  // a x + b has the sign of a (x - r)
      const int m = a > 0 ? c.mask : (((c.mask & NEG) ? POS : 0) | (c.mask & ZERO) | ((c.mask & POS) ? NEG : 0));
      Q& lo = box.lo[std::size_t(var)];
      Q& hi = box.hi[std::size_t(var)];
      if (!(m & POS) && hi > r) hi = r, changed = true;
      if (!(m & NEG) && lo < r) lo = r, changed = true;
      if (m == ZERO && (lo != r || hi != r)) lo = hi = r, changed = true;
      if (lo > hi) return false;
    }
    if (!changed) break;
  }
  for (Constraint& c : cs) {
    c.key = rp.reduce(c.key).sign_key();
    if (c.key.is_constant() && !(c.mask & mask_of(sgn(c.key.constant())))) return false;
  }
  return true;
}

/// p(v + s r (1, t)) or p(v + s r (t, 1)) (chart 0 / 1) in the parameters
/// r = x2, t = x3, divided by the largest power of r: the blow-up of the
/// vertex v of a 2-parameter box, in the quadrant of signs s.
inline Poly chart_poly(const Poly& p, const std::vector<Q>& v, const std::array<int, 2>& s, int chart) {
  const Poly r = Poly::var(2), t = Poly::var(3);
  const Poly d0 = Q(s[0]) * (chart == 0 ? r : r * t), d1 = Q(s[1]) * (chart == 0 ? r * t : r);
  Poly q = compose(compose(p, 0, Poly(v[0]) + d0), 1, Poly(v[1]) + d1);
  if (q.is_zero()) return q;
  int k = 99;
  for (const auto& term : q.terms()) k = std::min(k, int(term.e[2]));
  if (k == 0) return q;
  Poly out;
  for (const auto& term : q.terms()) {
    Poly m(term.c);
    for (int i = 0; i < Poly::max_vars; ++i)
      for (int j = 0; j < term.e[std::size_t(i)] - (i == 2 ? k : 0); ++j) m = m * Poly::var(i);
    out = out + m;
  }
  return out;
}

/// Halvings allowed per chart (the blow-up of one corner).
inline int& chart_budget() {
  static int b = 64;
  return b;
}

/// Certifies "sign of p in want" near a vertex v of a 2-parameter box where
/// p(v) = 0 and v itself is excluded (an open boundary corner of the
/// region): in the two blow-up charts of v (r in (0, h], t in [0, 1]) with a
/// few halvings. Constraints are transformed the same way, plus r > 0.
inline bool certify_at_vertex(const Poly& p, int want, const Reduced_path& rp, const std::vector<Q>& v,
                              const std::array<int, 2>& s, const Q& h0, const Q& h1) {
  for (int chart = 0; chart < 2; ++chart) {
    std::vector<Constraint> cs;
    for (const Constraint& c : rp.cs) cs.push_back({chart_poly(c.key, v, s, chart).sign_key(), c.mask});
    cs.push_back({Poly::var(2), POS});
    const Poly q = chart_poly(p, v, s, chart);
    // r up to the box side along the chart's main axis; t in [0, 1] covers
    // the box's half on that side of its diagonal (the other chart the rest).
    const Q hr = chart == 0 ? h0 : h1;
    std::vector<Box> todo{Box{{Q(0), Q(0), Q(0), Q(0)}, {Q(0), Q(0), hr, Q(1)}}};
    const Q ratio = chart == 0 ? Q(h1 / h0) : Q(h0 / h1);
    // t beyond the box's aspect ratio leaves the box: only t <= ratio is needed.
    if (ratio < 1) todo[0].hi[3] = ratio;
    int budget = chart_budget();
    while (!todo.empty()) {
      const Box b = todo.back();
      todo.pop_back();
      Reduced_path sub{b, cs, {}};
      if (!simplify_path(sub)) continue;  // the path misses this part of the chart
      bool dummy = false;
      const int m = possible_signs_factored(sub.reduce(q), sub.box, sub.cs, 2, &dummy);
      if ((m & ~want) == 0) continue;
      if (--budget < 0) return false;
      for (int k = 0; k < 4; ++k) {
        Box c = b;
        for (int i = 2; i < 4; ++i) {
          const Q mid = (b.lo[std::size_t(i)] + b.hi[std::size_t(i)]) / 2;
          if (((k >> (i - 2)) & 1) == 0) c.hi[std::size_t(i)] = mid;
          else c.lo[std::size_t(i)] = mid;
        }
        todo.push_back(c);
      }
    }
  }
  return true;
}

/// Bernstein enclosure [lo, hi] of p on box (smallest and largest coefficient).
inline void bernstein_range(const Poly& p, const Box& box, Q& lo, Q& hi) {
  if (p.is_constant()) {
    lo = hi = p.is_zero() ? Q(0) : p.constant();
    return;
  }
  const Bernstein B = bernstein(p, box);
  lo = hi = B.b[0];
  for (const Q& c : B.b) {
    if (c < lo) lo = c;
    if (c > hi) hi = c;
  }
}

/// Halvings allowed per shear (doc/proofs.md, verdict 'S').
inline int& shear_budget() {
  static int b = 48;
  return b;
}

/// Is `settled(sub)` true on every piece of box `b` (with constraints `cs`)
/// that the path meets, halving `b` in every non-degenerate parameter at
/// most `halvings` times? The sub-box loop of the shears and order charts.
template <class Settled>
bool settled_on_pieces(const Box& b, const std::vector<Constraint>& cs, int halvings, Settled settled) {
  std::vector<Box> todo{b};
  int budget = halvings;
  while (!todo.empty()) {
    const Box sb = todo.back();
    todo.pop_back();
    Reduced_path sub{sb, cs, {}};
    if (!simplify_path(sub)) continue;
    if (settled(sub)) continue;
    if (--budget < 0) return false;
    const std::size_t k = sb.dim();
    for (std::size_t code = 0; code < (std::size_t(1) << k); ++code) {
      Box cb = sb;
      bool dup = false;
      for (std::size_t i = 0; i < k; ++i) {
        if (sb.lo[i] == sb.hi[i]) {
          if ((code >> i) & 1) dup = true;
          continue;
        }
        const Q mid = (sb.lo[i] + sb.hi[i]) / 2;
        if (((code >> i) & 1) == 0) cb.hi[i] = mid;
        else cb.lo[i] = mid;
      }
      if (!dup) todo.push_back(cb);
    }
  }
  return true;
}

/// The shear along a path constraint K = a x_v + g, where x_v occurs only in
/// the term a x_v (a a constant) and K has a definite sign (K > 0, K >= 0,
/// ...): the new parameter k = K replaces x_v (x_v = (k - g) / a), so the
/// selector's boundary curve K = 0 becomes the box face k = 0. k ranges over
/// the Bernstein enclosure of K on the box, cut to K's sign; the bounds of
/// x_v and every other constraint are carried over as constraints. This
/// decides conditions that are positive on the region but vanish just
/// beyond a curved boundary of it (a curve through the box that halving
/// never separates from the boundary, e.g. two curves tangent at a corner).
/// `settled(sub)` is asked on every sub-box of the sheared box (halved at
/// most shear_budget() times); the result is true if every sub-box is
/// settled or outside the path.
template <class Settled>
bool settled_after_shear_within(const Reduced_path& rp, Settled& settled, int halvings) {
  const Box& box = rp.box;
  for (const Constraint& c : rp.cs) {
    if (c.key.is_constant()) continue;
    const bool nonneg = (c.mask & NEG) == 0, nonpos = (c.mask & POS) == 0;
    if (!nonneg && !nonpos) continue;
    for (int v = 0; v < int(box.dim()); ++v) {
      if (box.lo[std::size_t(v)] == box.hi[std::size_t(v)]) continue;
      Q a(0);
      if (!isolated_linear(c.key, v, a)) continue;
      const Poly g = c.key - a * Poly::var(v);
      const Poly L = Q(1 / a) * (Poly::var(v) - g);  // x_v in terms of k
      Box b = box;
      Q lo, hi;
      bernstein_range(c.key, box, lo, hi);
      if (nonneg && lo < 0) lo = 0;
      if (nonpos && hi > 0) hi = 0;
      if (lo > hi) return true;  // the path misses the box
      b.lo[std::size_t(v)] = lo, b.hi[std::size_t(v)] = hi;
      std::vector<Constraint> cs;
      for (const Constraint& d : rp.cs) cs.push_back({compose(d.key, v, L).sign_key(), d.mask});
      cs.push_back({(L - Poly(box.lo[std::size_t(v)])).sign_key(), POS | ZERO});
      cs.push_back({(Poly(box.hi[std::size_t(v)]) - L).sign_key(), POS | ZERO});
      if (settled_on_pieces(b, cs, halvings, [&](const Reduced_path& sub) { return settled(sub, v, L); })) return true;
    }
  }
  return false;
}

/// The shears of settled_after_shear_within, first every one without
/// halving, then with up to shear_budget() halvings each: the same verdict
/// (some shear settles within the budget) as the second pass alone, but a
/// shear that settles at once is found before an earlier one is halved in
/// vain (on a five-parameter box each halving makes 32 pieces).
template <class Settled>
bool settled_after_shear(const Reduced_path& rp, Settled settled) {
  return settled_after_shear_within(rp, settled, 0) || settled_after_shear_within(rp, settled, shear_budget());
}

/// The order chart of a path (doc/proofs.md, verdict 'O'): its order
/// constraints x_j >= x_i (or >), the ordered points of a two-edge leaf,
/// become coordinates all at once. Each parameter x_j with a lower
/// neighbour in the order is replaced by the gap k_j = x_j - x_i to the
/// neighbour i that is itself highest in the order (x1 < b1 < b2: b1 = x1
/// + k1, b2 = b1 + k2 = x1 + k1 + k2). Where the points run together onto
/// a corner of the box, a condition that is a product of gaps is positive
/// on the ordered part of the box but not on the box (Bernstein bounds do
/// not see the order): in the gaps its coefficients have a sign. One shear
/// (settled_after_shear) makes one gap a coordinate; this makes the whole
/// chain. apply() writes a polynomial of the path in the chart's coordinates.
struct Order_chart {
  Box box;                                    ///< x_j's slot holds the gap k_j's range
  std::vector<Constraint> cs;                 ///< the path's constraints, and x_j's bounds, in the chart
  std::vector<std::pair<int, Poly>> steps;    ///< x_j := x_i + k_j, applied in this order
  Poly apply(const Poly& p) const {
    Poly r = p;
    for (const auto& [v, L] : steps) r = compose(r, v, L);
    return r;
  }
};

/// The order chart of `rp`; false if the path has no order constraint or
/// its order cannot hold on the box (simplify_path discards such paths first).
inline bool order_chart(const Reduced_path& rp, Order_chart& chart) {
  const Box& box = rp.box;
  const int n = int(box.dim());
  // below[j]: the i with x_j >= x_i recorded (a constraint a (x_j - x_i), definite sign)
  std::vector<std::vector<int>> below(static_cast<std::size_t>(n));
  for (const Constraint& c : rp.cs) {
    if (c.key.terms().size() != 2) continue;
    const bool nonneg = (c.mask & NEG) == 0, nonpos = (c.mask & POS) == 0;
    if (!nonneg && !nonpos) continue;
    int up = -1, down = -1;
    Q a(0);
    for (const auto& t : c.key.terms()) {
      int v = -1, deg = 0;
      for (int i = 0; i < Poly::max_vars; ++i)
        if (t.e[std::size_t(i)]) v = i, deg += t.e[std::size_t(i)];
      if (deg != 1 || v >= n) up = down = -2;
      else if (up == -1 && down == -1) a = t.c, (t.c > 0 ? up : down) = v;
      else if (t.c == -a) (t.c > 0 ? up : down) = v;
    }
    if (up < 0 || down < 0 || up == down) continue;
    if (nonpos) std::swap(up, down);
    if (box.lo[std::size_t(up)] == box.hi[std::size_t(up)]) continue;
    below[std::size_t(up)].push_back(down);
  }
  // height in the order (a chain of constraints below it); a cycle (x_i =
  // x_j allowed both ways) is cut by the depth bound
  std::vector<int> height(static_cast<std::size_t>(n), 0);
  for (int round = 0; round < n; ++round)
    for (int j = 0; j < n; ++j)
      for (int i : below[std::size_t(j)]) height[std::size_t(j)] = std::max(height[std::size_t(j)], std::min(n, height[std::size_t(i)] + 1));
  std::vector<int> order;
  for (int j = 0; j < n; ++j)
    if (!below[std::size_t(j)].empty()) order.push_back(j);
  if (order.empty()) return false;
  // successors first: x_i in x_j's step is replaced by x_i's own step later
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return height[std::size_t(a)] > height[std::size_t(b)]; });
  chart.box = box;
  chart.steps.clear();
  for (int j : order) {
    int i = below[std::size_t(j)][0];
    for (int c : below[std::size_t(j)])
      if (height[std::size_t(c)] > height[std::size_t(i)]) i = c;
    if (height[std::size_t(i)] >= height[std::size_t(j)]) return false;  // a cycle: no chart
    Q lo = box.lo[std::size_t(j)] - box.hi[std::size_t(i)], hi = box.hi[std::size_t(j)] - box.lo[std::size_t(i)];
    if (lo < 0) lo = 0;
    if (lo > hi) return false;
    chart.box.lo[std::size_t(j)] = lo, chart.box.hi[std::size_t(j)] = hi;
    chart.steps.push_back({j, Poly::var(i) + Poly::var(j)});
  }
  chart.cs.clear();
  for (const Constraint& c : rp.cs) chart.cs.push_back({chart.apply(c.key).sign_key(), c.mask});
  for (int j : order) {
    const Poly x = chart.apply(Poly::var(j));
    chart.cs.push_back({(x - Poly(box.lo[std::size_t(j)])).sign_key(), POS | ZERO});
    chart.cs.push_back({(Poly(box.hi[std::size_t(j)]) - x).sign_key(), POS | ZERO});
  }
  return true;
}

/// Halvings allowed in the order chart (doc/proofs.md, verdict 'O').
inline int& order_chart_budget() {
  static int b = 16;
  return b;
}

/// p's sign polynomial with a denominator of certified sign dropped.
inline Poly sign_poly_on_path(const Sym& f, const Reduced_path& rp) {
  if (f.den().is_constant()) return rp.reduce(f.sign_poly());
  const Poly d = rp.reduce(f.den());
  const int md = possible_signs_factored(d, rp.box, rp.cs, 2, nullptr);
  if (md == POS) return rp.reduce(f.num());
  if (md == NEG) return -rp.reduce(f.num());
  return rp.reduce(f.sign_poly());
}

/// Is the path empty on its box (some constraint's sign impossible after a shear)?
inline bool path_empty_after_shear(const Reduced_path& rp) {
  return settled_after_shear(rp, [](const Reduced_path& sub, int, const Poly&) {
    for (const Constraint& c : sub.cs) {
      if (c.key.is_constant()) continue;
      if ((possible_signs_factored(c.key, sub.box, sub.cs, 1, nullptr) & c.mask) == 0) return true;
    }
    return false;
  });
}

/// Is the path empty on its box because some constraint's polynomial p is a
/// monomial multiple of another, definite one plus a rest of certified sign:
/// p = c x^mu K + r with K >= 0 (or > 0) a constraint, c > 0, x^mu >= 0 on
/// the box (its parameters' lower bounds >= 0) and r > 0 (or >= 0 with K and
/// x^mu strictly positive), so p > 0 against a recorded p <= 0 (and
/// symmetrically)? E.g. b x2 <= x1 b3 against b > x1 > 0, x2 > b3: b x2 - x1
/// b3 = x2 (b - x1) + x1 (x2 - b3). Only for small constraints (the search
/// asks it for failing paths only, so no certified verdict changes).
inline bool path_empty_by_multiples(const Reduced_path& rp) {
  const Box& box = rp.box;
  auto monomial_sign = [&](const Poly::Exponent& mu) {  // POS, POS | ZERO, or 0 (not definite)
    int m = POS;
    for (std::size_t i = 0; i < box.dim(); ++i)
      if (mu[i]) {
        if (box.lo[i] < 0) return 0;
        if (box.lo[i] == 0) m = POS | ZERO;
      }
    for (std::size_t i = box.dim(); i < std::size_t(Poly::max_vars); ++i)
      if (mu[i]) return 0;
    return m;
  };
  for (const Constraint& c : rp.cs) {
    if (c.key.is_constant() || c.key.terms().size() > 16) continue;
    for (const Constraint& d : rp.cs) {
      if (&d == &c || d.key.is_constant() || d.key.terms().size() > 8) continue;
      const bool nonneg = (d.mask & NEG) == 0, nonpos = (d.mask & POS) == 0;
      if (!nonneg && !nonpos) continue;
      const Poly K = nonneg ? d.key : -d.key;
      const bool strict = (d.mask & ZERO) == 0;
      for (const auto& t : K.terms())
        for (const auto& u : c.key.terms()) {
          Poly::Exponent mu{};
          bool divides = true;
          for (int i = 0; i < Poly::max_vars; ++i) {
            if (u.e[std::size_t(i)] < t.e[std::size_t(i)]) divides = false;
            else mu[std::size_t(i)] = std::uint8_t(u.e[std::size_t(i)] - t.e[std::size_t(i)]);
          }
          if (!divides) continue;
          const int ms = monomial_sign(mu);
          if (!ms) continue;
          Poly lambda(Q(u.c / t.c));
          for (int i = 0; i < Poly::max_vars; ++i)
            for (int k = 0; k < mu[std::size_t(i)]; ++k) lambda = lambda * Poly::var(i);
          const int mr = possible_signs(c.key - lambda * K, box, rp.cs);
          const bool pos_lambda = u.c / t.c > 0;
          const bool term_pos = strict && ms == POS;  // lambda K > 0 (for lambda's sign)
          int derived = ANY;
          if (pos_lambda && (mr & NEG) == 0) derived = (term_pos || mr == POS) ? POS : (POS | ZERO);
          if (!pos_lambda && (mr & POS) == 0) derived = (term_pos || mr == NEG) ? NEG : (NEG | ZERO);
          if ((derived & c.mask) == 0) return true;
        }
    }
  }
  return false;
}

/// Verdict code of the condition "sign of f in want" (see the file comment).
inline char certify(const Sym& f, int want, const Reduced_path& rp) {
  const Box& box = rp.box;
  const std::vector<Constraint>& cs = rp.cs;
  const Poly p = rp.reduce(f.sign_poly());
  if (p.is_zero()) return (want & ZERO) ? 'Z' : 'V';
  bool factor = false;
  const int m = possible_signs_factored(p, box, cs, 3, &factor);
  if ((m & ~want) == 0) return factor ? 'D' : 'B';
  if ((m & want) == 0) return 'V';
  // 'S': the denominator's sign dropped, then a shear along a constraint.
  const Poly p2 = sign_poly_on_path(f, rp);
  if (p2 != p) {
    const int m2 = possible_signs_factored(p2, box, cs, 3, nullptr);
    if ((m2 & ~want) == 0) return 'S';
  }
  if (settled_after_shear(rp, [&](const Reduced_path& sub, int v, const Poly& L) {
        return (possible_signs_factored(sub.reduce(compose(p2, v, L)), sub.box, sub.cs, 2, nullptr) & ~want) == 0;
      }))
    return 'S';
  // The ordered points as gaps ('O'): a product of gaps vanishing where the
  // points run together.
  {
    Order_chart chart;
    if (order_chart(rp, chart)) {
      const Poly q = chart.apply(p2);
      if (settled_on_pieces(chart.box, chart.cs, order_chart_budget(), [&](const Reduced_path& sub) {
            return (possible_signs_factored(sub.reduce(q), sub.box, sub.cs, 2, nullptr) & ~want) == 0;
          }))
        return 'O';
    }
  }
  // A zero at an excluded vertex of a 2-parameter box: blow it up ('C').
  // (only on small boxes: on big ones halving is cheaper than the charts)
  if (box.dim() == 2 && box.lo[0] != box.hi[0] && box.lo[1] != box.hi[1] && box.hi[0] - box.lo[0] <= q_ratio(1, 2) &&
      box.hi[1] - box.lo[1] <= q_ratio(1, 2)) {
    for (int k = 0; k < 4; ++k) {
      std::vector<Q> v{(k & 1) ? box.hi[0] : box.lo[0], (k & 2) ? box.hi[1] : box.lo[1], Q(0), Q(0)};
      if (p.eval(v) != 0) continue;
      const std::array<int, 2> s{{(k & 1) ? -1 : 1, (k & 2) ? -1 : 1}};
      // the vertex must be excluded by the path (some strict constraint is 0 or wrong there)
      bool excluded = false;
      for (const Constraint& c : cs)
        if (!(c.mask & mask_of(sgn(c.key.eval(v))))) excluded = true;
      if (!excluded) continue;
      // the two charts of one vertex cover the whole box: one vertex that works suffices
      if (certify_at_vertex(p, want, rp, v, s, box.hi[0] - box.lo[0], box.hi[1] - box.lo[1])) return 'C';
    }
  }
  return '?';
}

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
