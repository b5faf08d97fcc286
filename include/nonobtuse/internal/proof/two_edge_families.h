// Section 5.5 (two-edge leaves) as prover families, one per number of side
// points (doc/proofs.md, doc/cases_two_edge.md). The parameters are e1's
// abscissa, the side points' free coordinates in border order and e2's free
// coordinate; the contract of check_two_edge_leaf (strictly increasing
// along the border, inside (e1, e2)) is applied by comparisons, so it forks
// like the code. The case code is triangulate_two_edge, compiled on Sym.
#ifndef NONOBTUSE_INTERNAL_PROOF_TWO_EDGE_FAMILIES_H
#define NONOBTUSE_INTERNAL_PROOF_TWO_EDGE_FAMILIES_H

#include <nonobtuse/internal/cases/two_edge_banded.h>
#include <nonobtuse/internal/proof/families.h>
#include "sym/cases/two_edge_banded.h"

#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

/// What a two-edge family runs: the entry (triangulate_two_edge, what the
/// dispatcher selects) or the graded, the banded or the merged 5.5.1* fill
/// alone on every 5.5.1 leaf (two_edge_graded.h, two_edge_banded.h,
/// two_edge_merged.h), whether or not the text's construction holds there.
/// text_everywhere: the text's construction (the entry 5.5.1 or 5.5.2) on
/// every leaf, a text variant (text_variants.h).
enum class Two_edge_target { entry, graded_5_5_1_star, banded_5_5_1_star, merged_5_5_1_star, text_everywhere };

