// compare-with-cgal: nonobtuse next to CGAL's conforming Gabriel/Delaunay
// triangulations and Delaunay refinement (Mesh_2), on the same snapped
// domains, in one process. See compare_with_cgal.h for what is measured.
//
//   compare-with-cgal [--slow] [--json] [--no-sized] [--steps N] [--domains DIR]
//                     [--svg NAME OUTDIR] [DOMAIN...]
//
// DOMAIN: a .poly/.wkt path, or a name of the domains folder (triangle_A).
// Default: every polygon file of the domains folder, cgshop2025/ included,
// with the precision of the shared domain table (the CG:SHOP instances are
// integer, unsnapped); the slow ones only with --slow. pslg/ holds general
// planar straight-line graphs (dangling and interior segments), not polygonal
// domains: this package does not mesh them (the reader rejects them).
// --svg NAME OUTDIR: write NAME's meshes as SVG (ours and CGAL's, one file
// each, plus NAME_side_by_side.svg); without DOMAIN arguments only NAME runs.
#include "compare_with_cgal.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace {

bool exists(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}

std::string default_domains_dir() {
  std::vector<std::string> candidates;
#ifdef NONOBTUSE_SHARED_DIR
  candidates.push_back(std::string(NONOBTUSE_SHARED_DIR) + "/domains");
#endif
  candidates.push_back("../shared/domains");
  candidates.push_back("../../shared/domains");
  const std::string here = __FILE__;
  const std::size_t slash = here.find_last_of('/');
  if (slash != std::string::npos) candidates.push_back(here.substr(0, slash) + "/../../shared/domains");
  for (const std::string& c : candidates)
    if (exists(c + "/triangle_A.poly")) return c;
  return "../shared/domains";
}

int usage(const char* argv0) {
  std::cerr << "usage: " << argv0
            << " [--slow] [--json] [--no-sized] [--steps N] [--domains DIR] [--svg NAME OUTDIR] [DOMAIN...]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  bool slow = false, json = false;
  std::string dir, svg_name, svg_dir;
  compare_with_cgal::Compare_options opt;
  opt.progress = &std::cerr;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--slow") slow = true;
    else if (a == "--json") json = true;
    else if (a == "--no-sized") opt.sized = false;
    else if (a == "--steps" && i + 1 < argc) opt.bisection_steps = std::atoi(argv[++i]);
    else if (a == "--domains" && i + 1 < argc) dir = argv[++i];
    else if (a == "--svg" && i + 2 < argc) svg_name = argv[++i], svg_dir = argv[++i];
    else if (a == "-h" || a == "--help") return usage(argv[0]), 0;
    else if (!a.empty() && a[0] == '-') return usage(argv[0]);
    else args.push_back(a);
  }
  if (dir.empty()) dir = default_domains_dir();
  if (args.empty() && !svg_name.empty()) args.push_back(svg_name);

  std::vector<std::string> paths, not_run;
  if (args.empty()) {
    for (const auto& e : compare_with_cgal::domain_table())
      if (slow || !e.slow) paths.push_back(dir + "/" + e.file);
      else std::cerr << "skipping " << e.file << " (slow; use --slow)\n";
    for (const std::string& name : nonobtuse::test::cgshop2025_names()) paths.push_back(dir + "/cgshop2025/" + name + ".poly");
    // pslg/: general planar straight-line graphs. Each is read, to show why it is not run.
    std::error_code ec;
    std::vector<std::string> pslg;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir + "/pslg", ec))
      if (e.path().extension() == ".poly") pslg.push_back(e.path().string());
    std::sort(pslg.begin(), pslg.end());
    for (const std::string& p : pslg) {
      try {
        nonobtuse::read_domain_file(p);
        paths.push_back(p);  // a polygonal domain after all: run it
      } catch (const std::exception& e) {
        not_run.push_back(p.substr(dir.size() + 1) + ": " + e.what());
      }
    }
  } else {
    for (const std::string& a : args) {
      if (exists(a)) paths.push_back(a);
      else if (exists(dir + "/" + a + ".poly")) paths.push_back(dir + "/" + a + ".poly");
      else if (exists(dir + "/" + a)) paths.push_back(dir + "/" + a);
      else {
        std::cerr << "no such domain: " << a << " (looked in " << dir << ")\n";
        return 2;
      }
    }
  }

  std::vector<compare_with_cgal::Compare_row> rows;
  bool svg_done = false, failed = false;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::string name = compare_with_cgal::base_name(paths[k]);
    std::cerr << "[" << k + 1 << "/" << paths.size() << "] " << name << std::endl;
    compare_with_cgal::Compare_options o = opt;
    if (name == svg_name) o.svg_dir = svg_dir, svg_done = true;
    try {
      const auto r = compare_with_cgal::compare_file(paths[k], o);
      rows.insert(rows.end(), r.begin(), r.end());
      if (r.front().check != "ok") failed = true;
    } catch (const std::exception& e) {
      std::cerr << "error: " << name << ": " << e.what() << "\n";
      failed = true;
    }
  }
  if (json) {
    compare_with_cgal::print_json(std::cout, rows);
  } else {
    compare_with_cgal::print_table(std::cout, rows);
    std::cout << "\nCGAL meshers run with CGAL::Epick; obtuse counted exactly on in-domain faces; "
                 "ratio = nonobtuse ms / row ms.\n";
    compare_with_cgal::print_notes(std::cout, rows);
    if (!not_run.empty())
      std::cout << "\nnot run: " << not_run.size() << " files of pslg/ are not polygonal domains (this package meshes "
                << "polygons with holes); the reader says why:\n";
    for (const std::string& s : not_run) std::cout << "  " << s << "\n";
  }
  if (!svg_name.empty() && !svg_done) {
    std::cerr << "--svg: domain " << svg_name << " was not run\n";
    failed = true;
  }
  return failed ? 1 : 0;
}
