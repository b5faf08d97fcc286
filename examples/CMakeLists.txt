# The command-line tool: reads a domain, builds the quadtree, writes SVG and statistics.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/nonobtuse_mesh.cpp)
  nonobtuse_executable(nonobtuse-mesh nonobtuse_mesh.cpp)
  install(TARGETS nonobtuse-mesh DESTINATION bin)
endif()
