# Top-level build of the BCC_mesh_3 package.
#
# CGAL itself has no per-package top-level CMakeLists: examples/, test/ and benchmark/ are each a project that
# configures alone (and still do here). This file only includes cmake/BCC_mesh_3_package.cmake (the INTERFACE
# target over include/ and the settings the projects share) and pulls the three projects in, so that one
# `cmake -S . -B build` builds and tests everything.

cmake_minimum_required(VERSION 3.16)
project(BCC_mesh_3 CXX)

# Build type, C++17, BCC_MESH_3_SOURCE_DIR, BCC_DATA_DIR / CGAL_DATA_DIR, find_package(CGAL) and the target
# CGAL::BCC_mesh_3: shared with the three projects, which include the same file when configured alone.
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/BCC_mesh_3_package.cmake")

enable_testing()

add_subdirectory(examples/BCC_mesh_3)
add_subdirectory(test/BCC_mesh_3)
add_subdirectory(benchmark/BCC_mesh_3)

# Optional reference manual: `cmake --build build --target bcc_mesh_3_doc` when doxygen is installed
# (scripts/setup.sh does not install it).
find_program(BCC_MESH_3_DOXYGEN doxygen)
if(BCC_MESH_3_DOXYGEN)
  add_custom_target(bcc_mesh_3_doc
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${BCC_MESH_3_SOURCE_DIR}/build/doc/BCC_mesh_3"
    COMMAND "${BCC_MESH_3_DOXYGEN}" Doxyfile.in
    WORKING_DIRECTORY "${BCC_MESH_3_SOURCE_DIR}/doc/BCC_mesh_3"
    COMMENT "Doxygen: doc/BCC_mesh_3 -> build/doc/BCC_mesh_3/html"
    VERBATIM)
endif()
