// Named parameters of nonobtuse, in CGAL's style: each function returns a
// CGAL::Named_function_parameters and takes an optional base to chain with
// CGAL's own parameters or with ours:
//   nonobtuse::parameters::max_depth(30, nonobtuse::parameters::precision(20))
//   nonobtuse::parameters::verify(false, CGAL::parameters::geom_traits(k))
// CGAL 5.5's parameter list is closed, so ours chain as bases rather than as
// member calls; CGAL::parameters::get_parameter finds them in any position.
#ifndef NONOBTUSE_PARAMETERS_H
#define NONOBTUSE_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <string>
#include <vector>

namespace nonobtuse {
namespace internal_np {
struct precision_t {};      ///< int: snap to the 2^-b grid of the root square (none by default)
struct max_depth_t {};      ///< int: quadtree depth limit
struct verify_t {};         ///< bool: check every leaf and the whole mesh exactly (default true)
struct max_fallbacks_t {};  ///< int: bound of the safety net
struct case_names_t {};     ///< std::vector<std::string>*: receives the mesh's case names (Vertex_origin::case_index)
}  // namespace internal_np

namespace parameters {

using Default = CGAL::parameters::Default_named_parameters;

#define NONOBTUSE_NAMED_PARAMETER(name, type)                                                     \
  template <class Base = Default>                                                                 \
  CGAL::Named_function_parameters<type, internal_np::name##_t, Base> name(type v,                  \
                                                                          const Base& b = Base()) { \
    return CGAL::Named_function_parameters<type, internal_np::name##_t, Base>(v, b);               \
  }
NONOBTUSE_NAMED_PARAMETER(precision, int)
NONOBTUSE_NAMED_PARAMETER(max_depth, int)
NONOBTUSE_NAMED_PARAMETER(verify, bool)
NONOBTUSE_NAMED_PARAMETER(max_fallbacks, int)
NONOBTUSE_NAMED_PARAMETER(case_names, std::vector<std::string>*)
#undef NONOBTUSE_NAMED_PARAMETER

}  // namespace parameters
}  // namespace nonobtuse

#endif