/// 5.5.1 (e2 = (x2, 0), x1 < x2 <= 2) with `nb` bottom points, or 5.5.2
/// (e2 = (2, y2), 0 < y2 < 2) with `nb` bottom and `nr` right points.
/// Parameters: x1, the bottom points' x, [5.5.2: the right points' y], x2 or y2.
inline Checked_family two_edge_family(bool e2_on_bottom, int nb, int nr, Two_edge_target target = Two_edge_target::entry) {
  Checked_family c;
  const bool graded = target == Two_edge_target::graded_5_5_1_star;
  const bool banded = target == Two_edge_target::banded_5_5_1_star;
  const bool merged = target == Two_edge_target::merged_5_5_1_star;
  const bool text = target == Two_edge_target::text_everywhere;
  const char* text_case = e2_on_bottom ? "5.5.1" : "5.5.2";
  const sc::Apex_fill sym_fill = banded ? sc::Apex_fill::banded : merged ? sc::Apex_fill::merged : sc::Apex_fill::graded;
  const rc::Apex_fill fill = banded ? rc::Apex_fill::banded : merged ? rc::Apex_fill::merged : rc::Apex_fill::graded;
  const bool fill_alone = graded || banded || merged;
  c.text_variant = text;
  c.fam.name = std::string(text ? "text " : "5.5 two-edge ") +
               (graded   ? "graded 5.5.1*"
                : banded ? "banded 5.5.1*"
                : merged ? "merged 5.5.1*"
                : e2_on_bottom ? "5.5.1"
                               : "5.5.2") +
               (text ? " everywhere" : "") +
               " bottom points " + std::to_string(nb) + (e2_on_bottom ? "" : " right points " + std::to_string(nr));
  c.fam.params.push_back("x1");
  for (int i = 0; i < nb; ++i) c.fam.params.push_back("b" + std::to_string(i + 1));
  for (int i = 0; i < nr; ++i) c.fam.params.push_back("r" + std::to_string(i + 1));
  c.fam.params.push_back(e2_on_bottom ? "x2" : "y2");
  const std::size_t k = c.fam.params.size();
  c.fam.root = Box{std::vector<Q>(k, Q(0)), std::vector<Q>(k, Q(2))};
  // From two side points on, the fills compare gaps with gaps: the box at the
  // corner where every parameter approaches 2 has as many paths at every
  // level (49 for 5.5.1 with two bottom points, 240 at the merged fill's root
  // with three), so the root is certified with all of them.
  if (nb + nr >= 2) c.fam.max_paths = 1000;
  c.fam.run = [=]() {
    Run_output out;
    const Sym x1 = Sym::param(0);
    if (!(x1 > 0 && x1 < 2)) return out.outside = true, out;
    sc::Two_edge_leaf leaf;
    leaf.e1 = sym::Rational_point{x1, Sym(0)};
    Sym last = x1;
    int v = 1;
    for (int i = 0; i < nb; ++i, ++v) {
      const Sym b = Sym::param(v);
      if (!(b > last && b < 2)) return out.outside = true, out;
      leaf.side_points.push_back(sym::Rational_point{b, Sym(0)});
      last = b;
    }
    if (e2_on_bottom) {
      const Sym x2 = Sym::param(v);
      if (!(x2 > last && x2 <= 2)) return out.outside = true, out;
      leaf.e2 = sym::Rational_point{x2, Sym(0)};
    } else {
      Sym lr(0);
      for (int i = 0; i < nr; ++i, ++v) {
        const Sym r = Sym::param(v);
        if (!(r > lr && r < 2)) return out.outside = true, out;
        leaf.side_points.push_back(sym::Rational_point{Sym(2), r});
        lr = r;
      }
      const Sym y2 = Sym::param(v);
      if (!(y2 > lr && y2 < 2)) return out.outside = true, out;
      leaf.e2 = sym::Rational_point{Sym(2), y2};
    }
    // Every pair of the chains is ordered, not only neighbours: implied by
    // the chains, stated so that each path records it (the code compares
    // non-neighbours too, and one recorded constraint decides each such test).
    std::vector<Sym> chain{x1};
    for (int i = 0; i < nb; ++i) chain.push_back(Sym::param(1 + i));
    if (e2_on_bottom) chain.push_back(Sym::param(1 + nb));
    for (std::size_t i = 0; i < chain.size(); ++i)
      for (std::size_t j = i + 2; j < chain.size(); ++j)
        if (!(chain[j] > chain[i])) return out.outside = true, out;
    if (!e2_on_bottom) {
      std::vector<Sym> right{Sym(0)};
      for (int i = 0; i <= nr; ++i) right.push_back(Sym::param(1 + nb + i));
      for (std::size_t i = 0; i < right.size(); ++i)
        for (std::size_t j = i + 2; j < right.size(); ++j)
          if (!(right[j] > right[i])) return out.outside = true, out;
    }
    if (fill_alone) return sym_output(sc::two_edge_case("5.5.1*", leaf, sym_fill), sc::region_boundary(leaf));
    if (text) {
      sc::Case_result r = sc::two_edge_case(text_case, leaf);
      r.name += " [text, everywhere]";
      return sym_output(r, sc::region_boundary(leaf));
    }
    return sym_output(sc::triangulate_two_edge(leaf), sc::region_boundary(leaf));
  };
  c.confirm = [=](const std::vector<Q>& x) {
    rc::Two_edge_leaf leaf;
    leaf.e1 = Rational_point{to_rational(x[0]), Rational(0)};
    int v = 1;
    for (int i = 0; i < nb; ++i, ++v) leaf.side_points.push_back(Rational_point{to_rational(x[std::size_t(v)]), Rational(0)});
    for (int i = 0; i < nr; ++i, ++v) leaf.side_points.push_back(Rational_point{Rational(2), to_rational(x[std::size_t(v)])});
    leaf.e2 = e2_on_bottom ? Rational_point{to_rational(x[std::size_t(v)]), Rational(0)}
                           : Rational_point{Rational(2), to_rational(x[std::size_t(v)])};
    try {
      const rc::Case_result r = fill_alone ? rc::two_edge_case("5.5.1*", leaf, fill)
                                : text       ? rc::two_edge_case(text_case, leaf)
                                             : rc::triangulate_two_edge(leaf);
      const Tiling_result t = rc::check_case(leaf, r);
      return t.ok ? std::string() : t.why;
    } catch (const std::exception& e) {
      return std::string("throws: ") + e.what();
    }
  };
  return c;
}

/// The two-edge families proved here: every n = nb + nr <= max_n
/// (5.5.1: nb = n; 5.5.2: every split nb + nr = n), and the graded 5.5.1*
/// fill alone with every n <= graded_max bottom points.
inline std::vector<Checked_family> two_edge_families(int max_n = 2, int graded_max = 2) {
  std::vector<Checked_family> out;
  for (int n = 0; n <= max_n; ++n) {
    out.push_back(two_edge_family(true, n, 0));
    for (int nb = n; nb >= 0; --nb) out.push_back(two_edge_family(false, nb, n - nb));
  }
  for (int n = 0; n <= graded_max; ++n) out.push_back(two_edge_family(true, n, 0, Two_edge_target::graded_5_5_1_star));
  return out;
}

/// The banded 5.5.1* fill alone with n bottom points (n >= 3: below three it
/// is the graded fill's text, proved by the graded families). Not in the
/// default set (prove-cases --banded N).
inline Checked_family banded_two_edge_family(int n) {
  return two_edge_family(true, n, 0, Two_edge_target::banded_5_5_1_star);
}

/// The merged 5.5.1* fill alone with n bottom points (n >= 3, as the banded
/// one: below three it is the graded fill's text). Not in the default set
/// (prove-cases --merged N).
inline Checked_family merged_two_edge_family(int n) {
  return two_edge_family(true, n, 0, Two_edge_target::merged_5_5_1_star);
}

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
