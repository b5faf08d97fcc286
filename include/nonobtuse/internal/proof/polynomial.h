// Sparse multivariate polynomials with exact rational (GMP) coefficients, in
// at most Poly::max_vars case parameters (x0 = the first chord coordinate,
// x1 = the second, ...). The prover (doc/proofs.md) runs the case
// constructions on rational functions of these parameters; every sign it
// certifies is a sign of one of these polynomials on a box.
//
// Only what the prover needs: ring operations, exact evaluation at a rational
// point, and exact division by a single polynomial (the lex division
// algorithm: for one divisor it ends with remainder 0 exactly when the divisor
// divides, since {g} is a Groebner basis of (g)).
#ifndef NONOBTUSE_INTERNAL_PROOF_POLYNOMIAL_H
#define NONOBTUSE_INTERNAL_PROOF_POLYNOMIAL_H

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

using Q = mpq_class;

/// n / d canonicalised (mpq_class(n, d) is not).
inline Q q_ratio(long n, long d) {
  Q r(n);
  r /= Q(d);
  return r;
}

class Poly {
 public:
  /// Five for the two-edge families with three side points (x1, three
  /// points, x2 or y2), six for four. An exponent is one byte per variable,
  /// so the array fits the padding before the coefficient either way.
  static constexpr int max_vars = 6;
  using Exponent = std::array<std::uint8_t, max_vars>;
  struct Term {
    Exponent e;
    Q c;
  };

  Poly() = default;
  explicit Poly(const Q& c) {
    if (c != 0) terms_.push_back({Exponent{}, c});
  }
  /// The polynomial x_i.
  static Poly var(int i) {
    // Beyond max_vars the exponent would be written outside its array (and
    // read back as nothing: x_i would be the constant 1).
    if (i < 0 || i >= max_vars) throw std::out_of_range("Poly::var: parameter index beyond Poly::max_vars");
    Poly p;
    Exponent e{};
    e[std::size_t(i)] = 1;
    p.terms_.push_back({e, Q(1)});
    return p;
  }

  const std::vector<Term>& terms() const { return terms_; }
  bool is_zero() const { return terms_.empty(); }
  bool is_constant() const { return terms_.empty() || (terms_.size() == 1 && terms_[0].e == Exponent{}); }
  Q constant() const { return terms_.empty() ? Q(0) : (terms_[0].e == Exponent{} ? terms_[0].c : Q(0)); }
  /// Highest power of x_i.
  int degree(int i) const {
    int d = 0;
    for (const Term& t : terms_) d = std::max(d, int(t.e[std::size_t(i)]));
    return d;
  }
  /// The lex-largest term (terms are kept sorted decreasing).
  const Term& leading() const { return terms_.front(); }

  friend Poly operator+(const Poly& a, const Poly& b) { return combine(a, b, 1); }
  friend Poly operator-(const Poly& a, const Poly& b) { return combine(a, b, -1); }
  Poly operator-() const {
    Poly r = *this;
    for (Term& t : r.terms_) t.c = -t.c;
    return r;
  }
  friend Poly operator*(const Poly& a, const Poly& b) {
    Poly r;
    if (a.is_zero() || b.is_zero()) return r;
    r.terms_.reserve(a.terms_.size() * b.terms_.size());
    for (const Term& s : a.terms_)
      for (const Term& t : b.terms_) {
        Exponent e;
        for (int i = 0; i < max_vars; ++i) e[std::size_t(i)] = std::uint8_t(s.e[std::size_t(i)] + t.e[std::size_t(i)]);
        r.terms_.push_back({e, s.c * t.c});
      }
    r.normalise();
    return r;
  }
  friend Poly operator*(const Q& c, const Poly& a) {
    Poly r;
    if (c == 0) return r;
    r = a;
    for (Term& t : r.terms_) t.c *= c;
    return r;
  }
  friend bool operator==(const Poly& a, const Poly& b) {
    if (a.terms_.size() != b.terms_.size()) return false;
    for (std::size_t i = 0; i < a.terms_.size(); ++i)
      if (a.terms_[i].e != b.terms_[i].e || a.terms_[i].c != b.terms_[i].c) return false;
    return true;
  }
  friend bool operator!=(const Poly& a, const Poly& b) { return !(a == b); }
  /// A total order, for keys.
  friend bool operator<(const Poly& a, const Poly& b) {
    if (a.terms_.size() != b.terms_.size()) return a.terms_.size() < b.terms_.size();
    for (std::size_t i = 0; i < a.terms_.size(); ++i) {
      if (a.terms_[i].e != b.terms_[i].e) return a.terms_[i].e < b.terms_[i].e;
      if (a.terms_[i].c != b.terms_[i].c) return a.terms_[i].c < b.terms_[i].c;
    }
    return false;
  }

