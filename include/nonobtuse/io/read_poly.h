// Reader for Triangle's .poly format, restricted to polygonal domains.
//
// Triangle's .poly describes a general PSLG; the mesher needs closed rings, so
// the segments are walked into rings and anything else (vertices of degree
// other than 2, isolated vertices, repeated segments) is refused with the
// vertex or segment that makes the file a PSLG. Coordinates are read exactly
// (see exact_number.h). Layout, as in Triangle:
//   nvertices [dim [nattributes [nmarkers]]]      dim must be 2
//   id x y [attributes...] [marker]               nvertices lines
//   nsegments [nmarkers]
//   id a b [marker]                               nsegments lines
//   nholes
//   id x y                                        nholes lines
//   [regional attributes: ignored]
// '#' starts a comment anywhere on a line. Ids are 0- or 1-based (the first
// vertex id decides) and consecutive, for vertices, segments and holes alike.
#ifndef NONOBTUSE_IO_READ_POLY_H
#define NONOBTUSE_IO_READ_POLY_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/input/raw_domain.h>
#include <nonobtuse/io/exact_number.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {

/// Splits a .poly stream into records: non-blank lines with comments removed.
class Poly_record_reader {
 public:
  Poly_record_reader(std::istream& is, const std::string& source) : is_(is), source_(source) {}

  /// Advances to the next record; false at end of input.
  bool next() {
    while (std::getline(is_, text_)) {
      ++line_;
      tokens_.clear();
      const std::string_view s(text_.data(), std::min(text_.find('#'), text_.size()));
      std::size_t i = 0;
      while (true) {
        while (i < s.size() && is_space(s[i])) ++i;
        if (i == s.size()) break;
        const std::size_t begin = i;
        while (i < s.size() && !is_space(s[i])) ++i;
        tokens_.push_back(s.substr(begin, i - begin));
      }
      if (!tokens_.empty()) return true;
    }
    if (is_.bad()) throw Parse_error(source_ + ": read error after line " + std::to_string(line_));
    return false;
  }

  /// A field's name for messages, `what`: a string, or a callable that makes one. Records are
  /// read by the thousand and almost never fail, so their names are made only for a message.
  template <class What>
  static std::string text_of(const What& what) {
    if constexpr (std::is_invocable_v<const What&>) return what();
    else return std::string(what);
  }

  /// Reads the next record or fails naming what was expected.
  template <class What>
  void expect(const What& what) {
    // An empty file still reports line 1: editors count lines from 1.
    if (!next())
      throw Parse_error(source_ + ":" + std::to_string(std::max<std::size_t>(line_, 1)) +
                        ": unexpected end of file, expected " + text_of(what));
  }

  std::size_t size() const { return tokens_.size(); }
  std::string_view token(std::size_t k) const { return tokens_[k]; }
  std::size_t line() const { return line_; }
  std::string where() const { return source_ + ":" + std::to_string(line_); }
  [[noreturn]] void fail(const std::string& message) const { throw Parse_error(where() + ": " + message); }

  /// Requires between `min` and `max` fields on the current record.
  template <class What>
  void require_fields(std::size_t min, std::size_t max, const What& what) const {
    if (size() < min || size() > max)
      fail(text_of(what) + ": " + std::to_string(size()) + " fields, expected " +
           (min == max ? std::to_string(min) : std::to_string(min) + " to " + std::to_string(max)));
  }

  template <class What>
  Rational number(std::size_t k, const What& what) const {
    Rational value;
    if (parse_exact_number_impl(tokens_[k], value).empty()) return value;
    return parse_exact_number(tokens_[k], where(), text_of(what));  // throws, naming the field
  }

  /// An integer field (id, count, marker), |value| < 10^10.
  template <class What>
  long integer(std::size_t k, const What& what) const {
    if (const std::optional<long> small = small_integer(tokens_[k])) return *small;
    const std::string text = to_string(number(k, what));
    if (text.find('/') != std::string::npos)
      fail("\"" + std::string(tokens_[k]) + "\" for " + text_of(what) + " is not an integer");
    if (text.size() > 10 + (text[0] == '-'))
      fail("\"" + std::string(tokens_[k]) + "\" for " + text_of(what) + " is too large");
    return std::stol(text);
  }

  template <class What>
  long count(std::size_t k, const What& what) const {
    const long c = integer(k, what);
    if (c < 0) fail(text_of(what) + " is negative");
    return c;
  }

