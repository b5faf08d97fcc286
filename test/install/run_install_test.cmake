# CTest "install_find_package": install the library (component devel) into a
# temporary prefix, build examples/cgal_three_lines.cpp from a separate project
# through find_package(nonobtuse), run it; then build the same program with the
# bare compiler and -I (no CMake), as a user without CMake would.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCXX=... -P run_install_test.cmake
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR CXX)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_install_test.cmake: -D${v}= is missing")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component devel)
foreach(f include/nonobtuse/Quadtree_mesher_2.h include/nonobtuse/make_nonobtuse_mesh_2.h
          share/nonobtuse/cmake/nonobtuseConfig.cmake share/nonobtuse/cmake/nonobtuseConfigVersion.cmake
          share/nonobtuse/cmake/nonobtuseTargets.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install: ${prefix}/${f} is missing")
  endif()
endforeach()
if(EXISTS ${prefix}/bin)
  message(FATAL_ERROR "install --component devel installed programs (${prefix}/bin): the library alone was asked for")
endif()

# The consumer sees only the prefix: no path into the source or build tree.
run("configure the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/install -B ${WORK_DIR}/consumer
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX}
    -DEXAMPLE_SOURCE=${SOURCE_DIR}/examples/cgal_three_lines.cpp)
file(READ ${WORK_DIR}/consumer/CMakeCache.txt cache)
string(REGEX MATCH "nonobtuse_DIR:PATH=[^\n]*" found "${cache}")
if(NOT found STREQUAL "nonobtuse_DIR:PATH=${prefix}/share/nonobtuse/cmake")
  message(FATAL_ERROR "the consumer found nonobtuse elsewhere: ${found}")
endif()
run("build the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run("run the consumer" ${WORK_DIR}/consumer/three_lines)
if(NOT last_output MATCHES "triangles in the domain, is_valid\\(\\) = true")
  message(FATAL_ERROR "three_lines printed: ${last_output}")
endif()
message(STATUS "find_package consumer: ${last_output}")

# No CMake: the headers define CGAL_USE_GMPXX themselves when they come first.
run("compile without CMake" ${CXX} -std=c++17 -I${prefix}/include ${SOURCE_DIR}/examples/cgal_three_lines.cpp
    -o ${WORK_DIR}/three_lines_plain -lgmpxx -lmpfr -lgmp)
run("run the plain build" ${WORK_DIR}/three_lines_plain)
if(NOT last_output MATCHES "is_valid\\(\\) = true")
  message(FATAL_ERROR "three_lines_plain printed: ${last_output}")
endif()
message(STATUS "plain compiler build: ${last_output}")
