# What every BCC_mesh_3 project needs, in one place: included (after project()) by the top-level CMakeLists.txt and
# by examples/, test/ and benchmark/BCC_mesh_3/CMakeLists.txt, so that each of those still configures alone.
#
# Included once per build: in the top-level build the later includes from the subdirectories are no-ops, and the
# subdirectories inherit what is set here (variables, include directories, CGAL's imported targets).
#
# Sets:
#   CMAKE_BUILD_TYPE        Release unless told otherwise
#   CMAKE_CXX_STANDARD      17 (required, no extensions)
#   BCC_MESH_3_SOURCE_DIR   root of the package sources (the folder holding include/)
#   BCC_DATA_DIR            (cache) folder holding meshes/*.off; default $ENV{BCC_DATA_DIR}, else <root>/build/data
#   CGAL_DATA_DIR           = BCC_DATA_DIR unless already set (CGAL::Data turns it into the macro CGAL_DATA_DIR)
#   BCC_DEFAULT_SURFACE     absolute path of the bundled default input (examples/BCC_mesh_3/data/...)
# Defines, if not there yet, the header-only INTERFACE target BCC_mesh_3 (alias CGAL::BCC_mesh_3) over include/,
# and puts include/ before any installed CGAL on the include path of the including directory.

include_guard(GLOBAL)

# Release unless told otherwise: the meshes are large and Debug CGAL is ~20x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type: Release, Debug, RelWithDebInfo or MinSizeRel" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

get_filename_component(_bcc_source_dir "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
set(BCC_MESH_3_SOURCE_DIR "${_bcc_source_dir}" CACHE INTERNAL "Root of the BCC_mesh_3 sources")

# The real meshes of libcgal-demo's data.tar.gz, extracted by scripts/setup.sh into <dir>/meshes/*.off.
# Tests read the environment variable BCC_DATA_DIR (set on every test) and fall back to this value.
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

# The bundled default input (a torus with a varying tube radius, made by examples/.../make_default_surface.cpp);
# programs get it as the macro BCC_DEFAULT_SURFACE.
set(BCC_DEFAULT_SURFACE "${BCC_MESH_3_SOURCE_DIR}/examples/BCC_mesh_3/data/bcc_default_surface.off")

find_package(CGAL REQUIRED)

# The package: header only.
if(NOT TARGET BCC_mesh_3)
  add_library(BCC_mesh_3 INTERFACE)
  add_library(CGAL::BCC_mesh_3 ALIAS BCC_mesh_3)
  target_include_directories(BCC_mesh_3 BEFORE INTERFACE "${BCC_MESH_3_SOURCE_DIR}/include")
  target_compile_features(BCC_mesh_3 INTERFACE cxx_std_17)
  target_link_libraries(BCC_mesh_3 INTERFACE CGAL::CGAL)
  # The stages' parallel loops (internal/parallel.h) use TBB when it is there, one thread otherwise.
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(BCC_mesh_3 INTERFACE CGAL::TBB_support)
  endif()
endif()

# The package headers come before any installed CGAL (benchmark/Alpha_wrap_3 habit), also for programs that do not
# link CGAL::BCC_mesh_3; subdirectories added after this include inherit it.
include_directories(BEFORE "${BCC_MESH_3_SOURCE_DIR}/include")
