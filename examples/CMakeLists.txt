# Command-line tools: nonobtuse-mesh (the mesher) and nonobtuse-check (re-checks a mesh file).
foreach(tool nonobtuse_mesh nonobtuse_check nonobtuse_adapt cgal_three_lines)
  string(REPLACE "_" "-" exe ${tool})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}.cpp)
    nonobtuse_executable(${exe} ${tool}.cpp)
    install(TARGETS ${exe} DESTINATION bin)
  endif()
endforeach()
# The case atlas: one SVG per leaf case, drawn by the library (doc/cases/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/case_atlas.cpp)
  nonobtuse_executable(case-atlas case_atlas.cpp)
endif()