  /// Exact value at a rational point.
  Q eval(const std::vector<Q>& x) const {
    Q s(0);
    for (const Term& t : terms_) {
      Q m = t.c;
      for (int i = 0; i < max_vars; ++i)
        for (int k = 0; k < t.e[std::size_t(i)]; ++k) m *= x[std::size_t(i)];
      s += m;
    }
    return s;
  }

  /// The same polynomial divided by |leading coefficient|: same sign
  /// everywhere, a canonical key for "the sign of this polynomial".
  Poly sign_key() const {
    if (is_zero()) return *this;
    Q l = abs(leading().c);
    Poly r = *this;
    for (Term& t : r.terms_) t.c /= l;
    return r;
  }

  /// q with *this == g * q, if g divides *this exactly.
  std::optional<Poly> divided_by(const Poly& g) const {
    if (g.is_zero()) return std::nullopt;
    if (is_zero()) return Poly();
    // Necessary conditions, cheap: g's degree in each parameter at most
    // ours, and (the lex-smallest term of a product being the product of
    // the smallest terms) our smallest term a multiple of g's.
    const Term& sg = g.terms_.back();
    const Term& sp = terms_.back();
    for (int i = 0; i < max_vars; ++i)
      if (g.degree(i) > degree(i) || sp.e[std::size_t(i)] < sg.e[std::size_t(i)]) return std::nullopt;
    // The lex division, the remainder kept in a map so that a step costs
    // g's size (not the remainder's): the same quotient as term-by-term
    // subtraction of whole polynomials, in the same (decreasing) order.
    std::map<Exponent, Q, std::greater<Exponent>> rem;
    for (const Term& t : terms_) rem.emplace(t.e, t.c);
    Poly quo;
    const Term& lg = g.leading();
    while (!rem.empty()) {
      const auto lr = rem.begin();
      Exponent e;
      for (int i = 0; i < max_vars; ++i) {
        if (lr->first[std::size_t(i)] < lg.e[std::size_t(i)]) return std::nullopt;
        e[std::size_t(i)] = std::uint8_t(lr->first[std::size_t(i)] - lg.e[std::size_t(i)]);
      }
      const Q c = lr->second / lg.c;
      for (const Term& t : g.terms_) {
        Exponent f;
        for (int i = 0; i < max_vars; ++i) f[std::size_t(i)] = std::uint8_t(t.e[std::size_t(i)] + e[std::size_t(i)]);
        auto it = rem.emplace(f, Q(0)).first;
        it->second -= c * t.c;
        if (it->second == 0) rem.erase(it);
      }
      quo.terms_.push_back({e, c});
    }
    return quo;
  }

  std::string str() const {
    if (terms_.empty()) return "0";
    std::string s;
    for (const Term& t : terms_) {
      if (!s.empty()) s += " + ";
      s += t.c.get_str();
      for (int i = 0; i < max_vars; ++i)
        for (int k = 0; k < t.e[std::size_t(i)]; ++k) s += "*x" + std::to_string(i);
    }
    return s;
  }

 private:
  std::vector<Term> terms_;  // sorted by exponent, decreasing lex; no zero coefficient

  void normalise() {
    std::sort(terms_.begin(), terms_.end(), [](const Term& a, const Term& b) { return a.e > b.e; });
    std::vector<Term> out;
    out.reserve(terms_.size());
    for (Term& t : terms_) {
      if (!out.empty() && out.back().e == t.e) out.back().c += t.c;
      else out.push_back(std::move(t));
    }
    out.erase(std::remove_if(out.begin(), out.end(), [](const Term& t) { return t.c == 0; }), out.end());
    terms_ = std::move(out);
  }
  static Poly combine(const Poly& a, const Poly& b, int s) {
    Poly r;
    r.terms_.reserve(a.terms_.size() + b.terms_.size());
    std::size_t i = 0, j = 0;
    while (i < a.terms_.size() || j < b.terms_.size()) {
      if (j == b.terms_.size() || (i < a.terms_.size() && a.terms_[i].e > b.terms_[j].e)) {
        r.terms_.push_back(a.terms_[i++]);
      } else if (i == a.terms_.size() || b.terms_[j].e > a.terms_[i].e) {
        r.terms_.push_back({b.terms_[j].e, s > 0 ? b.terms_[j].c : Q(-b.terms_[j].c)});
        ++j;
      } else {
        Q c = s > 0 ? Q(a.terms_[i].c + b.terms_[j].c) : Q(a.terms_[i].c - b.terms_[j].c);
        if (c != 0) r.terms_.push_back({a.terms_[i].e, c});
        ++i, ++j;
      }
    }
    return r;
  }
};

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
