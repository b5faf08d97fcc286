// Reader for WKT POLYGON and MULTIPOLYGON (OGC Simple Features, 2D only).
//
//   POLYGON ((x y, x y, ..., x y), (hole ring), ...)
//   MULTIPOLYGON (((outer), (hole), ...), ((outer), ...), ...)
//
// Keywords are case-insensitive and white space (newlines included) may
// appear between any two tokens. In each polygon the first ring is declared
// outer and the others holes. A WKT ring repeats its first point at the end;
// the repetition is required (an unclosed ring is a Domain_error) and dropped.
// Coordinates are read exactly (see exact_number.h). EMPTY, Z and M are
// refused: an empty domain cannot be meshed, and 3D or measured coordinates
// have no meaning for a planar domain.
#ifndef NONOBTUSE_IO_READ_WKT_H
#define NONOBTUSE_IO_READ_WKT_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/input/raw_domain.h>
#include <nonobtuse/io/exact_number.h>

#include <cstddef>
#include <exception>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace internal {

/// Recursive-descent WKT parser over the whole text; tokens are '(', ')',
/// ',' and words (maximal runs of anything else that is not white space).
class Wkt_parser {
 public:
  Wkt_parser(std::string text, const std::string& source) : text_(std::move(text)), source_(source) { advance(); }

  Raw_domain parse() {
    Raw_domain domain;
    domain.source = source_;
    if (kind_ == end) fail("no geometry (empty input)");
    const std::size_t keyword_line = line_;
    const std::string keyword = upper(word_);
    if (kind_ != word || (keyword != "POLYGON" && keyword != "MULTIPOLYGON")) {
      for (const char* base : {"POLYGON", "MULTIPOLYGON"})
        for (const char* suffix : {"Z", "M", "ZM"})
          if (keyword == std::string(base) + suffix) fail(quote() + ": Z and M coordinates are not supported");
      fail("expected POLYGON or MULTIPOLYGON, got " + quote());
    }
    advance();
    if (kind_ == word) {
      const std::string w = upper(word_);
      if (w == "Z" || w == "M" || w == "ZM") fail(keyword + " " + w + ": Z and M coordinates are not supported");
      if (w == "EMPTY")
        throw Domain_error(source_ + ":" + std::to_string(keyword_line) + ": " + keyword +
                           " EMPTY: the domain is empty");
    }
    if (keyword == "POLYGON") {
      polygon(domain, 1);
    } else {
      expect('(', "'(' after MULTIPOLYGON");
      for (std::size_t k = 1;; ++k) {
        polygon(domain, k);
        if (!separator("polygon")) break;
      }
    }
    if (kind_ != end) fail("unexpected " + quote() + " after the end of the geometry");
    return domain;
  }

 private:
  enum Kind { lparen, rparen, comma, word, end };

  static std::string upper(std::string s) {
    for (char& c : s)
      if (c >= 'a' && c <= 'z') c = char(c - 'a' + 'A');
    return s;
  }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

