// A number type for running the case constructions on whole boxes of
// parameters: Sym is a rational function (numerator / denominator, exact
// polynomials) of the case parameters, and every comparison the construction
// makes is answered for the current box (Path_context):
//  * if the sign is certified on the box (Bernstein bounds, bernstein.h) the
//    comparison returns it;
//  * otherwise the run FORKS: the comparison returns one outcome and records
//    it as a constraint of this path (a sign mask of the polynomial), and the
//    driver re-runs the construction with the other outcome later. So one box
//    is covered by a finite set of paths, each with its constraints and its
//    triangles (rational functions), and every branch the code can take on the
//    box is explored.
// A division records its divisor as an obligation (must be non-zero on the
// path), checked by the prover like every other condition. No floating
// point, no tolerance: every decision is a certified sign of an exact
// polynomial.
#ifndef NONOBTUSE_INTERNAL_PROOF_SYMBOLIC_H
#define NONOBTUSE_INTERNAL_PROOF_SYMBOLIC_H

#include <nonobtuse/internal/proof/bernstein.h>
#include <nonobtuse/internal/proof/polynomial.h>

#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

/// Sign masks: which of the signs -1, 0, +1 are still possible.
enum : int { NEG = 1, ZERO = 2, POS = 4, ANY = 7 };
inline int mask_of(int sign) { return sign < 0 ? NEG : (sign == 0 ? ZERO : POS); }

/// "The polynomial `key` has a sign in `mask` on this path."
struct Constraint {
  Poly key;
  int mask = ANY;
};

/// The path is empty on this box (a forced outcome contradicts the box).
struct Infeasible {};
/// The construction did something the prover cannot follow symbolically
/// (e.g. rounding a parameter-dependent value to a dyadic).
struct Unsupported : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Possible signs of a polynomial on `box` under `cs` (the constraints of the path).
int possible_signs(const Poly& p, const Box& box, const std::vector<Constraint>& cs, int depth = 1);

inline const Sign_bound& cached_sign_bound(const Poly& p, const Box& box);

/// Is the face box `f` disjoint from the path (some constraint impossible on it)?
inline bool face_excluded(const Box& f, const std::vector<Constraint>& cs) {
  for (const Constraint& c : cs) {
    const Sign_bound& s = cached_sign_bound(c.key, f);
    int m = ANY;
    if (s.pos) m = POS;
    else if (s.neg) m = NEG;
    else if (s.nonneg && s.nonpos) m = ZERO;
    else if (s.nonneg) m = ZERO | POS;
    else if (s.nonpos) m = ZERO | NEG;
    if (c.key.is_zero()) m = ZERO;
    if ((m & c.mask) == 0) return true;
  }
  return false;
}

/// sign_bound() memoised per box (the same polynomials recur on every path
/// of a box); cleared by the driver for each new box.
inline std::map<std::pair<Poly, std::vector<Q>>, Sign_bound>& sign_bound_cache() {
  static std::map<std::pair<Poly, std::vector<Q>>, Sign_bound> c;
  return c;
}

inline const Sign_bound& cached_sign_bound(const Poly& p, const Box& box) {
  std::vector<Q> key = box.lo;
  key.insert(key.end(), box.hi.begin(), box.hi.end());
  auto& c = sign_bound_cache();
  auto it = c.find({p, key});
  if (it != c.end()) return it->second;
  if (c.size() > 200000) c.clear();
  return c.emplace(std::make_pair(p, std::move(key)), sign_bound(p, box)).first->second;
}

inline int possible_signs(const Poly& p, const Box& box, const std::vector<Constraint>& cs, int depth) {
  if (p.is_zero()) return ZERO;
  int m = ANY;
  const Poly k = p.sign_key();
  const Poly nk = (-p).sign_key();
  auto flip = [](int mask) { return ((mask & NEG) ? POS : 0) | (mask & ZERO) | ((mask & POS) ? NEG : 0); };
  auto bound_mask = [&](const Poly& q) {
    if (depth > 0) return possible_signs(q, box, cs, depth - 1);
    const Sign_bound& sb = cached_sign_bound(q, box);
    return sb.pos ? POS : sb.neg ? NEG : (sb.nonneg && sb.nonpos) ? ZERO : sb.nonneg ? (POS | ZERO) : sb.nonpos ? (NEG | ZERO) : ANY;
  };
  for (const Constraint& c : cs) {
    if (c.key == k) {
      m &= c.mask;
    } else if (c.key == nk) {
      m &= flip(c.mask);
    } else if (!c.key.is_constant()) {
      // A constraint that is p times a factor of certified sign, or a factor of p.
      if (auto q = c.key.divided_by(k)) {
        const int mq = bound_mask(*q);
        if (mq == POS) m &= c.mask;
        if (mq == NEG) m &= flip(c.mask);
      } else if (auto q2 = k.divided_by(c.key)) {
        int prod = 0;
        const int mq = bound_mask(*q2);
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b)
            if ((c.mask & mask_of(a)) && (mq & mask_of(b))) prod |= mask_of(a * b);
        m &= prod;
      }
    }
  }
  const Sign_bound s = cached_sign_bound(p, box);
  int b = ANY;
  if (s.pos) b = POS;
  else if (s.neg) b = NEG;
  else if (s.nonneg && s.nonpos) b = ZERO;
  else if (s.nonneg || s.nonpos) {
    b = s.nonneg ? (ZERO | POS) : (ZERO | NEG);
    bool all_excluded = true;
    for (const Face& f : s.zero_faces)
      if (!face_excluded(face_box(box, f), cs)) all_excluded = false;
    if (all_excluded) b &= ~ZERO;
  }
  return m & b;
}

