// The certificates prove-cases writes (doc/proofs.md): their file names, and
// what a stored certificate says about each case without re-checking it
// (re-checking is `prove-cases --check`, which CI runs on the same files).
#ifndef NONOBTUSE_INTERNAL_PROOF_STORED_CERTIFICATES_H
#define NONOBTUSE_INTERNAL_PROOF_STORED_CERTIFICATES_H

#include <nonobtuse/internal/proof/polynomial.h>

#include <cctype>
#include <cstddef>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {
namespace proof {

/// The certificate file of a family: its name with every character but
/// letters, digits, '.' and '-' replaced by '_', plus ".cert".
inline std::string certificate_file_name(const std::string& family) {
  std::string s;
  for (char c : family) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return s + ".cert";
}

/// What a certificate says about one case: it occurs in some box; some path
/// of it is open there (a '?' or 'U' verdict); it is refuted (and where).
struct Stored_case {
  bool open = false;
  bool refuted = false;
  std::vector<Q> counterexample;  ///< the family's parameters, in order
};

/// Reads the cases of the certificate at `path` into `out` (case name ->
/// what the certificate says). Box lines are "level i j ... | name:codes
/// name:codes ..." (a name may hold spaces, never ':'; codes never hold a
/// space); refutations "refuted x0 x1 ... | name". False if there is no file.
inline bool read_stored_cases(const std::string& path, std::size_t params, std::map<std::string, Stored_case>& out) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto bar = line.find(" | ");
    if (bar == std::string::npos) continue;
    const std::string rest = line.substr(bar + 3);
    if (line.rfind("refuted ", 0) == 0) {
      Stored_case& c = out[rest];
      c.refuted = true;
      std::istringstream is(line.substr(8, bar - 8));
      c.counterexample.assign(params, Q(0));
      for (std::size_t i = 0; i < params; ++i) {
        std::string v;
        is >> v;
        c.counterexample[i] = Q(v);
        c.counterexample[i].canonicalize();
      }
      continue;
    }
    // "name:codes name:codes": between two colons, the codes end at the first space.
    std::string name;
    std::size_t from = 0;
    for (std::size_t colon = rest.find(':'); colon != std::string::npos; colon = rest.find(':', from)) {
      const std::string piece = rest.substr(from, colon - from);
      if (name.empty()) {
        name = piece;
      } else {
        const auto space = piece.find(' ');
        const std::string codes = piece.substr(0, space);
        Stored_case& c = out[name];
        if (codes.find_first_of("?U") != std::string::npos) c.open = true;
        name = space == std::string::npos ? std::string() : piece.substr(space + 1);
      }
      from = colon + 1;
    }
    if (!name.empty()) {
      const std::string codes = rest.substr(from);
      Stored_case& c = out[name];
      if (codes.find_first_of("?U") != std::string::npos) c.open = true;
    }
  }
  return true;
}

}  // namespace proof
}  // namespace internal
}  // namespace nonobtuse

#endif
