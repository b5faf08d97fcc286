// Reads an exact OFF (.eoff, see write_off.h) or a standard OFF file; every
// number goes through the exact tokenizer, so decimals read as the rationals
// they denote. Only triangles are accepted as faces.
#ifndef NONOBTUSE_IO_READ_EOFF_H
#define NONOBTUSE_IO_READ_EOFF_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/io/exact_number.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace nonobtuse {

inline Exact_mesh_2 read_eoff(std::istream& is, const std::string& source) {
  std::vector<std::pair<std::string, std::size_t>> tokens;  // token, line
  std::string line;
  std::size_t ln = 0;
  while (std::getline(is, line)) {
    ++ln;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    std::string t;
    while (ls >> t) tokens.push_back({t, ln});
  }
  std::size_t k = 0;
  auto where = [&](std::size_t i) {
    return source + ":" + std::to_string(i < tokens.size() ? tokens[i].second : ln + 1);
  };
  auto next = [&](const std::string& what) -> const std::string& {
    if (k >= tokens.size()) throw Parse_error(where(k) + ": file ends before " + what);
    return tokens[k++].first;
  };
  auto integer = [&](const std::string& what) -> long {
    const std::string& t = next(what);
    const Rational r = parse_exact_number(t, where(k - 1), what);
    if (r.get_den() != 1 || r < 0) throw Parse_error(where(k - 1) + ": " + what + " must be a non-negative integer");
    return r.get_num().get_si();
  };
  if (next("the OFF header") != "OFF") throw Parse_error(where(0) + ": missing OFF header");
  const long nv = integer("the vertex count"), nf = integer("the face count");
  integer("the edge count");
  Exact_mesh_2 m;
  for (long i = 0; i < nv; ++i) {
    const std::string what = "vertex " + std::to_string(i);
    const Rational x = parse_exact_number(next(what), where(k - 1), "x of " + what);
    const Rational y = parse_exact_number(next(what), where(k - 1), "y of " + what);
    const Rational z = parse_exact_number(next(what), where(k - 1), "z of " + what);
    if (z != 0) throw Parse_error(where(k - 1) + ": " + what + " has z != 0: not a planar mesh");
    m.vertices.push_back({x, y});
  }
  for (long i = 0; i < nf; ++i) {
    const std::string what = "face " + std::to_string(i);
    if (integer(what) != 3) throw Parse_error(where(k - 1) + ": " + what + " is not a triangle");
    std::array<std::uint32_t, 3> f{};
    for (auto& v : f) {
      const long x = integer(what);
      if (x >= nv)
        throw Parse_error(where(k - 1) + ": " + what + " names vertex " + std::to_string(x) + " of " +
                          std::to_string(nv));
      v = std::uint32_t(x);
    }
    m.triangles.push_back(f);
  }
  return m;
}

inline Exact_mesh_2 read_eoff_file(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw Parse_error("cannot open " + path);
  return read_eoff(is, path);
}

}  // namespace nonobtuse

#endif
