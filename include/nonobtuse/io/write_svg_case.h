// SVG picture of one leaf case in the paper's 2x2 frame (for the case atlas,
// doc/cases/): the quad, its triangles (right triangles tinted), the input
// edge(s) in red, required border points as dots, and the case name.
#ifndef NONOBTUSE_IO_WRITE_SVG_CASE_H
#define NONOBTUSE_IO_WRITE_SVG_CASE_H

#include <nonobtuse/internal/cases/canonical_leaf.h>

#include <ostream>
#include <string>
#include <vector>

namespace nonobtuse {

/// `edges`: input-edge pieces to draw in red; `dots`: required border points.
inline void write_svg_case(std::ostream& os, const internal::cases::Case_result& r,
                           const std::vector<std::pair<internal::cases::Point, internal::cases::Point>>& edges,
                           const std::vector<internal::cases::Point>& dots, const std::string& caption) {
  const double S = 150, M = 20;  // pixels per frame unit, margin
  auto X = [&](const internal::cases::Rational& x) { return M + internal::cases::to_double(x) * S; };
  auto Y = [&](const internal::cases::Rational& y) { return M + (2 - internal::cases::to_double(y)) * S; };
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << 2 * S + 2 * M << "\" height=\"" << 2 * S + 2 * M + 52
     << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << "<rect x=\"" << M << "\" y=\"" << M << "\" width=\"" << 2 * S << "\" height=\"" << 2 * S
     << "\" fill=\"#f4f4f4\" stroke=\"#888\" stroke-width=\"1\"/>\n";
  for (const auto& t : r.triangles) {
    int rights = 0;
    internal::check_triangle(t, &rights);
    os << "<polygon points=\"";
    for (const auto& v : t.v) os << X(v.x) << ',' << Y(v.y) << ' ';
    os << "\" fill=\"" << (rights ? "#cfe2f3" : "#eef5fb") << "\" stroke=\"#333\" stroke-width=\"0.8\"/>\n";
  }
  for (const auto& e : edges)
    os << "<line x1=\"" << X(e.first.x) << "\" y1=\"" << Y(e.first.y) << "\" x2=\"" << X(e.second.x) << "\" y2=\""
       << Y(e.second.y) << "\" stroke=\"#c0392b\" stroke-width=\"2.2\"/>\n";
  for (const auto& d : dots)
    os << "<circle cx=\"" << X(d.x) << "\" cy=\"" << Y(d.y) << "\" r=\"3\" fill=\"#1f3a93\"/>\n";
  // Caption: one line per "   "-separated part.
  double y = 2 * S + 2 * M + 12;
  std::size_t from = 0;
  for (;;) {
    const std::size_t to = caption.find("   ", from);
    os << "<text x=\"" << M << "\" y=\"" << y << "\" font-family=\"sans-serif\" font-size=\"11\">"
       << caption.substr(from, to == std::string::npos ? std::string::npos : to - from) << "</text>\n";
    if (to == std::string::npos) break;
    from = to + 3;
    y += 14;
  }
  os << "</svg>\n";
}

}  // namespace nonobtuse

#endif
