# Top-level build of the BCC_mesh_3 package.
#
# CGAL itself has no per-package top-level CMakeLists: examples/, test/ and benchmark/ are each a project that
# configures alone (and still do here). This file only adds the INTERFACE target over include/ and pulls the three
# projects in, so that one `cmake -S . -B build` builds and tests everything.

cmake_minimum_required(VERSION 3.16)
project(BCC_mesh_3 CXX)

# Release unless told otherwise: the meshes are large and Debug CGAL is ~20x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type: Release, Debug, RelWithDebInfo or MinSizeRel" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(BCC_MESH_3_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}" CACHE INTERNAL "Root of the BCC_mesh_3 sources")

# The real meshes of libcgal-demo's data.tar.gz, extracted by scripts/setup.sh into <dir>/meshes/*.off.
# Tests read the environment variable BCC_DATA_DIR (set on every test below) and fall back to this value.
if(DEFINED ENV{BCC_DATA_DIR} AND NOT "$ENV{BCC_DATA_DIR}" STREQUAL "")
  set(_bcc_data_dir_default "$ENV{BCC_DATA_DIR}")
else()
  set(_bcc_data_dir_default "${BCC_MESH_3_SOURCE_DIR}/build/data")
endif()
set(BCC_DATA_DIR "${_bcc_data_dir_default}" CACHE PATH "Folder holding meshes/*.off (see scripts/setup.sh)")

# Make CGAL::data_file_path("meshes/bunny00.off") find the same files (CGAL::Data reads this variable).
if(NOT CGAL_DATA_DIR)
  set(CGAL_DATA_DIR "${BCC_DATA_DIR}")
endif()

find_package(CGAL REQUIRED)

# The package: header only.
add_library(BCC_mesh_3 INTERFACE)
add_library(CGAL::BCC_mesh_3 ALIAS BCC_mesh_3)
target_include_directories(BCC_mesh_3 BEFORE INTERFACE "${BCC_MESH_3_SOURCE_DIR}/include")
target_compile_features(BCC_mesh_3 INTERFACE cxx_std_17)
target_link_libraries(BCC_mesh_3 INTERFACE CGAL::CGAL)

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
