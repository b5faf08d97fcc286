// Exact sign bounds of a polynomial on a box, by its Bernstein coefficients.
//
// On the box prod [lo_i, hi_i], substitute x_i = lo_i + (hi_i - lo_i) t_i and
// write the polynomial in the tensor Bernstein basis of t in [0,1]^k. The
// basis functions are non-negative and sum to 1, so the polynomial lies
// between the smallest and the largest coefficient; on a face of the box (some
// t_i fixed at 0 or 1) only the coefficients with alpha_i = 0 (resp. d_i)
// survive and form the Bernstein coefficients of the restriction. Hence, with
// every coefficient >= 0, the polynomial is > 0 on the relative interior of a
// face iff some coefficient of that face is > 0: its zero set is the union of
// the faces whose coefficients are all 0 ("zero faces"). That is how the
// prover decides a neighbourhood of a point where a condition is exactly zero:
// subdivision by halving puts dyadic zeros at box corners, and the corner is
// then decided exactly (doc/proofs.md).
//
// Degenerate boxes (lo_i == hi_i) are allowed: the restriction to an equality
// x_i = r. Everything is exact (GMP rationals).
#ifndef NONOBTUSE_INTERNAL_PROOF_BERNSTEIN_H
#define NONOBTUSE_INTERNAL_PROOF_BERNSTEIN_H

#include <nonobtuse/internal/proof/polynomial.h>

#include <stdexcept>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

struct Box {
  std::vector<Q> lo, hi;  // one interval per parameter
  std::size_t dim() const { return lo.size(); }
  std::vector<Q> centre() const {
    std::vector<Q> c(dim());
    for (std::size_t i = 0; i < dim(); ++i) c[i] = (lo[i] + hi[i]) / 2;
    c.resize(Poly::max_vars, Q(0));
    return c;
  }
};

/// A face of a box: per parameter 0 = free, 1 = fixed at lo, 2 = fixed at hi.
using Face = std::vector<int>;

inline Box face_box(const Box& b, const Face& f) {
  Box r = b;
  for (std::size_t i = 0; i < b.dim(); ++i) {
    if (f[i] == 1) r.hi[i] = r.lo[i];
    if (f[i] == 2) r.lo[i] = r.hi[i];
  }
  return r;
}

inline const Q& binomial(int n, int k) {
  static std::vector<std::vector<Q>> t;
  while (int(t.size()) <= n) {
    const int m = int(t.size());
    std::vector<Q> row(std::size_t(m + 1), Q(1));
    for (int j = 1; j < m; ++j) row[std::size_t(j)] = t[std::size_t(m - 1)][std::size_t(j - 1)] + t[std::size_t(m - 1)][std::size_t(j)];
    t.push_back(row);
  }
  return t[std::size_t(n)][std::size_t(k)];
}

/// C(j, i) / C(d, i), the monomial-to-Bernstein factor, memoised.
inline const Q& bernstein_factor(int d, int j, int i) {
  static std::vector<std::vector<std::vector<Q>>> t;
  while (int(t.size()) <= d) {
    const int n = int(t.size());
    std::vector<std::vector<Q>> m(std::size_t(n + 1));
    for (int jj = 0; jj <= n; ++jj)
      for (int ii = 0; ii <= jj; ++ii) m[std::size_t(jj)].push_back(binomial(jj, ii) / binomial(n, ii));
    t.push_back(m);
  }
  return t[std::size_t(d)][std::size_t(j)][std::size_t(i)];
}

/// Tensor Bernstein coefficients (last parameter fastest).
struct Bernstein {
  std::vector<int> deg;
  std::vector<Q> b;
  std::size_t index(const std::vector<int>& a) const {
    std::size_t k = 0;
    for (std::size_t i = 0; i < deg.size(); ++i) k = k * std::size_t(deg[i] + 1) + std::size_t(a[i]);
    return k;
  }
};

