# A separate project, as a user writes it: the installed nonobtuse through
# find_package, one example program linked to nonobtuse::nonobtuse.
cmake_minimum_required(VERSION 3.16)
project(nonobtuse_install_consumer LANGUAGES CXX)
# No build type: no optimisation, the quickest compile; the test is about finding and linking.
find_package(nonobtuse 0.1 REQUIRED)
add_executable(three_lines ${EXAMPLE_SOURCE})
target_link_libraries(three_lines PRIVATE nonobtuse::nonobtuse)
