// SVG map of a case family's parameter region: which leaf case the
// dispatcher selects at each sample of the parameters (for instance the chord
// endpoints' positions on the sides), one panel per set of required midpoints,
// with the text's thresholds drawn over it as dashed lines. The caller decides
// every cell exactly (case-atlas runs the dispatcher on exact dyadic samples);
// this file only draws.
#ifndef NONOBTUSE_IO_WRITE_SVG_CASE_MAP_H
#define NONOBTUSE_IO_WRITE_SVG_CASE_MAP_H

#include <nonobtuse/io/write_svg_case.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace nonobtuse {

/// n x n cells, row-major, row 0 at the bottom of the parameter range; an
/// empty name is a sample outside the family (drawn blank).
struct Case_map_panel {
  std::string title;
  int n = 0;
  std::vector<std::string> cell;
};

/// A line in parameter units drawn over every panel (a threshold of the text).
struct Case_map_line {
  std::array<double, 4> from_to;  ///< x0, y0, x1, y1
  std::string label;
};

/// `range` = {x_min, x_max, y_min, y_max} of the parameters.
inline void write_svg_case_maps(std::ostream& os, const std::string& title, const std::string& x_name,
                                const std::string& y_name, const std::array<double, 4>& range,
                                const std::vector<Case_map_panel>& panels, const std::vector<Case_map_line>& lines,
                                int columns = 4) {
  const double P = 190, gap = 34, M = 20, head = 34;  // panel side, gap (titles), margin, heading (pixels)
  std::set<std::string> names;
  for (const auto& p : panels)
    for (const auto& c : p.cell)
      if (!c.empty()) names.insert(c);
  // Colours by the golden angle on the hue circle: neighbours in the sorted
  // name list (sub-cases of one case) get far-apart hues.
  std::map<std::string, std::string> colour;
  int k = 0;
  for (const auto& n : names) {
    const int hue = int(k * 137.508) % 360;
    colour[n] = "hsl(" + std::to_string(hue) + "," + (k % 2 ? "55%" : "70%") + "," + (k % 3 == 2 ? "58%" : "72%") + ")";
    ++k;
  }
  const int rows = int((panels.size() + std::size_t(columns) - 1) / std::size_t(columns));
  const int legend_columns = 5, legend_rows = int((names.size() + legend_columns - 1) / legend_columns);
  const double width = 2 * M + columns * P + (columns - 1) * gap;
  const double legend_top = M + head + rows * (P + gap) + 6;
  const double height = legend_top + 16 * (legend_rows + int(lines.size()) + 1) + M;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
     << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << "<text x=\"" << M << "\" y=\"" << M + 14 << "\" font-size=\"14\">" << svg_text(title) << "</text>\n";
  const double sx = P / (range[1] - range[0]), sy = P / (range[3] - range[2]);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Case_map_panel& p = panels[i];
    const double left = M + double(i % std::size_t(columns)) * (P + gap);
    const double top = M + head + double(i / std::size_t(columns)) * (P + gap) + 14;
    os << "<text x=\"" << left << "\" y=\"" << top - 4 << "\" font-size=\"11\">" << svg_text(p.title) << "</text>\n";
    const double cw = P / p.n;
    // One rectangle per run of equal cells in a row keeps the file small.
    for (int row = 0; row < p.n; ++row)
      for (int col = 0; col < p.n;) {
        const std::string& name = p.cell[std::size_t(row * p.n + col)];
        int end = col + 1;
        while (end < p.n && p.cell[std::size_t(row * p.n + end)] == name) ++end;
        if (!name.empty())
          os << "<rect x=\"" << left + col * cw << "\" y=\"" << top + P - (row + 1) * cw << "\" width=\""
             << (end - col) * cw + 0.3 << "\" height=\"" << cw + 0.3 << "\" fill=\"" << colour[name] << "\"><title>"
             << svg_text(name) << "</title></rect>\n";
        col = end;
      }
    for (const auto& l : lines)
      os << "<line x1=\"" << left + (l.from_to[0] - range[0]) * sx << "\" y1=\"" << top + P - (l.from_to[1] - range[2]) * sy
         << "\" x2=\"" << left + (l.from_to[2] - range[0]) * sx << "\" y2=\"" << top + P - (l.from_to[3] - range[2]) * sy
         << "\" stroke=\"#222\" stroke-width=\"0.7\" stroke-dasharray=\"3 2\"/>\n";
    os << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << P << "\" height=\"" << P
       << "\" fill=\"none\" stroke=\"#888\"/>\n";
    os << "<text x=\"" << left + P / 2 << "\" y=\"" << top + P + 12 << "\" font-size=\"9\" text-anchor=\"middle\">"
       << x_name << "</text>\n<text x=\"" << left - 4 << "\" y=\"" << top + P / 2
       << "\" font-size=\"9\" text-anchor=\"end\">" << y_name << "</text>\n";
  }
  k = 0;
  for (const auto& n : names) {
    const double x = M + (k % legend_columns) * (width - 2 * M) / legend_columns;
    const double y = legend_top + 16 * (k / legend_columns);
    os << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"12\" height=\"12\" fill=\"" << colour[n]
       << "\"/>\n<text x=\"" << x + 16 << "\" y=\"" << y + 10 << "\" font-size=\"11\">" << svg_text(n) << "</text>\n";
    ++k;
  }
  double y = legend_top + 16 * legend_rows + 12;
  for (const auto& l : lines) {
    os << "<text x=\"" << M << "\" y=\"" << y << "\" font-size=\"11\">dashed: " << svg_text(l.label) << "</text>\n";
    y += 16;
  }
  os << "</svg>\n";
}

}  // namespace nonobtuse

#endif