  void advance() {
    while (pos_ < text_.size() && is_space(text_[pos_])) line_ += (text_[pos_++] == '\n');
    word_.clear();
    if (pos_ == text_.size()) {
      kind_ = end;
      return;
    }
    const char c = text_[pos_];
    if (c == '(' || c == ')' || c == ',') {
      kind_ = c == '(' ? lparen : c == ')' ? rparen : comma;
      word_ = std::string(1, c);
      ++pos_;
      return;
    }
    kind_ = word;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '(' && text_[pos_] != ')' &&
           text_[pos_] != ',')
      word_ += text_[pos_++];
  }

  std::string where() const { return source_ + ":" + std::to_string(line_); }
  [[noreturn]] void fail(const std::string& message) const { throw Parse_error(where() + ": " + message); }
  std::string quote() const { return kind_ == end ? std::string("end of input") : quote_token(word_); }

  void expect(char c, const std::string& what) {
    const Kind k = c == '(' ? lparen : c == ')' ? rparen : comma;
    if (kind_ != k) fail("expected " + what + ", got " + quote());
    advance();
  }

  /// After an element of a list: true on ',' (another follows), false on ')'.
  bool separator(const std::string& element) {
    if (kind_ == comma) {
      advance();
      return true;
    }
    if (kind_ == rparen) {
      advance();
      return false;
    }
    fail("expected ',' or ')' after a " + element + ", got " + quote());
  }

  /// "((ring), (ring), ...)": ring 1 outer, later rings holes.
  void polygon(Raw_domain& domain, std::size_t polygon_number) {
    const std::string name = "polygon " + std::to_string(polygon_number);
    if (kind_ == word && upper(word_) == "EMPTY")
      throw Domain_error(where() + ": " + name + " is EMPTY: the domain would have an empty part");
    expect('(', "'(' opening " + name);
    for (std::size_t r = 1;; ++r) {
      domain.rings.push_back(ring(name + " ring " + std::to_string(r)));
      domain.rings.back().role = (r == 1) ? Raw_ring::Role::outer : Raw_ring::Role::hole;
      domain.rings.back().polygon = int(polygon_number);
      if (!separator("ring")) break;
    }
  }

  /// "(x y, x y, ...)" with the first point repeated at the end.
  Raw_ring ring(const std::string& name) {
    const std::size_t ring_line = line_;
    if (kind_ == word && upper(word_) == "EMPTY")
      throw Domain_error(where() + ": " + name + " is EMPTY: a ring needs at least 3 points");
    expect('(', "'(' opening " + name);
    Raw_ring result;
    for (std::size_t p = 1;; ++p) {
      const std::string point_name = name + " point " + std::to_string(p);
      result.labels.push_back(point_name + " (line " + std::to_string(line_) + ")");
      Rational_point pt;
      pt.x = coordinate("x of " + point_name);
      pt.y = coordinate("y of " + point_name);
      if (kind_ == word) fail(point_name + " has more than 2 coordinates: Z and M coordinates are not supported");
      result.points.push_back(pt);
      if (!separator("point")) break;
    }
    const std::size_t n = result.points.size();
    const std::string at = source_ + ":" + std::to_string(ring_line) + ": ";
    if (result.points.front() != result.points.back())
      throw Domain_error(at + "ring not closed: " + name + " ends at " + to_string(result.points.back()) +
                         ", not at its first point " + to_string(result.points.front()) +
                         " (a WKT ring repeats its first point at the end)");
    if (n < 4)
      throw Domain_error(at + name + " has " + std::to_string(n) +
                         " points; a closed WKT ring needs at least 4 (3 vertices and the repeated first point)");
    result.points.pop_back();
    result.labels.pop_back();
    return result;
  }

  Rational coordinate(const std::string& what) {
    if (kind_ != word) fail("expected a number for " + what + ", got " + quote());
    const Rational value = parse_exact_number(word_, where(), what);
    advance();
    return value;
  }

  std::string text_;
  std::string source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  Kind kind_ = end;
  std::string word_;
};

}  // namespace internal

/// Reads one WKT POLYGON or MULTIPOLYGON from `is`; `source` (a file name or
/// "<string>") starts every message, as "source:line: ...". Throws
/// Parse_error for unreadable text, unsupported Z/M or other geometry types,
/// and Domain_error for EMPTY, an unclosed ring or a ring of fewer than 3 points.
inline Raw_domain read_wkt(std::istream& is, const std::string& source) {
  std::string text;
  try {
    // The buffer iterators bypass the stream's error state: a failing read
    // (a directory, an I/O error) throws from the stream buffer itself.
    text.assign(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) { throw Parse_error(source + ": read error: " + e.what()); }
  if (is.bad()) throw Parse_error(source + ": read error");
  return internal::Wkt_parser(std::move(text), source).parse();
}

/// Opens `path` and reads it with read_wkt; Parse_error "cannot open PATH" if it cannot be opened.
inline Raw_domain read_wkt_file(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw Parse_error("cannot open " + path);
  if (std::filesystem::is_directory(path)) throw Parse_error("cannot open " + path + ": it is a directory");
  return read_wkt(is, path);
}

}  // namespace nonobtuse

#endif
