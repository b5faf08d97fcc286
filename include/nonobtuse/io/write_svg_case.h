// SVG picture of one leaf case in the paper's 2x2 frame (for the case atlas,
// doc/cases/): the quad, its triangles (right triangles tinted), the input
// edge(s) in red, required border points as dots, and the case name; a
// triangle that fails the exact check in red, its obtuse angle ringed.
#ifndef NONOBTUSE_IO_WRITE_SVG_CASE_H
#define NONOBTUSE_IO_WRITE_SVG_CASE_H

#include <nonobtuse/internal/cases/canonical_leaf.h>

#include <ostream>
#include <string>
#include <vector>

namespace nonobtuse {

/// Text for an SVG element: '<', '>' and '&' escaped (captions carry inequalities).
inline std::string svg_text(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

/// `edges`: input-edge pieces to draw in red; `dots`: required border points.
inline void write_svg_case(std::ostream& os, const internal::cases::Case_result& r,
                           const std::vector<std::pair<internal::cases::Point, internal::cases::Point>>& edges,
                           const std::vector<internal::cases::Point>& dots, const std::string& caption) {
  const double S = 150, M = 20;  // pixels per frame unit, margin
  // Caption: one line per "   "-separated part, long parts wrapped at a space.
  std::vector<std::string> lines;
  for (std::size_t from = 0;;) {
    const std::size_t to = caption.find("   ", from);
    std::string part = caption.substr(from, to == std::string::npos ? std::string::npos : to - from);
    while (part.size() > 54) {
      std::size_t cut = part.rfind(' ', 54);
      if (cut == std::string::npos || cut == 0) cut = 54;
      lines.push_back(part.substr(0, cut));
      part = part.substr(cut + (part[cut] == ' ' ? 1 : 0));
    }
    lines.push_back(part);
    if (to == std::string::npos) break;
    from = to + 3;
  }
  const double caption_height = 52 + 14.0 * double(lines.size() > 3 ? lines.size() - 3 : 0);
  auto X = [&](const internal::cases::Rational& x) { return M + internal::cases::to_double(x) * S; };
  auto Y = [&](const internal::cases::Rational& y) { return M + (2 - internal::cases::to_double(y)) * S; };
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << 2 * S + 2 * M << "\" height=\"" << 2 * S + 2 * M + caption_height
     << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << "<rect x=\"" << M << "\" y=\"" << M << "\" width=\"" << 2 * S << "\" height=\"" << 2 * S
     << "\" fill=\"#f4f4f4\" stroke=\"#888\" stroke-width=\"1\"/>\n";
  // A triangle that fails the exact check (the failure atlas draws the text's
  // constructions on their counterexamples) is drawn red; an obtuse one gets a
  // ring at its obtuse vertex, a flat or clockwise one a dashed outline.
  std::vector<internal::cases::Point> obtuse_vertices;
  for (const auto& t : r.triangles) {
    int rights = 0;
    const internal::Triangle_verdict v = internal::check_triangle(t, &rights);
    const char* fill = v != internal::Triangle_verdict::ok ? "#f5b7b1" : rights ? "#cfe2f3" : "#eef5fb";
    os << "<polygon points=\"";
    for (const auto& q : t.v) os << X(q.x) << ',' << Y(q.y) << ' ';
    os << "\" fill=\"" << fill << "\" stroke=\"" << (v == internal::Triangle_verdict::ok ? "#333" : "#c0392b")
       << "\" stroke-width=\"" << (v == internal::Triangle_verdict::ok ? "0.8" : "1.6") << "\""
       << (v == internal::Triangle_verdict::not_ccw ? " stroke-dasharray=\"4 2\"" : "") << "/>\n";
    if (v == internal::Triangle_verdict::obtuse)
      for (int i = 0; i < 3; ++i) {
        const internal::cases::Point &a = t.v[i], &b = t.v[(i + 1) % 3], &c = t.v[(i + 2) % 3];
        if ((b.x - a.x) * (c.x - a.x) + (b.y - a.y) * (c.y - a.y) < 0) obtuse_vertices.push_back(a);
      }
  }
  for (const auto& a : obtuse_vertices)
    os << "<circle cx=\"" << X(a.x) << "\" cy=\"" << Y(a.y)
       << "\" r=\"8\" fill=\"none\" stroke=\"#c0392b\" stroke-width=\"2\"/>\n";
  for (const auto& e : edges)
    os << "<line x1=\"" << X(e.first.x) << "\" y1=\"" << Y(e.first.y) << "\" x2=\"" << X(e.second.x) << "\" y2=\""
       << Y(e.second.y) << "\" stroke=\"#c0392b\" stroke-width=\"2.2\"/>\n";
  for (const auto& d : dots)
    os << "<circle cx=\"" << X(d.x) << "\" cy=\"" << Y(d.y) << "\" r=\"3\" fill=\"#1f3a93\"/>\n";
  double y = 2 * S + 2 * M + 12;
  for (const std::string& line : lines) {
    os << "<text x=\"" << M << "\" y=\"" << y << "\" font-family=\"sans-serif\" font-size=\"11\">" << svg_text(line)
       << "</text>\n";
    y += 14;
  }
  os << "</svg>\n";
}

}  // namespace nonobtuse

#endif
