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
# The paper's experiments and bounds, size and shape comparisons (issue 12):
# benchmark/experiments.sh runs it and writes doc/experiments.md.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/experiments.cpp)
  nonobtuse_executable(experiments experiments.cpp)
  get_filename_component(_shared "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
  target_compile_definitions(experiments PRIVATE NONOBTUSE_SHARED_DIR="${_shared}")
endif()
# Speed and memory against CGAL's Delaunay refinement: build/bin/speed-table.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/speed_table.cpp)
  nonobtuse_executable(speed-table speed_table.cpp)
  get_filename_component(_nonobtuse_shared "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
  target_compile_definitions(speed-table PRIVATE NONOBTUSE_SHARED_DIR="${_nonobtuse_shared}")
endif()
# The balanced quadtree's build rate, one core: build/bin/bench-quadtree.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/quadtree_benchmark.cpp)
  nonobtuse_executable(bench-quadtree quadtree_benchmark.cpp)
endif()
