// Writer for Triangle's .poly format with exact coordinates.
//
// Coordinates are written as `os << Rational` prints them, "p" or "p/q", so
// nothing is rounded; read_poly (through exact_number.h) reads them back
// exactly. Triangle itself would read "p/q" as p only, so a file with
// non-integer coordinates is for our reader, not for Triangle.
#ifndef NONOBTUSE_IO_WRITE_POLY_H
#define NONOBTUSE_IO_WRITE_POLY_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/input/rational.h>

#include <cstddef>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace nonobtuse {
namespace internal {

inline void write_poly_body(std::ostream& os, const std::vector<std::vector<Rational_point>>& rings,
                            const std::vector<Rational_point>& hole_points,
                            const std::vector<std::string>& comment_lines) {
  // Triangle reads vertex count 0 as "vertices in a .node file", so an
  // empty domain would not read back as empty.
  if (rings.empty()) throw Domain_error("write_poly: no rings to write");
  std::size_t nvertices = 0;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (rings[r].size() < 3)
      throw Domain_error("write_poly: ring " + std::to_string(r + 1) + " has " + std::to_string(rings[r].size()) +
                         " points; a ring needs at least 3");
    nvertices += rings[r].size();
  }

  for (const std::string& comment : comment_lines) {
    std::size_t begin = 0;
    while (true) {
      const std::size_t end = comment.find('\n', begin);
      os << "# " << comment.substr(begin, end == std::string::npos ? std::string::npos : end - begin) << '\n';
      if (end == std::string::npos) break;
      begin = end + 1;
    }
  }

  os << nvertices << " 2 0 0\n";
  std::size_t id = 1;
  for (const std::vector<Rational_point>& ring : rings)
    for (const Rational_point& p : ring) os << id++ << ' ' << p.x << ' ' << p.y << '\n';

  // Segment k of a ring joins its point k to point k+1 (the last closes the
  // ring), so the reader's walk, from the smallest id along the first
  // segment in the file, retraces the ring in the written order.
  os << nvertices << " 0\n";
  std::size_t first = 1;
  id = 1;
  for (const std::vector<Rational_point>& ring : rings) {
    for (std::size_t k = 0; k < ring.size(); ++k, ++id)
      os << id << ' ' << first + k << ' ' << first + (k + 1) % ring.size() << '\n';
    first += ring.size();
  }

  os << hole_points.size() << '\n';
  for (std::size_t h = 0; h < hole_points.size(); ++h)
    os << h + 1 << ' ' << hole_points[h].x << ' ' << hole_points[h].y << '\n';
}

}  // namespace internal

/// Writes `rings` (closed, last point not repeated, at least 3 points each)
/// and `hole_points` as a .poly: the comment lines first, each prefixed by
/// "# " (a line holding '\n' becomes several comment lines), then 1-based
/// vertices ring after ring, one closed chain of segments per ring, and the
/// holes. Throws Domain_error for no rings or a ring of fewer than 3 points,
/// which no reader could recover. read_poly of the output gives `rings` back
/// in the same order, each starting at the same point.
inline void write_poly(std::ostream& os, const std::vector<std::vector<Rational_point>>& rings,
                       const std::vector<Rational_point>& hole_points, const std::vector<std::string>& comment_lines) {
  // Format into a fresh stream: flags the caller left on `os` (hex,
  // showpos, ...) would otherwise change the numbers.
  std::ostringstream out;
  internal::write_poly_body(out, rings, hole_points, comment_lines);
  os << out.str();
}

}  // namespace nonobtuse

#endif
