// Branch and bound over a case family's parameter box (doc/proofs.md).
//
// A family (families.h) is a root box of parameters and a run function that
// builds the leaf from symbolic parameters, applies the dispatcher's contract
// (comparisons, so it forks like the rest) and calls the case code compiled
// on Sym. On each box the driver
//  1. enumerates every path (every outcome of every comparison the code
//     cannot decide on the box), each with its constraints, triangles and
//     region boundary;
//  2. checks each path's tiling combinatorially: the triangles' directed edges
//     cancel in pairs of identical (as rational functions) points, and what
//     is left is exactly the region boundary, fixed quad-side pieces as single
//     edges, the free chord as a chain of points identically on its line.
//     With every triangle counter-clockwise of positive area this is the
//     winding-number argument of internal/geometry/check_tiling.h, for every
//     parameter of the path at once;
//  3. certifies every sign condition of every path (certify.h): orientation
//     > 0 and three dot products >= 0 per triangle, divisors != 0;
//  4. if something is undecided, looks for an exact counterexample at a few
//     rational points of the box (feasible for the path's constraints,
//     condition violated), else halves the box in every parameter.
// A box whose paths all certify is a certificate leaf; the leaves must
// partition the root box (checked by --check).
#ifndef NONOBTUSE_INTERNAL_PROOF_PROVER_H
#define NONOBTUSE_INTERNAL_PROOF_PROVER_H

#include <nonobtuse/internal/proof/certify.h>
#include <nonobtuse/internal/proof/sym_rational.h>
#include "sym/geometry/check_tiling.h"
#include "sym/geometry/exact_triangle.h"

#include <chrono>
#include <ctime>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

using Sym_point = sym::Rational_point;
using Sym_triangle = sym::Exact_triangle;

/// What one run of a family's code returned on one path.
struct Run_output {
  bool outside = false;  ///< the leaf is outside the dispatcher's contract on this path
  std::string name;      ///< the case name (Case_result::name)
  std::vector<Sym_triangle> triangles;
  std::vector<sym::Boundary_segment> boundary;  ///< region_boundary() of the leaf
  /// Non-empty: this path is proved by the named chart family (families.h,
  /// a change of parameters whose image covers every point of the path),
  /// verdict 'W'; its conditions are not certified here.
  std::string delegated;
};

/// A case family (or a text variant) over a box of parameters.
struct Family {
  std::string name;          ///< e.g. "adjacent big m1=0 m2=1 m3=0 m4=0"
  std::vector<std::string> params;  ///< parameter names, e.g. {"xb", "yl"}
  Box root;
  std::function<Run_output()> run;  ///< reads Sym::param(i); comparisons fork
  /// The families this one's 'W' paths are delegated to (Run_output::delegated):
  /// its proof holds only together with theirs (prove-cases checks both).
  std::vector<std::string> delegates_to;
  /// Paths per box before the search halves it, if this family needs more
  /// than Search_limits::max_paths (0: that default). A box around a corner
  /// where the code compares gaps with gaps has as many paths at every
  /// scale (the two-edge fills, doc/proofs.md): halving cannot help there.
  std::size_t max_paths = 0;
};

struct Condition {
  std::string what;
  Sym f;
  int want;
};

struct Path {
  Run_output out;
  Box box;
  std::vector<Constraint> constraints;
  std::vector<Condition> conditions;
  std::string unsupported;  ///< non-empty: the code left the symbolic world (message)
  std::string error;        ///< non-empty: the code threw inside the contract
};

/// Identical points on the path: the difference vanishes once the path's
/// equalities are substituted (Reduced_path::reduce), e.g. p = a on the
/// Corollary 1 curve although their formulas differ.
inline bool same_point(const Sym_point& a, const Sym_point& b, const Reduced_path* rp = nullptr) {
  auto zero = [&](const Sym& d) { return d.num().is_zero() || (rp && rp->reduce(d.num()).is_zero()); };
  return zero(a.x - b.x) && zero(a.y - b.y);
}

inline std::string show(const Sym_point& p) { return sym::to_string(p); }

