# Benchmarks print ratios against CGAL run in the same process; never run by CI.
foreach(b validate_large)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${b}.cpp)
    nonobtuse_executable(bench-${b} ${b}.cpp)
  endif()
endforeach()
# Side by side with CGAL's meshers: build/bin/compare-with-cgal.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_cgal.cpp)
  nonobtuse_executable(compare-with-cgal compare_with_cgal.cpp)
endif()
# Local adaptivity against a rebuild and against CGAL's local re-refinement: build/bin/bench-adapt.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/adapt_benchmark.cpp)
  nonobtuse_executable(bench-adapt adapt_benchmark.cpp)
  target_compile_definitions(bench-adapt PRIVATE NONOBTUSE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
# Lemma 3 / Theorem 2 on every leaf of the domains given: build/bin/bench-adapt-bounds.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/adapt_bounds.cpp)
  nonobtuse_executable(bench-adapt-bounds adapt_bounds.cpp)
endif()
