// The paper's literal constructions, as prover families next to the ones
// the library uses (families.h), so that the "text held?" column of
// doc/cases.md is computed. Each variant changes only the selector the text
// states and calls the library's own construction functions for the pieces.
#ifndef NONOBTUSE_INTERNAL_PROOF_TEXT_VARIANTS_H
#define NONOBTUSE_INTERNAL_PROOF_TEXT_VARIANTS_H

#include <nonobtuse/internal/proof/families.h>
#include <nonobtuse/internal/proof/two_edge_families.h>

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

/// The shell of a text variant: a family marked text_variant (its verdicts
/// do not count for prove-cases' exit code) with its name, parameters and
/// root box; the caller sets run and confirm.
inline Checked_family text_family(const std::string& name, std::vector<std::string> params, const Box& root) {
  Checked_family c;
  c.text_variant = true;
  c.fam.name = name;
  c.fam.params = std::move(params);
  c.fam.root = root;
  return c;
}

/// A below-left family (section 5.2.1, L = (0, yl), B = (xb, 0),
/// 0 < yl <= xb < 1) with midpoint set `mids`, selected as the text words
/// it: `choose` (a generic lambda, run on the symbolic and on the concrete
/// frame, whose `obtuse` is Corollary 1's split as the library computes it)
/// names the entry of BL_cases() the text uses there; the construction is
/// that entry's. `tag` is appended to the case names.
template <class Choose>
Checked_family text_BL(const std::string& name, const std::string& tag, const std::array<bool, 4>& mids,
                       Choose choose) {
  Checked_family c = text_family(name, {"xb", "yl"}, box2(0, 1, 0, 1));
  c.fam.run = [=]() {
    const Sym xb = Sym::param(0), yl = Sym::param(1);
    Run_output out;
    if (!(yl > 0 && yl <= xb && xb < 1)) return out.outside = true, out;
    const sym::Rational_point L{Sym(0), yl}, B{xb, Sym(0)};
    const sc::One_edge_leaf leaf{L, B, mids};
    sc::BL_frame f{xb, yl, L, B, sym::Rational_point{xb, yl}, mids};
    f.obtuse = sc::bl::angle_a_e2_e1_obtuse(f);
    sc::Case_result r = sc::construct_named(sc::BL_cases(), choose(f), f);
    r.name += tag;
    return sym_output(r, sc::region_boundary(leaf));
  };
  c.confirm = [=](const std::vector<Q>& x) {
    const Rational xb = to_rational(x[0]), yl = to_rational(x[1]);
    const Rational_point L{Rational(0), yl}, B{xb, Rational(0)};
    const rc::One_edge_leaf leaf{L, B, mids};
    rc::BL_frame f{xb, yl, L, B, Rational_point{xb, yl}, mids};
    f.obtuse = rc::bl::angle_a_e2_e1_obtuse(f);
    return concrete_verdict(leaf, [&] { return rc::construct_named(rc::BL_cases(), choose(f), f); });
  };
  return c;
}

/// BL-2.6 {m3, m4} as the text splits it: BL-2.6b for yl >= T, BL-2.6c below;
/// the fan from a (BL-2.6a) where the angle a e2 e1 is not obtuse, or, with
/// `acute`, only where it is acute (the text's word). The text's number is
/// 0.2343; its v_max 0.013288 = 1 - 2 sqrt(0.2434), radius 0.8783 and range
/// 0.41877-0.58123 come from 0.2434 (doc/cases_BL.md).
inline Checked_family text_BL_2_6(const std::string& label, long tn, long td, bool acute = false) {
  const std::string reading = acute ? "a iff acute, split " + label : "split " + label;
  return text_BL(acute ? "text BL-2.6 a iff acute, split yl >= " + label : "text BL-2.6 split yl >= " + label,
                 " [text, " + reading + "]", {{false, false, true, true}}, [=](const auto& f) {
                   using Number = std::decay_t<decltype(f.yl)>;
                   const bool a = acute ? f.yl > f.xb * (1 - f.xb) : !f.obtuse;
                   return a ? "BL-2.6a" : f.yl >= Number(q_ratio(tn, td)) ? "BL-2.6b" : "BL-2.6c";
                 });
}

/// A below-left midpoint set whose text uses the fan from a (case "<k.j>a")
/// only where the angle a e2 e1 is *acute* ("if angle a e2 e1 is acute"),
/// and its case "<k.j>b" otherwise: at the right angle yl = xb (1 - xb),
/// where the library uses the fan, this reading uses the b construction
/// (BL-2.1, BL-2.5: "otherwise", "alternatively"; BL-1.3, BL-1.4 say b "if
/// obtuse" and leave the right angle to neither).
inline Checked_family text_BL_a_iff_acute(const std::string& k_j, const std::array<bool, 4>& mids) {
  const std::string a = "BL-" + k_j + "a", b = "BL-" + k_j + "b";
  return text_BL("text BL-" + k_j + " a iff acute", " [text, a iff acute]", mids, [a, b](const auto& f) {
    return f.yl > f.xb * (1 - f.xb) ? a.c_str() : b.c_str();
  });
}