/// Combinatorial tiling (see the file comment); "" if it holds.
inline std::string tiling_failure(const std::vector<Sym_triangle>& tris, const std::vector<sym::Boundary_segment>& boundary,
                                  const Reduced_path* rp = nullptr) {
  auto same_point = [rp](const Sym_point& a, const Sym_point& b) { return proof::same_point(a, b, rp); };
  std::vector<std::pair<Sym_point, Sym_point>> edges;
  for (const auto& t : tris)
    for (int i = 0; i < 3; ++i) {
      const Sym_point& u = t.v[std::size_t(i)];
      const Sym_point& v = t.v[std::size_t((i + 1) % 3)];
      bool cancelled = false;
      for (std::size_t k = 0; k < edges.size(); ++k)
        if (same_point(edges[k].first, v) && same_point(edges[k].second, u)) {
          edges.erase(edges.begin() + long(k));
          cancelled = true;
          break;
        }
      if (!cancelled) edges.push_back({u, v});
    }
  for (const auto& s : boundary) {
    Sym_point at = s.a;
    int steps = 0;
    while (!same_point(at, s.b)) {
      std::size_t found = edges.size();
      for (std::size_t k = 0; k < edges.size(); ++k) {
        if (!same_point(edges[k].first, at)) continue;
        const Sym_point& w = edges[k].second;
        if (!s.may_subdivide && !same_point(w, s.b)) continue;
        const Sym c = (s.b.x - s.a.x) * (w.y - s.a.y) - (s.b.y - s.a.y) * (w.x - s.a.x);
        if (!c.num().is_zero() && !(rp && rp->reduce(c.num()).is_zero())) continue;
        found = k;
        break;
      }
      if (found == edges.size() || ++steps > 64)
        return "boundary segment " + show(s.a) + " -> " + show(s.b) + " is not covered from " + show(at);
      at = edges[found].second;
      edges.erase(edges.begin() + long(found));
    }
  }
  if (!edges.empty())
    return "edge " + show(edges[0].first) + " -> " + show(edges[0].second) + " is left over (gap or overlap)";
  return "";
}

inline std::vector<Condition> conditions_of(const Path_context& ctx, const Run_output& out) {
  std::vector<Condition> c;
  for (std::size_t k = 0; k < out.triangles.size(); ++k) {
    const auto& v = out.triangles[k].v;
    const std::string tn = "triangle " + std::to_string(k);
    c.push_back({tn + " orientation", sym::internal::cross(v[0], v[1], v[2]), POS});
    for (int i = 0; i < 3; ++i)
      c.push_back({tn + " angle at vertex " + std::to_string(i),
                   sym::internal::dot(v[std::size_t(i)], v[std::size_t((i + 1) % 3)], v[std::size_t((i + 2) % 3)]),
                   POS | ZERO});
  }
  for (const Poly& d : ctx.nonzero) c.push_back({"divisor " + d.str(), Sym(d, Poly(Q(1))), POS | NEG});
  return c;
}

/// Every path of `fam` on `box`.
inline std::vector<Path> explore(const Family& fam, const Box& box, std::size_t max_paths) {
  std::vector<Path> paths;
  std::vector<std::vector<int>> todo{{}};
  std::size_t runs = 0;
  while (!todo.empty()) {
    if (paths.size() > max_paths || ++runs > 8 * max_paths) {
      paths.resize(max_paths + 1);  // too many: the caller halves the box
      break;
    }
    Path_context ctx;
    ctx.box = box;
    ctx.script = todo.back();
    todo.pop_back();
    current_path() = &ctx;
    Path p;
    bool feasible = true;
    try {
      p.out = fam.run();
    } catch (const Infeasible&) {
      feasible = false;
    } catch (const Unsupported& e) {
      p.unsupported = e.what();
      p.out.name = "(not followed symbolically)";
    } catch (const std::invalid_argument&) {
      p.out.outside = true;  // the code's own contract check (opposite.h)
    } catch (const std::exception& e) {
      p.error = e.what();
      if (std::getenv("PROVE_CASES_DEBUG")) {
        std::cerr << "error path on box";
        for (std::size_t i = 0; i < box.dim(); ++i) std::cerr << " [" << box.lo[i] << "," << box.hi[i] << "]";
        std::cerr << ": " << e.what() << "\n";
        for (const Constraint& c : ctx.constraints) std::cerr << "  " << c.key.str() << " mask " << c.mask << "\n";
      }
    }
    // The conditions are built with the path still current, so that Sym
    // cancels the path's divisors out of them (smaller polynomials).
    if (feasible && !p.out.outside && p.unsupported.empty() && p.error.empty() && p.out.delegated.empty())
      p.conditions = conditions_of(ctx, p.out);
    current_path() = nullptr;
    for (auto& a : ctx.alternatives) todo.push_back(std::move(a));
    if (!feasible || p.out.outside) continue;
    p.box = ctx.box;
    p.constraints = ctx.constraints;
    paths.push_back(std::move(p));
  }
  return paths;
}

