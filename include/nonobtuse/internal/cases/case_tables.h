// Every family table of the case registry (case_registry.h) with its paper
// section, in the order of doc/cases.md: what walks all the cases (the case
// table of case-atlas, the text table of prove-cases) walks this list, so a
// new family table is added in one place.
#ifndef NONOBTUSE_INTERNAL_CASES_CASE_TABLES_H
#define NONOBTUSE_INTERNAL_CASES_CASE_TABLES_H

#include <nonobtuse/internal/cases/adjacent_above_right.h>
#include <nonobtuse/internal/cases/adjacent_below_left.h>
#include <nonobtuse/internal/cases/adjacent_below_right.h>
#include <nonobtuse/internal/cases/interior.h>
#include <nonobtuse/internal/cases/opposite.h>
#include <nonobtuse/internal/cases/two_edge.h>

namespace nonobtuse {
namespace internal {
namespace cases {

/// Calls visit(section, table) for every family table, in section order.
template <class Visit>
void for_each_case_table(Visit&& visit) {
  visit("5.1", interior_cases());
  visit("5.2.1", BL_cases());
  visit("5.2.2", BR_cases());
  visit("5.2.3", AR_cases());
  visit("5.3", opposite_cases());
  visit("5.5", two_edge_cases());
}

}  // namespace cases
}  // namespace internal
}  // namespace nonobtuse

#endif
