// case-atlas OUTDIR: draws the case atlas, one SVG per leaf case of paper
// section 5 (interior, BL, BR, AR, BA/BB, two-edge), each drawn by the library
// from a representative exact input and checked exactly before it is drawn;
// the failure atlas (OUTDIR/failures/: the text's construction drawn on an
// exact counterexample, the obtuse angle ringed, for every case where the
// text fails); and the parameter maps (OUTDIR/maps/: the case the dispatcher
// selects at every sample of a family's parameters, every sample's
// triangulation checked exactly). Also writes OUTDIR/index.md listing the
// pictures. The repository keeps the result in doc/cases/.
//
// case-atlas --case-table: prints the case table of doc/cases.md ("Every
// case"), one row per entry of the case registry (internal/cases/
// case_registry.h). The pictures and the table come from the same tables.
#include <nonobtuse/internal/cases/adjacent_above_right.h>
#include <nonobtuse/internal/cases/adjacent_below_left.h>
#include <nonobtuse/internal/cases/adjacent_below_right.h>
#include <nonobtuse/internal/cases/interior.h>
#include <nonobtuse/internal/cases/opposite.h>
#include <nonobtuse/internal/cases/two_edge.h>
#include <nonobtuse/internal/cases/adjacent.h>
#include <nonobtuse/internal/cases/case_tables.h>
#include <nonobtuse/io/write_svg_case.h>
#include <nonobtuse/io/write_svg_case_map.h>

#include <sys/stat.h>

#include <fstream>
#include <iostream>
#include <map>
#include <string>

using namespace nonobtuse;
using namespace nonobtuse::internal::cases;

namespace {

// The case code's own number and point types (internal/cases/case_number.h),
// declared here so that they hide GMP's Rational of `using namespace nonobtuse`.
using nonobtuse::internal::cases::Boundary_segment;
using nonobtuse::internal::cases::Exact_triangle;
using nonobtuse::internal::cases::Rational;
using nonobtuse::internal::cases::ratio;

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

  /// The picture of one registry entry: its example through the family's
  /// entry function, which must select the entry itself.
  template <class Entry, class Leaf>
  Case_result reached(const Entry& e, const Leaf& leaf, Case_result (*family)(const Leaf&)) {
    Case_result r = family(leaf);
    if (r.name != e.name) {
      std::cerr << "case-atlas: the example of " << e.name << " reaches " << r.name << "\n";
      ++failures;
    }
    return r;
  }

  template <class Table>
  void one_edge(const Table& table, Case_result (*family)(const One_edge_leaf&)) {
    for (const auto& e : table) one_edge(e.example(), reached(e, e.example(), family));
  }

  void one_edge(const One_edge_leaf& leaf, const Case_result& r) {
    std::vector<Point> dots{leaf.e1, leaf.e2};
    for (int i = 0; i < 4; ++i)
      if (leaf.midpoint[std::size_t(i)]) dots.push_back(midpoint(i));
    draw(r, {{leaf.e1, leaf.e2}}, dots, check_case(leaf, r), "e1 " + to_string(leaf.e1) + ", e2 " + to_string(leaf.e2));
  }
};

/// A construction of the text drawn on an input where it fails: the exact
/// check must fail there (else the picture would claim a failure that is not one).
struct Failure {
  std::string file, title, why;
  Case_result r;
  std::vector<std::pair<Point, Point>> edges;
  std::vector<Point> dots;
  Tiling_result verdict;
};

