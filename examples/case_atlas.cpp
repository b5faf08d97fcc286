// case-atlas OUTDIR: draws the case atlas, one SVG per leaf case of paper
// section 5 (interior, BL, BR, AR, BA/BB, two-edge), each drawn by the library
// from a representative exact input and checked exactly before it is drawn.
// Also writes OUTDIR/index.md listing the pictures. The repository keeps the
// result in doc/cases/.
#include <nonobtuse/internal/cases/adjacent_above_right.h>
#include <nonobtuse/internal/cases/adjacent_below_left.h>
#include <nonobtuse/internal/cases/adjacent_below_right.h>
#include <nonobtuse/internal/cases/interior.h>
#include <nonobtuse/internal/cases/opposite.h>
#include <nonobtuse/internal/cases/two_edge.h>
#include <nonobtuse/io/write_svg_case.h>

#include <fstream>
#include <iostream>
#include <map>
#include <string>

using namespace nonobtuse;
using namespace nonobtuse::internal::cases;

namespace {

std::string file_name(const std::string& name) {
  std::string f;
  for (char c : name) f += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : (c == '\'' ? 'p' : '_');
  return f;
}

struct Atlas {
  std::string dir;
  std::map<std::string, std::string> pictures;  // case name -> file
  int failures = 0;

  void draw(const Case_result& r, const std::vector<std::pair<Point, Point>>& edges, const std::vector<Point>& dots,
            const Tiling_result& verdict, const std::string& input) {
    if (!verdict.ok) {
      std::cerr << "case-atlas: " << r.name << " fails its check on " << input << ": " << verdict.why << "\n";
      ++failures;
      return;
    }
    if (pictures.count(r.name)) return;
    const std::string f = file_name(r.name) + ".svg";
    std::ofstream os(dir + "/" + f);
    write_svg_case(os, r, edges, dots, r.name + "   " + input + "   (" + std::to_string(r.triangles.size()) + " triangles)");
    pictures[r.name] = f;
  }

  void one_edge(const One_edge_leaf& leaf, Case_result (*fn)(const One_edge_leaf&)) {
    const Case_result r = fn(leaf);
    std::vector<Point> dots{leaf.e1, leaf.e2};
    for (int i = 0; i < 4; ++i)
      if (leaf.midpoint[std::size_t(i)]) dots.push_back(midpoint(i));
    draw(r, {{leaf.e1, leaf.e2}}, dots, check_case(leaf, r), "e1 " + to_string(leaf.e1) + ", e2 " + to_string(leaf.e2));
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: case-atlas OUTDIR\n";
    return 2;
  }
  Atlas a;
  a.dir = argv[1];
  for (const auto& m : atlas_examples_interior()) {
    const Case_result r = triangulate_interior(m);
    std::vector<Point> dots;
    std::vector<internal::cases::Boundary_segment> b;
    for (int i = 0; i < 4; ++i)
      if (m[std::size_t(i)]) dots.push_back(midpoint(i));
    border_stretch(c1(), c1(), dots, b);
    a.draw(r, {}, dots, internal::check_tiling(r.triangles, b), "interior");
  }
  for (const auto& l : atlas_examples_BL()) a.one_edge(l, triangulate_BL);
  for (const auto& l : atlas_examples_BR()) a.one_edge(l, triangulate_BR);
  for (const auto& l : atlas_examples_AR()) a.one_edge(l, triangulate_AR);
  for (const auto& l : atlas_examples_opposite()) a.one_edge(l, triangulate_opposite);
  for (const auto& l : atlas_examples_two_edge()) {
    const Case_result r = triangulate_two_edge(l);
    std::vector<Point> dots = l.side_points;
    dots.push_back(l.e1);
    dots.push_back(l.e2);
    a.draw(r, {{c2(), l.e1}, {c2(), l.e2}}, dots, check_case(l, r),
           "e1 " + to_string(l.e1) + ", e2 " + to_string(l.e2) + ", " + std::to_string(l.side_points.size()) + " side points");
  }
  std::ofstream idx(a.dir + "/index.md");
  idx << "# Case atlas\n\nOne picture per leaf case, drawn by `build/bin/case-atlas doc/cases` from a representative "
         "exact input (2x2 frame; red: input edge; dots: required border points; darker: right triangles). "
         "Every picture's triangulation passed the exact check before it was drawn.\n\n";
  for (const auto& [name, f] : a.pictures) idx << "- [" << name << "](" << f << ")\n";
  std::cout << "case-atlas: " << a.pictures.size() << " cases drawn into " << a.dir << ", " << a.failures
            << " failures\n";
  return a.failures == 0 ? 0 : 1;
}
