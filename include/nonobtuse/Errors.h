// Errors raised by nonobtuse. Every message names the problem and where it is
// (file and line, ring and vertex, segment pair, quad), so a user can fix the
// input without a debugger.
#ifndef NONOBTUSE_ERRORS_H
#define NONOBTUSE_ERRORS_H

#include <stdexcept>
#include <string>

namespace nonobtuse {

/// Base class of every error the package throws on bad input or limits.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Unreadable text: garbage token, NaN/inf, missing section. The message
/// starts with `file:line:`.
class Parse_error : public Error {
 public:
  using Error::Error;
};

/// Geometrically invalid domain: ring not closed, too few vertices, duplicate
/// vertex, zero-length edge, self-intersection, crossing or touching rings,
/// hole outside its outer ring, non-dyadic coordinate, broken snap.
class Domain_error : public Error {
 public:
  using Error::Error;
};

/// The quadtree would have to be deeper than the depth limit; the message
/// names what forced it (a vertex, an edge pair, an acute angle).
class Depth_limit_error : public Error {
 public:
  using Error::Error;
};

/// The quadtree would have more leaves than the run's limit (Resource_limits):
/// refused before building from its estimated size, or while building when a
/// split would pass the limit. The message names the limit, the leaves
/// reached, the quad (place and level) and the options that raise it.
class Leaf_limit_error : public Error {
 public:
  using Error::Error;
};

}  // namespace nonobtuse

#endif
