// The paper's literal constructions, as prover families next to the ones
// the library uses (families.h), so that the "text held?" column of
// doc/cases.md is computed. Each variant changes only the selector the text
// states and calls the library's own construction functions for the pieces.
#ifndef NONOBTUSE_INTERNAL_PROOF_TEXT_VARIANTS_H
#define NONOBTUSE_INTERNAL_PROOF_TEXT_VARIANTS_H

#include <nonobtuse/internal/proof/families.h>

#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

/// BL-2.6 {m3, m4} as the text splits it: BL-2.6b for yl >= T, BL-2.6c below
/// (the fan from a where the angle a e2 e1 is not obtuse). The text's number
/// is 0.2343; its v_max 0.013288 = 1 - 2 sqrt(0.2434), radius 0.8783 and range
/// 0.41877-0.58123 come from 0.2434 (doc/cases_BL.md).
inline Checked_family text_BL_2_6(const std::string& label, long tn, long td) {
  Checked_family c;
  c.text_variant = true;
  c.fam.name = "text BL-2.6 split yl >= " + label;
  c.fam.params = {"xb", "yl"};
  c.fam.root = box2(0, 1, 0, 1);
  const std::array<bool, 4> mids{{false, false, true, true}};
  const std::string tag = " [text, split " + label + "]";
  c.fam.run = [=]() {
    const Sym xb = Sym::param(0), yl = Sym::param(1);
    Run_output out;
    if (!(yl > 0 && yl <= xb && xb < 1)) return out.outside = true, out;
    const sym::Rational_point L{Sym(0), yl}, B{xb, Sym(0)};
    const sc::One_edge_leaf leaf{L, B, mids};
    const sc::BL_frame f{xb, yl, L, B, sym::Rational_point{xb, yl}, mids};
    sc::Case_result r = sc::construct_named(sc::BL_cases(),
                                            !sc::bl::angle_a_e2_e1_obtuse(f) ? "BL-2.6a"
                                            : (yl >= Sym(q_ratio(tn, td)))   ? "BL-2.6b"
                                                                             : "BL-2.6c",
                                            f);
    r.name += tag;
    return sym_output(r, sc::region_boundary(leaf));
  };
  c.confirm = [=](const std::vector<Q>& x) {
    const Rational xb = to_rational(x[0]), yl = to_rational(x[1]);
    const Rational_point L{Rational(0), yl}, B{xb, Rational(0)};
    const rc::One_edge_leaf leaf{L, B, mids};
    const rc::BL_frame f{xb, yl, L, B, Rational_point{xb, yl}, mids};
    return concrete_verdict(leaf, [&] {
      return rc::construct_named(rc::BL_cases(),
                                 !rc::bl::angle_a_e2_e1_obtuse(f)    ? "BL-2.6a"
                                 : (yl >= Rational(q_ratio(tn, td))) ? "BL-2.6b"
                                                                     : "BL-2.6c",
                                 f);
    });
  };
  return c;
}

/// BR-0 (no midpoint) as the text words it: BR-0a only if the angle c3 e2 e1
/// is acute, BR-0b otherwise (the library uses BR-0a where it is not obtuse).
inline Checked_family text_BR_0_acute() {
  Checked_family c;
  c.text_variant = true;
  c.fam.name = "text BR-0 a iff acute";
  c.fam.params = {"xb", "yl"};
  c.fam.root = box2(1, 2, 0, 1);
  const std::string tag = " [text, a iff acute]";
  c.fam.run = [=]() {
    const Sym xb = Sym::param(0), yl = Sym::param(1);
    Run_output out;
    if (!(yl > 0 && yl <= 1 && xb > 1 && xb < 2)) return out.outside = true, out;
    const sym::Rational_point L{Sym(0), yl}, B{xb, Sym(0)};
    const sc::One_edge_leaf leaf{L, B, {{false, false, false, false}}};
    sc::Case_result r =
        sc::construct_named(sc::BR_cases(), (2 * yl > xb * (2 - xb)) ? "BR-0a" : "BR-0b", sc::Adjacent_chord{L, B});
    r.name += tag;
    return sym_output(r, sc::region_boundary(leaf));
  };
  c.confirm = [](const std::vector<Q>& x) {
    const Rational xb = to_rational(x[0]), yl = to_rational(x[1]);
    const Rational_point L{Rational(0), yl}, B{xb, Rational(0)};
    const rc::One_edge_leaf leaf{L, B, {{false, false, false, false}}};
    return concrete_verdict(leaf, [&] {
      return rc::construct_named(rc::BR_cases(), (2 * yl > xb * (2 - xb)) ? "BR-0a" : "BR-0b",
                                 rc::Adjacent_chord{L, B});
    });
  };
  return c;
}

inline std::vector<Checked_family> text_variant_families() {
  return {text_BL_2_6("0.2343", 2343, 10000), text_BL_2_6("0.2434", 2434, 10000), text_BR_0_acute()};
}

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
