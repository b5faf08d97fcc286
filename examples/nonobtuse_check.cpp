// nonobtuse-check MESH DOMAIN: re-checks a mesh file against a domain, exactly:
// vertices distinct, every triangle counter-clockwise with positive area and
// no angle above 90 degrees, and the triangles tile the domain (the boundary
// left after cancelling interior edges runs along the domain's segments with
// the domain on its left, covering each exactly once).
//   MESH    .eoff (exact) or .off
//   DOMAIN  .poly or .wkt; use the file written by nonobtuse-mesh --write-domain
//           (exact, already snapped), or give the same --precision as the run.
#include <nonobtuse/Errors.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/internal/mesh/check_mesh.h>
#include <nonobtuse/io/read_domain.h>
#include <nonobtuse/io/read_eoff.h>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace nonobtuse;
  std::string mesh_file, domain_file;
  Domain_options opt;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--help" || a == "-h") {
        std::cout << "usage: nonobtuse-check MESH.eoff DOMAIN.poly [--precision B] [--max-depth D]\n";
        return 0;
      } else if (a == "--precision" && i + 1 < argc) opt.precision = std::atoi(argv[++i]);
      else if (a == "--max-depth" && i + 1 < argc) opt.max_depth = std::atoi(argv[++i]);
      else if (mesh_file.empty()) mesh_file = a;
      else if (domain_file.empty()) domain_file = a;
      else throw Error("unexpected argument " + a);
    }
    if (domain_file.empty()) throw Error("usage: nonobtuse-check MESH.eoff DOMAIN.poly [--precision B]");
    const Exact_mesh_2 mesh = read_eoff_file(mesh_file);
    const Polygonal_domain_2<> domain(read_domain_file(domain_file), opt);
    const Mesh_check_result r = check_mesh(mesh, domain.rational_rings());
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