std::vector<Failure> text_failures() {
  std::vector<Failure> out;
  auto bl = [](const Rational& xb, const Rational& yl) {
    const Point L{Rational(0), yl}, B{xb, Rational(0)};
    return BL_frame{xb, yl, L, B, Point{xb, yl}, {{false, false, true, true}}};
  };
  auto one_edge = [&](const std::string& file, const std::string& title, const std::string& why,
                      const One_edge_leaf& leaf, Case_result r) {
    std::vector<Point> dots{leaf.e1, leaf.e2};
    for (int i = 0; i < 4; ++i)
      if (leaf.midpoint[std::size_t(i)]) dots.push_back(midpoint(i));
    out.push_back({file, title, why, r, {{leaf.e1, leaf.e2}}, dots, check_case(leaf, r)});
  };
  {
    const BL_frame f = bl(ratio(2, 5), ratio(4, 25));
    one_edge("BL-2.6b_below_one_fifth", "text BL-2.6b at (xb, yl) = (2/5, 4/25)",
             "the text uses BL-2.6b for every yl >= 0.2343 ... and proves it only for yl >= 1/5; below 1/5 it fails",
             One_edge_leaf{f.L, f.B, f.mid}, construct_named(BL_cases(), "BL-2.6b", f));
  }
  {
    const BL_frame f = bl(ratio(9, 16), ratio(31, 128));
    one_edge("BL-2.6c_split_0.2434", "text BL-2.6 split at 0.2434: BL-2.6c at (xb, yl) = (9/16, 31/128)",
             "y* = 0.23993 < yl < 0.2434: the text's other reading of its threshold sends this leaf to BL-2.6c",
             One_edge_leaf{f.L, f.B, f.mid}, construct_named(BL_cases(), "BL-2.6c", f));
  }
  {
    const Point L{Rational(0), ratio(3, 8)}, B{ratio(3, 2), Rational(0)};
    one_edge("BR-0b_acute_reading", "text BR-0 'a iff acute': BR-0b at e1 = (0, 3/8), e2 = (3/2, 0)",
             "the angle c3 e2 e1 is exactly right: the text sends it to BR-0b, whose b is e1 (zero-area triangles)",
             One_edge_leaf{L, B, {{false, false, false, false}}},
             construct_named(BR_cases(), "BR-0b", Adjacent_chord{L, B}));
  }
  {
    Opposite_normal_form f{ratio(1, 4), ratio(7, 4)};
    f.m1 = f.m2 = true;
    one_edge("BA-2a_closed_domain",
             "text BA-2 'the domain contains the center' read closed: BA-2a at e1 = (0, 1/4), e2 = (2, 7/4)",
             "the centre a lies on the chord: the closed reading sends the leaf to BA-2a, whose (L, a, a) has zero area",
             One_edge_leaf{f.L(), f.R(), {{true, true, false, false}}}, construct_named(opposite_cases(), "BA-2a", f));
  }
  auto two_edge = [&](const std::string& file, const std::string& title, const std::string& why,
                      const Two_edge_leaf& leaf, Case_result r) {
    std::vector<Point> dots = leaf.side_points;
    dots.push_back(leaf.e1);
    dots.push_back(leaf.e2);
    out.push_back({file, title, why, r, {{c2(), leaf.e1}, {c2(), leaf.e2}}, dots, check_case(leaf, r)});
  };
  {
    const Two_edge_leaf leaf{pt(ratio(1, 4), 0), pt(ratio(15, 8), 0), {pt(ratio(3, 2), 0)}};
    two_edge("5.5.1_one_point", "text 5.5.1: e1 = (1/4, 0), e2 = (15/8, 0), side point (3/2, 0)",
             "a band of the text's trapezoids violates h^2 >= c(b - c): its diagonal's triangles are obtuse", leaf,
             two_edge_case("5.5.1", leaf));
  }
  {
    const Two_edge_leaf leaf{pt(ratio(1, 4), 0), pt(ratio(15, 8), 0), {pt(ratio(3, 2), 0), pt(ratio(97, 64), 0)}};
    two_edge("5.5.1_two_points", "text 5.5.1: e1 = (1/4, 0), e2 = (15/8, 0), side points 3/2, 3/2 + 1/64",
             "both diagonals of band 0 give an obtuse angle at (3/2 + 1/64, 0)", leaf, two_edge_case("5.5.1", leaf));
  }
  {
    const Two_edge_leaf leaf{m4(), m3(), {}};
    two_edge("5.5.2_no_points", "text 5.5.2: e1 = m4 = (1, 0), e2 = m3 = (2, 1), no side point",
             "the vertical from e1 ends at (1, 1), right of the foot 4/5 of b = (1/2, 1) on c2 e2: obtuse there", leaf,
             two_edge_case("5.5.2", leaf));
  }
  return out;
}

/// Samples of a parameter square at odd multiples of 1/n of its unit (n a
/// power of two): exact dyadic positions strictly inside the range, never on a
/// midpoint or a corner.
Rational sample(int i, int n, long unit) { return Rational(long(2 * i + 1) * unit) / Rational(2L * n); }

