# libFuzzer targets (clang only): the .poly, WKT and exact-OFF readers and the
# whole pipeline. A project of its own, so the main build stays with any
# compiler:  cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
# scripts/fuzz does this, seeds the corpora from test/data and runs them.
cmake_minimum_required(VERSION 3.16)
project(nonobtuse_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
set(NONOBTUSE_BUILD_TESTS OFF CACHE BOOL "" FORCE)
add_subdirectory(.. nonobtuse EXCLUDE_FROM_ALL)  # for the library target only; nothing of it is built
foreach(t fuzz_read_poly fuzz_read_wkt fuzz_read_eoff fuzz_pipeline)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE nonobtuse::nonobtuse)
  # -O1 -g: fast enough to fuzz, readable stack traces; assertions stay on (no NDEBUG).
  target_compile_options(${t} PRIVATE -O1 -g -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer
                                      -fno-sanitize-recover=undefined)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
