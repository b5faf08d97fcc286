// The bodies of the libFuzzer targets, shared with the regression test
// (test/test_fuzz_regressions.cpp), which replays every saved finding and seed
// through the same code in the ordinary build.
//
// What counts as a finding: bad input must end in a nonobtuse::Error
// (Parse_error, Domain_error, Depth_limit_error) with a message; anything else
// that escapes (a std::logic_error from an internal check, std::out_of_range,
// bad_alloc), an accepted domain whose mesh fails the exact checker, a crash,
// a sanitizer report or a time-out. Each function returns "" or the finding.
#ifndef NONOBTUSE_FUZZ_TARGETS_H
#define NONOBTUSE_FUZZ_TARGETS_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/mesh/check_mesh.h>
#include <nonobtuse/io/read_eoff.h>
#include <nonobtuse/io/read_poly.h>
#include <nonobtuse/io/read_wkt.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

namespace nonobtuse_fuzz {

/// Runs f(), which returns "" or a finding; a nonobtuse::Error with a message is the expected refusal.
template <class F>
std::string guarded(F&& f) {
  try {
    return f();
  } catch (const nonobtuse::Error& e) {
    return std::string(e.what()).empty() ? "a nonobtuse::Error without a message" : "";
  } catch (const std::exception& e) { return std::string("an exception that is not a nonobtuse::Error: ") + e.what(); }
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// .poly text -> read_poly -> Polygonal_domain_2 (the exact validation).
inline std::string read_poly_one(const std::uint8_t* data, std::size_t size) {
  return guarded([&] {
    std::istringstream is(text(data, size));
    const nonobtuse::Raw_domain raw = nonobtuse::read_poly(is, "fuzz.poly");
    nonobtuse::Domain_options opt;
    opt.max_depth = 20;  // the reader and the validation are under test here, not deep trees
    const nonobtuse::Polygonal_domain_2<> d(raw, opt);
    return std::string();
  });
}

/// WKT text -> read_wkt -> Polygonal_domain_2.
inline std::string read_wkt_one(const std::uint8_t* data, std::size_t size) {
  return guarded([&] {
    std::istringstream is(text(data, size));
    const nonobtuse::Raw_domain raw = nonobtuse::read_wkt(is, "fuzz.wkt");
    nonobtuse::Domain_options opt;
    opt.max_depth = 20;
    const nonobtuse::Polygonal_domain_2<> d(raw, opt);
    return std::string();
  });
}

/// Exact OFF text -> read_eoff -> check_mesh against the unit square: any mesh
/// may be refused by the checker, none may crash it, and a refusal says why.
inline std::string read_eoff_one(const std::uint8_t* data, std::size_t size) {
  return guarded([&] {
    std::istringstream is(text(data, size));
    const nonobtuse::Exact_mesh_2 mesh = nonobtuse::read_eoff(is, "fuzz.eoff");
    using nonobtuse::Rational_point;
    const std::vector<std::vector<Rational_point>> square = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
    const nonobtuse::Mesh_check_result r = nonobtuse::check_mesh(mesh, square);
    return !r.ok && r.why.empty() ? std::string("check_mesh refused a mesh without saying why") : std::string();
  });
}

/// The whole pipeline: .poly -> Polygonal_domain_2 -> Quadtree_mesher_2 (per-leaf
/// checks on) -> check_mesh on its own output. The first byte chooses the precision
/// (0 mod 9: exact input, else snap to 2^-(4..11)); depth limit 12 and at most 64
/// vertices, so one input builds a small tree and the fuzzer spends its time on shapes.
inline std::string pipeline_one(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return {};
  return guarded([&] {
    nonobtuse::Domain_options opt;
    opt.max_depth = 12;
    if (data[0] % 9 != 0) opt.precision = 3 + data[0] % 9;
    std::istringstream is(text(data + 1, size - 1));
    const nonobtuse::Raw_domain raw = nonobtuse::read_poly(is, "fuzz.poly");
    std::size_t vertices = 0;
    for (const auto& r : raw.rings) vertices += r.points.size();
    if (vertices > 64) return std::string();  // the readers' targets take the big ones
    const nonobtuse::Polygonal_domain_2<> domain(raw, opt);
    const nonobtuse::Quadtree_mesher_2<> mesher(domain);
    const nonobtuse::Mesh_check_result r = nonobtuse::check_mesh(mesher.mesh(), mesher.rings());
    return r.ok ? std::string() : "the mesh of an accepted domain fails check_mesh: " + r.why;
  });
}

}  // namespace nonobtuse_fuzz

#endif
