// The case registry: every leaf case of paper section 5 is one entry of its
// family's table, and that table is the only list of the family's cases.
// The family's entry function selects by walking it, the case atlas draws
// each entry's example, the case table of doc/cases.md is printed from it
// (case-atlas --case-table) and the tests check that every entry is reached.
// An entry's name is the only place the case's name is written: a
// construction returns triangles, and the selected entry names them.
// Adding a case is adding an entry (doc/cases.md, "How to add or change a
// case").
//
// Selection is a decision list: the first entry (in table order) whose key
// equals the leaf's key and whose `holds` is true, or null ("the rest of
// this key"), is the case. The key is what the family reads without a
// parameter comparison (the midpoint set, the side of the chord); `holds`
// is the parameter region, written with the same exact comparisons the
// proofs speak of. An entry's `holds` may assume that the earlier entries of
// its key did not hold: the walk evaluates each comparison once, in the
// order the prover (internal/proof/) forks on them.
#ifndef NONOBTUSE_INTERNAL_CASES_CASE_REGISTRY_H
#define NONOBTUSE_INTERNAL_CASES_CASE_REGISTRY_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/cases/canonical_leaf.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace cases {

/// Key bits: bit i is midpoint m(i+1) (paper order m1 left, m2 top, m3
/// right, m4 bottom); `other_side` marks the primed side of a chord (the
/// domain on the corner side: BL', BR', AR', BB'); `e2_on_right_side` a
/// two-edge leaf whose second edge leaves through the right side (5.5.2).
enum : unsigned {
  key_m1 = 1u,
  key_m2 = 2u,
  key_m3 = 4u,
  key_m4 = 8u,
  other_side = 16u,
  e2_on_right_side = 32u,
  any_key = ~0u
};

/// The key of a midpoint set.
inline unsigned midpoint_key(const std::array<bool, 4>& m) {
  return (m[0] ? key_m1 : 0u) | (m[1] ? key_m2 : 0u) | (m[2] ? key_m3 : 0u) | (m[3] ? key_m4 : 0u);
}

/// How the paper's text (section 5) relates to an entry's construction: what
/// the "text held?" cell of the case table in doc/cases.md is computed from
/// (`prove-cases --text-table`), with the prover's verdicts.
enum class Text_relation {
  library,    ///< the text's construction is the library's: the cell is the library's own proof verdict
  variant,    ///< the text words the selection differently (a loose "acute", a threshold): its literal
              ///< reading is a text variant (internal/proof/text_variants.h), whose verdict is the cell
  none,       ///< the text gives no construction ("trivially follows", a lost figure; or a replacement)
  completed,  ///< the text names too few lines; the entry is the text completed (plus, if named, the
              ///< variants that run the completed text where the library does not use it)
  irrational  ///< the text's construction has irrational points, which the prover (rational functions)
              ///< cannot run; the entry is the library's rational version of it (the note says where the
              ///< text's own points are checked)
};

/// An entry's text relation: `variants` is the start of the names of the
/// text variant families that run the text's reading ("" for none), `note`
/// what the cell adds in words ("" for nothing).
struct Text_reading {
  Text_relation relation;
  const char* variants;
  const char* note;
};

constexpr Text_reading text_is_library(const char* note = "") { return {Text_relation::library, "", note}; }
constexpr Text_reading text_variant(const char* variants, const char* note = "") {
  return {Text_relation::variant, variants, note};
}
constexpr Text_reading no_text_construction(const char* note = "") { return {Text_relation::none, "", note}; }
constexpr Text_reading text_completed(const char* variants, const char* note = "") {
  return {Text_relation::completed, variants, note};
}
/// The note of the cases whose text splits the angle at m2 by Note 1 where it
/// is "not acute" (AR-1.1, BA-1.2).
constexpr const char* text_splits_where_not_acute =
    "the text splits by Note 1 where the angle e1 m2 e2 is \"not acute\", the library only where it is obtuse: at "
    "a right angle the text's split gives two triangles right at the foot, the library's one right triangle";
/// `variants`, if named, run a reading of the text's selection with the
/// library's rational construction.
constexpr Text_reading text_irrational(const char* note, const char* variants = "") {
  return {Text_relation::irrational, variants, note};
}

