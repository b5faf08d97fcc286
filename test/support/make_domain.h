// Small helpers to write test domains as integer rings.
#ifndef NONOBTUSE_TEST_SUPPORT_MAKE_DOMAIN_H
#define NONOBTUSE_TEST_SUPPORT_MAKE_DOMAIN_H

#include <nonobtuse/internal/input/raw_domain.h>

#include <initializer_list>
#include <utility>
#include <vector>

namespace nonobtuse {
namespace test {

using Int_ring = std::vector<std::pair<long, long>>;

/// Rings of integer points; roles come from nesting (Role::outer for the
/// first, Role::hole for the others when `first_is_outer`).
inline Raw_domain make_domain(std::initializer_list<Int_ring> rings, bool first_is_outer = true) {
  Raw_domain d;
  d.source = "test";
  int k = 0;
  for (const auto& r : rings) {
    Raw_ring ring;
    for (const auto& p : r) {
      ring.points.push_back({Rational(p.first), Rational(p.second)});
      ring.labels.push_back("ring " + std::to_string(k) + " vertex " + std::to_string(ring.points.size() - 1));
    }
    if (first_is_outer) {
      ring.role = k == 0 ? Raw_ring::Role::outer : Raw_ring::Role::hole;
      ring.polygon = 0;
    }
    d.rings.push_back(std::move(ring));
    ++k;
  }
  return d;
}

}  // namespace test
}  // namespace nonobtuse

#endif