/// One run of a construction on one box, along one path.
struct Path_context {
  Box box;
  std::vector<int> script;  ///< outcomes forced for the undecided comparisons, in order
  std::size_t next = 0;
  std::vector<std::vector<int>> alternatives;  ///< scripts still to run
  std::vector<Constraint> constraints;
  std::vector<Poly> nonzero;  ///< divisors: must not vanish on the path
  long comparisons = 0;

  /// Decides pred(sign(p)) for a predicate given as the mask of signs where it holds.
  bool decide(const Poly& p, int true_mask) {
    ++comparisons;
    const int m = possible_signs(p, box, constraints);
    if (m == 0) throw Infeasible{};
    const bool can_true = (m & true_mask) != 0, can_false = (m & ~true_mask) != 0;
    if (!can_false) return true;
    if (!can_true) return false;
    bool outcome;
    if (next < script.size()) {
      outcome = script[next] != 0;
    } else {
      outcome = true;
      std::vector<int> alt = script;
      alt.push_back(0);
      alternatives.push_back(alt);
      script.push_back(1);
    }
    ++next;
    const int nm = m & (outcome ? true_mask : ~true_mask) & ANY;
    constraints.push_back({p.sign_key(), nm});
    if (nm == ZERO) restrict_box(p);
    return outcome;
  }

 private:
  /// An equality a x_i + b = 0 restricts the box to the hyperplane x_i = -b/a.
  void restrict_box(const Poly& p) {
    int var = -1;
    for (const auto& t : p.terms()) {
      int deg = 0, v = -1;
      for (int i = 0; i < Poly::max_vars; ++i)
        if (t.e[std::size_t(i)]) deg += t.e[std::size_t(i)], v = i;
      if (deg > 1) return;
      if (deg == 1) {
        if (var >= 0 && var != v) return;
        var = v;
      }
    }
    if (var < 0 || std::size_t(var) >= box.dim()) return;
    Q a(0), b(0);
    for (const auto& t : p.terms()) (t.e[std::size_t(var)] ? a : b) = t.c;
    const Q r = -b / a;
    if (r < box.lo[std::size_t(var)] || r > box.hi[std::size_t(var)]) throw Infeasible{};
    box.lo[std::size_t(var)] = box.hi[std::size_t(var)] = r;
    // The earlier constraints must stay possible on the smaller box.
    for (const Constraint& c : constraints)
      if ((possible_signs(c.key, box, {}) & c.mask) == 0) throw Infeasible{};
  }
};

inline Path_context*& current_path() {
  static Path_context* c = nullptr;
  return c;
}

/// A rational function of the case parameters.
class Sym {
 public:
  Sym() : d_(Q(1)) {}
  Sym(int v) : n_(Q(v)), d_(Q(1)) {}
  Sym(long v) : n_(Q(v)), d_(Q(1)) {}
  Sym(const Q& v) : n_(v), d_(Q(1)) {}
  Sym(const mpz_class& v) : n_(Q(v)), d_(Q(1)) {}
  Sym(Poly n, Poly d) : n_(std::move(n)), d_(std::move(d)) { simplify(); }
  static Sym param(int i) { return Sym(Poly::var(i), Poly(Q(1))); }

  const Poly& num() const { return n_; }
  const Poly& den() const { return d_; }
  bool is_constant() const { return n_.is_constant() && d_.is_constant(); }
  /// Exact value at a rational parameter point.
  Q eval(const std::vector<Q>& x) const { return n_.eval(x) / d_.eval(x); }

  /// Polynomial with the sign of this function (denominators are non-zero on a path).
  Poly sign_poly() const {
    if (d_.is_constant()) return sgn(d_.constant()) > 0 ? n_ : -n_;
    return n_ * d_;
  }