 private:
  /// "[+-]digits" below 10^10 in magnitude, the common case of integer(), read
  /// without GMP; nullopt for anything else (the exact path reads or refuses it).
  static std::optional<long> small_integer(std::string_view t) {
    std::size_t i = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? 1 : 0;
    if (i == t.size() || t.size() - i > 18) return std::nullopt;
    long v = 0;
    for (std::size_t j = i; j < t.size(); ++j) {
      if (!is_ascii_digit(t[j])) return std::nullopt;
      v = v * 10 + (t[j] - '0');
    }
    if (v >= 10000000000L) return std::nullopt;
    return t[0] == '-' ? -v : v;
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

  std::istream& is_;
  std::string source_;
  std::string text_;
  std::vector<std::string_view> tokens_;
  std::size_t line_ = 0;
};

struct Poly_segment {
  std::size_t a, b;  // 0-based vertex indices
  std::size_t line;
};

/// "lines 30, 31 and 45" for the segments incident to a vertex.
inline std::string segment_lines(const std::vector<std::size_t>& incident, const std::vector<Poly_segment>& segments) {
  std::string s = incident.size() == 1 ? "line " : "lines ";
  for (std::size_t k = 0; k < incident.size(); ++k) {
    if (k > 0) s += (k + 1 == incident.size()) ? " and " : ", ";
    s += std::to_string(segments[incident[k]].line);
  }
  return s;
}

}  // namespace internal

