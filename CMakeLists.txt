cmake_minimum_required(VERSION 3.16)
project(nonobtuse VERSION 0.1.0 LANGUAGES CXX)

# nonobtuse: a header-only CGAL-style package. The library target only carries
# include paths and dependencies; the executables and tests below use it.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# CGAL warns when Release flags are missing; we keep the usual -O2/-O3 from CMake.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

option(NONOBTUSE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# -Werror only on the project's own targets (through nonobtuse_warnings), never
# on the exported library target: a user's compiler may warn where ours does not.
option(NONOBTUSE_WERROR "Treat warnings as errors in the project's own targets (scripts/test turns it on)" OFF)
option(NONOBTUSE_BUILD_TESTS "Build the Catch2 test suite" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# nonobtuse works on GMP's mpq_class as CGAL::Exact_rational, which CGAL 5.5
# selects only with gmpxx (CGAL_USE_GMPXX, set by CGAL::CGAL when
# CGAL_WITH_GMPXX is on; it is by default when gmpxx is installed).
if(NOT DEFINED CGAL_WITH_GMPXX)
  set(CGAL_WITH_GMPXX ON)
endif()
find_package(CGAL 5.5 REQUIRED)
find_package(Boost REQUIRED)
if(NOT CGAL_WITH_GMPXX)
  message(FATAL_ERROR "nonobtuse needs CGAL with gmpxx (CGAL_WITH_GMPXX=ON, Debian: libgmp-dev)")
endif()

add_library(nonobtuse INTERFACE)
# The name a find_package(nonobtuse) user links to, the same in-tree.
add_library(nonobtuse::nonobtuse ALIAS nonobtuse)
target_include_directories(nonobtuse INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nonobtuse INTERFACE CGAL::CGAL Boost::boost)
target_compile_definitions(nonobtuse INTERFACE CGAL_USE_GMPXX=1)
target_compile_features(nonobtuse INTERFACE cxx_std_17)

# Warnings for our own targets (not exported with the interface library).
add_library(nonobtuse_warnings INTERFACE)
target_compile_options(nonobtuse_warnings INTERFACE -Wall -Wextra)
if(NONOBTUSE_WERROR)
  target_compile_options(nonobtuse_warnings INTERFACE -Werror)
endif()
if(NONOBTUSE_SANITIZE)
  # No recovery: the first undefined-behaviour report ends the program, so no report goes unnoticed.
  target_compile_options(nonobtuse_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                      -fno-sanitize-recover=all)
  target_link_options(nonobtuse_warnings INTERFACE -fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# One object library with the CGAL-heavy precompiled header, shared by every
# executable, keeps a clean build light on two cores.
add_library(nonobtuse_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/scripts/pch_anchor.cpp)
target_link_libraries(nonobtuse_pch PUBLIC nonobtuse nonobtuse_warnings)
target_precompile_headers(nonobtuse_pch PUBLIC
  <CGAL/Exact_predicates_exact_constructions_kernel.h>
  <CGAL/Gmpq.h>
  <CGAL/Polygon_with_holes_2.h>
  <vector> <string> <map> <unordered_map> <iostream> <sstream>)

function(nonobtuse_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE nonobtuse nonobtuse_warnings)
  target_precompile_headers(${name} REUSE_FROM nonobtuse_pch)
endfunction()

add_subdirectory(examples)
add_subdirectory(benchmark)

if(NONOBTUSE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

# Installation: the headers and a CMake package (find_package(nonobtuse),
# target nonobtuse::nonobtuse) in the component "devel"; the tools in the
# default component. `cmake --install build --component devel` installs the
# library alone (what test/install/ checks).
install(DIRECTORY include/nonobtuse DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT devel)
install(TARGETS nonobtuse EXPORT nonobtuseTargets COMPONENT devel)
set(NONOBTUSE_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/nonobtuse/cmake)  # header-only: no lib/ path
install(EXPORT nonobtuseTargets NAMESPACE nonobtuse:: DESTINATION ${NONOBTUSE_CMAKE_DIR} COMPONENT devel)
configure_package_config_file(cmake/nonobtuseConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/nonobtuseConfig.cmake
  INSTALL_DESTINATION ${NONOBTUSE_CMAKE_DIR})
# 0.x: a minor release may change the interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nonobtuseConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nonobtuseConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/nonobtuseConfigVersion.cmake
  DESTINATION ${NONOBTUSE_CMAKE_DIR} COMPONENT devel)
