// OFF output of an Exact_mesh_2.
//  * exact OFF (.eoff): OFF layout, vertex lines "x y 0" with x and y exact
//    rationals written as an integer or p/q (as GMP prints them, but
//    made from the stored forms in integers: vertex_text.h), faces
//    "3 i j k" counter-clockwise. read_eoff reads it back exactly.
//  * standard OFF (.off): the same with coordinates rounded to doubles: the
//    writers' doubles of round_to_doubles.h (at most one ulp from the exact
//    value, chosen to keep triangles non-obtuse; 17 significant digits, so
//    they read back to the same double).
#ifndef NONOBTUSE_IO_WRITE_OFF_H
#define NONOBTUSE_IO_WRITE_OFF_H

#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/internal/mesh/rounding.h>
#include <nonobtuse/internal/mesh/vertex_text.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace nonobtuse {

inline void write_eoff(std::ostream& os, const Exact_mesh_2& m) {
  os << "OFF\n" << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
  // The text GMP would print, made from the stored forms in integers
  // (vertex_text.h), written in blocks; a stream in another number format
  // (hex, showpos, a width) gets operator<< as before.
  const std::ios_base::fmtflags f = os.flags();
  if ((f & (std::ios_base::basefield | std::ios_base::showpos)) != std::ios_base::dec || os.width() != 0) {
    for (const auto& v : m.vertices) os << v.x << ' ' << v.y << " 0\n";
    for (const auto& t : m.triangles) os << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    return;
  }
  std::string block;
  internal::vertex_text_detail::Limbs scratch;
  auto flush_when_full = [&] {
    if (block.size() < (std::size_t(1) << 16)) return;
    os.write(block.data(), std::streamsize(block.size()));
    block.clear();
  };
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    internal::append_coordinate_text(m.vertices, i, 0, block, scratch);
    block += ' ';
    internal::append_coordinate_text(m.vertices, i, 1, block, scratch);
    block += " 0\n";
    flush_when_full();
  }
  for (const auto& t : m.triangles) {
    block += '3';
    for (std::uint32_t j : t) {
      block += ' ';
      internal::vertex_text_detail::append_digits(block, j);
    }
    block += '\n';
    flush_when_full();
  }
  os.write(block.data(), std::streamsize(block.size()));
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
