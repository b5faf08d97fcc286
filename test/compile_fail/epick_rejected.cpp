// Must NOT compile: CGAL::Epick has inexact constructions (test/CMakeLists.txt
// checks that the compiler says why).
#include <nonobtuse/Polygonal_domain_2.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

int main() {
  CGAL::Polygon_2<CGAL::Epick> p;
  nonobtuse::Polygonal_domain_2<CGAL::Epick> d(p);
  return 0;
}