/// Does x satisfy the path's constraints exactly?
inline bool feasible_at(const Path& p, const std::vector<Q>& x) {
  for (const Constraint& c : p.constraints)
    if (!(c.mask & mask_of(sgn(c.key.eval(x))))) return false;
  return true;
}

/// Rational points of the path's box to try as counterexamples: a 5^k grid,
/// and on an equality constraint linear in one parameter, its solution for
/// that parameter at each grid point.
inline std::vector<std::vector<Q>> sample_points(const Path& p) {
  const Box& b = p.box;
  std::vector<std::vector<Q>> pts{std::vector<Q>(Poly::max_vars, Q(0))};
  for (std::size_t i = 0; i < b.dim(); ++i) {
    std::vector<std::vector<Q>> next;
    for (const auto& x : pts)
      for (int k = 0; k <= 4; ++k) {
        auto y = x;
        y[i] = b.lo[i] + (b.hi[i] - b.lo[i]) * q_ratio(k, 4);
        next.push_back(y);
        if (b.lo[i] == b.hi[i]) break;
      }
    pts = next;
  }
  std::vector<std::vector<Q>> extra;
  for (const Constraint& c : p.constraints) {
    if (c.mask != ZERO) continue;
    for (std::size_t v = 0; v < b.dim(); ++v) {
      if (c.key.degree(int(v)) != 1) continue;
      for (const auto& x : pts) {
        // key = a(x) x_v + r(x): evaluate with x_v = 0 and x_v = 1.
        auto x0 = x, x1 = x;
        x0[v] = 0, x1[v] = 1;
        const Q r = c.key.eval(x0), a = c.key.eval(x1) - r;
        if (a == 0) continue;
        auto y = x;
        y[v] = -r / a;
        if (y[v] >= b.lo[v] && y[v] <= b.hi[v]) extra.push_back(y);
      }
    }
  }
  pts.insert(pts.end(), extra.begin(), extra.end());
  return pts;
}

/// An exact counterexample of the path on its box: a feasible point where the
/// tiling fails (if it fails combinatorially) or a condition is violated.
inline bool find_counterexample(const Path& p, bool tiling_fails, std::vector<Q>& x, std::string& why) {
  for (const auto& pt : sample_points(p)) {
    if (!feasible_at(p, pt)) continue;
    bool dens_ok = true;
    for (const Condition& c : p.conditions)
      if (c.f.den().eval(pt) == 0) dens_ok = false;
    if (!dens_ok) continue;
    if (tiling_fails) {
      x = pt, why = "tiling";
      return true;
    }
    for (const Condition& c : p.conditions)
      if (!(c.want & mask_of(sgn(c.f.eval(pt))))) {
        x = pt, why = c.what;
        return true;
      }
  }
  return false;
}

struct Case_record {
  long boxes = 0;
  long undecided = 0;
  bool refuted = false;
  std::vector<Q> counterexample;
  std::string config, why, unsupported, error;
};

struct Search_limits {
  int max_level = 14;
  long max_boxes = 200000;
  std::size_t max_paths = 48;
  bool family_max_paths = true;  ///< a family's own Family::max_paths replaces max_paths (false: prove-cases --max-paths)
  double seconds = 1e9;  ///< wall-clock budget per family; then the rest stays undecided
};

