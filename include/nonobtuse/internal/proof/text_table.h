// The "text held?" column of doc/cases.md, computed: for every case of the
// registry (case_tables.h), its text relation (Case_entry::text,
// case_registry.h) and the verdicts the stored certificates give the
// library's case or the text variants (text_variants.h) that run the text's
// reading. Printed by `prove-cases --text-table DIR`.
#ifndef NONOBTUSE_INTERNAL_PROOF_TEXT_TABLE_H
#define NONOBTUSE_INTERNAL_PROOF_TEXT_TABLE_H

#include <nonobtuse/internal/cases/case_tables.h>
#include <nonobtuse/internal/proof/families.h>
#include <nonobtuse/internal/proof/stored_certificates.h>

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

/// One family with what its stored certificate says.
struct Stored_family {
  const Checked_family* family;
  std::map<std::string, Stored_case> cases;
};

/// The certificates in `dir` of `families` (a family without a file is left out).
inline std::vector<Stored_family> stored_families(const std::string& dir, const std::vector<Checked_family>& families) {
  std::vector<Stored_family> out;
  for (const Checked_family& f : families) {
    Stored_family s{&f, {}};
    if (read_stored_cases(dir + "/" + certificate_file_name(f.fam.name), f.fam.params.size(), s.cases))
      out.push_back(std::move(s));
  }
  return out;
}

/// A verdict in the table's words; `refuted` and `open` tell the caller.
struct Table_verdict {
  std::string words;
  bool refuted = false, open = false, found = false;
};

/// A stored case's verdict: "proved", "open", or "refuted at <point>
/// (<what the concrete code says there>)".
inline Table_verdict stored_verdict(const Stored_family& s, const Stored_case& c) {
  Table_verdict v;
  v.found = true;
  if (c.refuted) {
    v.refuted = true;
    v.words = "refuted at " + point_string(s.family->fam, c.counterexample) + " (" +
              s.family->confirm(c.counterexample) + ")";
  } else if (c.open) {
    v.open = true;
    v.words = "open";
  } else {
    v.words = "proved";
  }
  return v;
}

/// The library's own verdict on case `name`: over every dispatcher and
/// two-edge family whose certificate holds it (refuted or open if one says
/// so). Two-edge families cover n side points up to their parameter count
/// minus 2: the words say up to which n.
inline Table_verdict library_verdict(const std::vector<Stored_family>& stored, const std::string& name) {
  Table_verdict v;
  long two_edge_n = -1;
  bool one_edge = false;
  for (const Stored_family& s : stored) {
    if (s.family->text_variant) continue;
    const auto it = s.cases.find(name);
    if (it == s.cases.end()) continue;
    const Table_verdict here = stored_verdict(s, it->second);
    if (!v.found || (here.refuted && !v.refuted) || (here.open && !v.refuted && !v.open)) v = here;
    if (s.family->fam.name.rfind("5.5 two-edge", 0) == 0)
      two_edge_n = std::max(two_edge_n, long(s.family->fam.params.size()) - 2);
    else
      one_edge = true;
  }
  if (v.found && !v.refuted && !v.open && !one_edge && two_edge_n >= 0)
    v.words += " for n <= " + std::to_string(two_edge_n) + " side points";
  return v;
}

/// The verdicts of the text variants whose names start with `prefix` on
/// case `name` (their case names are "<name> [text, ...]"), one clause each.
inline Table_verdict variant_verdicts(const std::vector<Stored_family>& stored, const std::string& prefix,
                                      const std::string& name, std::string& problem) {
  Table_verdict v;
  for (const Stored_family& s : stored) {
    if (!s.family->text_variant || s.family->fam.name.rfind(prefix, 0) != 0) continue;
    for (const auto& [case_name, c] : s.cases) {
      if (case_name.rfind(name + " [", 0) != 0) continue;
      const Table_verdict here = stored_verdict(s, c);
      v.words += std::string(v.found ? "; " : "") + (here.refuted ? "**no**" : here.open ? "open" : "yes") + ", `" +
                 s.family->fam.name + "`: " + here.words;
      v.found = true;
      v.refuted |= here.refuted;
      v.open |= here.open;
    }
  }
  if (!v.found) problem = "no stored text variant \"" + prefix + "...\" selects " + name;
  return v;
}

/// The counts of one section's rows, for the summary.
struct Text_counts {
  int rows = 0, held = 0, refuted = 0, open = 0, none = 0, completed = 0, irrational = 0;
};

/// Prints the table (one row per registry entry, in section order) and
/// returns, per section, the counts; `problems` gets what is inconsistent
/// (a case no certificate holds, a variant named but not stored).
inline std::map<std::string, Text_counts> print_text_table(std::ostream& os, const std::vector<Stored_family>& stored,
                                                           std::vector<std::string>& problems) {
  std::map<std::string, Text_counts> counts;
  os << "| case | section | the text's construction | text held? (computed) | note |\n|---|---|---|---|---|\n";
  rc::for_each_case_table([&](const char* section, const auto& table) {
    for (const auto& e : table) {
      Text_counts& n = counts[section];
      ++n.rows;
      std::string relation, held, problem;
      const Table_verdict lib = library_verdict(stored, e.name);
      if (!lib.found) problem = std::string("no stored certificate holds ") + e.name;
      switch (e.text.relation) {
        case rc::Text_relation::library: {
          relation = "the library's";
          held = (lib.refuted ? "**no**, " : lib.open ? "open, " : "yes, ") + lib.words;
          (lib.refuted ? n.refuted : lib.open ? n.open : n.held) += 1;
          break;
        }
        case rc::Text_relation::variant: {
          relation = std::string("text variant `") + e.text.variants + "...`";
          const Table_verdict t = variant_verdicts(stored, e.text.variants, e.name, problem);
          held = t.words;
          (t.refuted ? n.refuted : t.open ? n.open : n.held) += 1;
          break;
        }
        case rc::Text_relation::none:
          relation = "none";
          held = "no text construction";
          ++n.none;
          break;
        case rc::Text_relation::completed: {
          relation = "under-specified, completed";
          held = "under-specified, completed; where the library selects it: " + lib.words;
          if (*e.text.variants) held += "; " + variant_verdicts(stored, e.text.variants, e.name, problem).words;
          ++n.completed;
          break;
        }
        case rc::Text_relation::irrational:
          relation = "irrational points";
          held = "not run (irrational points); the library's rational version: " + lib.words;
          if (*e.text.variants) held += "; " + variant_verdicts(stored, e.text.variants, e.name, problem).words;
          ++n.irrational;
          break;
      }
      if (!problem.empty()) problems.push_back(problem);
      os << "| " << e.name << " | " << section << " | " << relation << " | " << held << " | " << e.text.note
         << " |\n";
    }
  });
  return counts;
}

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