/// A required midpoint counts only where it lies on the region's border
/// (strictly left of the chord e1 -> e2; a midpoint on the chord is an endpoint).
std::array<bool, 4> midpoints_in_region(const Point& e1, const Point& e2, int requested) {
  std::array<bool, 4> m{{false, false, false, false}};
  for (int i = 0; i < 4; ++i) {
    const Point q = midpoint(i);
    const Rational o = (e2.x - e1.x) * (q.y - e1.y) - (e2.y - e1.y) * (q.x - e1.x);
    m[std::size_t(i)] = (requested >> i & 1) && o > 0;
  }
  return m;
}

std::string midpoint_set_name(int s) {
  std::string t;
  for (int i = 0; i < 4; ++i)
    if (s >> i & 1) t += std::string(t.empty() ? "" : ", ") + "m" + std::to_string(i + 1);
  return "{" + t + "}";
}

struct Map_sweep {
  long leaves = 0, failures = 0;
  std::string first_failure;
  void record(const Tiling_result& v, const std::string& input) {
    ++leaves;
    if (!v.ok && failures++ == 0) first_failure = input + ": " + v.why;
  }
};

/// One-edge families: a chord from a point P(u) of one side to Q(v) of another,
/// both directions (the domain on either side), one panel per requested midpoint set.
template <class Endpoints, class Triangulate>
void one_edge_maps(const std::string& path, const std::string& title, const std::string& u_name,
                   const std::string& v_name, std::array<double, 4> range, const std::vector<Case_map_line>& lines,
                   int n, Endpoints endpoints, Triangulate triangulate, Map_sweep& sweep) {
  for (int direction = 0; direction < 2; ++direction) {
    std::vector<Case_map_panel> panels;
    for (int set = 0; set < 16; ++set) {
      Case_map_panel p{midpoint_set_name(set), n, std::vector<std::string>(std::size_t(n * n))};
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          auto [P, Q] = endpoints(i, j, n);
          if (direction) std::swap(P, Q);
          const One_edge_leaf leaf{P, Q, midpoints_in_region(P, Q, set)};
          const Case_result r = triangulate(leaf);
          sweep.record(check_case(leaf, r), "e1 " + to_string(P) + ", e2 " + to_string(Q));
          p.cell[std::size_t(j * n + i)] = r.name;
        }
      panels.push_back(std::move(p));
    }
    std::ofstream os(path + (direction ? "_reversed.svg" : ".svg"));
    write_svg_case_maps(os,
                        title + (direction ? " (chord reversed: the domain on the other side)" : "") +
                            "; one panel per requested midpoint set",
                        u_name, v_name, range, panels, lines);
  }
}