/// Verdict codes of one box: per path "name:codes" (codes as in certify.h, 'T'
/// for the combinatorial tiling), sorted; "" if some path is not certified.
inline std::string box_verdict(const std::vector<Path>& paths, const std::set<std::string>& skip, bool& all_ok,
                               std::vector<std::pair<std::size_t, std::string>>& failing, bool stop_early = false) {
  std::vector<std::string> parts;
  all_ok = true;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const Path& p = paths[k];
    if (skip.count(p.out.name)) {
      parts.push_back(p.out.name + ":refuted");
      continue;
    }
    if (!p.out.delegated.empty()) {
      // proved by the chart family p.out.delegated (its own certificate)
      parts.push_back(p.out.name + ":W");
      continue;
    }
    if (!p.unsupported.empty()) {
      // not followed symbolically: reported open, not a reason to subdivide
      parts.push_back(p.out.name + ":U");
      continue;
    }
    if (!p.error.empty()) {
      all_ok = false;
      failing.push_back({k, "throws"});
      continue;
    }
    Reduced_path rp{p.box, p.constraints, {}};
    const bool nonempty = simplify_path(rp);
    if (!nonempty) {
      // the path's constraints have no common point in the box
      parts.push_back(p.out.name + ":X");
      continue;
    }
    std::string codes;
    const std::string tf = tiling_failure(p.out.triangles, p.out.boundary, &rp);
    codes += tf.empty() ? 'T' : 't';
    bool ok = tf.empty();
    for (const Condition& c : p.conditions) {
      const char v = nonempty ? certify(c.f, c.want, rp) : 'B';  // empty path: nothing to prove
      codes += v;
      if (v == '?' || v == 'V') ok = false;
      if (!ok && stop_early) break;
    }
    if (!ok && (path_empty_by_multiples(rp) || path_empty_after_shear(rp))) {
      // the path's constraints have no common point in the box (shown after a shear)
      parts.push_back(p.out.name + ":X");
      continue;
    }
    if (!ok) {
      all_ok = false;
      failing.push_back({k, tf});
      if (stop_early) break;  // the box will be halved anyway
    }
    parts.push_back(p.out.name + ":" + codes);
  }
  std::sort(parts.begin(), parts.end());
  std::string s;
  for (const auto& x : parts) s += (s.empty() ? "" : " ") + x;
  return s;
}

/// A box of the dyadic subdivision of the root: level and integer position per parameter.
struct Box_id {
  int level = 0;
  std::vector<long> idx;
};

inline Box box_of(const Box& root, const Box_id& id) {
  Box b = root;
  const Q n = Q(mpz_class(1) << id.level);
  for (std::size_t i = 0; i < root.dim(); ++i) {
    const Q w = (root.hi[i] - root.lo[i]) / n;
    b.lo[i] = root.lo[i] + w * Q(id.idx[i]);
    b.hi[i] = b.lo[i] + w;
  }
  return b;
}

inline std::string point_string(const Family& fam, const std::vector<Q>& x) {
  std::string s;
  for (std::size_t i = 0; i < fam.params.size(); ++i) s += (i ? ", " : "") + fam.params[i] + " = " + x[i].get_str();
  return s;
}

struct Family_result {
  std::map<std::string, Case_record> cases;
  std::vector<std::string> certificate;  ///< one line per leaf box: "level i j ... | verdict"
  long boxes = 0;
  bool complete = true;  ///< no undecided box
};

inline void record_box(Family_result& res, const std::vector<Path>& paths, const std::set<std::string>& seen_names) {
  (void)paths;
  for (const auto& n : seen_names) ++res.cases[n].boxes;
}

/// One line per box on stderr (PROVE_CASES_TRACE set): level and position,
/// the paths, the CPU seconds of the symbolic run and of the verdicts, and
/// for a box that is halved the first condition left undecided (case and
/// condition) or "paths" (too many paths). Where the search spends its time.
inline void trace_box(const Box_id& id, const std::vector<Path>& paths, const Search_limits& lim, std::clock_t c0,
                      std::clock_t c1, bool subdivide, const std::set<std::string>& refuted) {
  auto total_degree = [](const Poly& q) {
    int d = 0;
    for (const auto& t : q.terms()) {
      int s = 0;
      for (int i = 0; i < Poly::max_vars; ++i) s += t.e[std::size_t(i)];
      d = std::max(d, s);
    }
    return d;
  };
  std::ostringstream os;
  os << "trace level " << id.level << " box";
  for (long i : id.idx) os << ' ' << i;
  os << " paths " << paths.size() << " run " << double(c1 - c0) / CLOCKS_PER_SEC << " s verdict "
     << double(std::clock() - c1) / CLOCKS_PER_SEC << " s";
  if (!subdivide) {
    os << " certified";
  } else if (paths.size() > lim.max_paths) {
    os << " halved: paths";
  } else {
    os << " halved:";
    for (const Path& p : paths) {
      if (refuted.count(p.out.name) || !p.out.delegated.empty()) continue;
      if (!p.unsupported.empty() || !p.error.empty()) {
        os << " [" << p.out.name << " throws]";
        break;
      }
      Reduced_path rp{p.box, p.constraints, {}};
      if (!simplify_path(rp)) continue;
      const std::string tf = tiling_failure(p.out.triangles, p.out.boundary, &rp);
      if (!tf.empty()) {
        os << " [" << p.out.name << " tiling]";
        break;
      }
      bool found = false;
      for (const Condition& c : p.conditions) {
        const char v = certify(c.f, c.want, rp);
        if (v == '?' || v == 'V') {
          os << " [" << p.out.name << " " << v << " " << c.what << " degree " << total_degree(c.f.num()) << "/"
             << total_degree(c.f.den()) << " constraints " << p.constraints.size() << "]";
          found = true;
          break;
        }
      }
      if (found) break;
    }
  }
  std::cerr << os.str() << std::endl;
}