  friend Sym operator+(const Sym& a, const Sym& b) {
    if (a.d_ == b.d_) return Sym(a.n_ + b.n_, a.d_);
    return Sym(a.n_ * b.d_ + b.n_ * a.d_, a.d_ * b.d_);
  }
  friend Sym operator-(const Sym& a, const Sym& b) {
    if (a.d_ == b.d_) return Sym(a.n_ - b.n_, a.d_);
    return Sym(a.n_ * b.d_ - b.n_ * a.d_, a.d_ * b.d_);
  }
  Sym operator-() const { return Sym(-n_, d_); }
  friend Sym operator*(const Sym& a, const Sym& b) {
    if (a.n_.is_zero() || b.n_.is_zero()) return Sym(0);
    if (a.d_ == b.n_) return Sym(a.n_, b.d_);
    if (b.d_ == a.n_) return Sym(b.n_, a.d_);
    return Sym(a.n_ * b.n_, a.d_ * b.d_);
  }
  friend Sym operator/(const Sym& a, const Sym& b) {
    if (b.n_.is_zero()) throw std::domain_error("symbolic division by zero");
    if (!b.n_.is_constant() && current_path()) current_path()->nonzero.push_back(b.n_);
    if (a.n_ == b.n_) return Sym(b.d_, a.d_);
    return Sym(a.n_ * b.d_, a.d_ * b.n_);
  }
  Sym& operator+=(const Sym& b) { return *this = *this + b; }
  Sym& operator-=(const Sym& b) { return *this = *this - b; }
  Sym& operator*=(const Sym& b) { return *this = *this * b; }
  Sym& operator/=(const Sym& b) { return *this = *this / b; }

  // Comparisons: certified on the current box, or a fork of the path.
  friend bool operator<(const Sym& a, const Sym& b) { return decide(a - b, NEG); }
  friend bool operator<=(const Sym& a, const Sym& b) { return decide(a - b, NEG | ZERO); }
  friend bool operator>(const Sym& a, const Sym& b) { return decide(a - b, POS); }
  friend bool operator>=(const Sym& a, const Sym& b) { return decide(a - b, POS | ZERO); }
  friend bool operator==(const Sym& a, const Sym& b) { return decide(a - b, ZERO); }
  friend bool operator!=(const Sym& a, const Sym& b) { return !decide(a - b, ZERO); }

  // Integer parts exist only for constants (a construction that rounds a
  // parameter-dependent value is not followed symbolically: Unsupported).
  mpz_class get_num() const { return constant_value().get_num(); }
  mpz_class get_den() const { return constant_value().get_den(); }

  friend std::ostream& operator<<(std::ostream& os, const Sym& s) {
    if (s.d_.is_constant() && s.d_.constant() == 1) return os << "[" << s.n_.str() << "]";
    return os << "[(" << s.n_.str() << ")/(" << s.d_.str() << ")]";
  }

 private:
  Poly n_, d_;

  Q constant_value() const {
    if (!is_constant()) throw Unsupported("integer part of a parameter-dependent value");
    return n_.constant() / d_.constant();
  }
  static bool decide(const Sym& diff, int true_mask) {
    Poly p = diff.sign_poly();
    if (p.is_zero()) return (true_mask & ZERO) != 0;
    if (p.is_constant()) return (true_mask & mask_of(sgn(p.constant()))) != 0;
    Path_context* c = current_path();
    if (!c) throw std::logic_error("Sym comparison outside a prover path");
    if (!diff.d_.is_constant()) {
      // A denominator of certified sign on the box is dropped from the
      // constraint (smaller polynomials, and equalities stay linear).
      const int md = possible_signs(diff.d_, c->box, c->constraints);
      if (md == POS) p = diff.n_;
      if (md == NEG) p = -diff.n_;
    }
    return c->decide(p, true_mask);
  }
  void simplify() {
    if (n_.is_zero()) {
      d_ = Poly(Q(1));
      return;
    }
    if (d_.is_constant()) {
      const Q c = d_.constant();
      if (c != 1) n_ = Q(1 / c) * n_, d_ = Poly(Q(1));
      return;
    }
    if (auto q = n_.divided_by(d_)) {
      n_ = *q;
      d_ = Poly(Q(1));
      return;
    }
    // Cancel the divisors met on this path (the only factors a denominator
    // can have): keeps degrees down without a multivariate gcd.
    if (Path_context* c = current_path())
      for (const Poly& g : c->nonzero)
        for (int k = 0; k < 4 && !d_.is_constant(); ++k) {
          auto dn = d_.divided_by(g);
          if (!dn) break;
          auto nn = n_.divided_by(g);
          if (!nn) break;
          d_ = *dn, n_ = *nn;
        }
    if (d_.is_constant()) {
      const Q c = d_.constant();
      if (c != 1) n_ = Q(1 / c) * n_, d_ = Poly(Q(1));
    }
  }
};

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