void draw_maps(const std::string& dir, int n, Map_sweep& sweep) {
  // 5.2 adjacent sides: e1 = (0, yl) on the left, e2 = (xb, 0) on the bottom
  // (the dispatcher's reflection maps yl > xb onto yl < xb; BL is xb <= 1).
  const double y_star = 0.23993;
  one_edge_maps(dir + "/adjacent", "5.2 adjacent sides: chord (0, yl) -> (xb, 0)", "xb", "yl", {0, 2, 0, 2},
                {{{0, 0.2, 1, 0.2}, "yl = 1/5 (BL-2.6b holds above)"},
                 {{0, y_star, 1, y_star}, "yl = y* = 0.23993 (BL-2.6c holds below)"},
                 {{0, 0.2343, 1, 0.2343}, "yl = 0.2343 (the text's split)"},
                 {{0, 0.2434, 1, 0.2434}, "yl = 0.2434 (the split its v_max uses)"},
                 {{0, 0, 2, 2}, "yl = xb (the reflection's axis)"},
                 {{1, 0, 1, 2}, "xb = 1 (BL | BR, AR)"},
                 {{0, 1, 2, 1}, "yl = 1 (BR | AR)"}},
                n,
                [](int i, int j, int m) {
                  return std::pair<Point, Point>{pt(Rational(0), sample(j, m, 2)), pt(sample(i, m, 2), Rational(0))};
                },
                [](const One_edge_leaf& l) { return triangulate_adjacent(l); }, sweep);
  // 5.3 opposite sides: e1 = (0, yl) on the left, e2 = (2, yr) on the right.
  one_edge_maps(dir + "/opposite", "5.3 opposite sides: chord (0, yl) -> (2, yr)", "yr", "yl", {0, 2, 0, 2},
                {{{0, 0, 2, 2}, "yl = yr"}, {{1, 0, 1, 2}, "yr = 1"}, {{0, 1, 2, 1}, "yl = 1"}}, n,
                [](int i, int j, int m) {
                  return std::pair<Point, Point>{pt(Rational(0), sample(j, m, 2)), pt(Rational(2), sample(i, m, 2))};
                },
                [](const One_edge_leaf& l) { return triangulate_opposite(l); }, sweep);
  // 5.5 two edges meeting at c2: e1 = (x1, 0) on the bottom, e2 at border
  // parameter t (bottom for t < 2, right side (2, t - 2) above), t > x1.
  const std::vector<std::pair<std::string, std::vector<Point>>> sets{
      {"no side point", {}},
      {"side point m4", {m4()}},
      {"side point m3", {m3()}},
      {"side points m4, m3", {m4(), m3()}},
      {"side points 1/2, 1, 3/2 on the bottom", {pt(ratio(1, 2), 0), m4(), pt(ratio(3, 2), 0)}},
      {"side points 1/2, 1, 3/2 on the right", {pt(Rational(2), ratio(1, 2)), m3(), pt(Rational(2), ratio(3, 2))}}};
  std::vector<Case_map_panel> panels;
  for (const auto& [label, points] : sets) {
    Case_map_panel p{label, n, std::vector<std::string>(std::size_t(n * n))};
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Rational x1 = sample(i, n, 2), t = sample(j, n, 4);
        if (t <= x1) continue;
        const Point e2 = t < 2 ? pt(t, Rational(0)) : pt(Rational(2), t - 2);
        Two_edge_leaf leaf{pt(x1, Rational(0)), e2, {}};
        const Rational t1 = border_param(leaf.e1), t2 = border_param(e2);
        for (const Point& q : points)
          if (border_param(q) > t1 && border_param(q) < t2) leaf.side_points.push_back(q);
        const Case_result r = triangulate_two_edge(leaf);
        sweep.record(check_case(leaf, r), "e1 " + to_string(leaf.e1) + ", e2 " + to_string(e2));
        p.cell[std::size_t(j * n + i)] = r.name;
      }
    panels.push_back(std::move(p));
  }
  std::ofstream os(dir + "/two_edge.svg");
  write_svg_case_maps(os, "5.5 two edges at c2: e1 = (x1, 0), e2 at border parameter t (bottom t < 2, right side (2, t - 2))",
                      "x1", "t", {0, 2, 0, 4}, panels, {{{0, 2, 2, 2}, "t = 2: e2 at c4 (5.5.1 below, 5.5.2 above)"}},
                      3);
}

}  // namespace

/// The case table's rows of one family.
template <class Table>
void case_table_rows(std::ostream& os, const char* section, const Table& table) {
  for (const auto& e : table) {
    std::string when = e.key == any_key ? std::string() : key_text(e.key);
    if (e.key == 0u && std::string(section) == "5.5") when = "e2 on the bottom side";
    if (*e.region) when += std::string(when.empty() ? "" : "; ") + e.region;
    os << "| " << e.name << " | " << section << " | " << when << " | " << e.lemma << " | [picture](cases/"
       << file_name(e.name) << ".svg) |\n";
  }
}

