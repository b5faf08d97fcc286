find_package(Catch2 REQUIRED)
include(Catch)

# One Catch2 main shared by a few test executables (not one per file): keeps
# the build light on two cores.
add_library(nonobtuse_catch_main OBJECT catch_main.cpp)
target_link_libraries(nonobtuse_catch_main PUBLIC Catch2::Catch2)

# The repository carries the domains the default tests read (test/data/); the
# two large slow-only domains are optional, read from the shared folder (by
# default ../shared beside the clone). A test needing a missing one fails and
# says so (support/domain_table.h).
set(NONOBTUSE_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
get_filename_component(NONOBTUSE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
set(NONOBTUSE_SHARED_DIR "${NONOBTUSE_SHARED_DIR}" CACHE PATH
    "Folder holding domains/ with the optional large test domains (ne50_afroeurasia, p2t_debug2)")

# Per-test time limits (seconds), there to turn a hang into a failure. Most fast
# test cases take seconds; the largest (the CG:SHOP instances against the CT2
# oracle) took over 300 s on a machine shared by five builds, hence 900 s. A
# slow one takes up to 16 min (p2t_debug2).
set(NONOBTUSE_FAST_TIMEOUT 900 CACHE STRING "CTest TIMEOUT of each fast test (s)")
set(NONOBTUSE_SLOW_TIMEOUT 3600 CACHE STRING "CTest TIMEOUT of each slow test (s)")

# One translation unit per test executable (CMake's unity build): the library's
# templates are instantiated and optimised once per executable instead of once
# per file (test_mesh: 89 s -> 36 s of CPU in Release). The files below define
# helpers under the same names as another file of their executable (each in its
# anonymous namespace), or names GMP's Rational where the others' using-directives
# make it the case code's (test_small_rational): each is a unity group of its own.
set(nonobtuse_unity_alone test_cases_BR_AR.cpp test_cases_opposite.cpp test_cases_two_edge.cpp
    test_random_domains.cpp test_small_rational.cpp test_cases_safety_net.cpp)

# nonobtuse_test(name [SLOW] sources...): SLOW if some test cases are tagged [slow].
function(nonobtuse_test name)
  set(sources)
  set(has_slow OFF)
  foreach(f ${ARGN})
    if(f STREQUAL "SLOW")
      set(has_slow ON)
      continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
      list(APPEND sources ${f})
      # catch_discover_tests splits a test name at ';' (a CMake list): the
      # halves match no test case and pass without running anything.
      file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${f} semicolon_names REGEX "TEST_CASE\\(\"[^\"]*;")
      if(semicolon_names)
        message(FATAL_ERROR "${f}: a TEST_CASE name contains ';', which CTest would split into tests that run nothing: ${semicolon_names}")
      endif()
    endif()
  endforeach()
  add_executable(${name} ${sources} $<TARGET_OBJECTS:nonobtuse_catch_main>)
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  foreach(f ${sources})
    if(f IN_LIST nonobtuse_unity_alone)
      set_source_files_properties(${f} PROPERTIES UNITY_GROUP ${f})
    else()
      set_source_files_properties(${f} PROPERTIES UNITY_GROUP ${name})
    endif()
  endforeach()
  target_link_libraries(${name} PRIVATE nonobtuse nonobtuse_warnings Catch2::Catch2)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    NONOBTUSE_SHARED_DIR="${NONOBTUSE_SHARED_DIR}"
    NONOBTUSE_TEST_DATA_DIR="${NONOBTUSE_TEST_DATA_DIR}"
    NONOBTUSE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_precompile_headers(${name} REUSE_FROM nonobtuse_pch)
  # Test cases tagged [slow] get the CTest label "slow"; the default run skips them.
  # Every test has a time limit, so a hang fails the run instead of stalling CI.
  catch_discover_tests(${name} TEST_SPEC "~[slow]" PROPERTIES LABELS "fast" TIMEOUT ${NONOBTUSE_FAST_TIMEOUT})
  if(has_slow)
    catch_discover_tests(${name} TEST_SPEC "[slow]" TEST_PREFIX "slow:" PROPERTIES LABELS "slow"
                         TIMEOUT ${NONOBTUSE_SLOW_TIMEOUT})
  endif()
  add_dependencies(nonobtuse_tests ${name})
endfunction()

# What the test command builds (scripts/test: `scripts/setup nonobtuse_tests`):
# the test executables and the programs the tests run. The benchmark and
# research programs are not built there (about ten minutes of -O3 on two
# cores); the "compiles:" tests below check that they still compile.
# (The sanitizer build runs the test executables alone: it builds only what
# they need, test_cli's two tools.)
add_custom_target(nonobtuse_tests)
set(programs_the_tests_run nonobtuse-mesh nonobtuse-check nonobtuse-adapt prove-cases case-atlas)
if(NOT NONOBTUSE_SANITIZE)
  foreach(tool ${programs_the_tests_run})
    if(TARGET ${tool})
      add_dependencies(nonobtuse_tests ${tool})
    endif()
  endforeach()
endif()

nonobtuse_test(test_io SLOW
  test_exact_number.cpp test_read_poly.cpp test_read_wkt.cpp test_write_poly.cpp test_test_data.cpp)
nonobtuse_test(test_validation SLOW test_validation.cpp test_messages.cpp)
nonobtuse_test(test_domain test_domain.cpp test_random_domains.cpp)
nonobtuse_test(test_quadtree SLOW
  test_cells.cpp test_quadtree_conditions.cpp test_exterior.cpp test_quadtree_domains.cpp
  test_quadtree_fingerprint.cpp test_quad_node.cpp)
nonobtuse_test(test_cases SLOW
  test_cases_interior.cpp test_cases_BL.cpp test_cases_BR_AR.cpp test_cases_opposite.cpp test_cases_two_edge.cpp
  test_leaf_dispatch.cpp test_cases_separate.cpp test_cases_safety_net.cpp test_small_rational.cpp)
nonobtuse_test(test_mesh test_mesh_domains.cpp test_mesh_checker.cpp test_formats.cpp test_rounding.cpp
  test_mesh_vertices.cpp test_fixed_width_mesh.cpp test_mesh_statistics.cpp)
nonobtuse_test(test_cgal SLOW test_cgal_triangulation.cpp test_make_mesh.cpp)
nonobtuse_test(test_fem_formats test_fem_formats.cpp)
nonobtuse_test(test_compare test_compare_smoke.cpp)
nonobtuse_test(test_adaptivity SLOW test_adaptivity.cpp test_adaptivity_cgal.cpp test_limits.cpp)
nonobtuse_test(test_parallel test_parallel.cpp test_chunk_sharing.cpp)

# A kernel with inexact constructions is rejected at compile time, readably.
add_test(NAME traits_epick_rejected_at_compile_time
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -DCGAL_USE_GMPXX=1
          -I${CMAKE_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/epick_rejected.cpp)
set_tests_properties(traits_epick_rejected_at_compile_time PROPERTIES
  LABELS "fast" PASS_REGULAR_EXPRESSION "needs a kernel with exact constructions" TIMEOUT 300)

# The command-line tool as a user runs it (exit status, messages, files written).
nonobtuse_test(test_cli test_cli.cpp)
target_compile_definitions(test_cli PRIVATE NONOBTUSE_MESH_EXE="$<TARGET_FILE:nonobtuse-mesh>"
                                            NONOBTUSE_CHECK_EXE="$<TARGET_FILE:nonobtuse-check>")
add_dependencies(test_cli nonobtuse-mesh nonobtuse-check)

# Install into a temporary prefix and build an example through find_package (and with the bare compiler).
add_test(NAME install_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -DCXX=${CMAKE_CXX_COMPILER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
set_tests_properties(install_find_package PROPERTIES LABELS "fast;install" TIMEOUT 900)

# Every fuzz seed and saved finding replayed through the fuzz targets' code (fuzz/fuzz_targets.h).
nonobtuse_test(test_fuzz_regressions test_fuzz_regressions.cpp)

# Each fuzz target for 20 s (scripts/fuzz builds them with clang); labelled, not in the default run.
add_test(NAME fuzz_bounded COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz --time 20)
set_tests_properties(fuzz_bounded PROPERTIES LABELS "fuzz" TIMEOUT 2400)

# The adaptivity command lines as a user runs them (section 6).
foreach(script adapt_front max_size limits extreme_coordinates)
  add_test(NAME cli_${script}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script}.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_${script} PROPERTIES LABELS "fast" TIMEOUT 300)
endforeach()
# The same limits on the optional large domain p2t_debug2 (--precision 30, refused in under a second).
add_test(NAME cli_limits_shared
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/limits.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/shared ${NONOBTUSE_SHARED_DIR})
set_tests_properties(cli_limits_shared PROPERTIES LABELS "slow" TIMEOUT 300)
nonobtuse_test(test_experiments test_experiments.cpp)

# The case prover (doc/proofs.md): unit tests, and the committed certificates
# re-checked without searching (label "cases", a few seconds).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_proof.cpp)
  nonobtuse_test(test_proof test_proof.cpp)
  target_include_directories(test_proof PRIVATE ${CMAKE_BINARY_DIR}/generated)
  add_dependencies(test_proof nonobtuse_sym_headers)
endif()
if(TARGET prove-cases AND EXISTS ${CMAKE_SOURCE_DIR}/doc/proofs/certificates)
  # Every family but 5.3 (about 20 s of CPU), BR-2.1b's chart families and
  # the two-edge families with n <= 2 side points included: every dispatcher
  # case is proved, so no --allow-open.
  add_test(NAME cases_certificates_recheck
    COMMAND $<TARGET_FILE:prove-cases> --check ${CMAKE_SOURCE_DIR}/doc/proofs/certificates --skip "5.3 opposite")
  set_tests_properties(cases_certificates_recheck PROPERTIES LABELS "fast;cases;proof" TIMEOUT 300)
  # 5.3 (one box per family, each about 2.5 s of shears: about 85 s), all proved.
  # In the default run too (label fast), so that CI re-checks every certificate.
  add_test(NAME cases_certificates_recheck_opposite
    COMMAND $<TARGET_FILE:prove-cases> --check ${CMAKE_SOURCE_DIR}/doc/proofs/certificates --family "5.3 opposite")
  set_tests_properties(cases_certificates_recheck_opposite PROPERTIES LABELS "fast;proof-heavy;cases;proof"
                       TIMEOUT ${NONOBTUSE_FAST_TIMEOUT})
  # The merged 5.5.1* fill with three bottom points (doc/proofs.md, "Three
  # bottom points"): one box of 240 paths, about a minute of CPU to re-check
  # (the family carries its path limit, so neither the search nor this
  # re-check needs --max-paths).
  # In the default run too (label fast), so that CI re-checks every
  # committed certificate; proof-heavy marks it as one of the long ones.
  set(merged3_cert "${CMAKE_SOURCE_DIR}/doc/proofs/certificates/5.5_two-edge_merged_5.5.1__bottom_points_3.cert")
  if(EXISTS ${merged3_cert})
    add_test(NAME cases_certificates_recheck_merged3
      COMMAND $<TARGET_FILE:prove-cases> --check ${CMAKE_SOURCE_DIR}/doc/proofs/certificates --merged 3
              --family "merged 5.5.1* bottom points 3")
    set_tests_properties(cases_certificates_recheck_merged3 PROPERTIES LABELS "fast;proof-heavy;cases;proof"
                         TIMEOUT ${NONOBTUSE_FAST_TIMEOUT})
  endif()
  # 5.5.2 with three side points (doc/proofs.md, "Two-edge leaves"): not in
  # prove-cases' default set (5.5.1 with three bottom points does not close
  # through the entry), so re-checked here with --two-edge-max 3; the filter
  # takes the n <= 2 5.5.2 families too (about 5 of the 24 s of CPU).
  add_test(NAME cases_certificates_recheck_two_edge3
    COMMAND $<TARGET_FILE:prove-cases> --check ${CMAKE_SOURCE_DIR}/doc/proofs/certificates --two-edge-max 3
            --family "5.5 two-edge 5.5.2")
  set_tests_properties(cases_certificates_recheck_two_edge3 PROPERTIES LABELS "fast;proof-heavy;cases;proof"
                       TIMEOUT ${NONOBTUSE_FAST_TIMEOUT})
  # The "text held?" table of doc/cases.md, from the registry and the
  # certificates (read, not re-checked: the two tests above re-check them).
  add_test(NAME cases_text_table_is_current
    COMMAND ${CMAKE_COMMAND} -DPROVER=$<TARGET_FILE:prove-cases> -DCERTS=${CMAKE_SOURCE_DIR}/doc/proofs/certificates
            -DDOC=${CMAKE_SOURCE_DIR}/doc/cases.md -DOUT=${CMAKE_CURRENT_BINARY_DIR}/text_table.md
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/text_table_is_current.cmake)
  set_tests_properties(cases_text_table_is_current PROPERTIES LABELS "fast;cases;proof" TIMEOUT 60)
endif()

# The case atlas, failure atlas and parameter maps in doc/cases/ are what
# case-atlas draws now (every picture and every map sample checked exactly;
# the text's failures must still fail): regenerated and compared file by file.
if(TARGET case-atlas)
  add_test(NAME case_atlas_is_current
    COMMAND ${CMAKE_COMMAND} -DATLAS=$<TARGET_FILE:case-atlas> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/case_atlas
            -DDOC=${CMAKE_SOURCE_DIR}/doc/cases -P ${CMAKE_CURRENT_SOURCE_DIR}/cases/atlas_is_current.cmake)
  set_tests_properties(case_atlas_is_current PROPERTIES LABELS "fast;cases" TIMEOUT 300)
endif()

# The randomised differential run (test/differential_run.cpp): 10,000 random
# domains in five families, each meshed, checked exactly and compared across
# kernels, threads and the exact OFF round trip; failures saved with their seed
# and .poly in the test's folder. Label "long", not in the default run; the
# first 25 seeds run in the default one (a few seconds).
add_executable(test_differential differential_run.cpp)
target_link_libraries(test_differential PRIVATE nonobtuse nonobtuse_warnings)
target_include_directories(test_differential PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_precompile_headers(test_differential REUSE_FROM nonobtuse_pch)
add_test(NAME differential_10000
  COMMAND test_differential --seeds 10000 --out ${CMAKE_CURRENT_BINARY_DIR}/differential_10000)
set_tests_properties(differential_10000 PROPERTIES LABELS "long" TIMEOUT 36000)
add_test(NAME differential_smoke
  COMMAND test_differential --seeds 25 --out ${CMAKE_CURRENT_BINARY_DIR}/differential_smoke)
set_tests_properties(differential_smoke PROPERTIES LABELS "fast" TIMEOUT 300)
add_dependencies(nonobtuse_tests test_differential)

# Every other program of benchmark/ and examples/ through the compiler's front
# end with its own flags (-Werror included): templates instantiated, types and
# warnings checked, no code generated (a fifth of an -O3 build's time), so a
# change of the library's interface that breaks one fails the default run.
# (The system folders are left out of -I: given with -I, they break
# libstdc++'s #include_next.)
separate_arguments(cxx_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}")
foreach(dir ${CMAKE_SOURCE_DIR}/benchmark ${CMAKE_SOURCE_DIR}/examples)
  get_property(programs DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${programs})
    get_target_property(type ${t} TYPE)
    if(NOT type STREQUAL "EXECUTABLE")
      continue()
    endif()
    if(t IN_LIST programs_the_tests_run)
      continue()
    endif()
    get_target_property(sources ${t} SOURCES)
    list(TRANSFORM sources PREPEND ${dir}/)
    add_test(NAME compiles:${t}
      COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only ${cxx_flags}
              "-D$<JOIN:$<TARGET_PROPERTY:${t},COMPILE_DEFINITIONS>,;-D>"
              "-I$<JOIN:$<FILTER:$<TARGET_PROPERTY:${t},INCLUDE_DIRECTORIES>,EXCLUDE,^/usr/include>,;-I>"
              "$<TARGET_PROPERTY:${t},COMPILE_OPTIONS>" ${sources}
      COMMAND_EXPAND_LISTS)
    set_tests_properties(compiles:${t} PROPERTIES LABELS "fast" TIMEOUT 600)
  endforeach()
endforeach()

# 5.5.1* graded against its reference grid (doc/cases_two_edge.md). The sweep
# of n = 0..200 is tagged [.][long][slow] (out of the default run) and runs here, label "long".
nonobtuse_test(test_cases_two_edge_graded test_cases_two_edge_graded.cpp)
add_test(NAME cases_two_edge_graded_long COMMAND test_cases_two_edge_graded "[long]")
set_tests_properties(cases_two_edge_graded_long PROPERTIES LABELS "long" TIMEOUT 3600)
# Towards a proved O(n) count for 5.5.1*: the projection lemma on every fill
# (doc/cases_two_edge.md, "Towards a proved count (branch issue11linear3)").
nonobtuse_test(test_cases_two_edge_linear test_cases_two_edge_linear.cpp)

# 5.5.1* merged is not O(n): a quadratic placement and the exact facts behind
# it (doc/cases_two_edge.md, "Fourth attempt").
nonobtuse_test(test_cases_two_edge_merged test_cases_two_edge_merged.cpp)
