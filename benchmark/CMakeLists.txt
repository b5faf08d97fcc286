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
# Speed and memory against CGAL's Delaunay refinement: build/bin/speed-table.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/speed_table.cpp)
  nonobtuse_executable(speed-table speed_table.cpp)
  get_filename_component(_nonobtuse_shared "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
  target_compile_definitions(speed-table PRIVATE NONOBTUSE_SHARED_DIR="${_nonobtuse_shared}")
endif()