/// The case table of doc/cases.md, from the registry.
void print_case_table(std::ostream& os) {
  os << "| case | section | selected when (midpoint set; parameter region, first match in table order) | rests on "
        "| atlas |\n|---|---|---|---|---|\n";
  for_each_case_table([&](const char* section, const auto& table) { case_table_rows(os, section, table); });
}

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--case-table") {
    print_case_table(std::cout);
    return 0;
  }
  if (argc != 2) {
    std::cerr << "usage: case-atlas OUTDIR | case-atlas --case-table\n";
    return 2;
  }
  Atlas a;
  a.dir = argv[1];
  for (const auto& e : interior_cases()) {
    const std::array<bool, 4> m = e.example();
    const Case_result r = a.reached(e, m, triangulate_interior);
    std::vector<Point> dots;
    std::vector<internal::cases::Boundary_segment> b;
    for (int i = 0; i < 4; ++i)
      if (m[std::size_t(i)]) dots.push_back(midpoint(i));
    border_stretch(c1(), c1(), dots, b);
    a.draw(r, {}, dots, internal::check_tiling(r.triangles, b), "interior");
  }
  a.one_edge(BL_cases(), triangulate_BL);
  a.one_edge(BR_cases(), triangulate_BR);
  a.one_edge(AR_cases(), triangulate_AR);
  a.one_edge(opposite_cases(), triangulate_opposite);
  for (const auto& e : two_edge_cases()) {
    const Two_edge_leaf l = e.example();
    const Case_result r = a.reached(e, l, +[](const Two_edge_leaf& x) { return triangulate_two_edge(x); });
    std::vector<Point> dots = l.side_points;
    dots.push_back(l.e1);
    dots.push_back(l.e2);
    a.draw(r, {{c2(), l.e1}, {c2(), l.e2}}, dots, check_case(l, r),
           "e1 " + to_string(l.e1) + ", e2 " + to_string(l.e2) + ", " + std::to_string(l.side_points.size()) + " side points");
  }
  // The failure atlas.
  ::mkdir((a.dir + "/failures").c_str(), 0755);
  std::vector<std::pair<std::string, std::string>> failure_pictures;
  for (const Failure& f : text_failures()) {
    if (f.verdict.ok) {
      std::cerr << "case-atlas: " << f.title << " passes its exact check: not a failure of the text\n";
      ++a.failures;
      continue;
    }
    std::ofstream os(a.dir + "/failures/" + f.file + ".svg");
    write_svg_case(os, f.r, f.edges, f.dots, f.title + "   " + f.why + "   exact check: " + f.verdict.why);
    failure_pictures.push_back({f.title, "failures/" + f.file + ".svg"});
  }
  // The parameter maps (64 x 64 exact samples a panel).
  ::mkdir((a.dir + "/maps").c_str(), 0755);
  Map_sweep sweep;
  draw_maps(a.dir + "/maps", 64, sweep);
  if (sweep.failures) {
    std::cerr << "case-atlas: " << sweep.failures << " of the maps' " << sweep.leaves
              << " leaves fail their exact check, first " << sweep.first_failure << "\n";
    a.failures += int(sweep.failures);
  }

  std::ofstream idx(a.dir + "/index.md");
  idx << "# Case atlas\n\nOne picture per leaf case, drawn by `build/bin/case-atlas doc/cases` from a representative "
         "exact input (2x2 frame; red: input edge; dots: required border points; darker: right triangles). "
         "Every picture's triangulation passed the exact check before it was drawn.\n\n";
  for (const auto& [name, f] : a.pictures) idx << "- [" << name << "](" << f << ")\n";
  idx << "\n## Where the text fails\n\nThe text's construction drawn on an exact counterexample (red: the "
         "triangles that fail the exact check; ringed: the obtuse angle; dashed: a flat or clockwise triangle). "
         "The library's replacement for each is in the case table (doc/cases.md).\n\n";
  for (const auto& [title, f] : failure_pictures) idx << "- [" << title << "](" << f << ")\n";
  idx << "\n## Parameter maps\n\nThe case the dispatcher selects at each of 64 x 64 exact dyadic samples of a "
         "family's parameters, one panel per requested midpoint set (or side points); every sample's triangulation "
         "passed the exact check ("
      << sweep.leaves << " leaves). Dashed: the text's thresholds.\n\n"
      << "- [5.2 adjacent sides](maps/adjacent.svg), [reversed](maps/adjacent_reversed.svg)\n"
      << "- [5.3 opposite sides](maps/opposite.svg), [reversed](maps/opposite_reversed.svg)\n"
      << "- [5.5 two edges](maps/two_edge.svg)\n";
  std::cout << "case-atlas: " << a.pictures.size() << " cases drawn into " << a.dir << ", "
            << failure_pictures.size() << " failures of the text, maps of " << sweep.leaves << " leaves, "
            << a.failures << " failures\n";
  return a.failures == 0 ? 0 : 1;
}