/// One case. `Frame` is what the family's constructions read (the leaf in
/// the family's canonical position); `Example` the family's input type,
/// for the atlas and the tests.
template <class Frame, class Example>
struct Case_entry {
  const char* name;                           ///< the paper's case name (the only place it is written)
  const char* lemma;                          ///< what the construction's validity rests on
  const char* region;                         ///< `holds` in words (the case table's selector column)
  unsigned key;                               ///< midpoint set and side, or any_key
  bool (*holds)(const Frame&);                ///< parameter region within the key; null: the rest of it
  Case_triangles (*construct)(const Frame&);  ///< the construction
  Example (*example)();                       ///< a representative input (the atlas draws it)
  Text_reading text;                          ///< how the paper's text relates to the construction
};

/// The chord of an adjacent-sides leaf in canonical position (section 5.2):
/// L = (0, y) on the left side, B = (x, 0) on the bottom side; what the
/// below-right and above-right constructions read.
struct Adjacent_chord {
  const Point& L;
  const Point& B;
};

/// An adjacent-sides atlas example: the chord (0, yn/yd) -> (xn/xd, 0) with
/// the domain on the big side, or reversed (`other`: the corner side).
inline One_edge_leaf adjacent_example(long yn, long yd, long xn, long xd, std::array<bool, 4> m, bool other = false) {
  const Point L = pt(Rational(0), ratio(yn, yd)), B = pt(ratio(xn, xd), Rational(0));
  return other ? One_edge_leaf{B, L, m} : One_edge_leaf{L, B, m};
}

/// The entry a leaf with `key` and `frame` selects. Throws
/// nonobtuse::Error("internal: ...") when none does (a table with a gap).
template <class Frame, class Example, std::size_t N>
const Case_entry<Frame, Example>& select_case(const std::array<Case_entry<Frame, Example>, N>& table, unsigned key,
                                              const Frame& frame, const char* family) {
  for (const auto& e : table)
    if ((e.key == key || e.key == any_key) && (e.holds == nullptr || e.holds(frame))) return e;
  throw Error(std::string("internal: no ") + family + " case for midpoint key " + std::to_string(key));
}

/// An entry's construction on `frame`, under the entry's name.
template <class Frame, class Example>
Case_result construct_case(const Case_entry<Frame, Example>& entry, const Frame& frame) {
  return Case_result{entry.name, entry.construct(frame)};
}

/// Selects and constructs.
template <class Frame, class Example, std::size_t N>
Case_result triangulate_by_table(const std::array<Case_entry<Frame, Example>, N>& table, unsigned key,
                                 const Frame& frame, const char* family) {
  return construct_case(select_case(table, key, frame, family), frame);
}

/// The entry named `name`, for what runs one construction whether or not
/// the table selects it (the text's variants in the prover, the failure
/// atlas, the tests). Throws nonobtuse::Error("internal: ...") if the table
/// has no such entry, so a renamed case cannot be run under its old name.
template <class Frame, class Example, std::size_t N>
const Case_entry<Frame, Example>& case_entry(const std::array<Case_entry<Frame, Example>, N>& table,
                                             const std::string& name) {
  for (const auto& e : table)
    if (name == e.name) return e;
  throw Error("internal: no case named " + name);
}

/// The construction of the entry named `name` on `frame`, under that name.
template <class Frame, class Example, std::size_t N>
Case_result construct_named(const std::array<Case_entry<Frame, Example>, N>& table, const std::string& name,
                            const Frame& frame) {
  return construct_case(case_entry(table, name), frame);
}

/// The names of a table's cases, in table order.
template <class Table>
std::vector<std::string> case_names(const Table& table) {
  std::vector<std::string> out;
  for (const auto& e : table) out.push_back(e.name);
  return out;
}

/// A table's atlas examples, in table order.
template <class Table>
auto atlas_examples(const Table& table) {
  std::vector<decltype(table[0].example())> out;
  for (const auto& e : table) out.push_back(e.example());
  return out;
}

/// The key in the case table's words: "{m1, m4}", "{}", "' {m4}" (other side), "any".
inline std::string key_text(unsigned key) {
  if (key == any_key) return "any";
  if (key == e2_on_right_side) return "e2 on the right side";
  std::string s = (key & other_side) ? "' {" : "{";
  const char* names[4] = {"m1", "m2", "m3", "m4"};
  bool first = true;
  for (int i = 0; i < 4; ++i)
    if (key & (1u << i)) {
      s += (first ? "" : ", ") + std::string(names[i]);
      first = false;
    }
  return s + "}";
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