inline Bernstein bernstein(const Poly& p, const Box& box) {
  const std::size_t k = box.dim();
  if (k > std::size_t(Poly::max_vars)) throw std::logic_error("bernstein: more box dimensions than Poly::max_vars");
  Bernstein r;
  r.deg.resize(k);
  for (std::size_t i = 0; i < k; ++i) r.deg[i] = p.degree(int(i));
  for (std::size_t i = k; i < std::size_t(Poly::max_vars); ++i)
    if (p.degree(int(i)) != 0) throw std::logic_error("bernstein: polynomial uses a parameter outside the box");
  std::size_t size = 1;
  for (int d : r.deg) size *= std::size_t(d + 1);
  r.b.assign(size, Q(0));
  std::vector<int> a(k);
  for (const auto& t : p.terms()) {
    for (std::size_t i = 0; i < k; ++i) a[i] = t.e[i];
    r.b[r.index(a)] += t.c;
  }
  // One parameter at a time: shift, scale, change of basis along each fibre.
  std::size_t stride = 1;
  for (std::size_t ii = k; ii-- > 0;) {
    const int d = r.deg[ii];
    const std::size_t n = std::size_t(d + 1);
    const Q l = box.lo[ii], w = box.hi[ii] - box.lo[ii];
    std::vector<Q> c(n);
    for (std::size_t base = 0; base < size; ++base) {
      if ((base / stride) % n != 0) continue;  // not the first element of a fibre
      for (std::size_t j = 0; j < n; ++j) c[j] = r.b[base + j * stride];
      if (l != 0)
        for (int s = 0; s < d; ++s)
          for (int j = d - 1; j >= s; --j) c[std::size_t(j)] += l * c[std::size_t(j + 1)];
      Q pw(1);
      for (std::size_t j = 0; j < n; ++j) {
        c[j] *= pw;
        pw *= w;
      }
      for (int j = d; j >= 0; --j) {
        Q s(0);
        for (int i = 0; i <= j; ++i)
          if (c[std::size_t(i)] != 0) s += bernstein_factor(d, j, i) * c[std::size_t(i)];
        r.b[base + std::size_t(j) * stride] = s;
      }
    }
    stride *= n;
  }
  return r;
}

/// Sign summary of a polynomial on a box.
struct Sign_bound {
  bool pos = false, neg = false;        ///< all coefficients > 0 / < 0
  bool nonneg = false, nonpos = false;  ///< all >= 0 / <= 0
  std::vector<Face> zero_faces;         ///< maximal faces with all coefficients 0 (when nonneg or nonpos)
};

inline Sign_bound sign_bound(const Poly& p, const Box& box) {
  Sign_bound s;
  if (p.is_zero()) {
    s.nonneg = s.nonpos = true;
    s.zero_faces.push_back(Face(box.dim(), 0));
    return s;
  }
  const Bernstein B = bernstein(p, box);
  bool all_pos = true, all_neg = true, all_nn = true, all_np = true;
  for (const Q& c : B.b) {
    const int sg = sgn(c);
    all_pos &= sg > 0;
    all_neg &= sg < 0;
    all_nn &= sg >= 0;
    all_np &= sg <= 0;
  }
  s.pos = all_pos, s.neg = all_neg, s.nonneg = all_nn, s.nonpos = all_np;
  if ((all_nn || all_np) && !all_pos && !all_neg) {
    // Enumerate the faces (3^k), keep those whose coefficients are all zero.
    const std::size_t k = box.dim();
    std::size_t nf = 1;
    for (std::size_t i = 0; i < k; ++i) nf *= 3;
    std::vector<Face> zeros;
    for (std::size_t code = 0; code < nf; ++code) {
      Face f(k);
      std::size_t c = code;
      for (std::size_t i = 0; i < k; ++i) f[i] = int(c % 3), c /= 3;
      bool all_zero = true;
      std::vector<int> a(k, 0);
      // iterate over the coefficients of the face
      std::vector<int> lo(k), hi(k);
      for (std::size_t i = 0; i < k; ++i) {
        lo[i] = f[i] == 2 ? B.deg[i] : 0;
        hi[i] = f[i] == 1 ? 0 : B.deg[i];
      }
      a = lo;
      for (;;) {
        if (B.b[B.index(a)] != 0) {
          all_zero = false;
          break;
        }
        std::size_t i = k;
        while (i-- > 0) {
          if (a[i] < hi[i]) {
            ++a[i];
            break;
          }
          a[i] = lo[i];
        }
        if (i == std::size_t(-1)) break;
      }
      if (all_zero) zeros.push_back(f);
    }
    // Keep maximal ones: f is contained in g if g frees or equals every fixed coordinate of f.
    for (const Face& f : zeros) {
      bool maximal = true;
      for (const Face& g : zeros) {
        if (g == f) continue;
        bool contains = true;
        for (std::size_t i = 0; i < k; ++i)
          if (g[i] != 0 && g[i] != f[i]) contains = false;
        if (contains) maximal = false;
      }
      if (maximal) s.zero_faces.push_back(f);
    }
  }
  return s;
}

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
