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
# The prover (doc/proofs.md): the case headers are copied into a symbolic
# namespace (cmake/symbolic_cases.cmake) and compiled a second time on the
# prover's rational-function number type.
set(NONOBTUSE_SYM_HEADERS_IN
  geometry/exact_triangle.h geometry/check_tiling.h
  cases/canonical_leaf.h cases/case_registry.h cases/constructions.h cases/square_symmetry.h cases/interior.h
  cases/adjacent_below_left.h cases/adjacent_below_right.h cases/adjacent_above_right.h cases/adjacent.h
  cases/opposite.h cases/two_edge.h cases/two_edge_graded.h cases/two_edge_banded.h cases/two_edge_merged.h)
set(NONOBTUSE_SYM_OUT ${CMAKE_BINARY_DIR}/generated)
set(sym_outputs)
set(sym_inputs)
foreach(h ${NONOBTUSE_SYM_HEADERS_IN})
  list(APPEND sym_outputs ${NONOBTUSE_SYM_OUT}/sym/${h})
  list(APPEND sym_inputs ${CMAKE_SOURCE_DIR}/include/nonobtuse/internal/${h})
endforeach()
add_custom_command(OUTPUT ${sym_outputs}
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}/include -DOUT=${NONOBTUSE_SYM_OUT}
          -P ${CMAKE_SOURCE_DIR}/cmake/symbolic_cases.cmake
  DEPENDS ${sym_inputs} ${CMAKE_SOURCE_DIR}/cmake/symbolic_cases.cmake
  COMMENT "Symbolic copies of the case headers for prove-cases")
add_custom_target(nonobtuse_sym_headers DEPENDS ${sym_outputs})
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/prove_cases.cpp)
  add_executable(prove-cases prove_cases.cpp)
  target_link_libraries(prove-cases PRIVATE nonobtuse nonobtuse_warnings)
  target_include_directories(prove-cases PRIVATE ${NONOBTUSE_SYM_OUT})
  add_dependencies(prove-cases nonobtuse_sym_headers)
endif()
