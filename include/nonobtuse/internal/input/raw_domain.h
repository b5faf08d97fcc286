// What a reader hands to the domain builder: closed rings of exact points, in
// the orientation of the file, plus Triangle-style hole points. Nothing is
// validated here; Polygonal_domain_2 does that on the dyadic grid.
#ifndef NONOBTUSE_INTERNAL_INPUT_RAW_DOMAIN_H
#define NONOBTUSE_INTERNAL_INPUT_RAW_DOMAIN_H

#include <nonobtuse/internal/input/rational.h>

#include <cstddef>
#include <string>
#include <vector>

namespace nonobtuse {

/// One closed ring (the last point is NOT repeated). `labels[i]` is how the
/// source names vertex i in messages, e.g. "vertex 17 (line 23)".
struct Raw_ring {
  std::vector<Rational_point> points;
  std::vector<std::string> labels;
  /// How the ring was declared: unknown (nesting decides), outer, or hole.
  enum class Role { unknown, outer, hole } role = Role::unknown;
  /// For declared roles: which polygon the ring belongs to (a hole must lie
  /// directly inside the outer ring of its own polygon); -1 if not declared.
  int polygon = -1;
};

struct Raw_domain {
  std::vector<Raw_ring> rings;
  /// Triangle .poly hole points: each must lie inside a ring that nesting makes a hole.
  std::vector<Rational_point> hole_points;
  /// Triangle semantics (.poly): a nested ring is a hole only if a hole point
  /// marks it, else it is an internal interface (an error here). Otherwise
  /// rings without declared roles are holes or outer rings by nesting parity.
  bool hole_points_mark_holes = false;
  /// File name (or "<string>") for messages.
  std::string source;
};

}  // namespace nonobtuse

#endif
