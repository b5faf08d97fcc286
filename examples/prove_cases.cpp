// prove-cases: proves the leaf cases over their whole parameter regions
// (doc/proofs.md), or re-checks stored certificates.
//
//   prove-cases [--family SUBSTRING] [--text] [--out DIR]
//   prove-cases --check DIR
//   prove-cases --text-table DIR
//
// One line per case: name, proved / refuted / open, number of certificate
// boxes, and for a refutation the exact counterexample (confirmed by the
// concrete mpq code and its exact checker). --text adds the paper's literal
// constructions (text variants), which do not count for the exit code. Exit
// 0 only if every case the dispatcher can select is proved (resp. every
// certificate re-checks). --text-table prints the "text held?" table of
// doc/cases.md from the registry and the certificates stored in DIR
// (without re-checking them: --check does), and exits 1 if a case is in no
// certificate or a registry entry names a text variant that is not stored.
#include <nonobtuse/internal/proof/families.h>
#include <nonobtuse/internal/proof/stored_certificates.h>
#include <nonobtuse/internal/proof/text_table.h>
#include <nonobtuse/internal/proof/text_variants.h>
#include <nonobtuse/internal/proof/two_edge_families.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace nonobtuse::internal::proof;

namespace {

struct Summary {
  long boxes = 0, undecided = 0;
  bool refuted = false, open = false, text = false;
  std::string detail;
};

void usage() {
  std::cerr << "usage: prove-cases [--family SUBSTRING] [--text] [--max-level N] [--max-paths N] [--budget SECONDS] [--chart-budget N] [--two-edge-max N] [--graded-max N] [--banded N] [--merged N] [--out DIR]\n"
               "       prove-cases --check DIR [--family SUBSTRING] [--skip SUBSTRING] [--allow-open]\n"
               "       prove-cases --text-table DIR\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir, check_dir, table_dir, filter, skip;  // skip: leave out the families whose name contains it
  bool text = false, allow_open = false;
  int two_edge_max = 2;  // two-edge leaves with n <= this many side points (doc/proofs.md)
  int graded_max = 2;    // the graded 5.5.1* fill alone with n <= this many bottom points
  std::vector<int> banded;  // the banded 5.5.1* fill alone with these numbers of bottom points
  std::vector<int> merged;  // the merged 5.5.1* fill alone, the same
  int max_level = 12;
  std::size_t max_paths = 0;  // 0: each family's own limit, else Search_limits' default (paths per box before it is halved)
  double budget = 1e9;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--check" && i + 1 < argc) check_dir = argv[++i];
    else if (a == "--text-table" && i + 1 < argc) table_dir = argv[++i];
    else if (a == "--family" && i + 1 < argc) filter = argv[++i];
    else if (a == "--skip" && i + 1 < argc) skip = argv[++i];
    else if (a == "--text") text = true;
    else if (a == "--two-edge-max" && i + 1 < argc) two_edge_max = std::atoi(argv[++i]);
    else if (a == "--graded-max" && i + 1 < argc) graded_max = std::atoi(argv[++i]);
    else if (a == "--banded" && i + 1 < argc) banded.push_back(std::atoi(argv[++i]));
    else if (a == "--merged" && i + 1 < argc) merged.push_back(std::atoi(argv[++i]));
    else if (a == "--allow-open") allow_open = true;
    else if (a == "--budget" && i + 1 < argc) budget = std::atof(argv[++i]);
    else if (a == "--chart-budget" && i + 1 < argc) chart_budget() = std::atoi(argv[++i]);
    else if (a == "--max-level" && i + 1 < argc) max_level = std::atoi(argv[++i]);
    else if (a == "--max-paths" && i + 1 < argc) max_paths = std::size_t(std::atol(argv[++i]));
    else {
      usage();
      return 2;
    }
  }
  std::vector<Checked_family> fams = dispatcher_families();
  for (auto& f : two_edge_families(two_edge_max, graded_max)) fams.push_back(f);
  for (int n : banded) fams.push_back(banded_two_edge_family(n));
  for (int n : merged) fams.push_back(merged_two_edge_family(n));
  if (text || !check_dir.empty() || !table_dir.empty())
    for (auto& f : text_variant_families()) fams.push_back(f);
  if (!table_dir.empty()) {
    std::vector<std::string> problems;
    const auto counts = print_text_table(std::cout, stored_families(table_dir, fams), problems);
    for (const auto& [section, n] : counts)
      std::cerr << section << ": " << n.rows << " rows, " << n.held << " held, " << n.refuted << " refuted, " << n.open
                << " open, " << n.none << " no text construction, " << n.completed << " under-specified, completed, "
                << n.irrational << " irrational\n";
    for (const std::string& p : problems) std::cerr << "prove-cases --text-table: " << p << "\n";
    return problems.empty() ? 0 : 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  bool ok = true;

  // A family whose paths are delegated (verdict 'W', Family::delegates_to)
  // is proved only if the families it delegates to are proved (or re-checked)
  // in the same run.
  std::map<std::string, bool> passed;
  // failed(family): called for each family whose delegation does not hold
  auto delegation_ok = [&](const std::function<void(const std::string&)>& failed) {
    bool all = true;
    for (const Checked_family& cf : fams) {
      if (!passed.count(cf.fam.name) || cf.text_variant) continue;
      for (const std::string& to : cf.fam.delegates_to)
        if (!passed.count(to) || !passed[to]) {
          std::cout << cf.fam.name << ": its 'W' paths are delegated to " << to << ", which was "
                    << (passed.count(to) ? "not proved" : "not run (select it too)") << "\n";
          all = false;
          failed(cf.fam.name);
        }
    }
    return all;
  };

  if (!check_dir.empty()) {
    long boxes = 0, files = 0;
    for (const Checked_family& cf : fams) {
      if (!filter.empty() && cf.fam.name.find(filter) == std::string::npos) continue;
      if (!skip.empty() && cf.fam.name.find(skip) != std::string::npos) continue;
      std::ifstream in(check_dir + "/" + certificate_file_name(cf.fam.name));
      if (!in) {
        if (cf.text_variant) continue;  // text variants are optional
        std::cout << cf.fam.name << ": no certificate\n";
        ok = false;
        continue;
      }
      std::vector<std::string> lines;
      std::set<std::string> refuted;
      std::set<std::string> open;
      std::string line;
      bool fail = false;
      while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (line.rfind("refuted ", 0) == 0) {
          // refuted <x0> <x1> ... | <case>: re-confirm with the concrete code
          const auto bar = line.find(" | ");
          if (bar == std::string::npos) {
            std::cout << cf.fam.name << ": malformed line: " << line << "\n";
            fail = true;
            continue;
          }
          std::istringstream is(line.substr(8, bar - 8));
          const std::string name = line.substr(bar + 3);
          std::vector<Q> x(Poly::max_vars, Q(0));
          for (std::size_t i = 0; i < cf.fam.params.size(); ++i) {
            std::string v;
            is >> v;
            x[i] = Q(v);
            x[i].canonicalize();
          }
          const std::string why = cf.confirm(x);
          if (why.empty()) {
            std::cout << cf.fam.name << ": stored counterexample of " << name << " passes the concrete code\n";
            fail = true;
          }
          if (!cf.text_variant) fail = true;  // a dispatcher case must not be refuted
          refuted.insert(name);
          continue;
        }
        lines.push_back(line);
        // per path "name:codes"; U = not followed symbolically (open)
        std::istringstream parts(line.substr(line.find(" | ") + 3));
        std::string part;
        while (parts >> part)
          if (part.size() > 2 && part.compare(part.size() - 2, 2, ":U") == 0) open.insert(cf.fam.name);
      }
      if (!open.empty()) {
        std::cout << cf.fam.name << ": re-checked, but some boxes hold a path not followed symbolically (open)\n";
        if (!allow_open && !cf.text_variant) fail = true;
      }
      long open_boxes = 0;
      const std::string why = check_family(cf.fam, lines, refuted, &open_boxes);
      if (open_boxes) {
        std::cout << cf.fam.name << ": " << open_boxes << " open (undecided) boxes\n";
        if (!allow_open && !cf.text_variant) fail = true;
      }
      if (!why.empty()) {
        std::cout << cf.fam.name << ": " << why << "\n";
        fail = true;
      }
      if (fail && !cf.text_variant) ok = false;
      if (fail && cf.text_variant) ok = false;
      passed[cf.fam.name] = !fail;
      boxes += long(lines.size());
      ++files;
    }
    if (!delegation_ok([](const std::string&) {})) ok = false;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << (ok ? "certificates re-checked: " : "certificate check FAILED: ") << files << " families, " << boxes
              << " boxes, " << s << " s\n";
    return ok ? 0 : 1;
  }

