// SVG picture of the domain over its quadtree: leaves coloured by class
// (interior, exterior, and the boundary kinds), domain boundary on top.
// Coordinates are rounded to doubles for drawing only.
#ifndef NONOBTUSE_IO_WRITE_SVG_QUADTREE_H
#define NONOBTUSE_IO_WRITE_SVG_QUADTREE_H

#include <nonobtuse/Quadtree_2.h>

#include <ostream>

namespace nonobtuse {

struct Svg_quadtree_options {
  double width = 1000;  ///< pixels for the root square's side
  bool draw_exterior = true;
};

inline const char* svg_fill(const Quad_node& q) {
  switch (q.cls) {
    case Quad_class::interior:
      return "#cfe8cf";
    case Quad_class::exterior:
      return "#eeeeee";
    default:
      break;
  }
  switch (q.kind) {
    case Boundary_kind::one_edge:
      return "#fde9a9";
    case Boundary_kind::separate_edges:
      return "#f9c98f";
    default:
      return "#f4a0a0";
  }
}

inline void write_svg(std::ostream& os, const Quadtree_2& qt, const Svg_quadtree_options& opt = {}) {
  const double W = opt.width, m = 10;
  const double scale = W / double(grid_size);
  auto X = [&](double gx) { return m + gx * scale; };
  auto Y = [&](double gy) { return m + W - gy * scale; };
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W + 2 * m << "\" height=\"" << W + 2 * m + 40
     << "\" viewBox=\"0 0 " << W + 2 * m << ' ' << W + 2 * m + 40 << "\">\n";
  os << "<rect x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << "<g stroke=\"#666\" stroke-width=\"0.3\">\n";
  for (std::int32_t n : qt.leaves()) {
    const Quad_node& q = qt.node(n);
    if (!opt.draw_exterior && q.cls == Quad_class::exterior) continue;
    const Cell& c = q.cell();
    os << "<rect x=\"" << X(double(c.xmin())) << "\" y=\"" << Y(double(c.ymax())) << "\" width=\""
       << double(c.size()) * scale << "\" height=\"" << double(c.size()) * scale << "\" fill=\"" << svg_fill(q)
       << "\"/>\n";
  }
  os << "</g>\n<g stroke=\"#1f3a93\" stroke-width=\"1.6\" stroke-linecap=\"round\" fill=\"none\">\n";
  for (const Grid_edge& e : qt.domain().edges)
    os << "<line x1=\"" << X(double(e.source.x)) << "\" y1=\"" << Y(double(e.source.y)) << "\" x2=\""
       << X(double(e.target.x)) << "\" y2=\"" << Y(double(e.target.y)) << "\"/>\n";
  os << "</g>\n";
  const Quadtree_statistics& s = qt.statistics();
  os << "<text x=\"" << m << "\" y=\"" << W + 2 * m + 25 << "\" font-family=\"sans-serif\" font-size=\"14\">"
     << s.leaves << " leaves, depth " << s.max_depth << ": interior " << s.interior << " (green), exterior "
     << s.exterior << " (grey), one-edge " << s.one_edge << " (yellow), separate-edges " << s.separate_edges
     << " (orange), two-edge " << s.two_edge << " (red)</text>\n";
  os << "</svg>\n";
}

}  // namespace nonobtuse

#endif