/// The search. Cases named in `res.cases` as refuted are not re-examined.
inline Family_result prove_family(const Family& fam, const Search_limits& given) {
  Search_limits lim = given;
  if (lim.family_max_paths && fam.max_paths) lim.max_paths = fam.max_paths;
  Family_result res;
  std::vector<Box_id> stack{Box_id{0, std::vector<long>(fam.root.dim(), 0)}};
  std::set<std::string> refuted;
  const auto start = std::chrono::steady_clock::now();
  while (!stack.empty()) {
    const Box_id id = stack.back();
    stack.pop_back();
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > lim.seconds) {
      std::ostringstream line;
      line << id.level;
      for (long i : id.idx) line << ' ' << i;
      res.certificate.push_back(line.str() + " | UNDECIDED");
      res.complete = false;
      ++res.cases["(time budget)"].undecided;
      continue;
    }
    const Box box = box_of(fam.root, id);
    const std::clock_t c0 = std::clock();
    std::vector<Path> paths = explore(fam, box, lim.max_paths);
    const std::clock_t c1 = std::clock();
    bool subdivide = paths.size() > lim.max_paths;
    bool all_ok = false;
    std::vector<std::pair<std::size_t, std::string>> failing;
    std::string verdict;
    if (!subdivide) {
      verdict = box_verdict(paths, refuted, all_ok, failing, true);
      for (const auto& [k, tf] : failing) {
        Path& p = paths[k];
        Case_record& r = res.cases[p.out.name.empty() ? "(no case)" : p.out.name];
        const bool throws = !p.unsupported.empty() || !p.error.empty();
        std::vector<Q> x;
        std::string why;
        if (throws && id.level >= lim.max_level) r.unsupported = p.unsupported, r.error = p.error;
        if (!p.error.empty() && find_counterexample(p, true, x, why)) {
          // the code throws at a feasible exact point inside the contract
          r.refuted = true, r.counterexample = x, r.config = fam.name, r.why = "throws: " + p.error;
          refuted.insert(p.out.name);
        } else if (throws) {
          subdivide = true;
        } else if (find_counterexample(p, !tf.empty(), x, why)) {
          r.refuted = true;
          r.counterexample = x;
          r.config = fam.name;
          r.why = why == "tiling" ? tf : why;
          refuted.insert(p.out.name);
        } else {
          subdivide = true;
        }
      }
      if (!all_ok) {
        // Re-evaluate with the new refutations skipped.
        failing.clear();
        verdict = box_verdict(paths, refuted, all_ok, failing, true);
        if (!all_ok) subdivide = true;
      }
    }
    if (std::getenv("PROVE_CASES_TRACE")) trace_box(id, paths, lim, c0, c1, subdivide, refuted);
    if (!subdivide || (id.level >= lim.max_level) || res.boxes >= lim.max_boxes) {
      std::set<std::string> names;
      for (const Path& p : paths) names.insert(p.out.name);
      std::ostringstream line;
      line << id.level;
      for (long i : id.idx) line << ' ' << i;
      if (subdivide) {
        if (std::getenv("PROVE_CASES_DEBUG")) {
          std::cerr << "undecided box " << line.str() << " paths " << paths.size() << "\n";
          for (const Path& p : paths) {
            std::cerr << "  path " << p.out.name << " " << p.unsupported << p.error << "\n";
            for (const Constraint& c : p.constraints) std::cerr << "    constraint " << c.key.str() << " mask " << c.mask << "\n";
            const std::string tf = tiling_failure(p.out.triangles, p.out.boundary);
            if (!tf.empty()) std::cerr << "    tiling: " << tf << "\n";
            Reduced_path rp{p.box, p.constraints, {}};
            const bool nonempty = simplify_path(rp);
            for (const Condition& c : p.conditions) {
              const char v = nonempty ? certify(c.f, c.want, rp) : 'B';
              if (v == '?' || v == 'V') std::cerr << "    " << v << " " << c.what << ": " << c.f << "\n";
            }
          }
        }
        res.complete = false;
        for (const auto& n : names) ++res.cases[n].undecided;
        line << " | UNDECIDED";
      } else {
        for (const Path& p : paths)
          if (!p.unsupported.empty()) {
            res.cases[p.out.name].unsupported = p.unsupported;
            res.complete = false;
          }
        for (const auto& n : names) ++res.cases[n].boxes;
        line << " | " << verdict;
      }
      res.certificate.push_back(line.str());
      ++res.boxes;
      continue;
    }
    // Halve every non-degenerate parameter.
    const std::size_t k = fam.root.dim();
    for (std::size_t code = 0; code < (std::size_t(1) << k); ++code) {
      Box_id c{id.level + 1, id.idx};
      for (std::size_t i = 0; i < k; ++i) c.idx[i] = 2 * id.idx[i] + long((code >> i) & 1);
      stack.push_back(c);
    }
  }
  return res;
}

