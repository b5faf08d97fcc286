// The test domains, where they are, and the precision each is meshed with.
//
// The repository carries the domains the default (fast) tests read, in
// test/data/domains/ (a copy of the project's shared domains, SOURCES.md lists
// their origins and licences). The two large slow-only domains
// (ne50_afroeurasia, p2t_debug2: 0.85 MB together) stay outside the
// repository, in the shared folder (../shared/domains beside the clone, or
// -DNONOBTUSE_SHARED_DIR=...); a test that needs one of them and cannot find it
// fails and names the file and the option, it never passes silently.
//
// Files with decimal coordinates are snapped to the 2^-precision grid of
// their root square (--precision); dyadic and integer files are used as they
// are (precision 0). Domains whose quadtree has hundreds of thousands of
// leaves or more are `slow` and run only under the CTest label "slow".
#ifndef NONOBTUSE_TEST_SUPPORT_DOMAIN_TABLE_H
#define NONOBTUSE_TEST_SUPPORT_DOMAIN_TABLE_H

#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/io/read_domain.h>

#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace nonobtuse {
namespace test {

struct Shared_domain {
  const char* file;  ///< relative to test/data/domains/ (or the shared domains/ folder, if slow)
  int precision;     ///< 0 = exact, unsnapped
  /// Meshed only under the CTest label "slow": ne50_afroeurasia (788 469
  /// triangles, 30 s) and p2t_debug2 (10^4 vertices, 0.08 degree spikes,
  /// nearly parallel edges: 10.4M leaves, 20.05M triangles, 15.5 min and
  /// 7.7 GB on one core, measured with nonobtuse-mesh --stats).
  bool slow;
};

inline const std::vector<Shared_domain>& shared_polygon_domains() {
  // Two entries a line, aligned: easier to read than one a line.
  // clang-format off
  static const std::vector<Shared_domain> table = {
      {"gmsh_t1_rectangle.poly", 16, false},       {"p2t_deadly_quad.poly", 16, false},
      {"cgal_issue781_tiny_edge.poly", 16, false},  {"triangle_A.poly", 16, false},
      {"cgal_lettre_A_2.poly", 16, false},         {"earcut_text_plate.poly", 0, false},
      {"burkardt_double_hex.poly", 16, false},     {"burkardt_p08_pie_notch.poly", 16, false},
      {"burkardt_airfoil_exterior.poly", 16, false}, {"trianglenet_superior.poly", 16, false},
      {"ne50_lake_superior.poly", 16, false},      {"earcut_eberly6.poly", 16, false},
      {"burkardt_p13_sandia_fork.poly", 16, false}, {"naca0012.poly", 16, false},
      {"p2t_bird.poly", 16, false},                {"p2t_nazca_heron.poly", 16, false},
      {"earcut_hilbert.poly", 0, false},           {"cgshop_ortho_250.poly", 0, false},
      {"cgshop_simple_polygon_250.poly", 0, false}, {"ne50_greenland.poly", 16, false},
      {"ne50_afroeurasia.poly", 16, true},         {"p2t_debug2.poly", 16, true},
  };
  // clang-format on
  return table;
}

#ifndef NONOBTUSE_SHARED_DIR
#define NONOBTUSE_SHARED_DIR "../shared"  // programs outside the tests run from the repository
#endif
#ifndef NONOBTUSE_TEST_DATA_DIR
#define NONOBTUSE_TEST_DATA_DIR "test/data"  // programs outside the tests run from the repository
#endif
/// The optional shared data (holding domains/): large domains the repository does not carry.
inline std::string shared_dir() { return NONOBTUSE_SHARED_DIR; }
/// The repository's own test data (holding domains/): everything the default tests read.
inline std::string test_data_dir() { return NONOBTUSE_TEST_DATA_DIR; }

/// Thrown (and so failing the test that asked) when a domain is in neither folder.
struct Missing_test_data : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The path of domains/NAME: the repository's copy if it has one, else the
/// shared folder's; if neither has it, throws Missing_test_data naming both
/// folders and the CMake option, so the test fails instead of passing on nothing.
inline std::string domain_path(const std::string& name, const std::string& data_dir = test_data_dir(),
                               const std::string& optional_dir = shared_dir()) {
  const std::string bundled = data_dir + "/domains/" + name, optional = optional_dir + "/domains/" + name;
  if (std::filesystem::is_regular_file(bundled)) return bundled;
  if (std::filesystem::is_regular_file(optional)) return optional;
  throw Missing_test_data("test domain " + name + " is missing: it is not in the repository (" + bundled +
                          ") and the optional large domains are not at " + optional +
                          "; configure with -DNONOBTUSE_SHARED_DIR=<folder holding domains/> to run this test");
}

/// The 35 CG:SHOP 2025 instances (cgshop2025/NAME.poly), integer coordinates.
inline const std::vector<std::string>& cgshop2025_names() {
  static const char* names[] = {
      "ortho_100_bd1e4a14",          "ortho_10_d2723dcc",           "ortho_150_53eb4022",
      "ortho_20_5a9e8244",           "ortho_20_e2aff192",           "ortho_250_3b977f7e",
      "ortho_250_6e6a66c2",          "ortho_40_56a6f463",           "ortho_40_df58ce3b",
      "ortho_60_5c5796a0",           "ortho_60_c423f527",           "ortho_60_f744490d",
      "ortho_80_06ee55d4",           "simple-polygon_100_4b4ba391", "simple-polygon_100_4ee8f447",
      "simple-polygon_100_6101abad", "simple-polygon_100_cb23308c", "simple-polygon_10_272aa6ea",
      "simple-polygon_10_297edd18",  "simple-polygon_10_f2c8d74a",  "simple-polygon_150_743d6b9c",
      "simple-polygon_150_b42a5724", "simple-polygon_150_c0cf1e9c", "simple-polygon_150_f24b0f8e",
      "simple-polygon_20_0dda68ed",  "simple-polygon_20_35585ee3",  "simple-polygon_20_4bd3c2e5",
      "simple-polygon_250_432b4814", "simple-polygon_250_6e9d9c26", "simple-polygon_250_c02755d7",
      "simple-polygon_40_12969fc3",  "simple-polygon_60_0347cd75",  "simple-polygon_60_17af118a",
      "simple-polygon_80_48c9df87",  "simple-polygon_80_7b8f6c4c"};
  static const std::vector<std::string> out(std::begin(names), std::end(names));
  return out;
}

inline std::vector<std::string> cgshop2025_files() {
  std::vector<std::string> out;
  for (const std::string& n : cgshop2025_names()) out.push_back(domain_path("cgshop2025/" + n + ".poly"));
  return out;
}

inline Domain_options options_for(const Shared_domain& d) {
  Domain_options o;
  if (d.precision > 0) o.precision = d.precision;
  return o;
}

}  // namespace test
}  // namespace nonobtuse

#endif