  std::map<std::string, Summary> cases;
  std::map<std::string, std::set<std::string>> w_cases;  // family -> case names of its 'W' paths
  std::vector<std::string> order;
  Search_limits lim;
  lim.max_level = max_level;
  if (max_paths) lim.max_paths = max_paths, lim.family_max_paths = false;  // the flag overrides every family's own limit
  lim.seconds = budget;
  for (const Checked_family& cf : fams) {
    if (!filter.empty() && cf.fam.name.find(filter) == std::string::npos) continue;
      if (!skip.empty() && cf.fam.name.find(skip) != std::string::npos) continue;
    const Family_result r = prove_family(cf.fam, lim);
    {
      bool proved = r.complete;
      for (const auto& [name, rec] : r.cases) proved &= !rec.refuted;
      passed[cf.fam.name] = proved;
      for (const std::string& l : r.certificate) {
        std::istringstream parts(l.substr(l.find(" | ") + 3));
        std::string part;
        while (parts >> part)
          if (part.size() > 2 && part.compare(part.size() - 2, 2, ":W") == 0)
            w_cases[cf.fam.name].insert(part.substr(0, part.size() - 2));
      }
    }
    std::ofstream cert;
    if (!out_dir.empty()) {
      cert.open(out_dir + "/" + certificate_file_name(cf.fam.name));
      cert << "# prove-cases certificate: " << cf.fam.name << "\n# box: level index... | per path case:codes\n";
    }
    for (const auto& [name, rec] : r.cases) {
      if (!rec.boxes && !rec.undecided && !rec.refuted && rec.error.empty() && rec.unsupported.empty()) continue;
      if (!cases.count(name)) order.push_back(name);
      Summary& s = cases[name];
      s.text = cf.text_variant;
      s.boxes += rec.boxes;
      s.undecided += rec.undecided;
      if (!rec.unsupported.empty() || !rec.error.empty()) {
        s.open = true;
        if (s.detail.empty())
          s.detail = cf.fam.name + ": " + (rec.error.empty() ? "not followed symbolically: " + rec.unsupported
                                                             : "throws: " + rec.error);
      }
      if (rec.undecided) {
        s.open = true;
        if (s.detail.empty()) s.detail = cf.fam.name + ": " + std::to_string(rec.undecided) + " undecided boxes";
      }
      if (rec.refuted && !s.refuted) {
        const std::string concrete = cf.confirm(rec.counterexample);
        // a refutation counts only if the concrete code fails there too
        s.refuted = !concrete.empty();
        s.open |= concrete.empty();
        s.detail = cf.fam.name + " at " + point_string(cf.fam, rec.counterexample) + ": " + rec.why +
                   (concrete.empty() ? " [NOT confirmed by the concrete code]" : " [concrete code: " + concrete + "]");
        if (cert) {
          cert << "refuted";
          for (std::size_t i = 0; i < cf.fam.params.size(); ++i) cert << ' ' << rec.counterexample[i].get_str();
          cert << " | " << name << "\n";
        }
      }
    }
    if (cert)
      for (const auto& l : r.certificate) cert << l << "\n";
    std::cerr << cf.fam.name << ": " << r.boxes << " boxes" << (r.complete ? "" : " (incomplete)") << "\n";
  }
  // the cases of 'W' paths whose chart was not proved are open
  if (!delegation_ok([&](const std::string& fam) {
        for (const std::string& name : w_cases[fam]) {
          cases[name].open = true;
          if (cases[name].detail.empty()) cases[name].detail = fam + ": delegated to a chart family that was not proved";
        }
      }))
    ok = false;
  std::cout << "case | verdict | boxes | counterexample or gap\n";
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1 && text) std::cout << "-- text variants (the paper's literal constructions) --\n";
    for (const auto& name : order) {
      const Summary& s = cases[name];
      if (s.text != (pass == 1)) continue;
      const char* v = s.refuted ? "refuted" : (s.open ? "open" : "proved");
      std::cout << name << " | " << v << " | " << s.boxes << " | " << s.detail << "\n";
      if (!s.text && (s.refuted || s.open)) ok = false;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << (ok ? "every selectable case proved" : "NOT every selectable case proved") << " (" << s << " s)\n";
  return ok ? 0 : 1;
}
