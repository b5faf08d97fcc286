// nonobtuse-check MESH DOMAIN: re-checks a mesh file against a domain, exactly:
// vertices distinct, every triangle counter-clockwise with positive area and
// no angle above 90 degrees, and the triangles tile the domain (the boundary
// left after cancelling interior edges runs along the domain's segments with
// the domain on its left, covering each exactly once).
//   MESH    .eoff (exact) or .off
//   DOMAIN  .poly or .wkt; use the file written by nonobtuse-mesh --write-domain
//           (exact, already snapped), or give the same --precision as the run.
#include "command_line.h"

#include <nonobtuse/Errors.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/internal/mesh/check_mesh.h>
#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/io/read_eoff.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace {

const char* const usage =
    "usage: nonobtuse-check MESH.eoff DOMAIN.poly [--precision B] [--max-depth D] [--threads N (0 = all, default)]";

}  // namespace

// Exit status: 0 the mesh passes, 1 it fails the check, 2 the run could not check (usage, unreadable input).
int main(int argc, char** argv) {
  using namespace nonobtuse;
  std::string mesh_file, domain_file;
  Domain_options opt;
  // No quadtree is built here: accept every domain a run could have meshed
  // (--max-depth up to 61), not only those within the mesher's default 48.
  opt.max_depth = max_supported_depth;
  int threads = 0;  // the check's verdict and message are the same for any number
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() { return nonobtuse_cli::option_value(argc, argv, i); };
      if (a == "--help" || a == "-h") {
        std::cout << usage << "\n";
        return 0;
      } else if (a == "--precision") {
        opt.precision = nonobtuse_cli::parse_int(a, value());
      } else if (a == "--max-depth") {
        opt.max_depth = nonobtuse_cli::parse_int(a, value());
      } else if (a == "--threads") {
        threads = nonobtuse_cli::parse_int(a, value(), 0);
      } else if (!a.empty() && a[0] == '-') {
        throw Error("unknown option " + a + "\n" + usage);
      } else if (mesh_file.empty()) {
        mesh_file = a;
      } else if (domain_file.empty()) {
        domain_file = a;
      } else {
        throw Error("unexpected argument " + a);
      }
    }
    if (domain_file.empty()) throw Error(usage);
    const Exact_mesh_2 mesh = read_eoff_file(mesh_file);
    const Polygonal_domain_2<> domain(read_domain_file(domain_file), opt);
    const Mesh_check_result r = check_mesh(mesh, domain.rational_rings(), internal::resolve_threads(threads));
    if (!r.ok) {
      std::cout << "FAIL " << mesh_file << ": " << r.why << "\n";
      return 1;
    }
    std::cout << "OK " << mesh_file << ": " << mesh.vertices.size() << " vertices, " << r.triangles
              << " triangles, no angle above 90 degrees (" << r.right_angles << " right angles), tiles the domain of "
              << domain_file << " exactly\n";
  } catch (const Error& e) {
    std::cerr << "nonobtuse-check: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
