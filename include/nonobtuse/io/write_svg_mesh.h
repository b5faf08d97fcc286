// SVG picture of a mesh: triangles (right triangles tinted), the domain
// boundary emphasised on top. Coordinates are rounded for drawing only.
#ifndef NONOBTUSE_IO_WRITE_SVG_MESH_H
#define NONOBTUSE_IO_WRITE_SVG_MESH_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/geometry/exact_triangle.h>

#include <algorithm>
#include <ostream>
#include <vector>

namespace nonobtuse {

inline void write_svg(std::ostream& os, const Exact_mesh_2& m, const std::vector<std::vector<Rational_point>>& rings,
                      double width = 1000) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  std::vector<std::pair<double, double>> p;
  for (const auto& v : m.vertices) {
    p.push_back({CGAL::to_double(v.x), CGAL::to_double(v.y)});
    x0 = std::min(x0, p.back().first);
    x1 = std::max(x1, p.back().first);
    y0 = std::min(y0, p.back().second);
    y1 = std::max(y1, p.back().second);
  }
  if (p.empty()) x0 = y0 = 0, x1 = y1 = 1;
  const double ext = std::max(x1 - x0, y1 - y0) > 0 ? std::max(x1 - x0, y1 - y0) : 1;
  const double s = width / ext, mg = 10, h = (y1 - y0) * s;
  auto X = [&](double x) { return mg + (x - x0) * s; };
  auto Y = [&](double y) { return mg + h - (y - y0) * s; };
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width + 2 * mg << "\" height=\"" << h + 2 * mg + 30
     << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g stroke=\"#555\" stroke-width=\"0.4\" "
        "stroke-linejoin=\"round\">\n";
  std::size_t rights = 0;
  for (const auto& f : m.triangles) {
    const Exact_triangle t{{m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]}};
    int r = 0;
    internal::check_triangle(t, &r);
    rights += r > 0;
    os << "<polygon points=\"";
    for (int i = 0; i < 3; ++i) os << X(p[f[std::size_t(i)]].first) << ',' << Y(p[f[std::size_t(i)]].second) << ' ';
    os << "\" fill=\"" << (r > 0 ? "#dbe9f6" : "#f3f7fb") << "\"/>\n";
  }
  os << "</g>\n<g stroke=\"#c0392b\" stroke-width=\"1.6\" fill=\"none\">\n";
  for (const auto& ring : rings) {
    os << "<polygon points=\"";
    for (const auto& v : ring) os << X(CGAL::to_double(v.x)) << ',' << Y(CGAL::to_double(v.y)) << ' ';
    os << "\"/>\n";
  }
  os << "</g>\n<text x=\"" << mg << "\" y=\"" << h + 2 * mg + 20 << "\" font-family=\"sans-serif\" font-size=\"14\">"
     << m.vertices.size() << " vertices, " << m.triangles.size() << " triangles (" << rights
     << " right, darker), no angle above 90 degrees</text>\n</svg>\n";
}

}  // namespace nonobtuse

#endif