/// BL-1.2 {m2} as the text words it: the fan from a where the angle a e2 e1
/// is not obtuse; else BL-1.2b "if angle m2 e2 e1 is acute and e2 is
/// horizontally at least 1/4 of the way along the bottom side" (xb >= 1/2),
/// BL-1.2c "if angle m2 e2 e1 is also obtuse or e2 is ... within the
/// leftmost 1/4". The right angle at e2 with xb >= 1/2 is in neither; this
/// reading gives it to BL-1.2b (the library to BL-1.2c).
inline Checked_family text_BL_1_2_right_angle_to_b() {
  return text_BL("text BL-1.2 right angle m2 e2 e1 to b", " [text, right angle to b]", {{false, true, false, false}},
                 [](const auto& f) {
                   using Number = std::decay_t<decltype(f.yl)>;
                   return !f.obtuse ? "BL-1.2a"
                          : 2 * f.yl >= f.xb * (1 - f.xb) && f.xb >= Number(q_ratio(1, 2)) ? "BL-1.2b"
                                                                                        : "BL-1.2c";
                 });
}

/// BA-2 {m1, m2} (section 5.3.1, normal form L = (0, yl), R = (2, yr),
/// 0 <= yl < 1 < yr <= 2, domain above) as the text words it: BA-2a "if the
/// domain ... contains the center", read as the closed domain (a on the
/// chord, yl + yr = 2, included), BA-2b if it "does not contain a". The
/// library uses BA-2a only where a is strictly above the chord.
inline Checked_family text_BA_2_closed() {
  Checked_family c = text_family("text BA-2 a iff the closed domain holds a", {"yl", "yr"}, box2(0, 1, 1, 2));
  const std::array<bool, 4> mids{{true, true, false, false}};
  const std::string tag = " [text, a iff the closed domain holds a]";
  auto choose = [](const auto& f) { return f.yl + f.yr <= 2 ? "BA-2a" : "BA-2b"; };
  c.fam.run = [=]() {
    const Sym yl = Sym::param(0), yr = Sym::param(1);
    Run_output out;
    if (!(yl >= 0 && yl < 1 && yr > 1 && yr <= 2)) return out.outside = true, out;
    sc::Opposite_normal_form f{yl, yr};
    f.m1 = f.m2 = true;
    const sc::One_edge_leaf leaf{f.L(), f.R(), mids};
    sc::Case_result r = sc::construct_named(sc::opposite_cases(), choose(f), f);
    r.name += tag;
    return sym_output(r, sc::region_boundary(leaf));
  };
  c.confirm = [=](const std::vector<Q>& x) {
    rc::Opposite_normal_form f{to_rational(x[0]), to_rational(x[1])};
    f.m1 = f.m2 = true;
    const rc::One_edge_leaf leaf{f.L(), f.R(), mids};
    return concrete_verdict(leaf, [&] { return rc::construct_named(rc::opposite_cases(), choose(f), f); });
  };
  return c;
}