/// Reads a Triangle .poly polygonal domain from `is`; `source_name` (a file
/// name or "<string>") starts every message, as "source:line: ...".
/// Throws Parse_error for unreadable text and Domain_error for a file that is
/// a general PSLG rather than a set of closed rings. Rings come out in order
/// of their smallest vertex id, each starting there and following the first
/// of its two segments in file order; Raw_ring::role is unknown.
inline Raw_domain read_poly(std::istream& is, const std::string& source_name) {
  internal::Poly_record_reader in(is, source_name);
  Raw_domain domain;
  domain.source = source_name;
  domain.hole_points_mark_holes = true;  // Triangle semantics

  in.expect("the vertex header \"nvertices dim nattributes nmarkers\"");
  in.require_fields(1, 4, "vertex header");
  const long nvertices = in.count(0, "the vertex count");
  if (nvertices == 0) in.fail("vertex count 0 (vertices in a separate .node file) is not supported");
  if (in.size() > 1 && in.integer(1, "the dimension") != 2) in.fail("dimension must be 2");
  const long nattributes = in.size() > 2 ? in.count(2, "the attribute count") : 0;
  const long nmarkers = in.size() > 3 ? in.count(3, "the boundary marker count") : 0;
  if (nmarkers > 1) in.fail("boundary marker count must be 0 or 1");

  std::vector<Rational_point> points;
  // Rational_point's move may throw (mpq_init allocates), so a growing vector copies every rational:
  // reserve, within reason for a header that may lie.
  points.reserve(std::size_t(std::min(nvertices, 1L << 20)));
  std::vector<std::size_t> vertex_lines;
  long base = 0;
  for (long i = 0; i < nvertices; ++i) {
    const auto name = [&] { return i == 0 ? std::string("the first vertex") : "vertex " + std::to_string(base + i); };
    in.expect([&] { return name() + " of " + std::to_string(nvertices); });
    in.require_fields(3, 3 + std::size_t(nattributes + nmarkers), name);
    const long id = in.integer(0, "the vertex id");
    if (i == 0) {
      if (id != 0 && id != 1) in.fail("first vertex id is " + std::to_string(id) + ", expected 0 or 1");
      base = id;
    } else if (id != base + i) {
      in.fail("vertex id " + std::to_string(id) + ", expected " + std::to_string(base + i) +
              " (ids must be consecutive)");
    }
    const auto of_vertex = [&](const char* field) {
      return [=] { return field + (" of vertex " + std::to_string(id)); };
    };
    points.push_back({in.number(1, of_vertex("x")), in.number(2, of_vertex("y"))});
    for (std::size_t k = 3; k < in.size(); ++k) {
      if (k < 3 + std::size_t(nattributes)) in.number(k, of_vertex("attribute"));  // validated, unused
      else in.integer(k, of_vertex("boundary marker"));
    }
    vertex_lines.push_back(in.line());
  }

  in.expect("the segment header \"nsegments nmarkers\"");
  in.require_fields(1, 2, "segment header");
  const long nsegments = in.count(0, "the segment count");
  const long nsegment_markers = in.size() > 1 ? in.count(1, "the segment marker count") : 0;
  if (nsegment_markers > 1) in.fail("segment marker count must be 0 or 1");
  std::vector<internal::Poly_segment> segments;
  for (long i = 0; i < nsegments; ++i) {
    const auto name = [&] { return "segment " + std::to_string(base + i); };
    in.expect([&] { return name() + " of " + std::to_string(nsegments); });
    in.require_fields(3, 3 + std::size_t(nsegment_markers), name);
    const long id = in.integer(0, "the segment id");
    if (id != base + i)
      in.fail("segment id " + std::to_string(id) + ", expected " + std::to_string(base + i) +
              " (ids must be consecutive)");
    std::size_t ends[2];
    for (int e = 0; e < 2; ++e) {
      const long v = in.integer(1 + e, [&] { return "an endpoint of " + name(); });
      if (v < base || v >= base + nvertices)
        in.fail(name() + " refers to vertex " + std::to_string(v) + ", but vertex ids run from " + std::to_string(base) +
                " to " + std::to_string(base + nvertices - 1));
      ends[e] = std::size_t(v - base);
    }
    if (in.size() > 3) in.integer(3, [&] { return "boundary marker of " + name(); });
    segments.push_back({ends[0], ends[1], in.line()});
  }

  in.expect("the hole count");
  in.require_fields(1, 1, "hole header");
  const long nholes = in.count(0, "the hole count");
  for (long i = 0; i < nholes; ++i) {
    const std::string name = "hole " + std::to_string(base + i);
    in.expect(name + " of " + std::to_string(nholes));
    in.require_fields(3, 3, name);
    if (in.integer(0, "the hole id") != base + i)
      in.fail("hole id " + std::string(in.token(0)) + ", expected " + std::to_string(base + i) +
              " (ids must be consecutive)");
    domain.hole_points.push_back({in.number(1, "x of " + name), in.number(2, "y of " + name)});
  }
  // Regional attributes (if any) follow; they mean nothing for a polygonal domain.

  // Topology: a polygonal domain is a disjoint union of simple cycles.
  const auto fail_at = [&](std::size_t line, const std::string& message) -> void {
    throw Domain_error(source_name + ":" + std::to_string(line) + ": " + message);
  };
  const auto vertex_name = [&](std::size_t v) { return "vertex " + std::to_string(long(v) + base); };
  const std::string pslg = ": the file is a general PSLG, not a polygonal domain";
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> seen;
  std::vector<std::vector<std::size_t>> incident(points.size());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const internal::Poly_segment& seg = segments[s];
    const auto name = [&] { return "segment " + std::to_string(long(s) + base); };
    if (seg.a == seg.b)
      fail_at(seg.line, "zero-length segment: " + name() + " joins " + vertex_name(seg.a) + " to itself");
    const auto inserted = seen.emplace(std::minmax(seg.a, seg.b), s);
    if (!inserted.second)
      fail_at(seg.line, "duplicate segment: " + name() + " joins " + vertex_name(seg.a) + " and " + vertex_name(seg.b) +
                            " like segment " + std::to_string(long(inserted.first->second) + base) + " (line " +
                            std::to_string(segments[inserted.first->second].line) + ")");
    incident[seg.a].push_back(s);
    incident[seg.b].push_back(s);
  }
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (incident[v].empty())
      fail_at(vertex_lines[v], vertex_name(v) + " is not on any segment" + pslg + " (which has no free points)");
    if (incident[v].size() != 2)
      fail_at(vertex_lines[v], vertex_name(v) + " has " + std::to_string(incident[v].size()) +
                                   (incident[v].size() == 1 ? " segment (" : " segments (") +
                                   internal::segment_lines(incident[v], segments) + ")" + pslg);
  }

  // Walk each cycle; every vertex has degree 2, so each walk returns to its start.
  std::vector<bool> visited(points.size(), false);
  for (std::size_t start = 0; start < points.size(); ++start) {
    if (visited[start]) continue;
    std::vector<std::size_t> cycle;
    std::size_t v = start, via = incident[start][0];  // the segment first in the file
    do {
      visited[v] = true;
      cycle.push_back(v);
      const internal::Poly_segment& seg = segments[via];
      v = (seg.a == v) ? seg.b : seg.a;
      via = (incident[v][0] == via) ? incident[v][1] : incident[v][0];
    } while (v != start);
    Raw_ring ring;
    ring.points.reserve(cycle.size());
    ring.labels.reserve(cycle.size());
    for (const std::size_t u : cycle) {
      ring.points.push_back(std::move(points[u]));  // each vertex is on one ring
      ring.labels.push_back(vertex_name(u) + " (line " + std::to_string(vertex_lines[u]) + ")");
    }
    domain.rings.push_back(std::move(ring));
  }
  return domain;
}

/// Opens `path` and reads it with read_poly; Parse_error "cannot open PATH" if it cannot be opened.
inline Raw_domain read_poly_file(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw Parse_error("cannot open " + path);
  if (std::filesystem::is_directory(path)) throw Parse_error("cannot open " + path + ": it is a directory");
  return read_poly(is, path);
}

}  // namespace nonobtuse

#endif
