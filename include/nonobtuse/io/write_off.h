// OFF output of an Exact_mesh_2.
//  * exact OFF (.eoff): OFF layout, vertex lines "x y 0" with x and y exact
//    rationals written as an integer or p/q (as GMP prints them), faces
//    "3 i j k" counter-clockwise. read_eoff reads it back exactly.
//  * standard OFF (.off): the same with coordinates rounded to doubles: the
//    writers' doubles of round_to_doubles.h (at most one ulp from the exact
//    value, chosen to keep triangles non-obtuse; 17 significant digits, so
//    they read back to the same double).
#ifndef NONOBTUSE_IO_WRITE_OFF_H
#define NONOBTUSE_IO_WRITE_OFF_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/mesh/rounding.h>

#include <array>
#include <cstdio>
#include <ostream>
#include <vector>

namespace nonobtuse {

inline void write_eoff(std::ostream& os, const Exact_mesh_2& m) {
  os << "OFF\n" << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
  for (const auto& v : m.vertices) os << v.x << ' ' << v.y << " 0\n";
  for (const auto& f : m.triangles) os << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
}

inline void write_off(std::ostream& os, const Exact_mesh_2& m) {
  os << "OFF\n" << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
  char buf[64];
  std::vector<std::array<double, 2>> storage;
  for (const auto& v : internal::doubles_of(m, storage)) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g 0\n", v[0], v[1]);
    os << buf;
  }
  for (const auto& f : m.triangles) os << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
}

}  // namespace nonobtuse

#endif