/// BR-0 (no midpoint) as the text words it: BR-0a only if the angle c3 e2 e1
/// is acute, BR-0b otherwise (the library uses BR-0a where it is not obtuse).
inline Checked_family text_BR_0_acute() {
  Checked_family c = text_family("text BR-0 a iff acute", {"xb", "yl"}, box2(1, 2, 0, 1));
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

/// The pieces the variants build themselves, as one overload set for the
/// mesher's rational points (rc) and the prover's symbolic ones (sc), so
/// that each piece is written once for both.
namespace both_worlds {
using nonobtuse::internal::angle_kind;
using nonobtuse::sym::internal::angle_kind;
using rc::foot;
using rc::tri;
using sc::foot;
using sc::tri;
}  // namespace both_worlds

/// Note 1 as AR-1.1 and BA-1.2 word it ("if angle e1 m2 e2 is not acute,
/// then point b is added according to note 1"), on the library's triangles
/// `t`, whose first triangle note1() emitted as (a, b, o) (or a rotation of
/// it, after a reflection of the square) or split where the angle at o is
/// obtuse: where that angle is right, split it too, by the perpendicular
/// from o, into (a, f, o) and (f, b, o), right at the foot f. The foot lies
/// strictly inside ab because the cases keep the angles at a and b acute;
/// the prover checks that as it checks every triangle.
template <class Triangles, class Pt>
void note1_where_not_acute(Triangles& t, const Pt& a, const Pt& b, const Pt& o) {
  if (both_worlds::angle_kind(o, a, b) != 0) return;  // acute: the text keeps (a, b, o); obtuse: split already
  const auto is_abo = [&](std::size_t k) {
    return t[0].v[k] == a && t[0].v[(k + 1) % 3] == b && t[0].v[(k + 2) % 3] == o;
  };
  if (t.empty() || !(is_abo(0) || is_abo(1) || is_abo(2)))
    throw std::logic_error("text variant: the case's first triangle is not note 1's (a, b, o)");
  const Pt f = both_worlds::foot(o, a, b);
  t[0] = both_worlds::tri(a, f, o, true);
  t.insert(t.begin() + 1, both_worlds::tri(f, b, o, true));
}

/// AR-1.1 {m2} or AR-1.2 {m3} (section 5.2.3: L = (0, yl), B = (xb, 0),
/// 1 < xb, yl < 2, domain on the big side; the text's AR-1.2 is its AR-1.1
/// reflected in y = x) with Note 1 where the angle e1 m e2 is not acute:
/// split on the line xb + 2 yl = 5 (AR-1.2: 2 xb + yl = 5) too, where the
/// library keeps the right triangle (e1, e2, m). `mid` is m's index (1, 2).
inline Checked_family text_AR_1_not_acute(const std::string& name, int mid) {
  Checked_family c = text_family("text " + name + " note 1 where not acute", {"xb", "yl"}, box2(1, 2, 1, 2));
  std::array<bool, 4> mids{{false, false, false, false}};
  mids[std::size_t(mid)] = true;
  const std::string tag = " [text, note 1 where not acute]";
  c.fam.run = [=]() {
    const Sym xb = Sym::param(0), yl = Sym::param(1);
    Run_output out;
    if (!(xb > 1 && xb < 2 && yl > 1 && yl < 2)) return out.outside = true, out;
    const sym::Rational_point L{Sym(0), yl}, B{xb, Sym(0)};
    const sc::One_edge_leaf leaf{L, B, mids};
    sc::Case_result r = sc::construct_named(sc::AR_cases(), name, sc::Adjacent_chord{L, B});
    note1_where_not_acute(r.triangles, L, B, sc::midpoint(mid));
    r.name += tag;
    return sym_output(r, sc::region_boundary(leaf));
  };
  c.confirm = [=](const std::vector<Q>& x) {
    const rc::Point L = Rational_point{Rational(0), to_rational(x[1])},
                    B = Rational_point{to_rational(x[0]), Rational(0)};
    const rc::One_edge_leaf leaf{L, B, mids};
    return concrete_verdict(leaf, [&] {
      rc::Case_result r = rc::construct_named(rc::AR_cases(), name, rc::Adjacent_chord{L, B});
      note1_where_not_acute(r.triangles, L, B, rc::midpoint(mid));
      return r;
    });
  };
  return c;
}

/// BA-1.2 {m2} (section 5.3.1, normal form L = (0, yl), R = (2, yr),
/// 0 <= yl < 1 < yr <= 2, domain above) with Note 1 where the angle e1 m2 e2
/// is not acute: split on the curve (2 - yl)(2 - yr) = 1 too.
inline Checked_family text_BA_1_2_not_acute() {
  Checked_family c = text_family("text BA-1.2 note 1 where not acute", {"yl", "yr"}, box2(0, 1, 1, 2));
  const std::array<bool, 4> mids{{false, true, false, false}};
  const std::string tag = " [text, note 1 where not acute]";
  c.fam.run = [=]() {
    const Sym yl = Sym::param(0), yr = Sym::param(1);
    Run_output out;
    if (!(yl >= 0 && yl < 1 && yr > 1 && yr <= 2)) return out.outside = true, out;
    sc::Opposite_normal_form f{yl, yr};
    f.m2 = true;
    const sc::One_edge_leaf leaf{f.L(), f.R(), mids};
    sc::Case_result r = sc::construct_named(sc::opposite_cases(), "BA-1.2", f);
    note1_where_not_acute(r.triangles, f.L(), f.R(), sc::m2());
    r.name += tag;
    return sym_output(r, sc::region_boundary(leaf));
  };
  c.confirm = [=](const std::vector<Q>& x) {
    rc::Opposite_normal_form f{to_rational(x[0]), to_rational(x[1])};
    f.m2 = true;
    const rc::One_edge_leaf leaf{f.L(), f.R(), mids};
    return concrete_verdict(leaf, [&] {
      rc::Case_result r = rc::construct_named(rc::opposite_cases(), "BA-1.2", f);
      note1_where_not_acute(r.triangles, f.L(), f.R(), rc::m2());
      return r;
    });
  };
  return c;
}

/// BR-2.1 {m1, m2} (section 5.2.2: e1 = L = (0, y), e2 = B = (x, 0),
/// 1 < x < 2, 0 < y < 1) with the circle given to BR-2.1b: the text uses
/// BR-2.1a "if b lies outside Disk(c3, c4)" and BR-2.1b "if b would lie
/// within" it, and assigns b = (x, y) on the circle to neither; the library
/// gives it to BR-2.1a, this reading to BR-2.1b (the library's rational
/// construction, b = (x, (2 - x)^2 / 2)). In (x, y) the circle and that b's
/// height are tangent at (2, 0), which keeps halving open there (doc/proofs.md),
/// so this runs on the library's polar chart about (2, 1) (br21b_chart_family):
///   x = 2 - r c,  y = 1 - r s,  c = (1 - t^2)/(1 + t^2),  s = 2t/(1 + t^2),
/// (r, t) in [0, 1]^2, whose image is the closed quarter disk: every (x, y)
/// of BR-2.1b in this reading, the circle included, has r = |(x, y) - (2, 1)|
/// in (0, 1] and t = tan(theta/2) in (0, 1), and the circle is the face
/// r = 1 ((2 - x)^2 - y (2 - y) = r^2 - 1), so the split is a box face.
/// Only the BR-2.1b paths are kept: BR-2.1a strictly outside the disk is the
/// library's, proved by its adjacent family.
inline Checked_family text_BR_2_1_circle_to_b() {
  Checked_family c = text_family("text BR-2.1 circle to b", {"r", "t"}, box2(0, 1, 0, 1));
  const std::array<bool, 4> mids{{true, true, false, false}};
  const std::string tag = " [text, circle to b]";
  auto choose = [](const auto& y, const auto& x) { return (2 - x) * (2 - x) > y * (2 - y) ? "BR-2.1a" : "BR-2.1b"; };
  c.fam.run = [=]() {
    const Sym r = Sym::param(0), t = Sym::param(1);
    const Sym den = 1 + t * t;
    const Sym x = 2 - r * (1 - t * t) / den, y = 1 - r * (2 * t) / den;
    Run_output out;
    if (!(x > 1 && x < 2 && y > 0 && y < 1)) return out.outside = true, out;
    const sym::Rational_point L{Sym(0), y}, B{x, Sym(0)};
    const sc::One_edge_leaf leaf{L, B, mids};
    sc::Case_result res = sc::construct_named(sc::BR_cases(), choose(y, x), sc::Adjacent_chord{L, B});
    if (res.name != "BR-2.1b") return out.outside = true, out;
    res.name += tag;
    return sym_output(res, sc::region_boundary(leaf));
  };
  c.confirm = [=](const std::vector<Q>& p) {
    const Q den = 1 + p[1] * p[1];
    const Rational x = to_rational(2 - p[0] * (1 - p[1] * p[1]) / den), y = to_rational(1 - p[0] * (2 * p[1]) / den);
    const rc::Point L = Rational_point{Rational(0), y}, B = Rational_point{x, Rational(0)};
    const rc::One_edge_leaf leaf{L, B, mids};
    return concrete_verdict(leaf, [&] {
      return rc::construct_named(rc::BR_cases(), choose(y, x), rc::Adjacent_chord{L, B});
    });
  };
  return c;
}

/// Every text variant, in section order. The registry entries name them
/// (Case_entry::text, case_registry.h) by the start of their names.
inline std::vector<Checked_family> text_variant_families() {
  return {text_BL_1_2_right_angle_to_b(),
          text_BL_a_iff_acute("1.3", {{false, false, true, false}}),
          text_BL_a_iff_acute("1.4", {{false, false, false, true}}),
          text_BL_a_iff_acute("2.1", {{true, true, false, false}}),
          text_BL_a_iff_acute("2.5", {{false, true, false, true}}),
          text_BL_2_6("0.2343", 2343, 10000),
          text_BL_2_6("0.2434", 2434, 10000),
          text_BL_2_6("0.2343", 2343, 10000, true),
          text_BR_0_acute(),
          text_BR_2_1_circle_to_b(),
          text_AR_1_not_acute("AR-1.1", 1),
          text_AR_1_not_acute("AR-1.2", 2),
          text_BA_1_2_not_acute(),
          text_BA_2_closed(),
          // 5.5.1 and 5.5.2 completed as the library does, on every leaf (the
          // library only where the band test holds): the smallest n that fails.
          two_edge_family(true, 1, 0, Two_edge_target::text_everywhere),
          two_edge_family(false, 0, 0, Two_edge_target::text_everywhere)};
}

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