/// Re-checks a certificate without searching: the boxes must partition the
/// root (a complete dyadic subdivision) and every box's verdict must be
/// reproduced exactly. Returns "" or the first problem.
inline std::string check_family(const Family& fam, const std::vector<std::string>& lines,
                                const std::set<std::string>& refuted, long* open_boxes = nullptr) {
  std::map<std::vector<long>, int> boxes;  // key: level followed by indices
  for (const std::string& line : lines) {
    const auto bar = line.find(" | ");
    if (bar == std::string::npos) return "malformed line: " + line;
    std::istringstream is(line.substr(0, bar));
    Box_id id;
    is >> id.level;
    id.idx.resize(fam.root.dim());
    for (auto& i : id.idx) is >> i;
    const std::string stored = line.substr(bar + 3);
    if (stored == "UNDECIDED") {
      // an open box: part of the partition, nothing proved on it
      if (!open_boxes) return "undecided box " + line.substr(0, bar);
      ++*open_boxes;
    } else {
      std::vector<Path> paths = explore(fam, box_of(fam.root, id), 1u << 20);
      bool all_ok = false;
      std::vector<std::pair<std::size_t, std::string>> failing;
      // boxes certified before a refutation was found carry the refuted
      // case's codes, later ones ":refuted": either must be reproduced
      const std::string v = box_verdict(paths, {}, all_ok, failing);
      bool ok = all_ok && v == stored;
      std::string v2;
      if (!ok && !refuted.empty()) {
        failing.clear();
        v2 = box_verdict(paths, refuted, all_ok, failing);
        ok = all_ok && v2 == stored;
      }
      if (!ok) return "box " + line.substr(0, bar) + ": verdict '" + v + "' differs from '" + stored + "'";
    }
    std::vector<long> key{id.level};
    key.insert(key.end(), id.idx.begin(), id.idx.end());
    if (!boxes.emplace(key, 0).second) return "box listed twice: " + line.substr(0, bar);
  }
  // Partition: dyadic boxes are nested or have disjoint interiors, so "no
  // listed box has a listed ancestor" makes them disjoint, and volumes
  // summing to the root's make their (closed) union the root box.
  Q volume(0);
  for (const auto& [b, unused] : boxes) {
    (void)unused;
    volume += Q(1) / Q(mpz_class(1) << (b[0] * long(fam.root.dim())));
    for (long l = 0; l < b[0]; ++l) {
      std::vector<long> anc{l};
      for (std::size_t i = 0; i < fam.root.dim(); ++i) anc.push_back(b[1 + i] >> (b[0] - l));
      if (boxes.count(anc)) return "overlapping boxes";
    }
  }
  if (volume != 1) return "the boxes do not cover the parameter box (volume " + volume.get_str() + ")";
  return "";
}

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
